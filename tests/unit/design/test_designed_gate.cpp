// The negotiation gate of the reported designs (robots/designed/*.yaml): each robot file loads, and
// run in its scenario at fixed seeds it gives the exact outcome counts docs/design-study.md reports
// (measured with design_study; the commands are there). A change of the loop that moves a count
// fails here and must be re-measured, as tests/negotiation does for the paper's robot.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using namespace inpipe;

const std::string kRoot = INPIPE_SOURCE_DIR;

std::map<std::string, int> outcomes(const std::string& robot_file, const std::string& scenario_file,
                                    const std::vector<std::uint64_t>& seeds) {
  const robot::RobotParams r = config::load_robot_file(kRoot + "/robots/designed/" + robot_file);
  bool designed = false;
  for (const robot::Provenance& p : r.provenance) designed = designed || p.source == robot::Source::designed;
  EXPECT_TRUE(designed) << robot_file;
  std::map<std::string, int> n;
  for (std::uint64_t seed : seeds) {
    config::Scenario s = config::load_scenario_file(kRoot + "/benches/scenarios/" + scenario_file);
    s.robot = r;
    s.sim.seed = seed;
    ++n[sim::to_string(sim::run(sim::build_assets(s)).outcome)];
  }
  return n;
}

// design_tee_branch_check_1: the least two-parameter change that fits the 12 in bore by the
// geometry (theta_max 79.2 deg, OB 93 mm). The phase machine no longer blocks it; it is lost over
// the tee's opening at every seed.
TEST(DesignedGate, TeeBranchCheck1InTheTeeBranchScenario) {
  const auto n = outcomes("design_tee_branch_check_1.yaml", "tee_branch_14x12in.yaml", {1, 2, 3, 4});
  EXPECT_EQ(n.count("passed"), 0u);
  EXPECT_EQ(n.count("stuck"), 0u);  // not blocked before the tee, as the paper's robot is
  ASSERT_EQ(n.count("unstable"), 1u);
  EXPECT_EQ(n.at("unstable"), 4);
}

// The outcome at each height of a sweep file's trials (its seeds), with the robot file's robot
// ("" = the sweep's own robot, the paper's).
std::vector<std::string> sweep_outcomes(const std::string& robot_file, const std::string& sweep_file) {
  const config::Study st = config::load_study_file(kRoot + "/benches/studies/" + sweep_file);
  std::vector<std::string> out;
  for (const config::TrialPoint& p : config::study_trials(st, false)) {
    config::Scenario s = config::trial_scenario(st, p);
    if (!robot_file.empty()) s.robot = config::load_robot_file(kRoot + "/robots/designed/" + robot_file);
    out.push_back(sim::to_string(sim::run(sim::build_assets(s)).outcome));
  }
  return out;
}

// design_step_height's best design (8) and the paper's robot on the full-ring step at 2, 4, 6, 8,
// 10, 15 mm, rescue off, the sweep's one seed per height (docs/design-study.md section 3.2).
TEST(DesignedGate, StepHeight8AgainstThePapersRobot) {
  const std::vector<std::string> best = sweep_outcomes("design_step_height_8.yaml", "design_sweep_step_off.yaml");
  EXPECT_EQ(best, (std::vector<std::string>{"passed", "passed", "passed", "unstable", "stuck", "stuck"}));
  const std::vector<std::string> paper = sweep_outcomes("", "design_sweep_step_off.yaml");
  EXPECT_EQ(paper, (std::vector<std::string>{"passed", "stuck", "stuck", "stuck", "stuck", "stuck"}));
}

