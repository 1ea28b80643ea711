// The octree against the analytic recipe: every occupied leaf's voxels are in the recipe, a brute
// force scan of voxel centres finds nothing missing, bed counts against the circular segment, the
// mound's peak against H.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <octomap/OcTree.h>

#include "inpipe/core/rng.hpp"
#include "fixtures.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {
namespace {

using testing::kR14_m;

// The centre of voxel index i is (i + 0.5) res and its cell [i res, (i+1) res): checked against
// OctoMap's own coordinate <-> key conversion, not against our helpers.
TEST(SedimentOctree, GridIsFrameDWithZeroOffset) {
  const double res = 0.005;
  octomap::OcTree tree(res);
  for (int i = -300; i <= 300; ++i) {
    const double centre = voxel_centre_m(i, res);
    EXPECT_NEAR(centre, (i + 0.5) * res, 1e-15);
    const octomap::key_type key = tree.coordToKey(centre);
    EXPECT_EQ(static_cast<int>(key), i + 32768);
    EXPECT_NEAR(tree.keyToCoord(key), centre, 1e-12);
    // The cell's faces are on multiples of res: points just inside either face map to the same key.
    EXPECT_EQ(tree.coordToKey(i * res + 1e-9), key);
    EXPECT_EQ(tree.coordToKey((i + 1) * res - 1e-9), key);
  }
  EXPECT_EQ(octree_key(VoxelIndex{0, -1, 5}), octomap::OcTreeKey(32768, 32767, 32773));
  EXPECT_EQ(voxel_of_key(octomap::OcTreeKey(32768, 32767, 32773)), (VoxelIndex{0, -1, 5}));
}

// Leaf by leaf (the iterator's size: pruned leaves are bigger than res), each voxel of each
// occupied leaf has its centre occupied by the recipe. Returns the number of voxels seen.
std::uint64_t expect_leaves_in_recipe(const octomap::OcTree& tree, const SedimentRecipe& r, int* big_leaves) {
  const double res = r.resolution_m;
  std::uint64_t voxels = 0;
  *big_leaves = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    EXPECT_TRUE(tree.isNodeOccupied(*it)) << "free space is left unknown, so every leaf is occupied";
    const double size = it.getSize();
    const int n = static_cast<int>(std::lround(size / res));
    EXPECT_NEAR(n * res, size, 1e-9);
    if (n > 1) ++*big_leaves;
    // Lowest voxel index of the leaf from its centre coordinate (OctoMap's float point3d).
    const octomap::point3d c = it.getCoordinate();
    const int i0 = static_cast<int>(std::lround(c.x() / res - n / 2.0));
    const int j0 = static_cast<int>(std::lround(c.y() / res - n / 2.0));
    const int k0 = static_cast<int>(std::lround(c.z() / res - n / 2.0));
    for (int i = i0; i < i0 + n; ++i) {
      for (int j = j0; j < j0 + n; ++j) {
        for (int k = k0; k < k0 + n; ++k) {
          const Eigen::Vector3d p(voxel_centre_m(i, res), voxel_centre_m(j, res), voxel_centre_m(k, res));
          EXPECT_TRUE(sediment_occupied(r, p)) << "voxel " << i << " " << j << " " << k << " not in the recipe";
          ++voxels;
        }
      }
    }
  }
  return voxels;
}

// Every voxel centre in the recipe's bounding box that the recipe occupies is occupied in the tree.
// Returns how many there are.
std::uint64_t expect_recipe_in_tree(const octomap::OcTree& tree, const SedimentRecipe& r, double peak_m) {
  const double res = r.resolution_m, R = r.pipe_inner_diameter_m / 2.0;
  std::uint64_t count = 0;
  const int i_max = static_cast<int>(std::ceil(r.length_m / res)) + 1;
  const int j_min = static_cast<int>(std::floor(-R / res)) - 1, j_max = static_cast<int>(std::ceil((-R + peak_m) / res)) + 1;
  const int k_max = static_cast<int>(std::ceil(R / res)) + 1;
  for (int i = -1; i <= i_max; ++i) {
    for (int k = -k_max; k <= k_max; ++k) {
      for (int j = j_min; j <= j_max; ++j) {
        const Eigen::Vector3d p(voxel_centre_m(i, res), voxel_centre_m(j, res), voxel_centre_m(k, res));
        if (!sediment_occupied(r, p)) continue;
        ++count;
        const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
        EXPECT_TRUE(node != nullptr && tree.isNodeOccupied(node)) << "missing voxel " << i << " " << j << " " << k;
      }
    }
  }
  return count;
}

