#include "inpipe/physics/contact_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <stdexcept>
#include <string>

namespace inpipe::physics {

namespace {

constexpr int kUnilateral = -1;
constexpr int kUnassigned = -2;

// Per-row kind table: -1 unilateral, 3 k + 0/1/2 for contact k's normal / tangent 1 / tangent 2.
void classify(const ContactRows& rows, std::vector<int>& kind) {
  const int m = rows.rows();
  if (rows.W.rows() != m || rows.W.cols() != m) throw std::logic_error("ContactRows: W is not m x m");
  kind.assign(m, kUnassigned);
  const auto claim = [&](int row, int k) {
    if (row < 0 || row >= m) throw std::logic_error("ContactRows: row " + std::to_string(row) + " out of range");
    if (kind[row] != kUnassigned) throw std::logic_error("ContactRows: row " + std::to_string(row) + " used twice");
    kind[row] = k;
  };
  for (const int i : rows.unilateral) claim(i, kUnilateral);
  for (std::size_t k = 0; k < rows.contacts.size(); ++k) {
    const ContactRows::Contact& c = rows.contacts[k];
    if (!(c.mu >= 0.0)) throw std::logic_error("ContactRows: negative friction coefficient");
    claim(c.normal, static_cast<int>(3 * k));
    claim(c.tangent, static_cast<int>(3 * k + 1));
    claim(c.tangent + 1, static_cast<int>(3 * k + 2));
  }
  for (int i = 0; i < m; ++i)
    if (kind[i] == kUnassigned) throw std::logic_error("ContactRows: row " + std::to_string(i) + " has no kind");
}

// The projection of z onto the disc of radius s >= 0.
Eigen::Vector2d project_disc(const Eigen::Vector2d& z, double s) {
  const double n = z.norm();
  if (n <= s) return z;
  return n > 0.0 ? Eigen::Vector2d(z * (s / n)) : Eigen::Vector2d::Zero();
}

// Scales r_i: one per unilateral row, one per tangent pair.
void scales(const ContactRows& rows, Eigen::VectorXd& r) {
  const int m = rows.rows();
  r.resize(m);
  const auto inv = [](double d) {
    if (!(d > 0.0)) throw std::logic_error("ContactRows: a row has no positive diagonal in W");
    return 1.0 / d;
  };
  for (const int i : rows.unilateral) r[i] = inv(rows.W(i, i));
  for (const ContactRows::Contact& c : rows.contacts) {
    r[c.normal] = inv(rows.W(c.normal, c.normal));
    const double rt = inv(0.5 * (rows.W(c.tangent, c.tangent) + rows.W(c.tangent + 1, c.tangent + 1)));
    r[c.tangent] = rt;
    r[c.tangent + 1] = rt;
  }
}

// F(lambda) of the header's Alart-Curnier function, given w = W lambda + b; returns max |F_i|.
double natural_map(const ContactRows& rows, const Eigen::VectorXd& r, const Eigen::VectorXd& lambda,
                   const Eigen::VectorXd& w, Eigen::VectorXd& F) {
  F.resize(rows.rows());
  for (const int i : rows.unilateral) F[i] = lambda[i] - std::max(0.0, lambda[i] - r[i] * w[i]);
  for (const ContactRows::Contact& c : rows.contacts) {
    const int n = c.normal, t = c.tangent;
    const double normal_plus = std::max(0.0, lambda[n] - r[n] * w[n]);
    F[n] = lambda[n] - normal_plus;
    const Eigen::Vector2d lt(lambda[t], lambda[t + 1]);
    const Eigen::Vector2d z = lt - r[t] * Eigen::Vector2d(w[t], w[t + 1]);
    const Eigen::Vector2d f = lt - project_disc(z, c.mu * normal_plus);
    F[t] = f[0];
    F[t + 1] = f[1];
  }
  return rows.rows() > 0 ? F.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace

double contact_residual(const ContactRows& rows, const Eigen::VectorXd& lambda) {
  std::vector<int> kind;
  classify(rows, kind);
  if (lambda.size() != rows.rows()) throw std::logic_error("contact_residual: lambda has the wrong size");
  Eigen::VectorXd r, F;
  scales(rows, r);
  const Eigen::VectorXd w = rows.W * lambda + rows.b;
  return natural_map(rows, r, lambda, w, F);
}

void ContactSolver::prepare(const ContactRows& rows) {
  classify(rows, kind_);
  scales(rows, r_);
}

double ContactSolver::evaluate(const ContactRows& rows, const Eigen::VectorXd& lambda, Eigen::VectorXd& F) {
  // w = W lambda + b, column by column (plain loops, as in direct_contact_solver.cpp).
  const int m = rows.rows();
  w_ = rows.b;
  for (int j = 0; j < m; ++j) {
    const double l = lambda[j];
    if (l == 0.0) continue;
    const double* col = rows.W.col(j).data();
    for (int i = 0; i < m; ++i) w_[i] += col[i] * l;
  }
  return natural_map(rows, r_, lambda, w_, F);
}

// In-place LU factorization with partial pivoting of the m x m row-major matrix a (piv[k]: the
// row exchanged with row k); false when a pivot is zero.
bool ContactSolver::lu_factor(int m) {
  double* a = J_.data();
  piv_.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    int p = k;
    for (int i = k + 1; i < m; ++i)
      if (std::abs(a[i * m + k]) > std::abs(a[p * m + k])) p = i;
    piv_[static_cast<std::size_t>(k)] = p;
    if (a[p * m + k] == 0.0) return false;
    if (p != k)
      for (int j = 0; j < m; ++j) std::swap(a[k * m + j], a[p * m + j]);
    const double inv = 1.0 / a[k * m + k];
    for (int i = k + 1; i < m; ++i) {
      const double f = a[i * m + k] * inv;
      a[i * m + k] = f;
      if (f == 0.0) continue;
      for (int j = k + 1; j < m; ++j) a[i * m + j] -= f * a[k * m + j];
    }
  }
  return true;
}

// x := A^-1 x with the factors of lu_factor.
void ContactSolver::lu_solve(int m, Eigen::VectorXd& x) const {
  const double* a = J_.data();
  for (int k = 0; k < m; ++k) std::swap(x[k], x[piv_[static_cast<std::size_t>(k)]]);
  for (int i = 1; i < m; ++i) {
    double sum = x[i];
    for (int j = 0; j < i; ++j) sum -= a[i * m + j] * x[j];
    x[i] = sum;
  }
  for (int i = m - 1; i >= 0; --i) {
    double sum = x[i];
    for (int j = i + 1; j < m; ++j) sum -= a[i * m + j] * x[j];
    x[i] = sum / a[i * m + i];
  }
}

// The generalized Jacobian of F at lambda (w_ must hold W lambda + b), into J_.
void ContactSolver::jacobian(const ContactRows& rows, const Eigen::VectorXd& lambda) {
  const int m = rows.rows();
  J_.setZero(m, m);
  const auto unilateral_row = [&](int i) {
    if (lambda[i] - r_[i] * w_[i] > 0.0)
      J_.row(i) = r_[i] * rows.W.row(i);  // active: F_i = r_i w_i
    else
      J_(i, i) = 1.0;  // inactive: F_i = lambda_i
  };
  for (const int i : rows.unilateral) unilateral_row(i);
  for (const ContactRows::Contact& c : rows.contacts) {
    const int n = c.normal, t = c.tangent;
    unilateral_row(n);
    const double normal_plus = std::max(0.0, lambda[n] - r_[n] * w_[n]);
    const double s = c.mu * normal_plus;
    const Eigen::Vector2d z = Eigen::Vector2d(lambda[t], lambda[t + 1]) - r_[t] * Eigen::Vector2d(w_[t], w_[t + 1]);
    const double zn = z.norm();
    if (s > 0.0 && zn <= s) {
      // Sticking: F_t = r_t w_t.
      J_.row(t) = r_[t] * rows.W.row(t);
      J_.row(t + 1) = r_[t] * rows.W.row(t + 1);
    } else if (s > 0.0) {
      // Sliding: F_t = lambda_t - s z / |z|, with dz = E_t - r_t W_t and ds = mu (e_n - r_n W_n).
      const Eigen::Vector2d zh = z / zn;
      const Eigen::Matrix2d G = (s / zn) * (Eigen::Matrix2d::Identity() - zh * zh.transpose());
      for (int j = 0; j < 2; ++j) {
        J_.row(t + j) = r_[t] * (G(j, 0) * rows.W.row(t) + G(j, 1) * rows.W.row(t + 1)) +
                        (c.mu * zh[j] * r_[n]) * rows.W.row(n);
        J_(t + j, n) -= c.mu * zh[j];
        for (int l = 0; l < 2; ++l) J_(t + j, t + l) += (j == l ? 1.0 : 0.0) - G(j, l);
      }
    } else {
      // No normal impulse: F_t = lambda_t.
      J_(t, t) = 1.0;
      J_(t + 1, t + 1) = 1.0;
    }
  }
}

// One projected Gauss-Seidel sweep (rows in order, each with the current velocities).
void ContactSolver::gauss_seidel_sweep(const ContactRows& rows, Eigen::VectorXd& lambda) {
  const auto velocity = [&](int i) { return rows.W.row(i).dot(lambda) + rows.b[i]; };
  for (const int i : rows.unilateral) lambda[i] = std::max(0.0, lambda[i] - r_[i] * velocity(i));
  for (const ContactRows::Contact& c : rows.contacts) {
    const int n = c.normal, t = c.tangent;
    lambda[n] = std::max(0.0, lambda[n] - r_[n] * velocity(n));
    const Eigen::Vector2d z(lambda[t] - r_[t] * velocity(t), lambda[t + 1] - r_[t] * velocity(t + 1));
    const Eigen::Vector2d p = project_disc(z, c.mu * lambda[n]);
    lambda[t] = p[0];
    lambda[t + 1] = p[1];
  }
}

ContactSolveResult ContactSolver::solve(const ContactRows& rows, Eigen::VectorXd& lambda) {
  prepare(rows);
  const int m = rows.rows();
  if (lambda.size() != m) lambda.setZero(m);
  ContactSolveResult out;
  double res = evaluate(rows, lambda, F_);
  best_ = lambda;
  double best_res = res;
  constexpr double kArmijo = 1e-4;
  constexpr int kHalvings = 30;
  constexpr int kMaxSweeps = 512;
  int short_steps = 0, sweeps = 4;
  bool restarted = lambda.isZero(0.0);
  while (best_res > settings_.tolerance_Ns && out.iterations < settings_.max_iterations) {
    if (!restarted && out.iterations == settings_.restart_after) {
      // A warm start that has not converged by now is a poor start: once, from zero instead.
      lambda.setZero();
      res = evaluate(rows, lambda, F_);
      short_steps = 0;
      sweeps = 4;
      restarted = true;
    }
    ++out.iterations;
    jacobian(rows, lambda);
    step_ = -F_;
    if (lu_factor(m))
      lu_solve(m, step_);
    else
      step_.setConstant(std::numeric_limits<double>::quiet_NaN());
    const double merit = F_.squaredNorm();
    bool accepted = false;
    if (step_.allFinite()) {
      double alpha = 1.0;
      for (int k = 0; k <= kHalvings; ++k, alpha *= 0.5) {
        trial_ = lambda + alpha * step_;
        const double trial_res = evaluate(rows, trial_, F_trial_);
        if (F_trial_.squaredNorm() <= (1.0 - 2.0 * kArmijo * alpha) * merit) {
          lambda.swap(trial_);
          F_.swap(F_trial_);
          res = trial_res;
          accepted = true;
          short_steps = alpha < 0.1 ? short_steps + 1 : 0;
          break;
        }
      }
    }
    if (!accepted || short_steps >= 3) {
      // Newton stalls (no descent, or three short steps in a row: a kink of F, a singular J_F, a
      // local minimum of |F|): projected Gauss-Seidel sweeps move the iterate, twice as many each
      // time this happens, and Newton goes on from there.
      for (int k = 0; k < sweeps; ++k) gauss_seidel_sweep(rows, lambda);
      out.gauss_seidel_sweeps += sweeps;
      sweeps = std::min(2 * sweeps, kMaxSweeps);
      short_steps = 0;
      res = evaluate(rows, lambda, F_);
    }
    if (res < best_res) {
      best_res = res;
      best_ = lambda;
    }
  }
  lambda = best_;
  out.residual_Ns = best_res;
  out.converged = best_res <= settings_.tolerance_Ns;
  return out;
}

}  // namespace inpipe::physics
