#pragma once
// The self-rescue state machine (paper Sec. III and V: three auxiliary gear motors retract the arms
// through strings). It decides WHAT the rescue motors do: which arm to retract, to which angle, for
// how long, and how fast the robot drives meanwhile, from the wheel currents, the arm angles, the
// attitude and, in predictive mode, look-ahead clearances. No physics: the winch (robot/winch.hpp)
// turns a target arm angle into string length, the stabilizer keeps the attitude.
// Modes, states and transitions, outputs per state, which arm, height to angle, the balanced lift
// of wheel 1 and the parameters' provenance in short: docs/controllers.md section 5.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "inpipe/control/rescue_mode.hpp"

namespace inpipe::control {

enum class RescueStateKind { idle, detect, retract, pass, extend, recover, backup, stuck };
enum class RescueTrigger { none, deviation, current, arm_angle, predicted, slip };
enum class RescueOutcome { none, recovered, stuck };

const char* to_string(RescueStateKind s);
const char* to_string(RescueTrigger t);

// The arm's reach model. Defaults from robots/smartcrawler.yaml (14 in module).
struct ArmReachModel {
  double pivot_radius_m = 0.080;  // assumed there: 14 in arm module
  double arm_length_m = 0.082;    // paper: a = OB, Sec. III-A
  double wheel_radius_m = 0.052;  // inferred there from Fig. 6
  // Paper: theta in [20, 66] deg (Sec. III-A) used as the joint stops; beta from theta by
  // robot::beta_from_theta_rad with t = 13 mm, a = 82 mm: 66 deg -> 27.697 deg, 20 deg -> 78.567 deg.
  double beta_min_rad = 27.697 * M_PI / 180.0;  // most folded
  double beta_max_rad = 78.567 * M_PI / 180.0;  // most raised
};

double wheel_reach_m(const ArmReachModel& m, double beta_rad);

struct ArmTarget {
  double beta_rad = 0.0;
  bool clamped = false;      // the wanted reach lies outside the stops
  double shortfall_m = 0.0;  // reach(beta_min) - wanted reach when clamped at the fold stop, else 0
};
// The beta whose reach is reach_m, clamped to [beta_min, beta_max].
ArmTarget arm_angle_for_reach(const ArmReachModel& m, double reach_m);
// The beta that clears an obstacle of height_m on a wall at r_wall_m with margin_m: reach =
// r_wall - height - margin.
ArmTarget arm_angle_for_clearance(const ArmReachModel& m, double r_wall_m, double height_m, double margin_m);

struct RescueParams {
  RescueMode mode = RescueMode::reactive;  // the paper's
  ArmReachModel arm;

  // --- reactive detection ---
  // Assumed: 5x the stabilizer's 2 deg tolerance (outside its noise band) and well inside the
  // +-25 deg from which the group's LQR converged (docs/background.md, related papers). The paper gives none.
  double deviation_threshold_rad = 10.0 * M_PI / 180.0;
  // Inferred: the wheel motor's current at the gearhead's continuous torque rating. The simulator
  // sets it from the robot file's wheel motor (sim/assets.cpp); this default is that rule for the
  // earlier motor (robots/smartcrawler_inconsistent_motor.yaml), the scale of the unit tests' currents.
  double current_threshold_A = 0.680;
  // Assumed: "while speed drops" = below half the reference; the stabilizer tracks the reference
  // closely on straights (docs/physics-findings.md section 3).
  double current_speed_drop_fraction = 0.5;
  // Assumed: below this reference the robot is holding station, where high currents are normal.
  double current_min_speed_reference_mps = 0.02;
  // Inferred: a 6 mm weld bead (the largest the common standards allow, docs/background.md, pipes and obstacles) folds the upper arm at
  // beta = 46.4 deg by 0.006 / (0.082 cos 46.4 deg) = 6.1 deg and is passed by the suspension; the
  // trigger sits above that.
  double arm_push_limit_rad = 8.0 * M_PI / 180.0;
  // Assumed: the baseline arm angle follows slow changes (a reducer crossed at creep speed takes
  // seconds) but not a strike (tens of milliseconds).
  double arm_baseline_time_constant_s = 0.5;
  // Assumed: three periods of a 100 Hz control loop; one noisy sample never activates.
  double detect_confirm_s = 0.03;
  // A stall the slip detector reports (RescueInput::stall) is a reactive condition too (trigger
  // slip): the wheels spin and the body stands, the signature of a wheel or the hull stopped by an
  // obstacle that neither loads the motors to the current threshold nor pushes an arm back (issue
  // 15's weld bead). Off by default (the scenario's rescue.slip_trigger).
  bool slip_trigger = false;

