#include "inpipe/report/rates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace inpipe::report {

CriticalHeight critical_height(const std::vector<double>& heights_m, const std::vector<double>& rates, double level) {
  if (heights_m.size() != rates.size()) throw std::invalid_argument("critical_height: one rate per height");
  for (std::size_t i = 1; i < heights_m.size(); ++i)
    if (!(heights_m[i] > heights_m[i - 1])) throw std::invalid_argument("critical_height: heights must increase");
  CriticalHeight c;
  if (heights_m.empty()) return c;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    if (rates[i] >= level) continue;
    if (i == 0) {
      c.kind = CriticalHeight::Kind::below_range;
      c.height_m = heights_m.front();
      return c;
    }
    const double h0 = heights_m[i - 1], h1 = heights_m[i], r0 = rates[i - 1], r1 = rates[i];
    c.kind = CriticalHeight::Kind::within;
    c.height_m = h0 + (r0 - level) / (r0 - r1) * (h1 - h0);  // r0 >= level > r1
    return c;
  }
  c.kind = CriticalHeight::Kind::above_range;
  c.height_m = heights_m.back();
  return c;
}

std::optional<double> largest_height_always_negotiated(const std::vector<double>& heights_m,
                                                       const std::vector<int>& negotiated,
                                                       const std::vector<int>& trials) {
  if (negotiated.size() != heights_m.size() || trials.size() != heights_m.size())
    throw std::invalid_argument("largest_height_always_negotiated: one count per height");
  std::optional<double> best;
  for (std::size_t i = 0; i < heights_m.size(); ++i) {
    if (i > 0 && !(heights_m[i] > heights_m[i - 1]))
      throw std::invalid_argument("largest_height_always_negotiated: heights must increase");
    if (trials[i] <= 0 || negotiated[i] < 0 || negotiated[i] > trials[i])
      throw std::invalid_argument("largest_height_always_negotiated: need 0 <= negotiated <= trials, trials > 0");
  }
  for (std::size_t i = 0; i < heights_m.size() && negotiated[i] == trials[i]; ++i) best = heights_m[i];
  return best;
}

}  // namespace inpipe::report
