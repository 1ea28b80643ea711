// benches/obstacle_sweep as a user runs it: a tiny sweep (one obstacle kind, two heights, one rescue
// mode, one seed) on 1 and on 2 threads writes the same sweep.csv, trials.csv, report.md and trial
// scenarios byte for byte, and so do two shard processes merged; it prints the table of rates
// (not CSV); a trial's replay command reproduces its outcome; a shard killed with SIGKILL resumes
// to the same bytes; a folder in use is refused; a torn row never reaches a merge; bad studies,
// command lines and merges exit 2 naming the file and the key. Also the compiled-in default study
// and the trial scenarios it makes.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/core/rng.hpp"

namespace {

namespace fs = std::filesystem;
using namespace inpipe_test;

const std::string kSweep = INPIPE_SWEEP_BINARY;

// One weld-bead kind, 1 mm (passed) and 6 mm, rescue off, one seed; short trials (0.5 m of drive).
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

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("inpipe_sweep");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Runs a shell command in dir_.
  CliResult sh(const std::string& cmd) { return run_shell_in(dir_, cmd); }
  CliResult sweep(const std::string& args) { return sh(sh_quote(kSweep) + " " + args); }
  fs::path dir_;
};

using inpipe::csv_fields;  // the parser of the files the sweep writes

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

