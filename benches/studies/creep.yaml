# The default study (benches/studies/default.yaml: 14 in straight, 0.2 m/s against the fitted flow,
# same obstacles, heights, modes and seeds) with the creep wheel contact
# (benches/scenarios/default_creep.yaml: pipe.wheel_lateral creep, 300 solver iterations).
# Compare with the default study to see what Bullet's rigid lateral friction decides
# (docs/physics-findings.md s.3.1). Run: `obstacle_sweep benches/studies/creep.yaml --quick`.
base_study: default.yaml
name: obstacle_sweep_14in_creep
base_scenario: ../scenarios/default_creep.yaml
