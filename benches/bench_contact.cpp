// bench_contact: what a physics tick costs on each contact path, side by side in one process.
//
// Every path steps the same robot from the same start with the same controller at the physics
// level (sim::PhysicsDrive: springs, the stabilizer's wheel torques, drag; no sensor noise, no
// rescue): settle, then the scenario's ramp to its goal speed. Paths (physics options):
//   today          meshed wall, Bullet's solver, StepSpec::solver_iterations (30), Coulomb
//   bullet-creep   meshed wall, Bullet's solver with the creep rows, 300 iterations (today's option)
//   direct         meshed wall, the direct solve (StepSpec::contact.kind = direct), creep
//   direct-coulomb meshed wall, the direct solve, rigid lateral
//   analytic       analytic wall (WallSpec::analytic) for the wheels, the direct solve, creep
//   analytic-bullet analytic wall, Bullet's solver, 30 iterations, Coulomb
// and, for reference, the full loop of today's default run (sim::run: sensing, noise, monitor,
// recording) over the same number of ticks.
// Per path: the median wall-clock microseconds per tick over the repeats (actuate + step), and
// what the contact did: distance, the lower wheels' mean friction use and normal forces while
// driving, the direct solve's Newton iterations per step, steps that missed the tolerance and the
// largest residual. Timings are wall clock on a shared machine: use the medians, and
// valgrind --tool=callgrind --toggle-collect='inpipe::physics::PhysicsWorld::step*' with --only
// for repeatable instruction counts.
//
// usage: bench_contact [SCENARIO.yaml] [--repeats N] [--seconds S] [--only PATH]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/analytic_wall.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/physics_drive.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using namespace inpipe;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

struct Path {
  std::string name;
  bool analytic = false;
  physics::ContactSolverKind solver = physics::ContactSolverKind::bullet;
  physics::WheelLateral lateral = physics::WheelLateral::coulomb;
  int iterations = 0;  // 0: the scenario's sim.solver_iterations
};

struct Figures {
  double us_per_tick = 0.0, distance_m = 0.0, friction_use = 0.0, lower_normal_N = 0.0;
  bool finite = true;
  physics::ContactSolveStats solve;
};

