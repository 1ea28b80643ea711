# The outcomes of section 8 that moved, on the earlier path beside today's, to tell the contact's
# part from the localization's: the earlier contact (meshed wall, rigid Coulomb, Bullet's 30
# iterations) with ground truth (as the earlier runs) and with fused localization, for the roll
# the catalog bends pick up (explore8.sh replays each trial for the roll at its end). The robot
# file's wheel motor is today's (a robot key cannot be overridden; section 5: the drive is
# unchanged by it). Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_earlier_bend_roll
scenarios:
  - ../../scenarios/bend_90_1p5D_14in.yaml
  - ../../scenarios/bend_45_3D_14in.yaml
  - ../../scenarios/bend_90_1p5D_18in.yaml
seeds: {first: 1, last: 4}
variants:
  path:
    earlier_truth: {pipe.wall_model: mesh, pipe.wheel_lateral: coulomb, sim.contact_solver: bullet, sim.solver_iterations: 30, sensors.localization: ground_truth}
    earlier_fused: {pipe.wall_model: mesh, pipe.wheel_lateral: coulomb, sim.contact_solver: bullet, sim.solver_iterations: 30}
