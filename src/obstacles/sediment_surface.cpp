// sediment_surface_mesh: the height-field surface over an octree's columns (sediment.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <octomap/OcTree.h>

#include "inpipe/core/error.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {
namespace {
// Half-width of the averaging window, in columns (assumed: 2, a 5 x 5 window, spans a terrace of
// the 20 deg bed ramps at 10 mm voxels; measured effect: docs/physics-findings.md section 8,
// "Sediment surface").
constexpr int kSmoothHalfWidth = 2;
}  // namespace

network::TriangleMesh sediment_surface_mesh(const octomap::OcTree& tree, double pipe_inner_radius_m) {
  check(pipe_inner_radius_m > 0.0, "sediment_surface_mesh: radius must be > 0");
  const double res = tree.getResolution();
  const double R = pipe_inner_radius_m;

  // Highest occupied voxel row per column (i, k); occupied_voxels sorts a column's voxels lowest
  // first, so the last one seen is the top.
  std::map<std::pair<int, int>, int> top_row;
  for (const VoxelIndex& v : occupied_voxels(tree)) top_row[{v.i, v.k}] = v.j;

  // Grid cells (i, k)..(i+1, k+1) between four column centres: every cell with a corner on
  // sediment. Its corners are the vertices; corners without sediment are the fringe.
  std::map<std::pair<int, int>, int> vertex_of;  // column -> vertex index, assigned below
  std::vector<std::pair<int, int>> cells;
  for (const auto& [col, row] : top_row) {
    for (int di = -1; di <= 0; ++di) {
      for (int dk = -1; dk <= 0; ++dk) cells.push_back({col.first + di, col.second + dk});
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (const auto& c : cells) {
    for (int di = 0; di <= 1; ++di) {
      for (int dk = 0; dk <= 1; ++dk) vertex_of[{c.first + di, c.second + dk}] = -1;
    }
  }

  network::TriangleMesh mesh;
  mesh.vertices_W.reserve(vertex_of.size());
  for (auto& [col, index] : vertex_of) {  // std::map: sorted, so the numbering is deterministic
    const double x = voxel_centre_m(col.first, res), z = voxel_centre_m(col.second, res);
    const auto top = top_row.find(col);
    double y;
    if (top != top_row.end()) {
      // Upper faces of the highest occupied voxels, averaged over the sediment columns within
      // kSmoothHalfWidth columns: the octree's one-voxel terraces would otherwise be steps of one
      // resolution that a wheel must climb (a 10 mm step is taller than the 5 mm weld bead that
      // the robot cannot negotiate). On slopes under 45 deg the average stays within one
      // resolution of the column's own top.
      double sum = 0.0;
      int n = 0;
      for (int di = -kSmoothHalfWidth; di <= kSmoothHalfWidth; ++di) {
        for (int dk = -kSmoothHalfWidth; dk <= kSmoothHalfWidth; ++dk) {
          const auto nb = top_row.find({col.first + di, col.second + dk});
          if (nb == top_row.end()) continue;
          sum += static_cast<double>(nb->second + 1) * res;
          ++n;
        }
      }
      y = sum / n;
    } else {
      // Just outside the wall at this z (for |z| >= R, just below the circle's widest point).
      y = -std::sqrt(std::max(0.0, R * R - z * z)) - kSurfaceBelowWall_m;
    }
    index = static_cast<int>(mesh.vertices_W.size());
    mesh.vertices_W.emplace_back(x, y, z);
  }

  mesh.triangles.reserve(2 * cells.size());
  auto on_sediment = [&](std::pair<int, int> col) { return top_row.count(col) != 0; };
  for (const auto& c : cells) {
    const std::pair<int, int> ca = c, cb{c.first + 1, c.second}, cc{c.first, c.second + 1},
                              cd{c.first + 1, c.second + 1};
    const int a = vertex_of.at(ca), b = vertex_of.at(cb), cv = vertex_of.at(cc), d = vertex_of.at(cd);
    // a = (i, k), b = (i+1, k) (+x), c = (i, k+1) (+z). In the x-z projection (c - a) x (b - a)
    // has y component dz dx > 0, so (a, c, b) and (b, c, d) face +y whatever the heights.
    if (on_sediment(ca) || on_sediment(cc) || on_sediment(cb)) mesh.triangles.push_back({a, cv, b});
    if (on_sediment(cb) || on_sediment(cc) || on_sediment(cd)) mesh.triangles.push_back({b, cv, d});
  }
  // Drop fringe vertices that only the left-out triangles used (order kept, so still deterministic).
  std::vector<int> remap(mesh.vertices_W.size(), -1);
  for (const auto& t : mesh.triangles) {
    for (int v : t) remap[v] = 0;
  }
  std::vector<Eigen::Vector3d> used;
  for (std::size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == 0) {
      remap[v] = static_cast<int>(used.size());
      used.push_back(mesh.vertices_W[v]);
    }
  }
  for (auto& t : mesh.triangles) {
    for (int& v : t) v = remap[v];
  }
  mesh.vertices_W = std::move(used);
  return mesh;
}

}  // namespace inpipe::obstacles
