#pragma once
// The realistic parameter set of the control tests (robot of the paper, horizontal pipe).
#include "inpipe/control/rigid_body_model.hpp"

namespace inpipe::control::test {

inline RigidBodyModelParams realistic_params() {
  RigidBodyModelParams p;
  p.mass_kg = 0.64;
  p.inertia_G_kgm2 = Eigen::Vector3d(0.0012, 0.0045, 0.0045).asDiagonal();
  p.wheel_radius_m = 0.052;
  p.contact_radius_m = 0.17;
  p.contact_axial_offset_m = 0.0;
  p.normal_force_N = {5.0, 11.3, 11.3};
  p.gravity_P_mps2 = Eigen::Vector3d(0.0, -9.81, 0.0);
  p.drag_coeff_N_s2_per_m2 = 33.36;
  p.flow_velocity_mps = -0.4346;
  return p;
}

// A body with no external forces at all.
inline RigidBodyModelParams free_body_params(const Eigen::Matrix3d& inertia_kgm2) {
  RigidBodyModelParams p = realistic_params();
  p.inertia_G_kgm2 = inertia_kgm2;
  p.normal_force_N = {0.0, 0.0, 0.0};
  p.gravity_P_mps2.setZero();
  p.drag_coeff_N_s2_per_m2 = 0.0;
  return p;
}

inline RigidBodyState state_with_angles(double speed_mps, double roll_rad, double pitch_rad, double yaw_rad) {
  RigidBodyState x = trim_state(speed_mps);
  x(3) = roll_rad;
  x(4) = pitch_rad;
  x(5) = yaw_rad;
  return x;
}

}  // namespace inpipe::control::test
