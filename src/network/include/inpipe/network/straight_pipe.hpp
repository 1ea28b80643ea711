#pragma once
// A straight, possibly inclined, pipe of the water main: its input spec, the checks on that
// input, and the compiled geometry that answers "where is the pipe at arc length s".
//
// Frames and units (metres, radians):
//  - World W: y up, gravity (0, -9.81, 0).
//  - The pipe starts at origin_W. Its axis is world x rotated about world z by the inclination:
//    axis_W = (cos(incl), sin(incl), 0). 0 = horizontal, +90 deg = vertical riser climbing +y.
//  - Pipe frame P at arc length s (0 <= s <= L): origin on the centreline at origin_W + s*axis_W;
//      x_P = axis_W (the travel direction),
//      y_P = "up" in the vertical plane containing the axis = (-sin(incl), cos(incl), 0)
//            (world y for a horizontal pipe, world -x for a vertical riser),
//      z_P = x_P cross y_P = world z.
//    The rotation of X_WP does not depend on s.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace inpipe::network {

// Inner-diameter range the robot is designed for: 9 to 22 inches.
constexpr double kInch_m = 0.0254;
constexpr double kMinInnerDiameter_m = 9.0 * kInch_m;   // 0.2286 m
constexpr double kMaxInnerDiameter_m = 22.0 * kInch_m;  // 0.5588 m
constexpr double kMaxLength_m = 1000.0;

struct StraightPipeSpec {
  double inner_diameter_m = 0.0;  // [0.2286, 0.5588] m = [9, 22] in
  double length_m = 0.0;          // (0, 1000] m
  double inclination_rad = 0.0;   // [0, pi/2]; angle of the axis above the horizontal
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();  // centreline point at s = 0, world frame, m
  int segments_around = 64;       // [16, 1024] mesh vertices per ring
  double ring_spacing_m = 0.05;   // (0, radius] requested mesh ring spacing along s, m
};

// Throws InputError(file, key_prefix + "." + field, what is allowed) for the first bad field,
// e.g. "pipe.inner_diameter_m". With an empty key_prefix the key path is the field name alone.
void validate(const StraightPipeSpec& spec, const std::string& file, const std::string& key_prefix);

// The geometry of one straight pipe; immutable after construction.
class CompiledStraightPipe {
 public:
  // spec must have passed validate(); an invalid spec is our bug (std::logic_error).
  explicit CompiledStraightPipe(const StraightPipeSpec& spec);

  const StraightPipeSpec& spec() const { return spec_; }
  double length_m() const { return spec_.length_m; }
  // Inner radius at arc length s in [0, L], m (constant for a straight pipe).
  double radius_at(double s) const;
  // Pose of the pipe frame at arc length s in [0, L]: maps P coordinates to W coordinates.
  Eigen::Isometry3d frame_at(double s) const;
  // Unit axis direction (x_P) in W.
  const Eigen::Vector3d& axis_W() const { return axis_W_; }
  // Arc length of the centreline point nearest to point_W, clamped to [0, L], m.
  double nearest_s(const Eigen::Vector3d& point_W) const;
  // (s, y_P, z_P) of point_W: s along the axis from the start (not clamped; < 0 before the start,
  // > L past the end), y_P and z_P across the axis, in the pipe frame's directions. m.
  Eigen::Vector3d to_pipe_frame(const Eigen::Vector3d& point_W) const;

 private:
  StraightPipeSpec spec_;
  Eigen::Matrix3d R_WP_;
  Eigen::Vector3d axis_W_;
};

}  // namespace inpipe::network
