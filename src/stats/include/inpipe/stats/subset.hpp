#pragma once
// Subset simulation for rare failures (Au & Beck 2001; docs/statistics.md, "Subset simulation").
// Failure is a continuous margin g(x) <= 0. The uncertain parameters are independent and mapped
// to standard normal space: x_p = F_p^-1(Phi(u_p)), u ~ N(0, I). P(g <= 0) is written as a product
// of conditional probabilities of nested events {g <= b_1} > {g <= b_2} > ... > {g <= 0}:
//   level 0: N independent points; b_1 = the (p0 N)-th smallest margin;
//   level l >= 1: the p0 N points with margins <= b_l seed p0 N Markov chains of length 1/p0
//     (modified Metropolis, component-wise, Gaussian proposals), which sample the region
//     {g <= b_l}; b_{l+1} = the (p0 N)-th smallest margin among its N points;
//   the last level is the first whose N points hold at least p0 N failures (or the level cap):
//   P = p0^L * (failures among its N points) / N, L the number of intermediate levels.
//
// The estimator never calls g: a study runner drives it in batches of independent points,
//   while (!ss.done()) { auto& b = ss.batch(); margins = evaluate(b, in parallel); ss.submit(margins); }
// Level 0 is one batch of N points; each later level is 1/p0 - 1 batches, one Markov step of
// every chain each (a chain's candidate that moved no component is not evaluated and not in the
// batch). Every random number of point (level, chain, step) comes from core's Rng seeded by
// (seed, level, chain, step), and seeds are chosen by sorting (margin, sample index), so the same
// seed and margins give the same batches and estimate in any evaluation order or thread count.
#include <cstdint>
#include <vector>

#include "inpipe/stats/distributions.hpp"
#include "inpipe/stats/parameters.hpp"

namespace inpipe::stats {

struct SubsetOptions {
  int samples_per_level = 1000;  // N; p0 N and 1/p0 must be whole numbers
  double p0 = 0.1;               // conditional probability of each intermediate level
  int max_levels = 12;           // cap on levels (level 0 included): P >= p0^(max_levels-1) / N resolvable
  double proposal_sd = 1.0;      // of the component-wise Gaussian proposal in standard normal space
  std::uint64_t seed = 1;
  double z = kZ95;               // of the reported interval
};

struct SubsetPoint {
  int level = 0, chain = 0, step = 0;  // level 0: chain = sample index, step 0
  std::vector<double> u;               // standard normal coordinates
  std::vector<double> x;               // parameter values F^-1(Phi(u))
};

struct SubsetLevel {
  double threshold = 0.0;       // b of the event this level's points estimate (0 at the last level)
  double probability = 0.0;     // the conditional probability estimate (p0, or failures / N at the last)
  double gamma = 0.0;           // chain correlation factor (0 at level 0)
  double cov = 0.0;             // its coefficient of variation sqrt((1 - P) / (N P) (1 + gamma))
};

struct SubsetResult {
  double probability = 0.0;     // P(g <= 0)
  // Coefficient of variation of P: `cov` treats the levels as uncorrelated (sqrt of the sum of the
  // levels' squared c.o.v., Au & Beck's usual figure); `cov_upper` as fully correlated (the sum
  // of the levels' c.o.v.), the bound Au & Beck give for the other extreme.
  double cov = 0.0, cov_upper = 0.0;
  // Interval: lognormal with the conservative c.o.v.: P exp(-/+ z sqrt(ln(1 + cov_upper^2))).
  double low = 0.0, high = 0.0;
  std::vector<SubsetLevel> levels;
  long evaluations = 0;         // margins submitted
  bool reached_max_levels = false;  // stopped by the cap: the last level held fewer than p0 N failures
};

class SubsetSimulation {
 public:
  // At least one parameter; N >= 2, 0 < p0 < 1 with p0 N and 1/p0 whole, max_levels >= 1,
  // proposal_sd > 0; std::invalid_argument otherwise.
  SubsetSimulation(std::vector<UncertainParameter> params, SubsetOptions options);
  bool done() const { return done_; }
  // The points to evaluate next (empty once done).
  const std::vector<SubsetPoint>& batch() const { return batch_; }
  // The margins g(x) of batch() in its order; std::invalid_argument on a size mismatch or NaN,
  // std::logic_error when done.
  void submit(const std::vector<double>& margins);
  // std::logic_error before done().
  SubsetResult result() const;

 private:
  struct State {
    std::vector<double> u;
    double g;
  };
  void start_level0();
  void close_level();
  void next_chain_step();
  SubsetPoint make_point(int level, int chain, int step, std::vector<double> u) const;

  std::vector<UncertainParameter> params_;
  SubsetOptions opt_;
  int seeds_per_level_, chain_length_;
  int level_ = 0, step_ = 0;
  double threshold_ = 0.0;             // b of the current level's region (level >= 1)
  std::vector<std::vector<State>> chains_;  // current level: chains_[c][s]
  std::vector<SubsetPoint> batch_;
  std::vector<int> batch_chain_;       // chain of each batch point
  std::vector<State> candidates_;      // this step's candidate per chain (u, g unknown)
  std::vector<SubsetLevel> levels_;
  long evaluations_ = 0;
  bool done_ = false, capped_ = false;
  double final_probability_ = 0.0;
};

}  // namespace inpipe::stats
