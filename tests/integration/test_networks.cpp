// Pipe networks, sediment and obstacles in the full loop and in Bullet:
//  - every catalog scenario loads and its assets build (networks validate, routes resolve,
//    octree files match their recipes);
//  - the straight catalog scenarios with sediment under a wheel pass with every wheel in contact;
//  - the surface Bullet collides with agrees with the octree to within the octree's resolution
//    (rays cast in Bullet against sediment_top_from_octree, an independent read of the octree);
//  - the utility route's length equals the sum of its segments, computed by hand;
//  - the catalog's bends pass with the phase machine, its tee runs pass rolled so that the opening
//    lies between two wheels (and the 14 in one is lost outside its roll window), its tee branches
//    end stuck before the tee (no arm module fits their bore).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

namespace fs = std::filesystem;
const std::string kRepo = INPIPE_SOURCE_DIR;

std::vector<std::string> catalog_scenarios() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kRepo + "/benches/scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Catalog, EveryScenarioLoadsAndItsAssetsBuild) {
  const auto files = catalog_scenarios();
  ASSERT_GE(files.size(), 10u);
  int with_network = 0, with_sediment = 0, with_obstacles = 0;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const config::Scenario sc = config::load_scenario_file(f);
    const sim::Assets a = sim::build_assets(sc);
    EXPECT_GT(a.wall->triangle_count(), 0u);
    with_network += sc.network.has_value();
    with_sediment += !a.sediment.empty();
    with_obstacles += !a.obstacles.empty();
  }
  // The issue asks for at least five runnable catalog scenarios incl. sediment, bend, tee, reducer,
  // riser: count what the catalog holds rather than trust the file names.
  EXPECT_GE(with_network, 5);
  EXPECT_GE(with_sediment, 3);
  EXPECT_GE(with_obstacles, 2);
}

// The straight scenarios with sediment under a wheel: the foundation robot (stabilizer only) drives
// them, never losing a wheel's contact.
class SedimentDrive : public ::testing::TestWithParam<const char*> {};

TEST_P(SedimentDrive, PassesWithEveryWheelInContact) {
  const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/" + GetParam() + ".yaml");
  const sim::Assets a = sim::build_assets(sc);
  ASSERT_EQ(a.sediment.size(), 1u);
  // The deposit really is under wheel 2's track: the robot starts rolled so wheel 2 is at the floor.
  ASSERT_NEAR(sc.start.roll_rad, M_PI / 3.0, 1e-12);
  const sim::RunResult r = sim::run(a);
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  // Every recorded sample after the first tick (when contacts are first made) has all three wheels
  // on the wall or the sediment.
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.tick == 0) continue;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(smp.contact[i], 1) << "wheel " << i + 1 << " off at t = " << smp.t_s;
  }
  EXPECT_LT(r.max_abs_pitch_deg, 2.0);
  EXPECT_LT(r.max_abs_yaw_deg, 2.0);
  // Wheel 2 rode on the deposit: the body rose off its Y-stance height while over it.
  double min_y = 1e9, max_y = -1e9;
  for (const sim::Sample& smp : r.trajectory) {
    const double x_D = smp.s_m - sc.sediment[0].at_s_m;
    if (x_D < 0.3 * sc.sediment[0].recipe.length_m || x_D > 0.7 * sc.sediment[0].recipe.length_m) continue;
    min_y = std::min(min_y, smp.offset_y_m);
    max_y = std::max(max_y, smp.offset_y_m);
  }
  double before = 0.0;
  int n = 0;
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.s_m > sc.sediment[0].at_s_m - 0.5 && smp.s_m < sc.sediment[0].at_s_m - 0.2) {
      before += smp.offset_y_m;
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  before /= n;
  // A rise of at least a third of the deposit's base thickness (the rise is smaller than the deposit:
  // the floor wheel is on a trailing arm and the body tilts up the upper arms' springs).
  EXPECT_GT(max_y - before, 0.0025) << "body did not rise over the deposit";
}

INSTANTIATE_TEST_SUITE_P(Catalog, SedimentDrive,
                         ::testing::Values("straight_sediment_bed", "straight_sediment_mound", "straight_sediment_dunes"));

