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

std::vector<stats::UncertainParameter> design_parameters(const config::McStudy& study) {
  std::vector<stats::UncertainParameter> out;
  for (std::size_t k : study.design.parameters) out.push_back(uncertain_parameter(study.parameters.at(k)));
  return out;
}

std::vector<double> median_values(const config::McStudy& study) {
  std::vector<double> v;
  for (const config::McParameter& p : study.parameters) v.push_back(uncertain_parameter(p).inverse_cdf(0.5));
  return v;
}

McPoints::McPoints(const config::McStudy& study, std::size_t trials) : study_(study) {
  const config::McDesign& d = study.design;
  switch (d.method) {
    case config::McMethod::sobol:
      sobol_.emplace(design_parameters(study), d.base_samples, d.replicates, study.seed,
                     d.sobol_sequence ? stats::SobolDesign::Sampling::sobol_sequence
                                      : stats::SobolDesign::Sampling::pseudo_random);
      size_ = sobol_->size();
      break;
    case config::McMethod::morris:
      morris_.emplace(design_parameters(study), d.trajectories, d.levels, study.seed);
      size_ = morris_->size();
      break;
    case config::McMethod::monte_carlo:
    case config::McMethod::subset:  // its batches are McPoints of monte_carlo's kind (subset.hpp)
      size_ = trials > 0 ? trials : static_cast<std::size_t>(study.trials);
      break;
  }
}

std::vector<double> McPoints::values(std::size_t i) const {
  if (!sobol_ && !morris_) return config::mc_draw(study_, i);
  std::vector<double> v = median_values(study_);
  const std::vector<double> x = sobol_ ? sobol_->point(i) : morris_->point(i);
  for (std::size_t j = 0; j < x.size(); ++j) v.at(study_.design.parameters.at(j)) = x[j];
  return v;
}

std::uint64_t McPoints::seed(std::size_t i) const {
  if (sobol_) return sobol_->run_seed(i);
  if (morris_) return morris_->run_seed(i);
  return config::mc_trial_seed(study_, i);
}

}  // namespace inpipe::study
