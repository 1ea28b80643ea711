# Answer 2 over seeds, the rest of the step search (docs/design-study.md 3.2): the three other
# designs of design_step_height.yaml that passed 6 mm at its one seed (its local-stage designs 17,
# 20 and 22: design 8 with a stiffer spring and a 73-74 mm wheel), as designs 1-3 here, and the
# paper's robot (design 0), on design_step_seeds.yaml's step at 1-8 mm with the same 8 seeds per
# height, rescue off, reactive and predictive (design_sweep_step_seeds.yaml). The level as in design_step_seeds.yaml:
# a Wilson 95 % lower bound >= 0.65, which with 8 seeds only 8 of 8 passes meet.
kind: design_study
name: design_step_seeds_more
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
  - {spring.stiffness: 3.3, wheel.radius: 73, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}
  - {spring.stiffness: 3, wheel.radius: 74, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}
  - {spring.stiffness: 2.9, wheel.radius: 74, wheel.friction: 0.73, arm.length: 83, spring.theta_max: 70.3, arm.modules.14in.pivot_radius: 61}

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
