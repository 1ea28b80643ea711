#pragma once
// The obstacle sweep (config/study.hpp) as a study kind: trial i is the i-th TrialPoint of the
// study (obstacle, height, rescue mode, replicate), its scenario config::trial_scenario. Writes,
// besides the row store (store.hpp), into the output directory:
//   trials/NNNN.yaml  each trial's resolved scenario (4 digits, more for 10,000 trials or more)
//   trials.csv        one row per trial: its seed, outcome, the artefact check of a failure (its
//                     reruns' outcomes and verdict, artefact.hpp), and the command that replays it
//   sweep.csv         one row per (obstacle, height, rescue mode): trials, negotiated, rate,
//                     Wilson 95 % interval, and the count of each failure outcome
//   report.md         rate-against-height plots with interval bands (plots/, gnuplot), the
//                     critical height (rate 50 %, interpolated) per mode, the failure outcomes
//   run-info.json     how the last run or merge went (threads, wall time, trials run and resumed)
// A shard (i/N with N > 1) writes trials.csv of its own trials and keeps its store; merging the
// shards writes the directory one unsharded run writes, byte for byte but for run-info.json. An
// unsharded run removes its store once it is complete.
#include <cstddef>
#include <string>
#include <vector>

#include "inpipe/config/study.hpp"
#include "inpipe/study/runner.hpp"

namespace inpipe::study {

class SweepTrials : public TrialList {
 public:
  // The study must outlive the list.
  SweepTrials(const config::Study& study, bool quick);
  const StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override;
  config::Scenario scenario(std::size_t i) const override;
  std::string row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const override;
  // Every failure, when the study's artefact_check is on (artefact.hpp).
  bool checks_artefacts(std::size_t) const override { return study_.artefact_check; }

  const config::Study& study() const { return study_; }
  bool quick() const { return quick_; }
  const std::vector<config::TrialPoint>& points() const { return points_; }

 private:
  const config::Study& study_;
  bool quick_;
  std::vector<config::TrialPoint> points_;
  StudyIdentity id_;
};

// The metadata format line of sweep shards, and the identity a merge expects.
StudyIdentity sweep_identity_template();

struct SweepResult {
  RunSummary run;              // the rows and how this call ran (empty for a merge)
  bool complete = false;       // every trial of the study: sweep.csv and report.md were written
  std::string sweep_csv;       // its text, when complete
  std::string table;           // the rates and critical heights for a terminal, when complete
  std::string no_plot;         // why the plots were skipped ("" when drawn or not complete)
};

// Runs the study's trials of opt.shard into opt.out (resuming from its store) and writes the
// outputs above.
SweepResult run_sweep(const config::Study& study, bool quick, const RunOptions& opt);

// Merges shard directories of one sweep into out. The study is loaded again from the file its
// metadata names (the compiled-in default for "<embedded default study>") and must give the
// shards' trials (the same hash), else InputError.
SweepResult merge_sweep(const std::vector<fs::path>& dirs, const fs::path& out);

}  // namespace inpipe::study
