// monte_carlo: outcome rates of a robot whose parameters and surroundings are uncertain.
//
// Runs the trials of a Monte Carlo study (config/mc_study.hpp; benches/studies/monte_carlo*.yaml):
// trial i draws each uncertain parameter from its distribution with seeds derived from the study
// seed and i, applies the values to a copy of the base scenario, builds its assets and runs the full
// loop. The study module (study/monte_carlo.hpp) runs them and writes into DIR shard.meta, rows.csv
// (the resume journal: a rerun with the same --out skips the trials it holds), trials/NNNNNN.yaml,
// trials.csv, report.md and run-info.json; every file but run-info.json (how it ran) is the same
// byte for byte on any number of threads, any sharding, and across interruptions. A trial that throws anything but an InputError is recorded
// as outcome `error`; an InputError (the drawn values make an invalid scenario) exits 2.
//
// A study's `design` (config/mc_study.hpp, docs/studies.md) runs a Sobol or Morris design instead
// of independent draws (report.md's Sensitivity section), or a subset simulation of a rare failure
// (subset.csv and report.md; not shardable).
//
// Sharding: shard i/N runs the trial indices k with k mod N == i (round robin, so every shard gets
// a similar mix of the study). `monte_carlo merge DIR... --out DIR` checks that the shards hold the
// same study (hash and trial count) and together every index exactly once, and writes the merged
// DIR as one unsharded run would (the same trials.csv byte for byte).
//
// usage: monte_carlo STUDY.yaml [--trials N] [--threads T] [--shard i/N] --out DIR
//        monte_carlo merge DIR... --out DIR
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "inpipe/config/mc_study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/study/command_line.hpp"
#include "inpipe/study/monte_carlo.hpp"
#include "inpipe/study/scenario_set.hpp"

namespace {

using namespace inpipe;

const char* const kUsage =
    "usage: monte_carlo STUDY.yaml [--trials N] [--threads T] [--shard i/N] --out DIR | "
    "monte_carlo merge DIR... --out DIR";

struct Options {
  bool merge = false;
  std::string study_file;
  std::vector<std::string> inputs;  // merge
  int trials = 0;                   // 0: the study's
  int threads = 1;
  study::Shard shard;
  std::string out;
};

[[noreturn]] void bad_arg(const std::string& key, const std::string& what) {
  throw InputError("<command line>", key, what);
}

Options parse_args(int argc, char** argv) {
  Options o;
  int i = 1;
  if (argc > 1 && std::string(argv[1]) == "merge") {
    o.merge = true;
    i = 2;
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty()) bad_arg(a, std::string("needs a value: ") + what);
      return argv[++i];
    };
    if (a == "--out") {
      o.out = value("a directory");
    } else if (!o.merge && a == "--trials") {
      o.trials = static_cast<int>(study::parse_integer(a, value("an integer in [1, 1000000]"), 1, 1000000));
    } else if (!o.merge && a == "--threads") {
      o.threads = study::parse_threads(a, value("an integer in [1, 256]"));
    } else if (!o.merge && a == "--shard") {
      o.shard = study::parse_shard(a, value("i/N, 0 <= i < N"));
    } else if (!a.empty() && a[0] != '-') {
      if (o.merge) o.inputs.push_back(a);
      else if (o.study_file.empty()) o.study_file = a;
      else bad_arg(a, std::string("a second study file; ") + kUsage);
    } else {
      bad_arg(a, std::string("unknown argument; ") + kUsage);
    }
  }
  if (o.out.empty()) bad_arg("--out", std::string("is required; ") + kUsage);
  if (o.merge && o.inputs.empty()) bad_arg("merge", "needs at least one shard directory");
  if (!o.merge && o.study_file.empty()) bad_arg("STUDY.yaml", std::string("is required; ") + kUsage);
  return o;
}

int run(const Options& opt) {
  const config::McStudy st = config::load_mc_study_file(opt.study_file);
  study::RunOptions ro;
  ro.out = opt.out;
  ro.threads = opt.threads;
  ro.shard = opt.shard;
  ro.progress = ::isatty(STDERR_FILENO) == 1;
  const study::RunSummary s = study::run_monte_carlo(st, static_cast<std::size_t>(opt.trials), ro);
  std::printf("monte_carlo: %zu trials in %.1f s: %.2f trials/min on %d thread%s", s.ran, s.wall_s,
              s.wall_s > 0 ? s.ran / s.wall_s * 60.0 : 0.0, s.threads, s.threads == 1 ? "" : "s");
  if (s.resumed) std::printf(" (%zu more resumed from %s)", s.resumed, (ro.out / "rows.csv").c_str());
  if (!s.discarded.empty()) std::printf(" (%zu of its lines discarded and run again)", s.discarded.size());
  const std::size_t total = static_cast<std::size_t>(opt.trials > 0 ? opt.trials : st.trials);
  if (st.design.method == config::McMethod::subset)
    std::printf("\nmonte_carlo: subset simulation; wrote %s/{subset.csv,report.md}\n", opt.out.c_str());
  else
    std::printf("\nmonte_carlo: shard %s of %zu trials; wrote %s/{trials.csv,report.md}\n", opt.shard.text().c_str(),
                total, opt.out.c_str());
  return 0;
}

int merge(const Options& opt) {
  const std::vector<study::fs::path> dirs(opt.inputs.begin(), opt.inputs.end());
  const study::Rows rows = study::merge_monte_carlo(dirs, opt.out);
  std::printf("monte_carlo: merged %zu trials from %zu shards into %s/{trials.csv,report.md}\n", rows.size(), dirs.size(),
              opt.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", kUsage);
    return 0;
  }
  // A scenario-set study (`kind: scenario_set`, study/scenario_set.hpp) runs on the same runner.
  if (study::is_scenario_set_command(argc, argv)) return study::scenario_set_command(argc, argv);
  try {
    const Options opt = parse_args(argc, argv);
    return opt.merge ? merge(opt) : run(opt);
  } catch (const InputError& e) {
    std::fprintf(stderr, "monte_carlo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monte_carlo: internal error: %s\n", e.what());
    return 1;
  }
}