// The outcomes, in replicate order, of one (height, rescue mode) point of a sweep file at every
// replicate (the sweep's seeds: the same as in the design study that measured it), with the robot
// file's robot ("" = the sweep's own robot, the paper's).
std::vector<std::string> point_outcomes(const std::string& robot_file, const std::string& sweep_file, double height_mm,
                                        config::RescueMode mode) {
  const config::Study st = config::load_study_file(kRoot + "/benches/studies/" + sweep_file);
  std::vector<std::string> out;
  for (const config::TrialPoint& p : config::study_trials(st, false)) {
    if (std::abs(p.height_m * 1000.0 - height_mm) > 1e-9 || p.mode != mode) continue;
    config::Scenario s = config::trial_scenario(st, p);
    if (!robot_file.empty()) s.robot = config::load_robot_file(kRoot + "/robots/designed/" + robot_file);
    out.push_back(sim::to_string(sim::run(sim::build_assets(s)).outcome));
  }
  EXPECT_EQ(out.size(), static_cast<std::size_t>(st.seeds)) << sweep_file << " " << height_mm << " mm";
  return out;
}

const std::vector<std::string> kAllPassed(8, "passed");

// design_step_seeds_4, the full-ring step's best design over 8 seeds (docs/design-study.md 3.2):
// every seed passes 3 mm, 6 of 8 pass 4 mm; the reactive rescue loses the 2 mm step at 5 seeds
// that the predictive mode passes (3.3). The paper's robot loses 3 mm at every seed.
TEST(DesignedGate, StepSeeds4OverEightSeeds) {
  const std::string f = "design_step_seeds_4.yaml", sweep = "design_sweep_step_seeds.yaml";
  using config::RescueMode;
  EXPECT_EQ(point_outcomes(f, sweep, 3, RescueMode::off), kAllPassed);
  EXPECT_EQ(point_outcomes(f, sweep, 4, RescueMode::off),
            (std::vector<std::string>{"passed", "passed", "passed", "unstable", "passed", "passed", "unstable", "passed"}));
  EXPECT_EQ(point_outcomes(f, sweep, 2, RescueMode::reactive),
            (std::vector<std::string>{"stuck", "passed", "stuck", "passed", "stuck", "stuck", "passed", "stuck"}));
  EXPECT_EQ(point_outcomes(f, sweep, 2, RescueMode::predictive), kAllPassed);
  EXPECT_EQ(point_outcomes("", sweep, 3, RescueMode::off), std::vector<std::string>(8, "stuck"));
}

// design_step_seeds_more_3 (74 mm wheel, 2.9 N/mm), the highest pass rate over 1-6 mm (3.2):
// every seed passes the 6 mm step and none the 7 mm one, but one seed of 8 tips at 2 mm.
TEST(DesignedGate, StepSeedsMore3OverEightSeeds) {
  const std::string f = "design_step_seeds_more_3.yaml", sweep = "design_sweep_step_seeds.yaml";
  using config::RescueMode;
  EXPECT_EQ(point_outcomes(f, sweep, 6, RescueMode::off), kAllPassed);
  EXPECT_EQ(point_outcomes(f, sweep, 7, RescueMode::off), std::vector<std::string>(8, "unstable"));
  EXPECT_EQ(point_outcomes(f, sweep, 2, RescueMode::off),
            (std::vector<std::string>{"passed", "unstable", "passed", "passed", "passed", "passed", "passed", "passed"}));
}

// design_block_seeds_3, the paper's block's best design over 8 seeds (3.2): every seed passes the
// 10 mm block and tips at 11 mm; the paper's robot passes 6 mm and tips at 7 mm.
TEST(DesignedGate, BlockSeeds3OverEightSeeds) {
  const std::string f = "design_block_seeds_3.yaml", sweep = "design_sweep_block_seeds.yaml";
  using config::RescueMode;
  EXPECT_EQ(point_outcomes(f, sweep, 10, RescueMode::off), kAllPassed);
  EXPECT_EQ(point_outcomes(f, sweep, 11, RescueMode::off), std::vector<std::string>(8, "unstable"));
  EXPECT_EQ(point_outcomes("", sweep, 6, RescueMode::off), kAllPassed);
  EXPECT_EQ(point_outcomes("", sweep, 7, RescueMode::off), std::vector<std::string>(8, "unstable"));
}

}  // namespace
