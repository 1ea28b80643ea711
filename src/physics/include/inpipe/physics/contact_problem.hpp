#pragma once
// A small frictional contact problem at the velocity level and its converged solution. No Bullet
// here: physics/direct_contact_solver.* builds the problem from the robot's mass matrix and Bullet's
// contact manifolds; this file is the mathematics, checkable on made-up numbers.
//
// Unknowns: one impulse per row, lambda [N s; N m s for a joint stop], m rows. The rows' velocities
// after the impulses are
//   w = W lambda + b,      W = J M^-1 J^T + C,      b = J v* - v_target,
// J the rows' Jacobians, M the joint-space mass matrix, v* the velocity before the impulses,
// v_target each row's target velocity (contact stabilization), C >= 0 a diagonal compliance.
// Each row is one of:
//  - unilateral (a joint stop; a contact's normal): 0 <= lambda_i, 0 <= w_i, lambda_i w_i = 0;
//  - a contact's tangent pair t = (t1, t2), with its normal n and friction coefficient mu:
//    |lambda_t| <= mu lambda_n, and either w_t = 0 (sticking) or lambda_t = -mu lambda_n w_t / |w_t|
//    (sliding: the friction force at the cone's edge, against the slip). A tangent row with C_ii > 0
//    is compliant: sticking then means w_i = (J v)_i + C_ii lambda_i = 0, i.e. lambda_i =
//    -(J v)_i / C_ii; with C_ii = 1 / (c dt) that is the implicit (backward Euler) damper
//    F = -c v_new of physics/wheel_lateral.hpp, inside the cone.
//
// Method (ContactSolver::solve): a semismooth Newton method on the Alart-Curnier function
//   F_i(lambda) = lambda_i - max(0, lambda_i - r_i w_i)                       (unilateral rows)
//   F_t(lambda) = lambda_t - P_s(lambda_t - r_t w_t),  s = mu max(0, lambda_n - r_n w_n)  (tangents)
// where P_s projects onto the disc of radius s; F = 0 exactly at a solution of the conditions above.
// r_i = 1 / W_ii, and r_t = 2 / (W_t1t1 + W_t2t2) for both rows of a pair (one r per pair keeps the
// sliding force opposite to the slip). Each iteration solves J_F d = -F with the generalized
// Jacobian J_F (dense LU with partial pivoting; a zero pivot counts as no descent) and backtracks on |F|^2 (halving, at most 30 times).
// Where Newton stalls (no step decreases |F|, or three steps in a row shorter than 0.1) projected
// Gauss-Seidel sweeps move the iterate instead, 4 the first time and twice as many each further
// time (at most 512), and Newton resumes from there. A warm start that has not converged after
// restart_after iterations (default 20) is dropped once: the iteration goes on from zero.
// Stopping rule: max_i |F_i| <= tolerance_Ns (default 1e-11 N s: 1e-8 N of force at dt = 1 ms), or
// max_iterations (default 100) reached; the iterate with the smallest residual is returned, and the
// result says whether it met the tolerance.
#include <vector>

#include <Eigen/Core>

namespace inpipe::physics {

struct ContactRows {
  struct Contact {
    int normal = -1;   // row of the normal
    int tangent = -1;  // rows tangent and tangent + 1
    double mu = 0.0;   // friction coefficient (>= 0)
  };
  Eigen::MatrixXd W;             // m x m, symmetric, positive definite on the rows used
  Eigen::VectorXd b;             // m
  std::vector<int> unilateral;   // rows that are unilateral and not a contact's normal (joint stops)
  std::vector<Contact> contacts;
  int rows() const { return static_cast<int>(b.size()); }
};

struct ContactSolveSettings {
  double tolerance_Ns = 1e-11;
  int max_iterations = 100;
  int restart_after = 20;
};

struct ContactSolveResult {
  int iterations = 0;      // Newton iterations (each one linear solve)
  int gauss_seidel_sweeps = 0;
  double residual_Ns = 0.0;  // max |F_i| of the returned impulses
  bool converged = false;    // residual_Ns <= tolerance_Ns
};

// The residual max_i |F_i(lambda)| of the Alart-Curnier function above (N s).
double contact_residual(const ContactRows& rows, const Eigen::VectorXd& lambda);

// Reusable workspace: solving problems of the same size allocates nothing.
class ContactSolver {
 public:
  explicit ContactSolver(ContactSolveSettings settings = {}) : settings_(settings) {}
  // lambda: the starting guess on entry (any size: resized to rows.rows() and zeroed if it does not
  // match), the solution on return. Throws std::logic_error if a row belongs to no kind or to two.
  ContactSolveResult solve(const ContactRows& rows, Eigen::VectorXd& lambda);
  const ContactSolveSettings& settings() const { return settings_; }

 private:
  void prepare(const ContactRows& rows);
  double evaluate(const ContactRows& rows, const Eigen::VectorXd& lambda, Eigen::VectorXd& F);
  void jacobian(const ContactRows& rows, const Eigen::VectorXd& lambda);
  void gauss_seidel_sweep(const ContactRows& rows, Eigen::VectorXd& lambda);
  bool lu_factor(int m);
  void lu_solve(int m, Eigen::VectorXd& x) const;

  ContactSolveSettings settings_;
  Eigen::VectorXd r_, w_, F_, F_trial_, step_, trial_, best_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_;  // J_F, then its LU factors
  std::vector<int> piv_;
  std::vector<int> kind_;  // per row: -1 unilateral, else 3 k + 0/1/2 for contact k's n / t1 / t2
};

}  // namespace inpipe::physics
