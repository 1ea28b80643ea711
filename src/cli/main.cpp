// inpipe: the testbed's one executable.
//   inpipe run [SCENARIO.yaml] [--seed N] [--out DIR] [--quiet]
// Exit codes: 0 the simulation ran (whatever its outcome), 2 bad input, 1 internal error.
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "config/write.hpp"
#include "core/error.hpp"
#include "report/run_files.hpp"
#include "sim/assets.hpp"
#include "sim/run.hpp"

namespace {

const char* kUsage =
    "usage: inpipe run [SCENARIO.yaml] [--seed N] [--out DIR] [--quiet]\n"
    "  Without SCENARIO, runs the embedded default (14 in straight horizontal pipe, 3 m at\n"
    "  0.2 m/s against the flow). Writes summary.json, trajectory.csv and resolved.yaml to DIR\n"
    "  (default: out/<scenario name>).\n";

std::uint64_t parse_seed(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 20)
    throw inpipe::InputError("<command line>", "--seed", "expected an integer in [0, 2^64 - 1], got '" + text + "'");
  try {
    return std::stoull(text);
  } catch (const std::exception&) {
    throw inpipe::InputError("<command line>", "--seed", "expected an integer in [0, 2^64 - 1], got '" + text + "'");
  }
}

int cmd_run(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir;
  bool have_seed = false, quiet = false;
  std::uint64_t seed = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const char* flag) {
      if (i + 1 >= args.size()) throw inpipe::InputError("<command line>", flag, "needs a value");
      return args[++i];
    };
    if (a == "--seed") {
      seed = parse_seed(value("--seed"));
      have_seed = true;
    } else if (a == "--out") {
      out_dir = value("--out");
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw inpipe::InputError("<command line>", a, std::string("unknown option\n") + kUsage);
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else {
      throw inpipe::InputError("<command line>", a, std::string("only one scenario file\n") + kUsage);
    }
  }
  inpipe::config::Scenario sc = scenario_path.empty() ? inpipe::config::default_scenario()
                                                      : inpipe::config::load_scenario_file(scenario_path);
  if (have_seed) sc.sim.seed = seed;
  if (out_dir.empty()) out_dir = "out/" + sc.name;
  const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
  const inpipe::sim::RunResult result = inpipe::sim::run(assets);
  inpipe::report::write_run_dir(out_dir, assets, result, inpipe::config::write_resolved_yaml(assets.scenario));
  if (!quiet) std::cout << inpipe::report::human_summary(assets, result) << "  output    " << out_dir << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "run") return cmd_run(args);
    throw inpipe::InputError("<command line>", cmd, std::string("unknown command\n") + kUsage);
  } catch (const inpipe::InputError& e) {
    std::cerr << "inpipe: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inpipe: internal error: " << e.what() << "\n";
    return 1;
  }
}
