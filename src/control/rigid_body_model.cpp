#include "inpipe/control/rigid_body_model.hpp"

#include <Eigen/LU>
#include <cmath>

#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"

namespace inpipe::control {
namespace {

Euler123 angles_of(const RigidBodyState& x) { return Euler123{x(3), x(4), x(5)}; }

void check_params(const RigidBodyModelParams& p) {
  check(p.mass_kg > 0.0, "rigid body: mass_kg must be > 0");
  check(p.wheel_radius_m > 0.0, "rigid body: wheel_radius_m must be > 0");
  check(p.contact_radius_m > 0.0, "rigid body: contact_radius_m must be > 0");
  check(p.drag_coeff_N_s2_per_m2 >= 0.0, "rigid body: drag_coeff_N_s2_per_m2 must be >= 0");
}

// dE/dpitch and dE/dyaw of core's euler123_rate_matrix (E does not depend on roll).
std::array<Eigen::Matrix3d, 3> rate_matrix_partials(const Euler123& e) {
  const double cphi = std::cos(e.pitch_rad), sphi = std::sin(e.pitch_rad);
  const double cpsi = std::cos(e.yaw_rad), spsi = std::sin(e.yaw_rad);
  std::array<Eigen::Matrix3d, 3> dE;
  dE[0].setZero();
  dE[1] << -sphi * cpsi, 0.0, 0.0,
      sphi * spsi, 0.0, 0.0,
      cphi, 0.0, 0.0;
  dE[2] << -cphi * spsi, cpsi, 0.0,
      -cphi * cpsi, -spsi, 0.0,
      0.0, 0.0, 0.0;
  return dE;
}

}  // namespace

Eigen::Vector3d wheel_contact_point_B_m(const RigidBodyModelParams& p, int wheel) {
  const double mu = 2.0 * M_PI / 3.0 * wheel;
  return {p.contact_axial_offset_m, p.contact_radius_m * std::cos(mu), p.contact_radius_m * std::sin(mu)};
}

Wrench external_wrench(const RigidBodyModelParams& p, const RigidBodyState& x,
                       const Eigen::Vector3d& tau_Nm, const Eigen::Vector3d& tension_N) {
  const Eigen::Matrix3d R_PB = rotation_from_euler123(angles_of(x));
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i;
    const Eigen::Vector3d u(0.0, std::cos(mu), std::sin(mu));
    const Eigen::Vector3d r = wheel_contact_point_B_m(p, i);
    // Traction (eq. 21, tau/r_w) plus the inward normal force (eq. 24).
    const Eigen::Vector3d f = tau_Nm(i) / p.wheel_radius_m * Eigen::Vector3d::UnitX() -
                              (p.normal_force_N[i] - tension_N(i)) * u;
    force_B += f;
    moment_B += r.cross(f);
  }
  // Drag at G along body x (eq. 19), from the axial speed relative to the water.
  const double v_rel = x(6) - p.flow_velocity_mps;
  force_B.x() -= p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel;
  return {R_PB * force_B + p.mass_kg * p.gravity_P_mps2, moment_B};
}

double kinetic_energy_J(const RigidBodyModelParams& p, const RigidBodyState& x) {
  const Eigen::Vector3d omega_B = euler123_rate_matrix(angles_of(x)) * x.segment<3>(9);
  return 0.5 * p.mass_kg * x.segment<3>(6).squaredNorm() + 0.5 * omega_B.dot(p.inertia_G_kgm2 * omega_B);
}

Eigen::Vector3d angular_momentum_P_Nms(const RigidBodyModelParams& p, const RigidBodyState& x) {
  const Euler123 e = angles_of(x);
  const Eigen::Vector3d omega_B = euler123_rate_matrix(e) * x.segment<3>(9);
  return rotation_from_euler123(e) * (p.inertia_G_kgm2 * omega_B);
}

RigidBodyState state_derivative(const RigidBodyModelParams& p, const RigidBodyState& x,
                                const Eigen::Vector3d& tau_Nm, const Eigen::Vector3d& tension_N) {
  check_params(p);
  return derivative_from_wrench(p, x, external_wrench(p, x, tau_Nm, tension_N));
}

