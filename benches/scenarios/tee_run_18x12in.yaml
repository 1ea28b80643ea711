# Straight through the run of a reducing tee in an 18 in main (pipes/tee_18x12in.yaml), past the
# 12 in branch's opening, with the 18 in arm module. The opening spans 2 asin(2/3) = 84 deg of the
# run's wall, the wheels are 120 deg apart: the robot passes with the opening between two wheels
# (1, the upper, and 3, the lower on the branch's side). Roll is unactuated: it is set here, at the
# start, and holds within about 2 deg on the way (measured).
name: tee_run_18x12in

robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

network: {file: ../../pipes/tee_18x12in.yaml}
route: {tee: run}

# Wall meshing (the defaults of scenario.hpp, spelled out).
pipe:
  segments_around: 64
  ring_spacing_m: 0.25
  bend_ring_spacing_m: 0.05
  chunk_length_m: 1

# Flow speed from the drag fit (robot drag points), against the direction of travel.
flow:
  speed_mps: fitted
  direction: against

# Drive 4.5 m at 0.2 m/s (the phase machine slows to 0.05 m/s through junctions); the timeout counts the settle phase too.
goal:
  distance_m: 4.5
  speed_mps: 0.2
  acceleration_mps2: 0.2
  timeout_s: 80

# Body centre 0.5 m into the pipe, aligned; settle 1 s at zero speed before driving.
# Roll -25 deg: inside the measured roll window in which the run passes. Outside it the lower wheel
# on the branch's side or the upper wheel crosses the opening and the robot is lost. The window's
# edges over seeds: docs/physics-findings.md section 8 (benches/remeasure/explore8.sh tee_windows).
start:
  axial_position_m: 0.5
  settle_s: 1
  roll_deg: -25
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
  mode: off
