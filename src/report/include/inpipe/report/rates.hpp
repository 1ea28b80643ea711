#pragma once
// Negotiation rates from repeated trials: the Wilson score interval of a binomial proportion and the
// critical height at which a rate falls through a level (benches/obstacle_sweep).
// Rates are reported with Wilson 95 % intervals: unlike the normal (Wald) interval they stay inside
// [0, 1] and do not collapse to zero width at 0 or n successes, the usual result of a small sweep.
#include <optional>
#include <vector>

#include "inpipe/stats/rates.hpp"

namespace inpipe::report {

// The Wilson interval is the stats module's (inpipe/stats/rates.hpp); report names it here for
// its callers.
using stats::kZ95;
using stats::RateInterval;
using stats::wilson_interval;

// Where a rate falls through `level` as the height grows, by linear interpolation between the
// last height at or above the level and the first below it (the first such crossing, when the
// rates are not monotone).
struct CriticalHeight {
  enum class Kind {
    within,       // height_m interpolated inside the swept range
    below_range,  // the rate is already below the level at the lowest height (height_m = lowest)
    above_range,  // the rate never falls below the level (height_m = highest)
    none,         // no heights
  };
  Kind kind = Kind::none;
  double height_m = 0.0;
};
// heights strictly increasing, rates of the same size; std::invalid_argument otherwise.
CriticalHeight critical_height(const std::vector<double>& heights_m, const std::vector<double>& rates,
                               double level = 0.5);

// The largest swept height negotiated in every trial, with every lower swept height negotiated in
// every trial too (a clean run up from the lowest); nullopt when the lowest height already lost a
// trial. heights strictly increasing; negotiated[i] <= trials[i], trials[i] > 0; std::invalid_argument
// otherwise.
std::optional<double> largest_height_always_negotiated(const std::vector<double>& heights_m,
                                                       const std::vector<int>& negotiated,
                                                       const std::vector<int>& trials);

}  // namespace inpipe::report
