// The slip detector on made-up sensors: the IMU's forward acceleration on a slope, the detection
// time of a spin-up against the low-pass's closed-form ramp response, a stall like issue 15's weld
// bead, creep of two wheels, and no false alarm in an hour's worth of noisy rolling.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analytic_route.hpp"
#include "inpipe/control/slip_detector.hpp"
#include "synthetic_drive.hpp"

namespace inpipe::control {
namespace {

using testing::AnalyticRoute;
using testing::deg;
using testing::DriveSpec;

TEST(SlipDetector, ForwardAccelerationRemovesGravityOnASlope) {
  // At rest, nose up 30 deg (body x tilted toward world y about world z): the accelerometer reads
  // -g in the body frame, f_x = +9.81 sin 30 = 4.905 m/s^2, and the forward acceleration is 0.
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(deg(30.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d g(0.0, -9.81, 0.0);
  const Eigen::Vector3d f_rest = R_WB.transpose() * (-g);
  EXPECT_NEAR(f_rest.x(), 4.905, 1e-12);
  EXPECT_NEAR(forward_acceleration_mps2(f_rest, R_WB, g), 0.0, 1e-12);
  // Accelerating at 0.3 m/s^2 along the slope adds exactly that.
  const Eigen::Vector3d f_acc = R_WB.transpose() * (0.3 * R_WB.col(0) - g);
  EXPECT_NEAR(forward_acceleration_mps2(f_acc, R_WB, g), 0.3, 1e-12);
}

TEST(SlipDetector, ValidateRejectsBadParameters) {
  SlipParams p;
  EXPECT_NO_THROW(validate(p));
  p.wheel_speed_fast_s = 0.0;
  EXPECT_THROW(validate(p), std::logic_error);
  p = SlipParams{};
  p.slip_speed_mps = -0.01;
  EXPECT_THROW(validate(p), std::logic_error);
  p = SlipParams{};
  EXPECT_THROW(slip_step(p, slip_step(p, SlipState{}, SlipInput{}).state, SlipInput{}), std::logic_error);  // t not increasing
}

// One wheel's rim speed ramps up at A while the body keeps rolling at v: the fast low-pass's ramp
// response A (t - tau + tau e^{-t/tau}) reaches the gate g = slip_speed + slip_relative v at t_c,
// found here by bisection on that closed form; the event follows slip_hold_s later.
TEST(SlipDetector, SpinUpIsReportedWhenTheRampResponseCrossesTheGatePlusTheHold) {
  const SlipParams p;
  const double dt = 0.001, v = 0.1, A = 2.0, t0 = 2.0;  // A in m/s^2 of rim speed
  SlipState st;
  std::array<double, 3> th{};
  double t_event = -1.0, t_start = -1.0;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * dt;
    SlipInput in;
    in.t_s = t;
    for (int i = 0; i < 3; ++i) {
      double rim = v;
      if (i == 1 && t > t0) rim += A * (t - t0);
      if (k > 0) th[i] += rim * dt / p.wheel_radius_m;
    }
    in.encoder_angle_rad = th;
    in.f_B_mps2 = Eigen::Vector3d(0.0, 9.81, 0.0);  // level, constant speed
    in.wheel_torque_Nm = {0.1, 0.1, 0.1};
    if (k == 0) st.v_body_mps = v;  // already rolling at v
    const SlipStep step = slip_step(p, st, in);
    st = step.state;
    for (const SlipEvent& e : step.output.events) {
      if (e.kind == SlipKind::spin && t_event < 0.0) {
        EXPECT_EQ(e.wheel, 1);
        t_event = e.t_detected_s;
        t_start = e.t_start_s;
      }
    }
    if (t < t0) {
      ASSERT_TRUE(step.output.trusted[0] && step.output.trusted[1] && step.output.trusted[2]) << t;
    }
  }
  const double gate = p.slip_speed_mps + p.slip_relative * v, tau = p.wheel_speed_fast_s;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (A * (mid - tau + tau * std::exp(-mid / tau)) < gate ? lo : hi) = mid;
  }
  const double t_cross = t0 + lo;  // about 0.143 s after the ramp starts
  ASSERT_GT(t_event, 0.0);
  EXPECT_NEAR(t_start, t_cross, 0.003);
  EXPECT_NEAR(t_event, t_cross + p.slip_hold_s, 0.003);
  EXPECT_LT(t_event - t0, 0.5);
}

TEST(SlipDetector, WeldBeadStallIsReportedWithinHalfASecondAndTheIdleWheelsEndIt) {
  // Issue 15: a robot stopped by a weld bead spins its wheels up to 23 rad/s. The body stops within
  // 0.05 s at t = 6 s; every wheel ramps at 50 rad/s^2 from its rolling speed to 23 rad/s.
  AnalyticRoute route;
  route.straight(6.0);
  DriveSpec d;
  d.cruise_mps = 0.2;
  d.s_end_m = 5.9;
  d.t_max_s = 12.0;
  d.stall_t_s = 6.0;
  d.accel_bias_mps2 = 0.01;
  const testing::DriveResult r = testing::drive(route, d);
  double t_stall = -1.0, t_stall_start = -1.0;
  int spins = 0;
  for (const SlipEvent& e : r.slip_events) {
    if (e.kind == SlipKind::spin) ++spins;
    if (e.kind == SlipKind::stall && t_stall < 0.0) {
      t_stall = e.t_detected_s;
      t_stall_start = e.t_start_s;
    }
  }
  EXPECT_EQ(spins, 3);  // one per wheel, and no other event before the stall
  ASSERT_GT(t_stall, 0.0) << "no stall reported";
  EXPECT_LT(t_stall - d.stall_t_s, 0.5);
  EXPECT_GE(t_stall_start, d.stall_t_s);
  EXPECT_LE(t_stall_start, t_stall);
  // It stays a stall to the end (the wheels keep spinning), and no wheel is trusted.
  const testing::DriveSample& last = r.samples.back();
  EXPECT_TRUE(last.stall);
  EXPECT_FALSE(last.trusted[0] || last.trusted[1] || last.trusted[2]);
}

TEST(SlipDetector, StoppedWheelsEndAStallAndTheBodyIsTakenAsStopped) {
  // The stall as above, then the motors stop: the wheels' speed drops to 0 within a few steps; after
  // release_hold_s the slips end and every wheel is trusted again with v_b = 0.
  const SlipParams p;
  const double dt = 0.001;
  SlipState st;
  std::array<double, 3> th{};
  SlipOutput last;
  bool stall_seen = false;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * dt;
    const double rim = t < 2.0 ? 1.2 : 0.0;  // spinning at 23 rad/s, then stopped; the body never moves
    if (k > 0)
      for (double& a : th) a += rim * dt / p.wheel_radius_m;
    SlipInput in;
    in.t_s = t;
    in.encoder_angle_rad = th;
    in.f_B_mps2 = Eigen::Vector3d(0.0, 9.81, 0.0);
    in.wheel_torque_Nm = {0.1, 0.1, 0.1};
    const SlipStep step = slip_step(p, st, in);
    st = step.state;
    last = step.output;
    stall_seen = stall_seen || step.output.stall;
    if (t > 1.0 && t < 2.0) {
      EXPECT_TRUE(step.output.stall) << t;
    }
  }
  EXPECT_TRUE(stall_seen);
  EXPECT_FALSE(last.stall);
  EXPECT_FALSE(last.slipping[0] || last.slipping[1] || last.slipping[2]);
  EXPECT_TRUE(last.trusted[0] && last.trusted[1] && last.trusted[2]);
  EXPECT_NEAR(last.body_speed_mps, 0.0, 1e-3);
}

TEST(SlipDetector, TwoCreepingLowerWheelsAreLeftOutWithoutAnEvent) {
  // The 18 in 3D bend turning up (issue 15): at the 0.05 m/s crossing speed the two lower wheels
  // turn 25 % faster than they roll, the upper one rolls. The reference is the slowest driving wheel,
  // so the upper wheel carries odometry and the lower ones are not trusted, but it is creep, not a
  // slip event (0.0125 m/s is below the gross gate).
  AnalyticRoute route;
  route.straight(3.0);
  DriveSpec d;
  d.cruise_mps = 0.05;
  d.s_end_m = 2.0;
  d.slip_ratio = {0.0, 0.25, 0.25};
  const testing::DriveResult r = testing::drive(route, d);
  EXPECT_TRUE(r.slip_events.empty());
  int upper_only = 0, n = 0;
  for (const testing::DriveSample& smp : r.samples) {
    if (smp.t_s < 3.0) continue;  // after the start-up transient
    ++n;
    upper_only += smp.trusted[0] && !smp.trusted[1] && !smp.trusted[2];
  }
  EXPECT_GT(upper_only, 0.99 * n);
}

TEST(SlipDetector, NoFalseAlarmWhileRollingWithNoisySensors) {
  // Rolling without slip at the crossing and the cruise speed, with the default sensor noise and a
  // 1000-count encoder, for 120 s each: no event, and every wheel trusted on at least 99 % of steps.
  for (const double v : {0.05, 0.2}) {
    AnalyticRoute route;
    route.straight(30.0);
    DriveSpec d;
    d.cruise_mps = v;
    d.s_end_m = 29.0;
    d.t_max_s = 120.0;
    d.accel_noise_mps2 = 0.05;
    d.accel_bias_mps2 = 0.01;
    const testing::DriveResult r = testing::drive(route, d);
    EXPECT_TRUE(r.slip_events.empty()) << v;
    long trusted = 0;
    for (const testing::DriveSample& smp : r.samples) trusted += smp.trusted[0] + smp.trusted[1] + smp.trusted[2];
    EXPECT_GT(static_cast<double>(trusted), 0.99 * 3.0 * r.samples.size()) << v;
  }
}

}  // namespace
}  // namespace inpipe::control
