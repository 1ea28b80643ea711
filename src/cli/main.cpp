// inpipe: the testbed's one executable.
//   inpipe run [SCENARIO.yaml] [--seed N] [--out DIR] [--quiet]
// Exit codes: 0 the simulation ran (whatever its outcome), 2 bad input, 1 internal error.
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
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

// The output directory, created and checked for writing before anything is built or run, so that a
// bad --out fails at once instead of after the whole simulation. The files themselves are written
// after the run (report::write_run_dir). A run that fails after this point (bad input found while
// building or placing the robot, or an internal error) leaves no trace: the directories created
// here are removed again unless keep() was called. Directories that existed before are never
// touched, and only empty ones are removed.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    // The missing directories, deepest first: the ones create_directories will make.
    for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
      created_.push_back(p);
      if (p.parent_path() == p) break;
    }
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw inpipe::InputError(dir, "--out", "cannot create the output directory: it exists and is not a directory");
    fs::create_directories(dir, ec);
    if (ec) fail(dir, "cannot create the output directory: " + ec.message());
    // Writable: a probe file created exclusively (so it can be no file of the user's) and removed.
    std::string probe = (fs::path(dir) / ".inpipe-write-check-XXXXXX").string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0) fail(dir, std::string("the output directory is not writable: ") + std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
  }
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir() {
    if (!keep_) remove_created();
  }
  void keep() { keep_ = true; }

 private:
  void remove_created() {
    std::error_code ec;
    for (const auto& p : created_) std::filesystem::remove(p, ec);  // fails harmlessly if not empty
  }
  [[noreturn]] void fail(const std::string& dir, const std::string& what) {
    remove_created();
    throw inpipe::InputError(dir, "--out", what);
  }

  std::vector<std::filesystem::path> created_;
  bool keep_ = false;
};

int cmd_run(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir;
  bool have_seed = false, quiet = false;
  std::uint64_t seed = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const char* flag) {
      if (i + 1 >= args.size()) throw inpipe::InputError("<command line>", flag, "needs a value");
      // `--out --quiet` is a forgotten value, not a directory named --quiet (write ./--quiet for that).
      if (args[i + 1].rfind("--", 0) == 0)
        throw inpipe::InputError("<command line>", flag, "needs a value, got the option '" + args[i + 1] + "'");
      return args[++i];
    };
    if (a == "--seed") {
      seed = parse_seed(value("--seed"));
      have_seed = true;
    } else if (a == "--out") {
      out_dir = value("--out");
      if (out_dir.empty()) throw inpipe::InputError("<command line>", "--out", "needs a directory, got an empty string");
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
  OutputDir out(out_dir);
  const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
  const inpipe::sim::RunResult result = inpipe::sim::run(assets);
  inpipe::report::write_run_dir(out_dir, assets, result, inpipe::config::write_resolved_yaml(assets.scenario));
  out.keep();
  if (!quiet) std::cout << inpipe::report::human_summary(assets, result) << "  output    " << out_dir << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {  // a mistake: usage on stderr, like every other bad command line
      std::cerr << kUsage;
      return 2;
    }
    if (args[0] == "--help" || args[0] == "-h") {  // asked for: stdout
      std::cout << kUsage;
      return 0;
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
