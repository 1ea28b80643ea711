// inpipe: the testbed's one executable.
//   inpipe run [SCENARIO.yaml] [--seed N] [--rescue off|reactive|predictive] [--out DIR] [--quiet] [--view]
//   inpipe view RUN_DIR [--out FILE.html] [--png FILE.png [--at SECONDS]] [--status]
//   inpipe statics [--stiffness K_N_per_mm] [--json] [--plot DIR]
//   inpipe torques [--json] [--plot DIR] [--quick]
//   inpipe sediment build|check RECIPE.yaml...
//   inpipe schema [--markdown]
//   inpipe export mjcf|urdf ROBOT.yaml [SCENARIO.yaml] [--pipe-in D] --out DIR
//   inpipe --version
// Exit codes: 0 done (for run: the simulation ran, whatever its outcome), 2 bad input, 1 internal error.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "inpipe/analysis/fig6.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/analysis/statics.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/config/reference.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/export/export.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/obstacles/voxels.hpp"
#include "inpipe/sim/run.hpp"
#ifdef INPIPE_WITH_VIEW
#include "inpipe/view/view.hpp"
#endif

namespace {

const char* kUsage =
    "usage: inpipe run [SCENARIO.yaml] [--seed N] [--rescue off|reactive|predictive] [--out DIR] [--quiet] [--view]\n"
    "  Without SCENARIO, runs the embedded default (14 in straight horizontal pipe, 3 m at\n"
    "  0.2 m/s against the flow). Writes summary.json, trajectory.csv and resolved.yaml to DIR\n"
    "  (default: out/<scenario name>); --view also writes DIR/view.html (see inpipe view).\n"
    "  --seed and --rescue override the scenario's sim.seed and rescue.mode (the resolved file\n"
    "  records the values used).\n"
    "usage: inpipe view RUN_DIR [--out FILE.html] [--png FILE.png [--at SECONDS]] [--status]\n"
    "  Writes one self-contained HTML page replaying the run in RUN_DIR (3-D pipe and robot,\n"
    "  play/pause, speed, timeline, linked plots) to FILE.html (default RUN_DIR/view.html).\n"
    "  --png: a 1280x800 screenshot of the page at SECONDS (default 0), --status: the page's\n"
    "  self-check after rendering; both run headless Chromium (Debian package chromium).\n"
    "usage: inpipe statics [--stiffness K_N_per_mm] [--json] [--plot DIR]\n"
    "  The paper's arm statics (Sec. III, eq. 1-5, Fig. 4) for the embedded robot file, with the\n"
    "  spring stiffness overridable, next to the paper's figures. --json: the report as JSON;\n"
    "  --plot: F_N against theta and Fig. 4 as PNGs in DIR (needs gnuplot).\n"
    "usage: inpipe torques [--json] [--plot DIR] [--quick]\n"
    "  Simulates the paper's Fig. 6 (Sec. IV-C) in the default pipe against the fitted flow: wheel\n"
    "  torques stopped and driving on 0-90 deg slopes, next to the rigid-body model and the paper,\n"
    "  and whether friction can carry the traction. --quick: a 2 x 2 grid instead of 4 x 4.\n"
    "usage: inpipe sediment build RECIPE.yaml... | inpipe sediment check RECIPE.yaml...\n"
    "  build: generates each sediment recipe's octree and writes it to the .bt file the recipe\n"
    "  names (obstacles/*.yaml); check: loads each stored octree and checks it against its recipe.\n"
    "usage: inpipe schema [--markdown]\n"
    "  Prints the scenario file reference as Markdown: every section and key with its units, range,\n"
    "  default and meaning, made from the loader's own tables (docs/scenario-reference.md is it).\n"
    "usage: inpipe export mjcf|urdf ROBOT.yaml [SCENARIO.yaml] [--pipe-in D] --out DIR\n"
    "  Writes the robot as MJCF (MuJoCo) or URDF into DIR (<robot name>.xml or .urdf), its arms at\n"
    "  the V stance in the scenario's pipe (without SCENARIO: a straight pipe of D inches, by default\n"
    "  14 or the smallest the robot spans); with SCENARIO also the pipe network, obstacles and\n"
    "  sediment as meshes/*.stl, the robot at the run's start. What each format loses: docs/export.md.\n"
    "usage: inpipe --version\n";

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
// `flag` is the option that named the directory, for the messages.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir, const char* flag = "--out") : flag_(flag) {
    namespace fs = std::filesystem;
    std::error_code ec;
    // The missing directories, deepest first: the ones create_directories will make.
    for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
      created_.push_back(p);
      if (p.parent_path() == p) break;
    }
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw inpipe::InputError(dir, flag_, "cannot create the output directory: it exists and is not a directory");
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
    throw inpipe::InputError(dir, flag_, what);
  }

  const char* flag_;
  std::vector<std::filesystem::path> created_;
  bool keep_ = false;
};

