// look_ahead and height_above_wall_m against the brute-force voxel oracle (oracle.hpp): every
// field the controller uses, for several deposits and many probes.
//
// Agreement required (stated once, used by every check below):
//  - obstacle_ahead: exactly equal.
//  - distance_m: exactly the oracle's first station (same cells, same closed-box convention); the
//    probe offsets are chosen off the 5 mm voxel grid so no voxel face lies on a cell boundary.
//  - height_m, height_at_first_m: the module returns the upper end of a bisection bracket, so the
//    oracle's exact height must lie in [h - height_step_m - 1e-9, h + 1e-9]; capped at max_height_m.
//  (The oracle and FCL see the same voxels, so "within the octree resolution" collapses to
//   "within the bisection step" here.)
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <string>

#include "builders.hpp"
#include "inpipe/clearance/clearance.hpp"
#include "oracle.hpp"

namespace inpipe::clearance {
namespace {

using testing::kPi;
using testing::kR14_m;

// A non-trivial pose of D in W (inclined by 10 deg about z, offset), so frames are exercised.
Eigen::Isometry3d pose_WD() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(1.25, 0.4, -0.3));
  X.rotate(Eigen::AngleAxisd(10.0 * kPi / 180.0, Eigen::Vector3d::UnitZ()));
  return X;
}

// A wheel on the wall at angle a (0 = floor, toward +z_D), at axial x_D, moving along sign * x_D.
TrackProbe probe_D(const Eigen::Isometry3d& X_WD, double R, double x_D, double a, int sign,
                   double horizon_m, double station_m) {
  TrackProbe p;
  p.contact_W = X_WD * Eigen::Vector3d(x_D, -R * std::cos(a), R * std::sin(a));
  p.inward_W = X_WD.linear() * Eigen::Vector3d(0.0, std::cos(a), -std::sin(a));
  p.ahead_W = X_WD.linear() * Eigen::Vector3d(sign, 0.0, 0.0);
  p.horizon_m = horizon_m;
  p.station_m = station_m;
  p.track_half_width_m = 0.0151;  // a 30 mm wide wheel (assumed), off the grid by 0.1 mm
  p.max_height_m = R;              // nothing taller than the radius is on the wheel's side
  p.height_tolerance_m = 0.0023;   // above chord sag + lateral curvature (~0.85 mm), off-grid
  p.height_step_m = 0.001;
  return p;
}

struct Tally {
  int ahead = 0, clear = 0;
};

void expect_matches(const TrackClearance& got, const oracle::TrackAnswer& want, const TrackProbe& p,
                    const std::string& what, Tally& tally) {
  ASSERT_EQ(got.obstacle_ahead, want.obstacle_ahead) << what;
  if (!want.obstacle_ahead) {
    ++tally.clear;
    EXPECT_EQ(got.distance_m, p.horizon_m) << what;
    EXPECT_EQ(got.height_m, 0.0) << what;
    EXPECT_EQ(got.height_at_first_m, 0.0) << what;
    return;
  }
  ++tally.ahead;
  EXPECT_NEAR(got.distance_m, want.distance_m, 1e-12) << what;
  const double step = p.height_step_m, eps = 1e-9;
  const double h = std::min(want.height_m, p.max_height_m);
  EXPECT_LE(h, got.height_m + eps) << what;
  EXPECT_GE(h, got.height_m - step - eps) << what;
  const double h1 = std::min(want.height_at_first_m, p.max_height_m);
  EXPECT_LE(h1, got.height_at_first_m + eps) << what;
  EXPECT_GE(h1, got.height_at_first_m - step - eps) << what;
}

// One deposit at pose_WD(), as the module sees it and as the oracle does.
struct DepositScenes {
  Eigen::Isometry3d X_WD;
  ClearanceScene scene;
  oracle::OracleScene orc;
};
DepositScenes deposit_scenes(const std::shared_ptr<octomap::OcTree>& tree) {
  const Eigen::Isometry3d X_WD = pose_WD();
  ClearanceSceneInputs in;
  in.deposits.push_back({tree, X_WD});
  DepositScenes d{X_WD, ClearanceScene(in), {}};
  d.orc.add_octree(*tree, X_WD);
  return d;
}

