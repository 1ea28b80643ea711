# Extraction (issue 18 item 4; the paper's characteristic 2): the robot drives in the 14 in main of
# pipes/retrieve_14in_to_345mm.yaml toward its launch fitting, stops at 2.2 m (odometry), pulls every
# string to fold every arm, and is pulled by a tether through the concentric reducer into the 345 mm
# tube; it passes once its body centre is 0.37 m inside the tube (docs/design-study.md, Insertion
# and extraction).
name: extraction_14in_345mm

robot: {file: ../../robots/smartcrawler.yaml, arm_module: 14in}

network: {file: ../../pipes/retrieve_14in_to_345mm.yaml}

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

# Withdrawn once the body centre is 2.9 m beyond the start (3.7 m: the tube begins at 3.33 m); the
# timeout counts the settle phase too.
goal:
  distance_m: 2.9
  speed_mps: 0.2
  acceleration_mps2: 0.2
  timeout_s: 60

# Body centre 0.8 m into the main, aligned; settle 1 s at zero speed before driving.
start:
  axial_position_m: 0.8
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

# Measurement noise (white, std per control sample). Assumed: MEMS-IMU-class values, not from the paper;
# the controllers localize by wheel odometry.
sensors:
  imu_angle_noise_deg: 0.05
  imu_rate_noise_deg_s: 0.2
  speed_noise_mps: 0.002
  localization: odometry      # wheel odometry from the start (ground_truth: the true arc length)
  encoder_noise_deg: 0.1      # assumed: a 1000-count encoder's reading noise
  encoder_counts_per_rev: 1000

# Bryson's-rule tolerances for the LQR weights (assumed; the scenario.hpp defaults), and the
# multi-phase motion controller.
controller:
  max_angle_deg: 2
  max_rate_deg_s: 20
  max_speed_error_mps: 0.01
  max_speed_error_integral_m: 0.01
  max_torque_Nm: 0.3
  phase_machine: false        # the plain ramp (the drive is a straight run of the main)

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


# Extraction: stop at the believed 2.2 m (0.8 m short of the reducer), fold every arm, then a 12 N
# pull (the default) along the route into the tube.
insertion:
  mode: extract
  push_force_N: 12
  stop_at_m: 2.2
  step_timeout_s: 20
