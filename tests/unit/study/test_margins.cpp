// Margins, failure places and the artefact check's pieces on hand-made runs and scenarios: each
// figure is the one worked out by hand from the samples given.
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/study/artefact.hpp"
#include "inpipe/study/margins.hpp"

namespace {

using namespace inpipe;
using namespace inpipe::study;

sim::Sample sample(double s_m, const char* phase, std::array<double, 3> normal_N,
                   std::array<double, 3> clearance_m = {NAN, NAN, NAN}) {
  sim::Sample smp;
  smp.s_m = s_m;
  smp.phase = phase;
  smp.normal_force_N = normal_N;
  smp.clearance_distance_m = clearance_m;
  return smp;
}

TEST(Margins, FromTheSamplesAndTheRunsFigures) {
  sim::RunResult run;
  // The settle sample's 0.5 N is not in the drive; the drive's smallest is 1.25 N (wheel 3).
  run.trajectory = {sample(0.5, "settle", {0.5, 4, 4}), sample(0.6, "straight", {3, 2, 1.25}),
                    sample(0.7, "straight", {3, 2.5, 2}, {0.4, NAN, 0.35}), sample(0.8, "rescue", {0, 2, 2}, {NAN, 0.2, NAN})};
  run.trajectory.back().normal_force_N = {2, 3, 1.5};
  run.max_abs_pitch_deg_all = 4.5;
  run.max_abs_yaw_deg_all = 7.25;
  run.max_friction_use = {0.3, 0.8, 0.55};
  run.distance_m = 1.2;
  for (sim::Sample& smp : run.trajectory) smp.friction_force_N = {1, 1, 1};
  run.trajectory[1].friction_force_N = {2, 3, 1.25};
  config::Scenario sc;
  sc.goal.distance_m = 1.6;
  sc.robot.wheel_friction = 0.5;
  sc.pipe.wall_friction = 1.0;
  const TrialMargins m = trial_margins(run, sc);
  // Traction use per drive sample: (2 + 3 + 1.25) / (0.5 x 6.25) = 2 (a sliding robot); (1 + 1 + 1) /
  // (0.5 x 7.5) = 0.8; the last (1 + 1 + 1) / (0.5 x 6.5) = 0.923. The settle sample's is not counted.
  EXPECT_DOUBLE_EQ(m.max_traction_use, 2.0);
  EXPECT_DOUBLE_EQ(m.min_wheel_normal_N, 1.25);
  EXPECT_DOUBLE_EQ(m.max_tilt_deg, 7.25);
  EXPECT_DOUBLE_EQ(m.max_friction_use, 0.8);
  EXPECT_DOUBLE_EQ(m.min_clearance_ahead_m, 0.2);
  EXPECT_NEAR(m.short_of_goal_m, 0.4, 1e-12);
  run.distance_m = 1.7;  // beyond the goal: nothing short
  EXPECT_EQ(trial_margins(run, sc).short_of_goal_m, 0.0);
  const RunEnd end = run_end(run);
  EXPECT_EQ(end.s_m, 0.8);
  EXPECT_EQ(end.phase, "rescue");
}

TEST(Margins, UndefinedWithoutDriveOrLookAhead) {
  sim::RunResult run;
  run.trajectory = {sample(0.5, "settle", {1, 1, 1})};
  const TrialMargins m = trial_margins(run, config::Scenario{});
  EXPECT_TRUE(std::isnan(m.min_wheel_normal_N));
  EXPECT_TRUE(std::isnan(m.min_clearance_ahead_m));
  EXPECT_TRUE(std::isnan(m.max_traction_use));
  EXPECT_EQ(run_end(sim::RunResult{}).phase, "settle");
}

TEST(Margins, FailurePlaceAgainstTheObstacleWindow) {
  config::Scenario sc;
  EXPECT_EQ(failure_place(1.0, "straight", sc, nullptr), "no_obstacle");
  config::ObstaclePlacement o;
  o.at_s_m = 1.2;
  o.spec.length_m = 0.3;
  sc.obstacles.push_back(o);
  // The window is [1.2 - 0.3, 1.2 + 0.3 + 0.3] = [0.9, 1.8].
  EXPECT_EQ(failure_place(0.89, "straight", sc, nullptr), "before_obstacle");
  EXPECT_EQ(failure_place(0.91, "straight", sc, nullptr), "at_obstacle");
  EXPECT_EQ(failure_place(1.79, "rescue", sc, nullptr), "at_obstacle");
  EXPECT_EQ(failure_place(1.81, "straight", sc, nullptr), "after_obstacle");
  EXPECT_EQ(failure_place(1.0, "settle", sc, nullptr), "settle");
}

TEST(Artefact, HalfStepKeepsThePeriodsInSeconds) {
  config::Scenario sc;
  sc.sim.tick_hz = 1000;
  sc.sim.control_every_ticks = 1;
  sc.sim.record_every_ticks = 10;
  sc.rescue.clearance_every_ticks = 10;
  sc.rescue.clearance_max_every_ticks = 100;
  const config::Scenario h = half_step_scenario(sc);
  EXPECT_EQ(h.sim.tick_hz, 2000);
  EXPECT_EQ(h.sim.control_every_ticks, 2);
  EXPECT_EQ(h.sim.record_every_ticks, 20);
  EXPECT_EQ(h.rescue.clearance_every_ticks, 20);
  EXPECT_EQ(h.rescue.clearance_max_every_ticks, 200);
  sc.sim.solver_iterations = 30;
  EXPECT_EQ(converged_solver_scenario(sc).sim.solver_iterations, 300);
  sc.sim.solver_iterations = 500;  // already more: kept
  EXPECT_EQ(converged_solver_scenario(sc).sim.solver_iterations, 500);
}

TEST(Artefact, Verdicts) {
  EXPECT_EQ(artefact_verdict("passed", {}), "-");
  EXPECT_EQ(artefact_verdict("unstable", {{"half_step", "unstable"}, {"converged_solver", "stuck"}}), "held");
  EXPECT_EQ(artefact_verdict("unstable", {{"half_step", "passed"}, {"converged_solver", "unstable"}}), "artefact");
  EXPECT_EQ(artefact_verdict("stuck", {{"half_step", "stuck"}, {"converged_solver", "passed"}}), "artefact");
  EXPECT_EQ(artefact_verdict("stuck", {{"half_step", "error"}, {"converged_solver", "stuck"}}), "held");
}

}  // namespace
