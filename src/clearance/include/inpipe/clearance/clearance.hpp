#pragma once
// Clearance queries: what stands on the wall ahead of a wheel, and how tall it is.
//
// This is the only module that includes FCL (0.7, built with OctoMap). FCL types stay out of this
// header: callers see Eigen and OctoMap only.
//
// Geometry of a query (all world frame W, metres):
//  - The wheel rolls on the TRACK LINE  contact_W + t * ahead_W, t >= 0, assumed straight over the
//    horizon (the controller only queries on straight pipe).
//  - Heights are measured along inward_W from that line (inward_W is made exactly perpendicular to
//    ahead_W first). "Lateral" is inward_W x ahead_W.
//  - The COLUMN is the box  t in [0, horizon] x lateral in [-half_width, +half_width] x
//    height in [height_tolerance, max_height]. Anything below height_tolerance is not an obstacle
//    (wall chord sag, lateral wall curvature under a wheel of finite width, surface roughness);
//    anything above max_height is outside the bore and clipped.
//  - Stations split [0, horizon] into cells [t_k, t_k+1), t_k = k * station_m (the last cell ends at
//    the horizon and may be shorter).
//
// Method: FCL boolean collide() of boxes against each object (octree deposits, obstacle meshes and,
// optionally, wall chunks). One column box per object answers "nothing ahead"; only on a hit,
// bisection over stations (first cell) and over height (tallest point) refines the answer. Boxes
// always span from a height h UP TO max_height, never from the wall up to h: a mesh is a surface,
// and a box lying entirely inside a closed obstacle mesh is NOT in collision with it (pitfall 4
// below), whereas a box reaching above the obstacle's top always crosses its surface.
//
// FCL / OctoMap pitfalls handled here (each pinned by a test in tests/unit/clearance):
//  1. Signed distance against an octree asserts (or reads out of bounds with NDEBUG), Box-OcTree
//     distance has open correctness bugs, overlapping shapes get distance -1 and zero nearest
//     points, and the distance result is ordered (octree, shape) whatever the argument order. We use
//     no distance query at all: only boolean collide().
//  2. FCL skips an octree inner node whose log-odds is <= 0 ("free"), so a tree built with lazy
//     updates and no updateInnerOccupancy() is invisible to collide(). The scene checks every inner
//     node of every deposit at construction and throws std::invalid_argument if one is stale.
//  3. collide(shape, mesh) is dispatched as collide(mesh, shape): contacts report o1 = the mesh.
//     We never read contacts, only whether there is one.
//  4. A mesh is a surface: a box inside a closed mesh, or inside the pipe wall tube, does not
//     collide with it (see "Method").
//  5. BVHModel<AABB> (and the other non-oriented BVs) collide against shapes by COPYING and
//     transforming the whole model on every call; OBBRSS/OBB/RSS/kIOS use the model in place
//     (const). We use OBBRSS: cheaper, and the shared const model is only read.
//  6. fcl::Boxd takes FULL side lengths.
//  7. FCL's pkg-config adds -std=c++11; the CMake target strips it so C++17 wins.
//
// Thread safety: a ClearanceScene is immutable after construction; look_ahead() and
// height_above_wall_m() only read it and keep all scratch state on the stack. fcl::collide() on
// const geometry builds its solver and traversal node locally; its dispatch table is a
// function-local static (thread-safe initialisation, read-only afterwards); the OBBRSS and OcTree
// traversals only read the models; OctoMap node access used by FCL is const. A test runs queries
// from several threads on one scene and checks the results match the serial ones.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "inpipe/network/mesh.hpp"

namespace octomap {
class OcTree;
}

namespace inpipe::clearance {

// A sediment deposit: an occupancy octree in its local frame D and the pose of D in W.
// Occupied = OctoMap's isNodeOccupied() (log-odds >= the tree's occupancy threshold), which is what
// FCL uses.
struct Deposit {
  std::shared_ptr<const octomap::OcTree> tree_D;
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
};

struct ClearanceSceneInputs {
  std::vector<Deposit> deposits;
  std::vector<network::TriangleMesh> obstacle_meshes_W;  // closed or wall-embedded surfaces
  // Optional. When given, the wall counts as an obstacle wherever it rises into the column, i.e.
  // where the bore narrows ahead (reducer, offset joint). Only valid when height_tolerance_m of the
  // queries exceeds the wall's own rise under the wheel: chord sag R(1 - cos(pi/N)) plus the lateral
  // curvature w^2 / (2R) of a track of half-width w (about 0.84 mm for R = 0.1778 m, N = 64,
  // w = 15 mm). Otherwise leave it empty (the default): every query then costs one wall call less.
  std::vector<network::TriangleMesh> wall_chunks_W;
};

class ClearanceScene {
 public:
  // Builds the FCL geometry. Throws std::invalid_argument for a null tree, a tree whose inner
  // occupancy is stale (pitfall 2), or a mesh with an out-of-range index or no triangles.
  explicit ClearanceScene(const ClearanceSceneInputs& inputs);
  ~ClearanceScene();
  ClearanceScene(ClearanceScene&&) noexcept;
  ClearanceScene& operator=(ClearanceScene&&) noexcept;
  ClearanceScene(const ClearanceScene&) = delete;
  ClearanceScene& operator=(const ClearanceScene&) = delete;

