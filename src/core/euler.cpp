#include "inpipe/core/euler.hpp"

#include <cmath>

namespace inpipe {

double deg2rad(double deg) { return deg * M_PI / 180.0; }
double rad2deg(double rad) { return rad * 180.0 / M_PI; }

Eigen::Matrix3d rotation_from_euler123(const Euler123& e) {
  return (Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.yaw_rad, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Euler123 euler123_from_rotation(const Eigen::Matrix3d& R) {
  // R = Rx Ry Rz: R(0,2) = sin(phi), R(1,2) = -sin(theta)cos(phi), R(2,2) = cos(theta)cos(phi),
  // R(0,1) = -cos(phi)sin(psi), R(0,0) = cos(phi)cos(psi).
  Euler123 e;
  const double s = std::max(-1.0, std::min(1.0, R(0, 2)));
  e.pitch_rad = std::asin(s);
  e.roll_rad = std::atan2(-R(1, 2), R(2, 2));
  e.yaw_rad = std::atan2(-R(0, 1), R(0, 0));
  return e;
}

Eigen::Matrix3d euler123_rate_matrix(const Euler123& e) {
  const double cphi = std::cos(e.pitch_rad), sphi = std::sin(e.pitch_rad);
  const double cpsi = std::cos(e.yaw_rad), spsi = std::sin(e.yaw_rad);
  Eigen::Matrix3d E;
  E << cphi * cpsi, spsi, 0.0,
      -cphi * spsi, cpsi, 0.0,
      sphi, 0.0, 1.0;
  return E;
}

Eigen::Vector3d body_rates_from_euler123_rates(const Euler123& e, const Eigen::Vector3d& rates) {
  return euler123_rate_matrix(e) * rates;
}

}  // namespace inpipe
