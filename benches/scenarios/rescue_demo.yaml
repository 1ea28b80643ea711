# The rescue demonstration (issue 5): an obstacle the stabilizer alone does not negotiate and both
# rescue modes do. `inpipe run benches/scenarios/rescue_demo.yaml --rescue off|reactive|predictive`.
# Outcomes at the default contact (analytic wall, direct solve, creep), seed 1: off unstable,
# reactive passed, predictive passed, one activation each (tests/integration/test_rescue_loop.cpp
# RescueDemo.*); reactive over seeds 1-16: passed 16/16 (the ctest label catalog). With the earlier rigid-Coulomb contact, seeds 1-8: off stuck, reactive passed,
# predictive passed (docs/physics-findings.md section 9).
#
# The obstacle: a 20 mm crown step, 80 mm long (obstacles/crown_step_20mm.yaml), in the track of
# wheel 1, the upper wheel of the upright V stance, in a level 14 in main, against a 0.2 m/s flow.
#
# Why the stabilizer alone fails (measured, --rescue off, seed 1): cruising at 0.1 m/s the drag
# is 3.0 N, and the two lower wheels carry it at a mean 0.24 of their friction limit (mu = 0.6;
# with rigid Coulomb the stance's wedge had them at 0.96). At the step's face wheel 1, pressed on
# the crown by its spring with 4-5 N, would have to roll up a 20 mm edge with a 52 mm wheel (the
# contact normal 52 deg from the wall's, acos(32/52)); it cannot: wheel 1 spins up to 35 rad/s
# (ten times its rolling rate), the robot stops at s = 1.204 m and tilts nose up past the
# monitor's 30 deg: unstable (with rigid Coulomb: stuck at s = 1.209 m, 21 deg).
#
# Why both rescue modes pass: the string folds arm 1 onto its fold stop and lifts wheel 1 off the
# crown (reactive: after the tilt passes 10 deg at the stall, the robot first backs off 0.1 m on
# three wheels; predictive: the clearance query sees the step 0.5 m ahead, the robot slows to the
# 0.05 m/s pass speed and starts the fold 0.07 m before wheel 1 reaches the step). On two wheels the three-wheel stabilizer
# tips the robot within 0.2 s (docs/physics-findings.md section 9); rescue.two_wheel_balance hands
# the lower wheels to the two-wheel balancer (a wheeled inverted pendulum about their contact line,
# gains from its DARE). Against the flow it leans forward, up to 18 deg (the drag at the body
# centre, above the contact line, is balanced by moving the weight ahead of it), and wheel 1 passes
# the step without touching anything. After 0.2 m of travel past the point where wheel 1 met (or
# would meet) the step the string is paid out, wheel 1 lands beyond the step and, once its string
# is slack, the stabilizer takes over.
#
# Where it stops working (measured): in still water the balanced robot leans back 12-17 deg instead
# and the lifted wheel meets the step: at the default contact the reactive rescue still passes,
# scraping wheel 1 over the edge (with rigid Coulomb it ended stuck, and the predictive one passed
# only on its third and last attempt). Measured with rigid Coulomb and not re-measured at the
# default: at 0.2 m/s cruise the strike itself tips the robot (off and reactive: unstable); the
# predictive rescue, which lifts before it, passes; at the fitted 0.43 m/s flow no wheel can be
# lifted at all (section 9).
name: rescue_demo

robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}

network: {file: ../../pipes/straight_14in.yaml}

obstacles:
  - {file: ../../obstacles/crown_step_20mm.yaml, at_s_m: 1.2}

# A low flow against the direction of travel. Assumed: a night-time flow in a distribution main
# (the fitted 0.43 m/s is the design-flow case).
flow:
  speed_mps: 0.2
  direction: against

# Drive 1.5 m at 0.1 m/s from s = 0.5 m (the step at 1.2 m); the timeout counts the settle phase.
goal:
  distance_m: 1.5
  speed_mps: 0.1
  acceleration_mps2: 0.2
  timeout_s: 60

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
# `inpipe run ... --rescue MODE` overrides it. two_wheel_balance: an upper-wheel lift is a balanced
# pass on the lower two wheels (control/two_wheel_balance.hpp); without it the lift tips the robot.
rescue:
  mode: reactive
  two_wheel_balance: true