// The value of the option at args[i] (advancing i); a missing value or another option is an error.
const std::string& option_value(const std::vector<std::string>& args, std::size_t& i) {
  const std::string& flag = args[i];
  if (i + 1 >= args.size()) throw inpipe::InputError("<command line>", flag, "needs a value");
  if (args[i + 1].rfind("--", 0) == 0)
    throw inpipe::InputError("<command line>", flag, "needs a value, got the option '" + args[i + 1] + "'");
  return args[++i];
}

// An option's value that names a file or directory: it must not be empty.
const std::string& path_value(const std::vector<std::string>& args, std::size_t& i, const char* what) {
  const std::string& flag = args[i];
  const std::string& v = option_value(args, i);
  if (v.empty()) throw inpipe::InputError("<command line>", flag, std::string("needs ") + what + ", got an empty string");
  return v;
}

inpipe::config::RescueMode parse_rescue_mode(const std::string& text) {
  using inpipe::config::RescueMode;
  for (const RescueMode m : {RescueMode::off, RescueMode::reactive, RescueMode::predictive})
    if (text == inpipe::config::to_string(m)) return m;
  throw inpipe::InputError("<command line>", "--rescue", "\"" + text + "\" is not allowed; allowed: off, reactive, predictive");
}

// The viewer is optional at build time (INPIPE_WITH_VIEW): without it, asking for it is bad input.
void require_viewer(const char* what) {
#ifndef INPIPE_WITH_VIEW
  throw inpipe::InputError("<command line>", what,
                           "this inpipe was built without the viewer; configure with -DINPIPE_WITH_VIEW=ON "
                           "(needs npm at build time)");
#else
  (void)what;
#endif
}

// Without --out a run goes to out/<scenario name>: a name that would put it anywhere else (an
// absolute path, a ".." part, or nothing but out/ itself) is bad input naming the scenario's key.
std::string default_out_dir(const inpipe::config::Scenario& sc) {
  const std::filesystem::path name(sc.name);
  bool inside = !name.empty() && !name.is_absolute() && !name.has_root_name();
  bool named = false;
  for (const auto& part : name) {
    if (part == "..") inside = false;
    if (!part.empty() && part != "." && part != "..") named = true;
  }
  if (!inside || !named)
    throw inpipe::InputError(sc.source_file, "name",
                             "\"" + sc.name + "\" would put the run outside out/ (it goes to out/<name> when no --out "
                             "is given): use a relative name without \"..\" parts, or give --out DIR");
  return "out/" + sc.name;
}

