// Compliant retraction over seeds (docs/physics-findings.md section 9, "Compliant retraction"): a
// constant tension on string 1 (the upper arm of the upright robot) from t = 5 s while the
// stabilizer drives at 0.05 m/s in the default 14 in pipe, the scenario of
// tests/integration/test_rescue_loop.cpp's RescueCompliance tests, at the defaults, for each case,
// tension and seed. Prints one line per run: case, tension, seed, outcome, wheel 1's mean press over
// the 2 s before the pull and from 1 s after it.
//   compliance_sweep SCENARIO_DIR [SEEDS]   (SCENARIO_DIR: the repository's benches/scenarios)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {

constexpr double kTensionOn_s = 5.0;  // as the tests: 4 s into the drive, at s = 0.69 m

struct Case {
  const char* name;
  const char* flow;      // the scenario's flow line, or "" for the file's (the fitted flow)
  const char* obstacle;  // an inline obstacles entry, or ""
  double distance_m;
  std::vector<double> tensions_N;
};

inpipe::config::Scenario scenario(const Case& c, const std::string& dir, std::uint64_t seed) {
  std::ostringstream y;
  y << "name: compliance_sweep\n"
       "robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}\n"
       "network: {file: ../../pipes/straight_14in.yaml}\n";
  if (*c.obstacle) y << "obstacles:\n  - " << c.obstacle << "\n";
  if (*c.flow) y << c.flow << "\n";
  y << "goal: {distance_m: " << c.distance_m << ", speed_mps: 0.05, acceleration_mps2: 0.2, timeout_s: 40}\n"
       "start: {axial_position_m: 0.5, settle_s: 1}\n"
       "sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}\n";
  inpipe::config::Scenario sc = inpipe::config::load_scenario_text(y.str(), "compliance_sweep.yaml", dir);
  sc.rescue.mode = inpipe::config::RescueMode::off;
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

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: compliance_sweep SCENARIO_DIR [SEEDS]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 4;
  if (seeds < 1) {
    std::fprintf(stderr, "compliance_sweep: SEEDS must be a positive integer, got '%s'\n", argv[2]);
    return 2;
  }
  const std::vector<Case> cases = {
      {"plain pipe, fitted flow against", "", "", 1.0, {0, 2, 3, 4, 5, 6, 7, 8}},
      {"plain pipe, still water", "flow: {speed_mps: 0}", "", 1.0, {0, 2, 3, 4, 6}},
      {"6 mm crown step (75 deg span), fitted flow", "",
       "{kind: step, at_s_m: 1.2, height_mm: 6, length_mm: 80, angle_deg: 180, span_deg: 75}", 1.4,
       {0, 2, 3, 4, 5, 6}},
  };
  std::printf("case | tension (N) | seed | outcome | wheel 1 press before -> after (N) | t end (s)\n");
  for (const Case& c : cases) {
    for (const double tension : c.tensions_N) {
      for (int seed = 1; seed <= seeds; ++seed) {
        const inpipe::sim::Assets a = inpipe::sim::build_assets(scenario(c, dir, static_cast<std::uint64_t>(seed)));
        inpipe::sim::RunHooks hooks;
        hooks.before_actuation = [&](std::int64_t tick, inpipe::sim::RunControls& ctl) {
          if (tension > 0.0 && static_cast<double>(tick) * a.dt_s >= kTensionOn_s) ctl.winch_tension_N[0] = tension;
        };
        const inpipe::sim::RunResult r = inpipe::sim::run(a, hooks);
        std::printf("%s | %.0f | %d | %s | %.2f -> %.2f | %.2f\n", c.name, tension, seed,
                    inpipe::sim::to_string(r.outcome).c_str(), mean_press(r, kTensionOn_s - 2.0, kTensionOn_s),
                    mean_press(r, kTensionOn_s + 1.0, 1e9), r.sim_time_s);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
