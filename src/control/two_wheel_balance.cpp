#include "inpipe/control/two_wheel_balance.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "inpipe/core/error.hpp"

namespace inpipe::control {
namespace {

constexpr double kTz = -0.5;  // axle z-component of both lower wheels, cos(120 deg) = cos(240 deg)

// d R(tilt) / d tilt for the planar rotation R = [[c, -s], [s, c]].
Eigen::Matrix2d rotation_rate(double th) {
  Eigen::Matrix2d R;
  R << -std::sin(th), -std::cos(th), std::cos(th), -std::sin(th);
  return R;
}

void check_params(const TwoWheelBalanceParams& p) {
  check(p.mass_kg > 0.0 && p.inertia_zz_G_kgm2 > 0.0 && p.inertia_yy_G_kgm2 > 0.0,
        "two-wheel balance: mass and inertias must be > 0");
  check(p.wheel_radius_m > 0.0 && p.wheel_spin_inertia_kgm2 >= 0.0 && p.half_track_m > 0.0,
        "two-wheel balance: wheel radius, half-track must be > 0, spin inertia >= 0");
  check(p.drag_coeff_N_s2_per_m2 >= 0.0 && p.gravity_mps2 > 0.0, "two-wheel balance: drag >= 0, gravity > 0");
}

}  // namespace

Eigen::Vector3d two_wheel_tilt_derivative(const TwoWheelBalanceParams& p, const Eigen::Vector3d& x, double tau_sum_Nm) {
  const double th = x(0), thd = x(1), xd = x(2);
  const Eigen::Vector2d& d = p.com_from_axle_m;
  const Eigen::Vector2d Rd = rotation_rate(th) * d, RdO = rotation_rate(th) * p.centre_from_axle_m;
  const double Ia = p.wheel_spin_inertia_kgm2, rw = p.wheel_radius_m;
  Eigen::Matrix2d M;
  M(0, 0) = p.mass_kg + 2.0 * Ia / (rw * rw);
  M(0, 1) = M(1, 0) = p.mass_kg * Rd.x();
  M(1, 1) = p.mass_kg * d.squaredNorm() + p.inertia_zz_G_kgm2 - 2.0 * Ia * kTz * kTz - Ia;
  const double v_rel = xd + thd * RdO.x() - p.flow_velocity_mps;
  const double drag = -p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel;
  const Eigen::Vector2d Q(tau_sum_Nm / rw + drag, -kTz * tau_sum_Nm + drag * RdO.x());
  const Eigen::Vector2d grad_V(0.0, p.mass_kg * p.gravity_mps2 * Rd.y());
  // The velocity-product term of the x row: d/dt (M_01) tilt_dot = m (R'' d)_x tilt_dot^2, R'' = -R.
  const double c = std::cos(th), s = std::sin(th);
  const Eigen::Vector2d velocity_terms(-p.mass_kg * (c * d.x() - s * d.y()) * thd * thd, 0.0);
  const Eigen::Vector2d qdd = M.partialPivLu().solve(Q - grad_V - velocity_terms);
  return {thd, qdd(1), qdd(0)};
}

TwoWheelTrim two_wheel_trim(const TwoWheelBalanceParams& p, double speed_mps) {
  check_params(p);
  TwoWheelTrim t;
  const double v_rel = speed_mps - p.flow_velocity_mps;
  t.torque_sum_Nm = p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel * p.wheel_radius_m;
  // At zero tilt rate x_A_dot = v_O; Newton on the tilt acceleration.
  double th = std::atan2(p.com_from_axle_m.x(), p.com_from_axle_m.y());
  const double h = 1e-7;
  for (int it = 0; it < 50; ++it) {
    const auto f = [&](double a) { return two_wheel_tilt_derivative(p, Eigen::Vector3d(a, 0.0, speed_mps), t.torque_sum_Nm)(1); };
    const double step = f(th) / ((f(th + h) - f(th - h)) / (2.0 * h));
    th -= step;
    if (std::abs(step) < 1e-13) {
      t.tilt_rad = th;
      return t;
    }
  }
  throw std::runtime_error("two-wheel balance: the trim tilt did not converge");
}

TwoWheelBalancer::TwoWheelBalancer(const TwoWheelBalanceParams& p, double dt_s, double speed_reference_mps,
                                   double torque_limit_Nm, const TwoWheelBalanceTuning& tuning)
    : p_(p), dt_s_(dt_s), speed_reference_mps_(speed_reference_mps), torque_limit_Nm_(torque_limit_Nm) {
  check_params(p);
  check(dt_s > 0.0 && torque_limit_Nm > 0.0, "two-wheel balance: dt_s and torque_limit_Nm must be > 0");
  check(tuning.max_tilt_rad > 0.0 && tuning.max_rate_rad_s > 0.0 && tuning.max_speed_error_mps > 0.0 &&
            tuning.max_speed_error_integral_m > 0.0 && tuning.max_torque_Nm > 0.0 && tuning.heading_integral_time_s > 0.0 &&
            tuning.engage_rate_rad_s > 0.0,
        "two-wheel balance: every tuning tolerance must be > 0");
  engage_rate_rad_s_ = tuning.engage_rate_rad_s;
  trim_ = two_wheel_trim(p, speed_reference_mps);
  // Linearize in (tilt, tilt_dot, x_A_dot), then change to the measured (tilt, tilt_dot, v_O),
  // v_O = x_A_dot + tilt_dot (R'(tilt) (O - A))_x.
  const Eigen::Vector3d x0(trim_.tilt_rad, 0.0, speed_reference_mps);
  Eigen::Matrix3d Ac;
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(j) = h;
    Ac.col(j) = (two_wheel_tilt_derivative(p, x0 + e, trim_.torque_sum_Nm) -
                 two_wheel_tilt_derivative(p, x0 - e, trim_.torque_sum_Nm)) / (2.0 * h);
  }
  const Eigen::Vector3d Bc = (two_wheel_tilt_derivative(p, x0, trim_.torque_sum_Nm + h) -
                              two_wheel_tilt_derivative(p, x0, trim_.torque_sum_Nm - h)) / (2.0 * h);
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T(2, 1) = (rotation_rate(trim_.tilt_rad) * p.centre_from_axle_m).x();
  A_ = T * Ac * T.inverse();
  B_ = T * Bc;
  const auto w = [](double tol) { return 1.0 / (tol * tol); };

