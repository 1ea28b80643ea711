// Insertion and extraction through a launch fitting (issue 18 item 4; sim/insertion.hpp,
// sim/folded.hpp): the folded outer diameter by the statics against a hand computation from the
// paper's geometry (eq. 1-3) and the robot file's numbers, the same diameter measured in the
// simulation against the statics, and the catalog's insertion and extraction runs against what the
// statics of a robot on two wheels predicts.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/folded.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::sim {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The paper's geometry by hand (Sec. III-A, Fig. 2): A at t from O, B at a along the arm, the arm at
// beta from the horizontal; spring length L = sqrt((t + a cos b)^2 + (a sin b)^2) (eq. 3), the angle
// theta between the vertical and the spring line has cos(theta) = a sin(b) / L, and the spring's
// moment about O is F t cos(theta) (eq. 1) with F = k (L - sqrt(a^2 - t^2)).
struct Hand {
  double k = 3000.0, t = 0.013, a = 0.082;  // robots/smartcrawler.yaml: paper, Sec. III-A
  double L(double b) const { return std::hypot(t + a * std::cos(b), a * std::sin(b)); }
  double cos_theta(double b) const { return a * std::sin(b) / L(b); }
  double spring_moment(double b) const { return k * (L(b) - std::sqrt(a * a - t * t)) * t * cos_theta(b); }
  // beta at a given theta, by bisection (cos theta grows with beta over (0, 90 deg)).
  double beta_at_theta(double theta) const {
    double lo = 1e-6, hi = kPi / 2 - 1e-6;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (cos_theta(mid) < std::cos(theta) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  // The string from the spool exit S = (-60, -10) mm to the anchor P = d e + h n, e = (-cos b, sin b),
  // n = (-sin b, -cos b), d = 40 mm, h = 5 mm (robot file, assumed): its moment arm about O.
  double string_arm(double b) const {
    const double d = 0.040, h = 0.005, su = -0.060, sw = -0.010;
    const double pu = -d * std::cos(b) - h * std::sin(b), pw = d * std::sin(b) - h * std::cos(b);
    const double du = su - pu, dw = sw - pw, n = std::hypot(du, dw);
    return (pu * dw - pw * du) / n;
  }
};

config::Scenario scenario(const std::string& rel) { return config::load_scenario_file(kSource + "/" + rel); }

TEST(FoldedDiameter, StaticsOfThePapersRobotMatchTheHandComputation) {
  const Hand h;
  const Assets a = build_assets(scenario("benches/scenarios/default.yaml"));
  const FoldedStatics f = folded_statics(a);
  // The stops from the paper's theta range 20-66 deg.
  const double b_fold = h.beta_at_theta(66 * kDeg), b_raised = h.beta_at_theta(20 * kDeg);
  EXPECT_NEAR(a.stance_geometry.beta_min_rad, b_fold, 1e-9);
  EXPECT_NEAR(a.stance_geometry.beta_max_rad, b_raised, 1e-9);
  // The rescue motor's stall torque (8.58 N mm x 270 x 0.59, robot file) on the 5 mm spool.
  const double tension_N = 8.58e-3 * 270 * 0.59 / 0.005;
  EXPECT_NEAR(f.tension_limit_N, tension_N, 1e-9);
  // Worst margin over the stroke, by hand on a fine grid.
  double worst = 1e9;
  for (int i = 0; i <= 4000; ++i) {
    const double b = b_raised + (b_fold - b_raised) * i / 4000.0;
    worst = std::min(worst, tension_N * h.string_arm(b) / h.spring_moment(b));
  }
  EXPECT_NEAR(f.worst_margin, worst, 1e-3 * worst);
  EXPECT_GT(worst, 1.0);
  EXPECT_TRUE(f.reaches_fold_stop);
  EXPECT_NEAR(f.fold_beta_rad, b_fold, 1e-12);
  // Folded reach: the 14 in module's 80 mm pivot radius + a sin(beta_fold) + the 52 mm wheel.
  const double reach = 0.080 + 0.082 * std::sin(b_fold) + 0.052;
  EXPECT_NEAR(f.outer_diameter_m, 2 * reach, 1e-9);
  EXPECT_NEAR(f.raised_outer_diameter_m, 2 * (0.080 + 0.082 * std::sin(b_raised) + 0.052), 1e-9);
  std::printf("folded statics (default robot, 14in module): tension limit %.1f N, worst margin %.2f at beta %.2f deg, "
              "fold tension %.1f N, folded diameter %.2f mm, raised %.2f mm\n",
              f.tension_limit_N, f.worst_margin, f.worst_margin_beta_rad / kDeg, fold_tension_N(a),
              f.outer_diameter_m * 1e3, f.raised_outer_diameter_m * 1e3);
}

// The measurement agrees with the statics within 0.5 mm of diameter: the arm settles on its fold stop
// (Bullet's joint limit yields by a fraction of a degree under the string's pull; 0.5 mm of
// diameter is 0.4 deg of arm angle at the fold stop).
void expect_measured_matches_statics(const std::string& rel) {
  const config::Scenario s = scenario(rel);
  const FoldedStatics f = folded_statics(build_assets(s));
  const FoldedMeasurement m = measure_folded(s);
  EXPECT_FALSE(m.any_wheel_contact) << rel;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.beta_rad[i], f.fold_beta_rad, 0.4 * kDeg) << rel << " arm " << i + 1;
  EXPECT_NEAR(m.outer_diameter_m, f.outer_diameter_m, 0.5e-3) << rel;
  std::printf("%s: folded diameter statics %.2f mm, simulation %.2f mm (arms %.2f %.2f %.2f deg, stop %.2f deg)\n",
              rel.c_str(), f.outer_diameter_m * 1e3, m.outer_diameter_m * 1e3, m.beta_rad[0] / kDeg,
              m.beta_rad[1] / kDeg, m.beta_rad[2] / kDeg, f.fold_beta_rad / kDeg);
  // The strings hold the spring at the fold stop: tension above the spring moment's share.
  for (int i = 0; i < 3; ++i) EXPECT_GT(m.string_tension_N[i], 0.0) << rel << " arm " << i + 1;
}

TEST(FoldedDiameter, MeasuredInAWidePipeMatchesTheStatics) {
  expect_measured_matches_statics("benches/scenarios/default.yaml");
  expect_measured_matches_statics("benches/scenarios/straight_9in.yaml");
}

// A robot whose upper wheel is off the wall stands on the two lower wheels, whose contacts lie on one
// line across the pipe (both lower arms on the same stop): no moment about that line balances a
// centre of mass that is not exactly above it, so the folded robot cannot stand. The insertion run
// ends `unstable` while still folded in the fitting, before the release.
TEST(Insertion, TheFoldedPapersRobotTipsInTheFitting) {
  const config::Scenario s = scenario("benches/scenarios/insertion_345mm_14in.yaml");
  const Assets a = build_assets(s);
  const physics::InitialState init = initial_state(a);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(init.beta_rad[i], a.stance_geometry.beta_min_rad, 1e-12);
  const RunResult r = run(a);
  EXPECT_EQ(r.outcome, Outcome::unstable) << r.outcome_detail;
  EXPECT_LT(r.trajectory.back().s_m, s.insertion.release_at_m);
  EXPECT_EQ(r.trajectory.back().phase, "insertion_push");
  EXPECT_EQ(r.trajectory.back().contact[0], 0);  // the upper wheel off the crown
}

// With the upper string paid out the upper wheel rides the fitting's crown (the V stance, held by
// the stabilizer): the robot crosses the reducer on its own wheels, releases in the main, settles and
// drives its goal; the upper wheel stays on the wall throughout.
TEST(Insertion, WithTheUpperWheelOnTheWallTheRobotEntersTheMainAndDrives) {
  const config::Scenario s = scenario("benches/scenarios/insertion_lower_arms_345mm_14in.yaml");
  const RunResult r = run(build_assets(s));
  EXPECT_EQ(r.outcome, Outcome::passed) << r.outcome_detail;
  double released_at_m = -1.0;
  std::string last_phase;
  for (const Sample& x : r.trajectory) {
    if (x.phase == "insertion_release" && released_at_m < 0) released_at_m = x.s_m;
    if (x.phase.rfind("insertion_", 0) == 0) EXPECT_NEAR(x.beta_rad[1], r.trajectory.front().beta_rad[1], 0.5 * kDeg);
    last_phase = x.phase;
  }
  EXPECT_GE(released_at_m, s.insertion.release_at_m);
  EXPECT_LT(released_at_m, s.insertion.release_at_m + 0.01);
  EXPECT_EQ(last_phase, "drive");
  EXPECT_GT(r.contact_fraction[0], 0.99);
}

// Extraction: the robot stops near the believed stop point, and tips once the fold lifts its upper
// wheel (the same two-wheel statics), short of the fitting.
TEST(Extraction, ThePapersRobotStopsFoldsAndTips) {
  const config::Scenario s = scenario("benches/scenarios/extraction_14in_345mm.yaml");
  const RunResult r = run(build_assets(s));
  EXPECT_EQ(r.outcome, Outcome::unstable) << r.outcome_detail;
  EXPECT_EQ(r.trajectory.back().phase, "insertion_fold");
  EXPECT_NEAR(r.trajectory.back().s_m, s.insertion.stop_at_m, 0.15);
  bool stopped = false;
  for (const Sample& x : r.trajectory) stopped = stopped || x.phase == "insertion_stop";
  EXPECT_TRUE(stopped);
}

// A launch bore below the folded diameter cannot hold the robot: the start is refused (exit 2).
TEST(Insertion, ABoreBelowTheFoldedDiameterIsRefused) {
  config::Scenario s = scenario("benches/scenarios/insertion_345mm_14in.yaml");
  const double folded = folded_statics(build_assets(s)).outer_diameter_m;
  s.network->inner_diameter_m = folded - 0.5e-3;
  EXPECT_THROW(build_assets(s), InputError);
  s.network->inner_diameter_m = folded + 0.5e-3;
  EXPECT_NO_THROW(build_assets(s));
}

// The resolved file of an insertion run names its keys and reloads to the same values; a run
// without one writes no insertion section.
TEST(Insertion, ResolvedFileRoundTrips) {
  const config::Scenario s = scenario("benches/scenarios/insertion_345mm_14in.yaml");
  const std::string text = config::write_resolved_yaml(s);
  EXPECT_NE(text.find("insertion:\n  mode: insert\n"), std::string::npos);
  const config::Scenario back = config::load_scenario_text(text, "resolved.yaml", kSource + "/robots");
  EXPECT_EQ(back.insertion.mode, config::InsertionMode::insert);
  EXPECT_EQ(back.insertion.release_at_m, s.insertion.release_at_m);
  EXPECT_EQ(back.insertion.push_force_N, s.insertion.push_force_N);
  const std::string again = config::write_resolved_yaml(back);
  EXPECT_EQ(again.substr(again.find("\ninsertion:")), text.substr(text.find("\ninsertion:")));
  EXPECT_EQ(config::write_resolved_yaml(scenario("benches/scenarios/default.yaml")).find("insertion:"),
            std::string::npos);
}

}  // namespace
}  // namespace inpipe::sim
