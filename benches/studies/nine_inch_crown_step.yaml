# benches/studies/crown_step.yaml for the 9 in variant (robots/smartcrawler_9in.yaml in
# benches/scenarios/straight_9in.yaml's 9 in straight), with the balanced lift: the same crown step
# (75 deg of the crown, 80 mm long), 0.2 m/s of flow against, 0.1 m/s. Its upper arm has 27.8 mm of
# stroke to its fold stop (docs/physics-findings.md section 11). Run:
# `obstacle_sweep benches/studies/nine_inch_crown_step.yaml`.
base_study: crown_step.yaml
name: crown_step_9in
base_scenario: ../scenarios/straight_9in.yaml
