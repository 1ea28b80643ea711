# design_step_seeds.yaml's set: design_sweep_14in.yaml's full-ring step at every millimetre of 1-8 mm
# (the heights at which the step search's designs pass or fail), rescue off, reactive and
# predictive, 8 seeds per height (paired: replicate k has the same seed in every mode and design).
name: design_sweep_step_seeds

base_scenario: default

seed: 1

seeds: 8
quick_seeds: 1

rescue: [off, reactive, predictive]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  - name: step
    obstacle: {kind: step, length_mm: 500, angle_deg: 0, span_deg: 360}
    heights_mm: [1, 2, 3, 4, 5, 6, 7, 8]
    quick_heights_mm: [1, 2]
    roll_deg: 0
