#pragma once
// A made-up drive along an AnalyticRoute for the localization and slip tests: the true arc length
// follows a speed plan, the body's attitude is the route frame with a small deviation, and the
// sensors read that motion with noise:
//   attitude  R_WB = R_WP(s) Ry(pitch_dev) Rz(yaw_dev), with pitch/yaw_dev = amplitude sin(...) and,
//             inside a bend, a lag of lag_rad back about the bend's axis (the body turns late);
//             closed_loop: R_WP at the localizer's previous estimate instead of the true s;
//   gyro      the body rate that moves R_WB from one step to the next, plus white noise;
//   accel     f_B = R_WB^T (a_W - g_W), a_W = dv/dt t_W + v^2 kappa n_W, plus noise and a bias on x;
//   encoders  the rolling kinematics (a contact p moves along body x at the centreline's speed plus
//             (w x p)_x; odometry.hpp) with a slip ratio per wheel, plus a spin rate
//             added to the wheels during a stall, read by control::encoder_readings (noise, counts).
// Every step runs the slip detector, the localizer (and the same localizer without map updates)
// and plain odometry on the same readings, and records what the tests check.
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "analytic_route.hpp"
#include "inpipe/control/localization.hpp"
#include "inpipe/control/odometry.hpp"
#include "inpipe/control/slip_detector.hpp"
#include "inpipe/core/rng.hpp"