int cmd_run(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir;
  bool have_seed = false, quiet = false, view = false;
  std::uint64_t seed = 0;
  std::optional<inpipe::config::RescueMode> rescue;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--seed") {
      seed = parse_seed(option_value(args, i));
      have_seed = true;
    } else if (a == "--rescue") {
      rescue = parse_rescue_mode(option_value(args, i));
    } else if (a == "--out") {
      out_dir = path_value(args, i, "a directory");
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--view") {
      view = true;
    } else if (!a.empty() && a[0] == '-') {
      throw inpipe::InputError("<command line>", a, std::string("unknown option\n") + kUsage);
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else {
      throw inpipe::InputError("<command line>", a, std::string("only one scenario file\n") + kUsage);
    }
  }
  if (view) require_viewer("--view");
  inpipe::config::Scenario sc = scenario_path.empty() ? inpipe::config::default_scenario()
                                                      : inpipe::config::load_scenario_file(scenario_path);
  if (have_seed) sc.sim.seed = seed;
  if (rescue) sc.rescue.mode = *rescue;
  if (out_dir.empty()) out_dir = default_out_dir(sc);
  OutputDir out(out_dir);
  const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
  const inpipe::sim::RunResult result = inpipe::sim::run(assets);
  inpipe::report::write_run_dir(out_dir, assets, result, inpipe::config::write_resolved_yaml(assets.scenario));
  out.keep();
#ifdef INPIPE_WITH_VIEW
  if (view) inpipe::view::write_html(out_dir, (std::filesystem::path(out_dir) / "view.html").string());
#endif
  if (!quiet) {
    std::cout << inpipe::report::human_summary(assets, result) << "  output    " << out_dir << "/\n";
    if (view) std::cout << "  view      " << out_dir << "/view.html\n";
  }
  return 0;
}


// inpipe sediment build|check RECIPE.yaml...
int cmd_sediment(const std::vector<std::string>& args) {
  if (args.empty() || (args[0] != "build" && args[0] != "check"))
    throw inpipe::InputError("<command line>", args.empty() ? "sediment" : args[0],
                             std::string("expected build or check\n") + kUsage);
  if (args.size() < 2) throw inpipe::InputError("<command line>", args[0], std::string("needs at least one recipe file\n") + kUsage);
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (!args[i].empty() && args[i][0] == '-')
      throw inpipe::InputError("<command line>", args[i], std::string("unknown option\n") + kUsage);
    inpipe::config::KeySpellings spellings;
    const inpipe::config::SedimentPlacement p = inpipe::config::load_sediment_recipe_file(args[i], &spellings);
    try {
      inpipe::obstacles::validate(p.recipe, p.recipe_file, "sediment");
    } catch (const inpipe::InputError& e) {
      throw spellings.as_given(e);  // sediment.height_mm when the recipe gives height_mm
    }
    if (args[0] == "build") {
      const auto tree = inpipe::obstacles::build_sediment_octree(p.recipe);
      inpipe::obstacles::write_sediment_octree(*tree, p.octree_file);
      // Read back through the loader's checks, so a written file is known to load.
      inpipe::obstacles::load_sediment_octree(p.octree_file, p.recipe, p.recipe_file, "octree");
      std::cout << "inpipe sediment: wrote " << p.octree_file << " (" << inpipe::obstacles::octree_leaf_count(*tree) << " leaves, "
                << inpipe::obstacles::count_occupied_voxels(*tree) << " voxels at " << p.recipe.resolution_m * 1e3
                << " mm)\n";
    } else {
      const auto tree = inpipe::obstacles::load_sediment_octree(p.octree_file, p.recipe, p.recipe_file, "octree");
      std::cout << "inpipe sediment: " << p.octree_file << " matches its recipe (" << inpipe::obstacles::octree_leaf_count(*tree)
                << " leaves)\n";
    }
  }
  return 0;
}

[[noreturn]] void bad_argument(const std::string& a) {
  if (!a.empty() && a[0] == '-') throw inpipe::InputError("<command line>", a, std::string("unknown option\n") + kUsage);
  throw inpipe::InputError("<command line>", a, std::string("unexpected argument\n") + kUsage);
}

double parse_stiffness(const std::string& text) {
  const auto bad = [&] {
    return inpipe::InputError("<command line>", "--stiffness",
                              "expected a positive number (the spring stiffness in N/mm), got '" + text + "'");
  };
  char* end = nullptr;
  errno = 0;
  const double k = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(k) || !(k > 0.0)) throw bad();
  return k;
}

