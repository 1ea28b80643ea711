// The wheels' surface against the octree it is made from: heights within one resolution of the
// octree's column tops over the deposit, faces up, nothing inside the bore where there is no
// sediment; and its size and cost for the reference mound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include <octomap/OcTree.h>

#include "inpipe/core/rng.hpp"
#include "fixtures.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {
namespace {

using testing::kR14_m;

// Height of the mesh at (x, z): brute force over every triangle, barycentric in the x-z projection.
std::optional<double> mesh_height_at(const network::TriangleMesh& mesh, double x, double z) {
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_W[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_W[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_W[t[2]];
    const double det = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
    if (std::abs(det) < 1e-18) continue;
    const double l1 = ((x - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (z - a.z())) / det;
    const double l2 = ((b.x() - a.x()) * (z - a.z()) - (x - a.x()) * (b.z() - a.z())) / det;
    const double l0 = 1.0 - l1 - l2;
    const double e = -1e-12;
    if (l0 >= e && l1 >= e && l2 >= e) return l0 * a.y() + l1 * b.y() + l2 * c.y();
  }
  return std::nullopt;
}

bool column_has_sediment(const octomap::OcTree& tree, double x, double z) {
  return !std::isinf(sediment_top_from_octree(tree, x, z));
}

void expect_surface_follows_octree(const SedimentRecipe& r, int samples) {
  const double res = r.resolution_m, R = r.pipe_inner_diameter_m / 2.0;
  const auto tree = build_sediment_octree(r);
  const network::TriangleMesh mesh = sediment_surface_mesh(*tree, R);
  ASSERT_GT(mesh.triangles.size(), 0u);

  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    EXPECT_GT(network::triangle_normal(mesh, i).y(), 0.0) << "triangle " << i << " does not face up";
  }
  for (const Eigen::Vector3d& v : mesh.vertices_W) {
    const bool inside_bore = v.y() * v.y() + v.z() * v.z() < R * R;
    if (!column_has_sediment(*tree, v.x(), v.z())) {
      EXPECT_FALSE(inside_bore) << "vertex inside the bore over a column without sediment: " << v.transpose();
      // ... and no deeper below the wall than needed: the mesh stays near the wall.
      EXPECT_LE(v.y() * v.y() + v.z() * v.z(), (R + 2e-3) * (R + 2e-3));
    } else {
      EXPECT_TRUE(inside_bore);
      // The 5 x 5 smoothing moves a column-centre vertex by less than one resolution from its top.
      EXPECT_LT(std::abs(v.y() - sediment_top_from_octree(*tree, v.x(), v.z())), res)
          << "column centre more than one resolution off the octree top";
    }
  }

  // Random points over the deposit: all four surrounding column centres hold sediment.
  Rng rng(20240611);
  int tested = 0;
  double worst = 0.0;
  for (int n = 0; n < samples * 20 && tested < samples; ++n) {
    const double x = r.length_m * rng.uniform01();
    const double z = R * (2.0 * rng.uniform01() - 1.0);
    const double i = std::floor(x / res - 0.5), k = std::floor(z / res - 0.5);  // lower-left centre
    bool all = true;
    for (int di = 0; di <= 1; ++di) {
      for (int dk = 0; dk <= 1; ++dk) all = all && column_has_sediment(*tree, (i + di + 0.5) * res, (k + dk + 0.5) * res);
    }
    if (!all) continue;
    const auto h = mesh_height_at(mesh, x, z);
    ASSERT_TRUE(h.has_value()) << "no triangle under " << x << " " << z;
    const double top = sediment_top_from_octree(*tree, x, z);
    EXPECT_NEAR(*h, top, res + 1e-12) << "at " << x << " " << z;
    worst = std::max(worst, std::abs(*h - top));
    ++tested;
  }
  EXPECT_EQ(tested, samples);
  std::cout << to_string(r.kind) << ": " << mesh.triangles.size() << " triangles, worst |mesh - octree top| "
            << worst * 1e3 << " mm over " << tested << " points\n";
}

TEST(SedimentSurface, MoundWithinOneResolutionOfOctree) { expect_surface_follows_octree(testing::mound_30mm(), 1500); }
TEST(SedimentSurface, BedWithRampsWithinOneResolutionOfOctree) {
  expect_surface_follows_octree(testing::bed(0.05, 0.08), 1500);
}
TEST(SedimentSurface, DunesWithinOneResolutionOfOctree) { expect_surface_follows_octree(testing::dunes(3), 1500); }

// A flat bed: the surface over its middle is the plane of the top voxel faces.
TEST(SedimentSurface, FlatBedIsFlat) {
  const SedimentRecipe r = testing::bed(0.05, 0.0);
  const auto tree = build_sediment_octree(r);
  const network::TriangleMesh mesh = sediment_surface_mesh(*tree, kR14_m);
  const double top = sediment_top_from_octree(*tree, 0.2, 0.0);
  for (double z = -0.1; z <= 0.1; z += 0.0131) {
    const auto h = mesh_height_at(mesh, 0.2 + z / 3.0, z);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(*h, top, 1e-12);
  }
}

// Every triangle touches the deposit (the rest would lie outside the bore): the triangle count is
// about two per column with sediment, plus the rim.
TEST(SedimentSurface, ReferenceMoundSize) {
  const SedimentRecipe r = testing::mound_30mm();
  const auto tree = build_sediment_octree(r);
  const network::TriangleMesh mesh = sediment_surface_mesh(*tree, kR14_m);
  int columns = 0;
  for (int i = 0; i < 80; ++i) {
    for (int k = -40; k < 40; ++k) columns += column_has_sediment(*tree, (i + 0.5) * 0.005, (k + 0.5) * 0.005);
  }
  std::cout << "30 mm mound surface: " << columns << " columns with sediment, " << mesh.vertices_W.size()
            << " vertices, " << mesh.triangles.size() << " triangles\n";
  EXPECT_LT(mesh.triangles.size(), 2u * columns + 8u * static_cast<unsigned>(std::sqrt(columns)) * 4u);
  EXPECT_GT(mesh.triangles.size(), 2u * columns - 1u);
}

}  // namespace
}  // namespace inpipe::obstacles

namespace inpipe::obstacles {
namespace {

// Every vertex is used by a triangle, and every triangle has a vertex on sediment.
TEST(SedimentSurface, NoUnusedVerticesAndNoEmptyTriangles) {
  const auto tree = build_sediment_octree(testing::mound_30mm());
  const network::TriangleMesh mesh = sediment_surface_mesh(*tree, testing::kR14_m);
  std::vector<bool> used(mesh.vertices_W.size(), false);
  for (const auto& t : mesh.triangles) {
    bool touches = false;
    for (int v : t) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, static_cast<int>(mesh.vertices_W.size()));
      used[v] = true;
      touches = touches || !std::isinf(sediment_top_from_octree(*tree, mesh.vertices_W[v].x(), mesh.vertices_W[v].z()));
    }
    EXPECT_TRUE(touches);
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

}  // namespace
}  // namespace inpipe::obstacles
