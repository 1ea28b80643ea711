// look_ahead against analytic heights and the brute-force triangle oracle for obstacle meshes: a
// ring of reduced radius, a box on the wall, a half-sphere. World frame: pipe axis on world x,
// y up (the floor is at y = -R), as straight_pipe.hpp with origin 0 and no inclination.
//
// Agreement required:
//  - module vs triangle oracle: obstacle_ahead equal, distance_m equal (probe offsets are off the
//    obstacles' faces), heights: oracle in [h - height_step_m - 1e-9, h + 1e-9].
//  - triangle oracle vs analytic: within the mesh's faceting error (stated per case).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "builders.hpp"
#include "inpipe/clearance/clearance.hpp"
#include "inpipe/network/mesh.hpp"
#include "oracle.hpp"

namespace inpipe::clearance {
namespace {

using testing::kPi;
using testing::kR14_m;

TrackProbe wall_probe(double x, double a, int sign) {
  TrackProbe p;
  p.contact_W = Eigen::Vector3d(x, -kR14_m * std::cos(a), kR14_m * std::sin(a));
  p.inward_W = Eigen::Vector3d(0.0, std::cos(a), -std::sin(a));
  p.ahead_W = Eigen::Vector3d(sign, 0.0, 0.0);
  p.horizon_m = 0.5;
  p.station_m = 0.005;
  p.track_half_width_m = 0.0151;
  p.max_height_m = kR14_m;
  p.height_tolerance_m = 0.0023;
  p.height_step_m = 0.001;
  return p;
}

void expect_bracket(double exact, double got, double step, const std::string& what) {
  EXPECT_LE(exact, got + 1e-9) << what;
  EXPECT_GE(exact, got - step - 1e-9) << what;
}

void expect_vs_oracle(const ClearanceScene& scene, const oracle::OracleScene& orc,
                      const TrackProbe& p, const std::string& what) {
  const TrackClearance got = look_ahead(scene, p);
  const oracle::TrackAnswer want = oracle::track(orc, p);
  ASSERT_EQ(got.obstacle_ahead, want.obstacle_ahead) << what;
  if (!want.obstacle_ahead) return;
  EXPECT_NEAR(got.distance_m, want.distance_m, 1e-12) << what;
  expect_bracket(std::min(want.height_m, p.max_height_m), got.height_m, p.height_step_m, what);
  expect_bracket(std::min(want.height_at_first_m, p.max_height_m), got.height_at_first_m,
                 p.height_step_m, what);
}

struct OneMesh {
  ClearanceScene scene;
  oracle::OracleScene orc;
  explicit OneMesh(const network::TriangleMesh& m) : scene(make(m)) { orc.add_mesh(m); }
  static ClearanceSceneInputs make(const network::TriangleMesh& m) {
    ClearanceSceneInputs in;
    in.obstacle_meshes_W.push_back(m);
    return in;
  }
};

TEST(ClearanceVsTriangleOracle, RingOfReducedRadius) {
  // 20 mm offset joint: ring of inner radius R - 20 mm over x in [0.3, 0.35], 256 segments.
  const double h = 0.020, x0 = 0.3, segs = 256;
  const OneMesh s(testing::ring_mesh(kR14_m, h, 0.002, x0, 0.05, static_cast<int>(segs)));
  const TrackProbe p = wall_probe(0.0537, 0.0, +1);
  const TrackClearance got = look_ahead(s.scene, p);
  const oracle::TrackAnswer want = oracle::track(s.orc, p);
  // Analytic: the inner circle of radius r = R - h at the column's lateral edge |v| = w:
  // height R - sqrt(r^2 - w^2). Faceting: the polygon lies inside the circle by at most
  // r (1 - cos(pi / N)) = 0.012 mm, which makes the mesh taller by up to that much.
  const double r = kR14_m - h, w = p.track_half_width_m;
  const double analytic = kR14_m - std::sqrt(r * r - w * w);
  const double sag = r * (1.0 - std::cos(kPi / segs));
  ASSERT_TRUE(want.obstacle_ahead);
  EXPECT_GE(want.height_m, analytic - 1e-9);
  EXPECT_LE(want.height_m, analytic + sag + 1e-9);
  // The front face is at u = 0.3 - 0.0537 = 0.2463 -> cell 49 (closed prefix [0, 0.25]).
  EXPECT_NEAR(want.distance_m, 0.245, 1e-12);
  ASSERT_TRUE(got.obstacle_ahead);
  EXPECT_NEAR(got.distance_m, 0.245, 1e-12);
  expect_bracket(want.height_m, got.height_m, p.height_step_m, "ring height");
  expect_bracket(want.height_at_first_m, got.height_at_first_m, p.height_step_m, "ring first");
  // From inside the ring (on its inner surface... the wheel would ride on it) the track line at the
  // wall is inside the ring's material: the column still crosses the inner surface.
  for (double x : {0.0537, 0.2011, 0.3123, 0.3419, 0.4013})
    for (double a : {0.0, 0.31, -1.2, 2.0})
      for (int sign : {+1, -1}) {
        expect_vs_oracle(s.scene, s.orc, wall_probe(x, a, sign),
                         "ring x=" + std::to_string(x) + " a=" + std::to_string(a));
      }
}

TEST(ClearanceVsTriangleOracle, BoxOnTheWallIncludingOneTallerThanTheColumnBottom) {
  // A 25 mm debris block on the floor (embedded 5 mm into the wall), x in [0.2, 0.26],
  // z in [-0.02, 0.03].
  const OneMesh s(testing::box_mesh(Eigen::Vector3d(0.2, -kR14_m - 0.005, -0.02),
                                    Eigen::Vector3d(0.26, -kR14_m + 0.025, 0.03)));
  const TrackProbe p = wall_probe(0.0113, 0.0, +1);
  const TrackClearance got = look_ahead(s.scene, p);
  ASSERT_TRUE(got.obstacle_ahead);
  // Analytic: front at u = 0.2 - 0.0113 = 0.1887 -> cell 37 (closed prefix [0, 0.19]); flat top at
  // 25 mm above the tangent line.
  EXPECT_NEAR(got.distance_m, 0.185, 1e-12);
  expect_bracket(0.025, got.height_m, p.height_step_m, "box height");
  expect_bracket(0.025, got.height_at_first_m, p.height_step_m, "box first");
  for (double x : {0.0113, 0.2137, 0.2513, 0.3})
    for (double a : {0.0, 0.11, -0.16, 0.19, 0.5})
      for (int sign : {+1, -1}) {
        expect_vs_oracle(s.scene, s.orc, wall_probe(x, a, sign),
                         "box x=" + std::to_string(x) + " a=" + std::to_string(a));
      }
  // Starting ON the block's footprint (x = 0.2137): the wheel's contact is inside the solid; every
  // column box from the tolerance up still crosses the top face, so the block is seen at cell 0.
  const TrackClearance inside = look_ahead(s.scene, wall_probe(0.2137, 0.0, +1));
  ASSERT_TRUE(inside.obstacle_ahead);
  EXPECT_EQ(inside.distance_m, 0.0);
  expect_bracket(0.025, inside.height_m, 0.001, "inside box");
}

TEST(ClearanceVsTriangleOracle, HalfSphereNodule) {
  // A 15 mm tubercle centred on the floor line at x = 0.25; 64 slices, 32 stacks (pole is a vertex).
  const double r = 0.015, xc = 0.25;
  const OneMesh s(testing::half_sphere_mesh(Eigen::Vector3d(xc, -kR14_m, 0.0),
                                            Eigen::Vector3d::UnitY(), r, 64, 32));
  const TrackProbe p = wall_probe(0.0519, 0.0, +1);
  const TrackClearance got = look_ahead(s.scene, p);
  const oracle::TrackAnswer want = oracle::track(s.orc, p);
  ASSERT_TRUE(got.obstacle_ahead);
  // Analytic: top = r exactly (the pole vertex); the dome first rises above the tolerance t at
  // u = xc - sqrt(r^2 - t^2) - x; faceting moves that by at most r (1 - cos(pi/64)) ~ 0.018 mm.
  EXPECT_NEAR(want.height_m, r, 1e-12);
  expect_bracket(r, got.height_m, p.height_step_m, "dome height");
  const double t = p.height_tolerance_m;
  const double u_front = xc - std::sqrt(r * r - t * t) - 0.0519;
  EXPECT_NEAR(want.distance_m, std::floor(u_front / p.station_m) * p.station_m, 1e-12);
  EXPECT_NEAR(got.distance_m, want.distance_m, 1e-12);
  // Lateral passes: a wheel whose track line is at lateral offset d from the nodule centre sees
  // (for d > w) the dome's height at distance d - w: sqrt(r^2 - (d - w)^2) (to faceting error).
  for (double x : {0.0519, 0.2413, 0.2617, 0.3})
    for (double a : {0.0, 0.08, -0.13, 0.2})
      for (int sign : {+1, -1}) {
        expect_vs_oracle(s.scene, s.orc, wall_probe(x, a, sign),
                         "dome x=" + std::to_string(x) + " a=" + std::to_string(a));
      }
}

TEST(ClearanceVsTriangleOracle, AllThreeTogetherNearestWins) {
  ClearanceSceneInputs in;
  in.obstacle_meshes_W = {
      testing::ring_mesh(kR14_m, 0.012, 0.002, 0.45, 0.03, 128),
      testing::box_mesh(Eigen::Vector3d(0.2, -kR14_m - 0.005, -0.02),
                        Eigen::Vector3d(0.26, -kR14_m + 0.025, 0.03)),
      testing::half_sphere_mesh(Eigen::Vector3d(0.12, -kR14_m, 0.011), Eigen::Vector3d::UnitY(),
                                0.01, 48, 24)};
  const ClearanceScene scene(in);
  oracle::OracleScene orc;
  for (const auto& m : in.obstacle_meshes_W) orc.add_mesh(m);
  const TrackClearance got = look_ahead(scene, wall_probe(0.0031, 0.0, +1));
  ASSERT_TRUE(got.obstacle_ahead);
  EXPECT_LT(got.distance_m, 0.12);  // the nodule, not the box or the ring
  expect_bracket(0.025, got.height_m, 0.001, "tallest of the three in the column is the box");
  for (double x : {-0.10013, 0.0031, 0.1537, 0.2213, 0.3011, 0.47})
    for (double a : {0.0, 0.07, -0.21, 0.6, 1.7, 3.0})
      for (int sign : {+1, -1})
        expect_vs_oracle(scene, orc, wall_probe(x, a, sign),
                         "all x=" + std::to_string(x) + " a=" + std::to_string(a));
}

}  // namespace
}  // namespace inpipe::clearance