// Rays cast straight down (-y_D) in Bullet over the deposit meet the sediment surface within one
// resolution of the top of the octree column below (outside the rim, where the surface dives
// into the wall; the bound is documented in obstacles/sediment.hpp).
TEST(SedimentInBullet, SurfaceAgreesWithTheOctreeToItsResolution) {
  for (const char* name : {"straight_sediment_mound", "straight_sediment_dunes", "straight_sediment_bed"}) {
    SCOPED_TRACE(name);
    const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/" + name + ".yaml");
    const sim::Assets a = sim::build_assets(sc);
    ASSERT_EQ(a.sediment.size(), 1u);
    const sim::PlacedSediment& d = a.sediment[0];
    const double res = d.octree->getResolution();
    const double R = 0.5 * d.recipe.pipe_inner_diameter_m;
    const physics::PhysicsWorld world(a.multibody, a.wall, sim::step_spec(a), sim::initial_state(a));
    Rng rng(42);
    int tested = 0;
    double worst = 0.0;
    for (int n = 0; n < 20000 && tested < 400; ++n) {
      const double x = d.recipe.length_m * rng.uniform01();
      const double z = 0.1 * R * (2.0 * rng.uniform01() - 1.0);  // the floor's middle, away from the rim
      // Require sediment in the 5 x 5 columns around (the smoothing window) so the bound applies.
      bool all = true;
      for (int di = -3; di <= 3 && all; ++di)
        for (int dk = -3; dk <= 3 && all; ++dk)
          all = std::isfinite(obstacles::sediment_top_from_octree(*d.octree, x + di * res, z + dk * res));
      if (!all) continue;
      const double top = obstacles::sediment_top_from_octree(*d.octree, x, z);
      const Eigen::Vector3d from = d.X_WD * Eigen::Vector3d(x, -R + 0.08, z);
      const Eigen::Vector3d to = d.X_WD * Eigen::Vector3d(x, -R - 0.01, z);
      const auto hit = world.ray_cast(from, to);
      ASSERT_TRUE(hit.has_value()) << "no surface under x = " << x << ", z = " << z;
      const double y_hit = (d.X_WD.inverse() * *hit).y();
      worst = std::max(worst, std::abs(y_hit - top));
      EXPECT_LE(std::abs(y_hit - top), res) << "x = " << x << ", z = " << z;
      ++tested;
    }
    EXPECT_GE(tested, 100);
    std::cout << "[figures] " << name << ": " << tested << " rays, worst |Bullet - octree top| " << worst * 1e3
              << " mm at " << res * 1e3 << " mm resolution\n";
  }
}

// pipes/utility_route_14in.yaml taken straight through its tee: the route's length is the sum of
// its straights, the tee's run and the reducer, and its bends' arcs (angle x centreline radius),
// with radius_D multiples of the 14 in bore.
TEST(UtilityRoute, LengthIsTheSumOfItsSegments) {
  const std::string yaml = "name: u\nrobot: {file: " + kRepo + "/robots/smartcrawler.yaml}\nnetwork: {file: " + kRepo +
                           "/pipes/utility_route_14in.yaml}\nroute: {tee_a: run}\n";
  const config::Scenario sc = config::load_scenario_text(yaml, "u.yaml", kRepo);
  const sim::Assets a = sim::build_assets(sc);
  const double D = 14 * 0.0254;
  const double straights = 24 + 12 + 12 + 12 + 3 + 12 + 12 + 8;
  const double tee_run = 0.8, reducer = 0.4;
  const double deg = M_PI / 180.0;
  const double bends = 45 * deg * 3 * D + 45 * deg * 1.5 * D + 45 * deg * 3 * D + 45 * deg * 3 * D + 90 * deg * 3 * D;
  EXPECT_NEAR(a.route.length_m(), straights + tee_run + reducer + bends, 1e-9);
  EXPECT_GT(a.route.length_m(), 100.0);
  // The route ends 12 in, after the reducer; it starts 14 in.
  EXPECT_NEAR(a.route.radius_at(0.0), 0.5 * D, 1e-15);
  EXPECT_NEAR(a.route.radius_at(a.route.length_m()), 0.5 * 12 * 0.0254, 1e-15);
  // Level again at the end: the dip's down and up bends cancel, the others are horizontal.
  EXPECT_NEAR(a.route.frame_at(a.route.length_m()).linear()(1, 0), 0.0, 1e-12);
}

}  // namespace
}  // namespace inpipe