void expect_octree_is_recipe(const SedimentRecipe& r, double peak_m, bool expect_pruning) {
  const auto tree = build_sediment_octree(r);
  ASSERT_EQ(tree->getResolution(), r.resolution_m);
  int big_leaves = 0;
  const std::uint64_t in_tree = expect_leaves_in_recipe(*tree, r, &big_leaves);
  const std::uint64_t in_recipe = expect_recipe_in_tree(*tree, r, peak_m);
  EXPECT_GT(in_recipe, 0u);
  EXPECT_EQ(in_tree, in_recipe);
  EXPECT_EQ(count_occupied_voxels(*tree), in_recipe);
  if (expect_pruning) {
    EXPECT_GT(big_leaves, 0) << "a solid deposit should prune into bigger leaves";
  }
}

TEST(SedimentOctree, MoundMatchesRecipe) { expect_octree_is_recipe(testing::mound_30mm(), 0.03, false); }
TEST(SedimentOctree, BedWithRampsMatchesRecipe) { expect_octree_is_recipe(testing::bed(0.05, 0.08), 0.05, true); }
TEST(SedimentOctree, DunesMatchRecipe) { expect_octree_is_recipe(testing::dunes(7), 0.035, false); }
TEST(SedimentOctree, FineMoundMatchesRecipe) {
  SedimentRecipe r = testing::mound_30mm();
  r.resolution_m = 0.002;  // 2.5x finer, and not a divisor of R
  expect_octree_is_recipe(r, 0.03, false);
}

// A bed of depth H and no ramps occupies a circular segment x L. Segment area by hand:
// R = 0.1778, H = 0.05: half-angle t = acos((R - H)/R) = acos(0.718785...), area = R^2 t - (R-H) R sin t.
// Discretization bound: the x columns are exact (L / res = 80 whole columns); in each x slice, each
// z column's count of voxel centres differs from (its length / res) by less than 1, and there are
// at most chord / res + 1 z columns; the midpoint sum of column lengths differs from the area by at
// most the two edge columns (< 2 H res). So |N - A L / res^3| < (chord/res + 1 + 2 H / res) L / res.
TEST(SedimentOctree, BedCountMatchesSegmentArea) {
  const double H = 0.05, R = kR14_m, res = 0.005, L = 0.4;
  const double t = std::acos((R - H) / R);
  const double area = R * R * t - (R - H) * R * std::sin(t);
  // By hand: t = 0.768743 rad, R^2 t = 0.0316128 * 0.768743 = 0.0243023, (R - H) R sin t =
  // 0.1278 * 0.1778 * 0.695149 = 0.0157960, area = 0.0085063 (to the rounding of these digits).
  EXPECT_NEAR(area, 0.0085045, 2e-6);
  const double chord = 2.0 * R * std::sin(t);
  const double expected = area * L / (res * res * res);
  const double bound = (chord / res + 1.0 + 2.0 * H / res) * (L / res);
  const auto tree = build_sediment_octree(testing::bed(H, 0.0));
  const double n = static_cast<double>(count_occupied_voxels(*tree));
  std::cout << "bed 50 mm: " << n << " voxels, segment estimate " << expected << " (bound +-" << bound
            << "), leaves " << tree->getNumLeafNodes() << "\n";
  EXPECT_NEAR(n, expected, bound);
  // Sharper: the flat top is the same in every column, so its rounding is systematic, not random:
  // the top -R + H = -0.1278 m lies 0.44 voxel above the face at -0.130 m, and the centre above
  // that face (-0.1275 m) is out. Counted that way the deposit is H_eff = 0.1778 - 0.130 = 0.0478 m
  // deep: t = acos(0.13 / 0.1778) = 0.750778, area = 0.00796567 m^2, 25490.1 voxels. What is left
  // is the rounding at the curved wall, which averages out over the 49 z columns (< 1 %).
  const double top_face = (std::floor((-R + H) / res - 0.5) + 1.0) * res;
  EXPECT_NEAR(top_face, -0.130, 1e-12);
  const double H_eff = top_face + R;
  const double t_eff = std::acos((R - H_eff) / R);
  const double expected_eff = (R * R * t_eff - (R - H_eff) * R * std::sin(t_eff)) * L / (res * res * res);
  EXPECT_NEAR(expected_eff, 25490.1, 0.1);
  EXPECT_NEAR(n, expected_eff, 0.01 * expected_eff);
}

