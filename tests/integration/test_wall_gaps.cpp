// The wall gaps the predictive rescue reads from the pipe map (sim/wall_gaps.hpp) against the wall
// Bullet actually collides with. The robot is placed at a roll before a tee that the route runs
// straight through; each wheel's angle about the pipe axis is taken from the physics world (its
// wheel centre), not from the controller's convention (mu_i + roll). Along that wheel's track line,
// rays are cast outward from the axis every 1 mm across the tee: where none meets the meshed wall
// within the bore (plus a small margin), the wall is missing. The longest such run of misses is the
// oracle's gap, compared with where wall_gaps_ahead starts and stops reporting it. The body's offset
// from the pipe's axis, which the gaps are computed from, is checked against the body's place in
// the world first.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/sim/wall_gaps.hpp"

namespace inpipe {
namespace {

struct Interval {
  double begin_m = 0.0, end_m = 0.0;  // from the tee's centre, along the run
  double length() const { return end_m - begin_m; }
};

// The longest stretch of [-half_span, half_span] around the tee's centre where a ray from the axis
// at angle phi (from y_P toward z_P) finds no wall within radius R + margin.
std::optional<Interval> oracle_gap(const physics::PhysicsWorld& world, const network::Route& route, double centre_m,
                                   double R, double phi, double half_span_m) {
  constexpr double kStep_m = 0.001;
  // 0.1 mm beyond the bore: the run's facets lie between the cylinder (their vertices) and its chord
  // sag inside it (0.21 mm in 14 in, 64 around). Not more: the branch stub's wall leaves the run
  // along the opening's edge, and a ray just inside the edge meets it at a radius that grows only
  // slowly with the distance from the edge near the opening's sides (at 63 deg from the branch,
  // about 0.47 mm per mm along the axis), so a 2 mm margin counted 5 mm of opening at each end as wall (a 120 mm gap for 130 mm).
  constexpr double kMargin_m = 1e-4;
  std::optional<Interval> best, current;
  for (double u = -half_span_m; u <= half_span_m + 1e-12; u += kStep_m) {
    const Eigen::Isometry3d X = route.frame_at(centre_m + u);
    const Eigen::Vector3d dir = X.linear() * Eigen::Vector3d(0.0, std::cos(phi), std::sin(phi));
    const bool wall = world.ray_cast(X.translation() + 0.5 * R * dir, X.translation() + (R + kMargin_m) * dir).has_value();
    if (!wall) {
      if (!current) current = Interval{u, u};
      current->end_m = u;
    } else if (current) {
      if (!best || current->length() > best->length()) best = current;
      current.reset();
    }
  }
  if (current && (!best || current->length() > best->length())) best = current;
  return best;
}

struct GapCase {
  const char* scenario;
  double roll_deg;
};

class WallGaps : public ::testing::TestWithParam<GapCase> {};

TEST_P(WallGaps, AgreeWithRayCastsOnTheMeshedWall) {
  const GapCase& c = GetParam();
  config::Scenario sc =
      config::load_scenario_file(std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/" + c.scenario + ".yaml");
  sc.start.roll_rad = deg2rad(c.roll_deg);
  const sim::Assets a = sim::build_assets(sc);
  const auto tee = a.route.next_junction(0.0);
  ASSERT_TRUE(tee && tee->kind == network::SegmentKind::tee && tee->choice == network::TeeChoice::run);
  const double centre = 0.5 * (tee->s_begin_m + tee->s_end_m);
  const double R = tee->radius_begin_m;
  const double r_w = sc.robot.wheel_radius_m;
  const physics::PhysicsWorld world(a.multibody, a.wall, sim::step_spec(a), sim::initial_state(a));
  const physics::RobotState x = world.read_state();
  // The robot starts well before the tee: no ray over the tee can meet it.
  ASSERT_LT(x.X_WB.translation().x() + 0.3, tee->s_begin_m);

  // Tolerance: the oracle samples every 1 mm, and the opening in the mesh is a polygon with its
  // vertices on the true intersection curve (branch generators 5.6 deg apart: a chord sag of
  // 0.2 mm, about 0.5 mm along the axis where a track line crosses the curve at a slant). 2 mm;
  // lines whose gap is within that of the 2 r_w reporting threshold are not judged on whether they
  // are reported. (With the body's offset left out, wheel i taken at mu_i + roll, the near end was
  // off by up to 20.2 mm, wheel 3 of the 18 x 12 in tee at roll 0: the V stance's sag turns the
  // wheels by 3-5.5 deg about the pipe's axis.)
  constexpr double kTol_m = 0.002;
  // The offset estimate from the arm angles against the body's own place in the physics world.
  const Eigen::Vector2d offset = sim::body_offset_from_arms(a, x.beta_rad, sc.start.roll_rad);
  {
    const double s_body = a.route.nearest_s(x.X_WB.translation());
    const Eigen::Vector3d b = a.route.frame_at(s_body).inverse() * x.X_WB.translation();
    std::printf("[figures] %s roll %+.0f deg: body offset (%.2f, %.2f) mm in the world, (%.2f, %.2f) mm from the arms\n",
                c.scenario, c.roll_deg, b.y() * 1e3, b.z() * 1e3, offset.x() * 1e3, offset.y() * 1e3);
    EXPECT_NEAR(offset.x(), b.y(), 2e-4);
    EXPECT_NEAR(offset.y(), b.z(), 2e-4);
  }
  const double half_span = R + 0.1;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Isometry3d X = a.route.frame_at(centre);
    const Eigen::Vector3d d = X.linear().transpose() * (x.wheel_centre_W[i] - X.translation());
    const double phi = std::atan2(d.z(), d.y());
    const std::optional<Interval> g = oracle_gap(world, a.route, centre, R, phi, half_span);
    // What the rescue is told at s (the wheels' contact plane) with the robot at this roll, its
    // body's offset estimated from the arm angles as the run does.
    const auto reported = [&](double s) { return sim::wall_gaps_ahead(a, s, sc.start.roll_rad, offset)[i]; };
    std::printf("[figures] %s roll %+.0f deg wheel %d at %.2f deg: ray-cast gap %s", c.scenario, c.roll_deg, i + 1,
                rad2deg(phi), g ? "" : "none\n");
    if (!g || g->length() < 2.0 * r_w - kTol_m) {
      if (g) std::printf("%.4f..%.4f m (%.1f mm), below the 2 r_w threshold\n", g->begin_m, g->end_m, g->length() * 1e3);
      for (double u = -half_span; u <= half_span; u += 0.005)
        EXPECT_FALSE(reported(centre + u).wall_gap) << "wheel " << i + 1 << " at u = " << u;
      continue;
    }
    // Reported from its near end minus the horizon to a wheel radius past its far end.
    const double s_probe = centre + g->begin_m - 0.1;
    const control::WheelClearance w = reported(s_probe);
    std::printf("%.4f..%.4f m (%.1f mm); reported from 0.1 m before: %s, distance %.4f m\n", g->begin_m, g->end_m,
                g->length() * 1e3, w.wall_gap ? "yes" : "no", w.distance_m);
    if (g->length() < 2.0 * r_w + kTol_m) continue;  // at the threshold: either answer is right
    ASSERT_TRUE(w.wall_gap) << "wheel " << i + 1;
    EXPECT_TRUE(w.obstacle_ahead);
    EXPECT_EQ(w.height_m, 0.0);
    EXPECT_NEAR(s_probe + w.distance_m, centre + g->begin_m, kTol_m) << "near end, wheel " << i + 1;
    EXPECT_FALSE(reported(centre + g->begin_m - sc.rescue.horizon_m - kTol_m).wall_gap) << "beyond the horizon";
    EXPECT_TRUE(reported(centre + g->begin_m - sc.rescue.horizon_m + kTol_m).wall_gap) << "within the horizon";
    EXPECT_TRUE(reported(centre + g->end_m + r_w - kTol_m).wall_gap) << "far end, wheel " << i + 1;
    EXPECT_FALSE(reported(centre + g->end_m + r_w + kTol_m).wall_gap) << "far end, wheel " << i + 1;
    EXPECT_LE(reported(centre).distance_m, 0.0) << "over the gap";
  }
}

// The crown tees (branch up; the gap under wheel 1 at roll 0) and the catalog's reducing side tees,
// at rolls over a full period of the three-arm placement (120 deg) and beyond.
std::vector<GapCase> cases() {
  std::vector<GapCase> v;
  for (const char* s : {"tee_run_crown_14x13p5in", "tee_run_crown_18x17p46in", "tee_run_14x12in", "tee_run_18x12in"})
    for (double roll : {-60.0, -40.0, -25.0, 0.0, 20.0, 45.0, 60.0}) v.push_back({s, roll});
  return v;
}

INSTANTIATE_TEST_SUITE_P(Tees, WallGaps, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<GapCase>& info) {
                           const double r = info.param.roll_deg;
                           return std::string(info.param.scenario) + "_roll_" + (r < 0 ? "m" : "") +
                                  std::to_string(static_cast<int>(std::abs(r)));
                         });

}  // namespace
}  // namespace inpipe
