#include "inpipe/sim/two_wheel.hpp"

#include <cmath>
#include <vector>

#include "inpipe/robot/mass_properties.hpp"

namespace inpipe::sim {

control::TwoWheelBalanceParams two_wheel_balance_params(const Assets& a, double upper_beta_rad) {
  const physics::MultibodySpec& mb = a.multibody;
  const StanceGeometry& g = a.stance_geometry;
  // The hull as the multibody's base (its centre of mass at the body centre), arms and wheels as in
  // build_assets' rigid-body model.
  std::vector<robot::MassComponent> parts;
  parts.push_back(robot::make_component(mb.base_mass_kg, mb.base_inertia_kgm2.asDiagonal().toDenseMatrix(),
                                        Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()));
  const std::array<double, 3> beta{upper_beta_rad, a.stance.beta_rad[1], a.stance.beta_rad[2]};
  std::array<Eigen::Vector3d, 3> centre, contact;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u(0.0, std::cos(mb.arms[i].mu_rad), std::sin(mb.arms[i].mu_rad));
    const Eigen::Vector3d dir = Eigen::Vector3d(-std::cos(beta[i]), 0.0, 0.0) + std::sin(beta[i]) * u;
    Eigen::Matrix3d R_arm;
    R_arm.col(0) = dir;
    R_arm.col(2) = Eigen::Vector3d::UnitX().cross(u);
    R_arm.col(1) = R_arm.col(2).cross(R_arm.col(0));
    parts.push_back(robot::make_component(mb.arm_mass_kg, mb.arm_inertia_kgm2.asDiagonal().toDenseMatrix(), R_arm,
                                          mb.arms[i].pivot_B + mb.arm_com_from_pivot_m * dir));
    centre[i] = wheel_centre_B(g, i, beta[i]);
    contact[i] = centre[i] + g.wheel_radius_m * u;
    Eigen::Matrix3d R_wheel;
    R_wheel.col(2) = Eigen::Vector3d::UnitX().cross(u);
    R_wheel.col(0) = Eigen::Vector3d::UnitX();
    R_wheel.col(1) = R_wheel.col(2).cross(R_wheel.col(0));
    parts.push_back(robot::make_component(mb.wheel_mass_kg, mb.wheel_inertia_kgm2.asDiagonal().toDenseMatrix(),
                                          R_wheel, centre[i]));
  }
  const robot::MassProperties whole = robot::combine(parts);
  control::TwoWheelBalanceParams p;
  p.mass_kg = whole.mass_kg;
  p.inertia_zz_G_kgm2 = whole.inertia_about_com_kgm2(2, 2);
  p.inertia_yy_G_kgm2 = whole.inertia_about_com_kgm2(1, 1);
  // The lower wheels' centres share body x and y (same arm angle, mu = 120 and 240 deg).
  const Eigen::Vector2d A(centre[1].x(), centre[1].y());
  p.com_from_axle_m = Eigen::Vector2d(whole.com_B.x(), whole.com_B.y()) - A;
  p.centre_from_axle_m = -A;
  p.wheel_radius_m = g.wheel_radius_m;
  p.wheel_spin_inertia_kgm2 = mb.wheel_inertia_kgm2.z();
  p.half_track_m = contact[1].z();
  p.drag_coeff_N_s2_per_m2 = a.drag.coeff_N_s2_per_m2;
  p.flow_velocity_mps = a.flow_velocity_mps;
  p.gravity_mps2 = kGravity_mps2;
  return p;
}

}  // namespace inpipe::sim