TEST_F(Sweep, SameBytesOnOneAndTwoThreadsAndReplays) {
  write_text(dir_ / "tiny.yaml", kTinyStudy);
  const CliResult one = sweep("tiny.yaml --threads 1 --out sw");
  ASSERT_EQ(one.exit_code, 0) << one;
  const std::string sweep1 = read_text(dir_ / "sw/sweep.csv"), trials1 = read_text(dir_ / "sw/trials.csv");
  const std::string yaml1 = read_text(dir_ / "sw/trials/0000.yaml") + read_text(dir_ / "sw/trials/0001.yaml");
  const std::string report1 = read_text(dir_ / "sw/report.md");
  fs::remove_all(dir_ / "sw");
  const CliResult two = sweep("tiny.yaml --threads 2 --out sw");
  ASSERT_EQ(two.exit_code, 0) << two;
  EXPECT_EQ(read_text(dir_ / "sw/sweep.csv"), sweep1);
  EXPECT_EQ(read_text(dir_ / "sw/trials.csv"), trials1);
  EXPECT_EQ(read_text(dir_ / "sw/trials/0000.yaml") + read_text(dir_ / "sw/trials/0001.yaml"), yaml1);
  EXPECT_EQ(read_text(dir_ / "sw/report.md"), report1);  // how it ran is in run-info.json only
  EXPECT_NE(read_text(dir_ / "sw/run-info.json").find("\"threads\": 2"), std::string::npos);
  // Not a terminal: no progress on stderr.
  EXPECT_EQ(two.err, "");

  // sweep.csv: the header and one row per height.
  const std::vector<std::string> s = lines(sweep1);
  ASSERT_EQ(s.size(), 3u) << sweep1;
  EXPECT_EQ(s[0], "obstacle,height_mm,rescue,trials,negotiated,rate,ci_low,ci_high,stuck,unstable,lost_contact,timeout,"
                  "physics_fault");
  const std::vector<std::string> row1 = csv_fields(s[1]);
  ASSERT_EQ(row1.size(), 13u);
  EXPECT_EQ(row1[0], "weld_bead");
  EXPECT_EQ(row1[1], "1");
  EXPECT_EQ(row1[2], "off");
  EXPECT_EQ(row1[3], "1");
  // One trial: the interval is [0, 0.7935] or [0.2065, 1] (Wilson, n = 1).
  EXPECT_TRUE((row1[4] == "1" && row1[6] == "0.2065" && row1[7] == "1.0000") ||
              (row1[4] == "0" && row1[6] == "0.0000" && row1[7] == "0.7935")) << s[1];
  int counted = std::stoi(row1[4]);
  for (int k = 8; k < 13; ++k) counted += std::stoi(row1[k]);
  EXPECT_EQ(counted, 1) << s[1];
  // report.md's largest height negotiated in every trial, from the two rows by hand: 6 mm if both
  // heights passed, 1 mm if only the lower, none if the lower was lost.
  const std::vector<std::string> row2 = csv_fields(s[2]);
  // The terminal shows the same counts as a table with their Wilson intervals (n = 1: [0.21, 1.00]
  // or [0.00, 0.79]) and the critical height, not the CSV.
  const auto cell = [](const std::string& negotiated) {
    return negotiated == "1" ? std::string("1/1 = 1.00 [0.21, 1.00]") : std::string("0/1 = 0.00 [0.00, 0.79]");
  };
  EXPECT_NE(one.out.find("Negotiation rate against obstacle height"), std::string::npos) << one;
  EXPECT_NE(one.out.find("\n  1            " + cell(row1[4]) + "\n  6            " + cell(row2[4]) + "\n"),
            std::string::npos)
      << one;
  EXPECT_NE(one.out.find("Critical height"), std::string::npos) << one;
  EXPECT_NE(one.out.find("Files in sw/:"), std::string::npos) << one;
  EXPECT_EQ(one.out.find("obstacle,height_mm"), std::string::npos) << one;
  const std::string largest = row1[4] != "1" ? "none (lost at 1 mm)" : row2[4] == "1" ? "6 mm" : "1 mm";
  const std::string& report = report1;
  const std::size_t table = report.find("## Largest height negotiated in every trial");
  ASSERT_NE(table, std::string::npos) << report;
  EXPECT_NE(report.find("| weld_bead | " + largest + " |", table), std::string::npos) << report.substr(table, 300);

  // trials.csv: the seed is the study's (derive_seed(7, 0) for the first trial), the command replays it.
  const std::vector<std::string> t = lines(trials1);
  ASSERT_EQ(t.size(), 3u) << trials1;
  const std::vector<std::string> head = csv_fields(t[0]);
  ASSERT_EQ(head.back(), "command");
  const std::vector<std::string> first = csv_fields(t[1]);
  ASSERT_EQ(first.size(), head.size());
  EXPECT_EQ(first[0], "0");
  EXPECT_EQ(first[5], std::to_string(inpipe::config::study_trials(inpipe::config::load_study_file((dir_ / "tiny.yaml").string()),
                                                                  false)[0].seed));
  const std::string outcome = first[6];
  const CliResult replay = sh(first.back() + " --quiet");
  ASSERT_EQ(replay.exit_code, 0) << replay;
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir_ / "sw/runs/0000/summary.json"));
  EXPECT_EQ(summary.at("outcome").get<std::string>(), outcome);
  EXPECT_EQ(summary.at("seed").get<std::uint64_t>(), std::stoull(first[5]));
}

// Every file under dir, relative to it.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) f.insert(fs::relative(e.path(), dir).string());
  return f;
}