namespace inpipe {
namespace {

// The catalog's bends with the multi-phase controller, localizing by wheel odometry: it stops before
// the bend, crosses it at the turn speed and cruises again; the stabilizing angles are back within
// +-2 deg after the turn (0.3 m past the bend's end, a bit more than a body length) and the phases
// come in that order. During the turn the odometry's drift (the frame the attitude is measured
// against lags the true one) lets them grow to a few degrees; that figure is printed.
class BendDrive : public ::testing::TestWithParam<const char*> {};

TEST_P(BendDrive, PassesWithTheAnglesWithinTwoDegrees) {
  const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/" + GetParam() + ".yaml");
  ASSERT_TRUE(sc.controller.phase_machine);
  const sim::Assets a = sim::build_assets(sc);
  const auto bend = a.route.next_junction(0.0);
  ASSERT_TRUE(bend.has_value());
  ASSERT_EQ(bend->kind, network::SegmentKind::bend);
  const sim::RunResult r = sim::run(a);
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  double after = 0.0, during = 0.0, s_error = 0.0;
  for (const sim::Sample& smp : r.trajectory) {
    const double m = std::max(std::abs(smp.pitch_rad), std::abs(smp.yaw_rad)) * 180.0 / M_PI;
    if (smp.s_m > bend->s_end_m + 0.3) after = std::max(after, m);
    if (smp.s_m > bend->s_begin_m - 0.3 && smp.s_m < bend->s_end_m + 0.3) during = std::max(during, m);
    s_error = std::max(s_error, std::abs(smp.s_est_m - smp.s_m));
  }
  EXPECT_LT(after, 2.0) << "angles not back within 2 deg after the turn";
  std::cout << "[figures] " << GetParam() << ": max |angle| " << during << " deg around the bend, " << after
            << " deg after it; max |s_est - s| " << s_error * 1e3 << " mm\n";
  EXPECT_EQ(sc.sensors.localization, config::Localization::odometry);
  // Phases: approach before the bend's start, turn inside it, straight again after it.
  bool approached = false, turned = false, straight_after = false;
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.phase == "approach" && smp.s_m < bend->s_begin_m) approached = true;
    if (smp.phase == "turn" && smp.s_m > bend->s_begin_m && smp.s_m < bend->s_end_m) turned = true;
    if (smp.phase == "straight" && smp.s_m > bend->s_end_m) straight_after = true;
    if (smp.phase == "turn") {
      EXPECT_LE(smp.speed_ref_mps, 0.05 + 1e-9) << "crossing faster than the turn speed";
    }
  }
  EXPECT_TRUE(approached);
  EXPECT_TRUE(turned);
  EXPECT_TRUE(straight_after);
}

INSTANTIATE_TEST_SUITE_P(Catalog, BendDrive,
                         ::testing::Values("bend_90_1p5D_14in", "bend_45_3D_14in", "bend_90_1p5D_18in"));

// Straight through the catalog's reducing tees (14 x 12 in with the 14 in module, 18 x 12 in with
// the 18 in module) with the multi-phase controller and odometry, rolled so that the branch's
// opening lies between wheels 1 and 3 (the scenarios state the measured roll windows): passed, the
// stabilizing angles back within +-2 deg from 0.3 m past the tee's end on, the phases in order.
struct TeeAngles {
  double during = 0.0, after = 0.0;
};
TeeAngles tee_angles(const sim::RunResult& r, const network::Junction& tee) {
  TeeAngles out;
  for (const sim::Sample& smp : r.trajectory) {
    const double m = std::max(std::abs(smp.pitch_rad), std::abs(smp.yaw_rad)) * 180.0 / M_PI;
    if (smp.s_m > tee.s_end_m + 0.3) out.after = std::max(out.after, m);
    if (smp.s_m > tee.s_begin_m - 0.3 && smp.s_m < tee.s_end_m + 0.3) out.during = std::max(out.during, m);
  }
  return out;
}

