# Answer 2's block over seeds (docs/design-study.md 3.2): the paper's robot (design 0) and the six
# designs of design_block_height.yaml's search that passed the 10 mm block at its one seed (its
# designs 6, 17, 20, 22, 23, 24, in that order as designs 1-6 here), over 8 seeds per height of the
# paper's block at 5-15 mm, rescue off (design_sweep_block_seeds.yaml; the same seeds for every design).
# A height counts when every height up to it has a Wilson 95 % lower bound >= 0.65: with 8 seeds
# only 8 of 8 passes (0.676) meet it (7 of 8 give 0.529), so the level reads "every seed passes";
# the issue's 0.9 would need 35 seeds passing of 35. No search: the designs only.
kind: design_study
name: design_block_seeds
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
  - {spring.stiffness: 3.5, wheel.radius: 53, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}
  - {spring.stiffness: 4.5, wheel.radius: 53, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}
  - {spring.stiffness: 4.3, wheel.radius: 57, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}
  - {spring.stiffness: 4.1, wheel.radius: 55, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}
  - {spring.stiffness: 4, wheel.radius: 53, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}
  - {spring.stiffness: 3.9, wheel.radius: 55, wheel.friction: 0.75, arm.length: 105, spring.theta_max: 65.6, arm.modules.14in.pivot_radius: 58}

constraints:
  - {name: spans_14in, kind: bore_span, module: 14in, diameters_in: [14]}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}
  - {name: length, kind: length_budget, max_mm: 300}

objective:
  sweep: design_sweep_block_seeds.yaml
  obstacle: paper_block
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
