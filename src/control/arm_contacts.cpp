#include "inpipe/control/arm_contacts.hpp"

#include <Eigen/LU>
#include <cmath>

#include "inpipe/core/error.hpp"

namespace inpipe::control {

ArmContacts arm_contacts(const ArmReachModel& m, const std::array<double, 3>& beta_rad) {
  ArmContacts out;
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i;
    out.from_body_axis[i] = wheel_reach_m(m, beta_rad[i]) * Eigen::Vector2d(std::cos(mu), std::sin(mu));
  }
  // The circumcentre: |c - p_0|^2 = |c - p_i|^2 for i = 1, 2 is linear in c,
  // 2 (p_i - p_0) . c = |p_i|^2 - |p_0|^2.
  const Eigen::Vector2d& p0 = out.from_body_axis[0];
  Eigen::Matrix2d A;
  Eigen::Vector2d b;
  for (int i = 1; i < 3; ++i) {
    const Eigen::Vector2d& p = out.from_body_axis[i];
    A.row(i - 1) = 2.0 * (p - p0).transpose();
    b(i - 1) = p.squaredNorm() - p0.squaredNorm();
  }
  const double det = A.determinant();
  check(std::abs(det) > 1e-12, "arm_contacts: the three contacts are collinear");
  out.centreline = A.inverse() * b;
  out.wall_radius_m = (p0 - out.centreline).norm();
  for (int i = 0; i < 3; ++i) out.from_centreline[i] = out.from_body_axis[i] - out.centreline;
  return out;
}

}  // namespace inpipe::control