RigidBodyState derivative_from_wrench(const RigidBodyModelParams& p, const RigidBodyState& x, const Wrench& w) {
  const Euler123 e = angles_of(x);
  check(std::abs(std::cos(e.pitch_rad)) > 1e-6, "rigid body: Euler 1-2-3 singular at pitch = +-90 deg");
  const Eigen::Vector3d eta_dot = x.segment<3>(9);

  // Rotational mass matrix J = E' I E and its partials dJ/deta_k.
  const Eigen::Matrix3d E = euler123_rate_matrix(e);
  const Eigen::Matrix3d& I = p.inertia_G_kgm2;
  const Eigen::Matrix3d J = E.transpose() * I * E;
  const std::array<Eigen::Matrix3d, 3> dE = rate_matrix_partials(e);
  Eigen::Matrix3d J_dot = Eigen::Matrix3d::Zero();
  Eigen::Vector3d dT_deta;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d dJ = dE[k].transpose() * I * E + E.transpose() * I * dE[k];
    J_dot += dJ * eta_dot(k);
    dT_deta(k) = 0.5 * eta_dot.dot(dJ * eta_dot);
  }

  // Eq. 18: m p_ddot = Q_trans (gravity included); J eta_ddot + J_dot eta_dot - dT/deta = E' M_B.
  RigidBodyState xd;
  xd.head<6>() = x.tail<6>();
  xd.segment<3>(6) = w.force_P_N / p.mass_kg;
  xd.segment<3>(9) = J.partialPivLu().solve(E.transpose() * w.moment_B_Nm - J_dot * eta_dot + dT_deta);
  return xd;
}

RigidBodyState simulate_with_law(const RigidBodyModelParams& p, const RigidBodyState& x0,
                                 const TorqueLaw& tau_of, double dt_s, int steps,
                                 const Eigen::Vector3d& tension_N) {
  check(dt_s > 0.0 && steps >= 0, "simulate: need dt_s > 0 and steps >= 0");
  const Eigen::Vector3d& T = tension_N;
  RigidBodyState x = x0;
  for (int n = 0; n < steps; ++n) {
    const Eigen::Vector3d tau = tau_of(n * dt_s, x);
    const RigidBodyState k1 = state_derivative(p, x, tau, T);
    const RigidBodyState k2 = state_derivative(p, x + 0.5 * dt_s * k1, tau, T);
    const RigidBodyState k3 = state_derivative(p, x + 0.5 * dt_s * k2, tau, T);
    const RigidBodyState k4 = state_derivative(p, x + dt_s * k3, tau, T);
    x += dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

RigidBodyState simulate(const RigidBodyModelParams& p, const RigidBodyState& x0,
                        const Eigen::Vector3d& tau_Nm, double dt_s, int steps, const Eigen::Vector3d& tension_N) {
  return simulate_with_law(p, x0, [&tau_Nm](double, const RigidBodyState&) { return tau_Nm; }, dt_s, steps,
                           tension_N);
}

RigidBodyState trim_state(double speed_mps) {
  RigidBodyState x = RigidBodyState::Zero();
  x(6) = speed_mps;
  return x;
}

Eigen::Vector3d trim_wheel_torques(const RigidBodyModelParams& p, double speed_mps) {
  check_params(p);
  const RigidBodyState x = trim_state(speed_mps);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // [axial force, pitch moment, yaw moment] is affine in tau: g(tau) = g0 + G tau.
  auto g = [&](const Eigen::Vector3d& tau) {
    const Wrench w = external_wrench(p, x, tau, zero);
    return Eigen::Vector3d(w.force_P_N.x(), w.moment_B_Nm.y(), w.moment_B_Nm.z());
  };
  const Eigen::Vector3d g0 = g(zero);
  Eigen::Matrix3d G;
  for (int i = 0; i < 3; ++i) G.col(i) = g(Eigen::Vector3d::Unit(i)) - g0;
  return G.partialPivLu().solve(-g0);
}

}  // namespace inpipe::control
