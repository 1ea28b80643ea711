#pragma once
// Wheel slip and stall from the robot's own sensors: the three wheel encoders, the IMU (body rates,
// specific force, attitude) and the sign of each wheel's motor torque. No physics, no map.
//
// What it estimates
//   w_i   each wheel's rim speed less the rate term (w x p_i)_x of its contact p_i (odometry.hpp;
//         localization.hpp on where p_i is measured from), so the speed of the centreline under a
//         turning body, smoothed twice: a first-order low-pass for gross slip (wheel_speed_fast_s)
//         and a second-order one for creep (two stages of wheel_speed_slow_s / 2: a first-order
//         low-pass keeps a sawtooth of a count's size over its time constant, about a millimetre
//         per second at 0.25 s, which would make a wheel at the creep gate flicker in and out);
//   v_b   the body's forward speed: the IMU's forward acceleration a = f_x + (R_WB^T g_W)_x
//         (specific force f = R_BW (a_W - g_W) on body x, gravity put back with the measured
//         attitude) less an estimated bias b, integrated, and pulled toward the reference wheel's
//         speed while that wheel is not slipping grossly: a complementary filter with a
//         proportional-integral anchor, e = w_ref - v_b (both through the fast low-pass),
//           v_b += (a - b) dt + clamp(e, +-anchor_gate) dt / body_speed_anchor_s,
//           b -= e dt / (body_speed_anchor_s accel_bias_time_s) while |e| <= anchor_gate,
//         so the IMU carries the short term, the wheels the long term, and a constant accelerometer
//         bias (or a constant error of the attitude's gravity removal on a slope) is learnt while
//         the wheels are trusted and stays removed while they are not (a stall).
// The reference wheel is the one that can be slipping least. A wheel whose motor drives
// (torque > 0) can only turn faster than it rolls; a braking one (torque < 0) only slower. So among
// the wheels on the wall the reference is the slowest of the driving wheels when every wheel
// drives, the fastest when every wheel brakes, and the median otherwise (slow speeds). The two
// lower wheels of the V stance carry most of the traction and creep more than the upper one: a
// plain median would then follow a creeping wheel (odometry.hpp's "two wheels slipping alike").
//
// Per wheel, every step (excess e_i = w_i - v_b, each with the low-pass of its own speed):
//   gross  |e_fast_i| > slip_speed_mps + slip_relative * |v_b|
//   creep  |w_slow_i - w_slow_ref| > trust_speed_mps + trust_relative * |w_slow_ref| (against the
//          reference wheel, not v_b, so that an error of the IMU's speed cannot make a rolling wheel
//          look like a creeping one); it ends below half of that
//   trusted (for odometry) = on the wall, not gross, not creep, not slipping; with no reference
//          (every wheel gross or slipping) no wheel is trusted. Decided on the speeds up to the
//          previous step and applied to this step's readings: a reading must not decide whether it
//          is counted (a count raises the wheel's speed; trusting on it would drop counts at the
//          gate's edge and bias the odometry low by a count per crossing)
//   slipping: gross held slip_hold_s -> a SlipEvent; cleared after release_hold_s without gross
//             (the wheel's slow low-pass then restarts from its fast one, which has forgotten the slip).
// Stall ("wheels that spin without progress"): it begins when every wheel on the wall is slipping
// while |v_b| < stall_body_speed_mps, and lasts while every wheel on the wall is slipping. A
// SlipEvent of kind stall marks its start; t_start_s is when the first of those wheels began to
// exceed the gate.
// Detection latency for a wheel that spins up at a rate A (m/s^2 of rim speed): about the time to
// reach the gate, plus the low-pass's lag (wheel_speed_fast_s), plus slip_hold_s.
//
// What it cannot see
//  - slip that every wheel shares while the body's speed estimate follows them: once all wheels
//    creep alike by less than the creep gate the reference is a creeping wheel, and the IMU pulls
//    toward it within body_speed_anchor_s. Gross slip (fast spin-up) is seen, slow common creep is not;
//  - a steady skid with every wheel stopped after the lock-in release below (a robot sliding back at
//    constant speed with its wheels locked shows no acceleration);
//  - slip at a wheel whose motor torque is ~0: its sign is taken as driving.
// Lock-in release: with no wheel trusted, v_b is the IMU's alone and drifts with the accelerometer's
// bias; when every wheel on the wall has been nearly stopped (|w| < slip_speed_mps) for
// release_hold_s, the body is taken as stopped with them (v_b = their mean) and the slips end.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <vector>

