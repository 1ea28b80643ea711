// The rigid-body model against independent numbers: conservation laws, a Newton-Euler integration
// written here from scratch, hand-derived forces and the paper's Fig. 6 torques.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>

#include "inpipe/control/rigid_body_model.hpp"
#include "inpipe/core/euler.hpp"
#include "test_params.hpp"

namespace inpipe::control {
namespace {

using test::free_body_params;
using test::realistic_params;
using test::state_with_angles;

// ---- An independent oracle: Newton-Euler with rotation-matrix kinematics. ----
struct NewtonEulerState {
  Eigen::Vector3d p_P_m, v_P_mps;
  Eigen::Matrix3d R_PB;
  Eigen::Vector3d omega_B_rad_s;
};

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

// Forces written out again here: body-frame traction tau/r_w and inward normal force at each contact,
// drag along body x at G, gravity in P.
NewtonEulerState newton_euler_rate(const RigidBodyModelParams& p, const NewtonEulerState& s,
                                   const Eigen::Vector3d& tau_Nm) {
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero(), m_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i;
    const Eigen::Vector3d r(p.contact_axial_offset_m, p.contact_radius_m * std::cos(mu),
                            p.contact_radius_m * std::sin(mu));
    const Eigen::Vector3d f(tau_Nm(i) / p.wheel_radius_m, -p.normal_force_N[i] * std::cos(mu),
                            -p.normal_force_N[i] * std::sin(mu));
    f_B += f;
    m_B += r.cross(f);
  }
  const double v_rel = s.v_P_mps.x() - p.flow_velocity_mps;
  f_B.x() -= p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel;
  const Eigen::Matrix3d& I = p.inertia_G_kgm2;
  NewtonEulerState d;
  d.p_P_m = s.v_P_mps;
  d.v_P_mps = (s.R_PB * f_B) / p.mass_kg + p.gravity_P_mps2;
  d.R_PB = s.R_PB * skew(s.omega_B_rad_s);
  d.omega_B_rad_s = I.inverse() * (m_B - s.omega_B_rad_s.cross(I * s.omega_B_rad_s));
  return d;
}

NewtonEulerState axpy(const NewtonEulerState& s, double h, const NewtonEulerState& d) {
  return {s.p_P_m + h * d.p_P_m, s.v_P_mps + h * d.v_P_mps, s.R_PB + h * d.R_PB,
          s.omega_B_rad_s + h * d.omega_B_rad_s};
}

NewtonEulerState newton_euler_rk4(const RigidBodyModelParams& p, NewtonEulerState s,
                                  const Eigen::Vector3d& tau_Nm, double dt_s, int steps) {
  for (int n = 0; n < steps; ++n) {
    const NewtonEulerState k1 = newton_euler_rate(p, s, tau_Nm);
    const NewtonEulerState k2 = newton_euler_rate(p, axpy(s, 0.5 * dt_s, k1), tau_Nm);
    const NewtonEulerState k3 = newton_euler_rate(p, axpy(s, 0.5 * dt_s, k2), tau_Nm);
    const NewtonEulerState k4 = newton_euler_rate(p, axpy(s, dt_s, k3), tau_Nm);
    s.p_P_m += dt_s / 6.0 * (k1.p_P_m + 2 * k2.p_P_m + 2 * k3.p_P_m + k4.p_P_m);
    s.v_P_mps += dt_s / 6.0 * (k1.v_P_mps + 2 * k2.v_P_mps + 2 * k3.v_P_mps + k4.v_P_mps);
    s.R_PB += dt_s / 6.0 * (k1.R_PB + 2 * k2.R_PB + 2 * k3.R_PB + k4.R_PB);
    s.omega_B_rad_s += dt_s / 6.0 * (k1.omega_B_rad_s + 2 * k2.omega_B_rad_s + 2 * k3.omega_B_rad_s +
                                     k4.omega_B_rad_s);
  }
  return s;
}

// The Lagrangian state of the same motion: Euler angle rates from omega_B = E eta_dot.
RigidBodyState to_lagrange_state(const NewtonEulerState& s) {
  const Euler123 e = euler123_from_rotation(s.R_PB);
  RigidBodyState x;
  x << s.p_P_m, e.roll_rad, e.pitch_rad, e.yaw_rad, s.v_P_mps,
      euler123_rate_matrix(e).inverse() * s.omega_B_rad_s;
  return x;
}

Eigen::Matrix3d general_inertia() {
  Eigen::Matrix3d I;
  I << 0.0012, 0.0002, -0.0001,
      0.0002, 0.0045, 0.0003,
      -0.0001, 0.0003, 0.0040;
  return I;
}

TEST(RigidBodyModel, TorqueFreeBodyConservesEnergyAndMomentumAndMatchesNewtonEuler) {
  const RigidBodyModelParams p = free_body_params(general_inertia());
  NewtonEulerState s0{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.0, 0.0),
                      rotation_from_euler123({0.1, 0.2, -0.3}), Eigen::Vector3d(3.0, 0.4, -0.3)};
  const RigidBodyState x0 = to_lagrange_state(s0);
  const double T0 = kinetic_energy_J(p, x0);
  const Eigen::Vector3d H0 = angular_momentum_P_Nms(p, x0);
  // Same initial energy as the Newton-Euler form 1/2 m v^2 + 1/2 w'Iw (checks E and eq. 13).
  EXPECT_NEAR(T0, 0.5 * p.mass_kg * 0.01 + 0.5 * s0.omega_B_rad_s.dot(p.inertia_G_kgm2 * s0.omega_B_rad_s),
              1e-15);

