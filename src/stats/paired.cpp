#include "inpipe/stats/paired.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "inpipe/stats/rates.hpp"

namespace inpipe::stats {

PairedCounts count_pairs(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("count_pairs: A and B need one outcome per seed each");
  PairedCounts c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] && b[i]) ++c.both;
    else if (a[i]) ++c.only_a;
    else if (b[i]) ++c.only_b;
    else ++c.neither;
  }
  return c;
}

double mcnemar_exact_p(int only_a, int only_b) {
  if (only_a < 0 || only_b < 0) throw std::invalid_argument("mcnemar_exact_p: counts must be >= 0");
  const int n = only_a + only_b;
  if (n == 0) return 1.0;
  return std::min(1.0, 2.0 * binomial_cdf(std::min(only_a, only_b), n, 0.5));
}

PairedRateDifference paired_rate_difference(const PairedCounts& c, double z) {
  if (c.both < 0 || c.only_a < 0 || c.only_b < 0 || c.neither < 0)
    throw std::invalid_argument("paired_rate_difference: counts must be >= 0");
  if (c.pairs() == 0) throw std::invalid_argument("paired_rate_difference: no pairs");
  if (!(z > 0.0)) throw std::invalid_argument("paired_rate_difference: z must be > 0");
  const int n = c.pairs();
  PairedRateDifference r;
  r.pairs = n;
  const int succ_a = c.both + c.only_a, succ_b = c.both + c.only_b;
  r.rate_a = double(succ_a) / n;
  r.rate_b = double(succ_b) / n;
  r.difference = r.rate_a - r.rate_b;
  // Newcombe's method 10: the Wilson intervals of the two marginal rates, combined as for
  // independent samples but with the covariance term 2 phi (distances) from the 2 x 2 table.
  const RateInterval wa = wilson_interval(succ_a, n, z), wb = wilson_interval(succ_b, n, z);
  const double margins = double(succ_a) * (n - succ_a) * double(succ_b) * (n - succ_b);
  // With no discordant pair phi is 1 and, at equal rates near 1/2, the interval collapses to the
  // point 0 whatever the number of pairs (Newcombe's zero-width aberration): phi = 0 is used then,
  // the independent-samples combination, which is wider (conservative).
  const bool discordant = c.only_a + c.only_b > 0;
  r.phi = margins > 0.0 && discordant
              ? (double(c.both) * c.neither - double(c.only_a) * c.only_b) / std::sqrt(margins)
              : 0.0;
  const double da_lo = r.rate_a - wa.low, da_hi = wa.high - r.rate_a;
  const double db_lo = r.rate_b - wb.low, db_hi = wb.high - r.rate_b;
  const double below = std::sqrt(std::max(0.0, da_lo * da_lo - 2.0 * r.phi * da_lo * db_hi + db_hi * db_hi));
  const double above = std::sqrt(std::max(0.0, da_hi * da_hi - 2.0 * r.phi * da_hi * db_lo + db_lo * db_lo));
  r.low = std::max(-1.0, r.difference - below);
  r.high = std::min(1.0, r.difference + above);
  r.mcnemar_p = mcnemar_exact_p(c.only_a, c.only_b);
  return r;
}

namespace {
std::vector<double> differences(const std::vector<double>& a, const std::vector<double>& b, const char* who) {
  if (a.size() != b.size()) throw std::invalid_argument(std::string(who) + ": A and B need one value per seed each");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}
void check_confidence(double confidence, const char* who) {
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument(std::string(who) + ": confidence must be in (0, 1)");
}
}  // namespace

PairedMeanDifference paired_t_interval(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  const std::vector<double> d = differences(a, b, "paired_t_interval");
  check_confidence(confidence, "paired_t_interval");
  if (d.size() < 2) throw std::invalid_argument("paired_t_interval: needs at least 2 pairs");
  PairedMeanDifference r;
  r.pairs = int(d.size());
  double sum = 0.0;
  for (double x : d) sum += x;
  r.mean = sum / d.size();
  double ss = 0.0;
  for (double x : d) ss += (x - r.mean) * (x - r.mean);
  r.sd = std::sqrt(ss / (d.size() - 1));
  const double half = student_t_quantile(0.5 + 0.5 * confidence, d.size() - 1.0) * r.sd / std::sqrt(double(d.size()));
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

PairedMedianDifference paired_sign_interval(const std::vector<double>& a, const std::vector<double>& b,
                                            double confidence) {
  std::vector<double> d = differences(a, b, "paired_sign_interval");
  check_confidence(confidence, "paired_sign_interval");
  if (d.empty()) throw std::invalid_argument("paired_sign_interval: needs at least 1 pair");
  std::sort(d.begin(), d.end());
  const int n = int(d.size());
  PairedMedianDifference r;
  r.pairs = n;
  r.median = n % 2 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
  // The interval [d_(k), d_(n+1-k)] misses the median when at most k - 1 differences fall on one
  // side of it: probability 2 P(Bin(n, 1/2) <= k - 1).
  for (int k = 1; 2 * k <= n + 1; ++k) {
    const double miss = 2.0 * binomial_cdf(k - 1, n, 0.5);
    if (miss > 1.0 - confidence) break;
    r.k = k;
    r.coverage = 1.0 - miss;
  }
  r.bracketed = r.k > 0;
  if (r.bracketed) {
    r.low = d[r.k - 1];
    r.high = d[n - r.k];
  }
  return r;
}

}  // namespace inpipe::stats
