// Compliant retraction over seeds (docs/physics-findings.md section 9, "Compliant retraction"): a
// constant tension on string 1 (the upper arm of the upright robot) from t = 5 s while the
// stabilizer drives at 0.05 m/s in the default 14 in pipe, the scenario of
// tests/integration/test_rescue_loop.cpp's RescueCompliance tests, at the defaults, for each case,
// tension and seed. The first three cases pull from t = 5 s (s = 0.69 m), as the tests; the
// section's other obstacle rows from s = 1.0 m (the obstacle at 1.2 m), as their seed-1 runs did;
// the last two pull with a tension proportional to wheel 1's torque (Case::per_torque).
// Prints one line per run: case, tension, seed, outcome, wheel 1's mean press over the 2 s before
// the pull and from 1 s after it (the first three cases), the run's end time and its detail.
//   compliance_sweep SCENARIO_DIR [SEEDS [FIRST_CASE [LAST_CASE]]]
// (SCENARIO_DIR: the repository's benches/scenarios; cases numbered from 0 as listed below.)
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "guarded_main.hpp"

namespace {

constexpr double kTensionOn_s = 5.0;  // as the tests: 4 s into the drive, at s = 0.69 m
constexpr double kObstacleTensionOn_s_m = 1.0;  // the obstacle rows' pull: 0.2 m before the obstacle

struct Case {
  const char* name;
  const char* flow;      // the scenario's flow line, or "" for the file's (the fitted flow)
  const char* obstacle;  // an inline obstacles entry, or ""
  double distance_m;
  std::vector<double> tensions_N;
  bool pull_at_s = false;  // pull from s = kObstacleTensionOn_s_m instead of t = kTensionOn_s
  // tensions_N are gains (N of string per N m of wheel 1's applied torque, the last tick's; a
  // driving torque only) instead of constant tensions: the pull cancels the press that wheel 1's
  // traction adds through its arm (section 9's torque-proportional rows).
  bool per_torque = false;
  double speed_mps = 0.05;
  double roll_deg = 0.0;
  inpipe::config::RescueMode mode = inpipe::config::RescueMode::off;
};

inpipe::config::Scenario scenario(const Case& c, const std::string& dir, std::uint64_t seed) {
  std::ostringstream y;
  y << "name: compliance_sweep\n"
       "robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}\n"
       "network: {file: ../../pipes/straight_14in.yaml}\n";
  if (*c.obstacle) y << "obstacles:\n  - " << c.obstacle << "\n";
  if (*c.flow) y << c.flow << "\n";
  y << "goal: {distance_m: " << c.distance_m << ", speed_mps: " << c.speed_mps
    << ", acceleration_mps2: 0.2, timeout_s: 40}\n"
       "start: {axial_position_m: 0.5, settle_s: 1, roll_deg: "
    << c.roll_deg << "}\n"
       "sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}\n";
  inpipe::config::Scenario sc = inpipe::config::load_scenario_text(y.str(), "compliance_sweep.yaml", dir);
  sc.rescue.mode = c.mode;
  sc.sim.seed = seed;
  return sc;
}

double mean_press(const inpipe::sim::RunResult& r, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (const inpipe::sim::Sample& s : r.trajectory)
    if (s.t_s >= t0 && s.t_s < t1) sum += s.normal_force_N[0], ++n;
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace

static int sweep_main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: compliance_sweep SCENARIO_DIR [SEEDS [FIRST_CASE [LAST_CASE]]]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 4;
  if (seeds < 1) {
    std::fprintf(stderr, "compliance_sweep: SEEDS must be a positive integer, got '%s'\n", argv[2]);
    return 2;
  }
  const std::vector<Case> base_cases = {
      {"plain pipe, fitted flow against", "", "", 1.0, {0, 2, 3, 4, 5, 6, 7, 8}},
      {"plain pipe, still water", "flow: {speed_mps: 0}", "", 1.0, {0, 2, 3, 4, 6}},
      {"6 mm crown step (75 deg span), fitted flow", "",
       "{kind: step, at_s_m: 1.2, height_mm: 6, length_mm: 80, angle_deg: 180, span_deg: 75}", 1.4,
       {0, 2, 3, 4, 5, 6}},
  };
  std::vector<Case> cases = base_cases;
  const auto crown_step = [](int h_mm) {
    return "{kind: step, at_s_m: 1.2, height_mm: " + std::to_string(h_mm) +
           ", length_mm: 80, angle_deg: 180, span_deg: 75}";
  };
  // One dome (a nodule of radius h) on the crown, on wheel 1's track.
  const auto crown_dome = [](int h_mm) {
    return "{kind: nodules, at_s_m: 1.2, height_mm: " + std::to_string(h_mm) + ", length_mm: " +
           std::to_string(2 * h_mm) + ", angle_deg: 180, span_deg: 1, count: 1, seed: 1}";
  };
  const auto ring_step = [](int h_mm) {
    return "{kind: step, at_s_m: 1.2, height_mm: " + std::to_string(h_mm) +
           ", length_mm: 80, angle_deg: 0, span_deg: 360}";
  };
  const auto block_60 = [](int h_mm) {
    return "{kind: debris_block, at_s_m: 1.2, height_mm: " + std::to_string(h_mm) +
           ", length_mm: 80, width_mm: 60, angle_deg: 60}";
  };
  // Rolled 60 deg: wheel 1 (an upper-side wheel) runs at 120 deg.
  const auto rolled_step = [](int h_mm) {
    return "{kind: step, at_s_m: 1.2, height_mm: " + std::to_string(h_mm) +
           ", length_mm: 80, angle_deg: 120, span_deg: 60}";
  };
  std::vector<std::string> names, obstacles;  // owned text for the cases' const char* fields
  names.reserve(64), obstacles.reserve(64);
  const auto add = [&](const std::string& name, const std::string& obstacle, std::vector<double> tensions,
                       double speed_mps, double roll_deg, inpipe::config::RescueMode mode) {
    names.push_back(name), obstacles.push_back(obstacle);
    Case c{nullptr, "", nullptr, 1.4, std::move(tensions)};
    c.pull_at_s = true, c.speed_mps = speed_mps, c.roll_deg = roll_deg, c.mode = mode;
    cases.push_back(c);
  };
  using M = inpipe::config::RescueMode;
  add("8 mm crown step", crown_step(8), {0, 2, 4, 5, 6}, 0.05, 0, M::off);
  add("10 mm crown step", crown_step(10), {0, 3, 6, 9, 12}, 0.05, 0, M::off);
  add("10 mm crown step, 0.2 m/s", crown_step(10), {0, 3, 6, 9, 12, 15}, 0.2, 0, M::off);
  for (const int h : {10, 20, 30})
    for (const double v : {0.05, 0.2})
      add(std::to_string(h) + " mm crown dome, " + (v < 0.1 ? "0.05" : "0.2") + " m/s", crown_dome(h), {0, 3}, v,
          0, M::off);
  for (const int h : {4, 6})
    for (const double v : {0.05, 0.2})
      add(std::to_string(h) + " mm full-ring step, " + (v < 0.1 ? "0.05" : "0.2") + " m/s", ring_step(h),
          {0, 3, 5}, v, 0, M::off);
  for (const int h : {12, 20}) add(std::to_string(h) + " mm debris block at 60 deg", block_60(h), {0, 3, 5}, 0.05, 0, M::off);
  for (const int h : {6, 10, 14, 18})
    add("rolled 60, " + std::to_string(h) + " mm 60-span step under wheel 1", rolled_step(h), {0, 3, 6}, 0.05, 60,
        M::off);
  const std::pair<M, const char*> modes[] = {{M::off, "off"}, {M::reactive, "reactive"}, {M::predictive, "predictive"}};
  for (const char* v : {"0.1", "0.15", "0.2"})
    for (const auto& [m, mode_name] : modes)
      add(std::string("rolled 60, 18 mm step, ") + v + " m/s, rescue " + mode_name, rolled_step(18), {0},
          std::atof(v), 60, m);
  for (const int h : {20, 22})
    add("rolled 60, " + std::to_string(h) + " mm 60-span step under wheel 1", rolled_step(h), {0, 2, 4}, 0.05, 60,
        M::off);
  // The two rows whose tension follows wheel 1's torque (last in the list, so the numbering above
  // is kept): the 6 mm crown step at 27, 40 and 53 N per N m, the rolled 22 mm step at 15.
  add("6 mm crown step, tension per wheel-1 torque", crown_step(6), {27, 40, 53}, 0.05, 0, M::off);
  cases.back().per_torque = true;
  add("rolled 60, 22 mm 60-span step under wheel 1, tension per wheel-1 torque", rolled_step(22), {15}, 0.05,
      60, M::off);
  cases.back().per_torque = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    cases[base_cases.size() + i].name = names[i].c_str();
    cases[base_cases.size() + i].obstacle = obstacles[i].c_str();
  }
  const int first = argc > 3 ? std::atoi(argv[3]) : 0;
  const int last = argc > 4 ? std::atoi(argv[4]) : static_cast<int>(cases.size()) - 1;
  if (first < 0 || last < first || last >= static_cast<int>(cases.size())) {
    std::fprintf(stderr, "compliance_sweep: cases are 0-%zu, got %d-%d\n", cases.size() - 1, first, last);
    return 2;
  }
  std::printf("case | tension (N, or N per N m) | seed | outcome | wheel 1 press before -> after (N) | t end (s) | detail\n");
  for (int ci = first; ci <= last; ++ci) {
    const Case& c = cases[static_cast<std::size_t>(ci)];
    for (const double tension : c.tensions_N) {
      for (int seed = 1; seed <= seeds; ++seed) {
        const inpipe::sim::Assets a = inpipe::sim::build_assets(scenario(c, dir, static_cast<std::uint64_t>(seed)));
        inpipe::sim::RunHooks hooks;
        double wheel1_torque_Nm = 0.0;  // wheel 1's applied torque, the last tick's
        bool reached = false;  // the body centre past kObstacleTensionOn_s_m (read after each step)
        hooks.after_step = [&](std::int64_t, const inpipe::physics::PhysicsWorld& w) {
          if (c.pull_at_s && !reached)
            reached = a.route.nearest_s(w.read_state().X_WB.translation()) >= kObstacleTensionOn_s_m;
        };
        hooks.before_actuation = [&](std::int64_t tick, inpipe::sim::RunControls& ctl) {
          const bool on = c.pull_at_s ? reached : static_cast<double>(tick) * a.dt_s >= kTensionOn_s;
          const double pull_N = c.per_torque ? tension * std::max(0.0, wheel1_torque_Nm) : tension;
          if (pull_N > 0.0 && on) ctl.winch_tension_N[0] = pull_N;
        };
        hooks.after_actuation = [&](std::int64_t, const inpipe::sim::Actuation& act) {
          wheel1_torque_Nm = act.wheel_torque_Nm[0];
        };
        const inpipe::sim::RunResult r = inpipe::sim::run(a, hooks);
        const double press_before = c.pull_at_s ? std::nan("") : mean_press(r, kTensionOn_s - 2.0, kTensionOn_s);
        const double press_after = c.pull_at_s ? std::nan("") : mean_press(r, kTensionOn_s + 1.0, 1e9);
        std::printf("%s | %g | %d | %s | %.2f -> %.2f | %.2f | %s\n", c.name, tension, seed,
                    inpipe::sim::to_string(r.outcome).c_str(), press_before, press_after, r.sim_time_s,
                    r.outcome_detail.c_str());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  return inpipe::remeasure::guarded_main("compliance_sweep", [&] { return sweep_main(argc, argv); });
}
