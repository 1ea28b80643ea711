#pragma once
// Test scenes: procedurally built deposits (OctoMap, frame D of obstacle_spec.hpp: x along the
// axis, y up, z lateral, pipe centreline on x) and closed obstacle meshes in W.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>

#include <octomap/OcTree.h>

#include "inpipe/network/mesh.hpp"

namespace octomap {
class OcTree;
}

namespace inpipe::clearance::testing {

// 14 in pipe (docs/background.md, related papers: the group tested in a 14 in pipe): inner diameter 0.3556 m.
constexpr double kR14_m = 0.1778;
constexpr double kPi = 3.14159265358979323846;

// Octree of resolution res_m holding every voxel centre (x, y, z) on OctoMap's grid with
// x in [x0, x1], inside the bore (y^2 + z^2 < R^2), for which occupied(x, y, z) is true.
// updateNode (non-lazy, so it also prunes) then updateInnerOccupancy().
std::shared_ptr<octomap::OcTree> build_deposit(
    double res_m, double R_m, double x0_m, double x1_m,
    const std::function<bool(double, double, double)>& occupied);

// The mound of obstacle_spec.hpp: h = H cos^2(pi (x - L/2)/L) cos^2(pi z / W), |z| < W/2, 0 <= x <= L.
std::shared_ptr<octomap::OcTree> mound(double res_m, double R_m, double H_m, double L_m, double W_m);
// A bed of depth H over [0, L] with linear ramps of ramp_m at both ends.
std::shared_ptr<octomap::OcTree> bed(double res_m, double R_m, double H_m, double L_m, double ramp_m);
// `count` random balls (radius 8..25 mm) from a fixed seed, centred within 40 mm of the wall
// anywhere around, over x in [0, L].
std::shared_ptr<octomap::OcTree> blobs(double res_m, double R_m, double L_m, int count,
                                       std::uint64_t seed);

// A closed annular ring (tube of inner radius R - h, outer radius R + embed) over [x0, x0 + len]
// along world x, axis through the world origin; `segments` around.
network::TriangleMesh ring_mesh(double R_m, double h_m, double embed_m, double x0_m, double len_m,
                                int segments);
// A closed axis-aligned box mesh [lo, hi] (12 triangles, outward).
network::TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
// A closed half-ball: dome of radius r around +axis_up from centre c (pole is a vertex), plus the
// base disc; `slices` around, `stacks` from base to pole.
network::TriangleMesh half_sphere_mesh(const Eigen::Vector3d& c, const Eigen::Vector3d& axis_up,
                                       double r_m, int slices, int stacks);
// Inner wall of a pipe along world x whose radius goes from R0 (x <= xa) linearly to R1 (x >= xb),
// over [0, L], `segments` around, rings every ds (plus the taper ends).
network::TriangleMesh reducer_wall(double R0_m, double R1_m, double xa_m, double xb_m, double L_m,
                                   int segments, double ds_m);

}  // namespace inpipe::clearance::testing