class TeeRunDrive : public ::testing::TestWithParam<const char*> {};

TEST_P(TeeRunDrive, PassesWithTheOpeningBetweenTwoWheels) {
  const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/" + GetParam() + ".yaml");
  ASSERT_TRUE(sc.controller.phase_machine);
  EXPECT_EQ(sc.sensors.localization, config::Localization::odometry);
  const sim::Assets a = sim::build_assets(sc);
  const auto tee = a.route.next_junction(0.0);
  ASSERT_TRUE(tee.has_value());
  ASSERT_EQ(tee->kind, network::SegmentKind::tee);
  ASSERT_EQ(tee->choice, network::TeeChoice::run);
  const sim::RunResult r = sim::run(a);
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  const TeeAngles ang = tee_angles(r, *tee);
  EXPECT_LT(ang.after, 2.0) << "angles not back within 2 deg after the tee";
  double roll_min = INFINITY, roll_max = -INFINITY;
  bool approached = false, crossed = false, straight_after = false;
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.phase == "settle") continue;
    roll_min = std::min(roll_min, smp.roll_rad * 180.0 / M_PI);
    roll_max = std::max(roll_max, smp.roll_rad * 180.0 / M_PI);
    if (smp.phase == "approach" && smp.s_m < tee->s_begin_m) approached = true;
    if (smp.phase == "turn" && smp.s_m > tee->s_begin_m && smp.s_m < tee->s_end_m) crossed = true;
    if (smp.phase == "straight" && smp.s_m > tee->s_end_m) straight_after = true;
    if (smp.phase == "turn") {
      EXPECT_LE(smp.speed_ref_mps, 0.05 + 1e-9);
    }
  }
  EXPECT_TRUE(approached);
  EXPECT_TRUE(crossed);
  EXPECT_TRUE(straight_after);
  std::cout << "[figures] " << GetParam() << ": max |angle| " << ang.during << " deg around the tee, " << ang.after
            << " deg after it; roll " << roll_min << ".." << roll_max << " deg\n";
}

INSTANTIATE_TEST_SUITE_P(Catalog, TeeRunDrive, ::testing::Values("tee_run_14x12in", "tee_run_18x12in"));

// The 14 x 12 in tee's roll window (benches/scenarios/tee_run_14x12in.yaml: -34 to -15 deg at seed 1):
// near both ends inside it passes; outside it, roll 0 (the upright V stance: wheel 3, the lower wheel
// on the branch's side, crosses the opening) and -40 deg (wheel 1 crosses it) are lost at the
// opening: unstable, between where the opening begins and the tee's end. To keep the suite short
// the drives start 1.5 m into the pipe and end 0.4 m past the tee (the scenario's 0.5 m and 1.2 m).
TEST(TeeRunDrive, RollWindowOfTheFourteenInchTee) {
  const config::Scenario file = config::load_scenario_file(kRepo + "/benches/scenarios/tee_run_14x12in.yaml");
  const sim::Assets base = sim::build_assets(file);
  const auto tee = base.route.next_junction(0.0);
  ASSERT_TRUE(tee.has_value());
  const double centre = 0.5 * (tee->s_begin_m + tee->s_end_m);
  const double opening_half = 6 * 0.0254;  // a 90 deg 12 in branch
  for (const double roll_deg : {-32.0, -17.0, 0.0, -40.0}) {
    SCOPED_TRACE(roll_deg);
    sim::Assets a = base;  // the start pose is not part of the shared geometry
    config::Scenario& sc = a.scenario;
    sc.start.roll_rad = roll_deg * M_PI / 180.0;
    sc.start.axial_position_m = 1.5;
    sc.goal.distance_m = tee->s_end_m + 0.4 - sc.start.axial_position_m;
    a.spec = sim::derive_run_spec(a);  // the run reads the scenario's run settings from its spec
    const sim::RunResult r = sim::run(a);
    const bool inside = roll_deg < -10.0 && roll_deg > -35.0;
    if (inside) {
      EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
      EXPECT_LT(tee_angles(r, *tee).after, 2.0);
    } else {
      EXPECT_EQ(r.outcome, sim::Outcome::unstable) << r.outcome_detail;
      const double s_end = sc.start.axial_position_m + r.distance_m;
      EXPECT_GT(s_end, centre - opening_half - 0.12) << "lost before reaching the opening";
      EXPECT_LT(s_end, tee->s_end_m) << "lost after the tee";
    }
  }
}