  // Deposits with at least one occupied leaf + obstacle meshes + wall chunks.
  int object_count() const;

  struct Impl;  // FCL geometry; defined in clearance.cpp only

 private:
  friend const Impl& scene_impl(const ClearanceScene& scene);
  std::unique_ptr<Impl> impl_;
};

struct TrackProbe {
  Eigen::Vector3d contact_W = Eigen::Vector3d::Zero();  // the wheel's wall contact point now
  Eigen::Vector3d ahead_W = Eigen::Vector3d::UnitX();   // unit, along the pipe axis, travel direction
  Eigen::Vector3d inward_W = Eigen::Vector3d::UnitY();  // unit, from the wall toward the axis
  double horizon_m = 0.5;            // how far ahead, > 0
  double station_m = 0.005;          // along-track cell length, > 0
  double track_half_width_m = 0.015;  // half the wheel's width across the track, > 0
  double max_height_m = 0.1778;      // ignore anything taller (the pipe radius), > tolerance
  double height_tolerance_m = 0.002;  // lower is not an obstacle, >= 0
  double height_step_m = 0.001;      // resolution of the reported heights, > 0
  // Whether to find height_at_first_m (two to eight FCL calls more); false leaves it 0.
  bool want_height_at_first = true;
};

struct TrackClearance {
  bool obstacle_ahead = false;  // something rises above height_tolerance_m inside the column
  // Start t_k of the first station cell [t_k, t_k+1) holding something above the tolerance: the
  // obstacle's front lies in [distance_m, distance_m + station_m]. Equal to horizon_m when clear.
  double distance_m = 0.0;
  // Tallest point inside the column over the whole horizon, along inward_W from the track line.
  // An upper bound: true height in [height_m - height_step_m, height_m]; capped at max_height_m.
  // 0 when clear.
  double height_m = 0.0;
  double height_at_first_m = 0.0;  // same, over the first cell only; 0 when clear or not asked for
  int objects_tested = 0;  // objects whose bounding box meets the column's (the rest are culled)
  int fcl_calls = 0;       // fcl::collide() calls this query made
};

// Throws std::invalid_argument for a probe breaking the ranges above, non-unit directions
// (|n| off 1 by more than 1e-6), or inward_W within 1e-6 of parallel to ahead_W.
TrackClearance look_ahead(const ClearanceScene& scene, const TrackProbe& probe);
// The same query for a wheel that made `previous` (with the same probe settings) and has rolled
// travelled_m along the track since: each search starts at the previous answer moved by the
// travel and widens from there, so following an obstacle costs a few FCL calls instead of a full
// bisection. Same contract as above: obstacle_ahead and distance_m are the unhinted query's exactly
// (the first cell is unique); the heights may be another bracket of the same width. A clear
// `previous` gives the unhinted query.
TrackClearance look_ahead(const ClearanceScene& scene, const TrackProbe& probe, const TrackClearance& previous,
                          double travelled_m);

// The height of obstacles over one wall spot: the tallest point, along inward_W, within the square
// footprint of half-side footprint_half_m centred on wall_point_W, perpendicular to inward_W, with
// sides along along_W (made perpendicular to inward_W) and inward_W x along_W. Heights below tol_m
// are ignored (returns 0); otherwise an upper bound within tol_m of the true height, capped at
// max_height_m.
double height_above_wall_m(const ClearanceScene& scene, const Eigen::Vector3d& wall_point_W,
                           const Eigen::Vector3d& inward_W, const Eigen::Vector3d& along_W,
                           double footprint_half_m, double max_height_m, double tol_m);
// Same, with along_W = inward_W.unitOrthogonal() (a deterministic choice).
double height_above_wall_m(const ClearanceScene& scene, const Eigen::Vector3d& wall_point_W,
                           const Eigen::Vector3d& inward_W, double footprint_half_m,
                           double max_height_m, double tol_m);

}  // namespace inpipe::clearance
