// Same inputs and seed give the same trajectory bit for bit: run twice, run on two threads at
// once, and replay from the resolved scenario file. A different seed changes the sensor noise and
// so the trajectory.
#include <gtest/gtest.h>

#include <thread>

#include "config/load.hpp"
#include "config/write.hpp"
#include "report/run_files.hpp"
#include "sim/assets.hpp"
#include "sim/run.hpp"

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

TEST(Determinism, SeedChangesTheNoise) {
  config::Scenario sc = short_default();
  const std::string one = report::trajectory_csv(sim::run(sim::build_assets(sc)));
  sc.sim.seed = 2;
  EXPECT_NE(one, report::trajectory_csv(sim::run(sim::build_assets(sc))));
}

}  // namespace
}  // namespace inpipe
