#pragma once
// The sampling designs of a Monte Carlo study (config::McDesign):
// which values and which simulation seed trial i runs with. monte_carlo: config::mc_draw and
// mc_trial_seed. sobol, morris: point i of the stats design over the design's parameters, the
// others held at their medians, with the design's seed for point i. A monte_carlo study with a
// `sensitivity` design: trials 0..n-1 are the plain draws (n its trial count), trial n + j point j
// of the sensitivity design. Everything depends only on (study, i).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "inpipe/config/mc_study.hpp"
#include "inpipe/stats/parameters.hpp"
#include "inpipe/stats/sensitivity.hpp"

namespace inpipe::study {

// A study parameter as stats sees it: its inverse CDF (uniform, truncated normal, choice).
stats::UncertainParameter uncertain_parameter(const config::McParameter& p);
// The design's parameters (config::McDesign::parameters), in order.
std::vector<stats::UncertainParameter> design_parameters(const config::McStudy& study);
std::vector<stats::UncertainParameter> design_parameters(const config::McStudy& study, const config::McDesign& design);
// Every parameter of the study at its median (inverse CDF at 1/2).
std::vector<double> median_values(const config::McStudy& study);

class McPoints {
 public:
  // trials: monte_carlo's count (0: the study's); a design has its own count (size()); with a
  // sensitivity design the plain count plus the design's.
  McPoints(const config::McStudy& study, std::size_t trials);
  std::size_t size() const { return size_; }
  // The first trial that is a design point: 0 for a sobol or morris study, the plain sample's
  // count with a sensitivity design, size() when there is no design.
  std::size_t design_offset() const { return offset_; }
  bool is_design_point(std::size_t i) const { return i >= offset_ && i < size_; }
  // The design the points follow (study.design, or *study.sensitivity); null without one.
  const config::McDesign* design() const { return spec_; }
  std::vector<double> values(std::size_t i) const;
  std::uint64_t seed(std::size_t i) const;
  const std::optional<stats::SobolDesign>& sobol() const { return sobol_; }
  const std::optional<stats::MorrisDesign>& morris() const { return morris_; }

 private:
  const config::McStudy& study_;
  std::size_t size_ = 0, offset_ = 0;
  const config::McDesign* spec_ = nullptr;
  std::optional<stats::SobolDesign> sobol_;
  std::optional<stats::MorrisDesign> morris_;
};

}  // namespace inpipe::study
