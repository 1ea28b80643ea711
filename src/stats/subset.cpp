#include "inpipe/stats/subset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "inpipe/core/rng.hpp"

namespace inpipe::stats {

namespace {
constexpr std::uint64_t kSubsetStream = 0x5B5E'7001;

bool whole(double x) { return std::fabs(x - std::round(x)) < 1e-9 && std::round(x) >= 1.0; }

// Au & Beck's chain correlation factor gamma = 2 sum_{k=1}^{Ns-1} (1 - k/Ns) rho(k) of the failure
// indicators of Nc chains of length Ns, with rho(k) the lag-k correlation estimated over all chains.
double chain_gamma(const std::vector<std::vector<char>>& ind, double p) {
  const std::size_t nc = ind.size(), ns = ind.front().size();
  const double r0 = p * (1.0 - p);
  if (ns < 2 || !(r0 > 0.0)) return 0.0;
  double gamma = 0.0;
  for (std::size_t k = 1; k < ns; ++k) {
    double sum = 0.0;
    for (const auto& chain : ind)
      for (std::size_t l = 0; l + k < ns; ++l) sum += chain[l] * chain[l + k];
    const double rk = sum / double(nc * (ns - k)) - p * p;
    gamma += 2.0 * (1.0 - double(k) / ns) * rk / r0;
  }
  return gamma;
}
}  // namespace

SubsetSimulation::SubsetSimulation(std::vector<UncertainParameter> params, SubsetOptions options)
    : params_(std::move(params)), opt_(options) {
  if (params_.empty()) throw std::invalid_argument("SubsetSimulation: needs at least one parameter");
  if (opt_.samples_per_level < 2) throw std::invalid_argument("SubsetSimulation: samples_per_level must be >= 2");
  if (!(opt_.p0 > 0.0 && opt_.p0 < 1.0) || !whole(opt_.p0 * opt_.samples_per_level) || !whole(1.0 / opt_.p0))
    throw std::invalid_argument("SubsetSimulation: p0 must be in (0, 1) with p0 N and 1/p0 whole numbers");
  if (opt_.max_levels < 1) throw std::invalid_argument("SubsetSimulation: max_levels must be >= 1");
  if (!(opt_.proposal_sd > 0.0)) throw std::invalid_argument("SubsetSimulation: proposal_sd must be > 0");
  if (!(opt_.z > 0.0)) throw std::invalid_argument("SubsetSimulation: z must be > 0");
  seeds_per_level_ = int(std::round(opt_.p0 * opt_.samples_per_level));
  chain_length_ = int(std::round(1.0 / opt_.p0));
  if (seeds_per_level_ * chain_length_ != opt_.samples_per_level)
    throw std::invalid_argument("SubsetSimulation: N must equal (p0 N) chains x (1/p0) states");
  start_level0();
}

SubsetPoint SubsetSimulation::make_point(int level, int chain, int step, std::vector<double> u) const {
  SubsetPoint p;
  p.level = level;
  p.chain = chain;
  p.step = step;
  p.x.resize(u.size());
  for (std::size_t q = 0; q < u.size(); ++q) p.x[q] = params_[q].inverse_cdf(normal_cdf(u[q]));
  p.u = std::move(u);
  return p;
}

void SubsetSimulation::start_level0() {
  const std::uint64_t base = derive_seed(derive_seed(opt_.seed, kSubsetStream), 0);
  chains_.assign(opt_.samples_per_level, {});
  batch_.clear();
  batch_chain_.clear();
  for (int j = 0; j < opt_.samples_per_level; ++j) {
    Rng rng(derive_seed(base, std::uint64_t(j)));
    std::vector<double> u(params_.size());
    for (auto& v : u) v = rng.normal(0.0, 1.0);
    chains_[j].push_back({u, 0.0});
    batch_.push_back(make_point(0, j, 0, std::move(u)));
    batch_chain_.push_back(j);
  }
}

void SubsetSimulation::next_chain_step() {
  for (;;) {
    batch_.clear();
    batch_chain_.clear();
    candidates_.assign(chains_.size(), {});
    const std::uint64_t base = derive_seed(derive_seed(opt_.seed, kSubsetStream), std::uint64_t(level_));
    for (std::size_t c = 0; c < chains_.size(); ++c) {
      const State& cur = chains_[c].back();
      Rng rng(derive_seed(derive_seed(base, c), std::uint64_t(step_ + 1)));
      // Modified Metropolis: each component moves with probability min(1, phi(xi) / phi(u)),
      // which keeps the standard normal invariant component by component.
      std::vector<double> u = cur.u;
      bool moved = false;
      for (double& v : u) {
        const double xi = v + opt_.proposal_sd * rng.normal(0.0, 1.0);
        const double ratio = std::exp(-0.5 * (xi * xi - v * v));
        if (rng.uniform01() < ratio) {
          v = xi;
          moved = true;
        }
      }
      candidates_[c] = {u, 0.0};
      if (!moved) continue;
      batch_.push_back(make_point(level_, int(c), step_ + 1, std::move(u)));
      batch_chain_.push_back(int(c));
    }
    if (!batch_.empty()) return;
    // No chain moved: every chain repeats its state without an evaluation.
    for (auto& chain : chains_) {
      State repeat = chain.back();
      chain.push_back(std::move(repeat));
    }
    if (++step_ == chain_length_ - 1) {
      close_level();
      return;
    }
  }
}

void SubsetSimulation::submit(const std::vector<double>& margins) {
  if (done_) throw std::logic_error("SubsetSimulation::submit: the estimate is complete");
  if (margins.size() != batch_.size()) throw std::invalid_argument("SubsetSimulation::submit: one margin per batch point");
  for (double g : margins)
    if (std::isnan(g)) throw std::invalid_argument("SubsetSimulation::submit: a margin is NaN");
  evaluations_ += long(margins.size());
  if (level_ == 0) {
    for (std::size_t b = 0; b < margins.size(); ++b) chains_[batch_chain_[b]][0].g = margins[b];
    close_level();
    return;
  }
  std::vector<char> advanced(chains_.size(), 0);
  for (std::size_t b = 0; b < margins.size(); ++b) {
    const int c = batch_chain_[b];
    // The candidate stays in the conditional region {g <= b_l} or the chain repeats its state.
    if (margins[b] <= threshold_) chains_[c].push_back({candidates_[c].u, margins[b]});
    else {
      State repeat = chains_[c].back();
      chains_[c].push_back(std::move(repeat));
    }
    advanced[c] = 1;
  }
  for (std::size_t c = 0; c < chains_.size(); ++c)
    if (!advanced[c]) {
      State repeat = chains_[c].back();
      chains_[c].push_back(std::move(repeat));
    }
  if (++step_ == chain_length_ - 1) close_level();
  else next_chain_step();
}

void SubsetSimulation::close_level() {
  // The level's N states, chain by chain; the sample index of state s of chain c is c Ns + s.
  std::vector<const State*> samples;
  for (const auto& chain : chains_)
    for (const auto& s : chain) samples.push_back(&s);
  const int n = opt_.samples_per_level;
  int failures = 0;
  for (const State* s : samples) failures += s->g <= 0.0;
  SubsetLevel lv;
  std::vector<std::vector<char>> ind(chains_.size());
  const bool last = failures >= seeds_per_level_ || level_ + 1 >= opt_.max_levels;
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), 0);
  if (last) {
    lv.threshold = 0.0;
    lv.probability = double(failures) / n;
    for (std::size_t c = 0; c < chains_.size(); ++c)
      for (const auto& s : chains_[c]) ind[c].push_back(s.g <= 0.0);
  } else {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return samples[a]->g < samples[b]->g; });
    lv.threshold = samples[order[seeds_per_level_ - 1]]->g;
    lv.probability = opt_.p0;
    std::vector<char> chosen(samples.size(), 0);
    for (int i = 0; i < seeds_per_level_; ++i) chosen[order[i]] = 1;
    std::size_t idx = 0;
    for (std::size_t c = 0; c < chains_.size(); ++c)
      for (std::size_t s = 0; s < chains_[c].size(); ++s) ind[c].push_back(chosen[idx++]);
  }
  lv.gamma = level_ == 0 ? 0.0 : chain_gamma(ind, lv.probability);
  lv.cov = lv.probability > 0.0 ? std::sqrt((1.0 - lv.probability) / (n * lv.probability) * (1.0 + lv.gamma))
                                 : std::numeric_limits<double>::infinity();
  levels_.push_back(lv);
  if (last) {
    done_ = true;
    capped_ = failures < seeds_per_level_;
    final_probability_ = lv.probability;
    batch_.clear();
    batch_chain_.clear();
    return;
  }
  std::vector<std::vector<State>> seeds;
  for (int i = 0; i < seeds_per_level_; ++i) seeds.push_back({*samples[order[i]]});
  chains_ = std::move(seeds);
  threshold_ = lv.threshold;
  ++level_;
  step_ = 0;
  next_chain_step();
}

SubsetResult SubsetSimulation::result() const {
  if (!done_) throw std::logic_error("SubsetSimulation::result: not done; evaluate batch() and submit");
  SubsetResult r;
  r.levels = levels_;
  r.evaluations = evaluations_;
  r.reached_max_levels = capped_;
  const double scale = std::pow(opt_.p0, double(levels_.size() - 1));
  r.probability = scale * final_probability_;
  double sum2 = 0.0, sum = 0.0;
  for (const auto& lv : levels_) {
    sum2 += lv.cov * lv.cov;
    sum += lv.cov;
  }
  r.cov = std::sqrt(sum2);
  r.cov_upper = sum;
  if (r.probability > 0.0) {
    const double s = opt_.z * std::sqrt(std::log1p(r.cov_upper * r.cov_upper));
    r.low = r.probability * std::exp(-s);
    r.high = r.probability * std::exp(s);
  } else {
    // No failure at the last level: the Wilson upper edge of 0 of N, scaled by the levels above.
    const double z2 = opt_.z * opt_.z;
    r.low = 0.0;
    r.high = scale * z2 / (opt_.samples_per_level + z2);
  }
  return r;
}

}  // namespace inpipe::stats
