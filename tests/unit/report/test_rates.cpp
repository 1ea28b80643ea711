// report/rates: Wilson score intervals and the critical height, against values worked by hand.
#include "inpipe/report/rates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace inpipe::report {
namespace {

constexpr double z2 = kZ95 * kZ95;  // 3.841459

// docs/background.md, statistics: 900/1000 -> [0.880, 0.917].
// By hand: p = 0.9, z^2/n = 0.0038415, centre = 0.9019207 / 1.0038415 = 0.898469,
// half = 1.959964 / 1.0038415 * sqrt(0.00009 + 0.00000096) = 0.018621.
TEST(Wilson, NotesExample900Of1000) {
  const RateInterval r = wilson_interval(900, 1000);
  EXPECT_DOUBLE_EQ(r.rate, 0.9);
  EXPECT_NEAR(r.low, 0.898469 - 0.018621, 2e-6);
  EXPECT_NEAR(r.high, 0.898469 + 0.018621, 2e-6);
  EXPECT_NEAR(r.low, 0.880, 5e-4);
  EXPECT_NEAR(r.high, 0.917, 5e-4);
}

// 0 of n: p = 0 makes centre = half = (z^2/2n) / (1 + z^2/n), so low = 0 and high = z^2 / (n + z^2).
TEST(Wilson, NoSuccesses) {
  const RateInterval r = wilson_interval(0, 10);
  EXPECT_EQ(r.rate, 0.0);
  EXPECT_EQ(r.low, 0.0);
  EXPECT_NEAR(r.high, z2 / (10 + z2), 1e-12);
  EXPECT_NEAR(r.high, 0.27753, 1e-5);
  EXPECT_NEAR(wilson_interval(0, 1).high, 0.79345, 1e-5);
}

// n of n: the mirror image, low = n / (n + z^2), high = 1 exactly. docs/background.md, statistics: eight seeds that all pass
// only show a rate above ~0.68.
TEST(Wilson, AllSuccesses) {
  const RateInterval r = wilson_interval(10, 10);
  EXPECT_EQ(r.rate, 1.0);
  EXPECT_EQ(r.high, 1.0);
  EXPECT_NEAR(r.low, 10 / (10 + z2), 1e-12);
  EXPECT_NEAR(r.low, 0.72247, 1e-5);
  EXPECT_NEAR(wilson_interval(8, 8).low, 0.6756, 1e-4);
}

// Small n: 1 of 2. p = 0.5, z^2/n = 1.920730, denominator 2.920730, centre = 0.5 (symmetric),
// half = 1.959964 / 2.920730 * sqrt(0.125 + 3.841459 / 16) = 0.671053 * 0.604229 = 0.405470.
TEST(Wilson, SmallN) {
  const RateInterval r = wilson_interval(1, 2);
  EXPECT_DOUBLE_EQ(r.rate, 0.5);
  EXPECT_NEAR(r.low, 0.5 - 0.405470, 2e-6);
  EXPECT_NEAR(r.high, 0.5 + 0.405470, 2e-6);
  // 1 of 3: p = 1/3; centre = (1/3 + 0.640243) / 2.280486 = 0.426916,
  // half = 1.959964 / 2.280486 * sqrt(2/27 + 3.841459 / 36) = 0.859450 * 0.425184 = 0.365424.
  const RateInterval t = wilson_interval(1, 3);
  EXPECT_NEAR(t.low, 0.061492, 2e-6);
  EXPECT_NEAR(t.high, 0.792340, 2e-6);
}

TEST(Wilson, IntervalContainsTheRateAndNarrowsWithN) {
  for (int n : {1, 2, 5, 20, 100})
    for (int k = 0; k <= n; ++k) {
      const RateInterval r = wilson_interval(k, n);
      EXPECT_LE(r.low, r.rate);
      EXPECT_GE(r.high, r.rate);
      EXPECT_GE(r.low, 0.0);
      EXPECT_LE(r.high, 1.0);
    }
  EXPECT_LT(wilson_interval(50, 100).high - wilson_interval(50, 100).low,
            wilson_interval(5, 10).high - wilson_interval(5, 10).low);
}

TEST(Wilson, NoTrialsAndBadInput) {
  const RateInterval r = wilson_interval(0, 0);
  EXPECT_TRUE(std::isnan(r.rate));
  EXPECT_EQ(r.low, 0.0);
  EXPECT_EQ(r.high, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 2, 0.0), std::invalid_argument);
}