  // --- predictive detection ---
  // Inferred: the tallest step a wheel of r_w = 52 mm climbs by friction alone is
  // r_w (1 - cos(atan mu)) = 7.4 mm with the robot file's mu = 0.6; lower obstacles are left to it.
  double min_obstacle_height_m = 0.007;
  // Assumed: about six octree leaves of the clearance query's 5 mm default resolution, covering
  // odometry and query error; added to the distance covered while the arm moves.
  double predict_margin_m = 0.03;
  // Assumed: in predictive retract the robot keeps the speed it had at activation (the trigger
  // distance was computed for it), braking at predict_brake_mps2 so as to stand still
  // predict_standoff_m before the obstacle if the arm is late.
  double predict_standoff_m = 0.01;
  // Inferred: the phase machine's and the testbed's acceleration, 0.2 m/s^2.
  double predict_brake_mps2 = 0.2;
  // Assumed: same as the octree resolution: the wheel clears the obstacle's top by 5 mm.
  double clearance_margin_m = 0.005;
  // Assumed: reactive retractions (height unknown) retract by 20 mm, about the stroke the upper arm
  // has in the default stance (46.4 deg -> 27.7 deg is 21 mm); the clearance query's height is used
  // instead when it reports one for that wheel.
  double reactive_height_m = 0.02;

  // --- retract ---
  // Inferred: rescue motor no-load output 3.5 rad/s on a 5 mm spool winds 17.5 mm/s; the string's
  // moment arm about the pivot is about 40 mm (anchor 40 mm along the arm), so the arm folds at
  // about 0.44 rad/s; the spring's load (a few N on the string) barely slows it. Rounded down.
  double arm_retract_rate_rad_s = 0.4;
  double retract_tolerance_rad = 1.0 * M_PI / 180.0;  // assumed: the winch's dead-beat settling
  // Assumed: 1.3x the full fold range (50.9 deg) at 0.4 rad/s (2.2 s).
  double retract_timeout_s = 3.0;
  double tension_relax_rad = 1.0 * M_PI / 180.0;  // assumed: pay out one degree's worth of string
  double tension_release_fraction = 0.8;           // assumed: hysteresis on the tension limit
  // Per arm (arm 1 = upper), from the start of the retraction to the start of the extension.
  // Upper: inferred, 25% under the time in which a free robot tips once its upper arm is retracted
  // (docs/physics-findings.md section 1). Lower: assumed, a full-range retraction (2.2 s) plus a
  // predictive approach and a pass at 0.05 m/s over a short obstacle; a long deposit (a sediment bed)
  // exceeds it on purpose and ends in retries, since nobody has measured how the robot drives with a
  // lower arm held in.
  std::array<double, 3> max_retracted_time_s{0.15, 10.0, 10.0};

  // --- pass ---
  double pass_speed_mps = 0.05;  // assumed: the creep speed of the phase machine
  // Assumed: after the wheel's contact reaches the obstacle's leading edge, about one wheel radius
  // (52 mm) more before the tyre has rolled over its top; rounded up.
  double pass_distance_m = 0.06;
  double pass_stall_speed_fraction = 0.2;  // assumed
  double pass_stall_s = 1.0;               // assumed

  // --- extend / recover ---
  double extend_tolerance_rad = 2.0 * M_PI / 180.0;  // assumed
  // Assumed: paying the string back out over the full fold range (about 36 mm at 17.5 mm/s) takes 2 s.
  double extend_timeout_s = 3.0;
  double recover_angle_rad = 2.0 * M_PI / 180.0;  // the brief's +-2 deg (the group's settling band)
  double recover_rate_rad_s = 5.0 * M_PI / 180.0;  // assumed: a quarter of the stabilizer's 20 deg/s
  double recover_hold_s = 0.2;                     // assumed: as the phase machine's stopped hold
  // Inferred: the stabilizer tests' recovery criterion (settled within 5 s).
  double recover_timeout_s = 5.0;

