#include "inpipe/stats/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "inpipe/stats/distributions.hpp"

namespace inpipe::stats {

UncertainParameter uniform_parameter(std::string name, double lo, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw std::invalid_argument("uniform_parameter " + name + ": need finite lo < hi");
  return {std::move(name), [lo, hi](double u) { return lo + u * (hi - lo); }};
}

UncertainParameter truncated_normal_parameter(std::string name, double mean, double sd, double lo, double hi) {
  if (!(sd > 0.0) || !(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw std::invalid_argument("truncated_normal_parameter " + name + ": need sd > 0 and finite lo < hi");
  const double pa = normal_cdf((lo - mean) / sd), pb = normal_cdf((hi - mean) / sd);
  if (!(pb > pa)) throw std::invalid_argument("truncated_normal_parameter " + name + ": the range holds no mass");
  return {std::move(name), [=](double u) {
            const double x = mean + sd * normal_quantile(pa + std::clamp(u, 0.0, 1.0) * (pb - pa));
            return std::clamp(x, lo, hi);  // the quantile's last-bit rounding at u = 0 or 1
          }};
}

UncertainParameter choice_parameter(std::string name, std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("choice_parameter " + name + ": needs at least one value");
  return {std::move(name), [values](double u) {
            const double n = double(values.size());
            const auto k = std::size_t(std::clamp(std::floor(u * n), 0.0, n - 1.0));
            return values[k];
          }};
}

double open_unit(std::uint64_t bits) { return (double(bits >> 11) + 0.5) * 0x1.0p-53; }

std::vector<double> to_values(const std::vector<UncertainParameter>& params, const std::vector<double>& u) {
  if (params.size() != u.size()) throw std::invalid_argument("to_values: one unit coordinate per parameter");
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) x[i] = params[i].inverse_cdf(u[i]);
  return x;
}

}  // namespace inpipe::stats
