#pragma once
// Rates from repeated trials and the critical height with an interval (docs/statistics.md,
// "Critical heights"): the Wilson score interval of a proportion, and where a rate curve and the
// two edges of its Wilson band fall through a level (0.5) as the obstacle height grows.
#include <vector>

#include "inpipe/stats/distributions.hpp"

namespace inpipe::stats {

struct RateInterval {
  double rate = 0.0;  // successes / trials (NaN when trials == 0)
  double low = 0.0;   // Wilson score interval, clamped to [0, 1]; exactly 0 at 0 successes
  double high = 1.0;  // and exactly 1 at trials successes; [0, 1] when trials == 0
};

// Wilson score interval: centre (p + z^2/2n) / (1 + z^2/n), half-width
// z / (1 + z^2/n) sqrt(p (1 - p) / n + z^2 / 4n^2), p = successes / trials.
// std::invalid_argument when successes < 0, successes > trials or z <= 0.
RateInterval wilson_interval(int successes, int trials, double z = kZ95);

// Where a curve y(h) first falls below `level` as h grows, by linear interpolation between the
// last height at or above the level and the first height below it.
struct Crossing {
  enum class Kind {
    within,         // height_m interpolated inside the swept range
    below_lowest,   // not bracketed: already below the level at the lowest height (height_m = lowest)
    above_highest,  // not bracketed: never below the level (height_m = highest)
    none,           // no heights
  };
  Kind kind = Kind::none;
  double height_m = 0.0;
};
const char* to_string(Crossing::Kind k);  // "within", "below_lowest", "above_highest", "none"

// heights strictly increasing, values of the same size; std::invalid_argument otherwise.
Crossing first_crossing_below(const std::vector<double>& heights_m, const std::vector<double>& values,
                              double level);

// The critical height of a rate curve (negotiated[i] of trials[i] at heights_m[i]) with the
// heights where the Wilson band's edges cross the level. Because low <= rate <= high at every
// height, the lower edge falls below the level at the same swept height or an earlier one:
// `from_low_edge` is the lower end of the interval and `from_high_edge` its upper end (when two
// crossings fall in the same height step, the interpolation can, rarely, reverse their order; they
// are reported as computed). The band is pointwise (each height's own 95 % interval), so the
// interval is a pointwise-band inversion, not a simultaneous one.
struct CriticalHeightInterval {
  Crossing estimate;        // of the rate itself
  Crossing from_low_edge;   // of the Wilson lower edge: the interval's lower end
  Crossing from_high_edge;  // of the Wilson upper edge: the interval's upper end
  std::vector<RateInterval> band;  // the Wilson interval at each height
};
// heights strictly increasing; negotiated and trials of the same size, 0 <= negotiated <= trials,
// trials > 0; std::invalid_argument otherwise.
CriticalHeightInterval critical_height_interval(const std::vector<double>& heights_m,
                                                const std::vector<int>& negotiated,
                                                const std::vector<int>& trials, double level = 0.5,
                                                double z = kZ95);

}  // namespace inpipe::stats
