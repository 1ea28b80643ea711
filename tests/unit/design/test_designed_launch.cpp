// The launch bore of the reported designs (issue 18 item 4; docs/design-study.md, "Launch bores per
// design"): each design's folded outer diameter by the statics (sim/folded.hpp) against a hand
// computation from the paper's geometry (eq. 1-3) with the design's own OB, fold stop, pivot radius
// and wheel, the same diameter measured in the simulation, its smallest launch tube
// (pipes/launch_*mm_to_14in.yaml: the folded diameter rounded up to 0.1 mm; 0.1 mm less is refused
// before the run), and the insertion scenario's two sequences with the design in that tube at
// seeds 1-4, exact outcome counts (a change of the loop that moves one fails here and must be
// re-measured).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/folded.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using namespace inpipe;

const std::string kRoot = INPIPE_SOURCE_DIR;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// A catalog insertion scenario with the designed robot file and the named launch fitting in place of
// the paper robot's and the 345 mm tube (the same text otherwise; the docs give it as a sed command).
config::Scenario insertion_scenario(const std::string& scenario, const std::string& robot_file,
                                    const std::string& launch_file) {
  std::string text = read_text(kRoot + "/benches/scenarios/" + scenario);
  replace_once(text, "../../robots/smartcrawler.yaml", "../../robots/designed/" + robot_file);
  replace_once(text, "../../pipes/launch_345mm_to_14in.yaml", "../../pipes/" + launch_file);
  return config::load_scenario_text(text, scenario + " with " + robot_file, kRoot + "/benches/scenarios");
}