  Eigen::MatrixXd A4 = Eigen::MatrixXd::Zero(kTiltStates, kTiltStates), B4 = Eigen::MatrixXd::Zero(kTiltStates, 1);
  A4.topLeftCorner(3, 3) = A_;
  B4.topRows(3) = B_;
  A4(3, 2) = 1.0;
  tilt_d_ = zoh_discretize(A4, B4, dt_s);
  Eigen::VectorXd q4(kTiltStates);
  q4 << w(tuning.max_tilt_rad), w(tuning.max_rate_rad_s), w(tuning.max_speed_error_mps),
      w(tuning.max_speed_error_integral_m);
  const Eigen::MatrixXd R1 = Eigen::MatrixXd::Identity(1, 1) * w(tuning.max_torque_Nm);
  tilt_lqr_ = solve_dare(tilt_d_.Ad, tilt_d_.Bd, q4.asDiagonal().toDenseMatrix(), R1);

  const double Ia = p.wheel_spin_inertia_kgm2, rw = p.wheel_radius_m;
  const double I_heading = p.inertia_yy_G_kgm2 + p.mass_kg * p.com_from_axle_m.x() * p.com_from_axle_m.x() +
                           2.0 * Ia * (p.half_track_m / rw) * (p.half_track_m / rw);
  Eigen::MatrixXd A3 = Eigen::MatrixXd::Zero(kHeadingStates, kHeadingStates), B3 = Eigen::MatrixXd::Zero(kHeadingStates, 1);
  A3(0, 1) = 1.0;
  A3(2, 0) = 1.0;
  B3(1, 0) = p.half_track_m / rw / I_heading;
  heading_d_ = zoh_discretize(A3, B3, dt_s);
  Eigen::VectorXd q3(kHeadingStates);
  q3 << w(tuning.max_tilt_rad), w(tuning.max_rate_rad_s), w(tuning.max_tilt_rad * tuning.heading_integral_time_s);
  heading_lqr_ = solve_dare(heading_d_.Ad, heading_d_.Bd, q3.asDiagonal().toDenseMatrix(), R1);
}

void TwoWheelBalancer::engage(double tilt_now_rad) {
  reset_integrals();
  tilt_offset_rad_ = tilt_now_rad - trim_.tilt_rad;
}

void TwoWheelBalancer::track_speed_reference(double speed_mps) {
  if (speed_mps == speed_reference_mps_) return;
  trim_ = two_wheel_trim(p_, speed_mps);
  speed_reference_mps_ = speed_mps;
}

Eigen::Vector3d TwoWheelBalancer::torques(const TwoWheelObservation& obs) {
  const double speed_error = obs.forward_speed_mps - speed_reference_mps_;
  const double step_rad = engage_rate_rad_s_ * dt_s_;
  tilt_offset_rad_ -= std::clamp(tilt_offset_rad_, -step_rad, step_rad);
  Eigen::Vector4d s(obs.tilt_rad - trim_.tilt_rad - tilt_offset_rad_, obs.tilt_rate_rad_s, speed_error, speed_integral_m_);
  const double tau_sum = trim_.torque_sum_Nm - (tilt_lqr_.K * s)(0);
  const Eigen::Vector3d sh(obs.heading_rad, obs.heading_rate_rad_s, heading_integral_rad_s_);
  const double diff = -(heading_lqr_.K * sh)(0);
  const double t2 = 0.5 * (tau_sum + diff), t3 = 0.5 * (tau_sum - diff);
  const double c2 = std::clamp(t2, -torque_limit_Nm_, torque_limit_Nm_);
  const double c3 = std::clamp(t3, -torque_limit_Nm_, torque_limit_Nm_);
  if (c2 == t2 && c3 == t3) {
    speed_integral_m_ += dt_s_ * speed_error;
    heading_integral_rad_s_ += dt_s_ * obs.heading_rad;
  }
  return {0.0, c2, c3};
}

}  // namespace inpipe::control
