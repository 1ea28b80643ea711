// obstacle_sweep: negotiation rate against obstacle height, per obstacle kind and rescue mode.
//
// Runs the trials of a study (config/study.hpp; the compiled-in benches/studies/default.yaml, or
// STUDY.yaml): for each obstacle kind, each height, each rescue mode, `seeds` trials; replicate k
// of the p-th (obstacle, height) point has seed derive_seed(study seed, p * seeds + k) in every mode
// (paired draws). The study module (study/sweep.hpp) runs them and writes into DIR sweep.csv,
// trials.csv, trials/NNNN.yaml, report.md and plots/; every file is the same byte for byte on any
// number of threads and shards (but run-info.json, which says how it ran). It prints the rates
// per obstacle, height and mode with their intervals, the critical heights and where the files
// went. Every failure is run again at half the time step and at a converged solver setting (the
// artefact check, study key artefact_check; study/artefact.hpp), which costs three runs per failure.
// Progress (done/total, trials/s, time left) goes to stderr when it is a terminal.
//
// Sharding: shard i/N runs the trials k with k mod N == i and keeps its row store (shard.meta,
// rows.csv; a rerun resumes); `obstacle_sweep merge DIR... --out DIR` checks the shards hold the
// same study and every trial once, and writes DIR as one unsharded run would.
//
// usage: obstacle_sweep [STUDY.yaml] [--quick] [--threads T] [--shard i/N] [--out DIR]
//        obstacle_sweep merge DIR... --out DIR
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "inpipe/config/study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/study/command_line.hpp"
#include "inpipe/study/sweep.hpp"

namespace {

using namespace inpipe;

const char* const kUsage =
    "usage: obstacle_sweep [STUDY.yaml] [--quick] [--threads T] [--shard i/N] [--out DIR] | "
    "obstacle_sweep merge DIR... --out DIR";

struct Options {
  bool merge = false;
  std::string study_file;            // "" = the embedded default study
  std::vector<std::string> inputs;   // merge: the shard directories
  bool quick = false;
  int threads = 1;
  study::Shard shard;
  std::string out;                   // "" = out/<study name>[_quick]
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
    } else if (!o.merge && a == "--quick") {
      o.quick = true;
    } else if (!o.merge && a == "--threads") {
      o.threads = study::parse_threads(a, value("an integer in [1, 256]"));
    } else if (!o.merge && a == "--shard") {
      o.shard = study::parse_shard(a, value("i/N, 0 <= i < N"));
    } else if (o.merge && !a.empty() && a[0] != '-') {
      o.inputs.push_back(a);
    } else if (o.study_file.empty() && !a.empty() && a[0] != '-') {
      o.study_file = a;
    } else {
      bad_arg(a, std::string("unknown argument; ") + kUsage);
    }
  }
  if (o.merge && o.inputs.empty()) bad_arg("merge", "needs at least one shard directory");
  if (o.merge && o.out.empty()) bad_arg("--out", std::string("is required; ") + kUsage);
  return o;
}

// Where the files went.
void print_files(const std::string& out, const std::string& no_plot) {
  std::printf("Files in %s/:\n"
              "  sweep.csv       this table as CSV, with the count of each failure outcome\n"
              "  report.md       the same with plots of rate against height, the largest height negotiated in every\n"
              "                  trial, the modes paired on seeds, the outcomes, the artefact check (held / artefact)\n"
              "  trials.csv      one row per trial: seed, outcome, a failure's reruns at half the step and a\n"
              "                  converged solver and their verdict, and the command that replays it\n"
              "  trials/         each trial's resolved scenario\n"
              "  run-info.json   how this run went (threads, time)\n",
              out.c_str());
  if (!no_plot.empty()) std::printf("obstacle_sweep: %s\n", no_plot.c_str());
}

int run(const Options& opt) {
  const config::Study st = opt.study_file.empty() ? config::default_study() : config::load_study_file(opt.study_file);
  study::RunOptions ro;
  ro.out = opt.out.empty() ? study::fs::path("out") / (st.name + (opt.quick ? "_quick" : "")) : study::fs::path(opt.out);
  ro.threads = opt.threads;
  ro.shard = opt.shard;
  ro.progress = ::isatty(STDERR_FILENO) == 1;
  const study::SweepResult r = study::run_sweep(st, opt.quick, ro);
  const study::RunSummary& s = r.run;
  std::printf("obstacle_sweep: %s%s: %zu trials in %.1f s on %d thread%s (%.2f trials/s)", st.name.c_str(),
              opt.quick ? " (quick)" : "", s.ran, s.wall_s, s.threads, s.threads == 1 ? "" : "s",
              s.wall_s > 0 ? s.ran / s.wall_s : 0.0);
  if (s.resumed) std::printf(", %zu more resumed from %s/rows.csv", s.resumed, ro.out.c_str());
  if (!s.discarded.empty()) std::printf(" (%zu of its lines discarded and run again)", s.discarded.size());
  if (!r.complete) {
    std::printf("\nobstacle_sweep: shard %s: wrote %s/trials.csv (merge the shards for sweep.csv and report.md)\n",
                opt.shard.text().c_str(), ro.out.c_str());
    return 0;
  }
  std::printf("\n\n%s\n", r.table.c_str());
  print_files(ro.out.string(), r.no_plot);
  return 0;
}

int merge(const Options& opt) {
  const std::vector<study::fs::path> dirs(opt.inputs.begin(), opt.inputs.end());
  const study::SweepResult r = study::merge_sweep(dirs, opt.out);
  std::printf("obstacle_sweep: merged %zu shard directories\n\n%s\n", dirs.size(), r.table.c_str());
  print_files(opt.out, r.no_plot);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", kUsage);
    return 0;
  }
  try {
    const Options opt = parse_args(argc, argv);
    return opt.merge ? merge(opt) : run(opt);
  } catch (const InputError& e) {
    std::fprintf(stderr, "obstacle_sweep: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obstacle_sweep: internal error: %s\n", e.what());
    return 1;
  }
}
