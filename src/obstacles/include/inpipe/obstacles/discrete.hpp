#pragma once
// Discrete obstacles on the pipe wall (obstacle_spec.hpp): checking a spec against the pipe it is
// placed in, its analytic height above the wall, and its triangle mesh for the physics engine.
// Frame D and the angle convention are in obstacle_spec.hpp: the wall point at angle a is
// R (-cos a y_D + sin a z_D), a = 0 on the floor. Lengths in metres, angles in radians.
#include <string>
#include <vector>

#include "inpipe/network/mesh.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"

namespace inpipe::obstacles {

// How far outside the wall (radially) the mesh puts the vertices where an obstacle meets it, so
// that obstacle and wall always overlap: 5x the wall mesh's chord sag (0.21 mm at 14 in, 64
// around; network/mesh.hpp).
constexpr double kEmbed_m = 1e-3;
constexpr double kMaxObstacleLength_m = 20.0;  // as sediment deposits: one straight segment
constexpr int kMaxNodules = 500;               // per spec; each is 88 triangles (see obstacle_mesh)
// Tessellation (see obstacle_mesh): weld-bead profile points, nodule dome rings and points around.
constexpr int kBeadProfilePoints = 9;
constexpr int kNoduleRings = 6;
constexpr int kNoduleAround = 8;

// Throws InputError(file, key_prefix + "." + field, what is allowed and what was given) for the
// first bad field, e.g. "obstacles[1].height_m". Rules (NaN fails all of them):
//  height_m in (0, R) (full rings close the bore at R; nothing taller fits in a pipe);
//  length_m in (0, 20] m; angle_rad finite;
//  step, nodules: span_rad in (0, 2 pi];
//  debris_block: width_m in (0, 2 sqrt(R^2 - (R - h)^2)], the chord of the pipe at the block's top
//    (wider, its top edges would be outside the pipe);
//  nodules: count in [1, 500]; length_m >= 2 height_m (every dome lies within [0, length_m]).
// pipe_inner_radius_m is the pipe's (already validated; std::logic_error when not > 0).
void validate(const ObstacleSpec& spec, double pipe_inner_radius_m, const std::string& file,
              const std::string& key_prefix);

// Where the nodules sit: dome centres on the wall, x in [r, L - r] (r = height_m), angle within
// span_rad centred on angle_rad (uniform, from the seed through core/rng.hpp, stream
// derive_seed(seed, 0x70DE); deterministic). Empty for other kinds.
struct NodulePlacement {
  double x_m = 0.0;
  double angle_rad = 0.0;
};
std::vector<NodulePlacement> nodule_placements(const ObstacleSpec& spec);

// Height of the obstacle above the wall point (x_D, angle): R - rho_min, where rho_min is the
// distance from the axis of the innermost point of the obstacle's solid on the radial line
// through that wall point; 0 when none of the solid on that line is inside the bore.
//  step: h over 0 <= x <= L within the span; weld_bead: h sqrt(1 - (2x/L - 1)^2) over [0, L];
//  debris_block: the box top's height along the radial line, where that line meets the top face
//    (the box: top plane at h above the wall point at angle_rad, perpendicular to the radius there,
//    width_m across, base embedded kEmbed_m below that wall point);
//  nodules: balls of radius h centred on the wall at nodule_placements (the innermost over all).
// Boundaries are closed, with 1e-9 (m, rad) of slack so that points built on them count.
// spec must be valid for R (std::logic_error otherwise).
double obstacle_height_m(const ObstacleSpec& spec, double R, double x_D, double angle_rad);

// The obstacle's surface in frame D, wound so that (v1 - v0) x (v2 - v0) points out of the obstacle
// into the free bore; where it meets the wall its vertices are kEmbed_m outside it.
//  step: inner surface at R - h over [0, L] (segments_around around a full ring, proportionally
//    fewer over a partial span, at least 1), two end annuli from R - h to R + kEmbed_m and, for a
//    partial span, two radial side faces.
//  weld_bead: surface of revolution of the half-ellipse, kBeadProfilePoints points equally spaced
//    in the ellipse's parameter, the two end points moved to R + kEmbed_m.
//  debris_block: the closed box (12 triangles).
//  nodules: per nodule, a dome (a ball cap a little more than a hemisphere, down to kEmbed_m below
//    the wall's tangent plane): a pole and kNoduleRings rings of kNoduleAround points, 88
//    triangles, nodule after nodule in nodule_placements order. Overlapping domes are left to
//    overlap.
// Every vertex inside the bore lies on the analytic surface (obstacle_height_m exactly, up to
// rounding) unless another nodule covers it; between vertices the faces deviate from the analytic
// surface by at most obstacle_mesh_sag_m. segments_around in [16, 1024] (std::logic_error).
network::TriangleMesh obstacle_mesh(const ObstacleSpec& spec, double R, int segments_around);

// The bound above, m: the largest distance, normal to the analytic surface, between a face and
// that surface (on either side: ring chords lie nearer the axis than the ring, profile and dome
// chords inside the obstacle):
//  step: (R - h)(1 - cos(da / 2)), da the angle between neighbouring vertices (faces nearer the
//    axis than the true ring, as the wall mesh);
//  weld_bead: R (1 - cos(pi / N)) around plus max(L/2, h)(1 - cos(pi / (2 (P - 1)))) along the
//    profile (P profile points), plus kEmbed_m within the first and last profile segments;
//  debris_block: 0 (flat faces);
//  nodules: h (1 - cos(pi / kNoduleAround) cos(dt / 2)), dt the polar angle between rings.
double obstacle_mesh_sag_m(const ObstacleSpec& spec, double R, int segments_around);

}  // namespace inpipe::obstacles
