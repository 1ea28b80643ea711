// The monitor names every outcome, each provoked by a physical situation, and only `passed` is a
// success.
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/config/load.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

config::Scenario short_run() {
  config::Scenario sc = config::default_scenario();
  sc.goal.distance_m = 0.3;
  sc.goal.timeout_s = 20.0;
  return sc;
}

sim::RunResult run(const config::Scenario& sc, const sim::RunHooks& hooks = {}) {
  return sim::run(sim::build_assets(sc), hooks);
}

// Retracts the upper arm fully from 0.5 s on.
sim::RunHooks retract_upper_arm(const config::Scenario& sc) {
  const double target = sim::build_assets(sc).multibody.beta_min_rad;
  sim::RunHooks h;
  h.before_actuation = [target](std::int64_t tick, sim::RunControls& c) {
    if (tick >= 500) c.winch_target_beta_rad[0] = target;
  };
  return h;
}

TEST(Monitor, PassedWhenTheGoalDistanceIsDriven) {
  const sim::RunResult r = run(short_run());
  EXPECT_EQ(r.outcome, sim::Outcome::passed);
  EXPECT_GE(r.distance_m, 0.3);
}

TEST(Monitor, TimeoutWhenTheGoalIsTooFarForTheTime) {
  config::Scenario sc = short_run();
  sc.goal.timeout_s = 2.0;  // 1 s settle + ramp: about 0.1 m in 2 s
  const sim::RunResult r = run(sc);
  EXPECT_EQ(r.outcome, sim::Outcome::timeout);
  EXPECT_NEAR(r.sim_time_s, 2.0, 1e-9);
  EXPECT_LT(r.distance_m, 0.3);
}

TEST(Monitor, StuckWhenTheBodyCannotMove) {
  config::Scenario sc = short_run();
  sc.start.clamped = true;  // held on a stand: the wheels turn, the robot goes nowhere
  const sim::RunResult r = run(sc);
  EXPECT_EQ(r.outcome, sim::Outcome::stuck) << r.outcome_detail;
  EXPECT_NEAR(r.sim_time_s, sc.start.settle_s + sc.monitor.stuck_window_s, 0.2);
}

TEST(Monitor, LostContactWhenAWheelIsHeldOffTheWall) {
  config::Scenario sc = short_run();
  sc.start.clamped = true;  // the body stays put while the upper wheel is lifted off the wall
  sc.start.settle_s = 10.0;
  const sim::RunResult r = run(sc, retract_upper_arm(sc));
  EXPECT_EQ(r.outcome, sim::Outcome::lost_contact) << r.outcome_detail;
  EXPECT_NE(r.outcome_detail.find("wheel 1"), std::string::npos);
}

TEST(Monitor, UnstableWhenTheUpperWheelLeavesAFreeRobot) {
  config::Scenario sc = short_run();
  sc.start.settle_s = 10.0;
  sc.monitor.lost_contact_s = 10.0;  // let the attitude, not the contact, end the run
  const sim::RunResult r = run(sc, retract_upper_arm(sc));
  EXPECT_EQ(r.outcome, sim::Outcome::unstable) << r.outcome_detail;
  EXPECT_GT(std::max(r.max_abs_pitch_deg_all, r.max_abs_yaw_deg_all), 30.0);
}

TEST(Monitor, PhysicsFaultWhenTheBodyOutrunsTheSpeedLimit) {
  // The monitor's explosion guard: any body speed above monitor.max_speed_mps is a fault, never
  // a success. Provoked here by setting the guard below the drive speed.
  config::Scenario sc = short_run();
  sc.monitor.max_speed_mps = 0.05;
  const sim::RunResult r = run(sc);
  EXPECT_EQ(r.outcome, sim::Outcome::physics_fault) << r.outcome_detail;
  EXPECT_LT(r.distance_m, 0.3);
}

}  // namespace
}  // namespace inpipe
