// Resume after a kill, for the Monte Carlo and the sweep kinds, at 50 byte offsets of the journal
// each (fixed seed): the resumed trials.csv (and the sweep's sweep.csv and report.md) equal the
// uninterrupted run's, the rows kept are exactly the whole lines before the cut, and the trials
// run again are the others. A torn line in the middle of the journal, with whole lines after it,
// is discarded, said on stderr and its trial run again.
//
// Why truncating a finished journal is a kill: the runner only appends to rows.csv (O_APPEND, one
// write() per line under a lock), so a process killed at any moment leaves a prefix of the file it
// would have finished with, in its completion order; before the first trial it has written
// shard.meta, and trials/*.yaml of the trials it started (written again, the same bytes, on
// resume); trials.csv, report.md and sweep.csv are written only after the last trial. So the
// directory of a run killed after b bytes of its journal is the finished directory with rows.csv
// cut to b bytes and those outputs removed. Real SIGKILLs of the executables are in
// tests/integration/test_monte_carlo.cpp and test_obstacle_sweep.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/study/monte_carlo.hpp"
#include "inpipe/study/sweep.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe;
using namespace inpipe::study;

// Five short trials (0.2 s settle, 5 cm of drive: about 0.7 s simulated each).
const char* const kMcStudy = R"(name: resume_mc
seed: 21
trials: 5
base_scenario:
  inline:
    name: resume_base
    pipe: {inner_diameter_in: 14, length_m: 1.5}
    goal: {distance_m: 0.05, speed_mps: 0.2, acceleration_mps2: 0.4, timeout_s: 1.5}
    start: {axial_position_m: 0.5, settle_s: 0.2}
parameters:
  - {field: robot.wheel_friction, distribution: uniform, low: 0.5, high: 0.7, source: assumed, note: test}
  - {field: flow.speed_mps, distribution: normal, mean: 0.4, stddev: 0.1, low: 0.2, high: 0.6, source: assumed, note: test}
)";

// Six short trials: a weld bead at 1, 3 and 6 mm, two seeds, one mode (about 1.2 s simulated each).
const char* const kSweepBase = R"(name: resume_sweep_base
pipe: {inner_diameter_in: 14, length_m: 1.6}
goal: {distance_m: 0.5, speed_mps: 0.4, acceleration_mps2: 1.0, timeout_s: 10}
start: {axial_position_m: 0.5, settle_s: 0.1}
robot: {file: )" INPIPE_SOURCE_DIR R"(/robots/smartcrawler.yaml}
)";
const char* const kSweepStudy = R"(name: resume_sweep
base_scenario: base.yaml
seed: 7
seeds: 2
quick_seeds: 2
rescue: [off]
obstacle_at_s_m: 0.8
goal_past_obstacle_m: 0.05
timeout_margin_s: 0.5
obstacles:
  - name: weld_bead
    obstacle: {kind: weld_bead, length_mm: 10}
    heights_mm: [1, 3, 6]
    quick_heights_mm: [1, 3, 6]
)";

constexpr int kOffsets = 50;
constexpr std::uint64_t kOffsetSeed = 21;  // issue 21

RunOptions options(const fs::path& out, int threads) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  return o;
}

// The whole lines of a journal's first `bytes` bytes.
std::size_t whole_lines(const std::string& journal, std::size_t bytes) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < bytes; ++i) n += journal[i] == '\n';
  return n;
}

// 50 offsets in [0, size], drawn with a fixed seed; the first two are the ends.
std::vector<std::size_t> offsets(std::size_t size) {
  Rng rng(kOffsetSeed);
  std::vector<std::size_t> v{0, size};
  while (v.size() < static_cast<std::size_t>(kOffsets))
    v.push_back(static_cast<std::size_t>(rng.uniform01() * static_cast<double>(size + 1)));
  return v;
}

// The directory of a run killed after `bytes` of its journal: the store (shard.meta, trials/) of
// `store` with rows.csv cut there, into `dir`.
void killed_directory(const fs::path& store, const fs::path& dir, const std::string& journal, std::size_t bytes) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(store / kMetaName, dir / kMetaName);
  fs::copy(store / "trials", dir / "trials", fs::copy_options::recursive);
  write_text(dir / kRowsName, journal.substr(0, bytes));
}

// Without gnuplot on PATH (the plots are not what is tested, and drawing them 50 times is most of
// the time); the reference and the resumes alike.
class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir();
    const char* path = std::getenv("PATH");
    path_ = path ? path : "";
    ::setenv("PATH", (dir_ / "no-bin").c_str(), 1);
  }
  void TearDown() override {
    ::setenv("PATH", path_.c_str(), 1);
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
  std::string path_;
};

