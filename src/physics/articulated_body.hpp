#pragma once
// Internal to the physics module (includes Bullet): the joint-space mass matrix and point Jacobians
// of a btMultiBody with revolute joints, assembled directly from its link data (masses, principal
// inertias, the cached link transforms of Bullet's forward kinematics), in Bullet's own generalized
// velocity coordinates
//   qd = (omega_base (world), v_base (world, of the base's centre of mass), joint rates),
// so that M^-1 equals the impulse response of btMultiBody::calcAccelerationDeltasMultiDof and a
// Jacobian row equals btMultiBody::fillContactJacobianMultiDof's (both checked in
// tests/unit/physics/test_direct_contact.cpp).
//
// Every body k (the base, k = 0, and link i, k = i + 1) has its centre of mass c_k, and
//   omega_k = omega_b + sum_{j <= k} a_j qd_j,     v_k = v_b + omega_b x (c_k - c_b) + sum_{j <= k} a_j x (c_k - o_j) qd_j
// over the revolute joints j on the path from the base to k (axis a_j through the pivot o_j, world),
// so M = sum_k m_k Jv_k^T Jv_k + Jw_k^T I_k Jw_k, summed over each body's nonzero columns only.
// A fixed base keeps its six coordinates in qd (Bullet's layout); their rows and columns of M are
// the identity and they are excluded from every response (their velocity change is zero).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

class btMultiBody;

namespace inpipe::physics {

class ArticulatedBody {
 public:
  // The kinematics at the multibody's current configuration (Bullet's cached link transforms).
  // Throws std::logic_error for a joint that is not revolute.
  void read(const btMultiBody& body);

  int dofs() const { return ndof_; }
  bool fixed_base() const { return fixed_base_; }
  // The joint-space mass matrix (ndof x ndof).
  const Eigen::MatrixXd& mass_matrix() const { return M_; }

  // The row of d . v(p) for the point p (world) moving with link `link` (-1: the base).
  void point_row(int link, const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double* row) const;
  // The velocity of link's centre of mass (-1: the base) at the generalized velocity qd.
  Eigen::Vector3d com_velocity(int link, const double* qd) const;
  Eigen::Vector3d com_W(int link) const { return com_[link + 1]; }
  Eigen::Vector3d axis_W(int link) const { return axis_[link + 1]; }

 private:
  void assemble_mass_matrix();

  int ndof_ = 0;
  bool fixed_base_ = false;
  std::vector<int> parent_;            // per body (0 = base): parent body, -1 for the base
  std::vector<int> dof_;               // per body: its joint's coordinate index in qd (-1 for the base)
  std::vector<double> mass_;
  std::vector<Eigen::Vector3d> com_, axis_, pivot_;
  std::vector<Eigen::Matrix3d> inertia_;  // about the centre of mass, world axes
  Eigen::MatrixXd M_;
};

}  // namespace inpipe::physics
