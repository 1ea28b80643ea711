// The contact problem's solver (physics/contact_problem.hpp) against answers worked by hand and
// against the conditions that define a solution, checked directly (not through the solver's own
// residual):
//   - one stop row: lambda = max(0, -b / W);
//   - a point mass m falling onto a plane with a tangential velocity: the normal impulse cancels the
//     normal velocity (m v_n), the friction impulse cancels the slip (m v_t) while that fits in the
//     cone mu lambda_n, and is mu lambda_n against the slip otherwise;
//   - a compliant tangent row: the implicit damper lambda = -c dt v_new of physics/wheel_lateral.hpp;
//   - random problems (random Jacobians, mass matrices, friction, compliances, stops and
//     velocities): every one converges, from zero and from a random start, and its impulses
//     satisfy the sign, complementarity, cone and stick-or-slide conditions to the stated precision; projected Gauss-Seidel run 20 000
//     sweeps on well-conditioned ones reaches the same impulses.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "inpipe/physics/contact_problem.hpp"

namespace inpipe::physics {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::VectorXd;

ContactRows one_point_contact(double mass_kg, double mu, const Eigen::Vector3d& v_star, double compliance_t2 = 0.0) {
  ContactRows p;
  p.W = MatrixXd::Identity(3, 3) / mass_kg;
  p.W(2, 2) += compliance_t2;
  p.b = v_star;
  p.contacts.push_back({0, 1, mu});
  return p;
}

TEST(ContactProblem, OneStopRow) {
  ContactSolver solver;
  for (const double b : {-3.0, 0.0, 1.0}) {
    ContactRows p;
    p.W = MatrixXd::Constant(1, 1, 2.0);
    p.b = VectorXd::Constant(1, b);
    p.unilateral = {0};
    VectorXd lambda;
    const ContactSolveResult r = solver.solve(p, lambda);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(lambda[0], std::max(0.0, -b / 2.0), 1e-15) << b;
  }
}

// A 0.5 kg point mass landing with v_n = -0.2 m/s and a slip of 0.03 m/s (mu = 0.6): lambda_n =
// m 0.2 = 0.1 N s; holding the slip needs m 0.03 = 0.015 N s < mu lambda_n = 0.06: it sticks.
// At 0.3 m/s it needs 0.15 > 0.06: it slides with 0.06 N s against the slip, and keeps
// 0.3 - 0.06 / 0.5 = 0.18 m/s.
TEST(ContactProblem, PointMassSticksOrSlides) {
  ContactSolver solver;
  const double m = 0.5, mu = 0.6;
  {
    const ContactRows p = one_point_contact(m, mu, {-0.2, 0.03 * 0.6, 0.03 * 0.8});
    VectorXd lambda;
    ASSERT_TRUE(solver.solve(p, lambda).converged);
    EXPECT_NEAR(lambda[0], 0.1, 1e-13);
    EXPECT_NEAR(lambda[1], -0.015 * 0.6, 1e-13);
    EXPECT_NEAR(lambda[2], -0.015 * 0.8, 1e-13);
  }
  {
    const ContactRows p = one_point_contact(m, mu, {-0.2, 0.3 * 0.6, 0.3 * 0.8});
    VectorXd lambda;
    ASSERT_TRUE(solver.solve(p, lambda).converged);
    EXPECT_NEAR(lambda[0], 0.1, 1e-13);
    EXPECT_NEAR(lambda[1], -0.06 * 0.6, 1e-13);
    EXPECT_NEAR(lambda[2], -0.06 * 0.8, 1e-13);
    const Eigen::Vector3d w = p.W * lambda + p.b;
    EXPECT_NEAR(std::hypot(w[1], w[2]), 0.18, 1e-13);
  }
  {
    // Moving away from the plane: no impulse at all.
    const ContactRows p = one_point_contact(m, mu, {0.1, 0.3, 0.0});
    VectorXd lambda = VectorXd::Constant(3, 0.01);  // a wrong warm start
    ASSERT_TRUE(solver.solve(p, lambda).converged);
    EXPECT_EQ(lambda, VectorXd::Zero(3));
  }
}

// A compliant second tangent row with C = 1 / (c dt): sticking, its impulse is the implicit damper's
// lambda = -c dt v_new, v_new = v* + lambda / m, i.e. lambda = -c dt v* / (1 + c dt / m).
TEST(ContactProblem, CompliantTangentIsTheImplicitDamper) {
  ContactSolver solver;
  const double m = 0.5, c = 2800.0, dt = 1e-3, v = 0.004;
  const ContactRows p = one_point_contact(m, 0.6, {-0.2, 0.0, v}, 1.0 / (c * dt));
  VectorXd lambda;
  ASSERT_TRUE(solver.solve(p, lambda).converged);
  const double expected = -c * dt * v / (1.0 + c * dt / m);
  EXPECT_NEAR(lambda[2], expected, 1e-15);
  EXPECT_NEAR(lambda[2], -c * dt * (v + lambda[2] / m), 1e-15);
}

// The defining conditions, checked on the impulses: sign and complementarity of the unilateral rows
// and normals; the cone; sticking (w_t = 0) or sliding (lambda_t = -mu lambda_n w_t / |w_t|).
// Returns the largest violation, in impulse units (velocities scaled by 1 / W_ii).
double violation(const ContactRows& p, const VectorXd& lambda) {
  const VectorXd w = p.W * lambda + p.b;
  double worst = 0.0;
  const auto unilateral = [&](int i) {
    const double wi = w[i] / p.W(i, i);
    worst = std::max({worst, -lambda[i], -wi, std::min(std::abs(lambda[i]), std::abs(wi))});
  };
  for (const int i : p.unilateral) unilateral(i);
  for (const ContactRows::Contact& c : p.contacts) {
    unilateral(c.normal);
    const Vector2d lt(lambda[c.tangent], lambda[c.tangent + 1]);
    const Vector2d wt(w[c.tangent] / p.W(c.tangent, c.tangent), w[c.tangent + 1] / p.W(c.tangent + 1, c.tangent + 1));
    const double s = c.mu * lambda[c.normal];
    worst = std::max(worst, lt.norm() - s);
    const Vector2d wv(w[c.tangent], w[c.tangent + 1]);
    if (wt.norm() > 1e-9 && s > 0.0) {
      // Sliding: at the cone's edge, against the slip.
      worst = std::max(worst, (lt + s * wv.normalized()).norm());
    } else {
      worst = std::max(worst, std::min(wt.norm(), (lt + s * (wv.norm() > 0 ? wv.normalized() : Vector2d::Zero())).norm()));
    }
  }
  return worst;
}

// A random problem: n_dof joint-space mass matrix, k contacts (normal + two tangents, some tangent
// pairs with a compliant second row) and s stops, all rows with random Jacobians, velocities
// pushing into the constraints about half the time.
ContactRows random_problem(std::mt19937_64& rng, int n_dof, int k, int s, bool well_conditioned) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 1.0);
  const int m = 3 * k + s;
  MatrixXd L = MatrixXd::Zero(n_dof, n_dof);
  for (int i = 0; i < n_dof; ++i) {
    for (int j = 0; j < i; ++j) L(i, j) = 0.3 * u(rng);
    L(i, i) = pos(rng);
  }
  const MatrixXd M = L * L.transpose();
  MatrixXd J(m, n_dof);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n_dof; ++j) J(i, j) = u(rng);
  ContactRows p;
  p.W = J * M.ldlt().solve(J.transpose());
  if (well_conditioned) p.W += MatrixXd::Identity(m, m) * (2.0 * p.W.diagonal().maxCoeff());
  p.b.resize(m);
  for (int i = 0; i < m; ++i) p.b[i] = 0.1 * u(rng);
  for (int c = 0; c < k; ++c) {
    p.contacts.push_back({3 * c, 3 * c + 1, 0.8 * pos(rng)});
    if (c % 2 == 1) p.W(3 * c + 2, 3 * c + 2) += 5.0 * pos(rng);  // a compliant lateral row
  }
  for (int i = 3 * k; i < m; ++i) p.unilateral.push_back(i);
  p.W += MatrixXd::Identity(m, m) * (1e-9 * p.W.diagonal().maxCoeff());  // as the Bullet glue regularizes
  return p;
}

