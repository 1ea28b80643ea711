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
  std::string no_plot;  // why the plots were skipped, "" when drawn
};

// Writes out/sweep.csv, out/report.md and out/plots/ from the rows of every trial of the study
// (points in the study's order). `how` completes the report's first paragraph ("on 2 threads:
// ..." or "merged from ...").
SweepReport write_sweep_report(const config::Study& study, bool quick, const std::vector<config::TrialPoint>& points,
                               const Rows& rows, const std::string& columns, const std::filesystem::path& out,
                               const std::string& how);

}  // namespace inpipe::study
