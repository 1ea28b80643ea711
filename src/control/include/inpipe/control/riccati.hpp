#pragma once
// Discrete-time LQR: zero-order-hold discretization and the discrete algebraic Riccati equation
//   S = A'SA - A'SB (R + B'SB)^-1 B'SA + Q,   K = (R + B'SB)^-1 B'SA,   u = -K x.
#include <Eigen/Core>

namespace inpipe::control {

struct DiscreteModel {
  Eigen::MatrixXd Ad, Bd;
};

// Exact ZOH of x_dot = A x + B u over dt_s: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s);

struct LqrResult {
  Eigen::MatrixXd K, S;
  int iterations = 0;    // doubling steps
  double residual = 0.0;  // ||DARE(S)||_F / ||S||_F
};

// Stabilizing solution by the structured doubling algorithm (Chu, Fan, Lin 2005), which converges
// quadratically. Q symmetric positive semidefinite, R symmetric positive definite. Throws
// std::runtime_error if it does not converge (e.g. (Ad, Bd) not stabilizable or (Ad, Q) not
// detectable) or if the result does not make Ad - Bd K stable.
LqrResult solve_dare(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R);

// Largest eigenvalue modulus of a square matrix.
double spectral_radius(const Eigen::MatrixXd& M);

}  // namespace inpipe::control
