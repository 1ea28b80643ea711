// Newton's second law at rest, as a check of the contact forces the testbed reports: a robot
// holding station in the pipe is pushed by the wall exactly as much as gravity and the flow push it
// the other way. Both friction directions and the normal impulses of every contact point enter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inpipe/config/load.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

void expect_wall_balances_weight_and_drag(double incline_deg) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.inclination_rad = deg2rad(incline_deg);
  sc.start.settle_s = 3.0;  // hold station the whole run
  sc.goal.timeout_s = 2.0;
  sc.sim.record_every_ticks = 1;
  sc.sensors = {};
  const sim::Assets a = sim::build_assets(sc);
  const sim::RunResult r = sim::run(a);
  ASSERT_EQ(r.outcome, sim::Outcome::timeout) << r.outcome_detail;

  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& s : r.trajectory)
    if (s.t_s >= 1.0) {
      mean += s.wheel_force_P_N;
      ++n;
    }
  mean /= n;
  // Expected, in the pipe frame: the wall carries the weight's components and the drag at rest.
  const double weight_N = a.model.mass_kg * sim::kGravity_mps2;
  const double alpha = sc.pipe.inclination_rad;
  const double drag_at_rest_N = a.drag.coeff_N_s2_per_m2 * a.flow_velocity_mps * a.flow_velocity_mps;
  const Eigen::Vector3d expected(drag_at_rest_N + weight_N * std::sin(alpha), weight_N * std::cos(alpha), 0.0);
  std::printf("[figures] incline %.0f deg: wall force on the wheels (%.3f, %.3f, %.3f) N, expected (%.3f, %.3f, 0)\n",
              incline_deg, mean.x(), mean.y(), mean.z(), expected.x(), expected.y());
  EXPECT_NEAR(mean.x(), expected.x(), 0.03 * expected.norm());
  EXPECT_NEAR(mean.y(), expected.y(), 0.03 * expected.norm());
  EXPECT_NEAR(mean.z(), 0.0, 0.03 * expected.norm());
}

TEST(Forces, TheWallBalancesWeightAndDragAtRestHorizontal) { expect_wall_balances_weight_and_drag(0.0); }
TEST(Forces, TheWallBalancesWeightAndDragAtRestOnThirtyDegrees) { expect_wall_balances_weight_and_drag(30.0); }

}  // namespace
}  // namespace inpipe
