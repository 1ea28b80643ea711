// The distribution functions against closed forms and published table values.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "inpipe/stats/distributions.hpp"

namespace {
using namespace inpipe::stats;

TEST(Distributions, NormalCdfMatchesTableValues) {
  // Phi(-3), Phi(-4), Phi(1.96): standard normal tables (Abramowitz & Stegun table 26.1 to the
  // digits given there; the tails as 0.5 erfc(|x| / sqrt 2)).
  EXPECT_NEAR(normal_cdf(-3.0), 1.3498980316300946e-3, 1e-17);
  EXPECT_NEAR(normal_cdf(-4.0), 3.16712418331199e-5, 1e-18);
  EXPECT_NEAR(normal_cdf(1.96), 0.9750021048517795, 1e-15);
  EXPECT_DOUBLE_EQ(normal_cdf(0.0), 0.5);
}

TEST(Distributions, NormalQuantileInvertsTheCdfToDoublePrecision) {
  EXPECT_NEAR(normal_quantile(0.975), kZ95, 1e-14);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  // Upper-tail x stop at 4: beyond it p = Phi(x) itself is rounded by more than the quantile's error.
  for (double x : {-8.0, -5.0, -3.0, -1.0, -0.1, 0.3, 2.0, 4.0}) {
    const double p = normal_cdf(x);
    EXPECT_NEAR(normal_quantile(p), x, 1e-12 * std::max(1.0, std::fabs(x))) << x;
  }
  EXPECT_TRUE(std::isinf(normal_quantile(0.0)) && normal_quantile(0.0) < 0.0);
  EXPECT_TRUE(std::isinf(normal_quantile(1.0)) && normal_quantile(1.0) > 0.0);
  EXPECT_THROW(normal_quantile(1.5), std::invalid_argument);
  EXPECT_THROW(normal_quantile(std::nan("")), std::invalid_argument);
}

// Student's t with odd dof has a closed-form CDF (theta = atan(t / sqrt(dof))):
// dof 3: 1/2 + (theta + sin cos) / pi; dof 9: 1/2 + (theta + sin cos (1 + 2/3 c^2 + 8/15 c^4 + 16/35 c^6)) / pi.
double t9_cdf(double t) {
  const double th = std::atan(t / 3.0), c = std::cos(th), s = std::sin(th);
  return 0.5 + (th + s * c * (1.0 + 2.0 / 3.0 * c * c + 8.0 / 15.0 * std::pow(c, 4) + 16.0 / 35.0 * std::pow(c, 6))) / M_PI;
}

TEST(Distributions, StudentTCdfMatchesClosedForms) {
  // dof 1 is Cauchy: 1/2 + atan(t)/pi; dof 2: 1/2 + t / (2 sqrt(2 + t^2)).
  for (double t : {-30.0, -2.0, -0.5, 0.0, 0.7, 3.0, 50.0}) {
    EXPECT_NEAR(student_t_cdf(t, 1.0), 0.5 + std::atan(t) / M_PI, 1e-13) << t;
    EXPECT_NEAR(student_t_cdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-13) << t;
    const double th = std::atan(t / std::sqrt(3.0));
    EXPECT_NEAR(student_t_cdf(t, 3.0), 0.5 + (th + std::sin(th) * std::cos(th)) / M_PI, 1e-13) << t;
    EXPECT_NEAR(student_t_cdf(t, 9.0), t9_cdf(t), 1e-13) << t;
  }
}

TEST(Distributions, StudentTQuantileMatchesClosedFormsAndTables) {
  // dof 1: tan(pi (p - 1/2)); dof 2: (2p - 1) / sqrt(2 p (1 - p)); dof 9: the root of t9_cdf.
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), std::tan(M_PI * 0.475), 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 2.0), 0.95 / std::sqrt(2.0 * 0.975 * 0.025), 1e-11);
  EXPECT_NEAR(t9_cdf(student_t_quantile(0.975, 9.0)), 0.975, 1e-15);
  // The two-sided 95 % critical values of any t table, to its 3 decimals: 2.776 (4), 2.262 (9), 2.042 (30).
  EXPECT_NEAR(student_t_quantile(0.975, 4.0), 2.776, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 9.0), 2.262, 5e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 30.0), 2.042, 5e-4);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.025, 9.0), -student_t_quantile(0.975, 9.0));
}

TEST(Distributions, BinomialCdfByHand) {
  // P(Bin(7, 1/2) <= 1) = (1 + 7) / 128; P(Bin(10, 0.3) <= 2) = 0.7^10 + 10 0.3 0.7^9 + 45 0.09 0.7^8.
  EXPECT_NEAR(binomial_cdf(1, 7, 0.5), 8.0 / 128.0, 1e-15);
  const double expect = std::pow(0.7, 10) + 10 * 0.3 * std::pow(0.7, 9) + 45 * 0.09 * std::pow(0.7, 8);
  EXPECT_NEAR(binomial_cdf(2, 10, 0.3), expect, 1e-14);
  EXPECT_EQ(binomial_cdf(-1, 7, 0.5), 0.0);
  EXPECT_EQ(binomial_cdf(7, 7, 0.5), 1.0);
}

}  // namespace
