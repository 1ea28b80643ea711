// Paired comparisons against hand-worked tables and samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "inpipe/stats/paired.hpp"

namespace {
using namespace inpipe::stats;

TEST(Paired, CountPairsByHand) {
  const PairedCounts c = count_pairs({true, true, false, false, true}, {true, false, true, false, false});
  EXPECT_EQ(c.both, 1);
  EXPECT_EQ(c.only_a, 2);
  EXPECT_EQ(c.only_b, 1);
  EXPECT_EQ(c.neither, 1);
  EXPECT_THROW(count_pairs({true}, {}), std::invalid_argument);
}

// 20 seeds: both 8, only A 5, only B 1, neither 6. Rates 13/20 = 0.65 and 9/20 = 0.45, D = 0.2.
// Wilson 13/20 [0.43285, 0.81881], 9/20 [0.25820, 0.65791]; phi = (8*6 - 5*1) / sqrt(13*7*9*11)
// = 43 / 94.916 = 0.45303.
// below = sqrt(0.21715^2 - 2 phi 0.21715 * 0.20791 + 0.20791^2) = sqrt(0.049474) = 0.22243
// above = sqrt(0.16881^2 - 2 phi 0.16881 * 0.19180 + 0.19180^2) = sqrt(0.035948) = 0.18960
// -> [-0.02243, 0.38960]. McNemar: 5 of 6 discordant pairs favour A, P(X <= 1 | Bin(6, 1/2)) = 7/64,
// p = 14/64 = 0.21875.
TEST(Paired, NewcombeAndMcNemarByHand) {
  const PairedRateDifference r = paired_rate_difference({8, 5, 1, 6});
  EXPECT_EQ(r.pairs, 20);
  EXPECT_DOUBLE_EQ(r.rate_a, 0.65);
  EXPECT_DOUBLE_EQ(r.rate_b, 0.45);
  EXPECT_NEAR(r.difference, 0.2, 1e-15);
  EXPECT_NEAR(r.phi, 0.45303, 1e-5);
  EXPECT_NEAR(r.low, -0.02243, 1e-5);
  EXPECT_NEAR(r.high, 0.38960, 1e-5);
  EXPECT_NEAR(r.mcnemar_p, 14.0 / 64.0, 1e-15);
}

// Pairing matters: the same marginal rates (0.65, 0.45) with concordance removed (both 4, only A 9,
// only B 5, neither 2) give phi < 0 and a wider interval than the correlated table above.
TEST(Paired, PositiveCorrelationNarrowsTheInterval) {
  const PairedRateDifference corr = paired_rate_difference({8, 5, 1, 6});
  const PairedRateDifference anti = paired_rate_difference({4, 9, 5, 2});
  EXPECT_DOUBLE_EQ(anti.rate_a, 0.65);
  EXPECT_DOUBLE_EQ(anti.rate_b, 0.45);
  EXPECT_LT(anti.phi, 0.0);
  EXPECT_GT(anti.high - anti.low, corr.high - corr.low);
}

TEST(Paired, EdgeTables) {
  // No discordant pairs, both rates 10/10: margins 0 -> phi 0, and each side of the interval is the
  // Wilson distance of 10/10 below 1, 1 - 0.72247 = 0.27753 (from the other rate's band): -/+ 0.27753.
  const PairedRateDifference same = paired_rate_difference({10, 0, 0, 0});
  EXPECT_EQ(same.difference, 0.0);
  EXPECT_EQ(same.mcnemar_p, 1.0);
  EXPECT_EQ(same.phi, 0.0);
  EXPECT_NEAR(same.low, -0.27753, 1e-5);
  EXPECT_NEAR(same.high, 0.27753, 1e-5);
  // All A, never B: D = 1, interval inside [-1, 1]; McNemar 2 * 2^-10.
  const PairedRateDifference all = paired_rate_difference({0, 10, 0, 0});
  EXPECT_DOUBLE_EQ(all.difference, 1.0);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_GT(all.low, 0.0);
  EXPECT_NEAR(all.mcnemar_p, 2.0 / 1024.0, 1e-15);
  // No discordant pair at rates 1/2: the table's phi is 1, which would make the interval the point
  // 0; phi = 0 is used, so each side is sqrt(2) times the Wilson half-width of 1 of 2 (0.405469):
  // -/+ 0.573419; of 5 of 10 (half-width 0.263407): -/+ 0.372514.
  const PairedRateDifference tied = paired_rate_difference({1, 0, 0, 1});
  EXPECT_EQ(tied.phi, 0.0);
  EXPECT_NEAR(tied.low, -0.573419, 1e-6);
  EXPECT_NEAR(tied.high, 0.573419, 1e-6);
  const PairedRateDifference tied10 = paired_rate_difference({5, 0, 0, 5});
  EXPECT_NEAR(tied10.low, -0.372514, 1e-6);
  EXPECT_NEAR(tied10.high, 0.372514, 1e-6);
  EXPECT_THROW(paired_rate_difference({0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(paired_rate_difference({-1, 2, 0, 0}), std::invalid_argument);
}

// Differences 1.2 0.8 -0.3 1.5 0.9 0.4 1.1 0.2 0.7 1.0: mean 0.75, sum of squared deviations 2.505,
// sd sqrt(2.505 / 9) = 0.52757, se 0.16683, t_{0.975, 9} = 2.26216 -> 0.75 -/+ 0.37740.
TEST(Paired, PairedTByHand) {
  const std::vector<double> d = {1.2, 0.8, -0.3, 1.5, 0.9, 0.4, 1.1, 0.2, 0.7, 1.0};
  std::vector<double> b(d.size(), 3.0), a(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) a[i] = b[i] + d[i];
  const PairedMeanDifference r = paired_t_interval(a, b);
  EXPECT_EQ(r.pairs, 10);
  EXPECT_NEAR(r.mean, 0.75, 1e-12);
  EXPECT_NEAR(r.sd, 0.527573, 1e-6);
  EXPECT_NEAR(r.low, 0.75 - 0.37740, 1e-5);
  EXPECT_NEAR(r.high, 0.75 + 0.37740, 1e-5);
  EXPECT_THROW(paired_t_interval({1.0}, {0.0}), std::invalid_argument);
}

// The same differences sorted: -0.3 0.2 0.4 0.7 0.8 0.9 1.0 1.1 1.2 1.5; median 0.85.
// P(Bin(10, 1/2) <= 1) = 11/1024 (2x = 0.0215 <= 0.05), P(<= 2) = 56/1024 (2x = 0.109 > 0.05):
// k = 2, interval [d_(2), d_(9)] = [0.2, 1.2], coverage 1 - 22/1024.
TEST(Paired, SignIntervalByHand) {
  const std::vector<double> a = {1.2, 0.8, -0.3, 1.5, 0.9, 0.4, 1.1, 0.2, 0.7, 1.0};
  const PairedMedianDifference r = paired_sign_interval(a, std::vector<double>(a.size(), 0.0));
  EXPECT_NEAR(r.median, 0.85, 1e-15);
  ASSERT_TRUE(r.bracketed);
  EXPECT_EQ(r.k, 2);
  EXPECT_DOUBLE_EQ(r.low, 0.2);
  EXPECT_DOUBLE_EQ(r.high, 1.2);
  EXPECT_NEAR(r.coverage, 1.0 - 22.0 / 1024.0, 1e-15);
  // Five pairs: even [d_(1), d_(5)] misses with 2/32 = 0.0625 > 0.05, so nothing brackets at 95 %.
  const PairedMedianDifference few = paired_sign_interval({1, 2, 3, 4, 5}, {0, 0, 0, 0, 0});
  EXPECT_FALSE(few.bracketed);
  EXPECT_DOUBLE_EQ(few.median, 3.0);
}

// The interval's exact coverage, by enumerating every 2 x 2 table of n pairs with its multinomial
// probability under cell probabilities (both, only A, only B, neither) and summing over the tables
// whose interval holds the true difference P(only A) - P(only B). Newcombe reports method 10 close
// to nominal; here it must be between 0.92 and 0.99 at four settings (figures in docs/statistics.md).
double exact_coverage(int n, const double cell[4]) {
  const double truth = cell[1] - cell[2];
  double covered = 0.0;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c) {
        const int k[4] = {a, b, c, n - a - b - c};
        double logp = std::lgamma(n + 1.0);
        for (int q = 0; q < 4; ++q) logp += k[q] * std::log(cell[q]) - std::lgamma(k[q] + 1.0);
        const PairedRateDifference r = paired_rate_difference({k[0], k[1], k[2], k[3]});
        if (r.low <= truth && truth <= r.high) covered += std::exp(logp);
      }
  return covered;
}

TEST(Paired, NewcombeExactCoverageNearNominal) {
  const struct {
    int n;
    double cell[4];
  } cases[] = {{20, {0.4, 0.2, 0.1, 0.3}}, {30, {0.6, 0.1, 0.1, 0.2}}, {50, {0.7, 0.15, 0.05, 0.1}}, {20, {0.8, 0.1, 0.05, 0.05}}};
  for (const auto& c : cases) {
    const double cov = exact_coverage(c.n, c.cell);
    std::printf("newcombe n %d cells %.2f %.2f %.2f %.2f: exact coverage %.4f\n", c.n, c.cell[0], c.cell[1], c.cell[2],
                c.cell[3], cov);
    EXPECT_GE(cov, 0.92);
    EXPECT_LE(cov, 0.99);
  }
}

}  // namespace
