# From a level 14 in main up into a vertical riser through a 90 deg 3D bend (pipes/riser_bend_14in.yaml),
# ending 1 m up the riser; issue 15.
name: riser_bend_14in

robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

network: {file: ../../pipes/riser_bend_14in.yaml}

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

# Drive 4.67 m at 0.1 m/s (the phase machine stops before each junction and crosses it
# at 0.05 m/s); the timeout counts the settle phase too.
goal:
  distance_m: 4.67
  speed_mps: 0.1
  acceleration_mps2: 0.2
  timeout_s: 150

# Body centre 0.5 m into the pipe; settle 1 s at zero speed before driving.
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

# Self-rescue off: these cases are about localization and the phase machine.
rescue:
  mode: off
