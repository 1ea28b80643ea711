# design_step_seeds_more.yaml's set: design_sweep_step_seeds.yaml with rescue off only. Its seeds are
# the same (a trial's seed depends on the sweep's seed, the (obstacle, height) point and the
# replicate, not on the modes), so designs here and there are compared on the same draws.
name: design_sweep_step_seeds_off

base_scenario: default

seed: 1

seeds: 8
quick_seeds: 1

rescue: [off]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  - name: step
    obstacle: {kind: step, length_mm: 500, angle_deg: 0, span_deg: 360}
    heights_mm: [1, 2, 3, 4, 5, 6, 7, 8]
    quick_heights_mm: [1, 2]
    roll_deg: 0