#ifdef INPIPE_WITH_VIEW
double parse_at(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double t = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(t) || t < 0.0)
    throw inpipe::InputError("<command line>", "--at", "expected a time in seconds >= 0, got '" + text + "'");
  return t;
}
#endif

int cmd_view(const std::vector<std::string>& args) {
  require_viewer("view");
#ifdef INPIPE_WITH_VIEW
  std::string run_dir, out_file, png_file;
  std::optional<double> at;
  bool status = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") {
      out_file = path_value(args, i, "a file name");
    } else if (a == "--png") {
      png_file = path_value(args, i, "a file name");
    } else if (a == "--at") {
      at = parse_at(option_value(args, i));
    } else if (a == "--status") {
      status = true;
    } else if (!a.empty() && a[0] == '-') {
      throw inpipe::InputError("<command line>", a, std::string("unknown option\n") + kUsage);
    } else if (run_dir.empty()) {
      run_dir = a;
    } else {
      throw inpipe::InputError("<command line>", a, std::string("only one run directory\n") + kUsage);
    }
  }
  if (run_dir.empty()) throw inpipe::InputError("<command line>", "RUN_DIR", std::string("needs a run directory\n") + kUsage);
  if (at && png_file.empty() && !status)
    throw inpipe::InputError("<command line>", "--at", "only with --png or --status");
  if ((!png_file.empty() || status) && inpipe::view::find_chromium().empty())
    throw inpipe::InputError("<command line>", png_file.empty() ? "--status" : "--png",
                             "needs Chromium, which is not installed: install the Debian package 'chromium' "
                             "(scripts/install-deps.sh does)");
  if (out_file.empty()) out_file = (std::filesystem::path(run_dir) / "view.html").string();
  inpipe::view::write_html(run_dir, out_file);
  std::cout << "  view      " << out_file << "\n";
  if (!png_file.empty()) {
    inpipe::view::render_png(out_file, png_file, at.value_or(0.0));
    std::cout << "  png       " << png_file << "\n";
  }
  if (status) {
    const std::string dom = inpipe::view::dump_dom(out_file, at.value_or(0.0));
    const std::size_t b = dom.find("<div id=\"status\">");
    const std::size_t e = b == std::string::npos ? b : dom.find("</div>", b);
    const std::string line = e == std::string::npos ? "status=unknown (the page wrote no status)"
                                                    : dom.substr(b + 17, e - b - 17);
    std::cout << "  page      " << line << "\n";
    if (line.rfind("status=ok ", 0) != 0) return 1;
  }
#else
  (void)args;
#endif
  return 0;
}

int cmd_statics(const std::vector<std::string>& args) {
  std::optional<double> stiffness;
  bool json = false;
  std::string plot_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--stiffness") stiffness = parse_stiffness(option_value(args, i));
    else if (args[i] == "--json") json = true;
    else if (args[i] == "--plot") plot_dir = path_value(args, i, "a directory");
    else bad_argument(args[i]);
  }
  if (!plot_dir.empty()) inpipe::analysis::require_gnuplot();
  std::optional<OutputDir> out;
  if (!plot_dir.empty()) out.emplace(plot_dir, "--plot");
  const auto report = inpipe::analysis::compute_statics(inpipe::config::default_scenario().robot, stiffness);
  if (out) {
    inpipe::analysis::write_statics_plots(report, plot_dir);
    out->keep();
  }
  std::cout << (json ? inpipe::analysis::statics_json(report) : inpipe::analysis::statics_table(report));
  if (out && !json) std::cout << "\n  plots     " << plot_dir << "/statics_normal_force.png, statics_fig4.png\n";
  return 0;
}

// The reference is generated from the loader's tables, so it says exactly what the loader accepts.
int cmd_schema(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a != "--markdown") bad_argument(a);
  std::cout << inpipe::config::scenario_reference_markdown();
  return 0;
}

