// The two-wheel balance model and controller (control/two_wheel_balance.hpp) on the robot's numbers
// (the 14 in module with wheel 1 at its fold stop, as sim::two_wheel_balance_params gives them).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "inpipe/control/two_wheel_balance.hpp"

namespace inpipe::control {
namespace {

TwoWheelBalanceParams robot_like() {
  TwoWheelBalanceParams p;
  p.mass_kg = 0.64;
  p.inertia_zz_G_kgm2 = 3.397e-3;
  p.inertia_yy_G_kgm2 = 3.9e-3;
  p.com_from_axle_m = Eigen::Vector2d(0.0156, 0.0591);
  p.centre_from_axle_m = Eigen::Vector2d(0.0176, 0.0591);
  p.wheel_radius_m = 0.052;
  p.wheel_spin_inertia_kgm2 = 4.06e-5;
  p.half_track_m = 0.147;
  p.drag_coeff_N_s2_per_m2 = 32.0;
  return p;
}

TEST(TwoWheelBalance, WithoutDragTheTrimPutsTheCentreOfMassOverTheAxleLine) {
  TwoWheelBalanceParams p = robot_like();
  p.drag_coeff_N_s2_per_m2 = 0.0;
  const TwoWheelTrim t = two_wheel_trim(p, 0.05);
  EXPECT_EQ(t.torque_sum_Nm, 0.0);
  EXPECT_NEAR(t.tilt_rad, std::atan2(0.0156, 0.0591), 1e-9);
  EXPECT_GT(t.tilt_rad, 0.0) << "G ahead of the axle line: the robot leans back (nose up)";
}

TEST(TwoWheelBalance, AtTheTrimTheModelIsAtRest) {
  const TwoWheelBalanceParams p = robot_like();
  const TwoWheelTrim t = two_wheel_trim(p, 0.05);
  EXPECT_GT(t.torque_sum_Nm, 0.0);  // carries the drag
  EXPECT_NEAR(t.torque_sum_Nm, 32.0 * 0.05 * 0.05 * 0.052, 1e-12);
  const Eigen::Vector3d xd = two_wheel_tilt_derivative(p, Eigen::Vector3d(t.tilt_rad, 0.0, 0.05), t.torque_sum_Nm);
  EXPECT_NEAR(xd.norm(), 0.0, 1e-9);
  // Drag at the body centre (above the axle line) pushes the top back: the trim leans less than G over A.
  EXPECT_LT(t.tilt_rad, std::atan2(0.0156, 0.0591));
}

// With the wheels free (no torque) the pendulum's base rolls; without drag and spin inertia the
// unstable root is exactly sqrt(m g L / I_G) (the body turns about its own centre of mass), L = |G - A|.
TEST(TwoWheelBalance, TheOpenLoopRootIsTheFreeBasePendulums) {
  TwoWheelBalanceParams p = robot_like();
  p.drag_coeff_N_s2_per_m2 = 0.0;
  p.wheel_spin_inertia_kgm2 = 0.0;
  const TwoWheelBalancer b(p, 0.001, 0.05, 1.0);
  const Eigen::Vector3cd ev = b.tilt_A().eigenvalues();
  double max_re = -1e9;
  int unstable = 0;
  for (int i = 0; i < 3; ++i) {
    max_re = std::max(max_re, ev(i).real());
    unstable += ev(i).real() > 1e-9;
  }
  EXPECT_EQ(unstable, 1);
  EXPECT_NEAR(max_re, std::sqrt(0.64 * 9.81 * p.com_from_axle_m.norm() / p.inertia_zz_G_kgm2), 1e-5);
}

// Closed loop on the nonlinear model: from 3 deg off the trim tilt, at rest, the designed gains bring
// the robot to the trim tilt and the speed reference.
TEST(TwoWheelBalance, TheDesignedGainsHoldTheNonlinearModel) {
  const TwoWheelBalanceParams p = robot_like();
  const double dt = 0.001, v = 0.05;
  TwoWheelBalancer b(p, dt, v, 1.0);
  EXPECT_LT(spectral_radius(b.tilt_discrete().Ad - b.tilt_discrete().Bd * b.tilt_design().K), 1.0);
  EXPECT_LT(spectral_radius(b.heading_discrete().Ad - b.heading_discrete().Bd * b.heading_design().K), 1.0);
  Eigen::Vector3d x(b.trim().tilt_rad + 3.0 * M_PI / 180.0, 0.0, 0.0);
  double max_dev = 0.0;
  for (int n = 0; n < 5000; ++n) {
    const double rdO = -std::sin(x(0)) * p.centre_from_axle_m.x() - std::cos(x(0)) * p.centre_from_axle_m.y();
    TwoWheelObservation o;
    o.tilt_rad = x(0);
    o.tilt_rate_rad_s = x(1);
    o.forward_speed_mps = x(2) + x(1) * rdO;
    const Eigen::Vector3d tau = b.torques(o);
    ASSERT_EQ(tau(0), 0.0);
    const double u = tau(1) + tau(2);
    const Eigen::Vector3d k1 = two_wheel_tilt_derivative(p, x, u);
    const Eigen::Vector3d k2 = two_wheel_tilt_derivative(p, x + 0.5 * dt * k1, u);
    const Eigen::Vector3d k3 = two_wheel_tilt_derivative(p, x + 0.5 * dt * k2, u);
    const Eigen::Vector3d k4 = two_wheel_tilt_derivative(p, x + dt * k3, u);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    max_dev = std::max(max_dev, std::abs(x(0) - b.trim().tilt_rad));
  }
  EXPECT_LT(max_dev, 10.0 * M_PI / 180.0);
  EXPECT_NEAR(x(0), b.trim().tilt_rad, 0.05 * M_PI / 180.0);
  EXPECT_NEAR(x(1), 0.0, 1e-3);
  EXPECT_NEAR(x(2), v, 1e-3);
}

TEST(TwoWheelBalance, HeadingIsTurnedBackByTheDifferentialAndTorquesAreClamped) {
  TwoWheelBalancer b(robot_like(), 0.001, 0.05, 0.2);
  TwoWheelObservation o;
  o.tilt_rad = b.trim().tilt_rad;
  o.forward_speed_mps = 0.05;
  o.heading_rad = 1.0 * M_PI / 180.0;
  // +heading turns body z toward x; wheel 2 (z > 0) pushing harder turns it further: it must push less.
  const Eigen::Vector3d tau = b.torques(o);
  EXPECT_LT(tau(1), tau(2));
  o.tilt_rad += 20.0 * M_PI / 180.0;  // far off: both wheels at the limit
  const Eigen::Vector3d sat = b.torques(o);
  EXPECT_EQ(std::abs(sat(1)), 0.2);
  EXPECT_EQ(std::abs(sat(2)), 0.2);
}

// engage(): the first command after taking over a robot far from the trim is the command at the
// trim (tilt error 0: torque sum = trim torque, here with zero rate, speed error and heading), and
// the reference reaches the trim after |tilt_now - trim| / engage_rate: 25 deg at 20 deg/s = 1.25 s.
TEST(TwoWheelBalance, EngagingMovesTheReferenceToTheTrimAtTheEngageRate) {
  const double dt = 0.001;
  TwoWheelBalancer b(robot_like(), dt, 0.05, 1.0);
  const double trim = b.trim().tilt_rad, deg = M_PI / 180.0;
  TwoWheelObservation o;
  o.forward_speed_mps = 0.05;
  o.tilt_rad = trim + 25.0 * deg;
  b.engage(o.tilt_rad);
  const Eigen::Vector3d first = b.torques(o);
  // After one step the reference moved 0.02 deg toward the trim: the error is 0.02 deg.
  const double k_tilt = b.tilt_design().K(0, 0);
  EXPECT_NEAR(first(1) + first(2), b.trim().torque_sum_Nm - k_tilt * 20.0 * deg * dt, 1e-12);
  EXPECT_EQ(first(1), first(2));
  for (int k = 1; k < 1250; ++k) b.torques(o);  // 1250 steps in all: the reference is the trim
  TwoWheelObservation at_trim = o;
  at_trim.tilt_rad = trim;
  TwoWheelBalancer fresh(robot_like(), dt, 0.05, 1.0);
  const Eigen::Vector3d after = b.torques(at_trim);
  const Eigen::Vector3d ref = fresh.torques(at_trim);
  EXPECT_NEAR(after(1), ref(1), 1e-12);
  EXPECT_NEAR(after(2), ref(2), 1e-12);
}

TEST(TwoWheelBalance, ANewSpeedReferenceMovesTheTrimNotTheGains) {
  TwoWheelBalancer b(robot_like(), 0.001, 0.05, 1.0);
  const Eigen::MatrixXd K = b.tilt_design().K;
  b.track_speed_reference(0.0);
  EXPECT_EQ(b.speed_reference_mps(), 0.0);
  const TwoWheelTrim t0 = two_wheel_trim(robot_like(), 0.0);
  EXPECT_EQ(b.trim().tilt_rad, t0.tilt_rad);
  EXPECT_EQ(b.trim().torque_sum_Nm, t0.torque_sum_Nm);
  EXPECT_EQ(b.tilt_design().K, K);
}

}  // namespace
}  // namespace inpipe::control
