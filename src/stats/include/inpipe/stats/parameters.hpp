#pragma once
// Uncertain parameters as inverse CDFs on [0, 1] (docs/statistics.md, "Parameters"): the sensitivity
// designs and the rare-event estimator draw unit coordinates u and map them through each
// parameter's quantile function, so any distribution with a quantile function fits. The three
// factories match the Monte Carlo study's distributions (config/mc_study.hpp: uniform, normal
// truncated to a range, an equally likely choice).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace inpipe::stats {

struct UncertainParameter {
  std::string name;
  // u in [0, 1] -> the parameter's value; finite on the closed interval (Morris uses u = 0 and 1).
  std::function<double(double)> inverse_cdf;
};

// std::invalid_argument unless lo < hi (finite).
UncertainParameter uniform_parameter(std::string name, double lo, double hi);
// Normal(mean, sd) truncated to [lo, hi]: Phi^-1(Phi(a) + u (Phi(b) - Phi(a))) with a, b the
// standardized bounds. std::invalid_argument unless sd > 0, lo < hi and the range holds mass.
UncertainParameter truncated_normal_parameter(std::string name, double mean, double sd, double lo, double hi);
// Equally likely values: values[min(floor(u n), n - 1)]. std::invalid_argument when empty.
UncertainParameter choice_parameter(std::string name, std::vector<double> values);

// A unit coordinate in (0, 1), never 0 or 1, from 53 random bits: (k + 1/2) 2^-53.
double open_unit(std::uint64_t bits);

// Maps unit coordinates through the parameters' inverse CDFs; std::invalid_argument on a size mismatch.
std::vector<double> to_values(const std::vector<UncertainParameter>& params, const std::vector<double>& u);

}  // namespace inpipe::stats
