# design_tiny.yaml's obstacle set: design_sweep_14in.yaml with rescue off only.
# the default study's 14 in pipe against the fitted flow at 0.2 m/s, with two obstacles whose
# heights are swept for every design with the same seeds (common random numbers).
name: design_sweep_tiny

base_scenario: default

seed: 1

seeds: 4
quick_seeds: 1

rescue: [off]

obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10

obstacles:
  # The default study's full-ring joint offset (obstacles/step_10mm.yaml's geometry).
  - name: step
    obstacle: {kind: step, length_mm: 500, angle_deg: 0, span_deg: 360}
    heights_mm: [1, 2, 3, 4, 6, 8, 10, 15, 20]
    quick_heights_mm: [1, 2]
    roll_deg: 0
  # The paper's case (benches/scenarios/paper_large_obstacle.yaml, obstacles/debris_block_40mm.yaml):
  # an 80 x 60 mm block at 60 deg, under a lower wheel, its height swept.
  - name: paper_block
    obstacle: {kind: debris_block, length_mm: 80, width_mm: 60, angle_deg: 60}
    heights_mm: [5, 10, 15, 20, 25, 30, 40]
    quick_heights_mm: [5, 10]
    roll_deg: 0
