#include "inpipe/export/description.hpp"

#include <cmath>

#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::exporter {

Eigen::Vector3d arm_direction_B(const ArmDescription& arm, double beta_rad) {
  return -std::cos(beta_rad) * Eigen::Vector3d::UnitX() + std::sin(beta_rad) * arm.radial_B;
}

Inertial arm_inertial(const RobotDescription& d, int arm, double beta_rad) {
  const ArmDescription& A = d.arms[arm];
  const Eigen::Vector3d e = arm_direction_B(A, beta_rad);
  // Principal axes as sim's rigid-body model takes them: along the arm, radial-ish, tangential.
  Eigen::Matrix3d R;
  R.col(0) = e;
  R.col(2) = Eigen::Vector3d::UnitX().cross(A.radial_B);
  R.col(1) = R.col(2).cross(R.col(0));
  Inertial in;
  in.mass_kg = d.arm_mass_kg;
  in.com = d.arm_com_from_pivot_m * e;
  in.inertia_kgm2 = R * d.arm_principal_inertia_kgm2.asDiagonal() * R.transpose();
  in.principal_kgm2 = d.arm_principal_inertia_kgm2;
  in.R_principal = R;
  return in;
}

Inertial wheel_inertial(const RobotDescription& d, int arm) {
  const ArmDescription& A = d.arms[arm];
  Eigen::Matrix3d R;  // principal (.., .., axle) -> B
  R.col(2) = A.wheel_axis_B;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = R.col(2).cross(R.col(0));
  Inertial in;
  in.mass_kg = d.wheel_mass_kg;
  in.inertia_kgm2 = R * d.wheel_principal_inertia_kgm2.asDiagonal() * R.transpose();
  in.principal_kgm2 = d.wheel_principal_inertia_kgm2;
  in.R_principal = R;
  return in;
}

Eigen::Vector3d string_anchor_B(const RobotDescription& d, int arm, double beta_rad) {
  const ArmDescription& A = d.arms[arm];
  const Eigen::Vector3d dorsal = -std::sin(beta_rad) * Eigen::Vector3d::UnitX() - std::cos(beta_rad) * A.radial_B;
  return d.string_anchor_from_pivot_m * arm_direction_B(A, beta_rad) + d.string_anchor_dorsal_offset_m * dorsal;
}

RobotDescription describe_robot(const sim::Assets& a) {
  const physics::MultibodySpec& mb = a.multibody;
  const config::Scenario& s = a.scenario;
  RobotDescription d;
  d.name = s.robot.name;
  d.arm_module = a.arm_module.name;
  d.hull.mass_kg = mb.base_mass_kg;
  d.hull.inertia_kgm2 = mb.base_inertia_kgm2.asDiagonal();
  d.hull.principal_kgm2 = mb.base_inertia_kgm2;
  d.body_radius_m = mb.body_radius_m;
  d.body_length_m = mb.body_length_m;
  d.arm_length_m = mb.arm_length_m;
  d.arm_mass_kg = mb.arm_mass_kg;
  d.arm_com_from_pivot_m = mb.arm_com_from_pivot_m;
  d.arm_principal_inertia_kgm2 = mb.arm_inertia_kgm2;
  d.beta_min_rad = mb.beta_min_rad;
  d.beta_max_rad = mb.beta_max_rad;
  d.arm_damping_Nm_s_per_rad = a.spec.actuation.arm_damping_Nm_s_per_rad;
  d.wheel_radius_m = mb.wheel_radius_m;
  d.wheel_mass_kg = mb.wheel_mass_kg;
  d.wheel_principal_inertia_kgm2 = mb.wheel_inertia_kgm2;
  d.wheel_wall_friction = mb.wheel_friction * s.pipe.wall_friction;
  d.hull_wall_friction = mb.body_friction * s.pipe.wall_friction;
  d.spring_stiffness_N_per_m = a.spring.stiffness_N_per_m;
  d.spring_rest_length_m = robot::rest_length_m(a.spring);
  d.spring_t_m = a.spring.t_m;
  d.string_anchor_from_pivot_m = a.winch.geometry.anchor_from_pivot_m;
  d.string_anchor_dorsal_offset_m = a.winch.geometry.anchor_dorsal_offset_m;
  d.string_tension_limit_N = a.string_tension_limit_N;
  d.wheel_stall_torque_Nm = a.wheel_motor.stall_torque_Nm;
  d.wheel_no_load_speed_rad_s = a.wheel_motor.no_load_speed_rad_s;
  d.wheel_max_continuous_torque_Nm = a.wheel_motor.max_continuous_torque_Nm;
  d.drag_coeff_N_s2_per_m2 = a.drag.coeff_N_s2_per_m2;
  d.flow_velocity_mps = a.flow_velocity_mps;
  d.gravity_W = a.gravity_W;
  d.dt_s = a.dt_s;
  const physics::InitialState start = sim::initial_state(a);
  d.X_WB_start = start.X_WB;
  d.beta_start_rad = start.beta_rad;
  for (int i = 0; i < 3; ++i) {
    ArmDescription& A = d.arms[i];
    A.mu_rad = mb.arms[i].mu_rad;
    A.radial_B = Eigen::Vector3d(0.0, std::cos(A.mu_rad), std::sin(A.mu_rad));
    A.pivot_B = mb.arms[i].pivot_B;
    A.hinge_axis_B = A.radial_B.cross(Eigen::Vector3d::UnitX());
    A.wheel_axis_B = Eigen::Vector3d::UnitX().cross(A.radial_B);
    A.beta_stance_rad = a.stance.beta_rad[i];
    A.spring_anchor_base_B = A.pivot_B + a.spring.t_m * Eigen::Vector3d::UnitX();
    A.spring_moment_at_stance_Nm = robot::spring_moment_Nm(a.spring, A.beta_stance_rad);
    // Central difference over +-1e-4 rad (the moment is smooth; error ~1e-8 of the slope).
    const double h = 1e-4;
    A.spring_moment_slope_Nm_per_rad = (robot::spring_moment_Nm(a.spring, A.beta_stance_rad + h) -
                                        robot::spring_moment_Nm(a.spring, A.beta_stance_rad - h)) / (2.0 * h);
    A.spool_exit_B = A.pivot_B + a.winch.geometry.spool_u_m * Eigen::Vector3d::UnitX() +
                     a.winch.geometry.spool_w_m * A.radial_B;
  }
  return d;
}

}  // namespace inpipe::exporter
