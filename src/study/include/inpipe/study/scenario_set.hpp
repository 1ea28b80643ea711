#pragma once
// The scenario-set study (config/scenario_set.hpp) as a study kind: scenario files x seeds x named
// variants of overrides, on the one runner (runner.hpp: threads, shards, resume). Trial i is case
// c, variant v, seed k (i = (c * variants + v) * seeds + k). A trial that throws anything but an
// InputError is a row of outcome `error`; an InputError stops the study. Writes into the output
// directory, besides the row store (kept: a rerun resumes):
//   trials/NNNNNN.yaml  each trial's resolved scenario (`inpipe run` replays it)
//   trials.csv   one row per trial: case, variant, seed, rescue mode, outcome, the largest |s_est - s|,
//                the error at each junction exit, the outcome's detail
//   cases.csv    one row per (case, variant): passed k/n with the Wilson 95 % interval, the outcome
//                counts, the largest junction-exit and s errors
//   report.md    the same table, the seeds of every failure with their details
// Run by benches/monte_carlo when its study file says `kind: scenario_set` (scenario_set_command).
#include <cstddef>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include "inpipe/config/scenario_set.hpp"
#include "inpipe/study/runner.hpp"

namespace inpipe::study {

class ScenarioSetTrials : public TrialList {
 public:
  explicit ScenarioSetTrials(const config::ScenarioSetStudy& study);  // the study must outlive the list
  const StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override;
  config::Scenario scenario(std::size_t i) const override;
  std::string row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const override;
  bool records_run_errors() const override { return true; }

 private:
  const config::ScenarioSetStudy& study_;
  StudyIdentity id_;
};

StudyIdentity scenario_set_identity_template();

// One (case, variant) of the table, counted from trials.csv's rows.
struct CaseSummary {
  std::string case_name, variant, rescue;
  int trials = 0, passed = 0;
  double wilson_low = 0.0, wilson_high = 1.0;        // of passed / trials, 95 %
  std::map<std::string, int> outcomes;               // outcome -> trials
  std::map<std::string, std::vector<long>> seeds;    // outcome other than passed -> its seeds
  double max_abs_s_error_m = 0.0;                    // over the trials
  double max_abs_junction_exit_error_m = -1.0;       // over every junction exit; < 0: none reached
  // Each junction's largest |s_est - s| at its exit over the trials that left it, in route order.
  std::vector<std::pair<std::string, double>> junction_exit_errors_m;
};
// The rows of a trials.csv table (header, rows), in the order their (case, variant) first appear.
// The error columns may be left out (the catalog's pins): the errors are then 0 and none.
std::vector<CaseSummary> case_summaries(const std::string& header, const Rows& rows);
// "passed 15 · unstable 1" in report order (passed first, then the monitor's outcomes, then error).
std::string outcome_counts_text(const CaseSummary& c);
// The markdown table of the summaries: case, variant, passed k/n [low, high], outcomes, errors.
std::string case_table_markdown(const std::vector<CaseSummary>& cases, bool with_errors = true);

RunSummary run_scenario_set(const config::ScenarioSetStudy& study, const RunOptions& opt);
Rows merge_scenario_set(const std::vector<fs::path>& dirs, const fs::path& out);

// benches/monte_carlo's hook: whether its command line is a scenario-set one (the study file says
// `kind: scenario_set`, or `merge` of directories of such a study), and that command run (its exit
// code: 0, or 2 for an InputError, 1 for our bug; the usage is monte_carlo's own).
bool is_scenario_set_command(int argc, char** argv);
int scenario_set_command(int argc, char** argv);

}  // namespace inpipe::study