// Two shards run as separate processes at the same time, merged into the path of the single run
// (trials.csv names it): the same files, byte for byte, but for report.md's sentence on how it ran.
TEST_F(Sweep, MergedShardProcessesWriteTheSingleRunsFiles) {
  write_text(dir_ / "tiny.yaml", kTinyStudy);
  const CliResult one = sweep("tiny.yaml --threads 2 --out sw");
  ASSERT_EQ(one.exit_code, 0) << one;
  fs::rename(dir_ / "sw", dir_ / "single");
  const CliResult shards = sh("(" + sh_quote(kSweep) + " tiny.yaml --shard 0/2 --out s0 & " + sh_quote(kSweep) +
                              " tiny.yaml --shard 1/2 --out s1 & wait)");
  ASSERT_EQ(shards.exit_code, 0) << shards;
  EXPECT_TRUE(fs::exists(dir_ / "s0/shard.meta"));
  EXPECT_FALSE(fs::exists(dir_ / "s0/sweep.csv"));  // a shard alone has no sweep table
  const CliResult merged = sweep("merge s1 s0 --out sw");
  ASSERT_EQ(merged.exit_code, 0) << merged;
  EXPECT_NE(merged.out.find("Critical height"), std::string::npos) << merged;
  const std::set<std::string> files = files_under(dir_ / "single");
  EXPECT_EQ(files_under(dir_ / "sw"), files);
  EXPECT_TRUE(files.count("sweep.csv") && files.count("trials.csv") && files.count("trials/0001.yaml") &&
              files.count("report.md") && files.count("run-info.json"));
  for (const std::string& f : files) {
    if (f != "run-info.json") {
      EXPECT_EQ(read_text(dir_ / "single" / f), read_text(dir_ / "sw" / f)) << f;
    }
  }
  EXPECT_NE(read_text(dir_ / "sw/run-info.json").find("\"command\": \"merge\""), std::string::npos);

  // Merges that cannot be: a shard missing, the same shard twice, no --out, no directory.
  CliResult r = sweep("merge s0 --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("1 of 2 trial indices are missing (1)"), std::string::npos) << r;
  fs::copy(dir_ / "s0", dir_ / "s0copy", fs::copy_options::recursive);
  r = sweep("merge s0 s0copy --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("twice"), std::string::npos) << r;
  EXPECT_EQ(sweep("merge s0 s1").exit_code, 2);
  EXPECT_EQ(sweep("merge --out m").exit_code, 2);
  r = sweep("merge single --out m");  // a complete unsharded run keeps no store
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("shard.meta: missing: not a directory written by obstacle_sweep"), std::string::npos) << r;
}

// A shard killed with SIGKILL once it has saved a row, resumed; a folder in use; a torn row.
TEST_F(Sweep, KilledShardResumesAndTornRowsNeverReachAMerge) {
  std::string study = kTinyStudy;
  study.replace(study.find("seeds: 1\n"), 9, "seeds: 2\n");
  write_text(dir_ / "tiny.yaml", study);  // 4 trials
  ASSERT_EQ(sweep("tiny.yaml --threads 2 --out single").exit_code, 0);
  ASSERT_EQ(sweep("tiny.yaml --shard 1/2 --out s1").exit_code, 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir_.c_str()) != 0) ::_exit(127);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(kSweep.c_str(), kSweep.c_str(), "tiny.yaml", "--shard", "0/2", "--out", "s0", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (read_text(dir_ / "s0/rows.csv").find('\n') != std::string::npos) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // In use: refused, for a run and for a merge reading it.
  const int fd = ::open((dir_ / "s0/.lock").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // the killed process's lock died with it
  CliResult r = sweep("tiny.yaml --shard 0/2 --out s0");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("s0/.lock: --out: the directory s0 is in use by another run"), std::string::npos) << r;
  r = sweep("merge s0 s1 --out m");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("s0/.lock: merge: the directory s0 is in use"), std::string::npos) << r;
  ::close(fd);
  ASSERT_EQ(sweep("tiny.yaml --shard 0/2 --out s0").exit_code, 0);
  // A torn row in s1, whole rows after it: the merge refuses it naming file and line.
  const std::string rows = read_text(dir_ / "s1/rows.csv");
  write_text(dir_ / "s1/rows.csv", rows.substr(0, 30) + rows.substr(rows.find('\n')));
  r = sweep("merge s0 s1 --out merged");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("s1/rows.csv: line 1: "), std::string::npos) << r;
  EXPECT_NE(r.err.find("resume this shard"), std::string::npos) << r;
  ASSERT_EQ(sweep("tiny.yaml --shard 1/2 --out s1").exit_code, 0);  // the resume mends it
  fs::rename(dir_ / "single", dir_ / "ref");
  r = sweep("merge s0 s1 --out single");
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* f : {"sweep.csv", "trials.csv", "report.md"})
    EXPECT_EQ(read_text(dir_ / "single" / f), read_text(dir_ / "ref" / f)) << f;
}