// Hand example: rates 1, 0.75, 0.25 at 2, 4, 6 mm fall through 0.5 between 4 and 6 mm, a quarter
// over a drop of a half: 4 + (0.75 - 0.5) / (0.75 - 0.25) * 2 = 5 mm.
TEST(CriticalHeight, InterpolatesTheCrossing) {
  const CriticalHeight c = critical_height({0.002, 0.004, 0.006}, {1.0, 0.75, 0.25});
  EXPECT_EQ(c.kind, CriticalHeight::Kind::within);
  EXPECT_NEAR(c.height_m, 0.005, 1e-15);
  // A rate exactly at the level is not below it: 0.5 at 2 mm, 0 at 4 mm -> 2 mm.
  EXPECT_NEAR(critical_height({0.002, 0.004}, {0.5, 0.0}).height_m, 0.002, 1e-15);
  // Another level: 0.9 between 1 (2 mm) and 0.75 (4 mm): 2 + 0.1 / 0.25 * 2 = 2.8 mm.
  EXPECT_NEAR(critical_height({0.002, 0.004, 0.006}, {1.0, 0.75, 0.25}, 0.9).height_m, 0.0028, 1e-15);
}

TEST(CriticalHeight, OutsideTheRangeAndNotMonotone) {
  const CriticalHeight below = critical_height({0.002, 0.004}, {0.25, 0.0});
  EXPECT_EQ(below.kind, CriticalHeight::Kind::below_range);
  EXPECT_EQ(below.height_m, 0.002);
  const CriticalHeight above = critical_height({0.002, 0.004}, {1.0, 0.5});
  EXPECT_EQ(above.kind, CriticalHeight::Kind::above_range);
  EXPECT_EQ(above.height_m, 0.004);
  // Not monotone: the first crossing counts (1 -> 0 between 2 and 4 mm: 3 mm).
  EXPECT_NEAR(critical_height({0.002, 0.004, 0.006}, {1.0, 0.0, 1.0}).height_m, 0.003, 1e-15);
  EXPECT_EQ(critical_height({}, {}).kind, CriticalHeight::Kind::none);
  EXPECT_THROW(critical_height({0.002, 0.004}, {1.0}), std::invalid_argument);
  EXPECT_THROW(critical_height({0.004, 0.002}, {1.0, 0.0}), std::invalid_argument);
}

}  // namespace
// Hand-worked: 4/4, 4/4, 3/4, 4/4 -> 2 mm (the clean run stops at the first lost trial, even if a
// higher height passes again); 3/4 first -> none; all pass -> the highest.
TEST(LargestHeight, IsTheTopOfTheCleanRunFromTheLowest) {
  EXPECT_EQ(largest_height_always_negotiated({0.001, 0.002, 0.003, 0.004}, {4, 4, 3, 4}, {4, 4, 4, 4}), 0.002);
  EXPECT_FALSE(largest_height_always_negotiated({0.001, 0.002}, {3, 4}, {4, 4}).has_value());
  EXPECT_EQ(largest_height_always_negotiated({0.01, 0.02, 0.03}, {8, 8, 8}, {8, 8, 8}), 0.03);
  EXPECT_FALSE(largest_height_always_negotiated({}, {}, {}).has_value());
  EXPECT_THROW(largest_height_always_negotiated({0.002, 0.001}, {1, 1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(largest_height_always_negotiated({0.001}, {5}, {4}), std::invalid_argument);
  EXPECT_THROW(largest_height_always_negotiated({0.001}, {0}, {0}), std::invalid_argument);
  EXPECT_THROW(largest_height_always_negotiated({0.001}, {1}, {1, 1}), std::invalid_argument);
}

}  // namespace inpipe::report
