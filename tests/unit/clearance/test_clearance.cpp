// look_ahead / ClearanceScene behaviour: culling, input checks, the wall option, thread safety and
// determinism. The accuracy checks against oracles are in test_oracle_*.cpp.
#include "inpipe/clearance/clearance.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <thread>

#include "builders.hpp"
#include "oracle.hpp"

namespace inpipe::clearance {
namespace {

using testing::kR14_m;

TrackProbe floor_probe(double x) {
  TrackProbe p;
  p.contact_W = Eigen::Vector3d(x, -kR14_m, 0.0);
  p.ahead_W = Eigen::Vector3d::UnitX();
  p.inward_W = Eigen::Vector3d::UnitY();
  p.horizon_m = 0.5;
  p.station_m = 0.005;
  p.track_half_width_m = 0.015;
  p.max_height_m = kR14_m;
  p.height_tolerance_m = 0.0023;
  p.height_step_m = 0.001;
  return p;
}

bool same(const TrackClearance& a, const TrackClearance& b) {
  return a.obstacle_ahead == b.obstacle_ahead && a.distance_m == b.distance_m &&
         a.height_m == b.height_m && a.height_at_first_m == b.height_at_first_m &&
         a.objects_tested == b.objects_tested && a.fcl_calls == b.fcl_calls;
}

ClearanceSceneInputs mound_scene(double x_start) {
  ClearanceSceneInputs in;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(x_start, 0.0, 0.0));
  in.deposits.push_back({testing::mound(0.005, kR14_m, 0.03, 0.3, 0.2), X});
  return in;
}

TEST(Clearance, EmptySceneIsClearWithoutFclCalls) {
  const ClearanceScene scene(ClearanceSceneInputs{});
  const TrackClearance c = look_ahead(scene, floor_probe(0.0));
  EXPECT_FALSE(c.obstacle_ahead);
  EXPECT_EQ(c.distance_m, 0.5);
  EXPECT_EQ(c.fcl_calls, 0);
}

TEST(Clearance, ObjectsBeyondTheHorizonAreCulledByBoundingBox) {
  const ClearanceScene scene(mound_scene(2.0));
  const TrackClearance c = look_ahead(scene, floor_probe(0.0));
  EXPECT_FALSE(c.obstacle_ahead);
  EXPECT_EQ(c.objects_tested, 0);
  EXPECT_EQ(c.fcl_calls, 0);
}

TEST(Clearance, OneCallPerObjectWhenTheColumnMissesAndFewWhenItHits) {
  const ClearanceScene scene(mound_scene(0.3));
  // Passing beside the mound: the wheel at 33 deg up the wall; the bounding boxes meet, the
  // column does not touch a voxel. One FCL call.
  TrackProbe side = floor_probe(0.2);
  const double a = 0.58;
  side.contact_W = Eigen::Vector3d(0.2, -kR14_m * std::cos(a), kR14_m * std::sin(a));
  side.inward_W = Eigen::Vector3d(0.0, std::cos(a), -std::sin(a));
  const TrackClearance c = look_ahead(scene, side);
  EXPECT_FALSE(c.obstacle_ahead);
  EXPECT_EQ(c.objects_tested, 1);
  EXPECT_EQ(c.fcl_calls, 1);
  // Straight at it: 1 column + 7 station bisections (100 cells) + height bisections.
  const TrackClearance hit = look_ahead(scene, floor_probe(0.2));
  ASSERT_TRUE(hit.obstacle_ahead);
  EXPECT_LE(hit.fcl_calls, 1 + 7 + 1 + 2 * 8);
}

TEST(Clearance, RejectsBadProbesAndBadScenes) {
  const ClearanceScene scene(ClearanceSceneInputs{});
  auto bad = [&](auto mutate) {
    TrackProbe p = floor_probe(0.0);
    mutate(p);
    EXPECT_THROW(look_ahead(scene, p), std::invalid_argument);
  };
  bad([](TrackProbe& p) { p.ahead_W = Eigen::Vector3d(2, 0, 0); });
  bad([](TrackProbe& p) { p.inward_W = Eigen::Vector3d::UnitX(); });
  bad([](TrackProbe& p) { p.horizon_m = 0.0; });
  bad([](TrackProbe& p) { p.station_m = -1.0; });
  bad([](TrackProbe& p) { p.track_half_width_m = 0.0; });
  bad([](TrackProbe& p) { p.max_height_m = p.height_tolerance_m; });
  bad([](TrackProbe& p) { p.height_step_m = 0.0; });
  ClearanceSceneInputs in;
  in.deposits.push_back({nullptr, Eigen::Isometry3d::Identity()});
  EXPECT_THROW(ClearanceScene{in}, std::invalid_argument);
  ClearanceSceneInputs m;
  m.obstacle_meshes_W.push_back(testing::box_mesh({0, 0, 0}, {1, 1, 1}));
  m.obstacle_meshes_W.back().triangles.push_back({0, 1, 99});
  EXPECT_THROW(ClearanceScene{m}, std::invalid_argument);
}

TEST(Clearance, EmptyOrAllFreeOctreesAreSkipped) {
  ClearanceSceneInputs in;
  in.deposits.push_back({std::make_shared<octomap::OcTree>(0.005), Eigen::Isometry3d::Identity()});
  auto free_only = std::make_shared<octomap::OcTree>(0.005);
  free_only->updateNode(octomap::point3d(0.0025f, -0.17f, 0.0025f), false);
  in.deposits.push_back({free_only, Eigen::Isometry3d::Identity()});
  const ClearanceScene scene(in);
  EXPECT_EQ(scene.object_count(), 0);
}

std::vector<network::TriangleMesh> straight_wall(double length_m) {
  network::StraightPipeSpec spec;
  spec.inner_diameter_m = 2.0 * kR14_m;
  spec.length_m = length_m;
  return network::mesh_straight_pipe(network::CompiledStraightPipe(spec), 0.5);
}

TEST(Clearance, StraightWallIsClearAboveItsOwnRiseAndNotBelow) {
  ClearanceSceneInputs in;
  in.wall_chunks_W = straight_wall(2.0);
  const ClearanceScene scene(in);
  // Tolerance 2.3 mm > chord sag 0.21 mm + w^2/(2R) = 0.63 mm: the wall stays below the column.
  const TrackClearance c = look_ahead(scene, floor_probe(0.3));
  EXPECT_FALSE(c.obstacle_ahead);
  EXPECT_GE(c.objects_tested, 1);
  // The documented condition: with the tolerance below the wall's own rise under a 30 mm track,
  // the wall itself shows up right at the wheel.
  TrackProbe low = floor_probe(0.3);
  low.height_tolerance_m = 0.0003;
  const TrackClearance f = look_ahead(scene, low);
  EXPECT_TRUE(f.obstacle_ahead);
  EXPECT_EQ(f.distance_m, 0.0);
}

TEST(Clearance, ReducerInTheWallIsSeenWhereItNarrows) {
  // The bore narrows from R to R - 25 mm over x in [0.4, 0.5] (a concentric reducer).
  ClearanceSceneInputs in;
  in.wall_chunks_W = {testing::reducer_wall(kR14_m, kR14_m - 0.025, 0.4, 0.5, 1.0, 128, 0.05)};
  const ClearanceScene scene(in);
  oracle::OracleScene orc;
  orc.add_mesh(in.wall_chunks_W[0]);
  const TrackProbe p = floor_probe(0.0113);
  const TrackClearance c = look_ahead(scene, p);
  const oracle::TrackAnswer want = oracle::track(orc, p);
  ASSERT_TRUE(c.obstacle_ahead);
  ASSERT_TRUE(want.obstacle_ahead);
  EXPECT_NEAR(c.distance_m, want.distance_m, 1e-12);
  // The taper rises 25 mm over 100 mm; above 2.3 mm a little after x = 0.4 (0.4 + ~9 mm).
  EXPECT_GT(c.distance_m, 0.39);
  EXPECT_LT(c.distance_m, 0.41);
  // Within the 0.5 m horizon the reducer reaches full height (plus the lateral curvature).
  EXPECT_LE(want.height_m, c.height_m + 1e-9);
  EXPECT_GE(want.height_m, c.height_m - p.height_step_m - 1e-9);
  EXPECT_GT(c.height_m, 0.025);
}

TEST(Clearance, ConcurrentQueriesOnOneSceneMatchSerialOnes) {
  ClearanceSceneInputs in = mound_scene(0.3);
  in.obstacle_meshes_W.push_back(testing::ring_mesh(kR14_m, 0.015, 0.002, 0.9, 0.04, 128));
  const ClearanceScene scene(in);
  std::vector<TrackProbe> probes;
  for (int i = 0; i < 40; ++i) probes.push_back(floor_probe(-0.2 + 0.0311 * i));
  std::vector<TrackClearance> serial;
  for (const auto& p : probes) serial.push_back(look_ahead(scene, p));
  constexpr int kThreads = 4;  // more threads than the 2 cores, to interleave
  std::vector<std::vector<TrackClearance>> out(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 20; ++rep)
        for (const auto& p : probes) out[t].push_back(look_ahead(scene, p));
    });
  }
  for (auto& th : threads) th.join();
  int ahead = 0;
  for (int t = 0; t < kThreads; ++t) {
    for (size_t i = 0; i < out[t].size(); ++i) {
      ASSERT_TRUE(same(out[t][i], serial[i % probes.size()])) << t << " " << i;
    }
  }
  for (const auto& s : serial) ahead += s.obstacle_ahead;
  EXPECT_GT(ahead, 10);
}

TEST(Clearance, HeightAboveWallDefaultOrientationIsUnitOrthogonal) {
  const ClearanceScene scene(mound_scene(0.0));
  const Eigen::Vector3d spot(0.15, -kR14_m, 0.0), inward = Eigen::Vector3d::UnitY();
  const double h = height_above_wall_m(scene, spot, inward, 0.01, kR14_m, 0.001);
  EXPECT_EQ(h, height_above_wall_m(scene, spot, inward, inward.unitOrthogonal(), 0.01, kR14_m, 0.001));
  // The 30 mm peak at x = 0.15: occupied voxel centres reach y = -0.1525 (cell [-0.155, -0.150]),
  // so the top is at 27.8 mm above y = -R = -0.1778; the result is within +1 mm (tol) of that.
  EXPECT_GE(h, 0.0278 - 1e-9);
  EXPECT_LE(h, 0.0278 + 0.001 + 1e-9);
}

}  // namespace
}  // namespace inpipe::clearance