TEST_F(Sweep, BadInputExitsTwoNamingFileAndKey) {
  struct Case {
    std::string name, text, needle;
  };
  const std::string base = std::string(kTinyStudy);
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<Case> cases{
      {"unknown_key", base + "colour: red\n", "colour: unknown key"},
      {"height_in_map", replace("length_mm: 10}", "length_mm: 10, height_mm: 3}"), "obstacles[0].obstacle.height_mm"},
      {"not_increasing", replace("heights_mm: [1, 6]", "heights_mm: [6, 1]"), "obstacles[0].heights_mm[1]"},
      {"taller_than_bore", replace("heights_mm: [1, 6]", "heights_mm: [1, 200]"), "obstacles[0].heights_mm[1]"},
      {"bad_mode", replace("rescue: [off]", "rescue: [off, panic]"), "rescue[1]"},
      {"goal_beyond_pipe", replace("goal_past_obstacle_m: 0.2", "goal_past_obstacle_m: 5"), "obstacles[0]"},
      {"too_close", replace("obstacle_at_s_m: 0.8", "obstacle_at_s_m: 0.6"), "obstacle_at_s_m"},
      {"sediment_diameter", replace("obstacle: {kind: weld_bead, length_mm: 10}",
                                    "sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200, pipe_inner_diameter_in: 14}"),
       "obstacles[0].sediment.pipe_inner_diameter_in"},
      {"mound_too_thin", replace("obstacle: {kind: weld_bead, length_mm: 10}",
                                 "sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200}"),
       "obstacles[0].heights_mm[0]"},
      // The check of each height names the map's key as the study spells it (length_mm).
      {"nodules_too_short", replace("obstacle: {kind: weld_bead, length_mm: 10}",
                                    "obstacle: {kind: nodules, length_mm: 10, count: 3, seed: 1}"),
       "obstacles[0].heights_mm[1]: height 6 mm: obstacles[0].obstacle.length_mm: nodules need length >= 2 x height"},
      // A sensitivity design on a study without distributions (issue 19): named, not "unknown key".
      {"sensitivity", base + "sensitivity: {method: morris, trajectories: 4}\n",
       "sensitivity: an obstacle sweep has no uncertain parameters with a distribution"},
      {"artefact_word", base + "artefact_check: maybe\n", "artefact_check"},
  };
  write_text(dir_ / "tiny_ok.yaml", base);  // 2 trials: 3 shards are too many
  for (const Case& c : cases) {
    write_text(dir_ / (c.name + ".yaml"), c.text);
    const CliResult r = sweep(c.name + ".yaml --out o");
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r;
    EXPECT_NE(r.err.find(c.name + ".yaml"), std::string::npos) << c.name << "\n" << r;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.name << "\n" << r;
  }
  for (const std::string& args : {std::string("--threads 0"), std::string("--threads x"), std::string("--bogus"),
                                  std::string("--out"), std::string("missing.yaml"), std::string("--shard 2/2"),
                                  std::string("--shard 1"), std::string("--shard -1/2"),
                                  std::string("tiny_ok.yaml --shard 0/3 --out o")}) {
    const CliResult r = sweep(args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_NE(r.err.find("obstacle_sweep: error:"), std::string::npos) << r;
  }
}

// The compiled-in study: three kinds, three modes, quick = 3 heights x 2 seeds; every trial
// scenario reads back from its resolved file (what trials/NNNN.yaml holds) unchanged.
// Seeds are paired across rescue modes: replicate k of the p-th (obstacle, height) point gets
// derive_seed(study seed, p * seeds + k) in every mode, and no two (point, replicate) pairs share one.
TEST(DefaultStudy, SeedsArePairedAcrossRescueModes) {
  using namespace inpipe::config;
  const Study st = default_study();
  const std::vector<TrialPoint> all = study_trials(st, false);
  std::map<std::tuple<std::size_t, double, int>, std::uint64_t> by_pair;
  std::set<std::uint64_t> distinct;
  std::size_t point = 0;
  double last_h = -1.0;
  std::size_t last_o = 0;
  for (const TrialPoint& t : all) {
    if (t.index > 0 && (t.obstacle != last_o || t.height_m != last_h)) ++point;
    last_o = t.obstacle;
    last_h = t.height_m;
    EXPECT_EQ(t.seed, inpipe::derive_seed(st.seed, point * st.seeds + t.replicate)) << t.index;
    const auto key = std::make_tuple(t.obstacle, t.height_m, t.replicate);
    const auto [it, fresh] = by_pair.emplace(key, t.seed);
    if (!fresh) {
      EXPECT_EQ(it->second, t.seed) << "modes of one point and replicate differ at trial " << t.index;
    }
    distinct.insert(t.seed);
  }
  EXPECT_EQ(distinct.size(), by_pair.size());
  EXPECT_EQ(all.size(), by_pair.size() * st.modes.size());
}

TEST(DefaultStudy, LoadsAndItsTrialsResolve) {
  using namespace inpipe::config;
  const Study st = default_study();
  ASSERT_EQ(st.obstacles.size(), 3u);
  EXPECT_EQ(st.modes.size(), 3u);
  const std::vector<TrialPoint> quick = study_trials(st, true);
  EXPECT_EQ(quick.size(), 3u * 3u * 3u * 2u);
  for (const TrialPoint& t : quick) {
    if (t.replicate != 0 || t.mode != RescueMode::predictive) continue;
    const Scenario sc = trial_scenario(st, t);
    const std::string yaml = write_resolved_yaml(sc);
    const Scenario back = load_scenario_text(yaml, "<resolved>", ".");
    EXPECT_EQ(write_resolved_yaml(back), yaml) << sc.name;
    EXPECT_EQ(back.sim.seed, t.seed);
    EXPECT_EQ(back.rescue.mode, RescueMode::predictive);
    EXPECT_EQ(back.obstacles.size() + back.sediment.size(), 1u);
  }
}

// The companion studies start from another study (base_study) and override the flow and the speed
// reference. Checked against the files' stated contents, not against a run.
TEST(CompanionStudies, StartFromTheirBaseAndOverrideFlowAndSpeed) {
  using namespace inpipe::config;
  const std::string studies = std::string(INPIPE_SOURCE_DIR) + "/benches/studies/";
  const Study def = load_study_file(studies + "default.yaml");
  const Study still = load_study_file(studies + "still_water.yaml");
  EXPECT_EQ(still.name, "obstacle_sweep_14in_still_water");
  EXPECT_FALSE(still.base.flow.speed_fitted);
  EXPECT_EQ(still.base.flow.speed_mps, 0.0);
  EXPECT_TRUE(def.base.flow.speed_fitted);
  EXPECT_EQ(still.seeds, 4);
  ASSERT_EQ(still.obstacles.size(), def.obstacles.size());
  for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
    EXPECT_EQ(still.obstacles[i].name, def.obstacles[i].name);
    EXPECT_EQ(still.obstacles[i].heights_m, def.obstacles[i].heights_m);
  }
  EXPECT_EQ(still.base.goal.speed_mps, def.base.goal.speed_mps);

  const Study nine = load_study_file(studies + "nine_inch.yaml");
  const Study nine_still = load_study_file(studies + "nine_inch_still_water.yaml");
  EXPECT_DOUBLE_EQ(nine.base.pipe.inner_diameter_m, 9 * 0.0254);
  EXPECT_EQ(nine.base.robot.name, "smartcrawler_9in");
  EXPECT_EQ(nine.base.goal.speed_mps, 0.1);     // straight_9in.yaml
  EXPECT_EQ(nine_still.base.goal.speed_mps, 0.2);  // overridden
  EXPECT_FALSE(nine_still.base.flow.speed_fitted);
  // The base's relative base_scenario is resolved against the base's directory.
  EXPECT_EQ(nine_still.base_scenario_file, nine.base_scenario_file);
  {  // also when the study is named relative to the working directory (as the README does)
    const fs::path cwd = fs::current_path();
    fs::current_path(INPIPE_SOURCE_DIR);
    const Study relative = load_study_file("benches/studies/nine_inch_still_water.yaml");
    fs::current_path(cwd);
    EXPECT_EQ(fs::path(relative.base_scenario_file), fs::path(nine.base_scenario_file).lexically_normal());
  }
  EXPECT_EQ(nine_still.obstacles.back().sediment.width_m, 0.130);
  // A trial carries the overrides into its resolved scenario.
  const auto trials = study_trials(nine_still, true);
  const Scenario back = load_scenario_text(write_resolved_yaml(trial_scenario(nine_still, trials.front())), "<r>", ".");
  EXPECT_EQ(back.flow.speed_mps, 0.0);
  EXPECT_EQ(back.goal.speed_mps, 0.2);

  // The crown-step pair: the same sweep with and without the balanced lift.
  const Study crown = load_study_file(studies + "crown_step.yaml");
  const Study crown_nb = load_study_file(studies + "crown_step_no_balance.yaml");
  const Study crown9 = load_study_file(studies + "nine_inch_crown_step.yaml");
  const Study crown9_nb = load_study_file(studies + "nine_inch_crown_step_no_balance.yaml");
  EXPECT_TRUE(crown.base.rescue.two_wheel_balance);
  EXPECT_FALSE(crown_nb.base.rescue.two_wheel_balance);
  EXPECT_TRUE(crown9.base.rescue.two_wheel_balance);
  EXPECT_FALSE(crown9_nb.base.rescue.two_wheel_balance);
  EXPECT_FALSE(def.base.rescue.two_wheel_balance);
  EXPECT_EQ(crown9.base.robot.name, "smartcrawler_9in");
  EXPECT_EQ(crown9_nb.base.robot.name, "smartcrawler_9in");
  EXPECT_DOUBLE_EQ(crown9_nb.base.pipe.inner_diameter_m, 9 * 0.0254);
  const Study crown_creep = load_study_file(studies + "crown_step_creep.yaml");
  EXPECT_TRUE(crown_creep.base.rescue.two_wheel_balance);
  EXPECT_EQ(crown_creep.base.pipe.wheel_lateral.kind, inpipe::physics::WheelLateral::creep);
  EXPECT_EQ(crown_creep.base.sim.solver_iterations, 300);
  for (const Study* st : {&crown, &crown_nb, &crown9, &crown9_nb, &crown_creep}) {
    EXPECT_FALSE(st->base.flow.speed_fitted);
    EXPECT_EQ(st->base.flow.speed_mps, 0.2);
    EXPECT_EQ(st->base.goal.speed_mps, 0.1);
    ASSERT_EQ(st->obstacles.size(), 1u);
    EXPECT_EQ(st->obstacles[0].heights_m, crown.obstacles[0].heights_m);
  }
  const Scenario crown_trial =
      load_scenario_text(write_resolved_yaml(trial_scenario(crown, study_trials(crown, true).front())), "<r>", ".");
  EXPECT_TRUE(crown_trial.rescue.two_wheel_balance);
}

TEST_F(Sweep, BadBaseStudyAndFlowOverrideExit2) {
  write_text(dir_ / "loop.yaml", "base_study: loop.yaml\nname: loop\n");
  CliResult r = sweep("loop.yaml --quick");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("loop.yaml: base_study: studies may start from a base at most 4 deep"), std::string::npos) << r;
  write_text(dir_ / "fast.yaml", std::string(kTinyStudy) + "flow_speed_mps: 9\n");
  r = sweep("fast.yaml --quick");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("fast.yaml: flow_speed_mps: must be"), std::string::npos) << r;
  write_text(dir_ / "lift.yaml", std::string(kTinyStudy) + "two_wheel_balance: yes\n");
  r = sweep("lift.yaml --quick");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("lift.yaml: two_wheel_balance:"), std::string::npos) << r;
  EXPECT_NE(r.err.find("true, false"), std::string::npos) << r;
  write_text(dir_ / "word.yaml", std::string(kTinyStudy) + "flow_speed_mps: fast\n");
  r = sweep("word.yaml --quick");
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("word.yaml: flow_speed_mps: expected a number"), std::string::npos) << r;
}

}  // namespace
