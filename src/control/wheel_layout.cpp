#include "inpipe/control/wheel_layout.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"

namespace inpipe::control {

WheelLayoutModel paper_layout(const RigidBodyModelParams& p) {
  WheelLayoutModel m;
  m.body = p;
  for (int i = 0; i < 3; ++i) m.wheels.push_back({2.0 * M_PI / 3.0 * i, p.contact_axial_offset_m, p.normal_force_N[i]});
  return m;
}

Eigen::Vector3d contact_point_B_m(const WheelLayoutModel& m, int wheel) {
  const WheelPlacement& w = m.wheels.at(static_cast<std::size_t>(wheel));
  return {w.axial_offset_m, m.body.contact_radius_m * std::cos(w.mu_rad), m.body.contact_radius_m * std::sin(w.mu_rad)};
}

// The same sums, in the same order, as rigid_body_model.cpp's external_wrench with no string tension
// (F - 0 is F exactly).
Wrench layout_wrench(const WheelLayoutModel& m, const RigidBodyState& x, const Eigen::VectorXd& tau_Nm) {
  check(tau_Nm.size() == static_cast<Eigen::Index>(m.wheels.size()), "wheel layout: one torque per wheel");
  const RigidBodyModelParams& p = m.body;
  const Eigen::Matrix3d R_PB = rotation_from_euler123(Euler123{x(3), x(4), x(5)});
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.wheels.size(); ++i) {
    const double mu = m.wheels[i].mu_rad;
    const Eigen::Vector3d u(0.0, std::cos(mu), std::sin(mu));
    const Eigen::Vector3d r = contact_point_B_m(m, static_cast<int>(i));
    const Eigen::Vector3d f = tau_Nm(static_cast<Eigen::Index>(i)) / p.wheel_radius_m * Eigen::Vector3d::UnitX() -
                              m.wheels[i].normal_force_N * u;
    force_B += f;
    moment_B += r.cross(f);
  }
  const double v_rel = x(6) - p.flow_velocity_mps;
  force_B.x() -= p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel;
  return {R_PB * force_B + p.mass_kg * p.gravity_P_mps2, moment_B};
}

RigidBodyState layout_derivative(const WheelLayoutModel& m, const RigidBodyState& x, const Eigen::VectorXd& tau_Nm) {
  check(m.body.mass_kg > 0.0 && m.body.wheel_radius_m > 0.0 && m.body.contact_radius_m > 0.0,
        "wheel layout: mass, wheel radius and contact radius must be > 0");
  return derivative_from_wrench(m.body, x, layout_wrench(m, x, tau_Nm));
}

Eigen::VectorXd layout_trim_torques(const WheelLayoutModel& m, double speed_mps) {
  const int n = static_cast<int>(m.wheels.size());
  check(n >= 3, "wheel layout: at least three wheels");
  const RigidBodyState x = trim_state(speed_mps);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  // [axial force, pitch moment, yaw moment] is affine in tau: g(tau) = g0 + G tau.
  const auto g = [&](const Eigen::VectorXd& tau) {
    const Wrench w = layout_wrench(m, x, tau);
    return Eigen::Vector3d(w.force_P_N.x(), w.moment_B_Nm.y(), w.moment_B_Nm.z());
  };
  const Eigen::Vector3d g0 = g(zero);
  Eigen::MatrixXd G(3, n);
  for (int i = 0; i < n; ++i) G.col(i) = g(Eigen::VectorXd::Unit(n, i)) - g0;
  if (n == 3) return Eigen::Matrix3d(G).partialPivLu().solve(-g0);  // as trim_wheel_torques
  return G.completeOrthogonalDecomposition().solve(-g0);             // the least-norm torques
}

ReducedPlant layout_plant(const WheelLayoutModel& m, double speed_mps, const Eigen::VectorXd& tau_trim_Nm) {
  const RigidBodyState x_trim = trim_state(speed_mps);
  const int n = static_cast<int>(tau_trim_Nm.size());
  const double rel_step = 1e-6;  // as linearize
  Eigen::Matrix<double, 12, 12> A;
  Eigen::MatrixXd B(12, n);
  for (int j = 0; j < 12; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(x_trim(j)));
    RigidBodyState xp = x_trim, xm = x_trim;
    xp(j) += h;
    xm(j) -= h;
    A.col(j) = (layout_derivative(m, xp, tau_trim_Nm) - layout_derivative(m, xm, tau_trim_Nm)) / (2.0 * h);
  }
  for (int j = 0; j < n; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(tau_trim_Nm(j)));
    Eigen::VectorXd tp = tau_trim_Nm, tm = tau_trim_Nm;
    tp(j) += h;
    tm(j) -= h;
    B.col(j) = (layout_derivative(m, x_trim, tp) - layout_derivative(m, x_trim, tm)) / (2.0 * h);
  }
  return reduce(A, B);
}

LayoutStabilizer::LayoutStabilizer(const WheelLayoutModel& model, double dt_s, double speed_reference_mps,
                                   double torque_limit_Nm, const StabilizerTuning& tuning)
    : model_(model), dt_s_(dt_s), torque_limit_Nm_(torque_limit_Nm), speed_reference_mps_(speed_reference_mps) {
  check(dt_s > 0.0 && torque_limit_Nm > 0.0, "layout stabilizer: dt_s and torque_limit_Nm must be > 0");
  tau_trim_Nm_ = layout_trim_torques(model_, speed_reference_mps);
  plant_ = layout_plant(model_, speed_reference_mps, tau_trim_Nm_);
  K_ = design_stabilizer_gains(plant_.A, plant_.B, dt_s_, tuning);
}

void LayoutStabilizer::track_speed_reference(double speed_mps) {
  speed_reference_mps_ = speed_mps;
  tau_trim_Nm_ = layout_trim_torques(model_, speed_mps);
}

Eigen::VectorXd LayoutStabilizer::torques(const StabilizerObservation& obs) {
  return stabilizer_law(K_, tau_trim_Nm_, obs, speed_reference_mps_, torque_limit_Nm_, dt_s_, integral_m_,
                        pitch_integral_rad_s_, yaw_integral_rad_s_);
}

}  // namespace inpipe::control