int cmd_torques(const std::vector<std::string>& args) {
  inpipe::analysis::TorqueOptions options;
  bool json = false;
  std::string plot_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") json = true;
    else if (args[i] == "--quick") options.grid_points = 2;
    else if (args[i] == "--plot") plot_dir = path_value(args, i, "a directory");
    else bad_argument(args[i]);
  }
  if (!plot_dir.empty()) inpipe::analysis::require_gnuplot();  // before the simulations run
  std::optional<OutputDir> out;
  if (!plot_dir.empty()) out.emplace(plot_dir, "--plot");
  const auto report = inpipe::analysis::compute_torques(inpipe::config::default_scenario(), options);
  if (out) {
    inpipe::analysis::write_torques_plots(report, plot_dir);
    out->keep();
  }
  std::cout << (json ? inpipe::analysis::torques_json(report) : inpipe::analysis::torques_table(report));
  if (out && !json) std::cout << "\n  plot      " << plot_dir << "/torques_fig6.png\n";
  return 0;
}

// inpipe export mjcf|urdf ROBOT.yaml [SCENARIO.yaml] [--pipe-in D] --out DIR
int cmd_export(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  std::string out_dir;
  std::optional<double> pipe_in;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") {
      out_dir = path_value(args, i, "a directory");
    } else if (a == "--pipe-in") {
      const std::string& v = option_value(args, i);
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d))
        throw inpipe::InputError("<command line>", "--pipe-in", "expected a number of inches in [9, 22], got '" + v + "'");
      pipe_in = d;
    } else if (!a.empty() && a[0] == '-') {
      throw inpipe::InputError("<command line>", a, std::string("unknown option\n") + kUsage);
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() < 2 || positional.size() > 3)
    throw inpipe::InputError("<command line>", "export", std::string("expected FORMAT ROBOT.yaml [SCENARIO.yaml]\n") + kUsage);
  if (out_dir.empty()) throw inpipe::InputError("<command line>", "--out", std::string("is required\n") + kUsage);
  const inpipe::exporter::Format format = inpipe::exporter::parse_format(positional[0]);
  const std::optional<std::string> scenario = positional.size() == 3 ? std::optional<std::string>(positional[2]) : std::nullopt;
  const inpipe::config::Scenario sc = inpipe::exporter::export_scenario(positional[1], scenario, pipe_in);
  OutputDir out(out_dir);
  const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
  const std::string source = positional[1] + (scenario ? " in " + *scenario : "");
  const inpipe::exporter::Exported e = inpipe::exporter::write_export(format, assets, scenario.has_value(), out_dir, source);
  out.keep();
  std::cout << "  model     " << e.model_file.string() << "  (arm module " << assets.arm_module.name << ", pipe "
            << assets.route.radius_at(sc.start.axial_position_m) * 2.0 / 0.0254 << " in)\n";
  if (!e.mesh_files.empty())
    std::cout << "  meshes    " << e.mesh_files.size() << " STL files in " << (std::filesystem::path(out_dir) / "meshes").string()
              << (format == inpipe::exporter::Format::mjcf ? ", " + std::to_string(e.collision_boxes) + " wall boxes" : std::string())
              << "\n";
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
    if (args[0] == "--version") {  // asked for: stdout, exit 0
      std::cout << "inpipe " << INPIPE_VERSION << "\n";
      return 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "run") return cmd_run(args);
    if (cmd == "statics") return cmd_statics(args);
    if (cmd == "torques") return cmd_torques(args);
    if (cmd == "view") return cmd_view(args);
    if (cmd == "sediment") return cmd_sediment(args);
    if (cmd == "schema") return cmd_schema(args);
    if (cmd == "export") return cmd_export(args);
    throw inpipe::InputError("<command line>", cmd, std::string("unknown command\n") + kUsage);
  } catch (const inpipe::InputError& e) {
    std::cerr << "inpipe: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inpipe: internal error: " << e.what() << "\n";
    return 1;
  }
}
