#pragma once
// The one runner of every study kind: a fixed list of trials -> for each trial of this shard not
// yet in the row store, on a few threads: its scenario, written resolved (trials/...yaml, which
// `inpipe run` replays), its assets, the full loop, its row appended to the journal. A trial's
// row depends only on (study, index), so the rows are the same on any number of threads, any
// sharding, and across interruptions (store.hpp).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/study/artefact.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe::study {

// How a trial's run ended: its result, or the message of the exception it threw (when the kind
// records run errors as rows; result is then null).
struct TrialRun {
  const sim::RunResult* result = nullptr;
  std::string error;
  const sim::Assets* assets = nullptr;  // the run's assets (null when building them threw)
  // When the kind checks artefacts and the run failed: the artefact reruns (artefact.hpp), in
  // order; empty otherwise.
  std::vector<Rerun> reruns;
};

// A study kind as the runner sees it.
class TrialList {
 public:
  virtual ~TrialList() = default;
  // The study's identity for shard.meta: trials is the size of the list, columns the rows' header.
  virtual const StudyIdentity& identity() const = 0;
  // Where trial i's resolved scenario goes, relative to the output directory ("trials/0007.yaml").
  virtual std::string scenario_file(std::size_t i) const = 0;
  // Trial i's scenario. An InputError (the trial makes an invalid scenario) stops the study.
  virtual config::Scenario scenario(std::size_t i) const = 0;
  // Trial i's row: one CSV record on one line whose first field is i, its fields of the types
  // identity().types names (the runner checks it: a row that is not is our bug, std::logic_error).
  virtual std::string row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const = 0;
  // true: an exception other than InputError while building the assets or running becomes a row
  // (TrialRun::error) and the study goes on; false: it stops the study.
  virtual bool records_run_errors() const { return false; }
  // true: trial i, when its run ends in a failure (any outcome but passed), is run again at half
  // the time step and at a converged solver setting (artefact.hpp) before its row is made.
  virtual bool checks_artefacts(std::size_t /*i*/) const { return false; }
};

struct RunOptions {
  fs::path out;          // the output directory (created)
  int threads = 1;       // workers, >= 1
  Shard shard;           // which trials this process runs
  bool progress = false; // a progress line on stderr (done/total, trials/s, time left)
  // The caller's lock of out (a kind holds it while it also writes its outputs); null: run_shard
  // locks out itself for the time it runs.
  const DirLock* lock = nullptr;
  // Called with (trials of this shard done, of this shard in all) on the calling thread about every
  // 250 ms while the trials run, and once at the end (the Python bindings' progress callback).
  std::function<void(std::size_t done, std::size_t total)> on_progress;
};

struct RunSummary {
  Rows rows;               // every row of this shard, finished here or before
  std::size_t ran = 0;     // trials run by this call
  std::size_t resumed = 0; // rows found in the store
  std::vector<BadLine> discarded;  // journal lines not trusted (their trials ran again)
  int threads = 0;         // workers used
  double wall_s = 0.0;     // of this call's trials
};

// Runs the shard's trials that the store in opt.out does not hold yet. The directory is locked
// first, unless opt.lock holds it (another run in it: InputError naming --out). A new directory gets the store's metadata;
// one of another study or shard is refused (InputError naming --out). Journal lines that are cut
// off, torn or malformed are discarded, each said on stderr, and their trials run again. A trial
// that stops the study is rethrown (the lowest index) after the others in flight have finished;
// the rows finished so far stay in the journal.
RunSummary run_shard(const TrialList& list, const RunOptions& opt);

// The text of a table: the header line, then every row, in index order.
std::string table_text(const std::string& header, const Rows& rows);

}  // namespace inpipe::study
