// design_study: searches a robot family for robots that negotiate (docs/design-study.md).
//
// A design study (config/design_study.hpp; benches/studies/design_*.yaml) names a base robot file,
// parameters by robot key with bounds, static constraints and an objective from negotiation trials
// run with common random numbers. Stage 1 evaluates a deterministic batch of designs on the study
// runner (threads; --shard i/N spreads it, `merge` joins the shards and finishes the study);
// stage 2 runs NLopt's derivative-free local search from the best of them. Writes into DIR:
// designs.csv (every design: parameters, constraints, objectives), report.md (best designs, Pareto
// front), plots/pareto.{png,svg}, robots/<study>_<k>.yaml (or --robots DIR) for each reported design,
// and the trials' stores (initial/, local/NNNN/: resolved scenarios, rows.csv journals).
// designs.csv and report.md are the same bytes on any number of threads and as merged shards.
//
// usage: design_study STUDY.yaml [--quick] [--threads N] [--shard K/N] [--out DIR] [--resume] [--robots DIR] [--statics-only]
//        design_study merge STUDY.yaml DIR... --out DIR [--quick] [--threads N] [--robots DIR]
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "inpipe/config/design_study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/design/design_study.hpp"
#include "inpipe/study/command_line.hpp"

namespace {

using namespace inpipe;

const char* const kUsage =
    "usage: design_study STUDY.yaml [--quick] [--threads N] [--shard K/N] [--out DIR] [--resume] [--robots DIR] [--statics-only] | "
    "design_study merge STUDY.yaml DIR... --out DIR [--quick] [--threads N] [--robots DIR]";

struct Options {
  bool merge = false, resume = false;
  std::string study_file;
  std::vector<std::string> inputs;
  design::DesignStudyOptions run;
};

[[noreturn]] void bad_arg(const std::string& key, const std::string& what) { throw InputError("<command line>", key, what); }

Options parse_args(int argc, char** argv) {
  Options o;
  int i = 1;
  if (argc > 1 && std::string(argv[1]) == "merge") o.merge = true, i = 2;
  std::string out, command = "build/benches/design_study";
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty()) bad_arg(a, std::string("needs a value: ") + what);
      return argv[++i];
    };
    if (a == "--out") out = value("a directory");
    else if (a == "--robots") o.run.robots_dir = value("a directory");
    else if (a == "--quick") o.run.quick = true;
    else if (!o.merge && a == "--statics-only") o.run.statics_only = true;
    else if (!o.merge && a == "--resume") o.resume = true;
    else if (a == "--threads") o.run.threads = study::parse_threads(a, value("an integer in [1, 256]"));
    else if (!o.merge && a == "--shard") o.run.shard = study::parse_shard(a, value("K/N, 0 <= K < N"));
    else if (!a.empty() && a[0] != '-') {
      if (o.study_file.empty()) o.study_file = a;
      else if (o.merge) o.inputs.push_back(a);
      else bad_arg(a, std::string("a second study file; ") + kUsage);
    } else {
      bad_arg(a, std::string("unknown argument; ") + kUsage);
    }
  }
  if (o.study_file.empty()) bad_arg("STUDY.yaml", std::string("is required; ") + kUsage);
  if (o.merge && o.inputs.empty()) bad_arg("merge", "needs at least one shard directory");
  if (out.empty()) {
    if (o.merge) bad_arg("--out", "is required for merge");
    out = "design-" + std::filesystem::path(o.study_file).stem().string();
  }
  o.run.out = out;
  // The replay line of the report and the robot files: the study as given, without --out, --threads or --shard.
  command += " " + o.study_file + (o.run.quick ? " --quick" : "") +
             (o.run.statics_only ? " --statics-only" : "") + " --out DIR";
  o.run.command = command;
  o.run.progress = ::isatty(STDERR_FILENO) == 1;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", kUsage);
    return 0;
  }
  try {
    const Options opt = parse_args(argc, argv);
    const config::DesignStudy st = config::load_design_study_file(opt.study_file);
    if (opt.merge) {
      const std::vector<std::filesystem::path> dirs(opt.inputs.begin(), opt.inputs.end());
      design::merge_design_study(st, dirs, opt.run);
      return 0;
    }
    std::error_code ec;
    if (!opt.resume && std::filesystem::exists(opt.run.out / "initial", ec))
      bad_arg("--out", opt.run.out.string() + " holds a design study already; give --resume to continue it, or another --out");
    design::run_design_study(st, opt.run);
    if (opt.run.shard.count > 1)
      std::printf("design_study: stage 1, shard %s, in %s; join the shards with design_study merge\n",
                  opt.run.shard.text().c_str(), opt.run.out.c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "design_study: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "design_study: internal error: %s\n", e.what());
    return 1;
  }
}
