// ZOH and DARE against closed forms and an independent fixed-point iteration.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "inpipe/control/riccati.hpp"

namespace inpipe::control {
namespace {

TEST(Riccati, ZohOfDoubleIntegrator) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double dt = 0.05;
  const DiscreteModel d = zoh_discretize(A, B, dt);
  Eigen::MatrixXd Ad(2, 2), Bd(2, 1);
  Ad << 1, dt, 0, 1;
  Bd << dt * dt / 2, dt;
  EXPECT_LT((d.Ad - Ad).norm(), 1e-14);
  EXPECT_LT((d.Bd - Bd).norm(), 1e-14);
}

TEST(Riccati, ZohOfFirstOrderLag) {
  // x_dot = -66 x + 2 u: Ad = exp(-66 dt), Bd = 2 (1 - exp(-66 dt)) / 66.
  Eigen::MatrixXd A(1, 1), B(1, 1);
  A << -66.0;
  B << 2.0;
  const DiscreteModel d = zoh_discretize(A, B, 0.01);
  EXPECT_NEAR(d.Ad(0, 0), std::exp(-0.66), 1e-14);
  EXPECT_NEAR(d.Bd(0, 0), 2.0 * (1.0 - std::exp(-0.66)) / 66.0, 1e-14);
}

TEST(Riccati, ScalarClosedForm) {
  // a = 1.2, b = 0.5, q = 2, r = 3. The scalar DARE S = a^2 S - a^2 b^2 S^2 / (r + b^2 S) + q reduces to
  // b^2 S^2 + (r (1 - a^2) - q b^2) S - q r = 0, i.e. 0.25 S^2 - 1.82 S - 6 = 0, whose positive root is
  // S = (1.82 + sqrt(1.82^2 + 6)) / 0.5 = 9.743245038502058; K = a b S / (r + b^2 S) = 1.0754506997919524.
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << 1.2;
  B << 0.5;
  Q << 2.0;
  R << 3.0;
  const LqrResult r = solve_dare(A, B, Q, R);
  EXPECT_NEAR(r.S(0, 0), 9.743245038502058, 1e-12);
  EXPECT_NEAR(r.K(0, 0), 1.0754506997919524, 1e-12);
  EXPECT_LT(std::abs(1.2 - 0.5 * r.K(0, 0)), 1.0);
}

TEST(Riccati, SixStateExampleAgainstFixedPointIteration) {
  // Two unstable modes, a lightly damped pair, a near-integrator; two inputs.
  Eigen::MatrixXd A(6, 6), B(6, 2);
  A << 1.05, 0.10, 0.00, 0.00, 0.02, 0.00,
      0.00, 1.02, 0.05, 0.00, 0.00, 0.00,
      0.00, 0.00, 0.95, 0.30, 0.00, 0.01,
      0.00, 0.00, -0.30, 0.95, 0.00, 0.00,
      0.01, 0.00, 0.00, 0.00, 0.999, 0.00,
      0.00, 0.02, 0.00, 0.00, 0.01, 0.80;
  B << 0.0, 0.1,
      0.1, 0.0,
      0.0, 0.05,
      0.02, 0.0,
      0.0, 0.01,
      0.03, 0.03;
  const Eigen::MatrixXd Q = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0).asDiagonal();
  Eigen::MatrixXd R(2, 2);
  R << 0.5, 0.1, 0.1, 0.8;
  const LqrResult r = solve_dare(A, B, Q, R);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_LT(spectral_radius(A - B * r.K), 1.0);
  EXPECT_LT(r.iterations, 30);

  // Independent: iterate the Riccati map from S = Q, in the symmetric form
  // S <- (A - BK)' S (A - BK) + K'RK + Q with K(S), until it stops moving (linear convergence).
  Eigen::MatrixXd S = Q;
  for (int k = 0; k < 200000; ++k) {
    const Eigen::MatrixXd K = (R + B.transpose() * S * B).ldlt().solve(B.transpose() * S * A);
    const Eigen::MatrixXd Acl = A - B * K;
    const Eigen::MatrixXd S_next = Acl.transpose() * S * Acl + K.transpose() * R * K + Q;
    const double change = (S_next - S).norm();
    S = S_next;
    if (change < 1e-13 * S.norm()) break;
  }
  EXPECT_LT((r.S - S).norm(), 1e-8 * S.norm());
  const Eigen::MatrixXd K = (R + B.transpose() * S * B).ldlt().solve(B.transpose() * S * A);
  EXPECT_LT((r.K - K).norm(), 1e-8 * K.norm());
}

TEST(Riccati, ThrowsWhenNotStabilizable) {
  // The second mode (eigenvalue 2) is unstable and no input reaches it.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0.5, 0.0, 0.0, 2.0;
  B << 1.0, 0.0;
  EXPECT_THROW(solve_dare(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)),
               std::runtime_error);
}

}  // namespace
}  // namespace inpipe::control
