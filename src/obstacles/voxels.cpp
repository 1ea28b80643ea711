#include "inpipe/obstacles/voxels.hpp"

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

#include "inpipe/core/error.hpp"

namespace inpipe::obstacles {

namespace {
// Tree depth OctoMap's OcTree always uses; the key arithmetic above assumes it.
constexpr unsigned kTreeDepth = 16;
}  // namespace

double voxel_centre_m(int index, double resolution_m) {
  return (static_cast<double>(index) + 0.5) * resolution_m;
}

int voxel_index_of(double coordinate_m, double resolution_m) {
  return static_cast<int>(std::floor(coordinate_m / resolution_m));
}

octomap::OcTreeKey octree_key(const VoxelIndex& v) {
  auto key = [](int index) {
    check(index >= -kOctreeKeyOffset && index < kOctreeKeyOffset, "octree_key: voxel index outside the key range");
    return static_cast<octomap::key_type>(index + kOctreeKeyOffset);
  };
  return octomap::OcTreeKey(key(v.i), key(v.j), key(v.k));
}

VoxelIndex voxel_of_key(const octomap::OcTreeKey& key) {
  return VoxelIndex{static_cast<int>(key[0]) - kOctreeKeyOffset, static_cast<int>(key[1]) - kOctreeKeyOffset,
                    static_cast<int>(key[2]) - kOctreeKeyOffset};
}

std::uint64_t count_occupied_voxels(const octomap::OcTree& tree) {
  check(tree.getTreeDepth() == kTreeDepth, "count_occupied_voxels: octree depth is not 16");
  std::uint64_t n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const unsigned level = kTreeDepth - it.getDepth();  // edge of the leaf = 2^level voxels
    n += std::uint64_t{1} << (3 * level);
  }
  return n;
}

std::vector<VoxelIndex> occupied_voxels(const octomap::OcTree& tree) {
  check(tree.getTreeDepth() == kTreeDepth, "occupied_voxels: octree depth is not 16");
  std::vector<VoxelIndex> out;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    // getIndexKey(): the key of the leaf's lowest corner voxel; its edge is getSize() = 2^level res.
    const unsigned level = kTreeDepth - it.getDepth();
    const int n = 1 << level;
    check(std::abs(it.getSize() - n * tree.getResolution()) <= 1e-9 * it.getSize(),
          "occupied_voxels: leaf size disagrees with its depth");
    const VoxelIndex lo = voxel_of_key(it.getIndexKey());
    for (int di = 0; di < n; ++di) {
      for (int dk = 0; dk < n; ++dk) {
        for (int dj = 0; dj < n; ++dj) out.push_back(VoxelIndex{lo.i + di, lo.j + dj, lo.k + dk});
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace inpipe::obstacles
