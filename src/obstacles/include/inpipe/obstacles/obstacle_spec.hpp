#pragma once
// Obstacles as data: sediment recipes (turned into OctoMap octrees by sediment.hpp) and discrete
// obstacles attached to the wall (meshed by discrete.hpp). SI units.
//
// Local frame D of an obstacle or deposit: origin on the pipe centreline where it starts, x_D along
// the pipe axis (the route's travel direction), y_D = y_P ("up"), z_D = z_P. The sim places D at the
// route's frame at the placement arc length; a placement must lie on one straight segment.
// Angle around the wall, 0 = the floor (-y_D), increasing toward +z_D: wall point at angle a is
// R (-cos a y_D + sin a z_D).
#include <cstdint>
#include <string>

namespace inpipe::obstacles {

enum class SedimentKind { mound, bed, dunes };

// A sediment deposit on the pipe floor. Sediment settles under gravity, so its surface is given as
// a height h(x, z) above the pipe's lowest line (y_D = -R): occupied iff inside the bore and
// y_D <= -R + h(x_D, z_D), for 0 <= x_D <= length_m.
struct SedimentRecipe {
  SedimentKind kind = SedimentKind::mound;
  double pipe_inner_diameter_m = 0.0;  // the pipe it is made for (the deposit meets its wall)
  double resolution_m = 0.005;         // octree leaf size, [1, 50] mm
  double length_m = 0.0;               // axial extent, > 0
  // mound: peak height at x = length/2, z = 0; h = H cos^2(pi (x - L/2)/L) cos^2(pi z / W), |z| < W/2.
  // bed: depth H over the length, with linear ramps of ramp_m at both ends.
  // dunes: a bed of base depth base_m plus `count` dunes of height up to H above it, from seed.
  double height_m = 0.0;               // (0, inner radius)
  double width_m = 0.0;                // mound: lateral extent W across z
  double ramp_m = 0.0;                 // bed, dunes: ramp length at each end
  double base_m = 0.0;                 // dunes
  int count = 0;                       // dunes
  std::uint64_t seed = 0;              // dunes
};

enum class ObstacleKind { step, weld_bead, debris_block, nodules };

// A discrete obstacle on the wall, height measured radially inward from the wall.
//  step: a joint offset: the bore is smaller by height_m over [0, length_m] within the angular span
//        span_rad centred on angle_rad (2 pi: a full ring); sharp faces at both ends.
//  weld_bead: a full ring of height_m and axial width length_m, rounded (half-ellipse) profile.
//  debris_block: a box on the wall at angle_rad, length_m x width_m, height_m tall.
//  nodules: `count` tubercles (half-spheres of radius height_m) placed from seed over
//        [0, length_m] within span_rad around angle_rad.
struct ObstacleSpec {
  ObstacleKind kind = ObstacleKind::weld_bead;
  double height_m = 0.0;               // (0, inner radius)
  double length_m = 0.0;               // axial extent, > 0
  double width_m = 0.0;                // debris_block
  double angle_rad = 0.0;              // centre around the wall (0 = floor)
  double span_rad = 2.0 * 3.14159265358979323846;  // step, nodules
  int count = 0;                       // nodules
  std::uint64_t seed = 0;              // nodules
};

std::string to_string(SedimentKind k);
std::string to_string(ObstacleKind k);

}  // namespace inpipe::obstacles
