# design_step_height.yaml's search set: design_sweep_14in.yaml's full-ring step, rescue off,
# heights 2-15 mm (the cost of a search on a shared machine; the rescue modes are compared on the
# best designs over 8 seeds by design_step_seeds.yaml).
name: design_sweep_step_off

base_scenario: default

seed: 1

seeds: 1
quick_seeds: 1

rescue: [off]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  - name: step
    obstacle: {kind: step, length_mm: 500, angle_deg: 0, span_deg: 360}
    heights_mm: [2, 4, 6, 8, 10, 15]
    quick_heights_mm: [2, 4]
    roll_deg: 0
