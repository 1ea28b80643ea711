# Section 8's bends without the phase machine (the plain speed ramp through the bend) at 0.05, 0.1
# and 0.2 m/s, and with it (the catalog files as they are), at the repository's defaults. Seeds 1-4.
# Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_bends
scenarios:
  - ../../scenarios/bend_90_1p5D_14in.yaml
  - ../../scenarios/bend_45_3D_14in.yaml
  - ../../scenarios/bend_90_1p5D_18in.yaml
seeds: {first: 1, last: 4}
variants:
  drive:
    ramp005: {controller.phase_machine: false, goal.speed_mps: 0.05, goal.timeout_s: 120}
    ramp010: {controller.phase_machine: false, goal.speed_mps: 0.1}
    ramp020: {controller.phase_machine: false, goal.speed_mps: 0.2}
    phase: {}
