// The stabilizer recovers from a large initial pitch or yaw deviation (the paper's simulation
// claims +-25 deg). The test requires at least 10 deg and reports the largest recovered deviation
// found by a scan in 5 deg steps (the monitor's unstable limit is raised to 60 deg for the scan).
#include <gtest/gtest.h>

#include <cstdio>

#include "inpipe/config/load.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

bool recovers(double pitch0_deg, double yaw0_deg) {
  config::Scenario sc = config::default_scenario();
  sc.start.pitch_rad = deg2rad(pitch0_deg);
  sc.start.yaw_rad = deg2rad(yaw0_deg);
  sc.monitor.unstable_angle_rad = deg2rad(60.0);
  sc.goal.distance_m = 1.0;
  sc.goal.timeout_s = 12.0;
  const sim::RunResult r = sim::run(sim::build_assets(sc));
  const bool ok = r.outcome == sim::Outcome::passed && r.max_abs_pitch_deg <= 2.0 && r.max_abs_yaw_deg <= 2.0;
  std::printf("  initial pitch %4.0f deg, yaw %4.0f deg: %s, max |pitch| %.2f, |yaw| %.2f deg after the transient\n",
              pitch0_deg, yaw0_deg, sim::to_string(r.outcome).c_str(), r.max_abs_pitch_deg, r.max_abs_yaw_deg);
  return ok;
}

TEST(Recovery, TenDegreesPitchAndYaw) {
  EXPECT_TRUE(recovers(10.0, 0.0));
  EXPECT_TRUE(recovers(-10.0, 0.0));
  EXPECT_TRUE(recovers(0.0, 10.0));
  EXPECT_TRUE(recovers(0.0, -10.0));
}

TEST(Recovery, LargestRecoveredDeviation) {
  for (const char* axis : {"pitch", "yaw"}) {
    double largest = 0.0;
    for (double a = 10.0; a <= 55.0; a += 5.0) {
      const bool p = axis[0] == 'p';
      if (!recovers(p ? a : 0.0, p ? 0.0 : a)) break;
      largest = a;
    }
    std::printf("[figures] largest recovered initial %s deviation: %.0f deg (scan 10..55 in 5 deg steps)\n", axis, largest);
    EXPECT_GE(largest, 10.0);
  }
}

}  // namespace
}  // namespace inpipe