// The highest occupied voxel top: every occupied centre is <= -R + h <= -R + H, so tops are <=
// -R + H + res/2; the column nearest the peak has h >= H cos^2(pi res / (2L)) cos^2(pi res / (2W)) and
// holds a centre above -R + h - res, so its top is > -R + h - res/2.
TEST(SedimentOctree, MoundPeakVoxelHeight) {
  const SedimentRecipe r = testing::mound_30mm();
  const double res = r.resolution_m, H = r.height_m, R = kR14_m;
  const auto tree = build_sediment_octree(r);
  double top = -1e9;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    top = std::max(top, static_cast<double>(it.getCoordinate().y()) + it.getSize() / 2.0);
  }
  const double cx = std::cos(M_PI * res / (2.0 * r.length_m)), cz = std::cos(M_PI * res / (2.0 * r.width_m));
  const double h_near_peak = H * cx * cx * cz * cz;
  EXPECT_LE(top, -R + H + res / 2.0 + 1e-6);  // 1e-6: the float coordinate
  EXPECT_GT(top, -R + h_near_peak - res / 2.0 - 1e-6);
}

// Column tops at column centres: the top of the highest voxel whose centre is under the surface is
// within half a voxel of the surface; and sediment_top_from_octree agrees with a direct scan.
TEST(SedimentOctree, ColumnTopsFollowTheSurface) {
  const SedimentRecipe r = testing::mound_30mm();
  const double res = r.resolution_m, R = kR14_m;
  const auto tree = build_sediment_octree(r);
  int columns = 0;
  for (int i = -2; i < 84; ++i) {
    for (int k = -40; k < 40; ++k) {
      const double x = voxel_centre_m(i, res), z = voxel_centre_m(k, res);
      const double top = sediment_top_from_octree(*tree, x, z);
      // Direct scan of the column with search(), top down.
      double scan = -std::numeric_limits<double>::infinity();
      for (int j = 0; j >= -40; --j) {
        const octomap::OcTreeNode* n = tree->search(x, voxel_centre_m(j, res), z);
        if (n && tree->isNodeOccupied(n)) {
          scan = (j + 1) * res;
          break;
        }
      }
      EXPECT_EQ(top, scan) << i << " " << k;
      // Anywhere in the column, not only at its centre.
      EXPECT_EQ(sediment_top_from_octree(*tree, i * res + 0.3 * res, k * res + 0.9 * res), top);
      if (std::isinf(top)) continue;
      ++columns;
      const double surface = -R + sediment_height_m(r, x, z);
      EXPECT_LE(top, surface + res / 2.0 + 1e-12);
      EXPECT_GT(top, surface - res / 2.0 - 1e-12);
    }
  }
  EXPECT_GT(columns, 1000);
}

TEST(SedimentOctree, TopOfEmptyTreeAndFarColumns) {
  octomap::OcTree empty(0.005);
  EXPECT_TRUE(std::isinf(sediment_top_from_octree(empty, 0.1, 0.0)));
  const auto tree = build_sediment_octree(testing::mound_30mm());
  EXPECT_TRUE(std::isinf(sediment_top_from_octree(*tree, -0.1, 0.0)));
  EXPECT_TRUE(std::isinf(sediment_top_from_octree(*tree, 0.2, 0.15)));
  EXPECT_TRUE(std::isinf(sediment_top_from_octree(*tree, 1e6, 0.0)));  // beyond the key range
}

