#pragma once
// The sweep's tables and report, made from its rows alone (private to the study module).
#include <filesystem>
#include <string>
#include <vector>

#include "inpipe/config/study.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe::study {

// trials.csv: the rows with the scenario file and the replay command of each trial appended.
// scenario_file(i) is relative to out.
std::string sweep_trials_csv(const std::string& columns, const Rows& rows, const std::filesystem::path& out,
                             const std::vector<std::string>& scenario_files);

struct SweepReport {
  std::string sweep_csv;
  std::string table;    // for a terminal: the rate at each height per obstacle and mode, the critical heights
  std::string no_plot;  // why the plots were skipped, "" when drawn
};

// Writes out/sweep.csv, out/report.md and out/plots/ from the rows of every trial of the study
// (points in the study's order). Nothing in them depends on how the rows were made (threads,
// shards, resumes, wall time: run-info.json has those).
SweepReport write_sweep_report(const config::Study& study, bool quick, const std::vector<config::TrialPoint>& points,
                               const Rows& rows, const std::string& columns, const std::filesystem::path& out);

}  // namespace inpipe::study
