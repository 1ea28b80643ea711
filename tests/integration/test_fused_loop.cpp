// sensors.localization: fused in the loop (issue 15, milestone 2, item 1). The catalog's 90 deg 1.5D
// bend in a 14 in pipe at seed 1, fused against odometry: the errors are the controllers' s against
// the true s (the monitor's, not the estimator's). Odometry runs long on the straight (the lower
// wheels creep) and leaves the bend some 5 cm ahead; the fused localizer leaves creeping wheels out
// and uses each wheel's contact, and must leave it within 2 cm and at most half odometry's error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

const std::string kRepo = INPIPE_SOURCE_DIR;

// rigid_coulomb: the earlier default contact, stated (meshed wall, Bullet's solver with 30
// iterations, rigid Coulomb), under which the wheels slip in the bend and odometry drifts.
sim::RunResult run_bend(config::Localization loc, bool rigid_coulomb = false) {
  config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/bend_90_1p5D_14in.yaml");
  sc.sensors.localization = loc;
  if (rigid_coulomb) {
    sc.pipe.wall_model = config::WallModel::mesh;
    sc.pipe.wheel_lateral = physics::WheelLateralModel{physics::WheelLateral::coulomb};
    sc.sim.contact_solver = config::ContactSolver::bullet;
    sc.sim.solver_iterations = 30;
  }
  sc.sim.seed = 1;
  return sim::run(sim::build_assets(sc));
}

// The largest |s_est - s| of the recorded samples: a subset of the control ticks the summary's figure
// is taken over, so at most that figure, and close to it (the error changes slowly).
double recorded_max_abs_error_m(const sim::RunResult& r) {
  double m = 0.0;
  for (const sim::Sample& s : r.trajectory) m = std::max(m, std::abs(s.s_est_m - s.s_m));
  return m;
}

// Where the wheels slip (rigid Coulomb in the bend), the fused estimate leaves the bend with less
// than half odometry's error.
TEST(FusedLoop, LeavesTheBendCloserThanOdometryWhereTheWheelsSlip) {
  const sim::RunResult odo = run_bend(config::Localization::odometry, true);
  const sim::RunResult fused = run_bend(config::Localization::fused, true);
  ASSERT_EQ(fused.outcome, sim::Outcome::passed) << fused.outcome_detail;
  ASSERT_EQ(odo.junction_exit_s_errors.size(), 1u);
  ASSERT_EQ(fused.junction_exit_s_errors.size(), 1u);
  EXPECT_EQ(fused.junction_exit_s_errors[0].id, "bend");
  const double e_odo = odo.junction_exit_s_errors[0].s_error_m, e_fused = fused.junction_exit_s_errors[0].s_error_m;
  EXPECT_LT(std::abs(e_fused), 0.02) << "odometry " << e_odo;
  EXPECT_LT(std::abs(e_fused), 0.5 * std::abs(e_odo));
  for (const sim::RunResult* r : {&odo, &fused}) {
    const double rec = recorded_max_abs_error_m(*r);
    EXPECT_LE(rec, r->max_abs_s_error_m + 1e-12);
    EXPECT_GE(rec, 0.95 * r->max_abs_s_error_m);
    EXPECT_EQ(std::abs(r->max_s_error_m), r->max_abs_s_error_m);
  }
  // Nothing slipped grossly on this route.
  EXPECT_TRUE(fused.slip_events.empty());
}

// At the default contact (analytic wall, direct solve, creep) the wheels hardly slip in the bend:
// odometry's own error at the exit is then small, and both estimates leave the bend within the same
// 2 cm as above; neither is claimed better than the other.
TEST(FusedLoop, LeavesTheBendWithinTwoCentimetresAtTheDefaultContact) {
  const sim::RunResult odo = run_bend(config::Localization::odometry);
  const sim::RunResult fused = run_bend(config::Localization::fused);
  ASSERT_EQ(odo.outcome, sim::Outcome::passed) << odo.outcome_detail;
  ASSERT_EQ(fused.outcome, sim::Outcome::passed) << fused.outcome_detail;
  ASSERT_EQ(odo.junction_exit_s_errors.size(), 1u);
  ASSERT_EQ(fused.junction_exit_s_errors.size(), 1u);
  EXPECT_LT(std::abs(odo.junction_exit_s_errors[0].s_error_m), 0.02);
  EXPECT_LT(std::abs(fused.junction_exit_s_errors[0].s_error_m), 0.02);
  EXPECT_TRUE(odo.slip_events.empty());
  EXPECT_TRUE(fused.slip_events.empty());
}

// Ground truth: no error anywhere, the junction still listed.
TEST(FusedLoop, GroundTruthHasNoError) {
  config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/bend_90_1p5D_14in.yaml");
  sc.sensors.localization = config::Localization::ground_truth;
  sc.goal.distance_m = 3.5;  // past the bend's exit (3.34 m of route from s = 0.5 m)
  const sim::RunResult r = sim::run(sim::build_assets(sc));
  EXPECT_EQ(r.max_abs_s_error_m, 0.0);
  ASSERT_EQ(r.junction_exit_s_errors.size(), 1u);
  EXPECT_EQ(r.junction_exit_s_errors[0].s_error_m, 0.0);
}

}  // namespace
}  // namespace inpipe