  const double dt_s = 1e-3;
  RigidBodyState x = x0;
  double max_pitch_rad = 0.0, max_dT = 0.0, max_dH = 0.0;
  for (int n = 0; n < 1000; ++n) {
    x = simulate(p, x, Eigen::Vector3d::Zero(), dt_s, 1);
    max_pitch_rad = std::max(max_pitch_rad, std::abs(x(4)));
    max_dT = std::max(max_dT, std::abs(kinetic_energy_J(p, x) - T0) / T0);
    max_dH = std::max(max_dH, (angular_momentum_P_Nms(p, x) - H0).norm() / H0.norm());
  }
  EXPECT_LT(max_pitch_rad, deg2rad(80.0)) << "motion must stay away from the Euler singularity";
  EXPECT_GT((x.segment<3>(3) - x0.segment<3>(3)).norm(), 1.0) << "the body must actually tumble";
  EXPECT_LT(max_dT, 1e-8);
  EXPECT_LT(max_dH, 1e-8);

  const NewtonEulerState s1 = newton_euler_rk4(p, s0, Eigen::Vector3d::Zero(), dt_s, 1000);
  const Eigen::Matrix3d R_lagrange = rotation_from_euler123({x(3), x(4), x(5)});
  EXPECT_LT((R_lagrange - s1.R_PB).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::Vector3d omega_lagrange = euler123_rate_matrix({x(3), x(4), x(5)}) * x.segment<3>(9);
  EXPECT_LT((omega_lagrange - s1.omega_B_rad_s).norm(), 1e-6);
  std::printf("[ rigid body ] torque-free 1 s: max rel. drift energy %.1e, momentum %.1e; "
              "attitude vs Newton-Euler %.1e\n",
              max_dT, max_dH, (R_lagrange - s1.R_PB).cwiseAbs().maxCoeff());
}

TEST(RigidBodyModel, ForcedMotionMatchesNewtonEuler) {
  // Every force at once, unequal normal forces, an axial contact offset and an inclined pipe.
  RigidBodyModelParams p = realistic_params();
  p.inertia_G_kgm2 = general_inertia();
  p.contact_axial_offset_m = 0.03;
  p.normal_force_N = {6.0, 10.0, 12.0};
  const double a = deg2rad(20.0);
  p.gravity_P_mps2 = Eigen::Vector3d(-9.81 * std::sin(a), -9.81 * std::cos(a), 0.0);
  const Eigen::Vector3d tau_Nm = trim_wheel_torques(p, 0.2) + Eigen::Vector3d(0.001, -0.0005, 0.0003);

  NewtonEulerState s0{Eigen::Vector3d(0.0, 0.01, -0.02), Eigen::Vector3d(0.2, 0.01, 0.0),
                      rotation_from_euler123({0.05, -0.1, 0.08}), Eigen::Vector3d(0.5, -0.3, 0.2)};
  const RigidBodyState x1 = simulate(p, to_lagrange_state(s0), tau_Nm, 1e-3, 1000);
  const NewtonEulerState s1 = newton_euler_rk4(p, s0, tau_Nm, 1e-3, 1000);
  EXPECT_LT((x1.head<3>() - s1.p_P_m).norm(), 1e-6);
  EXPECT_LT((x1.segment<3>(6) - s1.v_P_mps).norm(), 1e-6);
  EXPECT_LT((rotation_from_euler123({x1(3), x1(4), x1(5)}) - s1.R_PB).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((x1.segment<3>(3) - to_lagrange_state(s0).segment<3>(3)).norm(), 0.1) << "attitude must move";
}

TEST(RigidBodyModel, DragGravityAndStringTensionByHand) {
  RigidBodyModelParams p = realistic_params();
  // At rest in water flowing toward -x at 0.4346 m/s: drag 33.36 * 0.4346^2 = 6.3010 N toward -x.
  RigidBodyState xd = state_derivative(p, trim_state(0.0), Eigen::Vector3d::Zero());
  EXPECT_NEAR(xd(6), -6.3010 / 0.64, 1e-3);
  // Radial: wheel 1 pushed down 5 N, wheels 2 and 3 up 11.3 * cos 60 deg each: +6.3 N - m g.
  EXPECT_NEAR(xd(7), (6.3 - 0.64 * 9.81) / 0.64, 1e-12);
  EXPECT_NEAR(xd(8), 0.0, 1e-12);
  EXPECT_NEAR(xd.segment<3>(9).norm(), 0.0, 1e-12);
  // Eq. 24: string tensions equal to the spring forces leave the wheels unloaded, only gravity acts.
  p.drag_coeff_N_s2_per_m2 = 0.0;
  xd = state_derivative(p, trim_state(0.0), Eigen::Vector3d::Zero(), Eigen::Vector3d(5.0, 11.3, 11.3));
  EXPECT_NEAR((xd.segment<3>(6) - p.gravity_P_mps2).norm(), 0.0, 1e-12);
  // Traction of 0.052 N m on each wheel of radius 0.052 m: 3 N forward.
  xd = state_derivative(p, trim_state(0.0), Eigen::Vector3d::Constant(0.052), Eigen::Vector3d(5.0, 11.3, 11.3));
  EXPECT_NEAR(xd(6), 3.0 / 0.64, 1e-12);
}

TEST(RigidBodyModel, TrimTorquesReproduceFig6) {
  // docs/background.md, the paper's numbers: tau = (F_D + m g sin a) r_w / 3 with r_w = 0.052 m, m = 0.64 kg and F_D = 6.3 N at rest,
  // 18 N at 0.3 m/s (those two drag values are inferred from Fig. 6, not stated in the paper).
  // The drag law c (v - v_flow)^2 with c = 33.36, v_flow = -0.4346 gives 6.301 N and 18.002 N.
  struct Case { double speed_mps, incline_deg, drag_N, paper_Nm, paper_half_digit_Nm; };
  const Case cases[] = {{0.0, 0.0, 6.3, 0.11, 0.005}, {0.0, 90.0, 6.3, 0.22, 0.005},
                        {0.3, 0.0, 18.0, 0.3, 0.05}, {0.3, 90.0, 18.0, 0.4, 0.05}};
  for (const Case& c : cases) {
    RigidBodyModelParams p = realistic_params();
    const double a = deg2rad(c.incline_deg);
    p.gravity_P_mps2 = Eigen::Vector3d(-9.81 * std::sin(a), -9.81 * std::cos(a), 0.0);
    const Eigen::Vector3d tau = trim_wheel_torques(p, c.speed_mps);
    const double expected = (c.drag_N + 0.64 * 9.81 * std::sin(a)) * 0.052 / 3.0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(tau(i), expected, 5e-4 * expected) << "v " << c.speed_mps << " a " << c.incline_deg;
      // The paper's printed figure, within half of its last printed digit.
      EXPECT_NEAR(tau(i), c.paper_Nm, c.paper_half_digit_Nm) << "v " << c.speed_mps << " a " << c.incline_deg;
    }
    const RigidBodyState xd = state_derivative(p, trim_state(c.speed_mps), tau);
    EXPECT_NEAR(xd(6), 0.0, 1e-12);
    EXPECT_NEAR(xd.segment<3>(9).norm(), 0.0, 1e-12);
  }
}

TEST(RigidBodyModel, TrimCancelsNormalForceMomentOfAxialOffset) {
  // With contacts a = 0.03 m ahead of G, the normal forces -F_s u_i give the moment
  // -a sum F_s (e_x x u_i) = (0, a sum F_s sin mu, -a sum F_s cos mu) = (0, 0, 6.3 a) for (5, 11.3, 11.3).
  // Traction F_i then needs F_2 = F_3 (pitch), r_c (F_1 - F_2) = 6.3 a (yaw) and sum F_i = F_D.
  RigidBodyModelParams p = realistic_params();
  p.contact_axial_offset_m = 0.03;
  const double speed_mps = 0.2;
  const double drag_N = 33.36 * std::pow(0.2 + 0.4346, 2);
  const double F2 = (drag_N - 6.3 * 0.03 / 0.17) / 3.0;
  const double F1 = F2 + 6.3 * 0.03 / 0.17;
  const Eigen::Vector3d tau = trim_wheel_torques(p, speed_mps);
  EXPECT_NEAR(tau(0), F1 * 0.052, 1e-12);
  EXPECT_NEAR(tau(1), F2 * 0.052, 1e-12);
  EXPECT_NEAR(tau(2), F2 * 0.052, 1e-12);
  const RigidBodyState xd = state_derivative(p, trim_state(speed_mps), tau);
  EXPECT_NEAR(xd(6), 0.0, 1e-12);
  EXPECT_NEAR(xd.segment<3>(9).norm(), 0.0, 1e-12);
}

TEST(RigidBodyModel, TorqueLawIsSampledAtTheStartOfEachStep) {
  // Free body, torque k t on each wheel held over each step: the axial acceleration is constant within
  // step n, 3 k n dt / (m r_w), so after N steps v = 3 k dt^2 N (N - 1) / 2 / (m r_w) exactly.
  const RigidBodyModelParams p = free_body_params(Eigen::Vector3d(0.0012, 0.0045, 0.0045).asDiagonal());
  const double k = 0.02, dt = 0.01;
  const int N = 50;
  const RigidBodyState x = simulate_with_law(
      p, trim_state(0.0), [k](double t_s, const RigidBodyState&) { return Eigen::Vector3d::Constant(k * t_s).eval(); },
      dt, N);
  EXPECT_NEAR(x(6), 3.0 * k * dt * dt * N * (N - 1) / 2.0 / (0.64 * 0.052), 1e-12);
  EXPECT_NEAR(x.segment<5>(7).norm(), 0.0, 1e-15);
}

TEST(RigidBodyModel, RejectsPitchAtEulerSingularity) {
  EXPECT_THROW(state_derivative(realistic_params(), state_with_angles(0.0, 0.0, M_PI / 2, 0.0),
                                Eigen::Vector3d::Zero()),
               std::logic_error);
}

}  // namespace
}  // namespace inpipe::control
