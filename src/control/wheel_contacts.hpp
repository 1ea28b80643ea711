#pragma once
// Private to control: where each wheel touches the wall, seen from the body, and how much faster
// than the centreline that contact moves while the body turns (odometry.hpp's rate term,
// generalized to contacts that are not spread evenly around the body's axis).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>

namespace inpipe::control::detail {

// Wheel i's contact in the body's y-z plane, measured from the route's centreline: as given, or
// r_c at mu_i = 2 pi/3 (i - 1) about body x (arm 1 toward body y).
inline Eigen::Vector2d contact_yz_m(const std::optional<std::array<Eigen::Vector2d, 3>>& given, double contact_radius_m,
                                    int wheel) {
  if (given) return (*given)[wheel];
  const double mu = 2.0 * M_PI / 3.0 * wheel;
  return contact_radius_m * Eigen::Vector2d(std::cos(mu), std::sin(mu));
}

// (w x p)_x = w_y p_z - w_z p_y: the contact's speed along body x beyond the centreline's, for body
// rates w_B and the contact p = (0, y, z) from contact_yz_m.
inline double contact_rate_term_mps(const Eigen::Vector2d& yz_m, const Eigen::Vector3d& w_B_rad_s) {
  return w_B_rad_s.y() * yz_m.y() - w_B_rad_s.z() * yz_m.x();
}

}  // namespace inpipe::control::detail
