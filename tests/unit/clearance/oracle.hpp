#pragma once
// Brute-force oracles for the clearance queries: exact answers on the same discretization FCL sees
// (voxels with their real, possibly pruned, sizes; mesh triangles as surfaces), by clipping
// polygons against the query prism. Shares no code with src/clearance.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "inpipe/clearance/clearance.hpp"
#include "inpipe/network/mesh.hpp"

namespace octomap {
class OcTree;
}

namespace inpipe::clearance::oracle {

using Polygon = std::vector<Eigen::Vector3d>;

// Everything the oracle checks against, in W: surface polygons (triangles; voxel faces) and
// solid voxels (a box in its frame), whose insides count too.
struct OracleScene {
  std::vector<Polygon> polygons_W;
  std::vector<Eigen::AlignedBox3d> poly_aabb_W;
  struct Voxel {
    Eigen::AlignedBox3d box_D;
    int frame;  // index into frames_WD
  };
  std::vector<Voxel> voxels;
  std::vector<Eigen::Isometry3d> frames_WD;

  void add_octree(const octomap::OcTree& tree, const Eigen::Isometry3d& X_WD);
  void add_mesh(const network::TriangleMesh& mesh_W);
};

// The prism: origin o, rotation R = [u v n], u in [u0, u1], |v| <= w, n in [n0, n1].
struct Prism {
  Eigen::Vector3d origin_W;
  Eigen::Matrix3d R_W;
  double u0, u1, w, n0, n1;
};

struct PrismAnswer {
  bool any = false;
  double min_u = 0.0;  // smallest u over (obstacles ∩ prism)
  double max_n = 0.0;  // largest n over (obstacles ∩ prism)
};

PrismAnswer query(const OracleScene& scene, const Prism& prism);

// The oracle's TrackClearance for a probe (same definitions as clearance.hpp, exact heights).
struct TrackAnswer {
  bool obstacle_ahead = false;
  int first_cell = -1;
  double distance_m = 0.0;
  double height_m = 0.0;
  double height_at_first_m = 0.0;
};
TrackAnswer track(const OracleScene& scene, const TrackProbe& probe);

// Same frame convention as the module: u = ahead, n = inward made perpendicular, v = n x u.
Eigen::Matrix3d frame_of(const Eigen::Vector3d& ahead_W, const Eigen::Vector3d& inward_W);

}  // namespace inpipe::clearance::oracle
