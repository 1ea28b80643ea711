// The self-rescue machine (control/rescue_machine.hpp) in the full loop: the sim feeds it the sensed
// state (and, in predictive mode, the clearance look-ahead), applies its winch targets and speed
// override, counts its activations and logs them in the trajectory; its `stuck` ends the run.
//
// The obstacle is a 10 mm step on the crown (span 75 deg centred on 180 deg) under wheel 1 of the
// upright robot, at s = 1.2 m, met at 0.2 m/s. Measured (docs: the rescue_demo finding in the
// report of this issue): the stabilizer alone is thrown out (unstable, yaw 30 deg); reactive
// detects the strike from the attitude and stops the robot without tipping, then gives up (stuck);
// predictive retracts the upper arm before the wheel reaches the step and gives up after its
// retries, because the upper arm's 0.15 s retraction budget ends every attempt (a retracted upper
// arm tips the free robot). No rescue_demo exists for this robot with the machine's defaults.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/load.hpp"
#include "report/run_files.hpp"
#include "sim/assets.hpp"
#include "sim/run.hpp"

namespace inpipe {
namespace {

constexpr double kObstacleS_m = 1.2;

config::Scenario crown_step(config::RescueMode mode) {
  const std::string yaml =
      "name: rescue_loop\n"
      "robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}\n"
      "network: {file: ../../pipes/straight_14in.yaml}\n"
      "obstacles:\n"
      "  - {kind: step, at_s_m: 1.2, height_mm: 10, length_mm: 80, angle_deg: 180, span_deg: 75}\n"
      "goal: {distance_m: 1.3, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 40}\n"
      "start: {axial_position_m: 0.5, settle_s: 1}\n"
      "sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}\n";
  config::Scenario sc =
      config::load_scenario_text(yaml, "rescue_loop.yaml", std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios");
  sc.rescue.mode = mode;
  return sc;
}

// The trajectory's column `name`, as numbers.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  }
  std::size_t k = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) k = i;
  EXPECT_LT(k, header.size()) << "no column " << name;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string f;
    for (std::size_t i = 0; std::getline(r, f, ','); ++i)
      if (i == k) out.push_back(i == 2 ? 0.0 : std::stod(f));
  }
  return out;
}

struct LoopRun {
  sim::Assets assets;
  sim::RunResult result;
  std::string csv;
};

LoopRun run_loop(config::RescueMode mode) {
  LoopRun r{sim::build_assets(crown_step(mode)), {}, {}};
  r.result = sim::run(r.assets);
  r.csv = report::trajectory_csv(r.result);
  return r;
}

TEST(RescueLoop, ModeOffNeverActivatesAndTheStrikeThrowsTheRobot) {
  const LoopRun r = run_loop(config::RescueMode::off);
  EXPECT_EQ(r.result.outcome, sim::Outcome::unstable) << r.result.outcome_detail;
  EXPECT_EQ(r.result.rescue_activations, 0);
  EXPECT_TRUE(r.result.rescue_events.empty());
  for (const double v : column(r.csv, "rescue_state")) ASSERT_EQ(v, 0.0);
  for (const double v : column(r.csv, "rescue_target1_deg")) ASSERT_EQ(v, 0.0);  // string released
}

TEST(RescueLoop, ReactiveActivationAfterTheStrikeIsCountedAndLogged) {
  const LoopRun r = run_loop(config::RescueMode::reactive);
  ASSERT_GE(r.result.rescue_activations, 1);
  ASSERT_FALSE(r.result.rescue_events.empty());
  const control::RescueEvent& first = r.result.rescue_events.front();
  EXPECT_EQ(first.attempt, 1);
  EXPECT_NE(first.trigger, control::RescueTrigger::predicted);
  EXPECT_TRUE(first.arms[0]) << "wheel 1 meets the crown step";
  // Reactive: after the strike, i.e. with the body (and wheel 1, 17 mm behind it) near the step.
  EXPECT_GT(first.s_m, kObstacleS_m - 0.06);
  // Logged in the trajectory: the count steps up and the state leaves idle, the winch is commanded.
  const auto count = column(r.csv, "rescue_activations");
  const auto state = column(r.csv, "rescue_state");
  const auto target = column(r.csv, "rescue_target1_deg");
  EXPECT_EQ(count.front(), 0.0);
  EXPECT_EQ(count.back(), r.result.rescue_activations);
  bool active = false, commanded = false;
  for (std::size_t i = 0; i < state.size(); ++i) {
    active = active || state[i] >= 2.0;
    commanded = commanded || target[i] > 0.0;
  }
  EXPECT_TRUE(active);
  EXPECT_TRUE(commanded);
  // The machine's stop keeps the robot from tipping; it then gives up, which ends the run as stuck
  // (not a timeout, not the monitor's stuck window).
  EXPECT_EQ(r.result.outcome, sim::Outcome::stuck);
  EXPECT_NE(r.result.outcome_detail.find("self-rescue gave up"), std::string::npos) << r.result.outcome_detail;
  EXPECT_LT(r.result.max_abs_yaw_deg_all, 30.0);
}

