// benches/monte_carlo as a user runs it, on a tiny study (4 short trials): one process on 1 and on
// 2 threads, and two shards run as separate processes then merged, all write the same trials.csv,
// report.md and trial scenarios byte for byte; a run interrupted after 2 trials (its rows journal
// cut to 2 rows and half a line) resumes to the same bytes, and so do runs killed with SIGKILL at
// three points; a folder in use by another run is refused; a torn row never reaches a merge (exit 2
// naming file and line, never a crash) and a resume mends it; a trial's scenario replays with
// `inpipe run`; bad studies, command lines and merges exit 2 naming what is wrong.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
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

// The whole lines of a file (0 when there is none).
std::size_t lines_in(const fs::path& p) {
  const std::string t = read_text(p);
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

// Starts `monte_carlo args...` in dir (its output to files there); returns its pid.
pid_t start_mc(const fs::path& dir, const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    const int out = ::open("bg_out.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(out, 2);
    std::vector<char*> argv{const_cast<char*>(kMc.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kMc.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits until `rows` exists with at least `lines` whole lines or the process has ended, then kills it
// with SIGKILL (if it still runs). Which trials it had finished varies; what the test checks does not.
void kill_after(pid_t pid, const fs::path& rows, std::size_t lines) {
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (fs::exists(rows) && lines_in(rows) >= lines) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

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
  // report.md says nothing of how it ran (run-info.json does); its replay commands name the
  // directory, so the single run's is compared with the others' after putting their names in.
  const std::string report = file("single/report.md");
  const auto renamed = [&](const std::string& rel, const std::string& from) {
    std::string t = file(rel);
    for (std::size_t p = 0; (p = t.find(from + "/", p)) != std::string::npos; p += 7) t.replace(p, from.size() + 1, "single/");
    return t;
  };
  EXPECT_EQ(renamed("two/report.md", "two"), report);
  EXPECT_EQ(renamed("merged/report.md", "merged"), report);
  EXPECT_NE(file("two/run-info.json").find("\"threads\": 2"), std::string::npos) << file("two/run-info.json");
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

// Killed with SIGKILL after 0, 1 and 3 finished trials of 6, on 2 threads: every resume writes the
// uninterrupted run's trials.csv. The lock dies with its holder.
TEST_F(MonteCarlo, KilledRunsResumeToTheSameBytes) {
  const CliResult ref = mc("study.yaml --trials 6 --threads 2 --out ref");
  ASSERT_EQ(ref.exit_code, 0) << ref;
  for (const std::size_t after : {0, 1, 3}) {
    SCOPED_TRACE("killed after " + std::to_string(after) + " rows");
    const std::string out = "k" + std::to_string(after);
    kill_after(start_mc(dir_, {"study.yaml", "--trials", "6", "--threads", "2", "--out", out}), dir_ / out / "rows.csv",
               after);
    const CliResult again = mc("study.yaml --trials 6 --threads 2 --out " + out);
    ASSERT_EQ(again.exit_code, 0) << again;
    EXPECT_EQ(file(out + "/trials.csv"), file("ref/trials.csv"));
  }
}

// A folder in use by another run (here the test holds its lock, as a running monte_carlo does)
// is refused; once the holder lets go it runs.
TEST_F(MonteCarlo, AFolderInUseIsRefused) {
  fs::create_directories(dir_ / "busy");
  const int fd = ::open((dir_ / "busy/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  CliResult r = mc("study.yaml --trials 2 --out busy");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("busy/.lock: --out: the directory busy is in use by another run"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(dir_ / "busy/rows.csv"));
  ASSERT_EQ(mc("study.yaml --trials 2 --shard 0/2 --out s0").exit_code, 0);
  ASSERT_EQ(mc("study.yaml --trials 2 --shard 1/2 --out s1").exit_code, 0);
  r = mc("merge s0 s1 --out busy");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("in use by another run"), std::string::npos) << r;
  ::close(fd);
  r = mc("merge s0 s1 --out busy");
  EXPECT_EQ(r.exit_code, 0) << r;
}

// The issue's torn row: cut mid-number (9 of its fields) with whole rows after it. A merge exits 2
// naming the file and line (it used to crash); a resume discards it, says so and runs the trial again.
TEST_F(MonteCarlo, ATornRowNeverReachesAMerge) {
  ASSERT_EQ(mc("study.yaml --shard 0/2 --out s0").exit_code, 0);
  ASSERT_EQ(mc("study.yaml --shard 1/2 --threads 2 --out s1").exit_code, 0);
  ASSERT_EQ(mc("merge s0 s1 --out good").exit_code, 0);
  std::istringstream in(file("s1/rows.csv"));
  std::string a, b;
  std::getline(in, a);
  std::getline(in, b);
  std::size_t cut = 0;
  for (int commas = 0; commas < 9; ++cut) commas += a[cut] == ',';
  cut += 3;  // three characters into the tenth field
  write_text(dir_ / "s1/rows.csv", a.substr(0, cut) + "\n" + b + "\n");
  CliResult r = mc("merge s0 s1 --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("s1/rows.csv: line 1: "), std::string::npos) << r;
  EXPECT_NE(r.err.find("resume this shard"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(dir_ / "m/trials.csv"));
  r = mc("study.yaml --shard 1/2 --out s1");
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("s1/rows.csv: line 1 (bytes 0-"), std::string::npos) << r;
  EXPECT_NE(r.out.find("1 trials in"), std::string::npos) << r;
  r = mc("merge s0 s1 --out m");
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(file("m/trials.csv"), file("good/trials.csv"));
  // A directory of the earlier format is named as such.
  write_text(dir_ / "s0/shard.meta", "inpipe-monte-carlo-shard 1\n");
  r = mc("merge s0 s1 --out m2");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("written by another version of monte_carlo"), std::string::npos) << r;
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

  // Designs (issue 19, item 7): a sensitivity method on a parameter without a distribution, a
  // rare-event target without a margin or with an unknown one, an unknown method; each names its key.
  const auto design_error = [&](const std::string& design, const std::string& key, const std::string& says) {
    write_text(dir_ / "design.yaml", std::string(kTinyStudy) + "design: " + design + "\n");
    const CliResult d = mc("design.yaml --out x");
    EXPECT_EQ(d.exit_code, 2) << design << "\n" << d;
    EXPECT_NE(d.err.find(key), std::string::npos) << design << "\n" << d;
    EXPECT_NE(d.err.find(says), std::string::npos) << design << "\n" << d;
  };
  design_error("{method: morris, parameters: [robot.wheel_friction, robot.body_mass_kg]}", "design.parameters[1]",
               "has no distribution in this study's parameters");
  design_error("{method: sobol, parameters: [robot.tyre_grip]}", "design.parameters[0]", "has no distribution");
  design_error("{method: subset, threshold: 30}", "design.margin", "required");
  design_error("{method: subset, margin: wobble, threshold: 30}", "design.margin", "is not a margin; allowed:");
  design_error("{method: latin_hypercube}", "design.method", "latin_hypercube");
  design_error("{method: morris, base_samples: 4}", "design.base_samples", "is a key of design.method sobol");
  design_error("{method: morris, levels: 3}", "design.levels", "must be even");
  // The sensitivity block after a plain sample: only sobol or morris, only on a plain study, its
  // parameters with a distribution, its size in range.
  const auto sensitivity_error = [&](const std::string& extra, const std::string& key, const std::string& says) {
    write_text(dir_ / "sens.yaml", std::string(kTinyStudy) + extra + "\n");
    const CliResult d = mc("sens.yaml --out x");
    EXPECT_EQ(d.exit_code, 2) << extra << "\n" << d;
    EXPECT_NE(d.err.find(key), std::string::npos) << extra << "\n" << d;
    EXPECT_NE(d.err.find(says), std::string::npos) << extra << "\n" << d;
  };
  sensitivity_error("sensitivity: {method: subset}", "sensitivity.method", "allowed: sobol, morris");
  sensitivity_error("sensitivity: {method: fast99}", "sensitivity.method", "fast99");
  sensitivity_error("sensitivity: {method: morris, trajectories: 1}", "sensitivity.trajectories", "[2, 100000]");
  sensitivity_error("sensitivity: {method: sobol, base_samples: 100000, replicates: 10}", "sensitivity",
                    "more than 1000000");
  sensitivity_error("sensitivity: {method: sobol, parameters: [robot.body_mass_kg]}", "sensitivity.parameters[0]",
                    "has no distribution in this study's parameters");
  sensitivity_error("sensitivity: {method: morris, base_samples: 4}", "sensitivity.base_samples",
                    "is a key of sensitivity.method sobol");
  sensitivity_error("sensitivity: [morris]", "sensitivity", "expected a map");
  sensitivity_error("design: {method: morris}\nsensitivity: {method: sobol}", "sensitivity",
                    "is a key of a plain Monte Carlo study");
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
