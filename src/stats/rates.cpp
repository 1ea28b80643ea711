#include "inpipe/stats/rates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace inpipe::stats {

RateInterval wilson_interval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilson_interval: need 0 <= successes <= trials");
  if (!(z > 0.0)) throw std::invalid_argument("wilson_interval: z must be > 0");
  RateInterval r;
  if (trials == 0) {
    r.rate = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  r.rate = p;
  // At 0 and n successes the bound is exactly 0 (1): centre == half in exact arithmetic.
  r.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  r.high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return r;
}

const char* to_string(Crossing::Kind k) {
  switch (k) {
    case Crossing::Kind::within: return "within";
    case Crossing::Kind::below_lowest: return "below_lowest";
    case Crossing::Kind::above_highest: return "above_highest";
    case Crossing::Kind::none: return "none";
  }
  return "none";
}

Crossing first_crossing_below(const std::vector<double>& heights_m, const std::vector<double>& values,
                              double level) {
  if (heights_m.size() != values.size()) throw std::invalid_argument("first_crossing_below: one value per height");
  for (std::size_t i = 1; i < heights_m.size(); ++i)
    if (!(heights_m[i] > heights_m[i - 1])) throw std::invalid_argument("first_crossing_below: heights must increase");
  Crossing c;
  if (heights_m.empty()) return c;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] >= level) continue;
    if (i == 0) {
      c.kind = Crossing::Kind::below_lowest;
      c.height_m = heights_m.front();
      return c;
    }
    const double h0 = heights_m[i - 1], h1 = heights_m[i], y0 = values[i - 1], y1 = values[i];
    c.kind = Crossing::Kind::within;
    c.height_m = h0 + (y0 - level) / (y0 - y1) * (h1 - h0);  // y0 >= level > y1
    return c;
  }
  c.kind = Crossing::Kind::above_highest;
  c.height_m = heights_m.back();
  return c;
}

CriticalHeightInterval critical_height_interval(const std::vector<double>& heights_m,
                                                const std::vector<int>& negotiated,
                                                const std::vector<int>& trials, double level, double z) {
  if (negotiated.size() != heights_m.size() || trials.size() != heights_m.size())
    throw std::invalid_argument("critical_height_interval: one count per height");
  CriticalHeightInterval out;
  std::vector<double> rate, low, high;
  for (std::size_t i = 0; i < heights_m.size(); ++i) {
    if (trials[i] <= 0) throw std::invalid_argument("critical_height_interval: trials must be > 0");
    out.band.push_back(wilson_interval(negotiated[i], trials[i], z));
    rate.push_back(out.band.back().rate);
    low.push_back(out.band.back().low);
    high.push_back(out.band.back().high);
  }
  out.estimate = first_crossing_below(heights_m, rate, level);
  out.from_low_edge = first_crossing_below(heights_m, low, level);
  out.from_high_edge = first_crossing_below(heights_m, high, level);
  return out;
}

}  // namespace inpipe::stats
