// Full-loop runs of the Bullet robot with the LQR stabilizer (issue: the robot in a pipe).
// The criteria are the paper's experiments (stabilizing angles within +-2 deg while tracking
// 0.1-0.3 m/s) and the issue's: speed error under 5%, all three wheels in contact > 99% of ticks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "config/load.hpp"
#include "core/euler.hpp"
#include "sim/assets.hpp"
#include "sim/run.hpp"

namespace inpipe {
namespace {

struct DriveCase {
  double diameter_in;
  double speed_mps;
  double incline_deg;
};

std::string name_of(const testing::TestParamInfo<DriveCase>& info) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "D%.0fin_v%.0fcm_s_incline%.0fdeg", info.param.diameter_in,
                info.param.speed_mps * 100, info.param.incline_deg);
  return buf;
}

class Drive : public testing::TestWithParam<DriveCase> {};

TEST_P(Drive, PassesThreeMetresStabilized) {
  const DriveCase c = GetParam();
  config::Scenario sc = config::default_scenario();
  sc.pipe.inner_diameter_m = c.diameter_in * 0.0254;
  sc.pipe.inclination_rad = deg2rad(c.incline_deg);
  sc.goal.speed_mps = c.speed_mps;
  sc.goal.timeout_s = sc.start.settle_s + sc.goal.distance_m / c.speed_mps + 10.0;
  const sim::Assets assets = sim::build_assets(sc);
  const sim::RunResult r = sim::run(assets);
  std::printf("[figures] D=%.0f in v=%.2f m/s incline=%.0f deg: %s, speed %.5f m/s (error %.3f%%), "
              "max |pitch| %.3f deg, max |yaw| %.3f deg, contact %.4f/%.4f/%.4f, module %s\n",
              c.diameter_in, c.speed_mps, c.incline_deg, sim::to_string(r.outcome).c_str(), r.mean_speed_mps,
              100 * r.speed_error_fraction, r.max_abs_pitch_deg, r.max_abs_yaw_deg, r.contact_fraction[0],
              r.contact_fraction[1], r.contact_fraction[2], r.arm_module.c_str());
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_GE(r.distance_m, 3.0);
  EXPECT_LT(r.speed_error_fraction, 0.05);
  EXPECT_LE(r.max_abs_pitch_deg, 2.0);
  EXPECT_LE(r.max_abs_yaw_deg, 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_GT(r.contact_fraction[i], 0.99) << "wheel " << i + 1;
}

INSTANTIATE_TEST_SUITE_P(
    DefaultAnd22Inch, Drive,
    testing::Values(DriveCase{14, 0.1, 0}, DriveCase{14, 0.2, 0}, DriveCase{14, 0.3, 0},
                    DriveCase{14, 0.1, 30}, DriveCase{14, 0.2, 30}, DriveCase{14, 0.3, 30},
                    DriveCase{22, 0.1, 0}, DriveCase{22, 0.2, 0}, DriveCase{22, 0.3, 0},
                    DriveCase{22, 0.1, 30}, DriveCase{22, 0.2, 30}, DriveCase{22, 0.3, 30}),
    name_of);

}  // namespace
}  // namespace inpipe
