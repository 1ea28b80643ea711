#include "inpipe/control/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace inpipe::control {

DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || !(dt_s > 0.0)) {
    throw std::invalid_argument("zoh_discretize: A must be n x n, B n x m, dt_s > 0");
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  // Eigen's matrix exponential: Pade approximant with scaling and squaring.
  const Eigen::MatrixXd Phi = M.exp();
  return {Phi.topLeftCorner(n, n), Phi.topRightCorner(n, m)};
}

double spectral_radius(const Eigen::MatrixXd& M) {
  return M.eigenvalues().cwiseAbs().maxCoeff();
}

LqrResult solve_dare(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R) {
  const Eigen::Index n = Ad.rows(), m = Bd.cols();
  if (Ad.cols() != n || Bd.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m) {
    throw std::invalid_argument("solve_dare: dimension mismatch");
  }
  const Eigen::LLT<Eigen::MatrixXd> R_llt(R);
  if (R_llt.info() != Eigen::Success) throw std::invalid_argument("solve_dare: R must be positive definite");

  // SDA: A_k -> 0, G_k -> controllability Gramian-like term, H_k -> S.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = Ad;
  Eigen::MatrixXd Gk = Bd * R_llt.solve(Bd.transpose());
  Eigen::MatrixXd Hk = 0.5 * (Q + Q.transpose());
  const int max_iterations = 100;
  const double tol = 1e-14;
  LqrResult res;
  bool converged = false;
  for (int k = 1; k <= max_iterations && !converged; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WA = W.solve(Ak);                       // (I + G H)^-1 A
    const Eigen::MatrixXd WG = W.solve(Gk);                       // (I + G H)^-1 G
    const Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * WA;
    Gk = Gk + Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    if (!H_next.allFinite() || !Gk.allFinite() || !Ak.allFinite()) break;
    converged = (H_next - Hk).norm() <= tol * H_next.norm();
    Hk = 0.5 * (H_next + H_next.transpose());
    res.iterations = k;
  }
  if (!converged) {
    throw std::runtime_error("solve_dare: doubling did not converge after " + std::to_string(res.iterations) +
                             " steps (is (A, B) stabilizable and (A, Q) detectable?)");
  }

  res.S = Hk;
  const Eigen::MatrixXd BtS = Bd.transpose() * res.S;
  const Eigen::LLT<Eigen::MatrixXd> Rs(R + BtS * Bd);
  res.K = Rs.solve(BtS * Ad);
  const Eigen::MatrixXd dare =
      Ad.transpose() * res.S * Ad - res.S - (BtS * Ad).transpose() * res.K + Q;
  res.residual = dare.norm() / std::max(res.S.norm(), 1e-300);
  const double rho = spectral_radius(Ad - Bd * res.K);
  if (!(rho < 1.0) || !(res.residual < 1e-6)) {
    throw std::runtime_error("solve_dare: no stabilizing solution (closed-loop spectral radius " +
                             std::to_string(rho) + ", residual " + std::to_string(res.residual) + ")");
  }
  return res;
}

}  // namespace inpipe::control