TEST(ContactProblem, RandomProblemsConvergeToSolutions) {
  std::mt19937_64 rng(20261217);
  ContactSolver solver;
  int worst_iterations = 0, sweeps = 0;
  double worst_violation = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const int k = 1 + trial % 6, s = trial % 4;
    const ContactRows p = random_problem(rng, 12, k, s, false);
    VectorXd lambda;
    const ContactSolveResult r = solver.solve(p, lambda);
    ASSERT_TRUE(r.converged) << "trial " << trial << ": residual " << r.residual_Ns << " after " << r.iterations;
    EXPECT_LE(contact_residual(p, lambda), 1e-11);
    const double scale = std::max(1e-3, lambda.cwiseAbs().maxCoeff());
    worst_violation = std::max(worst_violation, violation(p, lambda) / scale);
    worst_iterations = std::max(worst_iterations, r.iterations);
    sweeps += r.gauss_seidel_sweeps;
    // From a wrong warm start (random impulses of the solution's size) too.
    VectorXd warm = VectorXd::Random(p.rows()) * scale;
    const ContactSolveResult rw = solver.solve(p, warm);
    ASSERT_TRUE(rw.converged) << "trial " << trial << " from a random start: residual " << rw.residual_Ns;
    worst_violation = std::max(worst_violation, violation(p, warm) / scale);
  }
  std::printf("[figures] 400 random problems (1-6 contacts, 0-3 stops, 12 dof): at most %d Newton iterations, %d "
              "Gauss-Seidel sweeps in all, worst condition violation %.2e of the largest impulse\n",
              worst_iterations, sweeps, worst_violation);
  EXPECT_LT(worst_violation, 1e-7);
}

