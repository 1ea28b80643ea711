# Answers 2 and 3 over seeds (docs/design-study.md 3.2, 3.3): the paper's robot (design 0) and the
# step search's designs over 8 seeds per height of the full-ring step at 1-8 mm, rescue off, reactive
# and predictive (design_sweep_step_seeds.yaml; common random numbers: the same seeds for every
# design and mode, so modes and designs are compared pair by pair). Designs 1-3 are
# design_step_height.yaml's Pareto front (its designs 1, 4 and 8; 8 is also design_step_rescue's 2),
# design 4 is design_step_rescue.yaml's design 1 (design 8 with a 71 mm wheel).
# A height counts when every height up to it has a Wilson 95 % lower bound >= 0.65: with 8 seeds
# only 8 of 8 passes (0.676) meet it (7 of 8 give 0.529), so the level reads "every seed passes";
# the issue's 0.9 would need 35 seeds passing of 35. No search: the designs only.
kind: design_study
name: design_step_seeds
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
  - {spring.stiffness: 4, wheel.radius: 58, wheel.friction: 0.7, arm.length: 90, spring.theta_max: 67.5, arm.modules.14in.pivot_radius: 80}
  - {spring.stiffness: 2.5, wheel.radius: 62, wheel.friction: 0.65, arm.length: 75, spring.theta_max: 61.9, arm.modules.14in.pivot_radius: 73}
  - {spring.stiffness: 2.3, wheel.radius: 73, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}
  - {spring.stiffness: 2.3, wheel.radius: 71, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}

constraints:
  - {name: spans_14in, kind: bore_span, module: 14in, diameters_in: [14]}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}
  - {name: length, kind: length_budget, max_mm: 300}

objective:
  sweep: design_sweep_step_seeds.yaml
  obstacle: step
  seeds: 8
  quick_seeds: 1
  wilson_level: 0.65
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 0
  quick_initial_points: 0
  local_evaluations: 0
  quick_local_evaluations: 0