  // --- failures ---
  int max_retries = 2;             // assumed: three attempts in all
  double backup_distance_m = 0.1;  // assumed: one wheel diameter (104 mm), off the obstacle's face
  double backup_speed_mps = 0.05;  // assumed: the creep speed
  double backup_timeout_s = 4.0;   // assumed: twice the 2 s the backup needs at that speed

  // Assumed: the upper arm is blamed for a deviation only when the tilt is within 30 deg of it.
  double upper_arm_sector_rad = 30.0 * M_PI / 180.0;

  // --- lifting the upper wheel and balancing on the lower two (opt-in; docs/controllers.md section 5) ---
  bool two_wheel_balance = false;
  // Arm 1's lift target is its fold stop; the retraction is complete within this tolerance of it.
  // Inferred: the string stretches under the spring's load (4.4 N / 5000 N/m = 0.88 mm over the
  // string's 37.4 mm moment arm at the fold stop, robot::string_moment_arm_m: 1.35 deg; as measured,
  // docs/physics-findings.md section 9), plus retract_tolerance_rad's 1 deg of settling.
  double lift_tolerance_rad = 2.5 * M_PI / 180.0;
  // Assumed: while the upper wheel is on the wall the wall sets its arm's angle (the lower arms rest
  // on their fold stops, so the body cannot move toward the crown); once the arm has folded this far
  // below its baseline, the wheel is off the wall.
  double lift_detect_rad = 0.5 * M_PI / 180.0;
  // Landing: the released string pays out at the winch's rate and the spring raises the arm behind
  // it, so the string stays taut until the wheel meets the wall, then goes slack. Assumed: a tension
  // below this, held landing_hold_s with the arm below its raised stop, is a landed wheel.
  double landing_tension_N = 0.5;
  double landing_hold_s = 0.1;  // assumed: as the hand-back of the balance tests
  // The upper arm's budget while the robot balances (replaces max_retracted_time_s[0]). Assumed: a
  // full fold (2.2 s) and a balanced pass of balanced_pass_distance_m at pass speed (4 s), twice.
  double balanced_max_retracted_time_s = 15.0;
  // Assumed: a reactive lift does not know the obstacle's length; two wheel diameters (0.2 m) of
  // body travel beyond the strike carry wheel 1 over a step or block up to that long; a longer one is
  // struck again after the landing (a new activation). Predictive passes also wait until the query
  // no longer reports the obstacle under the wheel.
  double balanced_pass_distance_m = 0.2;
};

// Throws std::logic_error (check) on non-positive rates/times/speeds, max_retries < 0, or stops out
// of order.
void validate(const RescueParams& p);

struct WheelClearance {
  bool obstacle_ahead = false;  // false: nothing reported (or no query)
  double distance_m = std::numeric_limits<double>::infinity();  // wheel contact to the obstacle's
                                                                // leading edge along the axis; <= 0
                                                                // once the wheel is over it
  double height_m = 0.0;  // radially inward from the wall, in this wheel's track
  // The hazard is a gap in the wall (a tee's opening across this wheel's track, from the pipe map)
  // rather than something rising from it; height_m is 0. Only a balanced lift has a remedy for it:
  // a lifted, balanced wheel 1 is carried over the gap (two_wheel_balance); a lower arm already
  // rests on its fold stop, and the upper arm's 0.15 s budget without the balancer is far shorter
  // than a gap, so for them a gap is not acted on.
  bool wall_gap = false;
};

struct RescueInput {
  double t_s = 0.0;
  double s_est_m = 0.0;
  double v_est_mps = 0.0;
  double speed_reference_mps = 0.0;  // the phase machine's, for "speed drops"
  double pitch_rad = 0.0, yaw_rad = 0.0;  // Euler 1-2-3 of R_PB (roll does not enter)
  double pitch_rate_rad_s = 0.0, yaw_rate_rad_s = 0.0;
  // Commanded attitude (e.g. during a tee rotation): deviations are pitch - pitch_ref, yaw - yaw_ref.
  double pitch_ref_rad = 0.0, yaw_ref_rad = 0.0;
  std::array<double, 3> wheel_current_A{};
  std::array<double, 3> arm_angle_rad{};
  std::array<double, 3> string_tension_N{};
  std::array<double, 3> string_tension_limit_N{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity()};
  std::array<WheelClearance, 3> clearance{};
  // The slip detector's (control/slip_detector.hpp) of this step: a stall in force, and which wheels
  // are slipping (the arms a slip trigger retracts; all three when none is named).
  bool stall = false;
  std::array<bool, 3> wheel_slipping{};
};

struct RescueEvent {
  double t_s = 0.0;
  double s_m = 0.0;
  std::array<bool, 3> arms{};
  RescueTrigger trigger = RescueTrigger::none;
  int attempt = 1;                     // 1 = the activation, 2.. = retries
  std::array<double, 3> target_beta_rad{};  // for the affected arms
  std::array<double, 3> shortfall_m{};      // clearance the stops could not give
};

struct RescueState {
  RescueStateKind kind = RescueStateKind::idle;
  bool initialized = false;
  double t_prev_s = 0.0;
  std::array<double, 3> beta_baseline_rad{};
  double state_since_s = 0.0;
  double detect_since_s = std::numeric_limits<double>::quiet_NaN();
  RescueTrigger trigger = RescueTrigger::none;
  std::array<bool, 3> arms{};
  std::array<double, 3> beta_target_rad{};
  std::array<double, 3> shortfall_m{};
  std::array<double, 3> retract_started_s{};  // per affected arm
  std::array<bool, 3> tension_relaxed{};
  double s_pass_end_m = 0.0;
  double s_failure_m = 0.0;
  double v_plan_mps = 0.0;  // predictive: the speed at activation (at least pass_speed)
  double slow_since_s = std::numeric_limits<double>::quiet_NaN();
  double settled_since_s = std::numeric_limits<double>::quiet_NaN();
  bool failure_pending = false;  // an aborted retraction: fail when the extension ends
  int failed_attempts = 0;
  int activations = 0;
  bool balancing = false;  // two_wheel_balance: wheel 1 is off the wall, the balancer drives
  bool pre_lift_backup = false;  // a reactive lift of wheel 1 backs off before it retracts
  double landed_since_s = std::numeric_limits<double>::quiet_NaN();
};

struct RescueOutput {
  bool active = false;
  RescueStateKind state = RescueStateKind::idle;
  std::array<std::optional<double>, 3> arm_target_rad{};  // none = string released
  std::optional<double> speed_override_mps;
  int activations = 0;
  std::optional<RescueEvent> event;  // set on each activation and retry
  RescueOutcome outcome = RescueOutcome::none;  // recovered on the step back to idle; stuck
  // two_wheel_balance: drive the lower wheels with the two-wheel balancer this step (the loop holds
  // wheel 1's rim at the robot's speed, sim/decide.cpp); balance_started / balance_ended mark the steps
  // it begins and ends (integrators reset).
  bool balance_two_wheels = false;
  bool balance_started = false, balance_ended = false;
};

struct RescueStep {
  RescueState state;
  RescueOutput output;
};

// One control step: (params, state, input) -> (state, output). Pure. Time must not go backwards.
RescueStep rescue_step(const RescueParams& p, const RescueState& state, const RescueInput& in);

// The arm blamed for an attitude deviation (0-based), docs/controllers.md section 5 ("Which arm").
// Returns -1 when there is no tilt.
int arm_for_deviation(const RescueParams& p, double pitch_rad, double yaw_rad);

// two_wheel_balance: arm 1's target in a balanced lift, its fold stop beta_min.
double lift_angle_rad(const RescueParams& p);

// Distance ahead of a wheel at which a predicted obstacle triggers: predict_margin + max(v, 0) *
// (beta_now - beta_target) / arm_retract_rate, i.e. the arm finishes retracting a margin before the
// strike at the current speed.
double predictive_trigger_distance_m(const RescueParams& p, double v_mps, double beta_now_rad, double beta_target_rad);

}  // namespace inpipe::control
