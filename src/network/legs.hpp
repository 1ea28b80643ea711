#pragma once
// The centreline legs a segment makes, shared by the checks, the compiler and the crossing search
// of network.cpp and crossing.cpp (private to the network module).
#include <Eigen/Geometry>

#include "inpipe/network/network.hpp"

namespace inpipe::network::detail {

const char* kind_name(SegmentKind kind);
// (0, cos a, sin a): the direction at angle a from y_P toward z_P, in P coordinates.
Eigen::Vector3d across_P(double angle_rad);
// R_WP0 = Ry(heading) Rz(inclination) at origin_W (network_spec.hpp).
Eigen::Isometry3d start_frame(const NetworkSpec& spec);
CentrelineLeg make_line(const Eigen::Isometry3d& X_begin, double length_m, double r_begin, double r_end);
Eigen::Isometry3d arc_frame(const Eigen::Isometry3d& X_begin, double bend_radius_m, const Eigen::Vector3d& toward_P,
                            double phi);
CentrelineLeg make_arc(const Eigen::Isometry3d& X_begin, double bend_radius_m, double angle_rad, double turn_toward_rad,
                       double radius_m);
Eigen::Isometry3d branch_frame(const Eigen::Isometry3d& X_centre, double branch_angle_rad, double toward_rad);

// The geometry one segment produces from the frame and radius it starts with.
struct SegmentGeometry {
  CentrelineLeg leg;
  CentrelineLeg branch_leg;  // tees only
};
SegmentGeometry segment_geometry(const SegmentSpec& seg, const Eigen::Isometry3d& X_begin, double r_begin);

}  // namespace inpipe::network::detail
