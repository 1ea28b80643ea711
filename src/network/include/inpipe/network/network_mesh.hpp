#pragma once
// Triangle meshes of a whole network's inner wall (every chain, not just one route), for the
// physics engine's static collision shapes. Conventions as mesh.hpp: world frame, indexed, every
// ring exactly on the wall circle, triangles wound so that (v1 - v0) x (v2 - v0) points into the
// pipe.
//
// How the wall is built:
//  - Rings of MeshOptions::segments_around (N) vertices: ring vertex j of a ring with frame X and
//    inner radius r is X.translation() + r (cos(2 pi j/N) y_P + sin(2 pi j/N) z_P). The frame is
//    carried rigidly along the centreline, so index j starts from the same y_P on both sides of a
//    join; both sides take the join's stored frame and radius (network.hpp), so the shared ring is
//    bitwise the same and the wall has no cracks.
//  - Straights: ring_spacing_m (adjusted down to divide the length evenly). Bends and reducers:
//    bend_ring_spacing_m along the centreline, likewise.
//  - Tees: the run is a straight tube except over a window [s_a, s_b] around the opening (the
//    opening's extent along the run plus a quarter branch radius each side), whose rings are
//    bend_ring_spacing_m apart or closer (down to about the columns' arc spacing, for square
//    cells, but not below an eighth of the branch radius). In the window the ring/column grid is
//    kept: the columns the opening does not reach are plain quads; each column strip the opening
//    cuts is meshed as its polygon(s) outside the opening (below it, above it, or one polygon around
//    a tip of the opening), triangulated over internal diagonals for the best worst triangle (its
//    normal facing the run's axis first, its smallest angle second; areas checked, so a failure is a
//    std::logic_error, never a folded mesh). No run triangle spans more than one column, so the whole
//    run wall lies within the grid's chord sag R (1 - cos(pi / N)) of its cylinder (an earlier
//    rectangle-plus-annulus triangulation left a ridge inside the bore that the wheels struck;
//    docs/physics-findings.md section 8). The intersection curve's vertices are
//    the points where the branch's generators at angles 2 pi j / N (from the branch frame's y_P
//    toward z_P) meet the run cylinder (the positive root of a quadratic) and the points where the
//    run's column lines cross the opening's boundary (a quadratic along each line), less generator
//    points within 0.15 columns of a crossing or on a barely concave stretch of the curve (slivers).
//    The branch stub starts ON that curve: one row of quads along the branch's generators through
//    the curve's vertices, then a band zipped to the branch's N generators, then plain rings to the
//    branch's end ring, the branch chain's start.
//  - Chunks: each chain's wall is split along its centreline into pieces of about chunk_length_m
//    at ring boundaries; a tee's window (its run wall and the branch stub) is one chunk of its
//    own. Neighbouring chunks both hold their common ring, bitwise identical.
//  - Open ends: the network's first ring and the last ring of each chain (the run's end or, for a
//    branch chain, its last ring: the stub's end ring when the chain is empty).
#include <string>
#include <vector>

#include "inpipe/network/mesh.hpp"
#include "inpipe/network/network.hpp"

namespace inpipe::network {

// Throws InputError(file, key_prefix + ".<field>", ...) for the first bad field. Limits use the
// network's smallest inner diameter D: segments_around in [16, 1024] (fewer makes the chord sag
// a noticeable step for the wheels, more only costs), ring_spacing_m in (0, 2 D] (a straight tube is
// exact along its axis; the limit keeps triangles' aspect ratio sane), bend_ring_spacing_m in
// (0, D/2] (bends and cones need rings to follow their curvature), chunk_length_m in (0, 1000] m.
void validate(const MeshOptions& options, const CompiledNetwork& network, const std::string& file,
              const std::string& key_prefix);

// The whole network's wall as chunks, in this order: chain by chain (chains() order), each along
// its centreline, a tee's chunk between the chunks before and after it. options must have passed
// validate(); otherwise std::logic_error.
std::vector<TriangleMesh> mesh_network(const CompiledNetwork& network, const MeshOptions& options);

}  // namespace inpipe::network