// The fold stop beta_min from theta_max by the paper's geometry, by hand (as in
// tests/integration/test_insertion.cpp): cos(theta) = a sin(beta) / L, L = |(t + a cos b, a sin b)|.
double beta_at_theta(double theta, double t, double a) {
  double lo = 1e-6, hi = kPi / 2 - 1e-6;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double L = std::hypot(t + a * std::cos(mid), a * std::sin(mid));
    (a * std::sin(mid) / L < std::cos(theta) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Reported {
  std::string robot;   // robots/designed/...
  std::string launch;  // pipes/...
  // The design's values, typed from the robot file (the hand computation's inputs).
  double theta_max_deg, a_m, pivot_m, wheel_m;
};

// docs/design-study.md 3.2-3.3: the step's two best designs over seeds (every seed to 3 mm; the
// highest pass rate to 6 mm) and the block's.
const Reported kStep{"design_step_seeds_4.yaml", "launch_328p2mm_to_14in.yaml", 70.3, 0.083, 0.061, 0.071};
const Reported kStepMore{"design_step_seeds_more_3.yaml", "launch_334p2mm_to_14in.yaml", 70.3, 0.083, 0.061, 0.074};
const Reported kBlock{"design_block_seeds_3.yaml", "launch_326p5mm_to_14in.yaml", 65.6, 0.105, 0.058, 0.057};

void expect_folded(const Reported& d) {
  const config::Scenario s = insertion_scenario("insertion_lower_arms_345mm_14in.yaml", d.robot, d.launch);
  const sim::Assets assets = sim::build_assets(s);
  const sim::FoldedStatics f = sim::folded_statics(assets);
  const double t = 0.013;  // spring.t, the paper's (not a study parameter)
  const double b_fold = beta_at_theta(d.theta_max_deg * kDeg, t, d.a_m);
  EXPECT_TRUE(f.reaches_fold_stop) << d.robot;
  EXPECT_GT(f.worst_margin, 1.0) << d.robot;
  EXPECT_NEAR(f.fold_beta_rad, b_fold, 1e-9) << d.robot;
  const double folded_m = 2 * (d.pivot_m + d.a_m * std::sin(b_fold) + d.wheel_m);
  EXPECT_NEAR(f.outer_diameter_m, folded_m, 1e-9) << d.robot;
  // Measured: the base clamped in a 22 in pipe, every string pulled (sim/folded.hpp); 0.5 mm as for
  // the paper's robot (Bullet's joint limit yields by a fraction of a degree).
  const sim::FoldedMeasurement m = sim::measure_folded(s);
  EXPECT_FALSE(m.any_wheel_contact) << d.robot;
  EXPECT_NEAR(m.outer_diameter_m, f.outer_diameter_m, 0.5e-3) << d.robot;
  // The launch tube is the smallest bore on a 0.1 mm grid that holds the folded robot.
  const double bore_m = s.network->inner_diameter_m;
  EXPECT_GE(bore_m, f.outer_diameter_m) << d.launch;
  EXPECT_LT(bore_m - 1e-4, f.outer_diameter_m) << d.launch;
  config::Scenario smaller = s;
  smaller.network->inner_diameter_m = bore_m - 1e-4;
  EXPECT_THROW(sim::build_assets(smaller), InputError) << d.launch;
  std::printf("%s: folded diameter statics %.2f mm (fold stop %.2f deg, winch margin %.1f), simulation %.2f mm, "
              "raised %.2f mm; launch tube %.1f mm\n",
              d.robot.c_str(), f.outer_diameter_m * 1e3, f.fold_beta_rad / kDeg, f.worst_margin,
              m.outer_diameter_m * 1e3, f.raised_outer_diameter_m * 1e3, bore_m * 1e3);
}

std::map<std::string, int> insertion_outcomes(const std::string& scenario, const Reported& d) {
  std::map<std::string, int> n;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    config::Scenario s = insertion_scenario(scenario, d.robot, d.launch);
    s.sim.seed = seed;
    const sim::RunResult r = sim::run(sim::build_assets(s));
    std::printf("%s, %s, seed %llu: %s (%s)\n", scenario.c_str(), d.robot.c_str(),
                static_cast<unsigned long long>(seed), sim::to_string(r.outcome).c_str(), r.outcome_detail.c_str());
    ++n[sim::to_string(r.outcome)];
  }
  return n;
}

TEST(DesignedLaunch, StepDesignFoldedDiameterAndLaunchTube) { expect_folded(kStep); }
TEST(DesignedLaunch, StepMoreDesignFoldedDiameterAndLaunchTube) { expect_folded(kStepMore); }
TEST(DesignedLaunch, BlockDesignFoldedDiameterAndLaunchTube) { expect_folded(kBlock); }

// In its smallest tube each design enters as the paper's robot does in 340.3 mm: with the upper
// wheel on the crown it crosses the reducer, releases, settles and drives its 1.5 m at every seed;
// folded on every string it stands on its two lower wheels and tips in the tube at every seed
// (docs/physics-findings.md section 14: the two lower contacts lie on one line across the pipe).
void expect_insertion(const Reported& d) {
  const std::map<std::string, int> upper_on_wall = insertion_outcomes("insertion_lower_arms_345mm_14in.yaml", d);
  ASSERT_EQ(upper_on_wall.size(), 1u) << d.robot;
  EXPECT_EQ(upper_on_wall.count("passed") ? upper_on_wall.at("passed") : 0, 4) << d.robot;
  const std::map<std::string, int> folded = insertion_outcomes("insertion_345mm_14in.yaml", d);
  ASSERT_EQ(folded.size(), 1u) << d.robot;
  EXPECT_EQ(folded.count("unstable") ? folded.at("unstable") : 0, 4) << d.robot;
}

TEST(DesignedLaunch, StepDesignInItsSmallestTubeSeeds1To4) { expect_insertion(kStep); }
TEST(DesignedLaunch, StepMoreDesignInItsSmallestTubeSeeds1To4) { expect_insertion(kStepMore); }
TEST(DesignedLaunch, BlockDesignInItsSmallestTubeSeeds1To4) { expect_insertion(kBlock); }

}  // namespace
