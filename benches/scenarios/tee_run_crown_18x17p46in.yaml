# Straight through a near-equal tee whose branch leaves upward (pipes/tee_near_equal_up_18in.yaml:
# 18 x 17.46 in) with the 18 in arm module, against a low 0.2 m/s flow, with the predictive rescue
# and the balanced lift: tee_run_crown_14x13p5in.yaml's case in a second diameter (its comment has
# the physics). Outcomes: predictive passes (the catalog's count over seeds 1-16); off and reactive
# are lost over the opening (CrownTee.*; docs/physics-findings.md section 8).
#
# The opening spans 2 asin(0.97) = 152 deg around the crown, across wheel 1's track from s = 2.678
# to 3.122 m. Balanced across it the robot leans down and the lower wheels carry it; wheel 1 touches
# nothing over the opening and lands past it. Against higher flows the lift is lost while balanced
# or refused (the trim beyond monitor.unstable_angle); the flow table over seeds is in
# docs/physics-findings.md section 8 (benches/remeasure/explore8.sh crown_flow).
name: tee_run_crown_18x17p46in

robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

network: {file: ../../pipes/tee_near_equal_up_18in.yaml}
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
# (roll is unactuated; the balancer holds tilt and heading only): the roll window over seeds is in
# docs/physics-findings.md section 8 (benches/remeasure/explore8.sh crown_roll).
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
