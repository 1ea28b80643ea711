// bench_tick: the cost of one tick of the default run on today's contact path and on the new one,
// the testbed's overhead over bare Bullet, and (optionally) the MuJoCo peer's step, side by side.
//
// 1. Runs the embedded default scenario (or SCENARIO.yaml) `repeats` times on each path and reports
//    the median microseconds per tick and real-time factor. Both paths are stated in full
//    (benches/contact_paths.hpp), whatever the scenario chooses:
//      today: pipe.wall_model: mesh, sim.contact_solver: bullet, sim.solver_iterations: 30,
//             pipe.wheel_lateral: coulomb (the contact before issue 16, kept behind those keys);
//      new:   pipe.wall_model: analytic, sim.contact_solver: direct, pipe.wheel_lateral: creep (the
//             converged contact of issue 16, the scenarios' default once it is switched).
// 2. On each path, records every tick's actuation (arm, wheel torques, drag force) from one run and
//    replays it open loop in a fresh world built from the same assets: the same scene, stepped by
//    bare physics with no controller, sensing, motor models or monitor. The physics is deterministic,
//    so the replay reproduces the run; the bench says whether it did bit for bit.
// 3. --peer BINARY: the MuJoCo peer's benchmark (built from its own sources with its build.sh), run
//    as `BINARY DIR/models/pipe_coarse_wheelcol.xml newton REPEATS 10000` with DIR the binary's
//    folder: its robot against the 32-box pipe with only the wheels colliding; its median us/step.
// Prints one line per measurement and the ratios. Timings are wall clock and this thread's CPU time
// (the peer's: its process's CPU time over every step it ran, its untimed diagnostic and profiling
// runs and model loading included, so an upper bound); on a shared machine the CPU time is the one
// to read. Use the median, and valgrind --tool=callgrind for repeatable instruction counts.
//
// usage: bench_tick [SCENARIO.yaml] [--repeats N] [--peer BINARY]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <time.h>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

#include "contact_paths.hpp"

namespace {

using namespace inpipe;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct PathFigures {
  double assets_ms = 0.0;
  double full_us = 0.0, bare_us = 0.0;          // wall clock, medians per tick
  double full_cpu_us = 0.0, bare_cpu_us = 0.0;  // this thread's CPU time, medians per tick
  std::int64_t ticks = 0;
  std::string outcome;
  bool replay_identical = false;
};

bool same_state(const physics::RobotState& x, const physics::RobotState& y) {
  bool eq = x.X_WB.matrix() == y.X_WB.matrix() && x.v_WB_W == y.v_WB_W && x.w_WB_W == y.w_WB_W;
  for (int i = 0; i < 3; ++i) eq = eq && x.beta_rad[i] == y.beta_rad[i] && x.wheel_rate_rad_s[i] == y.wheel_rate_rad_s[i];
  return eq;
}

// The full loop `repeats` times (the first also records its actuation), then bare physics replaying it.
PathFigures measure(const config::Scenario& sc, int repeats) {
  PathFigures f;
  const auto t_assets = std::chrono::steady_clock::now();
  const sim::Assets assets = sim::build_assets(sc);
  f.assets_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_assets).count();

  std::vector<sim::Actuation> log;
  sim::RunHooks record;
  record.after_actuation = [&](std::int64_t, const sim::Actuation& a) { log.push_back(a); };
  std::vector<double> full_us, full_cpu_us;
  sim::RunResult first;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = thread_cpu_s();
    const sim::RunResult res = sim::run(assets, r == 0 ? record : sim::RunHooks{});
    full_cpu_us.push_back((thread_cpu_s() - c0) / static_cast<double>(res.ticks) * 1e6);
    full_us.push_back(res.wall_time_s / static_cast<double>(res.ticks) * 1e6);
    if (r == 0) first = res;
  }

  std::vector<double> bare_us, bare_cpu_us;
  physics::RobotState last_bare;
  for (int r = 0; r < repeats; ++r) {
    physics::PhysicsWorld world(assets.multibody, assets.wall, sim::step_spec(assets), sim::initial_state(assets));
    const double c0 = thread_cpu_s();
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
    bare_cpu_us.push_back((thread_cpu_s() - c0) / static_cast<double>(log.size()) * 1e6);
    last_bare = world.read_state();
  }
  f.full_us = median(full_us);
  f.bare_us = median(bare_us);
  f.full_cpu_us = median(full_cpu_us);
  f.bare_cpu_us = median(bare_cpu_us);
  f.ticks = first.ticks;
  f.outcome = sim::to_string(first.outcome);
  f.replay_identical = same_state(last_bare, first.final_state);
  return f;
}

