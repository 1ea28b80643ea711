// Sobol and Morris designs against analytic indices (a linear function, the Ishigami function) and
// a brute-force enumeration of the Morris design's elementary-effect distribution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "inpipe/stats/distributions.hpp"
#include "inpipe/stats/sensitivity.hpp"

namespace {
using namespace inpipe::stats;

// Ishigami & Homma (1990): f = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i uniform on [-pi, pi].
constexpr double kA = 7.0, kB = 0.1;
double ishigami(const std::vector<double>& x) {
  return std::sin(x[0]) + kA * std::sin(x[1]) * std::sin(x[1]) + kB * std::pow(x[2], 4) * std::sin(x[0]);
}
std::vector<UncertainParameter> ishigami_params() {
  return {uniform_parameter("x1", -M_PI, M_PI), uniform_parameter("x2", -M_PI, M_PI),
          uniform_parameter("x3", -M_PI, M_PI)};
}
// Its analytic variances: V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V3 = 0, V13 = 8 b^2 pi^8 / 225,
// V = V1 + V2 + V13; total indices ST1 = (V1 + V13) / V, ST2 = V2 / V, ST3 = V13 / V.
struct Analytic {
  double s[3], st[3];
};
Analytic ishigami_analytic() {
  const double pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
  const double v1 = 0.5 * std::pow(1.0 + kB * pi4 / 5.0, 2), v2 = kA * kA / 8.0, v13 = 8.0 * kB * kB * pi8 / 225.0;
  const double v = v1 + v2 + v13;
  return {{v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}};
}

std::vector<double> evaluate(const SobolDesign& d, double (*f)(const std::vector<double>&)) {
  std::vector<double> y(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) y[i] = f(d.point(i));
  return y;
}

TEST(Parameters, InverseCdfsByHand) {
  const auto u = uniform_parameter("u", 2.0, 6.0);
  EXPECT_DOUBLE_EQ(u.inverse_cdf(0.25), 3.0);
  const auto n = truncated_normal_parameter("n", 1.0, 0.5, 0.0, 2.0);
  EXPECT_NEAR(n.inverse_cdf(0.5), 1.0, 1e-15);  // symmetric truncation keeps the median
  EXPECT_NEAR(n.inverse_cdf(0.0), 0.0, 1e-12);
  EXPECT_NEAR(n.inverse_cdf(1.0), 2.0, 1e-12);
  // Truncated to [0, 2] = mean -/+ 2 sd: mass Phi(2) - Phi(-2) = 0.95450; u = 0.5 + 0.68269 / 2 / 0.95450
  // puts Phi(z) - 1/2 = 0.68269 / 2, i.e. z = 1: value mean + sd.
  const double mass = normal_cdf(2.0) - normal_cdf(-2.0);
  EXPECT_NEAR(n.inverse_cdf(0.5 + (normal_cdf(1.0) - 0.5) / mass), 1.5, 1e-12);
  const auto c = choice_parameter("c", {10.0, 20.0, 30.0});
  EXPECT_EQ(c.inverse_cdf(0.0), 10.0);
  EXPECT_EQ(c.inverse_cdf(0.34), 20.0);
  EXPECT_EQ(c.inverse_cdf(1.0), 30.0);
  EXPECT_THROW(uniform_parameter("u", 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(truncated_normal_parameter("n", 0.0, 0.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(choice_parameter("c", {}), std::invalid_argument);
}

TEST(Sobol, DesignIsEnumerableByIndex) {
  const SobolDesign d(ishigami_params(), 16, 3, 42), same(ishigami_params(), 16, 3, 42), other(ishigami_params(), 16, 3, 43);
  ASSERT_EQ(d.size(), 3u * 16u * 5u);
  // Point i is the same computed alone, in reverse order, or by another design object of the seed.
  for (std::size_t i = d.size(); i-- > 0;) EXPECT_EQ(d.unit_point(i), same.unit_point(i));
  EXPECT_NE(d.unit_point(7), other.unit_point(7));
  // Replicate 2, row 5: A, B and AB^(p) = A with column p from B.
  const std::size_t row = (2 * 16 + 5) * 5;
  const auto a = d.unit_point(row), b = d.unit_point(row + 1);
  for (int p = 0; p < 3; ++p) {
    const auto ab = d.unit_point(row + 2 + p);
    for (int q = 0; q < 3; ++q) EXPECT_EQ(ab[q], q == p ? b[q] : a[q]);
    const auto w = d.where(row + 2 + p);
    EXPECT_EQ(w.replicate, 2);
    EXPECT_EQ(w.row, 5);
    EXPECT_EQ(w.matrix, SobolDesign::Matrix::AB);
    EXPECT_EQ(w.parameter, p);
  }
  // Run seeds: A and every AB^(p) of a row share one, B has its own, other rows differ.
  for (int p = 0; p < 3; ++p) EXPECT_EQ(d.run_seed(row + 2 + p), d.run_seed(row));
  EXPECT_NE(d.run_seed(row + 1), d.run_seed(row));
  EXPECT_NE(d.run_seed(row + 5), d.run_seed(row));
  EXPECT_THROW(d.where(d.size()), std::out_of_range);
  EXPECT_THROW(SobolDesign(ishigami_params(), 1, 1, 1), std::invalid_argument);
}

// f = x1 + 2 x2 + 3 x3, x1, x2 uniform on [0, 1], x3 on [0, 2]: V_p = c_p^2 w_p^2 / 12 = 1/12, 4/12,
// 36/12, so S = ST = 1/41, 4/41, 36/41 (no interactions).
double linear(const std::vector<double>& x) { return x[0] + 2.0 * x[1] + 3.0 * x[2]; }
std::vector<UncertainParameter> linear_params() {
  return {uniform_parameter("x1", 0.0, 1.0), uniform_parameter("x2", 0.0, 1.0), uniform_parameter("x3", 0.0, 2.0)};
}

TEST(Sobol, LinearFunctionWithinTolerance) {
  const SobolDesign d(linear_params(), 2000, 8, 7);
  const SobolIndices s = d.analyse(evaluate(d, linear));
  const double expect[3] = {1.0 / 41, 4.0 / 41, 36.0 / 41};
  for (int p = 0; p < 3; ++p) {
    std::printf("linear p%d: S %.4f [%.4f, %.4f]  ST %.4f [%.4f, %.4f]  analytic %.4f\n", p + 1, s.first[p],
                s.first_low[p], s.first_high[p], s.total[p], s.total_low[p], s.total_high[p], expect[p]);
    EXPECT_NEAR(s.first[p], expect[p], 0.02);
    EXPECT_NEAR(s.total[p], expect[p], 0.01);
  }
  EXPECT_NEAR(s.variance, 41.0 / 12.0, 0.1);
}

// The stated check (docs/statistics.md): N = 4000 base rows x R = 10 replicates (200 000
// evaluations), every index within 0.02 of its analytic value.
TEST(Sobol, IshigamiWithinTolerance) {
  const SobolDesign d(ishigami_params(), 4000, 10, 2024);
  const SobolIndices s = d.analyse(evaluate(d, ishigami));
  const Analytic a = ishigami_analytic();
  for (int p = 0; p < 3; ++p) {
    std::printf("ishigami x%d: S %.4f [%.4f, %.4f] (analytic %.4f)  ST %.4f [%.4f, %.4f] (analytic %.4f)\n", p + 1,
                s.first[p], s.first_low[p], s.first_high[p], a.s[p], s.total[p], s.total_low[p], s.total_high[p],
                a.st[p]);
    EXPECT_NEAR(s.first[p], a.s[p], 0.02);
    EXPECT_NEAR(s.total[p], a.st[p], 0.02);
  }
  const double v = 0.5 * std::pow(1.0 + kB * std::pow(M_PI, 4) / 5.0, 2) + kA * kA / 8.0 +
                   8.0 * kB * kB * std::pow(M_PI, 8) / 225.0;
  EXPECT_NEAR(s.variance, v, 0.03 * v);
}

// The replicate intervals are honest: over 20 study seeds at N = 500, R = 8, the 95 % intervals of
// the six Ishigami indices (120 intervals) cover the analytic values at least 85 % of the time.
TEST(Sobol, IshigamiReplicateIntervalsCover) {
  const Analytic a = ishigami_analytic();
  int covered = 0, total = 0;
  double width = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SobolDesign d(ishigami_params(), 500, 8, seed);
    const SobolIndices s = d.analyse(evaluate(d, ishigami));
    for (int p = 0; p < 3; ++p) {
      covered += s.first_low[p] <= a.s[p] && a.s[p] <= s.first_high[p];
      covered += s.total_low[p] <= a.st[p] && a.st[p] <= s.total_high[p];
      width += (s.first_high[p] - s.first_low[p] + s.total_high[p] - s.total_low[p]) / 120.0;
      total += 2;
    }
  }
  std::printf("ishigami replicate intervals: %d of %d cover, mean width %.4f\n", covered, total, width);
  EXPECT_GE(covered, 0.85 * total);
}

// The same Ishigami check with the digitally shifted Sobol' sequence at N = 4096, R = 10: every index
// within 0.002 of its analytic value (a tenth of the pseudo-random design's tolerance).
TEST(Sobol, IshigamiWithTheSobolSequence) {
  const SobolDesign d(ishigami_params(), 4096, 10, 2024, SobolDesign::Sampling::sobol_sequence);
  const SobolIndices s = d.analyse(evaluate(d, ishigami));
  const Analytic a = ishigami_analytic();
  for (int p = 0; p < 3; ++p) {
    std::printf("ishigami sobol-sequence x%d: S %.4f [%.4f, %.4f] (analytic %.4f)  ST %.4f [%.4f, %.4f] (analytic %.4f)\n",
                p + 1, s.first[p], s.first_low[p], s.first_high[p], a.s[p], s.total[p], s.total_low[p],
                s.total_high[p], a.st[p]);
    EXPECT_NEAR(s.first[p], a.s[p], 0.002);
    EXPECT_NEAR(s.total[p], a.st[p], 0.002);
  }
  EXPECT_THROW(SobolDesign(std::vector<UncertainParameter>(13, uniform_parameter("x", 0, 1)), 8, 1, 1,
                           SobolDesign::Sampling::sobol_sequence),
               std::invalid_argument);
}

// Replicates of the shifted sequence are independent designs: their intervals cover as those of
// the pseudo-random design do (20 seeds, N = 512, R = 8, at least 85 % of 120).
TEST(Sobol, SobolSequenceReplicateIntervalsCover) {
  const Analytic a = ishigami_analytic();
  int covered = 0, total = 0;
  double width = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SobolDesign d(ishigami_params(), 512, 8, seed, SobolDesign::Sampling::sobol_sequence);
    const SobolIndices s = d.analyse(evaluate(d, ishigami));
    for (int p = 0; p < 3; ++p) {
      covered += s.first_low[p] <= a.s[p] && a.s[p] <= s.first_high[p];
      covered += s.total_low[p] <= a.st[p] && a.st[p] <= s.total_high[p];
      width += (s.first_high[p] - s.first_low[p] + s.total_high[p] - s.total_low[p]) / 120.0;
      total += 2;
    }
  }
  std::printf("ishigami sobol-sequence replicate intervals: %d of %d cover, mean width %.4f\n", covered, total, width);
  EXPECT_GE(covered, 0.85 * total);
}

TEST(Morris, DesignIsAOneAtATimeGrid) {
  const MorrisDesign d(ishigami_params(), 5, 4, 9);
  ASSERT_EQ(d.size(), 20u);
  EXPECT_DOUBLE_EQ(d.delta(), 2.0 / 3.0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto u = d.unit_point(i);
    for (double x : u) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
      EXPECT_NEAR(x * 3.0, std::round(x * 3.0), 1e-15);  // a level of {0, 1/3, 2/3, 1}
    }
    const auto s = d.step(i);
    EXPECT_EQ(d.run_seed(i), d.run_seed(i - s.step));  // one noise seed per trajectory
    if (s.step == 0) continue;
    const auto prev = d.unit_point(i - 1);
    for (int q = 0; q < 3; ++q)
      EXPECT_NEAR(u[q] - prev[q], q == s.parameter ? s.direction * 2.0 / 3.0 : 0.0, 1e-15);
  }
  EXPECT_NE(d.run_seed(0), d.run_seed(4));
  // Each trajectory moves every parameter exactly once.
  for (int t = 0; t < 5; ++t) {
    int moved[3] = {0, 0, 0};
    for (int s = 1; s <= 3; ++s) ++moved[d.step(t * 4 + s).parameter];
    EXPECT_EQ(moved[0] + moved[1] * 10 + moved[2] * 100, 111);
  }
  EXPECT_THROW(MorrisDesign(ishigami_params(), 5, 3, 1), std::invalid_argument);
}

// Linear: every elementary effect is c_p times the parameter's range: 1, 2, 6 exactly; sigma 0.
TEST(Morris, LinearFunctionExact) {
  const MorrisDesign d(linear_params(), 20, 4, 3);
  std::vector<double> y(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) y[i] = linear(d.point(i));
  const MorrisIndices m = d.analyse(y);
  const double expect[3] = {1.0, 2.0, 6.0};
  for (int p = 0; p < 3; ++p) {
    EXPECT_NEAR(m.mu[p], expect[p], 1e-12);
    EXPECT_NEAR(m.mu_star[p], expect[p], 1e-12);
    EXPECT_NEAR(m.sigma[p], 0.0, 1e-12);
  }
}

// Ishigami, p = 4 levels: in this design the parameter that moves steps between levels (0, 2/3) or
// (1/3, 1) with equal probability while each other parameter sits on any of the 4 levels with equal
// probability, independently. Enumerating those 2 x 16 cases gives the exact mean of |EE|, the mean
// and the standard deviation of EE; the sampled mu*, mu, sigma over 4000 trajectories must be
// within 4 standard errors (mu*, mu) and 5 % (sigma) of them.
TEST(Morris, IshigamiMatchesTheEnumeratedDesign) {
  const int r = 4000;
  const MorrisDesign d(ishigami_params(), r, 4, 11);
  std::vector<double> y(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) y[i] = ishigami(d.point(i));
  const MorrisIndices m = d.analyse(y);
  const double lv[4] = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  auto x_of = [](double u) { return -M_PI + 2.0 * M_PI * u; };
  for (int p = 0; p < 3; ++p) {
    double sum = 0.0, sum_abs = 0.0, sum2 = 0.0;
    int cases = 0;
    for (int lo = 0; lo < 2; ++lo)
      for (int o1 = 0; o1 < 4; ++o1)
        for (int o2 = 0; o2 < 4; ++o2) {
          std::vector<double> u(3);
          int o[2] = {o1, o2}, n = 0;
          for (int q = 0; q < 3; ++q) u[q] = q == p ? lv[lo] : lv[o[n++]];
          std::vector<double> x0 = {x_of(u[0]), x_of(u[1]), x_of(u[2])}, x1 = x0;
          x1[p] = x_of(lv[lo + 2]);
          const double ee = (ishigami(x1) - ishigami(x0)) / (2.0 / 3.0);
          sum += ee;
          sum2 += ee * ee;
          sum_abs += std::fabs(ee);
          ++cases;
        }
    const double mean = sum / cases, mean_abs = sum_abs / cases;
    // |EE|^2 = EE^2; x2's |EE| is the same in every case (sd 0).
    const double sd = std::sqrt(sum2 / cases - mean * mean);
    const double sd_abs = std::sqrt(std::max(0.0, sum2 / cases - mean_abs * mean_abs));
    std::printf("morris x%d: mu* %.3f (exact %.3f)  mu %.3f (exact %.3f)  sigma %.3f (exact %.3f)\n", p + 1,
                m.mu_star[p], mean_abs, m.mu[p], mean, m.sigma[p], sd);
    EXPECT_NEAR(m.mu_star[p], mean_abs, 4.0 * sd_abs / std::sqrt(double(r)) + 1e-9);
    EXPECT_NEAR(m.mu[p], mean, 4.0 * sd / std::sqrt(double(r)) + 1e-9);
    EXPECT_NEAR(m.sigma[p], sd, 0.05 * sd + 1e-12);
  }
}

}  // namespace
