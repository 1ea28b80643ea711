// The CLI as a user runs it: the real `inpipe` binary, its exit code, its stderr and the files it
// writes. Contract (src/cli/main.cpp): exit 0 when the simulation ran (whatever its outcome), 2 for
// bad input with a message on stderr naming the file and the key path and saying what is allowed,
// 1 for an internal error.
//
// Every test works in its own temporary directory (ctest runs the cases in parallel processes), and
// the binary runs with that directory as its working directory, so nothing lands in the build tree.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const std::string kBinary = INPIPE_CLI_BINARY;
const std::string kRepo = INPIPE_SOURCE_DIR;
const std::string kFixtures = INPIPE_CLI_FIXTURES;

std::string fixture(const std::string& name) { return kFixtures + "/" + name; }

using namespace inpipe_test;

// The value of `key` in the top-level `section` of a resolved YAML file, read as text (yaml-cpp is
// the config module's private dependency). Empty if absent.
std::string yaml_value(const std::string& yaml, const std::string& section, const std::string& key) {
  std::istringstream in(yaml);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') inside = line == section + ":";
    const std::string prefix = "  " + key + ": ";
    if (inside && line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("inpipe_cli");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept on failure, for a look at the files
  }

  // Runs `inpipe ARGS...` in `cwd` (default: this test's directory), stdout and stderr to files;
  // `env` (e.g. "PATH=/x ") prefixes the command.
  CliResult run(const std::vector<std::string>& args, const fs::path& cwd = {}, const std::string& env = {}) {
    const int n = ++calls_;
    const fs::path out = dir_ / ("call" + std::to_string(n) + ".stdout");
    const fs::path err = dir_ / ("call" + std::to_string(n) + ".stderr");
    CliResult r;
    r.command = sh_quote(kBinary);
    for (const auto& a : args) r.command += " " + sh_quote(a);
    const std::string shell = "cd " + sh_quote((cwd.empty() ? dir_ : cwd).string()) + " && " + env + r.command +
                              " >" + sh_quote(out.string()) + " 2>" + sh_quote(err.string()) + " </dev/null";
    const int status = std::system(shell.c_str());
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  // Bad input: exit 2, nothing on stdout, nothing written, and stderr names the file and the key
  // path ("inpipe: error: FILE: KEY.PATH: ...") and contains each of `says` (what is allowed).
  void expect_bad_input(std::vector<std::string> args, const std::string& file, const std::string& key_path,
                        const std::vector<std::string>& says) {
    const fs::path out_dir = dir_ / "out_of_a_bad_run";
    args.push_back("--out");
    args.push_back(out_dir.string());
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    const std::string names = "inpipe: error: " + file + ": " + key_path + (key_path.empty() ? "" : ": ");
    EXPECT_EQ(r.err.rfind(names, 0), 0u) << "stderr should start with: " << names << "\n" << r;
    EXPECT_EQ(r.err.find(": : "), std::string::npos) << "no empty key-path field\n" << r;
    for (const auto& s : says) EXPECT_NE(r.err.find(s), std::string::npos) << "stderr should say: " << s << "\n" << r;
    EXPECT_FALSE(fs::exists(out_dir)) << "a bad run wrote " << out_dir;
  }

  // A command line the CLI refuses before loading anything.
  void expect_bad_command_line(const std::vector<std::string>& args, const std::string& key,
                               const std::string& says) {
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    const std::string names = "inpipe: error: <command line>: " + key + ": ";
    EXPECT_EQ(r.err.rfind(names, 0), 0u) << "stderr should start with: " << names << "\n" << r;
    EXPECT_NE(r.err.find(says), std::string::npos) << "stderr should say: " << says << "\n" << r;
  }

  // The repository's robot with its body length set to `length_mm`, written to this test's
  // directory; returns the file name (relative to that directory, as a scenario there refers to it).
  std::string robot_with_body_length(int length_mm) {
    std::string robot = read_text(kRepo + "/robots/smartcrawler.yaml");
    const std::string from = "  length:      {value: 240, unit: mm,";
    const std::size_t at = robot.find(from);
    EXPECT_NE(at, std::string::npos) << "robots/smartcrawler.yaml changed; update this test";
    if (at != std::string::npos)
      robot.replace(at, from.size(), "  length:      {value: " + std::to_string(length_mm) + ", unit: mm,");
    const std::string name = "robot_body_" + std::to_string(length_mm) + "mm.yaml";
    write_text(dir_ / name, robot);
    return name;
  }

  // A scenario whose start pose puts the hull inside the wall: a 600 mm body pitched 60 deg in a
  // 14 in pipe (its ends reach about 265 mm from the axis, the wall is at 178 mm). The refusal
  // comes from sim::run, i.e. after the assets are built.
  fs::path hull_in_the_wall_scenario() {
    const fs::path scenario = dir_ / "hull_in_the_wall.yaml";
    write_text(scenario, "name: cli_hull_in_the_wall\nrobot: {file: " + robot_with_body_length(600) +
                             "}\npipe: {inner_diameter_in: 14, length_m: 3}\ngoal: {distance_m: 0.2}\n"
                             "start: {axial_position_m: 1, pitch_deg: 60, settle_s: 0.2}\n");
    return scenario;
  }

  fs::path dir_;
  int calls_ = 0;
};

// The names in `dir`, sorted.
std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ---- Good path -------------------------------------------------------------------------------------

// summary.json parses and has the documented keys with the right types; returns it.
nlohmann::json check_summary(const fs::path& dir) {
  nlohmann::json j;
  EXPECT_NO_THROW(j = nlohmann::json::parse(read_text(dir / "summary.json"))) << dir / "summary.json";
  EXPECT_TRUE(j.is_object());
  for (const char* key : {"outcome", "sim_time_s", "wall_time_s", "distance_m", "seed", "max_abs_pitch_deg",
                          "max_abs_yaw_deg", "rescue_activations", "slip_events", "localization", "max_abs_s_error_m",
                          "max_s_error", "junction_exit_s_errors"})
    EXPECT_TRUE(j.contains(key)) << "summary.json has no " << key;
  if (!j.is_object()) return j;
  const std::vector<std::string> outcomes = {"passed", "stuck", "lost_contact", "unstable", "timeout",
                                             "physics_fault"};
  EXPECT_TRUE(j.value("outcome", nlohmann::json()).is_string());
  EXPECT_NE(std::find(outcomes.begin(), outcomes.end(), j.value("outcome", std::string())), outcomes.end())
      << j.value("outcome", std::string());
  for (const char* key : {"sim_time_s", "wall_time_s", "distance_m", "max_abs_pitch_deg", "max_abs_yaw_deg"})
    EXPECT_TRUE(j.value(key, nlohmann::json()).is_number()) << key;
  EXPECT_GT(j.value("sim_time_s", 0.0), 0.0);
  EXPECT_GE(j.value("wall_time_s", -1.0), 0.0);
  EXPECT_GE(j.value("max_abs_pitch_deg", -1.0), 0.0);
  EXPECT_GE(j.value("max_abs_yaw_deg", -1.0), 0.0);
  EXPECT_TRUE(j.value("seed", nlohmann::json()).is_number_unsigned()) << j.value("seed", nlohmann::json());
  EXPECT_TRUE(j.value("rescue_activations", nlohmann::json()).is_number_integer());
  EXPECT_GE(j.value("rescue_activations", -1), 0);
  return j;
}

// trajectory.csv: a header starting with tick,t_s and at least two rows, each with the header's columns.
void check_trajectory(const fs::path& dir) {
  std::istringstream in(read_text(dir / "trajectory.csv"));
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header)) << "empty trajectory.csv";
  EXPECT_EQ(header.rfind("tick,t_s,", 0), 0u) << header;
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    ASSERT_EQ(std::count(row.begin(), row.end(), ',') + 1, columns) << "row " << rows << ": " << row;
  }
  EXPECT_GE(rows, 2);
}

