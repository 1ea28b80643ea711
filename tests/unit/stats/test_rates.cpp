// Wilson intervals and critical heights with intervals against hand-worked rate curves.
#include <gtest/gtest.h>

#include <stdexcept>

#include "inpipe/stats/rates.hpp"

namespace {
using namespace inpipe::stats;
using Kind = Crossing::Kind;

TEST(Rates, WilsonByHand) {
  // 8 of 10, z = 1.96: centre (0.8 + 0.19208) / 1.38415 = 0.71679, half-width
  // 1.95996 / 1.38415 * sqrt(0.016 + 0.0096037) = 0.22663 -> [0.49016, 0.94332].
  const RateInterval r = wilson_interval(8, 10);
  EXPECT_DOUBLE_EQ(r.rate, 0.8);
  EXPECT_NEAR(r.low, 0.49016, 1e-5);
  EXPECT_NEAR(r.high, 0.94332, 1e-5);
  EXPECT_EQ(wilson_interval(0, 10).low, 0.0);
  EXPECT_EQ(wilson_interval(10, 10).high, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

// Heights 2, 4, 6, 8 mm, 10 trials each, negotiated 10, 8, 3, 0. Wilson bands by hand:
//   10/10 [0.72247, 1], 8/10 [0.49016, 0.94332], 3/10 [0.10779, 0.60322], 0/10 [0, 0.27753].
// Rate 1, 0.8, 0.3, 0 crosses 0.5 between 4 and 6 mm: 4 + (0.8 - 0.5) / (0.8 - 0.3) * 2 = 5.2 mm.
// Lower edge crosses between 2 and 4: 2 + 0.22247 / (0.72247 - 0.49016) * 2 = 3.9153 mm.
// Upper edge crosses between 6 and 8: 6 + 0.10322 / (0.60322 - 0.27753) * 2 = 6.6339 mm.
TEST(Rates, CriticalHeightIntervalByHand) {
  const auto c = critical_height_interval({0.002, 0.004, 0.006, 0.008}, {10, 8, 3, 0}, {10, 10, 10, 10});
  ASSERT_EQ(c.estimate.kind, Kind::within);
  ASSERT_EQ(c.from_low_edge.kind, Kind::within);
  ASSERT_EQ(c.from_high_edge.kind, Kind::within);
  EXPECT_NEAR(c.estimate.height_m, 0.0052, 1e-12);
  EXPECT_NEAR(c.from_low_edge.height_m, 0.0039153, 2e-7);
  EXPECT_NEAR(c.from_high_edge.height_m, 0.0066339, 2e-7);
  EXPECT_LT(c.from_low_edge.height_m, c.estimate.height_m);
  EXPECT_GT(c.from_high_edge.height_m, c.estimate.height_m);
  ASSERT_EQ(c.band.size(), 4u);
  EXPECT_NEAR(c.band[2].high, 0.60322, 1e-5);
}

// Two trials per height, 2, 1, 0 negotiated at 1, 2, 3 mm: the rate 1, 0.5, 0 first falls below 0.5
// at 3 mm, from exactly 0.5 at 2 mm, so the estimate is 2 mm. 2/2 has a Wilson lower edge of
// 0.34238 < 0.5: the lower end is not bracketed (below the lowest height). The upper edge
// 1, 0.90547, 0.65762 never falls below 0.5: the upper end is not bracketed (above the highest).
TEST(Rates, CriticalHeightNotBracketedStates) {
  const auto c = critical_height_interval({0.001, 0.002, 0.003}, {2, 1, 0}, {2, 2, 2});
  EXPECT_EQ(c.estimate.kind, Kind::within);
  EXPECT_NEAR(c.estimate.height_m, 0.002, 1e-15);
  EXPECT_EQ(c.from_low_edge.kind, Kind::below_lowest);
  EXPECT_DOUBLE_EQ(c.from_low_edge.height_m, 0.001);
  EXPECT_EQ(c.from_high_edge.kind, Kind::above_highest);
  EXPECT_DOUBLE_EQ(c.from_high_edge.height_m, 0.003);
  EXPECT_NEAR(c.band[2].high, 0.65762, 1e-5);
  EXPECT_STREQ(to_string(c.from_low_edge.kind), "below_lowest");
}

TEST(Rates, CriticalHeightAllNegotiatedAndEmpty) {
  const auto all = critical_height_interval({0.002, 0.004}, {20, 20}, {20, 20});
  EXPECT_EQ(all.estimate.kind, Kind::above_highest);
  EXPECT_EQ(all.from_low_edge.kind, Kind::above_highest);  // 20/20 lower edge 0.83887 > 0.5
  const auto none = critical_height_interval({}, {}, {});
  EXPECT_EQ(none.estimate.kind, Kind::none);
}

TEST(Rates, CriticalHeightRejectsBadInput) {
  EXPECT_THROW(critical_height_interval({0.002, 0.001}, {1, 1}, {2, 2}), std::invalid_argument);
  EXPECT_THROW(critical_height_interval({0.001}, {1, 1}, {2, 2}), std::invalid_argument);
  EXPECT_THROW(critical_height_interval({0.001}, {3}, {2}), std::invalid_argument);
  EXPECT_THROW(critical_height_interval({0.001}, {0}, {0}), std::invalid_argument);
}

}  // namespace
