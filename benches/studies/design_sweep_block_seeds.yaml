# design_block_seeds.yaml's set: design_sweep_14in.yaml's paper block (an 80 x 60 mm block at 60 deg
# under a lower wheel) at every millimetre of 5-15 mm (the one-seed search passed 10 mm and lost
# 15 mm; 11-14 mm were not swept there), rescue off, 8 seeds per height (the same for every design).
name: design_sweep_block_seeds

base_scenario: default

seed: 1

seeds: 8
quick_seeds: 1

rescue: [off]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  - name: paper_block
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
    quick_heights_mm: [5, 10]
    roll_deg: 0