// Dunes from the seed: the same seed gives the same heights, another seed other heights; the
// height stays within [0, base + H] and equals the base (tapered by the ramps) between ridges.
TEST(SedimentOctree, DunesDeterministicPerSeed) {
  const SedimentRecipe a = testing::dunes(11), b = testing::dunes(11), c = testing::dunes(12);
  int differ = 0;
  for (int n = 0; n <= 600; ++n) {
    const double x = n * 0.001;
    const double ha = sediment_height_m(a, x, 0.0);
    EXPECT_EQ(ha, sediment_height_m(b, x, 0.0));
    EXPECT_EQ(ha, sediment_height_m(a, x, 0.07)) << "dunes are transverse: no dependence on z";
    EXPECT_GE(ha, 0.0);
    EXPECT_LE(ha, a.base_m + a.height_m);
    if (x >= a.ramp_m && x <= a.length_m - a.ramp_m) {
      EXPECT_GE(ha, a.base_m);
    }
    if (std::abs(ha - sediment_height_m(c, x, 0.0)) > 1e-4) ++differ;
  }
  EXPECT_GT(differ, 100);
  EXPECT_EQ(sediment_height_m(a, -0.01, 0.0), 0.0);
  EXPECT_EQ(sediment_height_m(a, 0.61, 0.0), 0.0);
}

// Hand values of h(x, z).
TEST(SedimentOctree, HeightsByHand) {
  const SedimentRecipe m = testing::mound_30mm();
  EXPECT_NEAR(sediment_height_m(m, 0.2, 0.0), 0.03, 1e-15);
  EXPECT_NEAR(sediment_height_m(m, 0.1, 0.0), 0.015, 1e-15);         // cos^2(pi/4) = 1/2
  EXPECT_NEAR(sediment_height_m(m, 0.1, 0.05), 0.0075, 1e-15);       // and again across
  EXPECT_EQ(sediment_height_m(m, 0.2, 0.1), 0.0);                    // |z| = W/2
  const SedimentRecipe b = testing::bed(0.05, 0.08);
  EXPECT_NEAR(sediment_height_m(b, 0.04, 0.1), 0.025, 1e-15);        // half way up the ramp
  EXPECT_EQ(sediment_height_m(b, 0.2, -0.15), 0.05);
  EXPECT_NEAR(sediment_height_m(b, 0.38, 0.0), 0.0125, 1e-15);       // a quarter up the far ramp
  // Membership: on the floor under the mound's peak, yes; above the surface, no; outside the bore, no.
  EXPECT_TRUE(sediment_occupied(m, Eigen::Vector3d(0.2, -kR14_m + 0.001, 0.0)));
  EXPECT_FALSE(sediment_occupied(m, Eigen::Vector3d(0.2, -kR14_m + 0.031, 0.0)));
  EXPECT_FALSE(sediment_occupied(m, Eigen::Vector3d(0.2, -kR14_m - 0.001, 0.0)));
  EXPECT_FALSE(sediment_occupied(b, Eigen::Vector3d(0.2, -0.16, 0.09)));  // y^2 + z^2 > R^2
}

// Size of the reference mound (the build time is printed by benches/bench_mesh, not asserted here).
TEST(SedimentOctree, ReferenceMoundSize) {
  const SedimentRecipe r = testing::mound_30mm();
  const auto tree = build_sediment_octree(r);
  std::cout << "30 mm mound at 5 mm: " << count_occupied_voxels(*tree) << " voxels, " << tree->getNumLeafNodes()
            << " leaves, " << tree->size() << " nodes\n";
  EXPECT_EQ(count_occupied_voxels(*tree), sediment_voxels(r).size());
}

}  // namespace
}  // namespace inpipe::obstacles
