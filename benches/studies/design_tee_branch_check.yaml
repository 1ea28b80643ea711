# The least change design_tee_branch.yaml found by the geometry (--statics-only: the fold stop
# theta_max and the arm length OB, the two-parameter subset nearest the paper's robot), run in the
# catalog's tee_branch_14x12in scenario (docs/design-study.md, answer 1), with Sobol points of the
# same two parameters around it.
kind: design_study
name: design_tee_branch_check
base_robot: ../../robots/smartcrawler.yaml

parameters:
  - {key: spring.theta_max, unit: deg, lower: 66, upper: 88, resolution: 0.1}
  - {key: arm.length, unit: mm, lower: 82, upper: 140, resolution: 1}

designs:
  - {spring.theta_max: 79.2, arm.length: 93}

constraints:
  - {name: spans_12_and_14in, kind: bore_span, module: 14in, diameters_in: [12, 14]}
  - {name: enters_12in, kind: enters_bore, module: 14in, diameter_in: 12}
  - {name: wheel_torque, kind: wheel_torque, speed_mps: 0.2}
  - {name: rescue_capacity, kind: rescue_capacity}

objective:
  scenarios: [../scenarios/tee_branch_14x12in.yaml]
  scenario_seeds: {first: 1, last: 4}
  quick_scenario_seeds: {first: 1, last: 1}
  press_module: 14in
  press_diameter_in: 14

search:
  initial_points: 6
  quick_initial_points: 0
  local_evaluations: 0
  quick_local_evaluations: 0
