# benches/studies/crown_step.yaml with the creep wheel contact (benches/scenarios/default_creep.yaml:
# pipe.wheel_lateral creep, 300 solver iterations): whether the balanced lift's figures depend on
# Bullet's rigid lateral friction, which wedges the leaning robot's lower wheels (42 N each with
# Coulomb, 26 N with creep; docs/physics-findings.md section 9). Run:
# `obstacle_sweep benches/studies/crown_step_creep.yaml`.
base_study: crown_step.yaml
name: crown_step_14in_creep
base_scenario: ../scenarios/default_creep.yaml
