#pragma once
// Subset simulation of a Monte Carlo study (design.method subset; private to the study module):
// stats::SubsetSimulation driven through the runner, one batch at a time. Batch b's points are a
// fixed list given the margins of batches 0..b-1, so batch b is a study of its own in
// DIR/batches/NNNN (its store, resumable, on any number of threads) and a rerun with the same
// --out recomputes the same batches and resumes each. The margin of a point is
// g = threshold - value (largest-value margins) or value - threshold (smallest-value), from its
// row; failure is g <= 0. Writes DIR/subset.csv (every evaluated point: batch, level, chain, step,
// its values, outcome, margin value, g) and DIR/report.md (the estimate, its interval, the levels).
// Every point runs with one simulation seed (docs/statistics.md section 7).
#include "inpipe/config/mc_study.hpp"
#include "inpipe/study/runner.hpp"

namespace inpipe::study {

// The runner's options apply but the shard: a subset simulation runs its levels in order, so
// --shard i/N with N > 1 is an InputError naming --shard.
RunSummary run_mc_subset(const config::McStudy& study, const RunOptions& opt);

}  // namespace inpipe::study
