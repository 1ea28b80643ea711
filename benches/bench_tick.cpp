// bench_tick: the cost of one tick of the default run, and the testbed's overhead over bare Bullet.
//
// 1. Runs the embedded default scenario (or SCENARIO.yaml) `repeats` times and reports the median
//    microseconds per tick and real-time factor.
// 2. Records every tick's actuation (arm, wheel torques, drag force) from one run and replays it
//    open loop in a fresh Bullet world built from the same assets: the same scene, stepped by bare
//    Bullet with no controller, sensing, motor models or monitor. Bullet is deterministic, so the
//    replay reproduces the run; the bench says whether it did bit for bit.
// Prints one line per measurement and the ratio. Timings are wall clock on this machine: use the
// median, and valgrind --tool=callgrind for repeatable instruction counts.
//
// usage: bench_tick [SCENARIO.yaml] [--repeats N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", "usage: bench_tick [SCENARIO.yaml] [--repeats N]");
    return 0;
  }
  using namespace inpipe;
  try {
    std::string path;
    int repeats = 5;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--repeats" && i + 1 < argc) {
        repeats = std::atoi(argv[++i]);
        if (repeats < 1) throw InputError("<command line>", "--repeats", "must be a positive integer");
      } else if (path.empty() && a[0] != '-') {
        path = a;
      } else {
        throw InputError("<command line>", a, "usage: bench_tick [SCENARIO.yaml] [--repeats N]");
      }
    }
    const config::Scenario sc = path.empty() ? config::default_scenario() : config::load_scenario_file(path);
    const auto t_assets = std::chrono::steady_clock::now();
    const sim::Assets assets = sim::build_assets(sc);
    const double assets_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_assets).count();

    // Full testbed runs; the first also records its actuation.
    std::vector<sim::Actuation> log;
    sim::RunHooks record;
    record.after_actuation = [&](std::int64_t, const sim::Actuation& a) { log.push_back(a); };
    std::vector<double> full_us;
    sim::RunResult first;
    for (int r = 0; r < repeats; ++r) {
      const sim::RunResult res = sim::run(assets, r == 0 ? record : sim::RunHooks{});
      full_us.push_back(res.wall_time_s / static_cast<double>(res.ticks) * 1e6);
      if (r == 0) first = res;
    }

    // Bare Bullet: the same world, the recorded actuation, nothing else.
    std::vector<double> bare_us;
    physics::RobotState last_bare;
    for (int r = 0; r < repeats; ++r) {
      physics::PhysicsWorld world(assets.multibody, assets.wall, sim::step_spec(assets), sim::initial_state(assets));
      const auto t0 = std::chrono::steady_clock::now();
      for (const sim::Actuation& a : log) {
        for (int i = 0; i < 3; ++i) {
          world.add_arm_torque(i, a.arm_torque_Nm[i]);
          world.add_wheel_torque(i, a.wheel_torque_Nm[i]);
        }
        world.add_base_force_W(a.base_force_W_N);
        world.step();
      }
      bare_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
                        static_cast<double>(log.size()));
      last_bare = world.read_state();
    }
    const auto same = [](const physics::RobotState& x, const physics::RobotState& y) {
      bool eq = x.X_WB.matrix() == y.X_WB.matrix() && x.v_WB_W == y.v_WB_W && x.w_WB_W == y.w_WB_W;
      for (int i = 0; i < 3; ++i) eq = eq && x.beta_rad[i] == y.beta_rad[i] && x.wheel_rate_rad_s[i] == y.wheel_rate_rad_s[i];
      return eq;
    };
    const bool identical = same(last_bare, first.final_state);

    const double dt = assets.dt_s;
    const double full = median(full_us), bare = median(bare_us);
    std::printf("bench_tick: scenario '%s', %lld ticks per run at %d Hz, %d repeats, assets built in %.1f ms\n",
                sc.name.c_str(), static_cast<long long>(first.ticks), sc.sim.tick_hz, repeats, assets_ms);
    std::printf("  testbed   median %8.2f us/tick   real-time factor %6.1fx   (outcome %s)\n", full,
                dt * 1e6 / full, sim::to_string(first.outcome).c_str());
    std::printf("  bare      median %8.2f us/tick   real-time factor %6.1fx   (Bullet only, replayed actuation)\n",
                bare, dt * 1e6 / bare);
    std::printf("  overhead  testbed / bare = %.3f\n", full / bare);
    std::printf("  replay    bare final state %s the testbed's, bit for bit\n", identical ? "equals" : "DIFFERS FROM");
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_tick: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tick: internal error: %s\n", e.what());
    return 1;
  }
}
