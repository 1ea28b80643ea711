#pragma once
// The robot as another simulator needs it, computed once from sim::Assets (the same numbers the
// Bullet multibody is built from): bodies with their inertials, the arm and wheel joints with their
// axes and stops, the spring's anchors, the string's spool exit and anchor, the actuators' limits.
// The MJCF and URDF writers (mjcf.hpp, urdf.hpp) only format this.
//
// Frames: body frame B at the hull's centre (x forward, y toward arm 1, z = x cross y; the
// hull's centre of mass is its centre). An arm's frame sits at its pivot O_i with the axes of B;
// its joint coordinate is the paper's beta (0: arm along -x, folded flat; increasing beta raises
// the wheel), so a joint at q = beta turns the arm's beta = 0 geometry by beta about hinge_axis_B.
// A wheel's frame sits at the wheel centre with the axes of B.
// Units: SI (m, kg, kg m^2, rad, N, N m).
#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inpipe/sim/assets.hpp"

namespace inpipe::exporter {

struct Inertial {
  double mass_kg = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();                     // in the body's frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();            // about com, the body's axes
  // The same as principal moments and the rotation from the principal axes to the body's axes
  // (inertia = R diag(principal) R^T). MJCF gets these: a thin disc's moments satisfy A + B = C
  // exactly, which MuJoCo's check of a full tensor can miss by a rounding error.
  Eigen::Vector3d principal_kgm2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_principal = Eigen::Matrix3d::Identity();
};

struct ArmDescription {
  double mu_rad = 0.0;                                  // the arm's plane about x (eq. 20)
  Eigen::Vector3d radial_B = Eigen::Vector3d::Zero();   // u_i = (0, cos mu, sin mu)
  Eigen::Vector3d pivot_B = Eigen::Vector3d::Zero();    // O_i
  Eigen::Vector3d hinge_axis_B = Eigen::Vector3d::Zero();  // u x x: +beta raises the wheel
  Eigen::Vector3d wheel_axis_B = Eigen::Vector3d::Zero();  // x x u: +rate rolls the robot forward
  double beta_stance_rad = 0.0;                         // the settled V stance (sim/stance.hpp)
  // The spring (eq. 3) as the linear extension spring it is: anchor A on the hull at O + t x
  // (spring_anchor_base_B), anchor B on the arm at distance a along it; stiffness k, rest length
  // sqrt(a^2 - t^2). Its moment about O at the stance, and d(moment)/d(beta) there.
  Eigen::Vector3d spring_anchor_base_B = Eigen::Vector3d::Zero();
  double spring_moment_at_stance_Nm = 0.0;
  double spring_moment_slope_Nm_per_rad = 0.0;
  // The string: spool exit S on the hull (O + spool_u x + spool_w u), anchor P on the arm.
  Eigen::Vector3d spool_exit_B = Eigen::Vector3d::Zero();
};

struct RobotDescription {
  std::string name, arm_module;
  Inertial hull;                          // frame B
  double body_radius_m = 0.0, body_length_m = 0.0;
  std::array<ArmDescription, 3> arms;
  double arm_length_m = 0.0;              // a: pivot to wheel centre (and spring anchor B)
  double arm_mass_kg = 0.0, arm_com_from_pivot_m = 0.0;
  Eigen::Vector3d arm_principal_inertia_kgm2 = Eigen::Vector3d::Zero();    // along, radial, axis
  double beta_min_rad = 0.0, beta_max_rad = 0.0;                          // fold stop, raised stop
  double arm_damping_Nm_s_per_rad = 0.0;
  double wheel_radius_m = 0.0, wheel_mass_kg = 0.0;
  Eigen::Vector3d wheel_principal_inertia_kgm2 = Eigen::Vector3d::Zero();  // .., .., axle
  // Friction as Bullet combines it (the product with the wall's): what a contact of this collider
  // with the wall has.
  double wheel_wall_friction = 0.0, hull_wall_friction = 0.0;
  double spring_stiffness_N_per_m = 0.0, spring_rest_length_m = 0.0, spring_t_m = 0.0;
  double string_anchor_from_pivot_m = 0.0, string_anchor_dorsal_offset_m = 0.0;
  double string_tension_limit_N = 0.0;    // stall torque / spool radius (sim::Assets)
  double wheel_stall_torque_Nm = 0.0, wheel_no_load_speed_rad_s = 0.0, wheel_max_continuous_torque_Nm = 0.0;
  double drag_coeff_N_s2_per_m2 = 0.0;    // the fitted law F = c |v_rel| v_rel (robot/drag.hpp)
  double flow_velocity_mps = 0.0;         // signed along the pipe's x (< 0: against the robot)
  Eigen::Vector3d gravity_W = Eigen::Vector3d::Zero();
  double dt_s = 0.0;
  Eigen::Isometry3d X_WB_start = Eigen::Isometry3d::Identity();  // the run's initial pose
  std::array<double, 3> beta_start_rad{};                         // ... and arm angles
};

RobotDescription describe_robot(const sim::Assets& assets);

// The arm's unit direction from its pivot at beta, in B: (-cos beta) x + (sin beta) u.
Eigen::Vector3d arm_direction_B(const ArmDescription& arm, double beta_rad);
// The arm's inertial in its frame (at the pivot, axes of B) with the arm at beta: the CoM at
// arm_com_from_pivot along the arm, the principal inertia turned onto (arm, radial, hinge).
Inertial arm_inertial(const RobotDescription& d, int arm, double beta_rad);
// The wheel's inertial in its frame (at its centre, axes of B): the disc's axle along wheel_axis_B.
Inertial wheel_inertial(const RobotDescription& d, int arm);
// The string's anchor P relative to the pivot, in B, at beta (robot/winch.hpp: P = d e + h n with
// n = (-sin beta) x + (-cos beta) u, the arm's dorsal side).
Eigen::Vector3d string_anchor_B(const RobotDescription& d, int arm, double beta_rad);

}  // namespace inpipe::exporter
