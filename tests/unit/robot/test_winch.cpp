// Self-rescue winch: string geometry, tension-only string, speed-torque-limited spool.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "inpipe/robot/spring.hpp"
#include "inpipe/robot/winch.hpp"

namespace inpipe::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }

// Illustrative geometry (the paper gives no dimensions for the winch): anchor 40 mm along the arm,
// 5 mm dorsal, spool exit 30 mm behind and 5 mm below the pivot, 5 mm spool radius.
WinchGeometry geometry() { return WinchGeometry{0.040, 0.005, -0.030, -0.005, 0.005}; }

RescueWinchParams params() {
  RescueWinchParams p;
  p.motor.gear_ratio = 270.0;
  p.motor.gearbox_efficiency = 0.73;
  p.motor.torque_constant_Nm_per_A = 0.0135;
  p.motor.no_load_current_A = 0.03;
  p.motor.stall_torque_Nm = 2.0;        // -> at most 2.0 / 0.005 = 400 N of string tension
  p.motor.no_load_speed_rad_s = 3.5;    // -> at most 17.5 mm/s of string
  p.motor.max_continuous_torque_Nm = 2.0;
  p.geometry = geometry();
  p.string_stiffness_N_per_m = 2.0e4;
  p.string_damping_N_s_per_m = 20.0;
  return p;
}

TEST(WinchGeometry, MomentArmByHand) {
  // Case 1, arm radial (beta = 90 deg): e = (0, 1), n = (-1, 0).
  //   d = 50 mm, h = 10 mm -> P = (-10, 50) mm; S = (-40, 0) mm.
  //   S - P = (-30, -50), |S - P| = sqrt(900 + 2500) = sqrt(3400) = 58.309519 mm
  //   moment arm = (P x (S - P))_z / |S - P| = ((-10)(-50) - (50)(-30)) / 58.309519
  //              = (500 + 1500) / 58.309519 = 34.299717 mm, positive = folds.
  const WinchGeometry g1{0.050, 0.010, -0.040, 0.0, 0.005};
  EXPECT_NEAR(anchor_point(g1, kPi / 2).x(), -0.010, 1e-15);
  EXPECT_NEAR(anchor_point(g1, kPi / 2).y(), 0.050, 1e-15);
  EXPECT_NEAR(string_length_m(g1, kPi / 2), 0.058309519, 1e-9);
  EXPECT_NEAR(string_moment_arm_m(g1, kPi / 2), 0.034299717, 1e-9);
  // Case 2, arm folded flat (beta = 0): e = (-1, 0), n = (0, -1).
  //   P = (-50, -10) mm; S = (-30, -20) mm; S - P = (20, -10), |S - P| = sqrt(500) = 22.360680 mm
  //   moment arm = ((-50)(-10) - (-10)(20)) / 22.360680 = 700 / 22.360680 = 31.304952 mm
  const WinchGeometry g2{0.050, 0.010, -0.030, -0.020, 0.005};
  EXPECT_NEAR(string_length_m(g2, 0.0), 0.022360680, 1e-9);
  EXPECT_NEAR(string_moment_arm_m(g2, 0.0), 0.031304952, 1e-9);
  // Joint torque: 100 N through 34.3 mm folds with -3.4299717 N m.
  EXPECT_NEAR(winch_joint_torque_Nm(g1, 100.0, kPi / 2), -3.4299717, 1e-7);
  EXPECT_THROW(winch_joint_torque_Nm(g1, -1.0, kPi / 2), std::invalid_argument);
}

TEST(WinchGeometry, MomentArmIsDerivativeOfLength) {
  const WinchGeometry g = geometry();
  for (double b_deg = 5.0; b_deg <= 90.0; b_deg += 5.0) {
    const double b = deg(b_deg), h = 1e-6;
    const double fd = (string_length_m(g, b + h) - string_length_m(g, b - h)) / (2 * h);
    EXPECT_NEAR(string_moment_arm_m(g, b), fd, 1e-8) << b_deg;
    EXPECT_GT(string_moment_arm_m(g, b), 0.0) << "the string must fold the arm at beta " << b_deg;
  }
}

