#include "inpipe/study/mc_design.hpp"

#include "inpipe/core/error.hpp"

namespace inpipe::study {

stats::UncertainParameter uncertain_parameter(const config::McParameter& p) {
  switch (p.distribution) {
    case config::McDistribution::uniform: return stats::uniform_parameter(p.name, p.low, p.high);
    case config::McDistribution::normal: return stats::truncated_normal_parameter(p.name, p.mean, p.stddev, p.low, p.high);
    case config::McDistribution::choice: return stats::choice_parameter(p.name, p.values);
  }
  return stats::uniform_parameter(p.name, p.low, p.high);
}

std::vector<stats::UncertainParameter> design_parameters(const config::McStudy& study, const config::McDesign& design) {
  std::vector<stats::UncertainParameter> out;
  for (std::size_t k : design.parameters) out.push_back(uncertain_parameter(study.parameters.at(k)));
  return out;
}

std::vector<stats::UncertainParameter> design_parameters(const config::McStudy& study) {
  return design_parameters(study, study.design);
}

std::vector<double> median_values(const config::McStudy& study) {
  std::vector<double> v;
  for (const config::McParameter& p : study.parameters) v.push_back(uncertain_parameter(p).inverse_cdf(0.5));
  return v;
}

McPoints::McPoints(const config::McStudy& study, std::size_t trials) : study_(study) {
  const bool own = study.design.method == config::McMethod::sobol || study.design.method == config::McMethod::morris;
  if (own) {
    spec_ = &study.design;
  } else if (study.design.method == config::McMethod::monte_carlo && study.sensitivity) {
    spec_ = &*study.sensitivity;
    offset_ = trials > 0 ? trials : static_cast<std::size_t>(study.trials);
  }
  // subset: its batches are McPoints of monte_carlo's kind (subset.hpp)
  if (!spec_) {
    size_ = offset_ = trials > 0 ? trials : static_cast<std::size_t>(study.trials);
    return;
  }
  const config::McDesign& d = *spec_;
  if (d.method == config::McMethod::sobol) {
    sobol_.emplace(design_parameters(study, d), d.base_samples, d.replicates, study.seed,
                   d.sobol_sequence ? stats::SobolDesign::Sampling::sobol_sequence
                                    : stats::SobolDesign::Sampling::pseudo_random);
    size_ = offset_ + sobol_->size();
  } else {
    morris_.emplace(design_parameters(study, d), d.trajectories, d.levels, study.seed);
    size_ = offset_ + morris_->size();
  }
}

std::vector<double> McPoints::values(std::size_t i) const {
  if (!is_design_point(i)) return config::mc_draw(study_, i);
  std::vector<double> v = median_values(study_);
  const std::size_t j = i - offset_;
  const std::vector<double> x = sobol_ ? sobol_->point(j) : morris_->point(j);
  for (std::size_t q = 0; q < x.size(); ++q) v.at(spec_->parameters.at(q)) = x[q];
  return v;
}

std::uint64_t McPoints::seed(std::size_t i) const {
  if (!is_design_point(i)) return config::mc_trial_seed(study_, i);
  const std::size_t j = i - offset_;
  return sobol_ ? sobol_->run_seed(j) : morris_->run_seed(j);
}

}  // namespace inpipe::study
