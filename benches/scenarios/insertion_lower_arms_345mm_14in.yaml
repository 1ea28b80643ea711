# Insertion with the lower strings pulled only (issue 18 item 4; beside insertion_345mm_14in.yaml): the
# upper wheel rides the crown of the 345 mm launch tube of pipes/launch_345mm_to_14in.yaml under its
# spring (the V stance), the robot moves on its own wheels under its stabilizer at 0.05 m/s through
# the concentric reducer into the 14 in main, pays out its strings once the whole robot is in the
# main, settles, and drives 1.5 m (docs/design-study.md, Insertion and extraction).
name: insertion_lower_arms_345mm_14in

robot: {file: ../../robots/smartcrawler.yaml, arm_module: 14in}

network: {file: ../../pipes/launch_345mm_to_14in.yaml}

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

# Drive 1.5 m at 0.2 m/s once the robot has settled in the main; the timeout counts the insertion too.
goal:
  distance_m: 1.5
  speed_mps: 0.2
  acceleration_mps2: 0.2
  timeout_s: 90

# Body centre 0.5 m into the launch tube, aligned; the push starts at once (insertion below).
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

# Insertion: the lower strings held at their fold stop, the upper one paid out; on its own wheels
# (no push) until the body centre is 1.7 m along the route, past the reducer's end (1.33 m) by the
# robot's length; the 1.2 m at 0.05 m/s take 24 s, hence the step timeout of 40 s.
insertion:
  mode: insert
  fold: lower_arms
  release_at_m: 1.7
  settle_s: 1
  step_timeout_s: 40
