// The Sobol' sequence against its defining properties: primitive polynomials, valid initial
// direction numbers, the recurrence by hand, one point per stratum in every dimension, and the
// (0, m, 2)-net property of its first two dimensions.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "inpipe/stats/sobol_sequence.hpp"

namespace {
using namespace inpipe::stats;

// The multiplicative order of x modulo a polynomial over GF(2) (bits: bit i = coefficient of x^i).
int order_of_x(unsigned poly, int degree) {
  unsigned r = 1;
  for (int n = 1; n <= (1 << degree); ++n) {
    r <<= 1;
    if (r >> degree & 1u) r ^= poly;
    if (r == 1) return n;
  }
  return 0;
}

TEST(SobolSequence, PolynomialsArePrimitiveAndDirectionsValid) {
  std::set<unsigned> seen;
  for (int d = 2; d <= kSobolMaxDimension; ++d) {
    const SobolDirection& dir = sobol_direction(d);
    const unsigned poly = (1u << dir.degree) | (dir.coefficients << 1) | 1u;
    // Primitive of degree s: x has order 2^s - 1 (the polynomial is then irreducible too).
    EXPECT_EQ(order_of_x(poly, dir.degree), (1 << dir.degree) - 1) << "dimension " << d;
    EXPECT_TRUE(seen.insert(poly).second) << "dimension " << d << " repeats a polynomial";
    ASSERT_EQ(int(dir.m.size()), dir.degree);
    for (int k = 1; k <= dir.degree; ++k) {
      EXPECT_EQ(dir.m[k - 1] % 2, 1u) << d;          // odd
      EXPECT_LT(dir.m[k - 1], 1u << k) << d;        // below 2^k
    }
  }
  EXPECT_THROW(sobol_direction(26), std::invalid_argument);
}

TEST(SobolSequence, FirstPointsAndRecurrenceByHand) {
  const double u = 0x1.0p-52;
  // Dimension 1 (van der Corput), natural order: 1/2, 1/4, 3/4; dimension 2 (x + 1, m = 1):
  // v = 1/2, 3/4, so points 1, 2, 3 are 1/2, 3/4, 1/4.
  EXPECT_EQ(sobol_integer(1, 1) * u, 0.5);
  EXPECT_EQ(sobol_integer(2, 1) * u, 0.25);
  EXPECT_EQ(sobol_integer(3, 1) * u, 0.75);
  EXPECT_EQ(sobol_integer(1, 2) * u, 0.5);
  EXPECT_EQ(sobol_integer(2, 2) * u, 0.75);
  EXPECT_EQ(sobol_integer(3, 2) * u, 0.25);
  // Dimension 3 (x^2 + x + 1, m = 1, 3): m_3 = 2*3 ^ 4*1 ^ 1 = 3, m_4 = 2*3 ^ 4*3 ^ 3 = 9, so
  // v = 1/2, 3/4, 3/8, 9/16 are points 1, 2, 4, 8.
  EXPECT_EQ(sobol_integer(1, 3) * u, 0.5);
  EXPECT_EQ(sobol_integer(2, 3) * u, 0.75);
  EXPECT_EQ(sobol_integer(4, 3) * u, 3.0 / 8.0);
  EXPECT_EQ(sobol_integer(8, 3) * u, 9.0 / 16.0);
  EXPECT_EQ(sobol_integer(0, 7), 0u);
  EXPECT_THROW(sobol_integer(1, 0), std::invalid_argument);
  const double x = sobol_unit(0, 1, 0);
  EXPECT_GT(x, 0.0);
  EXPECT_LT(x, 1.0);
}

// Any 2^m consecutive-from-zero points put exactly one point in each interval [q, q + 1) / 2^m of
// every dimension, with or without a digital shift.
TEST(SobolSequence, OnePointPerStratumInEveryDimension) {
  for (int d = 1; d <= kSobolMaxDimension; ++d)
    for (int m : {1, 4, 10}) {
      std::set<std::uint64_t> strata;
      for (std::uint64_t i = 0; i < (1u << m); ++i)
        strata.insert((sobol_integer(i, d) ^ 0x5A5A5A5A5A5Aull) >> (kSobolBits - m));
      EXPECT_EQ(strata.size(), std::size_t(1) << m) << "dimension " << d << " m " << m;
    }
}

// Dimensions 1 and 2 form a (0, m, 2)-net: the first 2^m points put exactly one point in every box
// of 2^a x 2^(m-a) equal intervals.
TEST(SobolSequence, FirstTwoDimensionsAreAZeroNet) {
  const int m = 8;
  for (int a = 0; a <= m; ++a) {
    std::set<std::uint64_t> boxes;
    for (std::uint64_t i = 0; i < (1u << m); ++i) {
      const std::uint64_t x = sobol_integer(i, 1) >> (kSobolBits - a);
      const std::uint64_t y = sobol_integer(i, 2) >> (kSobolBits - (m - a));
      boxes.insert((x << (m - a)) | y);
    }
    EXPECT_EQ(boxes.size(), std::size_t(1) << m) << "a " << a;
  }
}

}  // namespace