void expect_same_file(const fs::path& a, const fs::path& b) {
  const std::string ta = read_text(a), tb = read_text(b);
  EXPECT_FALSE(ta.empty()) << a;
  EXPECT_TRUE(ta == tb) << a << " and " << b << " differ (" << ta.size() << " vs " << tb.size() << " bytes)";
}

// summary.json of a replay equals the original except for the wall-clock time.
void expect_same_summary_but_wall_time(const fs::path& a, const fs::path& b) {
  nlohmann::json ja = nlohmann::json::parse(read_text(a / "summary.json"), nullptr, false);
  nlohmann::json jb = nlohmann::json::parse(read_text(b / "summary.json"), nullptr, false);
  ASSERT_TRUE(ja.is_object() && jb.is_object());
  ja.erase("wall_time_s");
  jb.erase("wall_time_s");
  EXPECT_EQ(ja, jb);
}

TEST_F(Cli, DefaultRunWritesTheThreeFilesAndItsResolvedFileReplaysByteForByte) {
  const fs::path first = dir_ / "first", replay = dir_ / "replay";
  const CliResult r = run({"run", "--out", first.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.out, "") << "--quiet prints nothing\n" << r;
  const nlohmann::json summary = check_summary(first);
  EXPECT_EQ(summary.value("seed", 0u), 1u) << "the default scenario's seed";
  EXPECT_TRUE(summary.contains("slip_events") && summary["slip_events"].empty()) << "no slip on a straight";
  check_trajectory(first);
  const std::string resolved = read_text(first / "resolved.yaml");
  EXPECT_EQ(yaml_value(resolved, "sim", "seed"), "1") << resolved;

  // The replay contract: the resolved file alone reproduces the run.
  const CliResult r2 = run({"run", (first / "resolved.yaml").string(), "--out", replay.string()});
  ASSERT_EQ(r2.exit_code, 0) << r2;
  EXPECT_NE(r2.out.find("outcome"), std::string::npos) << "without --quiet, a human summary\n" << r2;
  EXPECT_NE(r2.out.find(replay.string()), std::string::npos) << "the summary names the output directory\n" << r2;
  expect_same_file(first / "trajectory.csv", replay / "trajectory.csv");
  expect_same_file(first / "resolved.yaml", replay / "resolved.yaml");
  expect_same_summary_but_wall_time(first, replay);
}

// The slip detector's findings as a user reads them (issue 15, milestone 2, item 2): summary.json's
// slip_events (kind, wheel, times, s, speeds) and trajectory.csv's slipping_wheels and stall columns,
// for the weld-bead stall; a run without slip has an empty list (the default run above).
TEST_F(Cli, WeldBeadStallIsInTheSummaryAndTheTrajectory) {
  const fs::path out = dir_ / "weld";
  const CliResult r = run({"run", kRepo + "/benches/scenarios/weld_bead_stall_16in.yaml", "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json j = check_summary(out);
  ASSERT_TRUE(j.contains("slip_events") && j["slip_events"].is_array()) << j.dump(2);
  const nlohmann::json* stall = nullptr;
  for (const nlohmann::json& e : j["slip_events"]) {
    for (const char* key : {"kind", "wheel", "t_start_s", "t_detected_s", "s_m", "s_est_m", "wheel_speed_mps",
                            "body_speed_mps", "true_speed_mps"})
      EXPECT_TRUE(e.contains(key)) << key << " in " << e.dump();
    if (e.value("kind", "") == "spin") {
      EXPECT_TRUE(e["wheel"].is_number_integer()) << e.dump();
    }
    if (e.value("kind", "") == "stall" && !stall) stall = &e;
  }
  ASSERT_NE(stall, nullptr) << j.dump(2);
  EXPECT_TRUE((*stall)["wheel"].is_null());
  EXPECT_EQ((*stall)["wheel_speed_mps"].size(), 3u);
  EXPECT_EQ(j.value("outcome", ""), "stuck");
  // The trajectory's stall column turns 1 at the first record after the detection.
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> v;
    std::istringstream in(read_text(out / "trajectory.csv"));
    for (std::string line; std::getline(in, line);) v.push_back(line);
    return v;
  }();
  ASSERT_GT(lines.size(), 2u);
  const auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  const std::vector<std::string> header = split(lines[0]);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t t_col = col("t_s"), stall_col = col("stall"), mask_col = col("slipping_wheels");
  ASSERT_LT(stall_col, header.size());
  ASSERT_LT(mask_col, header.size());
  double first_stall_t = NAN;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k]);
    if (f[stall_col] == "1") {
      first_stall_t = std::stod(f[t_col]);
      EXPECT_EQ(f[mask_col], "7") << "every wheel slips in a stall: " << lines[k];
      break;
    }
  }
  const double detected = (*stall)["t_detected_s"].get<double>();
  EXPECT_GE(first_stall_t, detected - 1e-9);
  EXPECT_LT(first_stall_t, detected + 0.0101);  // a record every 10 ms
}

