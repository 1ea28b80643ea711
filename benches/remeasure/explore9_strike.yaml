# physics-findings section 9, the first table (crown step, debris blocks) at 0.2 m/s against the
# fitted flow, at the defaults, 4 seeds per point paired across the modes (the table was seed 1
# on the earlier path). 14 in straight, obstacle at s = 1.2 m as in the section's experiments; the
# crown step is rescue_demo's geometry (80 mm long over 75 deg of the crown), the blocks
# obstacles/debris_block_40mm.yaml's (80 mm long, 60 mm wide). Run by benches/remeasure/run.sh
# part explore9.
name: explore9_strike
base_scenario: default
seed: 1
seeds: 4
quick_seeds: 2
rescue: [off, reactive, predictive]
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 20
obstacles:
  - name: crown_step
    obstacle: {kind: step, length_mm: 80, angle_deg: 180, span_deg: 75}
    heights_mm: [6, 10, 14, 20]
    quick_heights_mm: [10]
    roll_deg: 0
  # Under wheel 2 (a lower wheel) of the upright robot.
  - name: block_60deg
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [8, 12, 16, 25]
    quick_heights_mm: [16]
    roll_deg: 0
  # Robot rolled 60 deg: the block at 120 deg lies under wheel 1, at 240 deg under wheel 3, at 0 deg
  # under wheel 2 (then the floor wheel).
  - name: block_120deg_rolled
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 120}
    heights_mm: [20]
    quick_heights_mm: [20]
    roll_deg: 60
  - name: block_240deg_rolled
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 240}
    heights_mm: [20]
    quick_heights_mm: [20]
    roll_deg: 60
  - name: block_0deg_rolled
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 0}
    heights_mm: [10, 15, 20]
    quick_heights_mm: [20]
    roll_deg: 60