Figures run_path(const sim::Assets& a, const Path& p, const std::shared_ptr<const physics::Wall>& wall,
                 std::int64_t ticks, double settle_s) {
  physics::StepSpec step = sim::step_spec(a);
  step.contact.kind = p.solver;
  step.wheel_lateral.kind = p.lateral;
  if (p.iterations > 0) step.solver_iterations = p.iterations;
  const physics::InitialState init = p.analytic ? sim::analytic_initial_state(a) : sim::initial_state(a);
  physics::PhysicsWorld world(a.multibody, wall, step, init);
  sim::PhysicsDrive drive(a, settle_s, a.scenario.goal.speed_mps);
  const double mu = a.scenario.robot.wheel_friction * a.scenario.pipe.wall_friction;
  const Eigen::Vector3d start = world.read_state().X_WB.translation();
  const std::int64_t settle_ticks = std::llround(settle_s / a.dt_s);
  Figures f;
  double use = 0.0, normal = 0.0;
  int samples = 0;
  double busy_s = 0.0;
  for (std::int64_t k = 0; k < ticks; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    drive.actuate(k, world);
    world.step();
    busy_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (k < settle_ticks + 1000) continue;  // the ramp and its transient
    const auto c = world.read_wheel_contacts();
    for (int i = 1; i < 3; ++i) {
      if (!c[i].in_contact()) continue;
      use += c[i].friction_force_N / (mu * c[i].normal_force_N);
      normal += c[i].normal_force_N;
      ++samples;
    }
  }
  f.us_per_tick = busy_s / static_cast<double>(ticks) * 1e6;
  f.distance_m = (world.read_state().X_WB.translation() - start).norm();
  f.friction_use = samples ? use / samples : std::nan("");
  f.lower_normal_N = samples ? normal / samples : std::nan("");
  f.finite = world.state_is_finite();
  f.solve = world.read_contact_solve();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string path, only;
    int repeats = 3;
    double seconds = 8.0;
    const std::string usage = "usage: bench_contact [SCENARIO.yaml] [--repeats N] [--seconds S] [--only PATH]";
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--repeats" && i + 1 < argc) {
        repeats = std::atoi(argv[++i]);
        if (repeats < 1) throw InputError("<command line>", "--repeats", "must be a positive integer");
      } else if (arg == "--seconds" && i + 1 < argc) {
        seconds = std::atof(argv[++i]);
        if (!(seconds >= 2.0) || seconds > 1000.0)
          throw InputError("<command line>", "--seconds", "must be in [2, 1000] (1 s settle, then the drive)");
      } else if (arg == "--only" && i + 1 < argc) {
        only = argv[++i];
      } else if (path.empty() && !arg.empty() && arg[0] != '-') {
        path = arg;
      } else {
        throw InputError("<command line>", arg, usage);
      }
    }
    const std::vector<Path> paths = {
        {"today", false, physics::ContactSolverKind::bullet, physics::WheelLateral::coulomb, 0},
        {"bullet-creep", false, physics::ContactSolverKind::bullet, physics::WheelLateral::creep, 300},
        {"direct", false, physics::ContactSolverKind::direct, physics::WheelLateral::creep, 0},
        {"direct-coulomb", false, physics::ContactSolverKind::direct, physics::WheelLateral::coulomb, 0},
        {"analytic", true, physics::ContactSolverKind::direct, physics::WheelLateral::creep, 0},
        {"analytic-bullet", true, physics::ContactSolverKind::bullet, physics::WheelLateral::coulomb, 0},
    };
    if (!only.empty() && only != "loop" &&
        std::none_of(paths.begin(), paths.end(), [&](const Path& p) { return p.name == only; })) {
      std::string names = "loop";
      for (const Path& p : paths) names += ", " + p.name;
      throw InputError("<command line>", "--only", "must name a path: " + names + "; got '" + only + "'");
    }

    const config::Scenario sc = path.empty() ? config::default_scenario() : config::load_scenario_file(path);
    const sim::Assets assets = sim::build_assets(sc);
    const auto analytic_wall = std::make_shared<const physics::Wall>(sim::analytic_wall_spec(assets));
    const double settle_s = 1.0;
    const std::int64_t ticks = std::llround(seconds / assets.dt_s);
    std::printf("bench_contact: scenario '%s', %lld ticks (%.1f s: %.1f s settle, then the ramp to %.2f m/s), %d repeats, "
                "median us per tick (actuate + step)\n",
                sc.name.c_str(), static_cast<long long>(ticks), seconds, settle_s, sc.goal.speed_mps, repeats);
    std::printf("  %-16s %9s %9s %10s %10s %11s %8s %9s %10s\n", "path", "us/tick", "vs today", "distance", "lower use",
                "lower N (N)", "it/step", "missed", "max res");
    double today_us = std::nan("");
    for (const Path& p : paths) {
      if (!only.empty() && only != p.name) continue;
      std::vector<double> us;
      Figures f;
      for (int r = 0; r < repeats; ++r) {
        f = run_path(assets, p, p.analytic ? analytic_wall : assets.wall, ticks, settle_s);
        us.push_back(f.us_per_tick);
      }
      const double m = median(us);
      if (p.name == "today") today_us = m;
      const bool direct = p.solver == physics::ContactSolverKind::direct;
      std::printf("  %-16s %9.2f %9s %8.3f m %10.3f %11.3f %8s %9s %10s%s\n", p.name.c_str(), m,
                  std::isnan(today_us) ? "-" : (std::to_string(m / today_us).substr(0, 5) + "x").c_str(), f.distance_m,
                  f.friction_use, f.lower_normal_N,
                  direct ? std::to_string(double(f.solve.total_iterations) / f.solve.steps).substr(0, 5).c_str() : "-",
                  direct ? std::to_string(f.solve.steps_not_converged).c_str() : "-",
                  direct ? sci(f.solve.max_residual_Ns).c_str() : "-",
                  f.finite ? "" : "  (state not finite)");
    }
    if (only.empty() || only == "loop") {
      // Today's full loop over the same ticks (the scenario's run, ended by the timeout unless it
      // reaches its goal first).
      config::Scenario full = sc;
      full.start.settle_s = settle_s;
      full.goal.timeout_s = seconds;
      const sim::Assets a = sim::build_assets(full);
      std::vector<double> us;
      std::int64_t loop_ticks = 0;
      for (int r = 0; r < repeats; ++r) {
        const sim::RunResult res = sim::run(a);
        us.push_back(res.wall_time_s / static_cast<double>(res.ticks) * 1e6);
        loop_ticks = res.ticks;
      }
      std::printf("  %-16s %9.2f   (sim::run on today's path: sensing, noise, monitor, recording; %lld ticks)\n", "loop",
                  median(us), static_cast<long long>(loop_ticks));
    }
    std::printf("  'lower use' is |friction| / (mu N) of the lower wheels, 'lower N' their normal force, both while "
                "driving (after the ramp's first second); 'it/step' the direct solve's Newton iterations per step, 'missed' its steps above the tolerance, 'max res' its largest residual (N s)\n");
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_contact: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_contact: internal error: %s\n", e.what());
    return 1;
  }
}