TEST(RescueLoop, PredictiveRetractsBeforeTheWheelReachesTheObstacleWithinTheTensionLimit) {
  const LoopRun r = run_loop(config::RescueMode::predictive);
  ASSERT_GE(r.result.rescue_activations, 1);
  const control::RescueEvent& first = r.result.rescue_events.front();
  EXPECT_EQ(first.trigger, control::RescueTrigger::predicted);
  EXPECT_TRUE(first.arms[0]);
  EXPECT_FALSE(first.arms[1] || first.arms[2]);
  // Before the obstacle: the body is behind the step's leading edge (and wheel 1 behind the body).
  EXPECT_LT(first.s_m, kObstacleS_m - 0.05);
  // The query reported the step ahead of wheel 1 at the activation's time, about its height.
  const auto t = column(r.csv, "t_s");
  const auto d1 = column(r.csv, "clearance1_distance_m");
  const auto h1 = column(r.csv, "clearance1_height_mm");
  bool seen = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(t[i] - first.t_s) > 0.006) continue;
    seen = true;
    EXPECT_GT(d1[i], 0.0);
    EXPECT_NEAR(h1[i], 10.0, 1.5);
  }
  EXPECT_TRUE(seen);
  // The arm was pulled in by its string, never beyond what the winch can hold.
  const auto tension = column(r.csv, "string1_tension_N");
  const double limit = r.assets.string_tension_limit_N;
  double max_tension = 0.0;
  for (const double v : tension) max_tension = std::max(max_tension, v);
  EXPECT_GT(max_tension, 0.5);
  EXPECT_LE(max_tension, limit * (1.0 + 1e-9)) << "limit " << limit << " N";
  // It never struck: the attitude stayed in the stabilizer's band; the upper arm's retraction budget
  // ends every attempt, so the machine gives up in front of the step.
  EXPECT_LT(r.result.max_abs_yaw_deg, 5.0);
  EXPECT_EQ(r.result.outcome, sim::Outcome::stuck);
  EXPECT_NE(r.result.outcome_detail.find("self-rescue gave up"), std::string::npos) << r.result.outcome_detail;
  EXPECT_EQ(r.result.rescue_events.size(), static_cast<std::size_t>(r.assets.rescue.max_retries + 1));
  EXPECT_EQ(r.result.rescue_events.back().attempt, r.assets.rescue.max_retries + 1);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RescueLoop, CliRescueOverridesTheScenarioAndRefusesBadValues) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / ("inpipe_rescue_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bin = INPIPE_CLI_BINARY;
  EXPECT_EQ(shell("'" + bin + "' run --rescue sometimes 2>'" + (dir / "bad.err").string() + "' >/dev/null"), 2);
  const std::string err = slurp(dir / "bad.err");
  EXPECT_NE(err.find("--rescue"), std::string::npos) << err;
  EXPECT_NE(err.find("allowed: off, reactive, predictive"), std::string::npos) << err;

  std::ofstream(dir / "short.yaml") << "name: short\nrobot: {file: " << INPIPE_SOURCE_DIR
                                    << "/robots/smartcrawler.yaml}\ngoal: {distance_m: 0.2}\n"
                                       "start: {settle_s: 0.2}\nrescue: {mode: off}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(shell("'" + bin + "' run '" + (dir / "short.yaml").string() + "' --rescue predictive --quiet --out '" +
                  out.string() + "'"),
            0);
  const std::string resolved = slurp(out / "resolved.yaml");
  EXPECT_NE(resolved.find("rescue:\n  mode: predictive\n  clearance_every_ticks: 10\n  horizon_m: 0.5\n"),
            std::string::npos)
      << resolved;
  EXPECT_NE(slurp(out / "summary.json").find("\"rescue_mode\": \"predictive\""), std::string::npos);
  const std::string csv = slurp(out / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",drag_N,hull_contact,rescue_state,rescue_activations,rescue_trigger,rescue_target1_deg,"),
            std::string::npos)
      << header;
  EXPECT_EQ(header.rfind("tick,t_s,phase,s_m,", 0), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace inpipe
