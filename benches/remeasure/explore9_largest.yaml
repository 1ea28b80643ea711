# physics-findings section 9, "Largest obstacle negotiated, 14 in": the full-ring step 0.3 m long and
# the sediment mound (0.5 x 0.2 m) under the floor wheel (robot rolled 60 deg), obstacle at
# s = 1.5 m, 0.2 m/s against the fitted flow, at the defaults, 4 seeds per point paired across the
# modes (the table was seed 1 on the earlier path; the goal 0.5 m past the obstacle's far end, about
# the 2 m drive those runs made). Run by benches/remeasure/run.sh part explore9.
name: explore9_largest
base_scenario: default
seed: 1
seeds: 4
quick_seeds: 2
rescue: [off, reactive, predictive]
obstacle_at_s_m: 1.5
goal_past_obstacle_m: 0.5
timeout_margin_s: 10
obstacles:
  - name: step
    obstacle: {kind: step, length_mm: 300, angle_deg: 0, span_deg: 360}
    heights_mm: [1, 2, 3, 4, 5, 6, 8, 10]
    quick_heights_mm: [2, 4]
    roll_deg: 0
  - name: sediment_mound
    sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200}
    heights_mm: [10, 15, 20, 25, 30]
    quick_heights_mm: [20, 30]
    roll_deg: 60
