// benches/monte_carlo as a user runs it, on a tiny study (4 short trials): one process on 1 and on
// 2 threads, and two shards run as separate processes then merged, all write the same trials.csv and
// trial scenarios byte for byte; a run interrupted after 2 trials (its rows journal cut to 2 rows
// and half a line) resumes to the same bytes; a trial's scenario replays with `inpipe run`; bad
// studies, command lines and merges exit 2 naming what is wrong.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace inpipe_test;

const std::string kMc = INPIPE_MC_BINARY;
const std::string kInpipe = INPIPE_CLI_BINARY;

// Short trials: 0.5 s settle, 0.25 m of drive (about 2.5 s simulated each).
const char* const kTinyStudy = R"(name: tiny_mc
seed: 11
trials: 4
base_scenario:
  inline:
    name: tiny_base
    pipe: {inner_diameter_in: 14, length_m: 2}
    goal: {distance_m: 0.25, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 6}
    start: {axial_position_m: 0.5, settle_s: 0.5}
    obstacles:
      - {kind: weld_bead, at_s_m: 1.2, height_mm: 2, length_mm: 10}
parameters:
  - {field: robot.wheel_friction, distribution: uniform, low: 0.5, high: 0.7, source: assumed, note: test}
  - {field: flow.speed_mps, distribution: normal, mean: 0.4, stddev: 0.1, low: 0.2, high: 0.6, source: assumed, note: test}
  - {field: obstacle.height_mm, distribution: uniform, low: 1, high: 3, source: assumed, note: test}
  - {field: pipe.inner_diameter_in, distribution: choice, values: [12, 14], source: assumed, note: test}
)";

class MonteCarlo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("inpipe_mc");
    write_text(dir_ / "study.yaml", kTinyStudy);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  CliResult sh(const std::string& cmd) { return run_shell_in(dir_, cmd); }
  CliResult mc(const std::string& args) { return sh(sh_quote(kMc) + " " + args); }
  std::string file(const std::string& rel) { return read_text(dir_ / rel); }
  fs::path dir_;
};

TEST_F(MonteCarlo, ThreadsAndShardsGiveTheSameBytes) {
  const CliResult one = mc("study.yaml --threads 1 --out single");
  ASSERT_EQ(one.exit_code, 0) << one;
  EXPECT_NE(one.out.find("trials/min on 1 thread"), std::string::npos) << one;
  const CliResult two = mc("study.yaml --threads 2 --out two");
  ASSERT_EQ(two.exit_code, 0) << two;
  // The two shards as separate processes, at the same time.
  const CliResult shards = sh("(" + sh_quote(kMc) + " study.yaml --shard 0/2 --out s0 & " + sh_quote(kMc) +
                              " study.yaml --shard 1/2 --out s1 & wait)");
  ASSERT_EQ(shards.exit_code, 0) << shards;
  const CliResult merged = mc("merge s1 s0 --out merged");
  ASSERT_EQ(merged.exit_code, 0) << merged;

  const std::string ref = file("single/trials.csv");
  ASSERT_FALSE(ref.empty());
  std::istringstream lines(ref);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) ++n;
  EXPECT_EQ(n, 5) << ref;  // header + 4 trials
  EXPECT_EQ(file("two/trials.csv"), ref);
  EXPECT_EQ(file("merged/trials.csv"), ref);
  EXPECT_NE(file("s0/trials.csv"), ref);  // a shard holds only its own trials
  for (int i = 0; i < 4; ++i) {
    const std::string t = "trials/00000" + std::to_string(i) + ".yaml";
    EXPECT_FALSE(file("single/" + t).empty()) << t;
    EXPECT_EQ(file("two/" + t), file("single/" + t)) << t;
    EXPECT_EQ(file("merged/" + t), file("single/" + t)) << t;
  }
  EXPECT_NE(file("merged/report.md").find("## Outcome rates"), std::string::npos);
  EXPECT_NE(file("merged/report.md").find("run "), std::string::npos);

  // A trial's scenario replays with `inpipe run`: the same outcome.
  const CliResult replay = sh(sh_quote(kInpipe) + " run single/trials/000002.yaml --out replay --quiet");
  ASSERT_EQ(replay.exit_code, 0) << replay;
  std::istringstream rows(ref);
  std::getline(rows, line);
  for (int i = 0; i <= 2; ++i) std::getline(rows, line);
  const std::string summary = file("replay/summary.json");
  std::vector<std::string> fields;
  std::stringstream ls(line);
  for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
  ASSERT_GT(fields.size(), 6u) << line;
  EXPECT_EQ(fields[0], "2");
  EXPECT_NE(summary.find("\"outcome\": \"" + fields[6] + "\""), std::string::npos) << line << "\n" << summary;
}

