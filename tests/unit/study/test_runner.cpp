// The runner in-process on a tiny list of short trials (the default scenario cut to 0.25 s, each
// trial its own seed): on 1 and on 2 threads the rows are those of running each trial directly
// (sim::build_assets + sim::run, no runner); three shards merge to the same rows and scenario
// files; a journal cut after two rows and half a third resumes by running exactly the missing
// trials; a directory of another study or shard is refused; a trial that stops the study keeps
// the rows before it.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/study/runner.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe;
using namespace inpipe::study;

// n short trials; remembers which indices it ran. fail_at: scenario(fail_at) throws InputError.
class TinyList : public TrialList {
 public:
  explicit TinyList(std::size_t n, std::size_t fail_at = static_cast<std::size_t>(-1)) : fail_at_(fail_at) {
    id_.format = "inpipe-test-shard 1";
    id_.program = "test_study";
    id_.name = "tiny";
    id_.file = "<test>";
    id_.hash = "0123456789abcdef";
    id_.trials = n;
    id_.columns = "trial,seed,outcome,sim_time_s,distance_m";
    id_.types = {FieldType::integer, FieldType::integer, FieldType::word, FieldType::number, FieldType::number};
    base_ = config::default_scenario();
    base_.start.settle_s = 0.1;
    base_.goal.timeout_s = 0.25;
  }
  const StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override { return format("trials/%04zu.yaml", i); }
  config::Scenario scenario(std::size_t i) const override {
    if (i == fail_at_) throw InputError("<test>", "trial " + std::to_string(i), "made to fail");
    config::Scenario sc = base_;
    sc.name = "tiny_" + std::to_string(i);
    sc.sim.seed = derive_seed(3, i);
    return sc;
  }
  std::string row(std::size_t i, const config::Scenario& sc, const TrialRun& run) const override {
    {
      const std::lock_guard<std::mutex> lock(mu_);
      ran_.push_back(i);
    }
    return expected_row(i, sc, *run.result);
  }
  static std::string expected_row(std::size_t i, const config::Scenario& sc, const sim::RunResult& r) {
    return std::to_string(i) + "," + std::to_string(sc.sim.seed) + "," + sim::to_string(r.outcome) + "," +
           format("%.6f", r.sim_time_s) + "," + format("%.9f", r.distance_m);
  }
  std::vector<std::size_t> ran() const {
    const std::lock_guard<std::mutex> lock(mu_);
    std::vector<std::size_t> v = ran_;
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  StudyIdentity id_;
  config::Scenario base_;
  std::size_t fail_at_;
  mutable std::mutex mu_;
  mutable std::vector<std::size_t> ran_;
};

RunOptions options(const fs::path& out, int threads, Shard shard = {}) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = shard;
  return o;
}

// The rows of running each trial directly, without the runner.
Rows direct_rows(const TinyList& list) {
  Rows rows;
  for (std::size_t i = 0; i < list.identity().trials; ++i) {
    const config::Scenario sc = list.scenario(i);
    rows[i] = TinyList::expected_row(i, sc, sim::run(sim::build_assets(sc)));
  }
  return rows;
}

