#pragma once
// Global sensitivity designs (docs/statistics.md, "Sobol indices" and "Morris screening").
// Both are sampling designs a study runner evaluates and then hands back the outputs:
//   design.size() points; point(i) depends only on (seed, i), so points can be evaluated in any
//   order, on any thread, in shards, and resumed; analyse(outputs) takes outputs[i] = f(point(i)).
// Unit coordinates u in [0, 1]^k are mapped to values by the parameters' inverse CDFs.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inpipe/stats/parameters.hpp"

namespace inpipe::stats {

// ---- Sobol first-order and total indices (Saltelli sampling) ----
// R independent replicate designs of N base rows each. Replicate r, row j draws two independent
// unit rows A_j and B_j (2k numbers from core's Rng seeded by (seed, r, j)); its k + 2 points are
// A_j, B_j and AB^(i)_j = A_j with column i taken from B_j. Point index
// i = ((r N) + j) (k + 2) + c with c = 0 for A, 1 for B, 2 + p for AB^(p).
// Estimators per replicate (V the variance of the 2N outputs of A and B):
//   first order  S_p  = (1/N) sum_j (f(B_j) - m) (f(AB^(p)_j) - f(A_j)) / V   (Saltelli et al. 2010,
//                with the outputs centred on their replicate mean m: the same expectation, as
//                E[f(AB^(p)) - f(A)] = 0, but without the variance a large mean adds)
//   total        ST_p = (1/2N) sum_j (f(A_j) - f(AB^(p)_j))^2 / V         (Jansen 1999)
// The reported index is the mean over replicates; its interval is the Student t interval of that
// mean over the R replicate estimates (independent by construction), so it needs R >= 2.
// Sampling: pseudo-random rows, or the Sobol' sequence (sobol_sequence.hpp; row j of every
// replicate is point j, A in dimensions 1..k, B in k+1..2k, so 2k <= 25) with a random digital
// shift per replicate drawn from (seed, r): each replicate is then an independent, unbiased
// randomized quasi-Monte Carlo design and the replicate t interval stays valid.
struct SobolIndices {
  int replicates = 0, base_samples = 0;
  double variance = 0.0;               // mean over replicates of V
  std::vector<double> first, total;    // per parameter
  std::vector<double> first_low, first_high, total_low, total_high;  // NaN when replicates < 2
};

class SobolDesign {
 public:
  enum class Sampling { pseudo_random, sobol_sequence };
  // base_samples N >= 2, replicates R >= 1, at least one parameter (at most 12 with the Sobol'
  // sequence); std::invalid_argument otherwise.
  SobolDesign(std::vector<UncertainParameter> params, int base_samples, int replicates, std::uint64_t seed,
              Sampling sampling = Sampling::pseudo_random);
  std::size_t size() const;  // R N (k + 2) points
  enum class Matrix { A, B, AB };
  struct Where {
    int replicate, row;
    Matrix matrix;
    int parameter;  // for AB: the column taken from B; -1 otherwise
  };
  Where where(std::size_t i) const;
  std::vector<double> unit_point(std::size_t i) const;  // in (0, 1)^k
  std::vector<double> point(std::size_t i) const;       // parameter values
  // The seed of the simulation's own random streams (sensor noise) for point i: one seed for A_j
  // and all AB^(p)_j, another for B_j, so that the noise acts as one more input of the A set
  // (unreported; its share is what the indices leave) instead of independent noise per point,
  // which would inflate every total index.
  std::uint64_t run_seed(std::size_t i) const;
  const std::vector<UncertainParameter>& parameters() const { return params_; }
  // outputs.size() == size(); std::invalid_argument otherwise, or when a replicate has zero variance.
  SobolIndices analyse(const std::vector<double>& outputs, double confidence = 0.95) const;

 private:
  std::vector<UncertainParameter> params_;
  int n_, r_;
  std::uint64_t seed_;
  Sampling sampling_;
};

// ---- Morris elementary effects ----
// r trajectories on a p-level grid {0, 1/(p-1), ..., 1} of the unit cube (p even), step
// Delta = p / (2 (p - 1)). Trajectory t (core's Rng seeded by (seed, t)) draws a base point on the
// grid levels that leave room for a step, a direction per parameter and an order of the
// parameters; its k + 1 points move one parameter by Delta at a time. Point index i = t (k + 1) + s.
// The elementary effect of the parameter moved at step s is (f(x + Delta e_p) - f(x)) / Delta in
// unit coordinates, i.e. per whole quantile range of the parameter.
//   mu = mean of the r effects, mu* = mean of their absolute values (Campolongo et al. 2007),
//   sigma = their sample standard deviation (Morris 1991): large for interactions or nonlinearity.
struct MorrisIndices {
  int trajectories = 0;
  std::vector<double> mu, mu_star, sigma;  // per parameter
  std::vector<double> mu_star_se;          // sd(|EE|) / sqrt(r): the standard error of mu*
};

class MorrisDesign {
 public:
  // trajectories >= 2, levels even >= 2, at least one parameter; std::invalid_argument otherwise.
  MorrisDesign(std::vector<UncertainParameter> params, int trajectories, int levels, std::uint64_t seed);
  std::size_t size() const;  // r (k + 1)
  double delta() const { return delta_; }
  std::vector<double> unit_point(std::size_t i) const;  // on the grid, in [0, 1]^k
  std::vector<double> point(std::size_t i) const;
  // The seed of the simulation's own random streams for point i: the same along a trajectory, so an
  // elementary effect compares two runs with the same noise (common random numbers).
  std::uint64_t run_seed(std::size_t i) const;
  // The parameter moved between point i - 1 and point i of its trajectory, and the sign of the move;
  // parameter -1 for a trajectory's first point.
  struct Step {
    int trajectory, step, parameter, direction;
  };
  Step step(std::size_t i) const;
  const std::vector<UncertainParameter>& parameters() const { return params_; }
  MorrisIndices analyse(const std::vector<double>& outputs) const;

 private:
  struct Trajectory {
    std::vector<double> start;  // unit coordinates of point 0
    std::vector<int> order, direction;
  };
  Trajectory trajectory(int t) const;
  std::vector<UncertainParameter> params_;
  int r_, p_;
  double delta_;
  std::uint64_t seed_;
};

}  // namespace inpipe::stats