TEST(RescueWinch, SlackGivesZeroTension) {
  const WinchGeometry g = geometry();
  const double b = deg(50.0);
  RescueWinch w(params(), string_length_m(g, b) + 0.010);
  for (double rate : {-20.0, -1.0, 0.0, 1.0, 20.0}) {
    EXPECT_EQ(w.step(1e-3, b, rate), 0.0) << rate;
    EXPECT_TRUE(w.state().slack);
    EXPECT_EQ(w.joint_torque_Nm(w.state().tension_N, b), 0.0);
    EXPECT_EQ(w.state().motor_current_A, 0.0);  // holding, no load, not moving
  }
}

TEST(RescueWinch, SlackSpoolRunsAtNoLoadSpeed) {
  const WinchGeometry g = geometry();
  const double b = deg(50.0);
  const double L0 = string_length_m(g, b) + 0.010;
  RescueWinch w(params(), L0);
  w.command_free_length_m(L0 - 0.005);
  w.step(1e-3, b, 0.0);
  // 3.5 rad/s x 5 mm x 1 ms = 17.5 um per step; the current is the friction current only.
  EXPECT_NEAR(w.state().free_length_m, L0 - 17.5e-6, 1e-15);
  EXPECT_NEAR(w.state().spool_speed_rad_s, 3.5, 1e-12);
  EXPECT_EQ(w.state().tension_N, 0.0);
  EXPECT_NEAR(w.state().motor_current_A, 0.03, 1e-15);
}

TEST(RescueWinch, PayingOutNeverPulls) {
  const WinchGeometry g = geometry();
  const double b = deg(60.0);
  const double Lg = string_length_m(g, b);
  RescueWinch w(params(), Lg - 0.002);  // taut: 2e4 x 2 mm = 40 N
  EXPECT_NEAR(w.step(1e-3, b, 0.0), 40.0, 1e-9);
  w.command_free_length_m(Lg + 0.020);
  double prev_T = w.state().tension_N, prev_free = w.state().free_length_m;
  for (int i = 0; i < 3000; ++i) {
    const double T = w.step(1e-3, b, 0.0);
    EXPECT_GE(T, 0.0);
    EXPECT_LE(T, prev_T + 1e-12);
    EXPECT_GE(w.state().free_length_m, prev_free);
    EXPECT_LE(w.joint_torque_Nm(T, b), 0.0);
    prev_T = T;
    prev_free = w.state().free_length_m;
  }
  EXPECT_EQ(prev_T, 0.0);
  EXPECT_NEAR(w.state().free_length_m, Lg + 0.020, 1e-12);
  // Paying out from slack, even with the arm swinging, stays at zero.
  for (int i = 0; i < 100; ++i) EXPECT_EQ(w.step(1e-3, b, 1.0 * std::sin(0.1 * i)), 0.0);
}

TEST(RescueWinch, TautTensionNeverExceedsMotorLimit) {
  const RescueWinchParams p = params();
  const double r = p.geometry.spool_radius_m;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int limited = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double b = deg(10.0 + 80.0 * U(rng));
    const double Lg = string_length_m(p.geometry, b);
    RescueWinch w(p, std::max(0.0, Lg - 0.05 + 0.06 * U(rng)));
    w.command_free_length_m(std::max(0.0, Lg - 0.05 + 0.1 * U(rng)));
    for (int i = 0; i < 5; ++i) {
      const double T = w.step(1e-3, b, -20.0 + 40.0 * U(rng));
      const double lim = available_torque_Nm(p.motor, w.state().spool_speed_rad_s, +1.0) / r;
      ASSERT_GE(T, 0.0);
      ASSERT_LE(T, lim * (1 + 1e-12)) << "trial " << trial;
      ASSERT_NEAR(w.state().motor_current_A,
                  winding_current_A(p.motor, T * r, w.state().spool_speed_rad_s), 1e-12);
      limited += w.state().torque_limited;
    }
  }
  EXPECT_GT(limited, 100);  // the sweep does exercise the limit
}