TEST(ContactProblem, AgreesWithLongProjectedGaussSeidelWhereThatConverges) {
  std::mt19937_64 rng(7);
  ContactSolver solver;
  for (int trial = 0; trial < 40; ++trial) {
    const ContactRows p = random_problem(rng, 12, 1 + trial % 4, trial % 3, true);
    VectorXd lambda;
    ASSERT_TRUE(solver.solve(p, lambda).converged);
    // Projected Gauss-Seidel as Bullet's rows do it (normal, then the tangent pair clipped to the cone).
    VectorXd g = VectorXd::Zero(p.rows());
    for (int sweep = 0; sweep < 20000; ++sweep) {
      for (const int i : p.unilateral) g[i] = std::max(0.0, g[i] - (p.W.row(i).dot(g) + p.b[i]) / p.W(i, i));
      for (const ContactRows::Contact& c : p.contacts) {
        g[c.normal] = std::max(0.0, g[c.normal] - (p.W.row(c.normal).dot(g) + p.b[c.normal]) / p.W(c.normal, c.normal));
        const double rt = 2.0 / (p.W(c.tangent, c.tangent) + p.W(c.tangent + 1, c.tangent + 1));
        Vector2d z(g[c.tangent] - rt * (p.W.row(c.tangent).dot(g) + p.b[c.tangent]),
                   g[c.tangent + 1] - rt * (p.W.row(c.tangent + 1).dot(g) + p.b[c.tangent + 1]));
        const double s = c.mu * g[c.normal];
        if (z.norm() > s) z *= s / z.norm();
        g[c.tangent] = z[0];
        g[c.tangent + 1] = z[1];
      }
    }
    EXPECT_LT((g - lambda).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

// Two identical contact rows (a wheel on two facets with the same normal, regularized as the glue
// does): determinate, and together they carry what one would.
TEST(ContactProblem, RedundantRowsShareTheImpulse) {
  const double m = 0.5;
  MatrixXd J(6, 3);
  J << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  ContactRows p;
  p.W = J * (MatrixXd::Identity(3, 3) / m) * J.transpose();
  p.W += MatrixXd::Identity(6, 6) * (1e-9 * p.W.diagonal().maxCoeff());
  p.b = J * Eigen::Vector3d(-0.2, 0.01, 0.0);
  p.contacts = {{0, 1, 0.6}, {3, 4, 0.6}};
  ContactSolver solver;
  VectorXd lambda;
  ASSERT_TRUE(solver.solve(p, lambda).converged);
  EXPECT_NEAR(lambda[0] + lambda[3], 0.1, 1e-9);
  EXPECT_NEAR(lambda[1] + lambda[4], -0.005, 1e-9);
  EXPECT_NEAR(lambda[0], lambda[3], 1e-9);
}

TEST(ContactProblem, RejectsRowsWithoutAKind) {
  ContactRows p;
  p.W = MatrixXd::Identity(2, 2);
  p.b = VectorXd::Zero(2);
  p.unilateral = {0};
  ContactSolver solver;
  VectorXd lambda;
  EXPECT_THROW(solver.solve(p, lambda), std::logic_error);
  p.unilateral = {0, 1, 1};
  EXPECT_THROW(solver.solve(p, lambda), std::logic_error);
}

}  // namespace
}  // namespace inpipe::physics
