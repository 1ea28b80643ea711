// bench_network_tick: does a tick cost more in a longer network? Runs the default drive (3 m at
// 0.2 m/s after a 1 s settle) in a 10 m and a 100 m straight pipe, both meshed in 1 m chunks,
// alternating the two `repeats` times, and prints the median microseconds per tick of each, their
// ratio, the wall's triangle and chunk counts, and the assets' build time. The target is a
// ratio within 10 % of 1; the bench prints the figure and asserts nothing about time.
//
// --path today|new: the contact path, stated in full (benches/contact_paths.hpp; default new).
//
// usage: bench_network_tick [--repeats N] [--only 10|100] [--path today|new]
// --only runs one of the two (for valgrind --tool=callgrind --toggle-collect='inpipe::sim::run*').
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

#include "contact_paths.hpp"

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
    std::printf("%s\n", "usage: bench_network_tick [--repeats N] [--only 10|100] [--path today|new]");
    return 0;
  }
  int repeats = 7;
  int only = -1;  // index into lengths_m, or -1 for both
  bool new_path = true;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--repeats" && i + 1 < argc) {
        repeats = std::atoi(argv[++i]);
        if (repeats < 1) throw inpipe::InputError("<command line>", "--repeats", "must be a positive integer");
      } else if (a == "--only" && i + 1 < argc) {
        const std::string v = argv[++i];
        if (v != "10" && v != "100") throw inpipe::InputError("<command line>", "--only", "must be 10 or 100");
        only = v == "10" ? 0 : 1;
      } else if (a == "--path" && i + 1 < argc) {
        const std::string p = argv[++i];
        if (p != "today" && p != "new") throw inpipe::InputError("<command line>", "--path", "must be today or new, got " + p);
        new_path = p == "new";
      } else {
        throw inpipe::InputError("<command line>", a, "usage: bench_network_tick [--repeats N] [--only 10|100] [--path today|new]");
      }
    }
  } catch (const inpipe::InputError& e) {
    std::fprintf(stderr, "bench_network_tick: error: %s\n", e.what());
    return 2;
  }
  const double lengths_m[2] = {10.0, 100.0};
  std::vector<inpipe::sim::Assets> assets;
  for (const double L : lengths_m) {
    inpipe::config::Scenario sc = inpipe::config::default_scenario();
    sc.pipe.length_m = L;
    sc.pipe.chunk_length_m = 1.0;
    if (new_path)
      inpipe::bench::state_new_path(sc);
    else
      inpipe::bench::state_today_path(sc);
    const auto t0 = std::chrono::steady_clock::now();
    assets.push_back(inpipe::sim::build_assets(sc));
    const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("straight %5.0f m: %zu wall triangles, assets built in %.1f ms\n", L, assets.back().wall->triangle_count(),
                build_ms);
  }
  std::printf("contact path: %s (%s)\n", new_path ? "new" : "today", new_path ? inpipe::bench::kNewPath : inpipe::bench::kTodayPath);
  std::vector<double> us[2];
  for (int r = 0; r < repeats; ++r) {
    for (int k = 0; k < 2; ++k) {
      if (only >= 0 && k != only) continue;
      const inpipe::sim::RunResult res = inpipe::sim::run(assets[k]);
      us[k].push_back(res.wall_time_s / static_cast<double>(res.ticks) * 1e6);
    }
  }
  for (int k = 0; k < 2; ++k)
    if (only < 0 || k == only)
      std::printf("straight %5.0f m: %.2f us/tick (median of %d)\n", lengths_m[k], median(us[k]), repeats);
  if (only < 0) std::printf("ratio 100 m / 10 m: %.3f (target within 10%% of 1)\n", median(us[1]) / median(us[0]));
  return 0;
}