TEST_F(Cli, SeedOptionOverridesTheScenarioSeed) {
  const fs::path out = dir_ / "seed7";
  const CliResult r = run({"run", "--seed", "7", "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(check_summary(out).value("seed", 0u), 7u);
  EXPECT_EQ(yaml_value(read_text(out / "resolved.yaml"), "sim", "seed"), "7");
}

TEST_F(Cli, SeedChangesTheNoiseAndTheLargestSeedReplays) {
  // short.yaml has sensor noise, so the seed shows in the trajectory.
  const fs::path seed1 = dir_ / "seed1", big = dir_ / "big", big_replay = dir_ / "big_replay";
  const std::string max_seed = std::to_string(std::numeric_limits<std::uint64_t>::max());
  ASSERT_EQ(run({"run", fixture("short.yaml"), "--out", seed1.string(), "--quiet"}).exit_code, 0);
  const CliResult r = run({"run", fixture("short.yaml"), "--seed", max_seed, "--out", big.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(check_summary(seed1).value("seed", 0u), 1u);
  EXPECT_EQ(check_summary(big).value("seed", std::uint64_t{0}), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(yaml_value(read_text(big / "resolved.yaml"), "sim", "seed"), max_seed);
  check_trajectory(big);
  EXPECT_NE(read_text(seed1 / "trajectory.csv"), read_text(big / "trajectory.csv"))
      << "a different seed gives different sensor noise";

  const CliResult r2 = run({"run", (big / "resolved.yaml").string(), "--out", big_replay.string(), "--quiet"});
  ASSERT_EQ(r2.exit_code, 0) << r2;
  expect_same_file(big / "trajectory.csv", big_replay / "trajectory.csv");
  expect_same_file(big / "resolved.yaml", big_replay / "resolved.yaml");
}

TEST_F(Cli, WithoutOutWritesToOutSlashScenarioNameInTheWorkingDirectory) {
  const CliResult r = run({"run", fixture("short.yaml"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const fs::path out = dir_ / "out" / "cli_short";
  for (const char* f : {"summary.json", "trajectory.csv", "resolved.yaml"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << out / f;
  // Exactly these: the check that the directory is writable leaves nothing behind.
  EXPECT_EQ(list_dir(out), (std::vector<std::string>{"resolved.yaml", "summary.json", "trajectory.csv"}));
}

// A name that would take the run out of out/ is refused before anything is written; with --out
// the name does not matter.
TEST_F(Cli, ARunNameThatWouldLeaveOutIsRefusedWithoutOut) {
  const std::string scenario = read_text(fixture("short.yaml"));
  const std::string away = "inpipe_escaped_" + std::to_string(::getpid());
  for (const std::string& name : {"../" + away, "a/../../" + away, (dir_ / away).string(), std::string(".."),
                                  std::string("."), std::string("./")}) {
    std::string text = scenario;
    text.replace(text.find("name: cli_short"), 15, "name: \"" + name + "\"");
    text.replace(text.find("../../../robots"), 15, std::string(INPIPE_SOURCE_DIR) + "/robots");
    write_text(dir_ / "named.yaml", text);
    const CliResult r = run({"run", (dir_ / "named.yaml").string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r;
    EXPECT_NE(r.err.find("named.yaml: name: \"" + name + "\" would put the run outside out/"), std::string::npos)
        << name << "\n" << r;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << name;
    EXPECT_FALSE(fs::exists(dir_.parent_path() / away) || fs::exists(dir_ / away)) << name;
  }
  // A relative name with a folder stays inside out/.
  std::string text = scenario;
  text.replace(text.find("name: cli_short"), 15, "name: \"a/./b\"");
  text.replace(text.find("../../../robots"), 15, std::string(INPIPE_SOURCE_DIR) + "/robots");
  write_text(dir_ / "nested.yaml", text);
  const CliResult r = run({"run", (dir_ / "nested.yaml").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out/a/b/summary.json"));
}

TEST_F(Cli, RelativeScenarioPathResolvesTheRobotAgainstTheScenarioDirectory) {
  const fs::path out = dir_ / "relative";
  const CliResult r = run({"run", "tests/data/cli/short.yaml", "--out", out.string(), "--quiet"}, kRepo);
  ASSERT_EQ(r.exit_code, 0) << r;
  check_summary(out);
}

TEST_F(Cli, HelpPrintsUsageOnStdout) {
  for (const char* flag : {"--help", "-h"}) {
    const CliResult help = run({flag});
    EXPECT_EQ(help.exit_code, 0) << help;
    EXPECT_EQ(help.out.rfind("usage: inpipe run", 0), 0u) << help;
    EXPECT_EQ(help.err, "") << help;
  }
}

TEST_F(Cli, VersionPrintsTheProjectVersionAndExitsZero) {
  const CliResult v = run({"--version"});
  EXPECT_EQ(v.exit_code, 0) << v;
  EXPECT_EQ(v.out, std::string("inpipe ") + INPIPE_PROJECT_VERSION + "\n") << v;
  EXPECT_EQ(v.err, "") << v;
}

// Every bench executable: --help prints its usage on stdout and exits 0 (without running anything).
TEST_F(Cli, BenchesHelpExitsZero) {
  const std::string benches = INPIPE_BENCH_DIR;
  for (const char* bench : {"obstacle_sweep", "monte_carlo", "bench_tick", "bench_mesh", "bench_clearance",
                            "bench_network_tick", "bench_trials", "contact_probe", "topology_drive"}) {
    const fs::path exe = fs::path(benches) / bench;
    ASSERT_TRUE(fs::exists(exe)) << exe;
    const std::string cmd = sh_quote(exe.string()) + " --help >" + sh_quote((dir_ / "help.out").string()) + " 2>" +
                            sh_quote((dir_ / "help.err").string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(status != -1 && WIFEXITED(status)) << cmd;
    EXPECT_EQ(WEXITSTATUS(status), 0) << bench << "\n" << read_text(dir_ / "help.err");
    EXPECT_EQ(read_text(dir_ / "help.out").rfind(std::string("usage: ") + bench, 0), 0u) << bench << ": " << read_text(dir_ / "help.out");
  }
}

TEST_F(Cli, NoArgumentsPrintsUsageOnStderr) {
  // A mistake like any other bad command line: exit 2, stdout clean (it may be piped somewhere).
  const CliResult none = run({});
  EXPECT_EQ(none.exit_code, 2) << none;
  EXPECT_EQ(none.out, "") << none;
  EXPECT_EQ(none.err.rfind("usage: inpipe run", 0), 0u) << none;
}

// ---- Bad scenario and robot files --------------------------------------------------------------------

TEST_F(Cli, MalformedYaml) {
  expect_bad_input({"run", fixture("malformed.yaml")}, fixture("malformed.yaml"), "",
                   {"line 5, column 5", "end of map flow not found"});
}

TEST_F(Cli, UnknownScenarioKey) {
  expect_bad_input({"run", fixture("unknown_key.yaml")}, fixture("unknown_key.yaml"), "goal.distanse_m",
                   {"unknown key", "allowed keys are: distance_m, speed_mps"});
}

TEST_F(Cli, UnknownRobotKeyNamesTheRobotFile) {
  // The repository's robot with one typo, referenced by a scenario in this test's directory.
  std::string robot = read_text(kRepo + "/robots/smartcrawler.yaml");
  const std::string from = "    gear_ratio:          {value: 29,";
  const std::size_t at = robot.find(from);
  ASSERT_NE(at, std::string::npos) << "robots/smartcrawler.yaml changed; update this test";
  robot.replace(at, from.size(), "    gear_ratoi:          {value: 29,");
  const fs::path robot_file = dir_ / "typo_robot.yaml", scenario = dir_ / "typo_scenario.yaml";
  write_text(robot_file, robot);
  write_text(scenario, "name: cli_typo_robot\nrobot: {file: typo_robot.yaml}\n"
                       "pipe: {inner_diameter_in: 14, length_m: 2}\ngoal: {distance_m: 0.2}\nstart: {settle_s: 0.2}\n");
  expect_bad_input({"run", scenario.string()}, robot_file.string(), "wheel.motor.gear_ratoi",
                   {"unknown key", "gear_ratio"});
}

// A topology the controller stack cannot run (a designed two-ring robot) exits 2 naming the
// scenario's robot.topology, what is allowed and where such a robot runs.
TEST_F(Cli, ATopologyTheStabilizerCannotRunExits2) {
  const fs::path scenario = dir_ / "two_ring_scenario.yaml";
  write_text(scenario, "name: cli_two_ring\nrobot: {file: " + kRepo + "/robots/designed/two_ring_3x2.yaml}\n"
                       "pipe: {inner_diameter_in: 14, length_m: 2}\ngoal: {distance_m: 0.2}\nstart: {axial_position_m: 0.5, settle_s: 0.2}\n");
  expect_bad_input({"run", scenario.string()}, scenario.string(), "robot.topology",
                   {"arms_per_ring 3, rings 2", "runs only the paper's topology (arms_per_ring 3, rings 1)",
                    "topology_drive"});
}

TEST_F(Cli, BadSensorSettingsExit2NamingTheKey) {
  // A negative noise and an unknown localization, each in a scenario of this test's directory.
  const std::string head = "name: cli_bad_sensors\nrobot: {file: " + kRepo + "/robots/smartcrawler.yaml}\n" +
                           "pipe: {inner_diameter_in: 14, length_m: 2}\ngoal: {distance_m: 0.2}\n";
  const fs::path noise = dir_ / "negative_noise.yaml", loc = dir_ / "unknown_localization.yaml";
  write_text(noise, head + "sensors: {imu_rate_noise_deg_s: -0.2}\n");
  write_text(loc, head + "sensors: {localization: gps}\n");
  expect_bad_input({"run", noise.string()}, noise.string(), "sensors.imu_rate_noise_deg_s",
                   {"must be >= 0 deg/s", "got -0.2 deg/s"});
  expect_bad_input({"run", loc.string()}, loc.string(), "sensors.localization",
                   {"\"gps\" is not allowed", "ground_truth, odometry"});
}

TEST_F(Cli, WrongType) {
  expect_bad_input({"run", fixture("wrong_type.yaml")}, fixture("wrong_type.yaml"), "goal.distance_m",
                   {"expected a number, got \"far\""});
}

TEST_F(Cli, PipeDiameterOutOfRange) {
  expect_bad_input({"run", fixture("diameter_30in.yaml")}, fixture("diameter_30in.yaml"), "pipe.inner_diameter_in",
                   {"must be in [9, 22] in", "got 30 in"});
}

TEST_F(Cli, InclinationOutOfRange) {
  expect_bad_input({"run", fixture("inclination_95deg.yaml")}, fixture("inclination_95deg.yaml"),
                   "pipe.inclination_deg", {"must be in [0, 90] deg", "got 95 deg"});
}

TEST_F(Cli, GoalSpeedOutOfRange) {
  expect_bad_input({"run", fixture("goal_speed_2mps.yaml")}, fixture("goal_speed_2mps.yaml"), "goal.speed_mps",
                   {"must be in (0, 1.56] m/s", "got 2 m/s"});
}

TEST_F(Cli, MissingScenarioFile) {
  expect_bad_input({"run", fixture("no_such_scenario.yaml")}, fixture("no_such_scenario.yaml"), "",
                   {"cannot open file"});
  // No key path, no empty field for it: "FILE: cannot open file", not "FILE: : cannot open file".
  const CliResult r = run({"run", fixture("no_such_scenario.yaml")});
  EXPECT_EQ(r.err, "inpipe: error: " + fixture("no_such_scenario.yaml") + ": cannot open file\n") << r;
}

TEST_F(Cli, MissingRobotFileIsNamedWithTheScenarioThatRefersToIt) {
  expect_bad_input({"run", fixture("missing_robot.yaml")}, fixture("no_such_robot.yaml"), "",
                   {"cannot open file", "robot.file of " + fixture("missing_robot.yaml")});
}

TEST_F(Cli, PipeNoArmModuleSpans) {
  // 9 in passes the loader's range check but is smaller than any module's folded reach. The key is
  // the one the file gives: inner_diameter_in.
  expect_bad_input({"run", fixture("pipe_9in.yaml")}, fixture("pipe_9in.yaml"), "pipe.inner_diameter_in",
                   {"no arm module of robot 'smartcrawler' spans", "module 12in: the pipe is too small"});
}

TEST_F(Cli, InitialDeviationThatCannotBePlaced) {
  // sim/start.cpp refuses a start pose (key "start") in which the hull, a capsule of body.radius and
  // body.length along the body axis, would start inside the pipe wall. The repository's 240 mm body
  // fits at any allowed tilt, so this uses a 600 mm body pitched 60 deg in a 14 in pipe.
  const fs::path scenario = hull_in_the_wall_scenario();
  expect_bad_input({"run", scenario.string()}, scenario.string(), "start", {"hull"});
}

TEST_F(Cli, OutputDirectoryThatCannotBeCreated) {
  const fs::path blocker = dir_ / "a_regular_file";
  write_text(blocker, "x");
  for (const fs::path& out : {blocker / "sub", blocker}) {
    const CliResult r = run({"run", fixture("short.yaml"), "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_EQ(r.err.rfind("inpipe: error: " + out.string() + ": --out: ", 0), 0u) << r;
    EXPECT_NE(r.err.find("cannot create the output directory"), std::string::npos) << r;
  }
  EXPECT_EQ(read_text(blocker), "x");
}

TEST_F(Cli, OutputDirectoryIsCheckedBeforeTheRobotIsBuiltOrRun) {
  // A bad --out is reported first, before the input problems found while building the assets
  // (pipe_9in: no arm module spans the pipe) or while placing the robot (the hull in the wall):
  // so it cannot have waited for a whole simulation either.
  const fs::path blocker = dir_ / "a_regular_file", out = blocker / "sub";
  write_text(blocker, "x");
  for (const fs::path& scenario : {fs::path(fixture("pipe_9in.yaml")), hull_in_the_wall_scenario()}) {
    const CliResult r = run({"run", scenario.string(), "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.err.rfind("inpipe: error: " + out.string() + ": --out: cannot create the output directory", 0), 0u)
        << r;
  }
}

TEST_F(Cli, OutputDirectoryThatIsNotWritable) {
  // A directory that exists but takes no files: before the fix this was found only when the first
  // file was written after the run, and the error named that file.
  fs::path out;
  if (::geteuid() != 0) {
    out = dir_ / "read_only";
    fs::create_directories(out);
    ASSERT_EQ(::chmod(out.c_str(), 0555), 0);
  } else if (fs::is_directory("/proc")) {
    out = "/proc";  // root may write anywhere permissions allow; procfs takes no new files
  } else {
    GTEST_SKIP() << "running as root without /proc: no unwritable directory to test with";
  }
  const CliResult r = run({"run", fixture("short.yaml"), "--out", out.string(), "--quiet"});
  if (::geteuid() != 0) ::chmod(out.c_str(), 0755);  // so TearDown can remove it
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_EQ(r.out, "") << r;
  EXPECT_EQ(r.err.rfind("inpipe: error: " + out.string() + ": --out: the output directory is not writable", 0), 0u)
      << r;
}

TEST_F(Cli, RunRefusedAfterTheOutputCheckLeavesNoDirectoryBehind) {
  // The output directory is created before the assets are built; a run refused later removes the
  // directories it created (all levels) and leaves the ones that were there alone.
  const fs::path fresh = dir_ / "fresh", nested = fresh / "a" / "b";
  const fs::path existing = dir_ / "existing", populated = dir_ / "populated";
  fs::create_directories(existing);
  fs::create_directories(populated);
  write_text(populated / "keep.txt", "mine");
  const fs::path hull = hull_in_the_wall_scenario();
  for (const fs::path& out : {nested, existing, populated}) {
    for (const fs::path& scenario : {fs::path(fixture("pipe_9in.yaml")), hull}) {
      const CliResult r = run({"run", scenario.string(), "--out", out.string(), "--quiet"});
      EXPECT_EQ(r.exit_code, 2) << r;
    }
  }
  EXPECT_FALSE(fs::exists(fresh)) << "a refused run left " << fresh;
  EXPECT_TRUE(fs::is_directory(existing));
  EXPECT_TRUE(fs::is_empty(existing));
  EXPECT_EQ(list_dir(populated), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(read_text(populated / "keep.txt"), "mine");
}

// ---- Bad command lines -----------------------------------------------------------------------------

TEST_F(Cli, UnknownOption) { expect_bad_command_line({"run", "--bogus"}, "--bogus", "unknown option"); }

TEST_F(Cli, NegativeSeed) {
  expect_bad_command_line({"run", "--seed", "-1"}, "--seed", "expected an integer in [0, 2^64 - 1], got '-1'");
}

TEST_F(Cli, NonNumericSeed) {
  expect_bad_command_line({"run", "--seed", "abc"}, "--seed", "expected an integer in [0, 2^64 - 1], got 'abc'");
}

TEST_F(Cli, SeedBeyond64Bits) {
  expect_bad_command_line({"run", "--seed", "18446744073709551616"}, "--seed", "got '18446744073709551616'");
}

TEST_F(Cli, OptionWithoutItsValue) {
  expect_bad_command_line({"run", fixture("short.yaml"), "--seed"}, "--seed", "needs a value");
  expect_bad_command_line({"run", "--out"}, "--out", "needs a value");
}

TEST_F(Cli, OptionValueThatIsAnOption) {
  // `--out --quiet` forgot the directory; it must not become a directory named --quiet.
  expect_bad_command_line({"run", fixture("short.yaml"), "--out", "--quiet"}, "--out", "needs a value");
  EXPECT_FALSE(fs::exists(dir_ / "--quiet"));
  expect_bad_command_line({"run", "--out", "--seed", "7"}, "--out", "needs a value");
  expect_bad_command_line({"run", fixture("short.yaml"), "--seed", "--quiet"}, "--seed", "needs a value");
  expect_bad_command_line({"run", "--seed", "--out", "x"}, "--seed", "needs a value");
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(Cli, TwoScenarioFiles) {
  expect_bad_command_line({"run", fixture("short.yaml"), fixture("wrong_type.yaml")}, fixture("wrong_type.yaml"),
                          "only one scenario file");
}

TEST_F(Cli, UnknownCommand) { expect_bad_command_line({"fly"}, "fly", "unknown command"); }

// ---- statics and torques ----------------------------------------------------------------------------

TEST_F(Cli, StaticsPrintsTheTableWithThePapersFigures) {
  const CliResult r = run({"statics"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "") << r;
  for (const char* says : {"theta with F_N > W_total", "20 - 66 deg", "~2200 N mm", "2316.6 N mm",
                           "alternative reading", "Fig. 4", "The testbed uses eq. (1)-(4) as printed"})
    EXPECT_NE(r.out.find(says), std::string::npos) << says << "\n" << r;
}

TEST_F(Cli, StaticsJsonWithStiffness) {
  const CliResult r = run({"statics", "--json", "--stiffness", "4.5"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r;
  for (const char* key : {"curve", "theta_range_deg", "max_spring_moment_Nmm", "rescue_motor_capacity_Nmm",
                          "stiffness_sweep", "paper"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.value("stiffness_N_per_mm", 0.0), 4.5);
}

TEST_F(Cli, StaticsPlotWritesThePngs) {
  const CliResult r = run({"statics", "--plot", "plots"});
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* png : {"statics_normal_force.png", "statics_fig4.png"}) {
    std::error_code ec;
    EXPECT_GT(fs::file_size(dir_ / "plots" / png, ec), 1000u) << png << ": " << ec.message();
  }
}

TEST_F(Cli, PlotWithoutGnuplotNamesThePackage) {
  for (const char* cmd : {"statics", "torques"}) {
    const CliResult r = run({cmd, "--plot", "plots"}, {}, "PATH=/nonexistent ");
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_EQ(r.err.rfind("inpipe: error: <command line>: --plot: ", 0), 0u) << r;
    EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r;
    EXPECT_FALSE(fs::exists(dir_ / "plots")) << cmd;
  }
}

TEST_F(Cli, StaticsBadStiffness) {
  for (const char* bad : {"abc", "0", "-3", "nan", "inf", "3x", ""})
    expect_bad_command_line({"statics", "--stiffness", bad}, "--stiffness", "expected a positive number");
  expect_bad_command_line({"statics", "--stiffness"}, "--stiffness", "needs a value");
  expect_bad_command_line({"statics", "--stiffness", "--json"}, "--stiffness", "needs a value");
}

TEST_F(Cli, StaticsAndTorquesRefuseUnknownOptionsAndArguments) {
  expect_bad_command_line({"statics", "--bogus"}, "--bogus", "unknown option");
  expect_bad_command_line({"statics", "extra"}, "extra", "unexpected argument");
  expect_bad_command_line({"torques", "--bogus"}, "--bogus", "unknown option");
  expect_bad_command_line({"torques", "--plot"}, "--plot", "needs a value");
}

TEST_F(Cli, TorquesQuickJson) {
  const CliResult r = run({"torques", "--quick", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r;
  ASSERT_EQ(j["cases"].size(), 4u);
  ASSERT_EQ(j["grid"].size(), 4u);
  for (const auto& c : j["cases"])
    for (const char* key : {"speed_mps", "slope_deg", "drag_N", "sim_torque_Nm", "model_torque_Nm", "paper_torque_Nm",
                            "friction_needed", "friction_assumed", "outcome"})
      EXPECT_TRUE(c.contains(key)) << key;
}

}  // namespace