// Into the catalog tees' 12 in branches: no arm module fits. With every arm on its fold stop the
// wheels reach pivot radius + a sin(fold stop) + r_w from the body's axis (14 in module: 170.1 mm,
// 18 in: 220.1 mm), more than the branch's 152.4 mm: the phase machine stops before the tee and the
// run ends stuck, the attitude held, the opening never reached.
class TeeBranchDrive : public ::testing::TestWithParam<const char*> {};

TEST_P(TeeBranchDrive, StopsBeforeABranchTheWheelsCannotFit) {
  const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/" + GetParam() + ".yaml");
  const sim::Assets a = sim::build_assets(sc);
  const auto tee = a.route.next_junction(0.0);
  ASSERT_TRUE(tee.has_value());
  ASSERT_EQ(tee->choice, network::TeeChoice::branch);
  const double folded_reach = a.arm_module.pivot_radius_m +
                              sc.robot.arm_length_m * std::sin(a.multibody.beta_min_rad) + sc.robot.wheel_radius_m;
  EXPECT_GT(folded_reach, tee->branch_radius_m + 0.015);
  const sim::RunResult r = sim::run(a);
  EXPECT_EQ(r.outcome, sim::Outcome::stuck) << r.outcome_detail;
  EXPECT_NE(r.outcome_detail.find("narrower than the wheels fit in"), std::string::npos) << r.outcome_detail;
  const double s_end = sc.start.axial_position_m + r.distance_m;
  // Stopped 0.12 m (the phase machine's stop_before_junction_m) before the tee, give or take the
  // odometry's drift and the stop tolerance.
  EXPECT_LT(s_end, tee->s_begin_m - 0.09);
  EXPECT_GT(s_end, tee->s_begin_m - 0.16);
  for (const sim::Sample& smp : r.trajectory) EXPECT_NE(smp.phase, "turn");
  EXPECT_LT(std::max(r.max_abs_pitch_deg_all, r.max_abs_yaw_deg_all), 2.0);
  std::cout << "[figures] " << GetParam() << ": folded reach " << folded_reach * 1e3 << " mm, branch radius "
            << tee->branch_radius_m * 1e3 << " mm; stopped at s = " << s_end << " m\n";
}

INSTANTIATE_TEST_SUITE_P(Catalog, TeeBranchDrive, ::testing::Values("tee_branch_14x12in", "tee_branch_18x12in"));

// The near-equal tees (pipes/tee_near_equal_14in.yaml: 13.5 in branch, ratio 0.964;
// tee_near_equal_18in.yaml: 17.46 in, 0.97), whose branch bore the arm module's folded wheels fit.
// The analytic bound of docs/physics-findings.md section 8: the opening spans 2 asin(ratio) of the
// run's wall (149 and 152 deg), more than the 120 deg between two wheels, so at every roll some
// wheel's track crosses it, and the robot, which the stabilizer can hold only on three wheels, is
// lost there, whether it runs through or heads for the branch (the phase machine drives to the
// tee's centre before it rotates). Rolls every 15 deg over [-60, 60] deg cover every placement of
// the three identical arms. Each drive: the catalog tee scenario with the near-equal network,
// started 1.5 m in; lost between where the opening begins, less half a body, and the tee's centre:
// unstable, or stuck with every wheel slipping (the stall named), which the 18 in branch drive at
// -30 deg of roll ends in since the wheel motor's constants agree (issue 16 item 4).
struct NearEqualCase {
  const char* scenario;
  const char* network;
};
class NearEqualTeeDrive : public ::testing::TestWithParam<NearEqualCase> {};