void check_deposit(const std::shared_ptr<octomap::OcTree>& tree, double deposit_length_m,
                   const std::string& name, int min_ahead, int min_clear) {
  const DepositScenes d = deposit_scenes(tree);
  const Eigen::Isometry3d& X_WD = d.X_WD;
  const ClearanceScene& scene = d.scene;
  const oracle::OracleScene& orc = d.orc;

  const double R = kR14_m;
  // Before, at the start of, inside, near the end of, and past the deposit. Off every voxel grid
  // AND off every cell boundary: in units of 10 um each x is odd, while voxel faces (4 or 5 mm) and
  // station multiples (5 or 7.3 mm) are even, so x + k * station never lands on a voxel face.
  // (On an exact coincidence FCL and the oracle may disagree by one cell: see
  // FclPitfalls.TouchingFacesCountAsCollisionBoxVsVoxel and the report.)
  const double xs[] = {-0.21131, -0.01173, 0.06131, 0.5 * deposit_length_m + 0.00211,
                       deposit_length_m - 0.03391, deposit_length_m + 0.12371};
  // Floor, small lateral offsets, further up the side, the side (90 deg), and the crown.
  const double angles[] = {0.0, 0.047, -0.118, 0.42, -0.73, 0.5 * kPi, 2.3, kPi};
  const double horizons[] = {0.5, 0.0937};   // the short one ends before the deposit from x = -0.21
  const double stations[] = {0.005, 0.0073};
  Tally tally;
  for (double x : xs)
    for (double a : angles)
      for (int sign : {+1, -1})
        for (double hz : horizons)
          for (double st : stations) {
            const TrackProbe p = probe_D(X_WD, R, x, a, sign, hz, st);
            const std::string what = name + " x=" + std::to_string(x) + " a=" + std::to_string(a) +
                                     " dir=" + std::to_string(sign) + " horizon=" +
                                     std::to_string(hz) + " station=" + std::to_string(st);
            expect_matches(look_ahead(scene, p), oracle::track(orc, p), p, what, tally);
          }
  // The probe set must actually exercise both outcomes.
  EXPECT_GE(tally.ahead, min_ahead) << name;
  EXPECT_GE(tally.clear, min_clear) << name;
  std::printf("%s: %d probes with an obstacle ahead, %d clear\n", name.c_str(), tally.ahead,
              tally.clear);
}

// A wheel rolling toward, over and past a deposit with every query hinted by the one before (as the
// loop queries: src/sim/self_rescue.cpp), each checked against the oracle under the same agreement as the
// unhinted queries. Steps of 2.02 mm (an even count of 10 um, so every x stays odd: off the voxel
// and cell grids, as above), forward and, for the last third, backing up. Also: the hinted queries
// answer with at least a third fewer FCL calls once the obstacle is in view (measured: 3.0x fewer
// on the mound, 2.0x on the blobs).
void check_hinted_sequence(const std::shared_ptr<octomap::OcTree>& tree, double deposit_length_m, const std::string& name) {
  const DepositScenes d = deposit_scenes(tree);
  const Eigen::Isometry3d& X_WD = d.X_WD;
  const ClearanceScene& scene = d.scene;
  const oracle::OracleScene& orc = d.orc;
  const double R = kR14_m, step = 0.00202;
  Tally tally;
  long hinted_calls = 0, full_calls = 0;
  for (double a : {0.0, -0.118, 0.42}) {
    for (double st : {0.005, 0.0073}) {
      TrackClearance prev{};
      double x = -0.21131, prev_x = x;
      const int forward = static_cast<int>((deposit_length_m + 0.35) / step);
      for (int k = 0; k < forward + forward / 3; ++k) {
        x = k < forward ? -0.21131 + k * step : -0.21131 + (2 * forward - k) * step;
        const TrackProbe p = probe_D(X_WD, R, x, a, +1, 0.5, st);
        const TrackClearance got = look_ahead(scene, p, prev, x - prev_x);
        const std::string what = name + " hinted x=" + std::to_string(x) + " a=" + std::to_string(a) +
                                 " station=" + std::to_string(st);
        expect_matches(got, oracle::track(orc, p), p, what, tally);
        // As the loop asks (no height over the first cell): the same distance, a height within the
        // same agreement; checked on the side, not chained.
        TrackProbe lean = p;
        lean.want_height_at_first = false;
        const TrackClearance got_lean = look_ahead(scene, lean, prev, x - prev_x);
        oracle::TrackAnswer want_lean = oracle::track(orc, p);
        want_lean.height_at_first_m = 0.0;
        Tally ignored;
        expect_matches(got_lean, want_lean, lean, what + " lean", ignored);
        if (got.obstacle_ahead) {
          hinted_calls += got.fcl_calls;
          full_calls += look_ahead(scene, p).fcl_calls;
        }
        prev = got;
        prev_x = x;
      }
    }
  }
  EXPECT_GE(tally.ahead, 200) << name;
  EXPECT_GE(tally.clear, 50) << name;
  EXPECT_LT(3 * hinted_calls, 2 * full_calls) << name;  // at least a third fewer
  std::printf("%s hinted: %d probes with an obstacle ahead, %d clear; FCL calls with one ahead: %ld hinted, %ld full\n",
              name.c_str(), tally.ahead, tally.clear, hinted_calls, full_calls);
}

