#pragma once
// The Monte Carlo study (config/mc_study.hpp) as a study kind: trial i draws each uncertain
// parameter (config::mc_draw), applies the values to the base scenario (mc_trial_scenario) and
// runs it. A trial that throws anything but an InputError while building or running is a row of
// outcome `error` (the message in outcome_detail) and the others go on; an InputError (the drawn
// values make an invalid scenario) stops the study. Writes, besides the row store (store.hpp,
// kept: a rerun resumes), into the output directory:
//   trials/NNNNNN.yaml  each trial's resolved scenario: `inpipe run DIR/trials/NNNNNN.yaml` replays it
//   trials.csv     when every trial of the shard is done: the header and the rows by trial index
//   report.md      outcome rates (Wilson 95 %), what separates failures from passes, the worst
//                  trials with their replay commands, plots (plots/, gnuplot; skipped without it)
// A shard writes these for its own trials; merging the shards writes what one unsharded run writes.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "inpipe/config/mc_study.hpp"
#include "inpipe/study/runner.hpp"

namespace inpipe::study {

class McPoints;  // the study's design: values and seed of each trial (mc_design.hpp)

class McTrials : public TrialList {
 public:
  // The first `trials` trials of the study (its own count when 0); a sobol or morris design has
  // its own count, and `trials` > 0 is an InputError naming --trials. The study must outlive the list.
  McTrials(const config::McStudy& study, std::size_t trials);
  const StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override;
  config::Scenario scenario(std::size_t i) const override;
  std::string row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const override;
  bool records_run_errors() const override { return true; }
  // The plain sample's failures; a sensitivity design's points are not rerun.
  bool checks_artefacts(std::size_t i) const override;
  std::vector<double> values(std::size_t i) const;  // trial i's parameter values
  // The row of trial i run with these parameter values (row() with values(i); subset batches).
  std::string row_with(std::size_t i, const config::Scenario& scenario, const TrialRun& run,
                       const std::vector<double>& values) const;
  const McPoints& points() const { return *points_; }

 private:
  const config::McStudy& study_;
  std::shared_ptr<const McPoints> points_;
  StudyIdentity id_;
};

// The metadata format line of Monte Carlo shards, and the identity a merge expects.
StudyIdentity mc_identity_template();
// "trials/NNNNNN.yaml": six digits, a million trials at most.
std::string mc_scenario_file(std::size_t i);

// Runs the shard's trials into opt.out (resuming from its store) and writes trials.csv and
// report.md; returns how it ran.
RunSummary run_monte_carlo(const config::McStudy& study, std::size_t trials, const RunOptions& opt);

// Merges shard directories of one study into out (the report from the rows alone: the study file
// is not read again). Returns the merged rows.
Rows merge_monte_carlo(const std::vector<fs::path>& dirs, const fs::path& out);

}  // namespace inpipe::study