TEST_P(NearEqualTeeDrive, LostAtTheOpeningAtEveryRoll) {
  std::ifstream in(kRepo + "/benches/scenarios/" + GetParam().scenario + ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "file: ../../pipes/tee_";
  const std::size_t at = yaml.find(from);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = yaml.find(".yaml}", at);
  yaml.replace(at, end - at, "file: ../../pipes/" + std::string(GetParam().network));
  const config::Scenario file =
      config::load_scenario_text(yaml, GetParam().scenario, kRepo + "/benches/scenarios");
  const sim::Assets base = sim::build_assets(file);
  const auto tee = base.route.next_junction(0.0);
  ASSERT_TRUE(tee.has_value());
  ASSERT_EQ(tee->kind, network::SegmentKind::tee);
  const double R = base.route.radius_at(tee->s_begin_m);
  const double ratio = tee->branch_radius_m / R;
  const double opening_deg = 2.0 * std::asin(ratio) * 180.0 / M_PI;
  EXPECT_GT(opening_deg, 120.0);
  const double folded_reach = base.arm_module.pivot_radius_m +
                              file.robot.arm_length_m * std::sin(base.multibody.beta_min_rad) + file.robot.wheel_radius_m;
  EXPECT_LT(folded_reach, tee->branch_radius_m) << "the module must fit the branch for this case to mean anything";
  // The tee's centre (the branch axis meets the run's) and where the opening begins on the run.
  ASSERT_TRUE(file.network.has_value());
  ASSERT_EQ(file.network->segments.at(tee->segment).kind, network::SegmentKind::tee);
  const double centre = tee->s_begin_m + 0.5 * file.network->segments.at(tee->segment).length_m;
  const double opening_begins = centre - tee->branch_radius_m;
  double s_min = INFINITY, s_max = -INFINITY;
  for (double roll_deg = -60.0; roll_deg <= 60.0; roll_deg += 15.0) {
    SCOPED_TRACE(roll_deg);
    sim::Assets a = base;
    config::Scenario& sc = a.scenario;
    sc.start.roll_rad = roll_deg * M_PI / 180.0;
    sc.start.axial_position_m = 1.5;
    sc.goal.distance_m = centre + 0.8 - sc.start.axial_position_m;
    a.spec = sim::derive_run_spec(a);
    const sim::RunResult r = sim::run(a);
    if (r.outcome == sim::Outcome::stuck)
      EXPECT_NE(r.outcome_detail.find("every wheel on the wall slipping"), std::string::npos) << r.outcome_detail;
    else
      EXPECT_EQ(r.outcome, sim::Outcome::unstable) << r.outcome_detail;
    const double s_end = sc.start.axial_position_m + r.distance_m;
    EXPECT_GT(s_end, opening_begins - 0.12) << "lost before the opening";
    EXPECT_LT(s_end, centre) << "lost only past the tee's centre";
    s_min = std::min(s_min, s_end);
    s_max = std::max(s_max, s_end);
  }
  std::cout << "[figures] " << GetParam().scenario << " with " << GetParam().network << ": ratio " << ratio
            << ", opening " << opening_deg << " deg; lost at every roll, s = " << s_min << ".." << s_max
            << " m (opening begins " << opening_begins << " m, centre " << centre << " m)\n";
}

INSTANTIATE_TEST_SUITE_P(Catalog, NearEqualTeeDrive,
                         ::testing::Values(NearEqualCase{"tee_run_14x12in", "tee_near_equal_14in"},
                                           NearEqualCase{"tee_branch_14x12in", "tee_near_equal_14in"},
                                           NearEqualCase{"tee_run_18x12in", "tee_near_equal_18in"},
                                           NearEqualCase{"tee_branch_18x12in", "tee_near_equal_18in"}),
                         [](const ::testing::TestParamInfo<NearEqualCase>& info) {
                           // "run_near_equal_14in", "branch_near_equal_18in"
                           const std::string sc = info.param.scenario;
                           return sc.substr(4, sc.find('_', 4) - 4) + "_" + std::string(info.param.network).substr(4);
                         });

}  // namespace
}  // namespace inpipe

