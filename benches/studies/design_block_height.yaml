# The largest block of the paper's case (benches/scenarios/paper_large_obstacle.yaml: an 80 x 60 mm
# block at 60 deg under a lower wheel) any design in bounds negotiates against the fitted flow
# (docs/design-study.md, answer 2): design_step_height.yaml's parameters, constraints and search with
# the block, rescue off, 5-40 mm, one seed per height.
kind: design_study
name: design_block_height
base_robot: ../../robots/smartcrawler.yaml
topology: {arms_per_ring: 3, rings: 1}

parameters:
  - {key: spring.stiffness, unit: N/mm, lower: 2, upper: 6, resolution: 0.1}
  - {key: wheel.radius, unit: mm, lower: 40, upper: 75, resolution: 1}
  - {key: wheel.friction, unit: "1", lower: 0.5, upper: 0.9, resolution: 0.01}
  - {key: arm.length, unit: mm, lower: 70, upper: 110, resolution: 1}
  - {key: spring.theta_max, unit: deg, lower: 60, upper: 75, resolution: 0.1}
  - {key: arm.modules.14in.pivot_radius, unit: mm, lower: 50, upper: 110, resolution: 1}

constraints:
  - {name: spans_14in, kind: bore_span, module: 14in, diameters_in: [14]}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}
  - {name: length, kind: length_budget, max_mm: 300}

objective:
  sweep: design_sweep_block_off.yaml
  obstacle: paper_block
  seeds: 1
  quick_seeds: 1
  wilson_level: 0.2
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 16
  quick_initial_points: 2
  local_algorithm: LN_SBPLX
  local_evaluations: 10
  quick_local_evaluations: 2