TEST_F(Resume, MonteCarloKilledAt50OffsetsResumesToTheSameTrialsCsv) {
  const config::McStudy st = config::load_mc_study_text(kMcStudy, "resume_mc.yaml", dir_.string());
  // The uninterrupted run; its store is the journal the offsets cut. Every resume below writes into
  // the same path `run`, because report.md names its directory in the replay commands.
  const fs::path run = dir_ / "run", ref = dir_ / "ref";
  const RunSummary full = run_monte_carlo(st, 0, options(run, 2));
  ASSERT_EQ(full.rows.size(), 5u);
  fs::rename(run, ref);
  const std::string journal = read_text(ref / kRowsName), trials = read_text(ref / "trials.csv");
  const std::string report = read_text(ref / "report.md");
  for (const std::size_t b : offsets(journal.size())) {
    SCOPED_TRACE("journal cut at byte " + std::to_string(b) + " of " + std::to_string(journal.size()));
    killed_directory(ref, run, journal, b);
    ::testing::internal::CaptureStderr();
    const RunSummary s = run_monte_carlo(st, 0, options(run, 2));
    const std::string err = ::testing::internal::GetCapturedStderr();
    const std::size_t kept = whole_lines(journal, b);
    EXPECT_EQ(s.resumed, kept);
    EXPECT_EQ(s.ran, 5u - kept);
    EXPECT_EQ(s.discarded.size(), b > 0 && journal[b - 1] != '\n' ? 1u : 0u);
    EXPECT_EQ(err.find("discarded") != std::string::npos, !s.discarded.empty()) << err;
    EXPECT_EQ(read_text(run / "trials.csv"), trials);
    EXPECT_EQ(read_text(run / "report.md"), report);
    if (HasFailure()) return;
  }
}

TEST_F(Resume, SweepKilledAt50OffsetsResumesToTheSameFiles) {
  write_text(dir_ / "base.yaml", kSweepBase);
  write_text(dir_ / "study.yaml", kSweepStudy);
  const config::Study st = config::load_study_file((dir_ / "study.yaml").string());
  const fs::path run = dir_ / "run", ref = dir_ / "ref", store = dir_ / "store";
  // The uninterrupted sweep (it drops its store once complete) and the journal of the same trials
  // kept by the runner itself.
  const SweepResult full = run_sweep(st, false, options(run, 2));
  ASSERT_TRUE(full.complete);
  fs::rename(run, ref);
  const SweepTrials list(st, false);
  ASSERT_EQ(run_shard(list, options(store, 2)).rows.size(), 6u);
  const std::string journal = read_text(store / kRowsName);
  for (const std::size_t b : offsets(journal.size())) {
    SCOPED_TRACE("journal cut at byte " + std::to_string(b) + " of " + std::to_string(journal.size()));
    killed_directory(store, run, journal, b);
    ::testing::internal::CaptureStderr();
    const SweepResult r = run_sweep(st, false, options(run, 2));
    ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.run.resumed, whole_lines(journal, b));
    for (const char* f : {"trials.csv", "sweep.csv", "report.md"}) EXPECT_EQ(read_text(run / f), read_text(ref / f)) << f;
    if (HasFailure()) return;
  }
}

TEST_F(Resume, ATornLineInTheMiddleIsDiscardedSaidAndRunAgain) {
  const config::McStudy st = config::load_mc_study_text(kMcStudy, "resume_mc.yaml", dir_.string());
  const fs::path run = dir_ / "run", ref = dir_ / "ref";
  run_monte_carlo(st, 0, options(run, 1));
  fs::rename(run, ref);
  const std::string journal = read_text(ref / kRowsName);
  std::vector<std::string> lines;
  for (std::size_t p = 0, e; p < journal.size(); p = e + 1) lines.push_back(journal.substr(p, (e = journal.find('\n', p)) - p));
  ASSERT_EQ(lines.size(), 5u);
  // Line 3 (trial 2: one thread finishes in index order) cut mid-row, the lines after it whole: the
  // state a write interrupted while another thread goes on appending leaves.
  std::string torn;
  for (std::size_t k = 0; k < lines.size(); ++k) torn += (k == 2 ? lines[k].substr(0, lines[k].size() / 2) : lines[k]) + "\n";
  killed_directory(ref, run, torn, torn.size());
  ::testing::internal::CaptureStderr();
  const RunSummary s = run_monte_carlo(st, 0, options(run, 2));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.resumed, 4u);
  EXPECT_EQ(s.ran, 1u);
  ASSERT_EQ(s.discarded.size(), 1u);
  EXPECT_EQ(s.discarded[0].line, 3u);
  EXPECT_NE(err.find("rows.csv: line 3 (bytes "), std::string::npos) << err;
  EXPECT_NE(err.find("its trial runs again"), std::string::npos) << err;
  EXPECT_EQ(read_text(run / "trials.csv"), read_text(ref / "trials.csv"));
  EXPECT_EQ(read_text(run / "report.md"), read_text(ref / "report.md"));
  // The journal was mended: the four whole lines, then trial 2's again.
  EXPECT_EQ(read_text(run / kRowsName), lines[0] + "\n" + lines[1] + "\n" + lines[3] + "\n" + lines[4] + "\n" + lines[2] + "\n");

  // Cut without its line break, it runs into the next line: both trials run again.
  torn.clear();
  for (std::size_t k = 0; k < lines.size(); ++k) torn += k == 1 ? lines[k].substr(0, 40) : lines[k] + "\n";
  killed_directory(ref, run, torn, torn.size());
  ::testing::internal::CaptureStderr();
  const RunSummary two = run_monte_carlo(st, 0, options(run, 2));
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(two.resumed, 3u);
  EXPECT_EQ(two.ran, 2u);
  EXPECT_EQ(read_text(run / "trials.csv"), read_text(ref / "trials.csv"));
}

}  // namespace
