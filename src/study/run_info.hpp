#pragma once
// run-info.json of a study directory: how the last run or merge into it went (threads, wall time,
// trials run and resumed, journal lines discarded, host, when). Everything that differs between
// two runs of one study goes here and nowhere else, so that report.md, trials.csv, sweep.csv and
// shard.meta are the same bytes however the study was run (private to the study module).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "inpipe/study/runner.hpp"

namespace inpipe::study {

struct RunInfo {
  std::string program;                   // "monte_carlo", "obstacle_sweep"
  std::string shard;                     // "i/N" (a merge: "0/1")
  const RunSummary* run = nullptr;       // a run's summary; null for a merge
  std::vector<std::string> merged_from;  // a merge's inputs
  std::size_t trials = 0;                // rows in the directory after it
};

// Writes out/run-info.json.
void write_run_info(const std::filesystem::path& out, const RunInfo& info);

}  // namespace inpipe::study