struct PeerFigures {
  double wall_us = -1.0;  // its RESULT line's median us/step; negative when it gave none
  double cpu_us = 0.0;    // its process's CPU time over all (repeats + 2) x 10000 steps it ran
};

PeerFigures run_peer(const std::string& binary, int repeats) {
  const std::size_t slash = binary.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : binary.substr(0, slash);
  const std::string cmd = sh_word(binary) + " " + sh_word(dir + "/models/pipe_coarse_wheelcol.xml") + " newton " +
                          std::to_string(repeats) + " 10000 2>&1";
  PeerFigures p;
  const double c0 = children_cpu_s();
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return p;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), static_cast<int>(line.size()), pipe)) {
    const std::string l(line.data());
    const std::size_t at = l.find("median=");
    if (l.rfind("RESULT", 0) == 0 && at != std::string::npos) p.wall_us = std::atof(l.c_str() + at + 7);
  }
  pclose(pipe);
  p.cpu_us = (children_cpu_s() - c0) / ((repeats + 2) * 10000.0) * 1e6;
  return p;
}

void print_path(const char* name, const PathFigures& f, double dt_s) {
  std::printf("  %-6s testbed median %8.2f us/tick wall, %8.2f CPU (real-time factor %6.1fx wall; outcome %s, "
              "%lld ticks, assets %.1f ms)\n",
              name, f.full_us, f.full_cpu_us, dt_s * 1e6 / f.full_us, f.outcome.c_str(), static_cast<long long>(f.ticks),
              f.assets_ms);
  std::printf("  %-6s bare    median %8.2f us/tick wall, %8.2f CPU (physics only, replayed actuation; final state %s "
              "the testbed's bit for bit); testbed / bare = %.3f CPU\n",
              name, f.bare_us, f.bare_cpu_us, f.replay_identical ? "equals" : "DIFFERS FROM", f.full_cpu_us / f.bare_cpu_us);
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: bench_tick [SCENARIO.yaml] [--repeats N] [--peer BINARY]";
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", usage);
    return 0;
  }
  try {
    std::string path, peer;
    int repeats = 5;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--repeats" && i + 1 < argc) {
        repeats = std::atoi(argv[++i]);
        if (repeats < 1) throw InputError("<command line>", "--repeats", "must be a positive integer");
      } else if (a == "--peer" && i + 1 < argc) {
        peer = argv[++i];
      } else if (path.empty() && a[0] != '-') {
        path = a;
      } else {
        throw InputError("<command line>", a, usage);
      }
    }
    const config::Scenario given = path.empty() ? config::default_scenario() : config::load_scenario_file(path);
    config::Scenario today = given, next = given;
    bench::state_today_path(today);
    bench::state_new_path(next);
    const PathFigures a = measure(today, repeats);
    const PathFigures b = measure(next, repeats);
    const double dt_s = 1.0 / today.sim.tick_hz;
    std::printf("bench_tick: scenario '%s' at %d Hz, %d repeats; today = %s; new = %s\n", today.name.c_str(),
                today.sim.tick_hz, repeats, bench::kTodayPath, bench::kNewPath);
    print_path("today", a, dt_s);
    print_path("new", b, dt_s);
    std::printf("  ratio  new / today: testbed %.3f wall, %.3f CPU; bare %.3f wall, %.3f CPU\n", b.full_us / a.full_us,
                b.full_cpu_us / a.full_cpu_us, b.bare_us / a.bare_us, b.bare_cpu_us / a.bare_cpu_us);
    if (!peer.empty()) {
      const PeerFigures p = run_peer(peer, repeats);
      if (p.wall_us <= 0.0) throw InputError("<command line>", "--peer", "'" + peer + "' gave no RESULT line with a median");
      std::printf("  peer   MuJoCo pipe_coarse_wheelcol (Newton) median %8.2f us/step wall, %8.2f CPU (all its steps)\n",
                  p.wall_us, p.cpu_us);
      std::printf("  ratio  testbed / peer: today %.3f wall, %.3f CPU; new %.3f wall, %.3f CPU\n", a.full_us / p.wall_us,
                  a.full_cpu_us / p.cpu_us, b.full_us / p.wall_us, b.full_cpu_us / p.cpu_us);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_tick: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tick: internal error: %s\n", e.what());
    return 1;
  }
}
