// Subset simulation against limit states whose failure probability is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "inpipe/stats/subset.hpp"

namespace {
using namespace inpipe::stats;

// Standard normal parameters: x = F^-1(Phi(u)) = u when F^-1 is Phi^-1 (on [0, 1] with the
// infinite ends unreachable: Phi(u) of a finite u is inside (0, 1)).
std::vector<UncertainParameter> standard_normals(int k) {
  std::vector<UncertainParameter> p;
  for (int i = 0; i < k; ++i) p.push_back({"u" + std::to_string(i + 1), [](double q) { return normal_quantile(q); }});
  return p;
}

using Margin = std::function<double(const std::vector<double>&)>;

SubsetResult run(const std::vector<UncertainParameter>& params, const Margin& g, SubsetOptions o, bool reverse = false) {
  SubsetSimulation ss(params, o);
  while (!ss.done()) {
    const auto& batch = ss.batch();
    std::vector<double> m(batch.size());
    // Evaluation order does not matter: the margins are handed back by batch position.
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const std::size_t i = reverse ? batch.size() - 1 - k : k;
      m[i] = g(batch[i].x);
    }
    ss.submit(m);
  }
  return ss.result();
}

struct Coverage {
  int covered = 0, covered_uncorrelated = 0, reps = 0;
  double mean = 0.0, mean_cov = 0.0, mean_cov_upper = 0.0, sd = 0.0;
  long evaluations = 0;
};

// 200 repetitions (seeds 1..200) at N = 1000, p0 = 0.1. Each case checks that the interval
// (P exp(-/+ z sqrt(ln(1 + cov_upper^2)))) covers the truth in at least 90 % of them, and that the
// mean of the 200 estimates is within 3 standard errors of the truth (the estimator's small bias
// and right skew make 50 repetitions too few for the mean; see docs/statistics.md).
constexpr int kReps = 200;
Coverage coverage(const std::vector<UncertainParameter>& params, const Margin& g, double truth, const char* name) {
  Coverage c;
  std::vector<double> est;
  for (std::uint64_t seed = 1; seed <= kReps; ++seed) {
    SubsetOptions o;
    o.seed = seed;
    const SubsetResult r = run(params, g, o);
    c.covered += r.low <= truth && truth <= r.high;
    const double s = kZ95 * std::sqrt(std::log1p(r.cov * r.cov));
    c.covered_uncorrelated += r.probability * std::exp(-s) <= truth && truth <= r.probability * std::exp(s);
    est.push_back(r.probability);
    c.mean_cov += r.cov / kReps;
    c.mean_cov_upper += r.cov_upper / kReps;
    c.evaluations += r.evaluations;
    ++c.reps;
  }
  for (double p : est) c.mean += p / est.size();
  for (double p : est) c.sd += (p - c.mean) * (p - c.mean);
  c.sd = std::sqrt(c.sd / (est.size() - 1));
  std::printf("%s: truth %.4e, mean estimate %.4e, observed c.o.v. %.3f, mean stated c.o.v. %.3f (upper %.3f), "
              "interval covers %d/%d (with the uncorrelated c.o.v. %d), %.0f evaluations per run\n",
              name, truth, c.mean, c.sd / c.mean, c.mean_cov, c.mean_cov_upper, c.covered, kReps, c.covered_uncorrelated,
              double(c.evaluations) / c.reps);
  return c;
}

// g = beta - u1 in 10 standard normal dimensions: P = Phi(-beta).
TEST(SubsetSimulation, LinearLimitStateBeta3) {
  const double beta = 3.0;
  const Coverage c = coverage(standard_normals(10), [&](const std::vector<double>& x) { return beta - x[0]; },
                              normal_cdf(-beta), "beta 3");
  EXPECT_GE(c.covered, 0.9 * kReps);
  EXPECT_NEAR(c.mean, normal_cdf(-beta), 3.0 * c.sd / std::sqrt(double(kReps)));
}

TEST(SubsetSimulation, LinearLimitStateBeta4) {
  const double beta = 4.0;
  const Coverage c = coverage(standard_normals(10), [&](const std::vector<double>& x) { return beta - x[0]; },
                              normal_cdf(-beta), "beta 4");
  EXPECT_GE(c.covered, 0.9 * kReps);
  EXPECT_NEAR(c.mean, normal_cdf(-beta), 3.0 * c.sd / std::sqrt(double(kReps)));
}

// Nonlinear: failure outside a circle, g = r^2 - u1^2 - u2^2. u1^2 + u2^2 is chi-square with 2
// degrees of freedom, so P = exp(-r^2 / 2); r^2 = 2 ln 1e4 gives P = 1e-4.
TEST(SubsetSimulation, OutsideACircle) {
  const double r2 = 2.0 * std::log(1e4);
  const Coverage c = coverage(standard_normals(2), [&](const std::vector<double>& x) { return r2 - x[0] * x[0] - x[1] * x[1]; },
                              1e-4, "circle 1e-4");
  EXPECT_GE(c.covered, 0.9 * kReps);
  EXPECT_NEAR(c.mean, 1e-4, 3.0 * c.sd / std::sqrt(double(kReps)));
}

