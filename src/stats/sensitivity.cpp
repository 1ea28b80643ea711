#include "inpipe/stats/sensitivity.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "inpipe/core/rng.hpp"
#include "inpipe/stats/distributions.hpp"
#include "inpipe/stats/sobol_sequence.hpp"

namespace inpipe::stats {

namespace {
constexpr std::uint64_t kSobolStream = 0x50B0'1001;   // seed derivation streams of the two designs
constexpr std::uint64_t kMorrisStream = 0x30'2215;
constexpr std::uint64_t kSobolRunStream = 0x50B0'1002;  // the simulations' own seeds
constexpr std::uint64_t kSobolShiftStream = 0x50B0'1003;  // the digital shifts of the Sobol' sequence
constexpr std::uint64_t kMorrisRunStream = 0x30'2216;

struct MeanInterval {
  double mean, low, high;
};
// The mean of independent replicate estimates with its Student t interval (NaN bounds for one).
MeanInterval replicate_interval(const std::vector<double>& v, double confidence) {
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / v.size();
  if (v.size() < 2) return {mean, std::nan(""), std::nan("")};
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double se = std::sqrt(ss / (v.size() - 1) / v.size());
  const double half = student_t_quantile(0.5 + 0.5 * confidence, v.size() - 1.0) * se;
  return {mean, mean - half, mean + half};
}
}  // namespace

SobolDesign::SobolDesign(std::vector<UncertainParameter> params, int base_samples, int replicates, std::uint64_t seed,
                         Sampling sampling)
    : params_(std::move(params)), n_(base_samples), r_(replicates), seed_(seed), sampling_(sampling) {
  if (params_.empty()) throw std::invalid_argument("SobolDesign: needs at least one parameter");
  if (sampling_ == Sampling::sobol_sequence && 2 * params_.size() > std::size_t(kSobolMaxDimension))
    throw std::invalid_argument("SobolDesign: the Sobol' sequence takes at most 12 parameters (2k <= 25 dimensions)");
  if (n_ < 2) throw std::invalid_argument("SobolDesign: base_samples must be >= 2");
  if (r_ < 1) throw std::invalid_argument("SobolDesign: replicates must be >= 1");
}

std::size_t SobolDesign::size() const { return std::size_t(r_) * n_ * (params_.size() + 2); }

SobolDesign::Where SobolDesign::where(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("SobolDesign::where: index past the design");
  const std::size_t cols = params_.size() + 2;
  const std::size_t row = i / cols, c = i % cols;
  Where w{int(row / n_), int(row % n_), Matrix::A, -1};
  if (c == 1) w.matrix = Matrix::B;
  if (c >= 2) {
    w.matrix = Matrix::AB;
    w.parameter = int(c - 2);
  }
  return w;
}

std::vector<double> SobolDesign::unit_point(std::size_t i) const {
  const Where w = where(i);
  const std::size_t k = params_.size();
  Rng rng(derive_seed(derive_seed(derive_seed(seed_, kSobolStream), std::uint64_t(w.replicate)), std::uint64_t(w.row)));
  std::vector<double> a(k), b(k);
  if (sampling_ == Sampling::sobol_sequence) {
    Rng shift(derive_seed(derive_seed(seed_, kSobolShiftStream), std::uint64_t(w.replicate)));
    for (std::size_t q = 0; q < k; ++q) a[q] = sobol_unit(std::uint64_t(w.row), int(q) + 1, shift.next_u64() >> 12);
    for (std::size_t q = 0; q < k; ++q) b[q] = sobol_unit(std::uint64_t(w.row), int(k + q) + 1, shift.next_u64() >> 12);
  } else {
    for (auto& x : a) x = open_unit(rng.next_u64());
    for (auto& x : b) x = open_unit(rng.next_u64());
  }
  if (w.matrix == Matrix::B) return b;
  if (w.matrix == Matrix::AB) a[w.parameter] = b[w.parameter];
  return a;
}

std::vector<double> SobolDesign::point(std::size_t i) const { return to_values(params_, unit_point(i)); }

std::uint64_t SobolDesign::run_seed(std::size_t i) const {
  const Where w = where(i);
  const std::uint64_t r = derive_seed(derive_seed(seed_, kSobolRunStream), std::uint64_t(w.replicate));
  return derive_seed(r, 2 * std::uint64_t(w.row) + (w.matrix == Matrix::B ? 1 : 0));
}

SobolIndices SobolDesign::analyse(const std::vector<double>& y, double confidence) const {
  if (y.size() != size()) throw std::invalid_argument("SobolDesign::analyse: one output per design point");
  const std::size_t k = params_.size(), cols = k + 2;
  std::vector<std::vector<double>> first(k), total(k);
  double variance_sum = 0.0;
  for (int r = 0; r < r_; ++r) {
    const std::size_t base = std::size_t(r) * n_ * cols;
    auto f = [&](int j, std::size_t c) { return y[base + std::size_t(j) * cols + c]; };
    double mean = 0.0;
    for (int j = 0; j < n_; ++j) mean += f(j, 0) + f(j, 1);
    mean /= 2.0 * n_;
    double var = 0.0;
    for (int j = 0; j < n_; ++j) var += (f(j, 0) - mean) * (f(j, 0) - mean) + (f(j, 1) - mean) * (f(j, 1) - mean);
    var /= 2.0 * n_ - 1.0;
    if (!(var > 0.0)) throw std::invalid_argument("SobolDesign::analyse: the output does not vary in a replicate");
    variance_sum += var;
    for (std::size_t p = 0; p < k; ++p) {
      double s1 = 0.0, st = 0.0;
      for (int j = 0; j < n_; ++j) {
        const double fa = f(j, 0), fb = f(j, 1), fab = f(j, 2 + p);
        s1 += (fb - mean) * (fab - fa);
        st += (fa - fab) * (fa - fab);
      }
      first[p].push_back(s1 / n_ / var);
      total[p].push_back(st / (2.0 * n_) / var);
    }
  }
  SobolIndices out;
  out.replicates = r_;
  out.base_samples = n_;
  out.variance = variance_sum / r_;
  for (std::size_t p = 0; p < k; ++p) {
    const MeanInterval s = replicate_interval(first[p], confidence), t = replicate_interval(total[p], confidence);
    out.first.push_back(s.mean);
    out.first_low.push_back(s.low);
    out.first_high.push_back(s.high);
    out.total.push_back(t.mean);
    out.total_low.push_back(t.low);
    out.total_high.push_back(t.high);
  }
  return out;
}

MorrisDesign::MorrisDesign(std::vector<UncertainParameter> params, int trajectories, int levels, std::uint64_t seed)
    : params_(std::move(params)), r_(trajectories), p_(levels), seed_(seed) {
  if (params_.empty()) throw std::invalid_argument("MorrisDesign: needs at least one parameter");
  if (r_ < 2) throw std::invalid_argument("MorrisDesign: trajectories must be >= 2");
  if (p_ < 2 || p_ % 2) throw std::invalid_argument("MorrisDesign: levels must be even and >= 2");
  delta_ = p_ / (2.0 * (p_ - 1));
}

std::size_t MorrisDesign::size() const { return std::size_t(r_) * (params_.size() + 1); }

MorrisDesign::Trajectory MorrisDesign::trajectory(int t) const {
  const int k = int(params_.size());
  Rng rng(derive_seed(derive_seed(seed_, kMorrisStream), std::uint64_t(t)));
  Trajectory tr;
  // Base levels 0 .. p/2 - 1 leave room for a step of Delta = (p/2) / (p - 1) upwards.
  const std::uint64_t base_levels = std::uint64_t(p_ / 2);
  for (int q = 0; q < k; ++q) {
    const double base = double(rng.next_u64() % base_levels) / (p_ - 1);
    const int dir = (rng.next_u64() >> 63) ? 1 : -1;
    tr.direction.push_back(dir);
    tr.start.push_back(dir > 0 ? base : base + delta_);
  }
  tr.order.resize(k);
  for (int q = 0; q < k; ++q) tr.order[q] = q;
  for (int q = k - 1; q > 0; --q) std::swap(tr.order[q], tr.order[rng.next_u64() % std::uint64_t(q + 1)]);
  return tr;
}

MorrisDesign::Step MorrisDesign::step(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("MorrisDesign::step: index past the design");
  const std::size_t per = params_.size() + 1;
  Step s{int(i / per), int(i % per), -1, 0};
  if (s.step > 0) {
    const Trajectory tr = trajectory(s.trajectory);
    s.parameter = tr.order[s.step - 1];
    s.direction = tr.direction[s.parameter];
  }
  return s;
}

std::vector<double> MorrisDesign::unit_point(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("MorrisDesign::unit_point: index past the design");
  const std::size_t per = params_.size() + 1;
  const Trajectory tr = trajectory(int(i / per));
  std::vector<double> u = tr.start;
  for (std::size_t s = 0; s < i % per; ++s) {
    const int q = tr.order[s];
    // The grid value start + direction Delta, rounded to its level (exact grid points for u = 0, 1).
    u[q] = std::round((u[q] + tr.direction[q] * delta_) * (p_ - 1)) / (p_ - 1);
  }
  return u;
}

std::vector<double> MorrisDesign::point(std::size_t i) const { return to_values(params_, unit_point(i)); }

std::uint64_t MorrisDesign::run_seed(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("MorrisDesign::run_seed: index past the design");
  return derive_seed(derive_seed(seed_, kMorrisRunStream), std::uint64_t(i / (params_.size() + 1)));
}

MorrisIndices MorrisDesign::analyse(const std::vector<double>& y) const {
  if (y.size() != size()) throw std::invalid_argument("MorrisDesign::analyse: one output per design point");
  const std::size_t k = params_.size(), per = k + 1;
  std::vector<std::vector<double>> effects(k);
  for (int t = 0; t < r_; ++t) {
    const Trajectory tr = trajectory(t);
    for (std::size_t s = 1; s < per; ++s) {
      const int q = tr.order[s - 1];
      const double dy = y[t * per + s] - y[t * per + s - 1];
      effects[q].push_back(dy / (tr.direction[q] * delta_));
    }
  }
  MorrisIndices out;
  out.trajectories = r_;
  for (std::size_t q = 0; q < k; ++q) {
    double sum = 0.0, abs_sum = 0.0;
    for (double e : effects[q]) {
      sum += e;
      abs_sum += std::fabs(e);
    }
    const double mu = sum / r_, mu_star = abs_sum / r_;
    double ss = 0.0, ss_abs = 0.0;
    for (double e : effects[q]) {
      ss += (e - mu) * (e - mu);
      ss_abs += (std::fabs(e) - mu_star) * (std::fabs(e) - mu_star);
    }
    out.mu.push_back(mu);
    out.mu_star.push_back(mu_star);
    out.sigma.push_back(std::sqrt(ss / (r_ - 1)));
    out.mu_star_se.push_back(std::sqrt(ss_abs / (r_ - 1) / r_));
  }
  return out;
}

}  // namespace inpipe::stats
