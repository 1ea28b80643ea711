# The default run: the SmartCrawler robot driving 3 m against the flow in a horizontal 14 in pipe.
# Units are in the key names; angles may be given in _deg or _rad. `inpipe run` writes the resolved
# scenario (every value in SI, the robot inline) next to its results.
name: default

# The robot file, relative to this file; arm_module auto picks the module for the pipe diameter.
robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

# A straight pipe: 14 in nominal (the group's PVC tests), 4 m long, horizontal.
pipe:
  inner_diameter_in: 14
  length_m: 4
  inclination_deg: 0

# Flow speed from the drag fit (robot drag points), against the direction of travel.
flow:
  speed_mps: fitted
  direction: against

# Drive 3 m at 0.2 m/s; the timeout counts the settle phase too.
goal:
  distance_m: 3
  speed_mps: 0.2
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
