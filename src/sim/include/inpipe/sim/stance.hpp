#pragma once
// Where the robot rests in a straight pipe before tick 0, from geometry alone.
//
// The printed spring geometry (eq. 3-4) makes the wall-press force GROW as an arm rises
// (robot::press_force_slope_N_per_m > 0 over the whole range), so the centred pose is an unstable
// equilibrium: a three-arm body with such arms has negative centring stiffness (docs/physics-
// findings.md section 1). The stable rest state under any inward load is the "V stance": the two lower arms
// (mu = 120, 240 deg) folded onto their fold stop, the upper arm (mu = 0) pressing down with its
// spring. The robot starts there; a pipe in which that stance does not exist is refused.
#include <array>
#include <string>

#include <Eigen/Geometry>

#include "inpipe/robot/params.hpp"

namespace inpipe::sim {

struct StanceGeometry {
  double pipe_radius_m = 0.0;
  double pivot_radius_m = 0.0;
  double pivot_axial_offset_m = 0.0;
  double arm_length_m = 0.0;
  double wheel_radius_m = 0.0;
  double beta_min_rad = 0.0;  // fold stop
  double beta_max_rad = 0.0;  // raised stop
};

struct Stance {
  bool feasible = false;
  std::string reason;             // why not, when not feasible
  double sag_m = 0.0;             // body centre below the pipe axis (along -y_P)
  std::array<double, 3> beta_rad{};
};

// The V stance with arm 1 up (zero roll). Wheels are spheres: a wheel touches the wall when its
// centre is at pipe_radius - wheel_radius from the pipe axis.
Stance v_stance(const StanceGeometry& g);

// Pivot O_i in the body frame (body centre origin): (pivot_axial_offset, R_p cos mu_i, R_p sin mu_i).
Eigen::Vector3d pivot_B(const StanceGeometry& g, int arm);
// Wheel centre in the body frame for arm angle beta (trailing arm).
Eigen::Vector3d wheel_centre_B(const StanceGeometry& g, int arm, double beta_rad);

// For a body pose X_PB in the pipe frame (x along the axis), the arm angle in [beta_min, beta_max]
// at which wheel `arm` just touches the wall. Returns beta_max if the wheel cannot reach the wall
// and beta_min if it touches even when folded; `touching` says whether an exact solution exists,
// `penetration_m` how far the wheel would sink into the wall at beta_min (0 if none).
struct ArmSolution {
  double beta_rad = 0.0;
  bool touching = false;
  double penetration_m = 0.0;
};
ArmSolution arm_touching_wall(const StanceGeometry& g, const Eigen::Isometry3d& X_PB, int arm);

}  // namespace inpipe::sim
