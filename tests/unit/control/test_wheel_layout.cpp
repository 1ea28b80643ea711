// The wheel-layout model and stabilizer (control/wheel_layout.hpp) against the paper's model
// bit for bit on the paper's three wheels, and against entries derived by hand from the forces for
// four wheels and for two rings (beyond the paper).
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/control/stabilizer.hpp"
#include "inpipe/control/wheel_layout.hpp"
#include "inpipe/core/rng.hpp"
#include "test_params.hpp"

namespace inpipe::control {
namespace {

using test::realistic_params;

TEST(WheelLayout, PapersThreeWheelsAreThePapersModelBitForBit) {
  const RigidBodyModelParams p = realistic_params();
  const WheelLayoutModel m = paper_layout(p);
  Rng rng(7);
  for (int k = 0; k < 50; ++k) {
    RigidBodyState x;
    for (int j = 0; j < 12; ++j) x(j) = rng.normal(0.0, j >= 3 && j <= 5 ? 0.3 : 0.5);
    const Eigen::Vector3d tau(rng.normal(0.0, 0.3), rng.normal(0.0, 0.3), rng.normal(0.0, 0.3));
    const Wrench a = external_wrench(p, x, tau, Eigen::Vector3d::Zero());
    const Wrench b = layout_wrench(m, x, Eigen::VectorXd(tau));
    EXPECT_EQ(a.force_P_N, b.force_P_N);
    EXPECT_EQ(a.moment_B_Nm, b.moment_B_Nm);
    EXPECT_EQ(state_derivative(p, x, tau), layout_derivative(m, x, Eigen::VectorXd(tau)));
  }
  EXPECT_EQ(Eigen::VectorXd(trim_wheel_torques(p, 0.2)), layout_trim_torques(m, 0.2));
  const Stabilizer paper(p, 0.001, 0.2, 1.0);
  const LayoutStabilizer layout(m, 0.001, 0.2, 1.0);
  EXPECT_EQ(Eigen::MatrixXd(paper.gains()), layout.gains());
}

// Equal normal forces on rings whose sin mu and cos mu sum to zero: no moment at the trim, so the
// least-norm trim shares the drag equally, and near the trim (E = I at zero angles, the body-frame
// normal forces turn with the body and give no moment about G, gravity acts at G):
//   pitch_ddot = sum_i r_c sin(mu_i) tau_i / (r_w I_yy),  yaw_ddot = -sum_i r_c cos(mu_i) tau_i / (r_w I_zz),
//   v_dot = (sum_i tau_i / r_w - c (v - v_flow)^2) / m: the traction moment does not depend on where
// along the body a wheel sits, so a second ring adds columns, not new entries.
void expect_hand_derived(const std::vector<WheelPlacement>& wheels) {
  WheelLayoutModel m;
  m.body = realistic_params();
  m.wheels = wheels;
  const double v = 0.2, rw = 0.052, rc = 0.17, mass = 0.64, Iyy = 0.0045, Izz = 0.0045, c = 33.36, vf = -0.4346;
  const int n = static_cast<int>(wheels.size());
  const Eigen::VectorXd trim = layout_trim_torques(m, v);
  const double drag_N = c * (v - vf) * (v - vf);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(trim(i), rw * drag_N / n, 1e-12) << "wheel " << i + 1;
  const ReducedPlant plant = layout_plant(m, v, trim);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  A(4, 4) = -2.0 * c * (v - vf) / mass;
  A(5, 4) = 1.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, n);
  for (int i = 0; i < n; ++i) {
    B(2, i) = rc * std::sin(wheels[i].mu_rad) / (rw * Iyy);
    B(3, i) = -rc * std::cos(wheels[i].mu_rad) / (rw * Izz);
    B(4, i) = 1.0 / (mass * rw);
  }
  EXPECT_LT((plant.A - A).cwiseAbs().maxCoeff(), 1e-6) << "A =\n" << plant.A;
  EXPECT_LT((plant.B - B).cwiseAbs().maxCoeff(), 1e-6 * B.cwiseAbs().maxCoeff()) << "B =\n" << plant.B;
}

std::vector<WheelPlacement> ring(int arms, double mu0_rad, double axial_m, double normal_N) {
  std::vector<WheelPlacement> w;
  for (int k = 0; k < arms; ++k) w.push_back({mu0_rad + 2.0 * M_PI / arms * k, axial_m, normal_N});
  return w;
}

std::vector<WheelPlacement> two_rings(int arms, double offset_rad) {
  std::vector<WheelPlacement> w = ring(arms, 0.0, 0.2, 10.0);
  const std::vector<WheelPlacement> back = ring(arms, offset_rad, -0.25, 10.0);
  w.insert(w.end(), back.begin(), back.end());
  return w;
}

TEST(WheelLayout, FourWheelsAndTwoRingsMatchTheHandDerivedPlant) {
  expect_hand_derived(ring(3, 0.0, 0.0, 10.0));
  expect_hand_derived(ring(4, 0.0, 0.0, 10.0));
  expect_hand_derived(two_rings(3, M_PI / 3.0));
  expect_hand_derived(two_rings(4, M_PI / 4.0));
}

// The stabilizer designed on each layout brings the nonlinear model (RK4, torques held over each
// 1 ms control period) from a 3 deg pitch and -2 deg yaw back to the trim within 3 s.
TEST(WheelLayout, StabilizerBringsEveryLayoutBackToTheTrim) {
  for (const std::vector<WheelPlacement>& wheels :
       {ring(3, 0.0, 0.0, 10.0), ring(4, 0.0, 0.0, 10.0), two_rings(3, M_PI / 3.0), two_rings(4, M_PI / 4.0)}) {
    SCOPED_TRACE(std::to_string(wheels.size()) + " wheels");
    WheelLayoutModel m;
    m.body = realistic_params();
    m.wheels = wheels;
    const double dt = 0.001, v = 0.2;
    LayoutStabilizer stab(m, dt, v, 1.0);
    RigidBodyState x = test::state_with_angles(v, 0.0, 3.0 * M_PI / 180.0, -2.0 * M_PI / 180.0);
    for (int k = 0; k < 3000; ++k) {
      StabilizerObservation obs;
      obs.pitch_rad = x(4);
      obs.yaw_rad = x(5);
      obs.pitch_rate_rad_s = x(10);
      obs.yaw_rate_rad_s = x(11);
      obs.forward_speed_mps = x(6);
      const Eigen::VectorXd tau = stab.torques(obs);
      const RigidBodyState k1 = layout_derivative(m, x, tau);
      const RigidBodyState k2 = layout_derivative(m, x + 0.5 * dt * k1, tau);
      const RigidBodyState k3 = layout_derivative(m, x + 0.5 * dt * k2, tau);
      const RigidBodyState k4 = layout_derivative(m, x + dt * k3, tau);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    EXPECT_LT(std::abs(x(4)), 0.05 * M_PI / 180.0);
    EXPECT_LT(std::abs(x(5)), 0.05 * M_PI / 180.0);
    EXPECT_NEAR(x(6), v, 0.002);
  }
}

}  // namespace
}  // namespace inpipe::control
