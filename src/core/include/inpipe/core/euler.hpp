#pragma once
// The paper's Euler 1-2-3 convention (Section IV-A, eq. 8-12 and 17):
//   roll theta about x, then pitch phi about the new y', then yaw psi about z''.
//   R_PB = Rx(theta) * Ry(phi) * Rz(psi) maps body-frame vectors to the reference (pipe) frame.
//   The paper's printed R (eq. 17, 22) is the transpose of R_PB: it maps reference to body.
// Body frame B: x forward along the robot's axis, y toward arm 1 (mu = 0), z = x cross y.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inpipe {

struct Euler123 {
  double roll_rad = 0.0;   // theta
  double pitch_rad = 0.0;  // phi
  double yaw_rad = 0.0;    // psi
};

Eigen::Matrix3d rotation_from_euler123(const Euler123& e);
// Inverse of rotation_from_euler123 for |pitch| < 90 deg.
Euler123 euler123_from_rotation(const Eigen::Matrix3d& R_PB);
// Body-frame angular velocity from Euler rates (eq. 12, with the paper's typo in row 2 corrected:
// the printed row 2 reads phi_dot*sin(psi); the derivation from eq. 9-11 gives phi_dot*cos(psi)).
Eigen::Vector3d body_rates_from_euler123_rates(const Euler123& e, const Eigen::Vector3d& rates);
// The 3x3 matrix E(e) with omega_B = E(e) * [theta_dot, phi_dot, psi_dot].
Eigen::Matrix3d euler123_rate_matrix(const Euler123& e);

double deg2rad(double deg);
double rad2deg(double rad);

}  // namespace inpipe
