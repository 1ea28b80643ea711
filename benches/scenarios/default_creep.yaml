# benches/scenarios/default.yaml with the creep wheel contact solved by Bullet's iterative solver on
# the meshed wall (the path docs/physics-findings.md section 3.1 measured), with the iterations it
# needs, instead of the default converged direct solve against the analytic wall (section 3.2).
# Everything else as the default. Base of benches/studies/creep.yaml. Run: `inpipe run benches/scenarios/default_creep.yaml --out DIR`.
name: default_creep

# The robot file, relative to this file; arm_module auto picks the module for the pipe diameter.
robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

# A straight pipe: 14 in nominal (the group's PVC tests), 4 m long, horizontal.
pipe:
  inner_diameter_in: 14
  length_m: 4
  inclination_deg: 0
  wall_model: mesh
  # The creep wheel contact (physics/wheel_lateral.hpp, docs/physics-findings.md s.3.1; the default):
  # rolling-direction friction stays rigid Coulomb; sideways a slip-angle creep force. Parameters
  # assumed: C_alpha 140 N/rad (brush model of a solid rubber tread), v_min 0.05 m/s (relaxation
  # length 3.4 mm over the stabilizer's 0.065 s).
  wheel_lateral: creep
  wheel_cornering_stiffness_N_per_rad: 140
  wheel_creep_min_speed_mps: 0.05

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
  contact_solver: bullet
  solver_iterations: 300   # creep needs them: at 30 the V stance's wedge mode is not converged (s.3.1)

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
