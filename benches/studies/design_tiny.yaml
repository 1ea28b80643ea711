# The smallest design study (ctest's design.Quick*; docs/design-study.md): two parameters, every
# kind of static constraint, the full-ring step of the design sweep, rescue off. With --quick:
# the base design, 2 Sobol points and 2 NLopt evaluations, 2 heights x 1 seed each.
kind: design_study
name: design_tiny
base_robot: ../../robots/smartcrawler.yaml
topology: {arms_per_ring: 3, rings: 1}

parameters:
  - {key: spring.stiffness, unit: N/mm, lower: 2, upper: 5, resolution: 0.1}
  - {key: wheel.friction, unit: "1", lower: 0.5, upper: 0.9, resolution: 0.01}

constraints:
  - {name: spans_14in, kind: bore_span, module: 14in, diameters_in: [14]}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}
  - {name: length, kind: length_budget, max_mm: 300}
  - {name: stiffness_cap, kind: parameter_max, parameter: spring.stiffness, max: 4.5}

objective:
  sweep: design_sweep_tiny.yaml
  obstacle: step
  seeds: 2
  quick_seeds: 1
  wilson_level: 0.2
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 4
  quick_initial_points: 2
  local_algorithm: LN_SBPLX
  local_evaluations: 4
  quick_local_evaluations: 2