TEST_F(MonteCarlo, InterruptedRunResumes) {
  const CliResult full = mc("study.yaml --trials 4 --out ref");
  ASSERT_EQ(full.exit_code, 0) << full;
  const CliResult first = mc("study.yaml --trials 4 --threads 2 --out run");
  ASSERT_EQ(first.exit_code, 0) << first;
  // The state of a run killed after two trials, while writing the third: the final outputs gone,
  // the journal with two rows and half a line.
  fs::remove(dir_ / "run/trials.csv");
  fs::remove(dir_ / "run/report.md");
  std::istringstream in(file("run/rows.csv"));
  std::string a, b, c;
  std::getline(in, a);
  std::getline(in, b);
  std::getline(in, c);
  write_text(dir_ / "run/rows.csv", a + "\n" + b + "\n" + c.substr(0, c.size() / 2));
  const CliResult again = mc("study.yaml --trials 4 --threads 2 --out run");
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_NE(again.out.find("2 trials in"), std::string::npos) << again;
  EXPECT_NE(again.out.find("2 more resumed"), std::string::npos) << again;
  EXPECT_EQ(file("run/trials.csv"), file("ref/trials.csv"));
  // A finished run rerun does nothing more.
  const CliResult done = mc("study.yaml --trials 4 --out run");
  ASSERT_EQ(done.exit_code, 0) << done;
  EXPECT_NE(done.out.find("0 trials in"), std::string::npos) << done;
  EXPECT_EQ(file("run/trials.csv"), file("ref/trials.csv"));
}

TEST_F(MonteCarlo, BadInputExitsTwo) {
  std::string bad = kTinyStudy;
  bad.replace(bad.find("robot.wheel_friction"), 20, "robot.tyre_grip");
  write_text(dir_ / "bad_field.yaml", bad);
  CliResult r = mc("bad_field.yaml --out x");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("parameters[0].field"), std::string::npos) << r;
  EXPECT_NE(r.err.find("robot.tyre_grip"), std::string::npos) << r;
  EXPECT_NE(r.err.find("allowed: robot.wheel_friction"), std::string::npos) << r;

  std::string unknown_key = kTinyStudy;
  unknown_key.replace(unknown_key.find("trials: 4"), 9, "trails: 4");
  write_text(dir_ / "bad_key.yaml", unknown_key);
  r = mc("bad_key.yaml --out x");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("trails"), std::string::npos) << r;

  EXPECT_EQ(mc("study.yaml --shard 2/2 --out x").exit_code, 2);
  EXPECT_EQ(mc("study.yaml --threads 0 --out x").exit_code, 2);
  EXPECT_EQ(mc("study.yaml").exit_code, 2);  // no --out
  EXPECT_EQ(mc("missing.yaml --out x").exit_code, 2);

  // Merges: a shard missing, the same shard twice, shards of different studies.
  ASSERT_EQ(mc("study.yaml --trials 2 --shard 0/2 --out s0").exit_code, 0);
  r = mc("merge s0 --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r;
  // A directory that already holds shard 0/2 refuses another shard.
  r = mc("study.yaml --trials 2 --shard 1/2 --out s0");
  EXPECT_EQ(r.exit_code, 2) << r;
  fs::copy(dir_ / "s0", dir_ / "s0copy", fs::copy_options::recursive);
  r = mc("merge s0 s0copy --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("twice"), std::string::npos) << r;
  std::string other = kTinyStudy;
  other.replace(other.find("seed: 11"), 8, "seed: 12");
  write_text(dir_ / "other.yaml", other);
  ASSERT_EQ(mc("other.yaml --trials 2 --shard 1/2 --out o1").exit_code, 0);
  r = mc("merge s0 o1 --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("not the same study"), std::string::npos) << r;
}

}  // namespace
