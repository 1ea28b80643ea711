// bench_trials: trials per minute on 1 and 2 threads, for the targets (a 1000-trial study
// of 10-second trials in under 10 minutes on this 2-core machine, issue 16's 1.5 minutes on 2
// threads with the converged contact). A trial is the default scenario shortened to about 10 s of
// simulated time (1 s settle + 1.8 m at 0.2 m/s), each with its own seed; the assets are built once
// and shared read-only by the workers (DESIGN habit 7). Prints the figures, the projected time of
// 1000 trials and the trials' CPU time over all threads (on a shared machine the figure to read);
// asserts nothing about time.
//   --path today: pipe.wall_model mesh, sim.contact_solver bullet, sim.solver_iterations 30,
//                 pipe.wheel_lateral coulomb (the contact before issue 16)
//   --path new:   pipe.wall_model analytic, sim.contact_solver direct, pipe.wheel_lateral creep (default)
//   (both stated in full, benches/contact_paths.hpp, whatever the default scenario chooses)
//   --threads T:  only T threads (default: 1, then 2)
//
// usage: bench_trials [--trials N] [--threads T] [--path today|new]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/parallel.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/study/command_line.hpp"

#include "contact_paths.hpp"

namespace {

// The process's CPU time (every thread), seconds.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct TrialFigures {
  double wall_s = 0.0, cpu_s = 0.0, sim_s = 0.0;  // the trials' wall clock and CPU time; simulated time
};

// Runs trials 0..n-1 on `threads` workers (the assets built before the timing).
TrialFigures run_trials(const inpipe::config::Scenario& base, int n, int threads) {
  std::vector<inpipe::sim::Assets> assets;
  assets.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    inpipe::config::Scenario sc = base;
    sc.sim.seed = inpipe::derive_seed(2026, static_cast<std::uint64_t>(i));
    assets.push_back(inpipe::sim::build_assets(sc));
  }
  std::vector<double> sim_s(static_cast<std::size_t>(n), 0.0);
  TrialFigures f;
  const double c0 = process_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  inpipe::parallel_for(static_cast<std::size_t>(n), threads,
                       [&](std::size_t i) { sim_s[i] = inpipe::sim::run(assets[i]).sim_time_s; });
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.cpu_s = process_cpu_s() - c0;
  for (const double s : sim_s) f.sim_s += s;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", "usage: bench_trials [--trials N] [--threads T] [--path today|new]");
    return 0;
  }
  int trials = 12;
  std::vector<int> thread_counts{1, 2};
  bool new_path = true;
  const char* usage = "usage: bench_trials [--trials N] [--threads T] [--path today|new]";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--trials" && i + 1 < argc) {
        trials = static_cast<int>(inpipe::study::parse_integer(a, argv[++i], 2, 10000));
      } else if (a == "--threads" && i + 1 < argc) {
        thread_counts = {static_cast<int>(inpipe::study::parse_integer(a, argv[++i], 1, 64))};
      } else if (a == "--path" && i + 1 < argc) {
        const std::string p = argv[++i];
        if (p != "today" && p != "new") throw inpipe::InputError("<command line>", a, "must be today or new, got " + p);
        new_path = p == "new";
      } else {
        throw inpipe::InputError("<command line>", a, usage);
      }
    }
  } catch (const inpipe::InputError& e) {
    std::fprintf(stderr, "bench_trials: error: %s\n", e.what());
    return 2;
  }
  inpipe::config::Scenario base = inpipe::config::default_scenario();
  base.goal.distance_m = 1.8;  // with the 1 s settle and the ramp: about 10 s of simulated time
  if (new_path)
    inpipe::bench::state_new_path(base);
  else
    inpipe::bench::state_today_path(base);
  std::printf("bench_trials: %s contact path (%s)\n", new_path ? "the new" : "today's",
              new_path ? inpipe::bench::kNewPath : inpipe::bench::kTodayPath);
  for (const int threads : thread_counts) {
    const TrialFigures f = run_trials(base, trials, threads);
    const double per_min = trials / f.wall_s * 60.0;
    std::printf("%d thread%s: %d trials (%.1f s simulated each) in %.1f s: %.1f trials/min; 1000 such trials: %.1f min; "
                "CPU time %.1f s over the threads (%.1f s per thread)\n",
                threads, threads == 1 ? " " : "s", trials, f.sim_s / trials, f.wall_s, per_min, 1000.0 / per_min, f.cpu_s,
                f.cpu_s / threads);
  }
  return 0;
}
