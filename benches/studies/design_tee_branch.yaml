# Which robot enters the 12 in branch of the 14 x 12 in tee (docs/design-study.md, answer 1)?
# The arm geometry of the 14 in module: its V stance must exist in both bores (14 in main, 12 in
# branch), so that the robot is carried in the main and fits the branch; the folded reach must lie
# below the branch's 152.4 mm (the phase machine's test). First by the geometry alone
# (--statics-only: the least change one and two parameters at a time, and Sobol points over all),
# then the designs that fit are run in the catalog's tee_branch_14x12in scenario.
kind: design_study
name: design_tee_branch
base_robot: ../../robots/smartcrawler.yaml
topology: {arms_per_ring: 3, rings: 1}

parameters:
  - {key: spring.theta_max, unit: deg, lower: 66, upper: 88, resolution: 0.1}
  - {key: spring.theta_min, unit: deg, lower: 12, upper: 30, resolution: 0.1}
  - {key: arm.length, unit: mm, lower: 60, upper: 200, resolution: 1}
  - {key: arm.modules.14in.pivot_radius, unit: mm, lower: 45, upper: 120, resolution: 1}
  - {key: wheel.radius, unit: mm, lower: 30, upper: 80, resolution: 1}

constraints:
  - {name: spans_12_and_14in, kind: bore_span, module: 14in, diameters_in: [12, 14]}
  - {name: enters_12in, kind: enters_bore, module: 14in, diameter_in: 12}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}
  - {name: mass, kind: mass_budget, max_kg: 1.0}

objective:
  scenarios: [../scenarios/tee_branch_14x12in.yaml]
  scenario_seeds: {first: 1, last: 4}
  quick_scenario_seeds: {first: 1, last: 1}
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 64
  quick_initial_points: 8
  local_algorithm: LN_SBPLX
  local_evaluations: 0
  quick_local_evaluations: 0
