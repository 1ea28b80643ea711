#pragma once
// Arc-length odometry from the three wheel encoders, and a synthetic encoder that turns a known
// motion into encoder readings (noise, quantization and a per-wheel slip hook) for tests and for a
// simulation that does not read encoder joints. No physics: kinematics only.
//
// Kinematics (docs/background.md, the robot's mechanics): rolling without slip, wheel i at
// mu_i = 2 pi/3 (i - 1) about the body x axis (arm 1 at mu = 0, toward body y) obeys
//   r_w omega_i = v + r_c (omega_y sin mu_i - omega_z cos mu_i),
// v = forward speed of the axis point in the wheels' contact plane, omega_y / omega_z = body pitch /
// yaw rates (body frame, as the stabilizer's pitch about y and yaw about z), r_c = contact radius.
// Over one period each wheel therefore gives its own estimate of the axis' travel
//   ds_i = r_w dtheta_i - r_c (omega_y sin mu_i - omega_z cos mu_i) dt.
// Because sum sin mu_i = sum cos mu_i = 0 the plain mean of r_w dtheta_i is the axis' travel whatever
// the rates; the rate term only matters for comparing wheels (in a bend the outer wheel rolls
// r_c / R_b farther, 31% in a 1.5D bend of a 14 in pipe: without the correction an outlier rule
// would reject it). Rates that are not measured can be given as 0; then keep the outlier tolerance
// above r_c / R_b or use the mean.
//
// What odometry cannot see (document for every consumer of s_est):
//  - slip that all three wheels share (the whole robot sliding back in the flow while the wheels
//    turn, or creep under traction): every ds_i carries it, and no combination of them removes it;
//  - a wrong wheel radius (tyre compression, wear): a common scale error on s;
//  - two wheels slipping alike: the median is then a slipping wheel and the good one is rejected;
//  - slip slower than the per-period tolerance (slip_speed_tolerance_mps): it is averaged in;
//  - a wheel that has lost the wall (e.g. over a tee opening) and spins at the commanded rate is
//    only rejected when its rate disagrees with the other two.
// With the plain mean, reading noise does not accumulate: s is a telescoping sum of readings, so its
// error after any number of steps is r_w / 3 * sum_i (n_i,now - n_i,first). A rejected wheel breaks
// that telescoping for the steps it is rejected.
#include <array>
#include <cstdint>

#include "inpipe/core/rng.hpp"

