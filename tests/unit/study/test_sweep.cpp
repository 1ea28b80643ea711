// The sweep kind end to end on a tiny study (one weld bead at 1 and 6 mm, rescue off, one seed):
// one thread and two write the same files; two shards merged write the directory of the single
// run byte for byte (report.md included; only run-info.json says how each ran); sweep.csv's counts are
// those of trials.csv's outcomes; a complete unsharded run keeps no store; a merge refuses a study
// file that changed since the shards ran.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/stats/paired.hpp"
#include "inpipe/study/artefact.hpp"
#include "inpipe/study/sweep.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe;
using namespace inpipe::study;

const char* const kTinyStudy = R"(name: tiny
base_scenario: default
seed: 7
seeds: 1
quick_seeds: 1
rescue: [off]
obstacle_at_s_m: 0.8
goal_past_obstacle_m: 0.2
timeout_margin_s: 3
obstacles:
  - name: weld_bead
    obstacle: {kind: weld_bead, length_mm: 10}
    heights_mm: [1, 6]
    quick_heights_mm: [1, 6]
)";

RunOptions options(const fs::path& out, int threads, Shard shard = {}) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = shard;
  return o;
}

// Every file of a equals the one of b but run-info.json, and they hold the same files.
void expect_same_directory(const fs::path& a, const fs::path& b) {
  const std::set<std::string> fa = files_under(a), fb = files_under(b);
  EXPECT_EQ(fa, fb);
  EXPECT_TRUE(fa.count("report.md") && fa.count("run-info.json"));
  for (const std::string& f : fa) {
    if (f != "run-info.json") {
      EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
    }
  }
}

class SweepKind : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir();
    write_text(dir_ / "tiny.yaml", kTinyStudy);
    study_ = config::load_study_file((dir_ / "tiny.yaml").string());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
  config::Study study_;
};

