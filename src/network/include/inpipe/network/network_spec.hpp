#pragma once
// A pipe network as data: a chain of segments from a start pose, branching into a tree at tees.
// This is the input side only (what a pipes/*.yaml file says, in SI units); network.hpp compiles it.
//
// Frames (metres, radians), extending straight_pipe.hpp's convention:
//  - World W: y up, gravity (0, -9.81, 0).
//  - The start frame P0 at origin_W: x_P = travel direction, y_P = "up" in the vertical plane that
//    contains the axis, z_P = x_P cross y_P (to the right when looking along x_P with y_P up).
//    R_WP0 = Ry(heading) * Rz(inclination): heading turns about world y (0 = +x), inclination tilts
//    the axis up toward +y. With heading 0 this is exactly CompiledStraightPipe's frame.
//  - Along the centreline the frame is carried rigidly: a bend rotates the whole frame about the axis
//    x_P cross d, where d = cos(turn) y_P + sin(turn) z_P is the direction the bend turns toward
//    (turn = 0: up, pi/2: right, pi: down, -pi/2: left). Straights and reducers keep the frame.
//  - A tee's branch leaves the run's axis at the tee's centre (run_length / 2 from its start) toward
//    d_b = cos(branch_toward) y_P + sin(branch_toward) z_P, at branch_angle from the run's axis; the
//    branch frame is the run frame rotated about x_P cross d_b by branch_angle.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace inpipe::network {

enum class SegmentKind { straight, bend, reducer, tee };

struct SegmentSpec {
  SegmentKind kind = SegmentKind::straight;
  std::string id;                     // unique in the network; "" lets the compiler name it
                                      // "<kind><index>"; routes name tees by id

  // straight: length along the axis. reducer: axial length of the cone. tee: run length (the
  // branch axis meets the run's axis at its midpoint).
  double length_m = 0.0;

  // bend: angle turned, (0, 180] deg; centreline radius, > the inner radius (1D, 1.5D, 3D ...);
  // the direction it turns toward (see above).
  double bend_angle_rad = 0.0;
  double bend_radius_m = 0.0;
  double turn_toward_rad = 0.0;

  // reducer: inner diameter at its end (concentric cone), 9..22 in.
  double to_inner_diameter_m = 0.0;

  // tee: the branch opening and the chain that continues in it. The run continues with the
  // segments that follow the tee in its own chain.
  double branch_angle_rad = M_PI / 2.0;      // [45, 90] deg between run and branch axes
  double branch_toward_rad = 0.0;            // direction the branch leaves toward (as turn_toward)
  double branch_inner_diameter_m = 0.0;      // <= 0.97 x the run's inner diameter
  double branch_length_m = 0.0;              // from the run's axis to the branch's end ring
  std::vector<SegmentSpec> branch;           // may be empty (a capped-off branch is still open)

  // Optional consistency checks, as a utility map states them: when given, the value must equal
  // what the chain arrives with at this segment's start, or the segments "do not join".
  std::optional<double> expect_inner_diameter_m;
  std::optional<double> expect_inclination_rad;   // elevation of the axis above horizontal
};

struct NetworkSpec {
  std::string name;
  double inner_diameter_m = 0.0;             // at the start, 9..22 in
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  double heading_rad = 0.0;
  double inclination_rad = 0.0;              // [-90, 90] deg
  std::vector<SegmentSpec> segments;
};

enum class TeeChoice { run, branch };

// Which way the route goes at each tee it meets: tee id -> choice. A tee on the route without a
// choice is an input error; a choice naming no tee on the route is an input error too.
struct RouteSpec {
  std::map<std::string, TeeChoice> choices;
};

// How the wall is meshed (a simulation choice, not part of the network's geometry).
struct MeshOptions {
  int segments_around = 64;                  // [16, 1024] vertices per ring
  double ring_spacing_m = 0.25;              // straights (exact along the axis); (0, 2 D]
  double bend_ring_spacing_m = 0.05;         // bends and reducers, along the centreline; (0, D/2]
  double chunk_length_m = 1.0;               // along the centreline; cost per tick independent of length
};

}  // namespace inpipe::network
