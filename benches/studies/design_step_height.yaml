# The largest full-ring step any design in bounds negotiates against the fitted flow, and whether
# the paper's self-rescue raises it for the best designs (docs/design-study.md, answers 2 and 3).
# Six parameters of the arm, spring, wheel and the 14 in module's pivot (so that the span can
# follow the arm and wheel); the full-ring step at 2-15 mm with rescue off, one
# seed per height (common random numbers: the same seed for every design, so the score is a
# deterministic function of the design). A height counts when its trial passed and every lower
# one did (the Wilson lower bound of 1 of 1 is 0.21 >= the level 0.2): a search criterion, not a
# rate; design_step_seeds.yaml reruns the best designs over seeds and rescue modes.
kind: design_study
name: design_step_height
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
  sweep: design_sweep_step_off.yaml
  obstacle: step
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
