#pragma once
// The voxel grid shared by sediment octrees, their files, their surface mesh and the tests that
// check them against the recipes.
//
// Grid alignment (OctoMap 1.9, tree depth 16): OctoMap maps a coordinate c to the key
// floor(c / res) + 2^15 and a key back to the centre (key - 2^15 + 0.5) * res. So the octree's leaf
// cells already have their faces on multiples of res and their centres at (i + 0.5) res: with the
// octree's coordinates taken to BE frame D coordinates, the offset between the two is zero, and
// voxel (i, j, k) of D is the cube [i res, (i+1) res) x [j res, (j+1) res) x [k res, (k+1) res)
// with key (i + 2^15, j + 2^15, k + 2^15). The deposit starts at x_D = 0, so column i = 0 starts
// exactly at the deposit's start. (The pipe floor y_D = -R is in general not on a voxel face; it
// does not need to be: membership is decided at voxel centres.)
// Keys are 16-bit, so indices must lie in [-2^15, 2^15): +-32.7 m at 1 mm, far more than the
// 20 m deposits and 0.28 m radii allowed.
//
// Everywhere in this module a voxel's centre is computed as voxel_centre_m(index, res), never
// through OctoMap's float point3d, so that the recipe, the octree and the tests agree bit for bit
// on which centres are inside.
#include <cstdint>
#include <vector>

// OctoMap stays inside this module: its types are only named here (octomap::OcTree is what
// FCL's octree geometry takes, clearance/clearance.hpp); a user that builds or walks a tree
// includes <octomap/OcTree.h> itself.
namespace octomap {
class OcTree;
class OcTreeKey;
}  // namespace octomap

namespace inpipe::obstacles {

// A leaf-resolution voxel of frame D's grid (see above).
struct VoxelIndex {
  int i = 0;  // along x_D
  int j = 0;  // along y_D
  int k = 0;  // along z_D
  friend bool operator==(const VoxelIndex& a, const VoxelIndex& b) { return a.i == b.i && a.j == b.j && a.k == b.k; }
  friend bool operator!=(const VoxelIndex& a, const VoxelIndex& b) { return !(a == b); }
  // Lexicographic (i, k, j): a column's voxels are adjacent when sorted, lowest first.
  friend bool operator<(const VoxelIndex& a, const VoxelIndex& b) {
    if (a.i != b.i) return a.i < b.i;
    if (a.k != b.k) return a.k < b.k;
    return a.j < b.j;
  }
};

// 2^15: OctoMap's key of the cell whose lower face is at coordinate 0 (tree_max_val, depth 16).
constexpr int kOctreeKeyOffset = 32768;

// Centre of voxel `index` along one axis: (index + 0.5) * resolution_m, m.
double voxel_centre_m(int index, double resolution_m);
// The voxel index whose cell [i res, (i+1) res) holds coordinate_m.
int voxel_index_of(double coordinate_m, double resolution_m);

octomap::OcTreeKey octree_key(const VoxelIndex& v);  // v must be in the key range (std::logic_error)
VoxelIndex voxel_of_key(const octomap::OcTreeKey& key);

// Number of leaf-resolution voxels covered by the occupied leaves of `tree` (a pruned leaf at depth
// d covers 8^(16 - d) of them). Free and unknown space count for nothing.
std::uint64_t count_occupied_voxels(const octomap::OcTree& tree);

// Every leaf-resolution voxel covered by an occupied leaf of `tree` (pruned leaves expanded, via
// the iterator's size), sorted by operator<, no duplicates. The caller bounds the size first with
// count_occupied_voxels when the tree is untrusted.
std::vector<VoxelIndex> occupied_voxels(const octomap::OcTree& tree);

}  // namespace inpipe::obstacles
