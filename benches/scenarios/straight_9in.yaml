# The default run in a 9 in pipe: the SmartCrawler re-sized for 9 in (robots/smartcrawler_9in.yaml:
# smaller wheels and processor, assumed; the paper's own dimensions do not fit a 9 in bore) driving
# 3 m against the flow in a horizontal 9 in pipe. Everything else is benches/scenarios/default.yaml.
# Units are in the key names; angles may be given in _deg or _rad. `inpipe run` writes the resolved
# scenario (every value in SI, the robot inline) next to its results.
name: straight_9in

# The 9 in variant of the robot, relative to this file; its one arm module is for 9 in.
robot: {file: ../../robots/smartcrawler_9in.yaml, arm_module: auto}

# A straight pipe: 9 in inner diameter (the small end of the paper's 9-22 in range), 4 m long, horizontal.
pipe:
  inner_diameter_in: 9
  length_m: 4
  inclination_deg: 0

# Flow speed from the drag fit (robot drag points), against the direction of travel.
flow:
  speed_mps: fitted
  direction: against

# Drive 3 m at 0.1 m/s; the timeout counts the settle phase too. Not the default's 0.2 m/s: against
# the fitted flow the 9 in variant is traction-limited. Measured (seeds 1-3): at 0.2 and 0.15 m/s
# wheel 3, a lower wheel pressed with about 8 N, reaches its friction limit (4.7 N of 0.6 x 7.9 N),
# spins up to 30 rad/s and the robot is lost 1.1-1.3 s after the drive starts; at 0.1 m/s it passes
# (max |pitch| 0.15 deg). The drag law is the paper's for its own robot and pipe (robot file).
goal:
  distance_m: 3
  speed_mps: 0.1
  acceleration_mps2: 0.2
  timeout_s: 40

# Body centre 0.5 m into the pipe, aligned; settle 1 s at zero speed before driving.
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

# Bryson's-rule tolerances for the LQR weights (assumed; the scenario.hpp defaults).
controller:
  max_angle_deg: 2
  max_rate_deg_s: 20
  max_speed_error_mps: 0.01
  max_speed_error_integral_m: 0.01
  max_torque_Nm: 0.3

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