TEST_F(SweepKind, ThreadsAndMergedShardsWriteTheSameDirectory) {
  const fs::path sw = dir_ / "sw";
  const SweepResult one = run_sweep(study_, false, options(sw, 1));
  ASSERT_TRUE(one.complete);
  EXPECT_FALSE(fs::exists(sw / kMetaName));  // a complete unsharded run keeps no store
  EXPECT_FALSE(fs::exists(sw / kRowsName));
  for (const char* f : {"sweep.csv", "trials.csv", "report.md", "trials/0000.yaml", "trials/0001.yaml"})
    EXPECT_TRUE(fs::exists(sw / f)) << f;
  EXPECT_EQ(read_text(sw / "sweep.csv"), one.sweep_csv);
  fs::rename(sw, dir_ / "single");

  const SweepResult two = run_sweep(study_, false, options(sw, 2));
  EXPECT_EQ(two.run.threads, 2);
  expect_same_directory(dir_ / "single", sw);
  fs::remove_all(sw);

  // Two shards, then merged into the single run's path (trials.csv names the output directory).
  const SweepResult s0 = run_sweep(study_, false, options(dir_ / "s0", 1, Shard{0, 2}));
  const SweepResult s1 = run_sweep(study_, false, options(dir_ / "s1", 1, Shard{1, 2}));
  EXPECT_FALSE(s0.complete);
  EXPECT_FALSE(fs::exists(dir_ / "s0/sweep.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "s1" / kMetaName));
  EXPECT_EQ(s1.run.rows.size(), 1u);
  const SweepResult merged = merge_sweep({dir_ / "s1", dir_ / "s0"}, sw);
  ASSERT_TRUE(merged.complete);
  EXPECT_EQ(merged.sweep_csv, one.sweep_csv);
  expect_same_directory(dir_ / "single", sw);
  // How each ran is in run-info.json: the threads of a run, the inputs of a merge.
  EXPECT_NE(read_text(dir_ / "single/run-info.json").find("\"threads\": 1"), std::string::npos);
  EXPECT_NE(read_text(sw / "run-info.json").find("\"merged_from\": [\n    \"" + (dir_ / "s1").string()), std::string::npos)
      << read_text(sw / "run-info.json");
}

// The artefact check in the sweep: a 1 mm bead passes, a 40 mm one (a ninth of the bore) fails.
// The failure's row holds the outcomes of its two reruns, which are those of running
// artefact_reruns on its scenario directly, and the verdict artefact_verdict gives; report.md counts
// it (held / artefact per obstacle, height and mode); 1 and 2 threads and merged shards write the
// same directory; with artefact_check: false nothing is rerun and the study is another study.
TEST_F(SweepKind, TheArtefactCheckRerunsEveryFailureAndTheReportCountsIt) {
  std::string text = kTinyStudy;
  text.replace(text.find("heights_mm: [1, 6]"), 18, "heights_mm: [1, 40]");
  write_text(dir_ / "tall.yaml", text);
  const config::Study st = config::load_study_file((dir_ / "tall.yaml").string());
  ASSERT_TRUE(st.artefact_check);  // the default
  const fs::path sw = dir_ / "sw";
  const SweepResult one = run_sweep(st, false, options(sw, 1));
  ASSERT_TRUE(one.complete);
  const std::vector<std::string> trials = csv_records(read_text(sw / "trials.csv"));
  ASSERT_EQ(trials.size(), 3u);
  const std::vector<std::string> head = csv_fields(trials[0]);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::vector<std::string> pass = csv_fields(trials[1]), fail = csv_fields(trials[2]);
  ASSERT_EQ(pass[col("outcome")], "passed") << trials[1];
  ASSERT_NE(fail[col("outcome")], "passed") << trials[2];
  for (const char* c : {"half_step_outcome", "converged_solver_outcome", "artefact_check"})
    EXPECT_EQ(pass[col(c)], "-") << c;
  const SweepTrials list(st, false);
  const std::vector<Rerun> direct = artefact_reruns(list.scenario(1));
  ASSERT_EQ(direct.size(), 2u);
  EXPECT_EQ(fail[col("half_step_outcome")], direct[0].outcome);
  EXPECT_EQ(fail[col("converged_solver_outcome")], direct[1].outcome);
  const std::string verdict = artefact_verdict(fail[col("outcome")], direct);
  EXPECT_EQ(fail[col("artefact_check")], verdict);
  const std::string md = read_text(sw / "report.md");
  const bool held = verdict == "held";
  EXPECT_NE(md.find(format("Failures checked: 1; held at both reruns: %d; numerical artefacts: %d.", held ? 1 : 0,
                           held ? 0 : 1)),
            std::string::npos) << md;
  EXPECT_NE(md.find(format("| weld_bead | 40 | off | 1 | %d | %d |", held ? 1 : 0, held ? 0 : 1)), std::string::npos)
      << md;
  EXPECT_NE(one.table.find("Artefact check (half step, converged solver): 1 failures"), std::string::npos) << one.table;
  fs::rename(sw, dir_ / "single");
  run_sweep(st, false, options(sw, 2));
  expect_same_directory(dir_ / "single", sw);
  fs::remove_all(sw);
  run_sweep(st, false, options(dir_ / "s0", 1, Shard{0, 2}));
  run_sweep(st, false, options(dir_ / "s1", 2, Shard{1, 2}));
  ASSERT_TRUE(merge_sweep({dir_ / "s0", dir_ / "s1"}, sw).complete);
  expect_same_directory(dir_ / "single", sw);

  write_text(dir_ / "unchecked.yaml", text + "artefact_check: false\n");
  const config::Study off = config::load_study_file((dir_ / "unchecked.yaml").string());
  EXPECT_FALSE(off.artefact_check);
  EXPECT_NE(SweepTrials(off, false).identity().hash, list.identity().hash);
  run_sweep(off, false, options(dir_ / "off", 1));
  const std::vector<std::string> f = csv_fields(csv_records(read_text(dir_ / "off/trials.csv")).at(2));
  EXPECT_EQ(f[col("outcome")], fail[col("outcome")]);
  EXPECT_EQ(f[col("artefact_check")], "-");
  EXPECT_NE(read_text(dir_ / "off/report.md").find("Not run (the study's artefact_check: false)"), std::string::npos);
}

TEST_F(SweepKind, SweepCountsAreTheOutcomesOfTheTrials) {
  const SweepResult r = run_sweep(study_, true, options(dir_ / "sw", 2));
  ASSERT_TRUE(r.complete);
  // Count trials.csv's outcomes per (obstacle, height, rescue) by hand.
  std::map<std::string, std::map<std::string, int>> counted;
  const std::vector<std::string> trials = csv_records(read_text(dir_ / "sw/trials.csv"));
  ASSERT_EQ(trials.size(), 3u);
  for (std::size_t k = 1; k < trials.size(); ++k) {
    const std::vector<std::string> f = csv_fields(trials[k]);
    ++counted[f[1] + "," + f[2] + "," + f[3]][f[6]];
  }
  const std::vector<std::string> sweep = csv_records(r.sweep_csv);
  ASSERT_EQ(sweep.size(), 3u);
  const std::vector<std::string> head = csv_fields(sweep[0]);
  for (std::size_t k = 1; k < sweep.size(); ++k) {
    const std::vector<std::string> f = csv_fields(sweep[k]);
    std::map<std::string, int>& c = counted[f[0] + "," + f[1] + "," + f[2]];
    EXPECT_EQ(std::stoi(f[3]), 1);
    EXPECT_EQ(std::stoi(f[4]), c["passed"]) << sweep[k];
    for (std::size_t col = 8; col < head.size(); ++col) EXPECT_EQ(std::stoi(f[col]), c[head[col]]) << head[col];
  }
}

TEST_F(SweepKind, AMergeRefusesAStudyThatChangedSinceTheShardsRan) {
  run_sweep(study_, true, options(dir_ / "s0", 1, Shard{0, 2}));
  run_sweep(study_, true, options(dir_ / "s1", 1, Shard{1, 2}));
  std::string changed = kTinyStudy;
  changed.replace(changed.find("seed: 7"), 7, "seed: 8");
  write_text(dir_ / "tiny.yaml", changed);
  try {
    merge_sweep({dir_ / "s0", dir_ / "s1"}, dir_ / "m");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "study_hash");
    EXPECT_NE(std::string(e.what()).find("changed since"), std::string::npos) << e.what();
  }
  // A shard of the quick study does not merge with one of the full study.
  write_text(dir_ / "tiny.yaml", kTinyStudy);
  run_sweep(study_, false, options(dir_ / "f1", 1, Shard{1, 2}));
  EXPECT_THROW(merge_sweep({dir_ / "s0", dir_ / "f1"}, dir_ / "m"), InputError);
}

}  // namespace

