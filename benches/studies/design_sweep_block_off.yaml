# design_block_height.yaml's search set: design_sweep_14in.yaml's paper block, rescue off, one seed.
name: design_sweep_block_off

base_scenario: default

seed: 1

seeds: 1
quick_seeds: 1

rescue: [off]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  - name: paper_block
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [5, 10, 15, 20, 25, 30, 40]
    quick_heights_mm: [5, 10]
    roll_deg: 0
