// Same inputs and seed give the same trajectory bit for bit: run twice, run on two threads at
// once, and replay from the resolved scenario file. A different seed changes the sensor noise and
// so the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

config::Scenario short_default() {
  config::Scenario sc = config::default_scenario();
  sc.goal.distance_m = 0.5;
  sc.goal.timeout_s = 10.0;
  return sc;
}

TEST(Determinism, SameSeedSameTrajectoryAcrossRunsThreadsAndReplay) {
  const config::Scenario sc = short_default();
  const sim::Assets assets = sim::build_assets(sc);
  const std::string first = report::trajectory_csv(sim::run(assets));
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, report::trajectory_csv(sim::run(assets)));

  // Two threads sharing the same immutable assets.
  std::string a, b;
  std::thread ta([&] { a = report::trajectory_csv(sim::run(assets)); });
  std::thread tb([&] { b = report::trajectory_csv(sim::run(assets)); });
  ta.join();
  tb.join();
  EXPECT_EQ(first, a);
  EXPECT_EQ(first, b);

  // The resolved file alone replays the run.
  const std::string resolved = config::write_resolved_yaml(assets.scenario);
  const config::Scenario again = config::load_scenario_text(resolved, "resolved.yaml", ".");
  EXPECT_EQ(resolved, config::write_resolved_yaml(again));
  EXPECT_EQ(first, report::trajectory_csv(sim::run(sim::build_assets(again))));
}

// Predictive rescue in the loop (clearance queries, winch commands, speed overrides): still bit for
// bit, on two threads sharing the assets' clearance scene.
TEST(Determinism, PredictiveRescueSameTrajectoryAcrossRunsAndThreads) {
  config::Scenario sc = short_default();
  sc.goal.distance_m = 0.9;
  obstacles::ObstacleSpec step;
  step.kind = obstacles::ObstacleKind::step;
  step.height_m = 0.010;
  step.length_m = 0.08;
  step.angle_rad = M_PI;           // the crown, under wheel 1
  step.span_rad = 75.0 * M_PI / 180.0;
  config::ObstaclePlacement at;
  at.spec = step;
  at.at_s_m = 1.2;
  sc.obstacles.push_back(at);
  sc.rescue.mode = config::RescueMode::predictive;
  const sim::Assets assets = sim::build_assets(sc);
  const sim::RunResult r = sim::run(assets);
  EXPECT_GE(r.rescue_activations, 1);
  const std::string first = report::trajectory_csv(r);
  std::string a, b;
  std::thread ta([&] { a = report::trajectory_csv(sim::run(assets)); });
  std::thread tb([&] { b = report::trajectory_csv(sim::run(assets)); });
  ta.join();
  tb.join();
  EXPECT_EQ(first, a);
  EXPECT_EQ(first, b);
}

TEST(Determinism, SeedChangesTheNoise) {
  config::Scenario sc = short_default();
  const std::string one = report::trajectory_csv(sim::run(sim::build_assets(sc)));
  sc.sim.seed = 2;
  EXPECT_NE(one, report::trajectory_csv(sim::run(sim::build_assets(sc))));
}

}  // namespace
}  // namespace inpipe