namespace inpipe {
namespace {

// Localization: with ground truth the believed arc length is the true one exactly; with odometry it
// follows the wheels: on the default 3 m drive it stays within 1 % of the distance driven (the
// lower wheels creep at their friction limit, so the wheels turn a little more than the body
// moves: the estimate runs ahead), and it is deterministic in the seed.
TEST(Localization, OdometryTracksTheTrueArcLengthAndGroundTruthIsExact) {
  config::Scenario sc = config::default_scenario();
  sc.sensors.localization = config::Localization::ground_truth;
  const sim::RunResult truth = sim::run(sim::build_assets(sc));
  ASSERT_EQ(truth.outcome, sim::Outcome::passed);
  for (const sim::Sample& smp : truth.trajectory) ASSERT_EQ(smp.s_est_m, smp.s_m);

  sc.sensors.localization = config::Localization::odometry;
  sc.sensors.encoder_noise_rad = 0.1 * M_PI / 180.0;
  sc.sensors.encoder_counts_per_rev = 1000;
  const sim::RunResult odo = sim::run(sim::build_assets(sc));
  ASSERT_EQ(odo.outcome, sim::Outcome::passed);
  double worst = 0.0;
  for (const sim::Sample& smp : odo.trajectory) worst = std::max(worst, std::abs(smp.s_est_m - smp.s_m));
  EXPECT_GT(worst, 0.0) << "odometry cannot be exact with quantized, noisy encoders";
  EXPECT_LT(worst, 0.01 * sc.goal.distance_m);
  std::cout << "[figures] odometry on the default drive: max |s_est - s| " << worst * 1e3 << " mm over "
            << sc.goal.distance_m << " m\n";
}

}  // namespace
}  // namespace inpipe

namespace inpipe {
namespace {

// Sediment placed in a vertical riser would hang on a side wall: refused, naming the entry.
TEST(SedimentPlacement, RefusedInARiser) {
  const std::string yaml = "name: r\nrobot: {file: " + kRepo + "/robots/smartcrawler.yaml}\nnetwork: {file: " + kRepo +
                           "/pipes/riser_14in.yaml}\nsediment:\n  - {file: " + kRepo +
                           "/obstacles/mound_15mm_14in.yaml, at_s_m: 2}\n";
  const config::Scenario sc = config::load_scenario_text(yaml, "r.yaml", kRepo);
  try {
    sim::build_assets(sc);
    FAIL() << "a deposit in a vertical riser was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "r.yaml");
    EXPECT_EQ(e.key_path(), "sediment[0].at_s_m");
    EXPECT_NE(e.detail().find("inclined 90 deg"), std::string::npos) << e.detail();
  }
}

}  // namespace
}  // namespace inpipe

namespace inpipe {
namespace {

// Every file of the obstacles/ catalog is valid: each discrete obstacle places in a 14 in straight,
// and each sediment recipe's stored octree loads and equals its recipe (the loader's own check).
TEST(Catalog, EveryObstacleFileLoads) {
  int obstacles = 0, deposits = 0;
  for (const auto& e : fs::directory_iterator(kRepo + "/obstacles")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("\nsediment:") != std::string::npos || text.str().rfind("sediment:", 0) == 0) {
      const config::SedimentPlacement p = config::load_sediment_recipe_file(e.path().string());
      obstacles::validate(p.recipe, p.recipe_file, "sediment");
      EXPECT_TRUE(obstacles::load_sediment_octree(p.octree_file, p.recipe, p.recipe_file, "octree"));
      ++deposits;
    } else {
      const std::string yaml = "name: o\nrobot: {file: " + kRepo + "/robots/smartcrawler.yaml}\nnetwork: {file: " + kRepo +
                               "/pipes/straight_14in.yaml}\nobstacles:\n  - {file: " + e.path().string() + ", at_s_m: 2}\n";
      const sim::Assets a = sim::build_assets(config::load_scenario_text(yaml, "o.yaml", kRepo));
      ASSERT_EQ(a.obstacles.size(), 1u);
      EXPECT_GT(a.obstacles[0].mesh_W.triangles.size(), 0u);
      ++obstacles;
    }
  }
  EXPECT_GE(obstacles, 4);  // step, weld bead, debris block, nodules
  EXPECT_GE(deposits, 3);   // mound, bed, dunes
}

}  // namespace
}  // namespace inpipe