// Two modes on two seeds: report.md's paired row is the 2 x 2 table of trials.csv's outcomes
// paired by replicate (the same seed in both modes), with stats' Newcombe interval and McNemar p.
TEST_F(SweepKind, ModesArePairedBySeedInTheReport) {
  std::string text = kTinyStudy;
  const auto replace = [&text](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("seeds: 1\nquick_seeds: 1\nrescue: [off]", "seeds: 2\nquick_seeds: 2\nrescue: [off, reactive]");
  replace("quick_heights_mm: [1, 6]", "quick_heights_mm: [6]");
  write_text(dir_ / "paired.yaml", text);
  const config::Study st = config::load_study_file((dir_ / "paired.yaml").string());
  const SweepResult r = run_sweep(st, true, options(dir_ / "p", 2));
  ASSERT_TRUE(r.complete);
  const std::vector<std::string> trials = csv_records(read_text(dir_ / "p/trials.csv"));
  ASSERT_EQ(trials.size(), 5u);  // the header, off x 2 seeds, reactive x 2 seeds
  std::map<std::string, std::map<int, std::pair<std::string, bool>>> by_mode;  // mode -> replicate -> (seed, passed)
  for (std::size_t k = 1; k < trials.size(); ++k) {
    const std::vector<std::string> f = csv_fields(trials[k]);
    by_mode[f[3]][std::stoi(f[4])] = {f[5], f[6] == "passed"};
  }
  std::vector<bool> a, b;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(by_mode["off"][k].first, by_mode["reactive"][k].first) << "replicate " << k << " shares its seed";
    a.push_back(by_mode["off"][k].second);
    b.push_back(by_mode["reactive"][k].second);
  }
  const stats::PairedCounts pc = stats::count_pairs(a, b);
  const stats::PairedRateDifference d = stats::paired_rate_difference(pc);
  const std::string row = "| weld_bead | 6 | off vs reactive | " + std::to_string(pc.both) + " / " +
                          std::to_string(pc.only_a) + " / " + std::to_string(pc.only_b) + " / " +
                          std::to_string(pc.neither) + " | " +
                          format("%+.2f [%+.2f, %+.2f]", d.difference, d.low, d.high) + " | " +
                          format("%.2g", d.mcnemar_p) + " |";
  const std::string md = read_text(dir_ / "p/report.md");
  EXPECT_NE(md.find("## Rescue modes paired on seeds"), std::string::npos);
  EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
}
