// RunSpec (sim/run_spec.hpp): the scenario's run settings as the loop reads them, in ticks and SI,
// against hand arithmetic on the scenario's values; and the contract that the loop's start reads the
// spec (re-derived after an edit), not the scenario.
#include <cmath>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The default scenario with timing chosen so that every conversion is easy to check by hand.
config::Scenario hand_scenario() {
  config::Scenario sc = config::default_scenario();
  sc.sim.tick_hz = 500;              // dt = 2 ms
  sc.sim.control_every_ticks = 4;    // 8 ms control period
  sc.sim.record_every_ticks = 5;
  sc.sim.seed = 42;
  sc.start.settle_s = 0.75;          // 375 ticks
  sc.monitor.transient_s = 1.5;      // 750 ticks
  sc.goal.timeout_s = 12.0;          // 6000 ticks
  sc.monitor.lost_contact_s = 0.3;   // 150 ticks
  sc.monitor.stuck_window_s = 2.5;   // 1250 ticks
  sc.monitor.unstable_angle_rad = 25.0 * kPi / 180.0;
  sc.goal.speed_mps = 0.15;
  sc.goal.acceleration_mps2 = 0.25;  // 0.25 x 0.002 x 4 = 0.002 m/s per control step
  sc.rescue.mode = config::RescueMode::predictive;
  sc.rescue.horizon_m = 0.4;
  sc.sensors.localization = config::Localization::odometry;
  sc.sensors.encoder_counts_per_rev = 1024;
  return sc;
}

TEST(RunSpec, TicksAndRatesFromTheScenarioByHand) {
  const Assets a = build_assets(hand_scenario());
  const RunSpec& s = a.spec;
  EXPECT_DOUBLE_EQ(a.dt_s, 0.002);
  EXPECT_EQ(s.clock.settle_ticks, 375);
  EXPECT_EQ(s.clock.transient_ticks, 750);
  EXPECT_EQ(s.clock.timeout_ticks, 6000);
  EXPECT_EQ(s.clock.control_every_ticks, 4);
  EXPECT_EQ(s.clock.record_every_ticks, 5);
  EXPECT_NEAR(s.clock.control_period_s, 0.008, 1e-15);
  EXPECT_EQ(s.monitor.lost_contact_ticks, 150);
  EXPECT_EQ(s.monitor.stuck_window_ticks, 1250);
  EXPECT_NEAR(s.monitor.unstable_angle_deg, 25.0, 1e-12);
  EXPECT_NEAR(s.plan.speed_step_mps, 0.002, 1e-15);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_NEAR(s.step.dt_s, 0.002, 1e-15);
}

TEST(RunSpec, SwitchesAndTheRobotsNumbers) {
  const config::Scenario sc = hand_scenario();
  const Assets a = build_assets(sc);
  const RunSpec& s = a.spec;
  EXPECT_TRUE(s.rescue.on);
  EXPECT_TRUE(s.rescue.predictive);
  EXPECT_NEAR(s.rescue.horizon_m, 0.4, 1e-15);
  EXPECT_TRUE(s.sensing.odometry);
  EXPECT_EQ(s.sensing.encoder.counts_per_rev, 1024);
  // The robot file's wheel (52 mm) for odometry and encoders alike.
  EXPECT_NEAR(s.sensing.odometry_params.wheel_radius_m, 0.052, 1e-15);
  EXPECT_NEAR(s.sensing.encoder.wheel_radius_m, 0.052, 1e-15);
  // Friction of a wheel on the wall is the product of the two coefficients (Bullet's rule).
  EXPECT_NEAR(s.actuation.contact_friction, sc.robot.wheel_friction * sc.pipe.wall_friction, 1e-15);
  // The folded reach of the 14in module (tests/unit/sim/test_stance.cpp's hand numbers):
  // R_p + a sin(beta_min) + r_w = 80 + 38.113434 + 52 = 170.113434 mm.
  EXPECT_NEAR(s.plan.phase.min_bore_radius_m, 0.170113434, 1e-8);
  config::Scenario off = sc;
  off.rescue.mode = config::RescueMode::off;
  off.sensors.localization = config::Localization::ground_truth;
  const Assets b = build_assets(off);
  EXPECT_FALSE(b.spec.rescue.on);
  EXPECT_FALSE(b.spec.rescue.predictive);
  EXPECT_FALSE(b.spec.sensing.odometry);
  EXPECT_FALSE(b.spec.sensing.fused);
  // fused: the localizer with this robot's wheel; odometry's switch off. The default stays odometry.
  config::Scenario fused = sc;
  fused.sensors.localization = config::Localization::fused;
  fused.rescue.slip_trigger = true;
  const Assets f = build_assets(fused);
  EXPECT_TRUE(f.spec.sensing.fused);
  EXPECT_FALSE(f.spec.sensing.odometry);
  EXPECT_NEAR(f.spec.sensing.localization.wheel_radius_m, 0.052, 1e-15);
  EXPECT_NEAR(f.spec.sensing.slip.wheel_radius_m, 0.052, 1e-15);
  EXPECT_FALSE(f.spec.sensing.localization.map_update);
  EXPECT_TRUE(f.spec.rescue.slip_trigger);
  EXPECT_FALSE(a.spec.rescue.slip_trigger);
  EXPECT_EQ(config::default_scenario().sensors.localization, config::Localization::fused);
  config::Scenario reactive = sc;
  reactive.rescue.mode = config::RescueMode::reactive;
  const Assets c = build_assets(reactive);
  EXPECT_TRUE(c.spec.rescue.on);
  EXPECT_FALSE(c.spec.rescue.predictive);
}

// Built assets whose scenario is edited run the edit only once the spec is derived again: the
// initial pose follows spec.start (here a 20 deg roll about the pipe's axis, 0.3 m further along).
TEST(RunSpec, TheStartPoseFollowsTheSpecDerivedAgain) {
  Assets a = build_assets(config::default_scenario());
  const physics::InitialState before = initial_state(a);
  a.scenario.start.roll_rad = 20.0 * kPi / 180.0;
  a.scenario.start.axial_position_m += 0.3;
  EXPECT_TRUE(initial_state(a).X_WB.isApprox(before.X_WB, 1e-15)) << "the start reads the spec only";
  a.spec = derive_run_spec(a);
  const physics::InitialState after = initial_state(a);
  // The default pipe is straight along world x: the body moved 0.3 m along x and turned 20 deg about it.
  EXPECT_NEAR(after.X_WB.translation().x() - before.X_WB.translation().x(), 0.3, 1e-12);
  const Eigen::Matrix3d R_rel = before.X_WB.linear().transpose() * after.X_WB.linear();
  const Eigen::AngleAxisd turn(R_rel);
  EXPECT_NEAR(turn.angle(), 20.0 * kPi / 180.0, 1e-9);
  EXPECT_NEAR(std::abs(turn.axis().x()), 1.0, 1e-9);
}

}  // namespace
}  // namespace inpipe::sim