TEST(ClearanceVsVoxelOracle, HintedQueriesAlongAMound) {
  check_hinted_sequence(testing::mound(0.005, kR14_m, 0.030, 0.30, 0.20), 0.30, "mound");
}

TEST(ClearanceVsVoxelOracle, HintedQueriesAlongRandomBlobs) {
  check_hinted_sequence(testing::blobs(0.004, kR14_m, 0.35, 14, 7), 0.35, "blobs");
}

TEST(ClearanceVsVoxelOracle, Mound30mmAt5mm) {
  // The bench's mound: 30 mm tall, 0.3 m long, 0.2 m wide, 5 mm voxels, 14 in pipe.
  check_deposit(testing::mound(0.005, kR14_m, 0.030, 0.30, 0.20), 0.30, "mound", 40, 40);
}

TEST(ClearanceVsVoxelOracle, BedWithRamps) {
  // A 45 mm bed over 0.4 m with 0.08 m ramps: it reaches up the side of the wall (small angles).
  check_deposit(testing::bed(0.005, kR14_m, 0.045, 0.40, 0.08), 0.40, "bed", 40, 40);
}

TEST(ClearanceVsVoxelOracle, RandomBlobsFixedSeed) {
  // 14 balls all around the wall from seed 7; 4 mm voxels (pruned leaves of 8 mm and more occur).
  check_deposit(testing::blobs(0.004, kR14_m, 0.35, 14, 7), 0.35, "blobs", 20, 40);
}

TEST(ClearanceVsVoxelOracle, PrunedLeavesAreLargerThanTheResolution) {
  // The oracle must use each leaf's real size: the bed has merged leaves, so a 5 mm-per-leaf
  // oracle would be wrong. Pin that such leaves exist in the test data.
  const auto tree = testing::bed(0.005, kR14_m, 0.045, 0.40, 0.08);
  int large = 0;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    if (it.getSize() > 0.0051) ++large;
  }
  EXPECT_GT(large, 10);
}

TEST(ClearanceVsVoxelOracle, HeightAboveWallSpot) {
  const Eigen::Isometry3d X_WD = pose_WD();
  const auto tree = testing::mound(0.005, kR14_m, 0.030, 0.30, 0.20);
  ClearanceSceneInputs in;
  in.deposits.push_back({tree, X_WD});
  const ClearanceScene scene(in);
  oracle::OracleScene orc;
  orc.add_octree(*tree, X_WD);
  const double tol = 0.0011, half = 0.0077;
  int nonzero = 0;
  for (double x = -0.0213; x < 0.33; x += 0.0237) {
    for (double a : {0.0, 0.061, -0.33, 0.9}) {
      const Eigen::Vector3d spot = X_WD * Eigen::Vector3d(x, -kR14_m * std::cos(a), kR14_m * std::sin(a));
      const Eigen::Vector3d inward = X_WD.linear() * Eigen::Vector3d(0.0, std::cos(a), -std::sin(a));
      const Eigen::Vector3d along = X_WD.linear() * Eigen::Vector3d::UnitX();
      const double h = height_above_wall_m(scene, spot, inward, along, half, kR14_m, tol);
      oracle::Prism pr{spot, oracle::frame_of(along, inward), -half, half, half, tol, kR14_m};
      const oracle::PrismAnswer want = oracle::query(orc, pr);
      const std::string what = "x=" + std::to_string(x) + " a=" + std::to_string(a);
      if (!want.any) {
        EXPECT_EQ(h, 0.0) << what;
        continue;
      }
      ++nonzero;
      EXPECT_LE(want.max_n, h + 1e-9) << what;
      EXPECT_GE(want.max_n, h - tol - 1e-9) << what;
    }
  }
  EXPECT_GT(nonzero, 8);
}

}  // namespace
}  // namespace inpipe::clearance