// Non-normal inputs go through their inverse CDFs: x1, x2 uniform on [0, 1], failure when
// x1 + x2 > 1.98, a corner triangle of area 0.02^2 / 2 = 2e-4.
TEST(SubsetSimulation, UniformInputsCornerTriangle) {
  const std::vector<UncertainParameter> p = {uniform_parameter("x1", 0.0, 1.0), uniform_parameter("x2", 0.0, 1.0)};
  const Coverage c = coverage(p, [](const std::vector<double>& x) { return 1.98 - x[0] - x[1]; }, 2e-4, "triangle 2e-4");
  EXPECT_GE(c.covered, 0.9 * kReps);
  EXPECT_NEAR(c.mean, 2e-4, 3.0 * c.sd / std::sqrt(double(kReps)));
}

TEST(SubsetSimulation, BatchesAreDeterministicAndIndependentOfOrder) {
  const Margin g = [](const std::vector<double>& x) { return 3.0 - x[0]; };
  SubsetOptions o;
  o.seed = 77;
  const SubsetResult a = run(standard_normals(4), g, o), b = run(standard_normals(4), g, o, true);
  EXPECT_EQ(a.probability, b.probability);
  EXPECT_EQ(a.cov, b.cov);
  EXPECT_EQ(a.evaluations, b.evaluations);
  o.seed = 78;
  EXPECT_NE(run(standard_normals(4), g, o).probability, a.probability);
  // Batch shapes: level 0 is N points; later batches at most p0 N, one step of each chain.
  SubsetSimulation ss(standard_normals(4), SubsetOptions{});
  EXPECT_EQ(ss.batch().size(), 1000u);
  std::vector<double> m;
  for (const auto& p : ss.batch()) m.push_back(g(p.x));
  ss.submit(m);
  ASSERT_FALSE(ss.done());
  EXPECT_LE(ss.batch().size(), 100u);
  EXPECT_EQ(ss.batch().front().level, 1);
  EXPECT_EQ(ss.batch().front().step, 1);
  EXPECT_THROW(ss.submit({1.0}), std::invalid_argument);
  EXPECT_THROW(ss.result(), std::logic_error);
}

// Resume as docs/statistics.md section 7 describes: a first run stores (level, chain, step, u,
// margin) per point and stops after 5 batches; a new estimator with the same options hands out the
// same points, takes the stored margins back, and the run finishes with the estimate of an
// uninterrupted run.
TEST(SubsetSimulation, ResumesFromStoredRows) {
  const Margin g = [](const std::vector<double>& x) { return 3.5 - x[0] - 0.5 * x[1]; };
  SubsetOptions o;
  o.seed = 5;
  struct Row {
    int level, chain, step;
    std::vector<double> u;
    double margin;
  };
  std::vector<std::vector<Row>> stored;
  {
    SubsetSimulation first(standard_normals(3), o);
    for (int b = 0; b < 5 && !first.done(); ++b) {
      std::vector<Row> rows;
      std::vector<double> m;
      for (const auto& p : first.batch()) {
        m.push_back(g(p.x));
        rows.push_back({p.level, p.chain, p.step, p.u, m.back()});
      }
      first.submit(m);
      stored.push_back(rows);
    }
  }
  SubsetSimulation resumed(standard_normals(3), o);
  for (const auto& rows : stored) {
    ASSERT_EQ(resumed.batch().size(), rows.size());
    std::vector<double> m;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const SubsetPoint& p = resumed.batch()[k];
      ASSERT_EQ(p.level, rows[k].level);
      ASSERT_EQ(p.chain, rows[k].chain);
      ASSERT_EQ(p.step, rows[k].step);
      ASSERT_EQ(p.u, rows[k].u);
      m.push_back(rows[k].margin);  // not re-evaluated
    }
    resumed.submit(m);
  }
  while (!resumed.done()) {
    std::vector<double> m;
    for (const auto& p : resumed.batch()) m.push_back(g(p.x));
    resumed.submit(m);
  }
  const SubsetResult whole = run(standard_normals(3), g, o);
  EXPECT_EQ(resumed.result().probability, whole.probability);
  EXPECT_EQ(resumed.result().cov_upper, whole.cov_upper);
  EXPECT_EQ(resumed.result().evaluations, whole.evaluations);
}

// Three levels of p0 cannot resolve 1e-9: the cap is reported and the estimate is an upper-bounded 0
// or a small count, never a silent success.
TEST(SubsetSimulation, LevelCapIsReported) {
  SubsetOptions o;
  o.max_levels = 3;
  const SubsetResult r = run(standard_normals(2), [](const std::vector<double>& x) { return 6.0 - x[0]; }, o);
  EXPECT_TRUE(r.reached_max_levels);
  EXPECT_EQ(r.levels.size(), 3u);
  EXPECT_LE(r.probability, 1e-3);
  EXPECT_GT(r.high, r.probability);
}

TEST(SubsetSimulation, RejectsBadOptions) {
  SubsetOptions o;
  o.p0 = 0.3;  // 1/p0 not whole
  EXPECT_THROW(SubsetSimulation(standard_normals(1), o), std::invalid_argument);
  o.p0 = 0.1;
  o.samples_per_level = 1005;  // p0 N not whole
  EXPECT_THROW(SubsetSimulation(standard_normals(1), o), std::invalid_argument);
  EXPECT_THROW(SubsetSimulation({}, SubsetOptions{}), std::invalid_argument);
}

}  // namespace