class Runner : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_dir(); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(Runner, OneAndTwoThreadsGiveTheRowsOfDirectRuns) {
  const TinyList one_list(4), two_list(4);
  const RunSummary one = run_shard(one_list, options(dir_ / "one", 1));
  const RunSummary two = run_shard(two_list, options(dir_ / "two", 2));
  EXPECT_EQ(one.ran, 4u);
  EXPECT_EQ(one.resumed, 0u);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  EXPECT_EQ(one.rows, two.rows);
  EXPECT_EQ(one.rows, direct_rows(one_list));
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string file = one_list.scenario_file(i);
    EXPECT_EQ(read_text(dir_ / "one" / file), config::write_resolved_yaml(one_list.scenario(i))) << file;
    EXPECT_EQ(read_text(dir_ / "two" / file), read_text(dir_ / "one" / file)) << file;
  }
  // The journal holds every row once (in completion order).
  const ShardMeta meta{one_list.identity(), Shard{}};
  EXPECT_EQ(read_journal(dir_ / "two", meta, JournalMode::strict).rows, two.rows);
  EXPECT_EQ(two_list.ran(), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST_F(Runner, ShardsMergeToTheRowsOfOneRun) {
  const TinyList list(5);
  const RunSummary single = run_shard(list, options(dir_ / "single", 2));
  std::vector<fs::path> dirs;
  for (int k = 0; k < 3; ++k) {
    const TinyList shard_list(5);
    dirs.push_back(dir_ / ("s" + std::to_string(k)));
    const RunSummary s = run_shard(shard_list, options(dirs.back(), 1, Shard{k, 3}));
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(k); i < 5; i += 3) mine.push_back(i);
    EXPECT_EQ(shard_list.ran(), mine) << "shard " << k;
    EXPECT_EQ(s.rows.size(), mine.size());
  }
  const Merged m = merge_shards({dirs[2], dirs[0], dirs[1]}, dir_ / "merged", list.identity());
  EXPECT_EQ(m.rows, single.rows);
  copy_scenarios(m, dir_ / "merged", [&](std::size_t i) { return list.scenario_file(i); });
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(read_text(dir_ / "merged" / list.scenario_file(i)), read_text(dir_ / "single" / list.scenario_file(i)));
  EXPECT_EQ(table_text("h", m.rows), "h\n" + rows_text(single.rows));
}

TEST_F(Runner, ACutJournalResumesWithOnlyTheMissingTrials) {
  const TinyList first(5);
  const RunSummary full = run_shard(first, options(dir_ / "run", 2));
  // The state of a run killed while writing its third row.
  const std::vector<std::string> records = csv_records(read_text(dir_ / "run" / kRowsName));
  ASSERT_EQ(records.size(), 5u);
  write_text(dir_ / "run" / kRowsName, records[0] + "\n" + records[1] + "\n" + records[2].substr(0, 7));
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < 5; ++i)
    if (csv_fields(records[0])[0] != std::to_string(i) && csv_fields(records[1])[0] != std::to_string(i)) missing.push_back(i);

  const TinyList again(5);
  const RunSummary resumed = run_shard(again, options(dir_ / "run", 2));
  EXPECT_EQ(resumed.resumed, 2u);
  EXPECT_EQ(resumed.ran, 3u);
  EXPECT_EQ(again.ran(), missing);
  EXPECT_EQ(resumed.rows, full.rows);
  EXPECT_EQ(csv_records(read_text(dir_ / "run" / kRowsName)).size(), 5u);  // the half row is gone

  const TinyList done(5);
  const RunSummary nothing = run_shard(done, options(dir_ / "run", 2));
  EXPECT_EQ(nothing.ran, 0u);
  EXPECT_TRUE(done.ran().empty());
  EXPECT_EQ(nothing.rows, full.rows);
}

TEST_F(Runner, ADirectoryOfAnotherShardOrStudyIsRefused) {
  const TinyList list(2);
  run_shard(list, options(dir_ / "s0", 1, Shard{0, 2}));
  try {
    run_shard(list, options(dir_ / "s0", 1, Shard{1, 2}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "--out");
    EXPECT_NE(std::string(e.what()).find("holds shard 0/2 of 2 trials of study tiny"), std::string::npos) << e.what();
  }
  const TinyList longer(3);
  EXPECT_THROW(run_shard(longer, options(dir_ / "s0", 1, Shard{0, 2})), InputError);
  EXPECT_THROW(run_shard(list, options(dir_ / "x", 1, Shard{0, 3})), InputError);  // more shards than trials
}

TEST_F(Runner, ATrialThatStopsTheStudyKeepsTheRowsBeforeIt) {
  const TinyList failing(4, 2);
  try {
    run_shard(failing, options(dir_ / "run", 2));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "trial 2");
  }
  // Indices below the failing one always run; 3 may or may not have.
  const Rows kept = read_journal(dir_ / "run", ShardMeta{failing.identity(), Shard{}}, JournalMode::strict).rows;
  EXPECT_TRUE(kept.count(0) && kept.count(1) && !kept.count(2)) << rows_text(kept);
  const TinyList fixed(4);
  const RunSummary rest = run_shard(fixed, options(dir_ / "run", 1));
  EXPECT_EQ(rest.resumed, kept.size());
  EXPECT_EQ(rest.rows, direct_rows(fixed));
}

}  // namespace
