#pragma once
// Paired comparisons on common random numbers (docs/statistics.md, "Paired comparisons"): two
// modes or designs run on the same seeds, trial i of A and trial i of B sharing seed i, so each
// seed is one pair. Binary outcomes: the difference of success rates with Newcombe's hybrid score
// interval for paired data (his method 10) and the exact McNemar test. Continuous margins: the
// paired t interval of the mean difference and the distribution-free sign interval of the median
// difference.
#include <vector>

#include "inpipe/stats/distributions.hpp"

namespace inpipe::stats {

// The 2 x 2 table of paired binary outcomes.
struct PairedCounts {
  int both = 0;     // A and B succeed on the seed
  int only_a = 0;   // A succeeds, B fails (discordant)
  int only_b = 0;   // B succeeds, A fails (discordant)
  int neither = 0;  // both fail
  int pairs() const { return both + only_a + only_b + neither; }
};
// a[i], b[i]: the outcomes of A and B on seed i; std::invalid_argument when the sizes differ.
PairedCounts count_pairs(const std::vector<bool>& a, const std::vector<bool>& b);

struct PairedRateDifference {
  int pairs = 0;
  double rate_a = 0.0, rate_b = 0.0;
  double difference = 0.0;    // rate_a - rate_b = (only_a - only_b) / pairs
  double low = 0.0, high = 0.0;  // Newcombe method 10 interval of the difference, inside [-1, 1]
  double phi = 0.0;           // the table's correlation coefficient used by the interval (0 when a
                              // margin is 0 or no pair is discordant: see paired.cpp)
  double mcnemar_p = 1.0;     // exact two-sided McNemar p-value (1 when there are no discordant pairs)
};
// std::invalid_argument when a count is negative, there are no pairs, or z <= 0.
PairedRateDifference paired_rate_difference(const PairedCounts& counts, double z = kZ95);

// Exact McNemar test: conditional on n = only_a + only_b discordant pairs, only_a ~ Bin(n, 1/2)
// under "no difference"; p = min(1, 2 P(X <= min(only_a, only_b))).
double mcnemar_exact_p(int only_a, int only_b);

struct PairedMeanDifference {
  int pairs = 0;
  double mean = 0.0;       // mean of a[i] - b[i]
  double sd = 0.0;         // sample standard deviation of the differences (n - 1)
  double low = 0.0, high = 0.0;  // mean -/+ t_{(1+confidence)/2, n-1} sd / sqrt(n)
};
// Needs at least 2 pairs and 0 < confidence < 1; std::invalid_argument otherwise.
PairedMeanDifference paired_t_interval(const std::vector<double>& a, const std::vector<double>& b,
                                       double confidence = 0.95);

struct PairedMedianDifference {
  int pairs = 0;
  double median = 0.0;       // median of the differences
  bool bracketed = false;    // false when n is too small for any order-statistic interval at the level
  double low = 0.0, high = 0.0;  // [d_(k), d_(n+1-k)] of the sorted differences (1-based)
  int k = 0;
  double coverage = 0.0;     // the interval's exact coverage 1 - 2 P(Bin(n, 1/2) <= k - 1) >= confidence
};
// The sign interval: k is the largest with 2 P(Bin(n, 1/2) <= k - 1) <= 1 - confidence. It assumes
// only that the pairs are independent and the differences continuous around the median.
// Needs at least 1 pair and 0 < confidence < 1; std::invalid_argument otherwise.
PairedMedianDifference paired_sign_interval(const std::vector<double>& a, const std::vector<double>& b,
                                            double confidence = 0.95);

}  // namespace inpipe::stats