TEST(RescueWinch, OverloadBackDrivesAtStallTension) {
  const RescueWinchParams p = params();
  const double b = deg(60.0);
  const double Lg = string_length_m(p.geometry, b);
  RescueWinch w(p, Lg - 0.030);  // 2e4 x 30 mm = 600 N > 400 N the motor can hold
  const double T = w.step(1e-3, b, 0.0);
  EXPECT_NEAR(T, 400.0, 1e-9);   // stall 2 N m / 5 mm
  EXPECT_TRUE(w.state().torque_limited);
  EXPECT_LT(w.state().spool_speed_rad_s, 0.0);            // back-driven
  EXPECT_GT(w.state().free_length_m, Lg - 0.030);         // string pulled off the spool
  // k (Lg - Lfree) + c (0 - dLfree/dt) = 400 N  ->  the stretch left is consistent with the limit
  const double dLfree_dt = -w.state().spool_speed_rad_s * p.geometry.spool_radius_m;
  EXPECT_NEAR(2e4 * (Lg - w.state().free_length_m) - 20.0 * dLfree_dt, 400.0, 1e-9);
  // Back-driven: shaft torque 2 x 0.73 / 270, current = that / k_t + I0 = 0.4005 + 0.03 A
  EXPECT_NEAR(w.state().motor_current_A, 2.0 * 0.73 / 270.0 / 0.0135 + 0.03, 1e-12);
}

TEST(RescueWinch, WindingShorterThanGeometricLengthFolds) {
  const RescueWinchParams p = params();
  const double b = deg(60.0);
  const double Lg = string_length_m(p.geometry, b);
  RescueWinch w(p, Lg);
  w.command_free_length_m(Lg - 0.005);
  double T = 0.0;
  for (int i = 0; i < 1000; ++i) {
    T = w.step(1e-3, b, 0.0);
    EXPECT_LE(T, available_torque_Nm(p.motor, w.state().spool_speed_rad_s, 1.0) / 0.005 + 1e-9);
  }
  // Reached the target (5 mm at <= 17.5 mm/s takes > 0.29 s): 2e4 x 5 mm = 100 N.
  EXPECT_NEAR(w.state().free_length_m, Lg - 0.005, 1e-12);
  EXPECT_NEAR(T, 100.0, 1e-6);
  EXPECT_LT(w.joint_torque_Nm(T, b), 0.0);
  EXPECT_NEAR(w.joint_torque_Nm(T, b), -100.0 * string_moment_arm_m(p.geometry, b), 1e-9);
}

