#pragma once
// The scene a scenario puts the robot in, as meshes and boxes other simulators can load:
//   - the pipe network's wall as the simulation meshes it (pipe.segments_around, ring spacings,
//     chunks), the discrete obstacles and the sediment surfaces where sim::build_assets put them,
//     all in the world frame W (y up), each written as a binary STL file;
//   - for MuJoCo, which collides a mesh as its convex hull (a pipe's hull is a solid rod), the
//     straight legs' wall as thin boxes whose inner faces are the mesh's facets.
// Units: m.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "inpipe/network/mesh.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::exporter {

struct SceneMesh {
  std::string name;  // file stem: wall_000, obstacle_0_weld_bead, sediment_0_mound
  std::string kind;  // wall | obstacle | sediment
  network::TriangleMesh mesh_W;
};
std::vector<SceneMesh> scene_meshes(const sim::Assets& assets);

// Binary STL (float32, little-endian; facet normals from the winding). The 80-byte header holds
// `header` (cut to 79 characters; never starting with "solid", which readers take for ASCII).
// Throws InputError naming the file when it cannot be written.
void write_binary_stl(const network::TriangleMesh& mesh, const std::filesystem::path& file, const std::string& header);
// Reads a binary STL back: three vertices per triangle, not shared (for tests and tools).
// Throws InputError naming the file when it is not a binary STL of the size its count says.
network::TriangleMesh read_binary_stl(const std::filesystem::path& file);

// A box: its pose in W (box axes: x along the pipe, y along the facet, z radial outward) and half
// extents.
struct WallBox {
  Eigen::Isometry3d X_W = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  std::string segment;  // the network segment's id
};
// One box per wall facet around each straight segment of the network (tees, bends and reducers
// get none), as long as the segment: its inner face is the facet's plane (at R cos(pi/N) from the
// axis, between vertices 2 pi j/N and 2 pi (j+1)/N from y_P toward z_P, as network/mesh.hpp lays
// them), thickness_m thick, a little wider than the facet (1 %) so that neighbours overlap behind
// the inner faces.
std::vector<WallBox> straight_wall_boxes(const sim::Assets& assets, double thickness_m);

}  // namespace inpipe::exporter