namespace inpipe::control {

// "No time yet" in the state's timers.
inline constexpr double kSlipNoTime_s = std::numeric_limits<double>::quiet_NaN();

struct SlipParams {
  // Inferred (robots/smartcrawler.yaml: r_w = 3 tau / F_D from Fig. 6), as OdometryParams.
  double wheel_radius_m = 0.052;
  // Assumed, as OdometryParams: the contact ring radius of a 14 in pipe; only the rate term uses it,
  // and only when the input gives no contacts.
  double contact_radius_m = 0.17;
  // Assumed: 50 ms averages a 1000-count encoder's 6.3 mrad count (0.33 mm of rim) to a few mm/s and
  // is shorter than the stabilizer's 0.065 s half-decay time, so a spin-up is seen as it happens.
  double wheel_speed_fast_s = 0.05;
  // Assumed: creep is slow; over 1 s (two stages of 0.5 s) a 1000-count encoder's count ripple is far
  // below the creep gate at every speed the robot drives.
  double wheel_speed_slow_s = 1.0;
  // Assumed: the IMU is trusted for half a second: an accelerometer bias of 0.01 m/s^2 then moves v_b
  // by 5 mm/s at most while the wheels anchor it.
  double body_speed_anchor_s = 0.5;
  // Assumed: the bias integrator's time; with the anchor and the fast low-pass the loop keeps about
  // 70 deg of phase margin, and a bias is learnt within a few seconds of driving or standing.
  double accel_bias_time_s = 2.0;
  // Assumed: 2 cm/s, about three times the fast low-pass's count ripple at 1000 counts per turn; a
  // wheel that starts to spin pulls v_b at most this much per anchor time constant.
  double anchor_gate_mps = 0.02;
  // Gross slip gate. Assumed: half of the 0.1 m/s rim-speed excess that the testbed's monitor calls
  // slip (docs/physics-findings.md section 3), as OdometryParams::slip_speed_tolerance_mps, plus a
  // quarter of the speed (a wheel turning 25 % faster than the body is not rolling).
  double slip_speed_mps = 0.05;
  double slip_relative = 0.25;
  // Creep gate against the reference wheel (a wheel left out of odometry without an event). Assumed:
  // the V stance's lower wheels run near their friction limit while the upper one carries little
  // traction (docs/physics-findings.md section 3), so they creep by a fraction of a per cent to a
  // per cent more than it; a gate of 0.5 mm/s plus 0.25 % of the speed leaves them out and keeps
  // wheels that roll alike. It needs the contacts (SlipInput::contact_yz_m) in bends: without them
  // the rate term's error is larger than the gate and wheels drop out for it.
  double trust_speed_mps = 0.0005;
  double trust_relative = 0.0025;
  // Assumed: 0.1 s of gross excess makes a slip (noise never holds that long); 0.2 s without it ends
  // one. Together with the fast low-pass a spin-up is reported well within the 0.5 s issue 15 asks.
  double slip_hold_s = 0.1;
  double release_hold_s = 0.2;
  // Assumed: a body slower than 2 cm/s with every wheel slipping makes no progress (the monitor's
  // stuck rule asks for 2 cm in 5 s; this is the instantaneous counterpart).
  double stall_body_speed_mps = 0.02;
  // The testbed's world: y up (network_spec.hpp), g = 9.81 m/s^2.
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, -9.81, 0.0);
};

// Throws std::logic_error (check) on non-positive radii or time constants, or negative gates.
void validate(const SlipParams& p);

