# The outcomes of section 8 that moved, on the earlier path beside today's, to tell the contact's
# part from the localization's: the earlier contact (meshed wall, rigid Coulomb, Bullet's 30
# iterations) with ground truth (as the earlier runs) and with fused localization, and today's
# contact with ground truth. The robot file's wheel motor is today's (a robot key cannot be
# overridden; section 5: the drive is unchanged by it). Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_earlier_tees
scenarios:
  - ../../scenarios/tee_run_14x12in.yaml
  - ../../scenarios/tee_run_18x12in.yaml
seeds: {first: 1, last: 4}
variants:
  roll:
    rm37: {start.roll_deg: -37}
    rm35: {start.roll_deg: -35}
    rm14: {start.roll_deg: -14}
    r0: {start.roll_deg: 0}
  path:
    earlier_truth: {pipe.wall_model: mesh, pipe.wheel_lateral: coulomb, sim.contact_solver: bullet, sim.solver_iterations: 30, sensors.localization: ground_truth}
    earlier_fused: {pipe.wall_model: mesh, pipe.wheel_lateral: coulomb, sim.contact_solver: bullet, sim.solver_iterations: 30}
    today_truth: {sensors.localization: ground_truth}
