// inpipe._inpipe: the C++ side of the Python package (python/inpipe/__init__.py wraps it).
//   run_scenario(kind, text, display_name, base_dir, seed, rescue, out) -> dict of plain values
//   run_sweep(...), run_monte_carlo(...)                                 -> dict (study runner)
//   InputError                                                          (ValueError; .file, .key_path)
// The simulation runs without the GIL; a study's progress callback is called with it, on the
// calling thread (study::RunOptions::on_progress).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/study/monte_carlo.hpp"
#include "inpipe/study/sweep.hpp"

namespace py = pybind11;

namespace {

using namespace inpipe;

config::RescueMode parse_rescue(const std::string& text) {
  for (const config::RescueMode m : {config::RescueMode::off, config::RescueMode::reactive, config::RescueMode::predictive})
    if (text == config::to_string(m)) return m;
  throw InputError("<python>", "rescue", "\"" + text + "\" is not allowed; allowed: off, reactive, predictive");
}

config::Scenario load(const std::string& kind, const std::string& text, const std::string& display, const std::string& base_dir) {
  if (kind == "default") return config::default_scenario();
  if (kind == "file") return config::load_scenario_file(text);
  if (kind == "text") return config::load_scenario_text(text, display, base_dir);
  throw std::logic_error("run_scenario: kind must be default, file or text");
}

// trajectory.csv's header and rows: the numeric columns as one float64 matrix, `phase` as strings.
py::dict trajectory(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  std::vector<std::string> numeric;
  int phase_col = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "phase") phase_col = static_cast<int>(i);
    else numeric.push_back(header[i]);
  }
  std::vector<double> values;
  std::vector<std::string> phase;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    check(f.size() == header.size(), "trajectory.csv rows have the header's fields");
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (static_cast<int>(i) == phase_col) phase.push_back(f[i]);
      else values.push_back(std::strtod(f[i].c_str(), nullptr));
    }
    ++rows;
  }
  py::array_t<double> matrix({rows, numeric.size()});
  std::copy(values.begin(), values.end(), matrix.mutable_data());
  py::dict d;
  d["header"] = header;
  d["numeric_columns"] = numeric;
  d["values"] = matrix;
  d["phase"] = phase;
  return d;
}

py::dict run_scenario(const std::string& kind, const std::string& text, const std::string& display, const std::string& base_dir,
                      std::optional<std::uint64_t> seed, std::optional<std::string> rescue, std::optional<std::string> out) {
  std::string summary, csv, resolved;
  {
    py::gil_scoped_release nogil;
    config::Scenario sc = load(kind, text, display, base_dir);
    if (seed) sc.sim.seed = *seed;
    if (rescue) sc.rescue.mode = parse_rescue(*rescue);
    const sim::Assets assets = sim::build_assets(sc);
    const sim::RunResult r = sim::run(assets);
    resolved = config::write_resolved_yaml(assets.scenario);
    if (out) report::write_run_dir(*out, assets, r, resolved);
    summary = report::summary_json(assets, r);
    csv = report::trajectory_csv(r);
  }
  py::dict d;
  d["summary_json"] = summary;
  d["trajectory"] = trajectory(csv);
  d["resolved_yaml"] = resolved;
  return d;
}

// A study's progress callback: called with the GIL; a Python exception in it stops further calls
// and is raised once the study has finished (the runner's threads are not unwound through Python).
struct Progress {
  py::object callback;
  std::optional<py::error_already_set> error;
  std::function<void(std::size_t, std::size_t)> hook() {
    if (callback.is_none()) return {};
    return [this](std::size_t done, std::size_t total) {
      py::gil_scoped_acquire gil;
      if (error) return;
      try {
        callback(done, total);
      } catch (py::error_already_set& e) {
        error = std::move(e);
      }
    };
  }
  void rethrow() {
    if (error) throw *error;
  }
};

study::RunOptions options(const std::string& out, int threads, int shard_index, int shard_count) {
  if (threads < 1 || threads > 256) throw InputError("<python>", "threads", "expected an integer in [1, 256], got " + std::to_string(threads));
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw InputError("<python>", "shard", "expected (i, N) with 0 <= i < N, got (" + std::to_string(shard_index) + ", " +
                                              std::to_string(shard_count) + ")");
  if (out.empty()) throw InputError("<python>", "out", "needs an output directory");
  study::RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard.index = shard_index;
  o.shard.count = shard_count;
  return o;
}

py::dict summary_dict(const study::RunSummary& s, const study::RunOptions& o) {
  py::dict d;
  d["out"] = o.out.string();
  d["ran"] = s.ran;
  d["resumed"] = s.resumed;
  d["threads"] = s.threads;
  d["wall_s"] = s.wall_s;
  d["rows"] = s.rows.size();
  return d;
}

py::dict run_sweep(const std::string& study_file, bool quick, const std::string& out, int threads, int shard_index,
                   int shard_count, py::object progress) {
  Progress p{std::move(progress), std::nullopt};
  study::RunOptions o = options(out, threads, shard_index, shard_count);
  o.on_progress = p.hook();
  study::SweepResult r;
  {
    py::gil_scoped_release nogil;
    const config::Study st = study_file.empty() ? config::default_study() : config::load_study_file(study_file);
    r = study::run_sweep(st, quick, o);
  }
  p.rethrow();
  py::dict d = summary_dict(r.run, o);
  d["complete"] = r.complete;
  d["sweep_csv"] = r.sweep_csv;
  return d;
}

py::dict run_monte_carlo(const std::string& study_file, std::size_t trials, const std::string& out, int threads, int shard_index,
                         int shard_count, py::object progress) {
  Progress p{std::move(progress), std::nullopt};
  study::RunOptions o = options(out, threads, shard_index, shard_count);
  o.on_progress = p.hook();
  study::RunSummary s;
  {
    py::gil_scoped_release nogil;
    const config::McStudy st = config::load_mc_study_file(study_file);
    s = study::run_monte_carlo(st, trials, o);
  }
  p.rethrow();
  return summary_dict(s, o);
}

}  // namespace

PYBIND11_MODULE(_inpipe, m) {
  m.doc() = "inpipe's C++ core (use the inpipe package, not this module)";
  m.attr("__version__") = INPIPE_VERSION;
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  // Bad input becomes inpipe.InputError carrying the file and key path (e.file, e.key_path).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("key_path") = e.key_path();
      err.attr("detail") = e.detail();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
  m.def("run_scenario", &run_scenario, py::arg("kind"), py::arg("text"), py::arg("display_name"), py::arg("base_dir"),
        py::arg("seed"), py::arg("rescue"), py::arg("out"));
  m.def("run_sweep", &run_sweep, py::arg("study_file"), py::arg("quick"), py::arg("out"), py::arg("threads"),
        py::arg("shard_index"), py::arg("shard_count"), py::arg("progress"));
  m.def("run_monte_carlo", &run_monte_carlo, py::arg("study_file"), py::arg("trials"), py::arg("out"), py::arg("threads"),
        py::arg("shard_index"), py::arg("shard_count"), py::arg("progress"));
  m.def("default_scenario_yaml", [] { return config::write_resolved_yaml(config::default_scenario()); },
        "The embedded default scenario, resolved (every key spelled out).");
}