enum class SlipKind {
  spin,   // one wheel turns faster than the body moves (driving) / slower (braking)
  stall,  // every wheel on the wall slips and the body makes no progress
};
const char* to_string(SlipKind k);

struct SlipEvent {
  SlipKind kind = SlipKind::spin;
  int wheel = -1;              // 0-based for spin; -1 for stall
  double t_start_s = 0.0;      // when the excess first passed the gross gate (this episode)
  double t_detected_s = 0.0;   // when the event was raised
  double excess_mps = 0.0;     // w_i - v_b (fast) at detection; for stall the largest of the wheels'
  double body_speed_mps = 0.0; // v_b at detection
};

struct SlipInput {
  double t_s = 0.0;
  std::array<double, 3> encoder_angle_rad{};  // cumulative, + = rolling forward
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();  // gyro: body rates (x roll, y pitch, z yaw)
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();   // accelerometer: specific force, body frame
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();   // measured attitude (body to world)
  std::array<double, 3> wheel_torque_Nm{};    // commanded or measured (current); only the sign is read
  std::array<bool, 3> off_wall{};             // wheels held off the wall (rescue lift): ignored
  // Each wheel's contact in the body's y-z plane, measured from the route's centreline (from the arm
  // encoders and the arm geometry); none: r_c at mu_i. See LocalizationInput::contact_yz_m.
  std::optional<std::array<Eigen::Vector2d, 3>> contact_yz_m;
};

struct SlipState {
  bool initialized = false;
  double t_prev_s = 0.0;
  std::array<double, 3> theta_prev_rad{};
  std::array<double, 3> w_fast_mps{}, w_slow1_mps{}, w_slow_mps{};  // slow: two stages
  double v_body_mps = 0.0;  // v_b, starts at the caller's value (0: the robot starts at rest)
  double v_body_fast_mps = 0.0, v_body_slow1_mps = 0.0, v_body_slow_mps = 0.0;
  double accel_bias_mps2 = 0.0;  // b
  std::array<bool, 3> slipping{};
  // Gross excess started (NaN = not over); a slipping wheel's excess ended; the lock-in release timer.
  std::array<double, 3> over_since_s{kSlipNoTime_s, kSlipNoTime_s, kSlipNoTime_s};
  std::array<double, 3> clear_since_s{kSlipNoTime_s, kSlipNoTime_s, kSlipNoTime_s};
  std::array<double, 3> slip_started_s{kSlipNoTime_s, kSlipNoTime_s, kSlipNoTime_s};  // of the current slip
  double stopped_since_s = kSlipNoTime_s;
  bool stalled = false;
  std::array<bool, 3> trusted_next{};  // the trust decided last step, for this step's readings
  std::array<bool, 3> creeping{};
  int events = 0;  // how many SlipEvents so far
};

struct SlipOutput {
  std::array<double, 3> wheel_speed_mps{};  // w_i (fast)
  double body_speed_mps = 0.0;              // v_b
  double accel_bias_mps2 = 0.0;             // b
  std::array<double, 3> excess_mps{};       // w_i - v_b (fast)
  std::array<bool, 3> trusted{};
  std::array<bool, 3> slipping{};
  bool stall = false;
  int reference_wheel = -1;  // the wheel v_b is anchored to this step (-1: none)
  std::vector<SlipEvent> events;  // raised this step (spins in wheel order, then a stall)
};

struct SlipStep {
  SlipState state;
  SlipOutput output;
};

// One step. The first call only latches the readings (speeds 0). Later calls need t_s > the
// previous t_s (check). Pure.
SlipStep slip_step(const SlipParams& p, const SlipState& state, const SlipInput& in);

// The body's forward acceleration from the IMU: f_x + (R_WB^T g_W)_x (m/s^2).
double forward_acceleration_mps2(const Eigen::Vector3d& f_B_mps2, const Eigen::Matrix3d& R_WB,
                                 const Eigen::Vector3d& gravity_W);

}  // namespace inpipe::control
