# physics-findings section 9, the first table's 0.1 m/s row: the block at 60 deg (under wheel 2)
# met at 0.1 m/s against the fitted flow with the rescue off, at the defaults, 4 seeds per point.
# benches/remeasure/explore9_strike.yaml says the geometry.
name: explore9_strike_0p1
base_scenario: default
goal_speed_mps: 0.1
seed: 1
seeds: 4
quick_seeds: 2
rescue: [off]
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 40
obstacles:
  - name: block_60deg
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [8, 16]
    quick_heights_mm: [16]
    roll_deg: 0