TEST(RescueWinch, FoldsAndReleasesASprungArm) {
  // 1-DOF arm on the paper's spring (k 3 N/mm, t 13 mm, a 82 mm), inertia 1e-4 kg m^2, viscous
  // joint damping; semi-implicit Euler at 10 kHz. Fold from 70 to 30 deg, then release to 70.
  const SpringGeometry sg{3000.0, 0.013, 0.082};
  const RescueWinchParams p = params();
  const double I = 1e-4, b_visc = 0.02, dt = 1e-4;
  double beta = deg(70.0), rate = 0.0;
  RescueWinch w(p, string_length_m(p.geometry, beta) + 0.001);
  auto run = [&](double seconds) {
    for (int i = 0; i < int(seconds / dt); ++i) {
      const double T = w.step(dt, beta, rate);
      const double tau = spring_moment_Nm(sg, beta) + w.joint_torque_Nm(T, beta) - b_visc * rate;
      rate += dt * tau / I;
      beta = std::clamp(beta + dt * rate, 0.0, kPi / 2);
    }
  };
  // Expected rest angle, solved independently: k_s (L_geo(beta) - L_target) * arm(beta) = M_spring(beta)
  // by bisection on beta above the target (the string stretches under the spring load).
  auto equilibrium = [&](double beta_target) {
    const double L_target = string_length_m(p.geometry, beta_target);
    double lo = beta_target, hi = beta_target + deg(10.0);
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double net = spring_moment_Nm(sg, mid) - p.string_stiffness_N_per_m *
                                                          (string_length_m(p.geometry, mid) - L_target) *
                                                          string_moment_arm_m(p.geometry, mid);
      (net > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  w.command_arm_angle_rad(deg(30.0));
  run(3.0);
  const double T_fold = w.state().tension_N;
  std::printf("winch fold to 30 deg: beta %.3f deg (statics %.3f), tension %.2f N, motor %.4f N m, current %.3f A\n",
              beta * 180 / kPi, equilibrium(deg(30.0)) * 180 / kPi, T_fold, w.state().motor_torque_Nm,
              w.state().motor_current_A);
  EXPECT_NEAR(beta, equilibrium(deg(30.0)), deg(0.01));
  EXPECT_GT(beta, deg(30.0));
  // Static balance: T x moment arm = spring moment.
  EXPECT_NEAR(T_fold * string_moment_arm_m(p.geometry, beta), spring_moment_Nm(sg, beta), 1e-6);
  w.command_arm_angle_rad(deg(70.0));
  run(5.0);
  std::printf("winch release to 70 deg: beta %.3f deg (statics %.3f), tension %.2f N\n", beta * 180 / kPi,
              equilibrium(deg(70.0)) * 180 / kPi, w.state().tension_N);
  EXPECT_NEAR(beta, equilibrium(deg(70.0)), deg(0.01));
  EXPECT_GE(w.state().tension_N, 0.0);
}

// Tension mode: a taut string at rest is let out to the commanded tension at no more than the
// no-load speed, then holds it exactly.
TEST(RescueWinch, TensionModeHoldsTheCommandOnAStillArm) {
  const RescueWinchParams p = params();
  const double b = deg(50.0), r = p.geometry.spool_radius_m, dt = 1e-3;
  const double Lg = string_length_m(p.geometry, b);
  RescueWinch w(p, Lg - 0.001);  // taut: 2e4 x 1 mm = 20 N before the command
  w.command_tension_N(5.0);
  EXPECT_TRUE(w.tension_mode());
  // Paying out 0.75 mm at 17.5 mm/s takes 43 steps; the tension falls monotonically meanwhile.
  double T_prev = 20.0 + 1e-9;
  int steps = 0;
  for (; steps < 100; ++steps) {
    const double T = w.step(dt, b, 0.0);
    ASSERT_LE(T, T_prev + 1e-9);
    ASSERT_GE(w.state().spool_speed_rad_s, -p.motor.no_load_speed_rad_s - 1e-12);
    T_prev = T;
    if (std::abs(T - 5.0) < 1e-9) break;
  }
  EXPECT_NEAR(steps, 0.00075 / (p.motor.no_load_speed_rad_s * r * dt), 2.0);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(w.step(dt, b, 0.0), 5.0, 1e-9);
  EXPECT_FALSE(w.state().torque_limited);
  EXPECT_NEAR(w.state().motor_torque_Nm, 5.0 * r, 1e-12);
  // Static: 2e4 (Lg - L_free) = 5 N -> L_free = Lg - 0.25 mm; the damping term shares the tension
  // while the spool still moves, so the length converges (by c / (k dt + c) = 1/2 a step), not dead-beat.
  for (int i = 0; i < 40; ++i) w.step(dt, b, 0.0);
  EXPECT_NEAR(w.state().free_length_m, Lg - 5.0 / 2e4, 1e-12);
  // A position command leaves the tension mode (2.25 mm to pay out: 129 steps).
  w.command_free_length_m(Lg + 0.002);
  EXPECT_FALSE(w.tension_mode());
  for (int i = 0; i < 200; ++i) w.step(dt, b, 0.0);
  EXPECT_EQ(w.state().tension_N, 0.0);
  EXPECT_NEAR(w.state().free_length_m, Lg + 0.002, 1e-12);
}

// Slack at the command: the spool winds in at no more than the no-load speed until the string is
// taut, then holds the tension; the tension never exceeds the command by more than the damping term
// of the step in which the string goes taut, nor the motor limit.
TEST(RescueWinch, TensionModeTakesUpSlackAtTheSpeedLimit) {
  const RescueWinchParams p = params();
  const double b = deg(50.0), r = p.geometry.spool_radius_m, dt = 1e-3;
  const double Lg = string_length_m(p.geometry, b);
  RescueWinch w(p, Lg + 0.003);  // 3 mm slack: at 17.5 mm/s at least 0.17 s
  w.command_tension_N(10.0);
  int slack_steps = 0;
  double T = 0.0;
  for (int i = 0; i < 400; ++i) {
    T = w.step(dt, b, 0.0);
    ASSERT_LE(w.state().spool_speed_rad_s, p.motor.no_load_speed_rad_s + 1e-12);
    ASSERT_LE(T, available_torque_Nm(p.motor, w.state().spool_speed_rad_s, 1.0) / r + 1e-9);
    if (T == 0.0) ++slack_steps;
  }
  EXPECT_GE(slack_steps, static_cast<int>(0.003 / (p.motor.no_load_speed_rad_s * r) / dt) - 1);
  EXPECT_NEAR(T, 10.0, 1e-9);
}

// Compliance: an arm folded by an outside push (an obstacle) keeps about the commanded tension while
// the spool winds in the string it frees; an arm raised by its spring is let out the same way.
TEST(RescueWinch, TensionModeFollowsAMovingArm) {
  const RescueWinchParams p = params();
  const double dt = 1e-3;
  double beta = deg(50.0);
  RescueWinch w(p, string_length_m(p.geometry, beta) - 3.0 / 2e4);
  w.command_tension_N(3.0);
  // 0.2 rad/s folding: the string frees moment_arm x 0.2 = about 8 mm/s, under 17.5 mm/s.
  for (int i = 0; i < 500; ++i) {
    const double rate = -0.2;
    beta += rate * dt;
    const double T = w.step(dt, beta, rate);
    ASSERT_NEAR(T, 3.0, 1e-9) << "step " << i;
  }
  for (int i = 0; i < 500; ++i) {
    const double rate = +0.2;
    beta += rate * dt;
    const double T = w.step(dt, beta, rate);
    ASSERT_NEAR(T, 3.0, 1e-9) << "step " << i;
  }
  // Folding faster than the spool can wind (1 rad/s frees about 40 mm/s): the string goes slack.
  double T = 3.0;
  for (int i = 0; i < 50; ++i) {
    beta -= 1.0 * dt;
    T = w.step(dt, beta, -1.0);
  }
  EXPECT_EQ(T, 0.0);
  EXPECT_NEAR(w.state().spool_speed_rad_s, p.motor.no_load_speed_rad_s, 1e-12);
}

TEST(RescueWinch, RejectsBadInput) {
  RescueWinchParams p = params();
  EXPECT_THROW(RescueWinch(p, -1.0), std::invalid_argument);
  RescueWinch w(p, 0.05);
  EXPECT_THROW(w.command_free_length_m(-0.01), std::invalid_argument);
  EXPECT_THROW(w.command_tension_N(-1.0), std::invalid_argument);
  EXPECT_THROW(w.command_tension_N(std::nan("")), std::invalid_argument);
  EXPECT_THROW(w.step(0.0, 1.0, 0.0), std::invalid_argument);
  p.string_stiffness_N_per_m = 0.0;
  EXPECT_THROW(RescueWinch(p, 0.05), std::invalid_argument);
  p = params();
  p.geometry.spool_radius_m = 0.0;
  EXPECT_THROW(RescueWinch(p, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace inpipe::robot
