# physics-findings section 9, the first table's slow rows: the crown step and the block at 60 deg
# (under wheel 2) met at 0.05 m/s (the rescue's pass speed) against the fitted flow, at the defaults,
# 4 seeds per point paired across the modes. benches/remeasure/explore9_strike.yaml says the geometry.
name: explore9_strike_slow
base_scenario: default
goal_speed_mps: 0.05
seed: 1
seeds: 4
quick_seeds: 2
rescue: [off, reactive, predictive]
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 40
obstacles:
  - name: crown_step
    obstacle: {kind: step, length_mm: 80, angle_deg: 180, span_deg: 75}
    heights_mm: [6, 10]
    quick_heights_mm: [10]
    roll_deg: 0
  - name: block_60deg
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [8, 16]
    quick_heights_mm: [16]
    roll_deg: 0
