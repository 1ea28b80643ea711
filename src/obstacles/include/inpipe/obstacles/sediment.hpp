#pragma once
// Sediment deposits: checking a recipe, its analytic shape, the OctoMap octree made from it (the
// clearance checks' obstacle), that octree's .bt file, and the height-field surface the wheels ride
// on in the physics engine (made from the octree, so physics and clearance see the same deposit).
//
// Frame D and the recipe's meaning are in obstacle_spec.hpp; the voxel grid in voxels.hpp.
// All lengths in metres.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "inpipe/network/mesh.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"
#include "inpipe/obstacles/voxels.hpp"

namespace inpipe::obstacles {

// Most leaf voxels a deposit may need (an upper estimate from its bounding cross-section); beyond
// that the resolution is too fine for its size. What a tree near the limit costs in memory and
// build time: docs/performance.md, "Sediment octrees".
constexpr double kMaxSedimentVoxels = 1e7;
constexpr double kMaxSedimentLength_m = 20.0;
// How far below the wall the surface mesh puts the vertices of columns without sediment: 5x the
// wall mesh's chord sag (0.21 mm at 14 in, 64 around; mesh.hpp), so the two always overlap.
constexpr double kSurfaceBelowWall_m = 1e-3;

// Throws InputError(file, key_prefix + "." + field, what is allowed and what was given) for the
// first bad field, e.g. "sediment.height_m". Rules (NaN fails all of them):
//  pipe_inner_diameter_m in [9, 22] in; resolution_m in [1, 50] mm; length_m in (0, 20] m;
//  height_m in (0, R) and >= 2 resolutions (thinner is less than one voxel centre deep);
//  mound: width_m in (0, D]; bed, dunes: ramp_m >= 0 and 2 ramp_m < length_m;
//  dunes: base_m >= 0, base_m + height_m < R, count in [1, length / (4 resolution)] (a dune is at
//  least 4 voxels long, or the octree cannot show it);
//  and at most kMaxSedimentVoxels voxels (key resolution_m).
void validate(const SedimentRecipe& recipe, const std::string& file, const std::string& key_prefix);

// h(x, z) of obstacle_spec.hpp, >= 0, 0 outside the deposit. Shapes:
//  mound: H cos^2(pi (x - L/2) / L) cos^2(pi z / W) for 0 <= x <= L, |z| < W/2.
//  bed:   H r(x), r(x) = min(1, x / ramp, (L - x) / ramp) (1 when ramp = 0), across the whole bore.
//  dunes: r(x) (base + max_i d_i(x)), transverse ridges d_i(x) = a_i cos^2(pi (x - c_i) / l_i) for
//         |x - c_i| < l_i / 2. From the seed (core/rng.hpp, stream derive_seed(seed, 0x5ED1)):
//         c_i = (i + 0.5) s + s (u - 0.5) / 2, s = L / count (evenly spread, jittered by a quarter
//         spacing either way); a_i = H (0.5 + 0.5 u) (every dune is at least half as tall as the
//         tallest allowed); l_i = s (0.8 + 0.4 u) (neighbours may touch or overlap a little; the
//         max keeps the height <= base + H). Deterministic: same recipe, same numbers.
// The recipe must be valid (std::logic_error otherwise).
double sediment_height_m(const SedimentRecipe& recipe, double x_D, double z_D);

// The recipe's membership: 0 <= x <= L, y^2 + z^2 <= R^2 and y <= -R + h(x, z).
bool sediment_occupied(const SedimentRecipe& recipe, const Eigen::Vector3d& p_D);

// The voxels whose centres (voxel_centre_m) the recipe occupies, sorted, no duplicates.
std::vector<VoxelIndex> sediment_voxels(const SedimentRecipe& recipe);

// An octree (leaf = the recipe's resolution, coordinates = frame D) holding exactly
// sediment_voxels(recipe) as occupied (log-odds at the clamping maximum); free space is left
// unknown. Inner occupancy updated, pruned. Build times: docs/performance.md, "Sediment octrees".
std::shared_ptr<octomap::OcTree> build_sediment_octree(const SedimentRecipe& recipe);

// Top (upper face) of the highest occupied voxel in the octree column holding (x_D, z_D), or
// -infinity when the column has none.
double sediment_top_from_octree(const octomap::OcTree& tree, double x_D, double z_D);

// The collision surface for the wheels, from the octree alone, frame D:
//  - one vertex per octree column (x, z) at the leaf resolution, at the column centre, for every
//    column with sediment and every column next to one (8-neighbourhood);
//  - height: the top of the column's highest occupied voxel, averaged over the sediment columns in
//    a 5 x 5 window around it (so one-voxel terraces become ramps the wheels roll over instead of
//    steps of one resolution); for columns without sediment, the
//    wall's depth at that z plus kSurfaceBelowWall_m (just outside the pipe wall, never inside the
//    bore), so the surface dives into the wall at the deposit's rim with no gap and no lip;
//  - two triangles per grid cell that has a corner with sediment, (v1 - v0) x (v2 - v0) pointing
//    up (+y_D); triangles with no corner on sediment are left out (they lie outside the bore).
// Bound: where the deposit is flat over the window the surface is exactly the octree's top. Over
// the deposit (the 4 surrounding column centres all hold sediment) it is within one resolution of
// the octree's top wherever the deposit's surface is less steep than 45 deg across the grid (true
// of every mound, bed ramp and dune that is longer than it is tall): the window's mean of a
// surface rising at most one voxel per column differs from its centre by less than one voxel. Within half a column of the rim, and at vertical faces (a bed with
// ramp 0), the surface ramps from the top down into the wall over one column spacing instead.
// Cost: about 2 triangles per column (a 30 mm x 0.4 m x 0.2 m mound at 5 mm: see the tests).
network::TriangleMesh sediment_surface_mesh(const octomap::OcTree& tree, double pipe_inner_radius_m);

// Writes `tree` as an OctoMap binary file (.bt: occupied / free bits, pruned as it stands).
// Throws InputError(path, "", ...) when the file cannot be written.
void write_sediment_octree(const octomap::OcTree& tree, const std::string& path);

// The number of leaf nodes of a tree (pruned leaves count once), for reports.
std::size_t octree_leaf_count(const octomap::OcTree& tree);

// Reads a .bt file written for `recipe` (which must be valid) and checks it, throwing
// InputError(file_for_errors, key_path, message naming `path`) when (file_for_errors is the
// recipe's file: a file that does not match it is to be written again with
// `inpipe sediment build FILE`, which the message says):
//  - the file does not exist or cannot be read;
//  - it is not a well-formed OctoMap binary OcTree (header, node structure, byte count and node
//    count are all checked here before OctoMap parses a byte, so truncated, text or random files
//    are refused without crashing);
//  - its resolution differs from the recipe's (relative 1e-5: OctoMap writes 6 significant
//    digits); both values are given;
//  - it is empty while the recipe is not, or its occupied voxels differ from sediment_voxels(recipe)
//    (counts given).
// The tree returned carries the recipe's exact resolution.
std::shared_ptr<const octomap::OcTree> load_sediment_octree(const std::string& path, const SedimentRecipe& recipe,
                                                            const std::string& file_for_errors,
                                                            const std::string& key_path);

}  // namespace inpipe::obstacles