namespace inpipe::control::testing {

// The localizer's defaults with the map update on (the open-loop drives here set the attitude from
// the true s, the case the update is for).
inline LocalizationParams with_map_update() {
  LocalizationParams p;
  p.map_update = true;
  return p;
}

struct DriveSpec {
  double dt_s = 0.001;
  double s0_m = 0.5;
  double s_end_m = 1.0;         // stop when the truth gets here
  double t_max_s = 1.0e9;       // or at this time
  double cruise_mps = 0.1;
  double turn_mps = 0.05;       // inside features, as the phase machine crosses them
  double accel_mps2 = 0.2;
  double settle_s = 0.5;        // standing still first
  std::array<double, 3> slip_ratio{};  // wheels turn (1 + slip) times their rolling angle
  // Per-wheel slip over time (overrides slip_ratio when set).
  std::function<std::array<double, 3>(double t_s)> slip_at;
  double deviation_rad = 0.0;   // amplitude of the pitch and yaw deviation
  double lag_rad = 0.0;         // inside bends
  bool closed_loop = false;
  // Stall: from stall_t_s the body stops (decelerating at stall_decel) and every wheel's spin rate
  // ramps up at stall_spin_accel to stall_spin_rad_s (rim), the body staying put.
  double stall_t_s = -1.0;
  double stall_decel_mps2 = 4.0;
  double stall_spin_rad_s = 23.0;
  double stall_spin_accel_rad_s2 = 50.0;
  // Sensors.
  double encoder_noise_rad = 0.1 * M_PI / 180.0;
  int encoder_counts = 1000;
  double attitude_noise_rad = 0.05 * M_PI / 180.0;
  double gyro_noise_rad_s = 0.2 * M_PI / 180.0;
  double accel_noise_mps2 = 0.02;
  double accel_bias_mps2 = 0.0;
  double contact_radius_m = 0.17;
  // The wheels' true contacts in the body's y-z plane from the centreline (none: contact_radius_m
  // at mu_i); give_contacts passes them to the modules.
  std::optional<std::array<Eigen::Vector2d, 3>> contacts;
  bool give_contacts = false;
  std::uint64_t seed = 1;
  LocalizationParams loc = with_map_update();
  SlipParams slip;
  double sigma_s0_m = 0.005;
};

struct DriveSample {
  double t_s, s_m, s_est_m, sigma_m, s_nomap_m, s_odometry_m;
  std::array<bool, 3> trusted, slipping;
  bool imu_only, stall;
};

struct DriveResult {
  std::vector<DriveSample> samples;
  std::vector<SlipEvent> slip_events;
  std::vector<MapCorrection> corrections;
  LocalizationState final_state;
  // The sample where the truth first reaches s (the last one if never).
  const DriveSample& at_s(double s_m) const {
    for (const DriveSample& d : samples)
      if (d.s_m >= s_m) return d;
    return samples.back();
  }
  const DriveSample& at_t(double t_s) const {
    for (const DriveSample& d : samples)
      if (d.t_s >= t_s) return d;
    return samples.back();
  }
};

inline bool inside_turn(const AnalyticRoute& r, double s) {
  for (const RouteFeature& f : r.features())
    if (f.changes_direction && s >= f.s_begin_m && s <= f.s_end_m) return true;
  return false;
}
inline bool inside_feature(const AnalyticRoute& r, double s) {
  for (const RouteFeature& f : r.features())
    if (s >= f.s_begin_m - 0.05 && s <= f.s_end_m) return true;
  return false;
}

inline Eigen::Matrix3d small_rotation(const Eigen::Vector3d& v) {
  const double a = v.norm();
  return a > 0.0 ? Eigen::AngleAxisd(a, v / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

// The body's attitude at time t with the route frame taken at s_att: the deviation (and the lag
// inside bends) of the header.
inline Eigen::Matrix3d body_attitude(const AnalyticRoute& route, const DriveSpec& d, double t, double s_att) {
  Eigen::Matrix3d R_dev = (Eigen::AngleAxisd(d.deviation_rad * std::sin(2.0 * M_PI * t / 3.0), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(d.deviation_rad * std::sin(2.0 * M_PI * t / 4.1 + 1.0), Eigen::Vector3d::UnitZ()))
                              .toRotationMatrix();
  if (d.lag_rad != 0.0 && inside_turn(route, s_att))
    R_dev = Eigen::AngleAxisd(-d.lag_rad, route.turn_axis_P(s_att)).toRotationMatrix() * R_dev;
  return route.R_WP(s_att) * R_dev;
}

struct Imu {
  Eigen::Vector3d f_B, gyro;
  Eigen::Matrix3d R_WB;
};

// What the IMU reads for the true attitude R_WB, body rate w_B and the motion (s, v, dv/dt) along
// the route: specific force, gyro, attitude, each with its noise (and the accelerometer's bias on x).
inline Imu imu_readings(const AnalyticRoute& route, const DriveSpec& d, Rng& rng, const Eigen::Matrix3d& R_WB,
                        const Eigen::Vector3d& w_B, double s, double v, double vdot) {
  const Eigen::Vector3d a_W = vdot * route.R_WP(s).col(0) + v * v * route.curvature_per_m(s) * route.toward_centre_W(s);
  Imu m;
  m.f_B = R_WB.transpose() * (a_W - d.slip.gravity_W);
  m.f_B += Eigen::Vector3d(rng.normal(0.0, d.accel_noise_mps2) + d.accel_bias_mps2, rng.normal(0.0, d.accel_noise_mps2),
                           rng.normal(0.0, d.accel_noise_mps2));
  m.gyro = w_B + Eigen::Vector3d(rng.normal(0.0, d.gyro_noise_rad_s), rng.normal(0.0, d.gyro_noise_rad_s),
                                 rng.normal(0.0, d.gyro_noise_rad_s));
  m.R_WB = R_WB * small_rotation(Eigen::Vector3d(rng.normal(0.0, d.attitude_noise_rad), rng.normal(0.0, d.attitude_noise_rad),
                                                 rng.normal(0.0, d.attitude_noise_rad)));
  return m;
}

inline DriveResult drive(const AnalyticRoute& route, const DriveSpec& d) {
  DriveResult res;
  Rng rng(d.seed);
  Rng enc_rng(d.seed + 1000);
  EncoderModelParams enc;
  enc.wheel_radius_m = d.loc.wheel_radius_m;
  enc.contact_radius_m = d.contact_radius_m;
  enc.noise_stddev_rad = d.encoder_noise_rad;
  enc.counts_per_rev = d.encoder_counts;
  EncoderModelState wheels;
  constexpr double kMu[3] = {0.0, 2.0 * M_PI / 3.0, 4.0 * M_PI / 3.0};

  SlipState slip_state;
  LocalizationParams nomap_params = d.loc;
  nomap_params.map_update = false;
  LocalizationState loc = initial_localization(d.loc, d.s0_m, d.sigma_s0_m);
  LocalizationState nomap = initial_localization(nomap_params, d.s0_m, d.sigma_s0_m);
  OdometryParams odo_params;
  odo_params.wheel_radius_m = d.loc.wheel_radius_m;
  odo_params.contact_radius_m = d.contact_radius_m;
  OdometryState odo;
  odo.s_m = d.s0_m;

  double s = d.s0_m, v = 0.0, v_prev = 0.0, s_est_prev = d.s0_m, spin = 0.0;
  bool was_stalled = false;
  Eigen::Matrix3d R_prev = Eigen::Matrix3d::Identity();
  for (long k = 0;; ++k) {
    const double t = k * d.dt_s;
    // Truth: speed plan (or the stall), arc length.
    const bool stalled = d.stall_t_s >= 0.0 && t >= d.stall_t_s;
    double target = t < d.settle_s ? 0.0 : (inside_feature(route, s) ? d.turn_mps : d.cruise_mps);
    if (stalled) target = 0.0;
    const double a_lim = stalled ? d.stall_decel_mps2 : d.accel_mps2;
    if (k > 0) v += std::clamp(target - v, -a_lim * d.dt_s, a_lim * d.dt_s);
    const double ds = k > 0 ? v * d.dt_s : 0.0;
    s = std::min(s + ds, route.length_m());
    if (stalled && !was_stalled) spin = v / d.loc.wheel_radius_m;  // the wheels keep turning as the body stops
    was_stalled = stalled;
    if (stalled) spin = std::min(d.stall_spin_rad_s, spin + d.stall_spin_accel_rad_s2 * d.dt_s);

    // Attitude: the route frame (at the truth, or at the estimate) with the deviation.
    const Eigen::Matrix3d R_WB = body_attitude(route, d, t, d.closed_loop ? s_est_prev : s);
    Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
    if (k > 0) {
      const Eigen::AngleAxisd rel(R_prev.transpose() * R_WB);
      w_B = rel.axis() * rel.angle() / d.dt_s;
    }
    R_prev = R_WB;

    // Encoders: rolling kinematics with slip, plus the stall's spin.
    std::array<double, 3> slip = d.slip_at ? d.slip_at(t) : d.slip_ratio;
    if (k > 0) {
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d p = d.contacts ? (*d.contacts)[i]
                                             : Eigen::Vector2d(d.contact_radius_m * std::cos(kMu[i]), d.contact_radius_m * std::sin(kMu[i]));
        const double rate = w_B.y() * p.y() - w_B.z() * p.x();  // (w x p)_x
        const double roll_rad = (ds + rate * d.dt_s) / enc.wheel_radius_m * (1.0 + slip[i]);
        const double extra = stalled ? std::max(0.0, spin - v / enc.wheel_radius_m) * d.dt_s : 0.0;
        wheels.true_angle_rad[i] += roll_rad + extra;
      }
    }
    const std::array<double, 3> reading = encoder_readings(enc, wheels, enc_rng);

    // IMU.
    const double vdot = k > 0 ? (v - v_prev) / d.dt_s : 0.0;
    v_prev = v;
    const Imu imu = imu_readings(route, d, rng, R_WB, w_B, s, v, vdot);
    const Eigen::Vector3d &f_B = imu.f_B, &gyro = imu.gyro;
    const Eigen::Matrix3d& R_meas = imu.R_WB;

    // The modules under test.
    SlipInput sin;
    sin.t_s = t;
    sin.encoder_angle_rad = reading;
    sin.w_B_rad_s = gyro;
    sin.f_B_mps2 = f_B;
    sin.R_WB = R_meas;
    sin.wheel_torque_Nm = {0.1, 0.1, 0.1};  // driving
    if (d.give_contacts) sin.contact_yz_m = d.contacts;
    const SlipStep ss = slip_step(d.slip, slip_state, sin);
    slip_state = ss.state;
    for (const SlipEvent& e : ss.output.events) res.slip_events.push_back(e);
    LocalizationInput lin;
    lin.t_s = t;
    lin.encoder_angle_rad = reading;
    lin.w_B_rad_s = gyro;
    lin.R_WB = R_meas;
    lin.wheel_trusted = ss.output.trusted;
    lin.body_speed_mps = ss.output.body_speed_mps;
    if (d.give_contacts) lin.contact_yz_m = d.contacts;
    const LocalizationStep ls = localization_step(d.loc, loc, lin, route);
    loc = ls.state;
    if (ls.output.correction) res.corrections.push_back(*ls.output.correction);
    const LocalizationStep ln = localization_step(nomap_params, nomap, lin, route);
    nomap = ln.state;
    OdometryInput oin;
    oin.t_s = t;
    oin.encoder_angle_rad = reading;
    oin.pitch_rate_rad_s = gyro.y();
    oin.yaw_rate_rad_s = gyro.z();
    odo = odometry_step(odo_params, odo, oin).state;
    s_est_prev = ls.output.s_est_m;

    res.samples.push_back({t, s, ls.output.s_est_m, ls.output.sigma_s_m, ln.output.s_est_m, odo.s_m, ss.output.trusted,
                           ss.output.slipping, ls.output.imu_only, ss.output.stall});
    if (s >= d.s_end_m || t >= d.t_max_s) break;
  }
  res.final_state = loc;
  return res;
}

}  // namespace inpipe::control::testing