namespace inpipe::control {

enum class OdometryCombine {
  mean,            // mean of the three ds_i (exact for pure rolling, blind to slip)
  median,          // median of the three (robust to one slipping wheel; its noise does not telescope)
  reject_outlier,  // mean of the wheels within tolerance of the median (default)
};

struct OdometryParams {
  // Inferred (robots/smartcrawler.yaml: Fig. 6's 0.11 N m at rest with 6.3 N of drag, r_w = 3 tau / F_D).
  double wheel_radius_m = 0.052;
  // Assumed: the contact ring radius of the control tests' 14 in parameter set (about the pipe's inner
  // radius). Only used to remove the rate term; irrelevant when the rates are zero.
  double contact_radius_m = 0.17;
  OdometryCombine combine = OdometryCombine::reject_outlier;
  // reject_outlier: wheel i is rejected when |ds_i - median| > tolerance, with
  //   tolerance = slip_speed_tolerance_mps * dt + quantum_tolerance_m + relative_tolerance * |median|.
  // Assumed: half of the 0.1 m/s rim-speed excess that the testbed's monitor calls slip
  // (docs/physics-findings.md section 3).
  double slip_speed_tolerance_mps = 0.05;
  // Assumed: two counts of an assumed 1000-count encoder on the 52 mm wheel (2 * 2 pi * 0.052 / 1000
  // = 0.65 mm), so quantization alone never rejects a wheel.
  double quantum_tolerance_m = 0.00065;
  // Assumed: 5% of the step absorbs an error of the contact radius in the rate correction (arm angles
  // change r_c by a few percent) and unmeasured rates of a few degrees per second.
  double relative_tolerance = 0.05;
};

// Throws std::logic_error (core/error.hpp check) on non-positive radii or negative tolerances.
void validate(const OdometryParams& p);

struct OdometryState {
  bool initialized = false;
  double t_prev_s = 0.0;
  std::array<double, 3> theta_prev_rad{};
  double s_m = 0.0;    // the estimate; starts at the value the caller puts here
  double v_mps = 0.0;  // ds / dt of the last step
  std::array<std::int64_t, 3> rejected_steps{};  // how often each wheel was left out
};

struct OdometryInput {
  double t_s = 0.0;
  std::array<double, 3> encoder_angle_rad{};  // cumulative readings, + = rolling forward
  double pitch_rate_rad_s = 0.0;              // body y; 0 if not measured
  double yaw_rate_rad_s = 0.0;                // body z; 0 if not measured
  // Wheels the controller holds off the wall (the rescue's balanced lift of wheel 1): their
  // encoders say nothing about the travel and are left out; the others are combined by their mean
  // (with a wheel left out there is no median to test the rest against).
  std::array<bool, 3> off_wall{};
};

struct OdometryOutput {
  double s_est_m = 0.0;
  double v_est_mps = 0.0;
  std::array<double, 3> wheel_travel_m{};  // ds_i of this step (rate-corrected)
  std::array<bool, 3> used{true, true, true};
};

struct OdometryStep {
  OdometryState state;
  OdometryOutput output;
};

// One step. The first call only latches the readings (s unchanged, v = 0). Later calls need
// t_s > the previous t_s (check). Pure: no hidden state.
OdometryStep odometry_step(const OdometryParams& p, const OdometryState& state, const OdometryInput& in);

// The combination rule on its own: travel of the axis from three per-wheel travels (m); `used` says
// which entered the result. tolerance_m is only read by reject_outlier.
double combine_wheel_travel(OdometryCombine rule, const std::array<double, 3>& ds_m, double tolerance_m,
                            std::array<bool, 3>* used);

// ---------------------------------------------------------------------------------------------------
// Synthetic encoders: the readings a known motion produces.
//   true angle_i += (ds + r_c (omega_y sin mu_i - omega_z cos mu_i) dt) / r_w * (1 + slip_i)
//   reading_i = quantize(true angle_i + N(0, noise_stddev_rad))
// slip_i is the slip hook: whatever models slip (a test script, a traction model) fills it in per
// step; 0 = pure rolling, +0.5 = the wheel turns 50% more than it rolls (spinning), -1 = locked.
struct EncoderModelParams {
  double wheel_radius_m = 0.052;     // as OdometryParams (inferred)
  double contact_radius_m = 0.17;    // as OdometryParams (assumed)
  double noise_stddev_rad = 0.0;     // per reading, independent; 0 = none (then no Rng draw is made)
  int counts_per_rev = 0;            // quantization (floor to a count); 0 = none
};

struct EncoderModelState {
  std::array<double, 3> true_angle_rad{};
};

struct EncoderModelInput {
  double axis_travel_m = 0.0;  // ds of the axis point this step
  double dt_s = 0.0;
  double pitch_rate_rad_s = 0.0;
  double yaw_rate_rad_s = 0.0;
  std::array<double, 3> slip_ratio{};
};

struct EncoderModelStep {
  EncoderModelState state;
  std::array<double, 3> reading_rad{};
};

// Readings of the current (already advanced) true angles without moving: for the first sample.
std::array<double, 3> encoder_readings(const EncoderModelParams& p, const EncoderModelState& state, Rng& rng);
// Advances the true angles by the input's motion, then reads. Deterministic given rng's state.
EncoderModelStep encoder_step(const EncoderModelParams& p, const EncoderModelState& state,
                              const EncoderModelInput& in, Rng& rng);

}  // namespace inpipe::control
