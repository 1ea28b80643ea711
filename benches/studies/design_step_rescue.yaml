# Answer 3 (docs/design-study.md): does the paper's self-rescue raise the negotiated full-ring
# step for the best designs of design_step_height.yaml? The base robot and the two best designs
# found there (design 19 of its first run, at odometry and the earlier wheel motor, and design 8,
# the best at the defaults since), over the design sweep's step at 1-20 mm with
# rescue off, reactive and predictive, 2 seeds per height and mode (the same seeds in every mode
# and design: paired draws). A height counts when every height up to it has a Wilson 95 % lower
# bound >= 0.3 (2 of 2 passes give 0.34). No search: the designs only.
kind: design_study
name: design_step_rescue
base_robot: ../../robots/smartcrawler.yaml
topology: {arms_per_ring: 3, rings: 1}

parameters:
  - {key: spring.stiffness, unit: N/mm, lower: 2, upper: 6, resolution: 0.1}
  - {key: wheel.radius, unit: mm, lower: 40, upper: 75, resolution: 1}
  - {key: wheel.friction, unit: "1", lower: 0.5, upper: 0.9, resolution: 0.01}
  - {key: arm.length, unit: mm, lower: 70, upper: 110, resolution: 1}
  - {key: spring.theta_max, unit: deg, lower: 60, upper: 75, resolution: 0.1}
  - {key: arm.modules.14in.pivot_radius, unit: mm, lower: 50, upper: 110, resolution: 1}

designs:
  - {spring.stiffness: 2.3, wheel.radius: 71, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}
  - {spring.stiffness: 2.3, wheel.radius: 73, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}

constraints:
  - {name: spans_14in, kind: bore_span, module: 14in, diameters_in: [14]}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}
  - {name: length, kind: length_budget, max_mm: 300}

objective:
  sweep: design_sweep_14in.yaml
  obstacle: step
  seeds: 2
  quick_seeds: 1
  wilson_level: 0.3
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 0
  quick_initial_points: 0
  local_evaluations: 0
  quick_local_evaluations: 0
