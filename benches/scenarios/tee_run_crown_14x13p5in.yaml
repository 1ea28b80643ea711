# Straight through a near-equal tee whose branch leaves upward (pipes/tee_near_equal_up_14in.yaml:
# 14 x 13.5 in, a riser tee), against a low 0.2 m/s flow, with the predictive rescue and the
# balanced lift. `inpipe run benches/scenarios/tee_run_crown_14x13p5in.yaml --rescue off|reactive|predictive`.
# Outcomes: predictive passes (the catalog's count over seeds 1-16, tests/catalog/outcomes.csv); off
# and reactive are lost over the opening (CrownTee.* in tests/integration/test_rescue_loop.cpp; the
# outcomes over seeds in docs/physics-findings.md section 8).
#
# The opening spans 2 asin(13.5/14) = 149 deg of the run's wall around the crown: in the upright V
# stance (roll 0) it lies across the track of wheel 1, the upper wheel, from s = 2.729 to 3.071 m
# (the tee's centre at 2.9 m +- the branch radius); the lower wheels, 120 deg from the crown, run
# 45 deg clear of it. No roll puts the opening between two wheels (it is wider than 120 deg); the
# same tee with its branch to the side is lost at every roll on three wheels (NearEqualTeeDrive.*).
#
# Why the stabilizer alone fails: over the opening wheel 1 has no wall; its arm rises until the
# string (held at its length by the idle winch) catches it at about 51 deg, the wheel spins free
# (35 rad/s) and the three-wheel stabilizer, left with two wheels, cannot hold the attitude: the
# nose swings up to 15 deg and the robot creeps, wheel 1 off the wall for more than the monitor's
# 0.5 s. The paper's reactive rescue acts only on the resulting deviation, after the wheel has
# dropped: unstable.
#
# Why the predictive rescue passes: the controller knows the pipe map. 0.5 m ahead it sees the
# opening across wheel 1's track (the map's gap, sim/wall_gaps.hpp) and, with
# rescue.two_wheel_balance, folds arm 1 onto its fold stop before wheel 1 reaches the opening: the
# wheel leaves the wall on solid pipe, the two-wheel balancer carries the robot across on the lower
# wheels (leaning forward against the flow down to -17 deg, the lower wheels pressed with up to
# 59 N), wheel 1 touches nothing over the opening and, released once the robot is a wheel radius
# past it, lands at s = 3.16 m on the far side; the stabilizer takes over, its angles within 0.11
# deg after the tee.
#
# Where it stops working: against the fitted flow the balancer's trim at the pass speed lies beyond
# monitor.unstable_angle, the lift is refused and the run ends stuck; at flows a little above this
# file's the lift is made and the robot is lost while balanced; in still water it passes. The flow
# table over seeds: docs/physics-findings.md section 8 (benches/remeasure/explore8.sh crown_flow).
name: tee_run_crown_14x13p5in

robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

network: {file: ../../pipes/tee_near_equal_up_14in.yaml}
route: {tee: run}

# Wall meshing (the defaults of scenario.hpp, spelled out).
pipe:
  segments_around: 64
  ring_spacing_m: 0.25
  bend_ring_spacing_m: 0.05
  chunk_length_m: 1

# A low flow, against the direction of travel (as rescue_demo.yaml): at the drag fit's 0.43 m/s no
# wheel can be lifted at all (docs/physics-findings.md section 9).
flow:
  speed_mps: 0.2
  direction: against

# Drive 4.5 m at 0.2 m/s (the phase machine slows to 0.05 m/s through junctions); the timeout counts the settle phase too.
goal:
  distance_m: 4.5
  speed_mps: 0.2
  acceleration_mps2: 0.2
  timeout_s: 80

# Body centre 0.5 m into the pipe, aligned; settle 1 s at zero speed before driving.
# Roll 0: wheel 1 under the branch. Started rolled, the robot rolls on while balanced on two wheels
# (roll is unactuated; the balancer holds tilt and heading only) and wheel 1 may not land again: the
# roll window over seeds is in docs/physics-findings.md section 8 (benches/remeasure/explore8.sh
# crown_roll).
start:
  axial_position_m: 0.5
  settle_s: 1
  roll_deg: 0
  pitch_deg: 0
  yaw_deg: 0

# 1 kHz physics, control every tick, a record every 10 ticks.
sim:
  tick_hz: 1000
  control_every_ticks: 1
  record_every_ticks: 10
  seed: 1

# Sensors and localization: the defaults (realistic MEMS-class noise, fused localization;
# docs/scenario-reference.md, sensors).

# Bryson's-rule tolerances for the LQR weights (assumed; the scenario.hpp defaults), and the
# multi-phase motion controller.
controller:
  max_angle_deg: 2
  max_rate_deg_s: 20
  max_speed_error_mps: 0.01
  max_speed_error_integral_m: 0.01
  max_torque_Nm: 0.3
  phase_machine: true         # stop before each junction, cross it at 0.05 m/s

# Run outcome thresholds (the scenario.hpp defaults).
monitor:
  unstable_angle_deg: 30      # |pitch| or |yaw| beyond -> unstable
  stuck_window_s: 5           # less progress than stuck_min_progress_m in this window -> stuck
  stuck_min_progress_m: 0.02
  lost_contact_s: 0.5         # any wheel out of contact this long -> lost_contact
  transient_s: 2              # after drive start; max angles are measured after it
  max_speed_mps: 5            # beyond -> physics_fault

# Self-rescue: off, reactive (the paper's: strikes and deviations) or predictive (FCL look-ahead);
# `inpipe run ... --rescue MODE` overrides it.
rescue:
  mode: predictive
  two_wheel_balance: true
