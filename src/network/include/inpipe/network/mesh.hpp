#pragma once
// Triangle meshes of the pipe's inner wall, for the physics engine's static collision shapes.
//
// The wall of a straight pipe is an open tube (no end caps): rings of segments_around vertices,
// spaced evenly along s, each ring lying EXACTLY on the circle of the inner radius R. Between its
// vertices the polygon of N sides lies inside the true circle by the chord sag R(1 - cos(pi/N)):
// 0.21 mm for R = 0.1778 m (14 in), N = 64. A wheel on the mesh therefore sits up to that much
// closer to the axis than on the real wall.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "inpipe/network/straight_pipe.hpp"

namespace inpipe::network {

// An indexed mesh: each vertex stored once and shared by its triangles. World frame, metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_W;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices_W
};

// How far inside the circle of radius_m the midpoint of a side of the inscribed regular
// polygon with `segments` sides lies: radius_m * (1 - cos(pi / segments)), m.
double chord_sag_m(double radius_m, int segments);

// The inner wall of `pipe`, split along s into chunks of about chunk_length_m (> 0) each.
//  - Rings: ceil(L / ring_spacing_m) equal intervals (spacing adjusted down to divide L evenly),
//    first ring at s = 0, last ring exactly at s = L.
//  - Vertex at ring k, angle index j (0 <= j < N):
//      origin_W + s_k x_P + R (cos(2 pi j/N) y_P + sin(2 pi j/N) z_P).
//    In a chunk, vertex index = local_ring * N + j (ring-major).
//  - Chunks cover whole ring intervals; neighbouring chunks both hold their common ring, with
//    bitwise identical vertices, so there are no cracks.
//  - Triangles are wound so that (v1 - v0) x (v2 - v0) points into the pipe, toward the axis.
std::vector<TriangleMesh> mesh_straight_pipe(const CompiledStraightPipe& pipe, double chunk_length_m);

// The mesh with every vertex mapped by X_WD (e.g. an obstacle's local frame D into the world);
// triangles, and so the winding, unchanged.
TriangleMesh transformed(const TriangleMesh& mesh_D, const Eigen::Isometry3d& X_WD);

// Unit geometric normal (v1 - v0) x (v2 - v0), normalised, of triangle i.
Eigen::Vector3d triangle_normal(const TriangleMesh& mesh, int i);

}  // namespace inpipe::network
