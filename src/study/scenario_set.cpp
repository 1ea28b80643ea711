#include "inpipe/study/scenario_set.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "files.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/stats/rates.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/command_line.hpp"
#include "replay.hpp"
#include "run_info.hpp"

namespace inpipe::study {
namespace {

// The outcomes in report order: the monitor's six and `error` (a trial that threw).
const std::vector<std::string> kOutcomes{"passed", "stuck", "lost_contact", "unstable", "timeout", "physics_fault", "error"};

std::string scenario_file_of(std::size_t i) { return format("trials/%06zu.yaml", i); }

const char* rescue_text(control::RescueMode m) {
  switch (m) {
    case control::RescueMode::off: return "off";
    case control::RescueMode::reactive: return "reactive";
    case control::RescueMode::predictive: return "predictive";
  }
  return "?";
}

// What a row is made from.
struct SetTrial {
  std::size_t index;
  const config::ScenarioSetStudy& study;
  const config::Scenario& scenario;
  const TrialRun& run;
  const sim::RunResult* r() const { return run.result; }
};

Column<SetTrial> number(const char* name, const char* fmt, double sim::RunResult::*member) {
  return {name, FieldType::number, [fmt, member](const SetTrial& t) { return t.r() ? format(fmt, t.r()->*member) : "0"; }};
}

// The largest |s_est - s| at a junction exit; NaN when the run reached none.
double max_junction_exit_error(const sim::RunResult& r) {
  double m = std::nan("");
  for (const auto& j : r.junction_exit_s_errors) m = std::isnan(m) ? std::abs(j.s_error_m) : std::max(m, std::abs(j.s_error_m));
  return m;
}

std::vector<Column<SetTrial>> columns() {
  const auto trial = [](const SetTrial& t) { return config::scenario_set_trial(t.study, t.index); };
  return {
      {"trial", FieldType::integer, [](const SetTrial& t) { return std::to_string(t.index); }},
      {"case", FieldType::word, [trial](const SetTrial& t) { return t.study.cases[trial(t).case_index].name; }},
      {"variant", FieldType::word, [trial](const SetTrial& t) { return t.study.variants[trial(t).variant_index].name; }},
      {"seed", FieldType::integer, [](const SetTrial& t) { return std::to_string(t.scenario.sim.seed); }},
      {"rescue", FieldType::word, [](const SetTrial& t) { return std::string(rescue_text(t.scenario.rescue.mode)); }},
      {"outcome", FieldType::word, [](const SetTrial& t) { return t.r() ? sim::to_string(t.r()->outcome) : "error"; }},
      number("distance_m", "%.4f", &sim::RunResult::distance_m),
      number("sim_time_s", "%.3f", &sim::RunResult::sim_time_s),
      number("max_abs_pitch_deg", "%.3f", &sim::RunResult::max_abs_pitch_deg),
      number("max_abs_yaw_deg", "%.3f", &sim::RunResult::max_abs_yaw_deg),
      number("max_abs_s_error_m", "%.4f", &sim::RunResult::max_abs_s_error_m),
      number("max_s_error_s_m", "%.3f", &sim::RunResult::max_s_error_s_m),
      {"max_abs_junction_exit_s_error_m", FieldType::number,
       [](const SetTrial& t) { return t.r() ? format("%.4f", max_junction_exit_error(*t.r())) : "nan"; }},
      // Every junction exit reached: id=s_est - s (m), in route order.
      {"junction_exit_s_errors", FieldType::text,
       [](const SetTrial& t) {
         std::string s;
         if (t.r())
           for (const auto& j : t.r()->junction_exit_s_errors) s += (s.empty() ? "" : " ") + j.id + "=" + format("%+.4f", j.s_error_m);
         return s;
       }},
      {"slip_events", FieldType::integer, [](const SetTrial& t) { return std::to_string(t.r() ? t.r()->slip_events.size() : 0); }},
      {"rescue_activations", FieldType::integer,
       [](const SetTrial& t) { return std::to_string(t.r() ? t.r()->rescue_activations : 0); }},
      {"outcome_detail", FieldType::text, [](const SetTrial& t) { return one_line(t.r() ? t.r()->outcome_detail : t.run.error); }},
      {"scenario", FieldType::text, [](const SetTrial& t) { return scenario_file_of(t.index); }},
  };
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b < s.size()) {
    const std::size_t e = std::min(s.find(' ', b), s.size());
    if (e > b) out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

std::string mm(double m) { return format("%.1f", m * 1000.0); }

std::string report_md(const ShardMeta& meta, const Rows& rows) {
  const std::vector<CaseSummary> cases = case_summaries(meta.study.columns, rows);
  std::string o = "# Scenario set " + meta.study.name + "\n\n";
  o += "Study `" + meta.study.file + "` (hash " + meta.study.hash + "), shard " + meta.shard.text() + ", " +
       std::to_string(rows.size()) + " of " + std::to_string(meta.study.trials) + " trials.\n\n";
  o += "Passed k/n with the Wilson 95 % interval; the largest |s_est - s| at a junction exit and over the run "
       "(mm; over the case's trials).\n\n";
  o += case_table_markdown(cases);
  o += "\n## Failures\n\nEvery trial that did not pass: case, variant, seed, outcome and its detail, and the command "
       "that replays it, run from this report's directory.\n\n";
  const Table t = make_table(meta.study.columns, rows);
  const std::string inpipe = fs::absolute(inpipe_binary()).lexically_normal().string();
  for (const auto& r : t.rows) {
    if (r[t.col("outcome")] == "passed") continue;
    o += "- " + r[t.col("case")] + " " + r[t.col("variant")] + " seed " + r[t.col("seed")] + ": **" + r[t.col("outcome")] +
         "** " + r[t.col("outcome_detail")] + " (`" + replay_command(inpipe, r[t.col("scenario")], "replay/" + r[t.col("trial")]) + "`)\n";
  }
  return o;
}

std::string cases_csv(const std::vector<CaseSummary>& cases) {
  std::string o = "case,variant,rescue,trials,passed,wilson_low,wilson_high";
  for (const std::string& k : kOutcomes) o += "," + k;
  o += ",max_abs_junction_exit_s_error_m,max_abs_s_error_m,junction_exit_max_abs_s_errors_m\n";
  for (const CaseSummary& c : cases) {
    o += c.case_name + "," + c.variant + "," + c.rescue + "," + std::to_string(c.trials) + "," + std::to_string(c.passed) +
         format(",%.4f,%.4f", c.wilson_low, c.wilson_high);
    for (const std::string& k : kOutcomes) o += "," + std::to_string(c.outcomes.count(k) ? c.outcomes.at(k) : 0);
    o += c.max_abs_junction_exit_error_m < 0 ? ",nan" : format(",%.4f", c.max_abs_junction_exit_error_m);
    std::string each;
    for (const auto& j : c.junction_exit_errors_m) each += (each.empty() ? "" : " ") + j.first + "=" + format("%.4f", j.second);
    o += format(",%.4f,", c.max_abs_s_error_m) + csv_field(each) + "\n";
  }
  return o;
}

void write_outputs(const fs::path& out, const ShardMeta& meta, const Rows& rows) {
  write_file(out / "trials.csv", table_text(meta.study.columns, rows));
  write_file(out / "cases.csv", cases_csv(case_summaries(meta.study.columns, rows)));
  write_file(out / "report.md", report_md(meta, rows));
}

}  // namespace

ScenarioSetTrials::ScenarioSetTrials(const config::ScenarioSetStudy& study) : study_(study) {
  id_ = scenario_set_identity_template();
  id_.name = study.name;
  id_.file = study.source_file;
  id_.hash = study.hash;
  id_.trials = study.trials();
  id_.columns = header_text(columns());
  id_.types = column_types(columns());
}

std::string ScenarioSetTrials::scenario_file(std::size_t i) const { return scenario_file_of(i); }

config::Scenario ScenarioSetTrials::scenario(std::size_t i) const { return config::scenario_set_scenario(study_, i); }

std::string ScenarioSetTrials::row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const {
  return row_text(columns(), SetTrial{i, study_, scenario, run});
}

StudyIdentity scenario_set_identity_template() {
  StudyIdentity id;
  id.format = "inpipe-scenario-set-shard 1";
  id.program = "monte_carlo";
  return id;
}

std::vector<CaseSummary> case_summaries(const std::string& header, const Rows& rows) {
  const Table t = make_table(header, rows);
  std::vector<CaseSummary> out;
  const auto optional_col = [&](const char* name) {
    return std::find(t.header.begin(), t.header.end(), name) == t.header.end() ? std::string::npos : t.col(name);
  };
  const std::size_t cc = t.col("case"), cv = t.col("variant"), co = t.col("outcome"), cs = t.col("seed"),
                    cr = t.col("rescue"), cj = optional_col("max_abs_junction_exit_s_error_m"),
                    ce = optional_col("max_abs_s_error_m"), cl = optional_col("junction_exit_s_errors");
  for (const auto& r : t.rows) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const CaseSummary& c) { return c.case_name == r[cc] && c.variant == r[cv]; });
    if (it == out.end()) {
      out.push_back(CaseSummary{});
      it = out.end() - 1;
      it->case_name = r[cc];
      it->variant = r[cv];
      it->rescue = r[cr];
    }
    ++it->trials;
    ++it->outcomes[r[co]];
    if (r[co] == "passed") ++it->passed;
    else it->seeds[r[co]].push_back(std::strtol(r[cs].c_str(), nullptr, 10));
    if (ce != std::string::npos) it->max_abs_s_error_m = std::max(it->max_abs_s_error_m, num(r[ce]));
    const double j = cj != std::string::npos ? num(r[cj]) : std::nan("");
    if (!std::isnan(j)) it->max_abs_junction_exit_error_m = std::max(it->max_abs_junction_exit_error_m, j);
    if (cl != std::string::npos)
      for (const std::string& item : split_words(r[cl])) {
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos) continue;
        const std::string id = item.substr(0, eq);
        const double e = std::abs(num(item.substr(eq + 1)));
        auto jt = std::find_if(it->junction_exit_errors_m.begin(), it->junction_exit_errors_m.end(),
                               [&](const auto& p) { return p.first == id; });
        if (jt == it->junction_exit_errors_m.end()) it->junction_exit_errors_m.emplace_back(id, e);
        else jt->second = std::max(jt->second, e);
      }
  }
  for (CaseSummary& c : out) {
    const stats::RateInterval w = stats::wilson_interval(c.passed, c.trials);
    c.wilson_low = w.low;
    c.wilson_high = w.high;
  }
  return out;
}

std::string outcome_counts_text(const CaseSummary& c) {
  std::string s;
  for (const std::string& k : kOutcomes)
    if (c.outcomes.count(k)) s += (s.empty() ? "" : " · ") + k + " " + std::to_string(c.outcomes.at(k));
  for (const auto& kv : c.outcomes)
    if (std::find(kOutcomes.begin(), kOutcomes.end(), kv.first) == kOutcomes.end())
      s += (s.empty() ? "" : " · ") + kv.first + " " + std::to_string(kv.second);
  return s;
}

std::string case_table_markdown(const std::vector<CaseSummary>& cases, bool with_errors) {
  std::string o = "| case | variant | rescue | passed | Wilson 95 % | outcomes | failed seeds |";
  o += with_errors ? " max junction-exit error (mm) | each junction's (mm) | max s error (mm) |\n" : "\n";
  o += with_errors ? "|---|---|---|---|---|---|---|---|---|---|\n" : "|---|---|---|---|---|---|---|\n";
  for (const CaseSummary& c : cases) {
    std::string failed;
    for (const auto& kv : c.seeds) {
      std::string list;
      for (long k : kv.second) list += (list.empty() ? "" : ",") + std::to_string(k);
      failed += (failed.empty() ? "" : "; ") + kv.first + ": " + list;
    }
    o += "| " + c.case_name + " | " + c.variant + " | " + c.rescue + " | " + std::to_string(c.passed) + "/" +
         std::to_string(c.trials) + " | " + format("%.2f-%.2f", c.wilson_low, c.wilson_high) + " | " +
         outcome_counts_text(c) + " | " + (failed.empty() ? "—" : failed) + " |";
    if (with_errors) {
      std::string each;
      for (const auto& j : c.junction_exit_errors_m) each += (each.empty() ? "" : ", ") + j.first + " " + mm(j.second);
      o += " " + (c.max_abs_junction_exit_error_m < 0 ? std::string("—") : mm(c.max_abs_junction_exit_error_m)) + " | " +
           (each.empty() ? std::string("—") : each) + " | " + mm(c.max_abs_s_error_m) + " |";
    }
    o += "\n";
  }
  return o;
}

RunSummary run_scenario_set(const config::ScenarioSetStudy& study, const RunOptions& opt) {
  const ScenarioSetTrials list(study);
  make_directory(opt.out);
  const DirLock lock(opt.out, DirLock::Mode::exclusive, "--out", list.identity().program);
  RunOptions locked = opt;
  locked.lock = &lock;
  RunSummary s = run_shard(list, locked);
  const ShardMeta meta{list.identity(), opt.shard};
  write_outputs(opt.out, meta, s.rows);
  write_run_info(opt.out, RunInfo{meta.study.program, opt.shard.text(), &s, {}, s.rows.size()});
  return s;
}

Rows merge_scenario_set(const std::vector<fs::path>& dirs, const fs::path& out) {
  const Merged m = merge_shards(dirs, out, scenario_set_identity_template());
  make_directory(out / "trials");
  copy_scenarios(m, out, scenario_file_of);
  write_store(out, m.meta, m.rows);
  write_outputs(out, m.meta, m.rows);
  std::vector<std::string> from;
  for (const fs::path& d : dirs) from.push_back(d.string());
  write_run_info(out, RunInfo{m.meta.study.program, m.meta.shard.text(), nullptr, from, m.rows.size()});
  return m.rows;
}

// ---- benches/monte_carlo's hook ----

bool is_scenario_set_command(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string a = argv[1];
  if (a == "merge") {
    for (int i = 2; i < argc; ++i) {
      if (argv[i][0] == '-') {
        ++i;
        continue;
      }
      const std::string meta = read_file(fs::path(argv[i]) / kMetaName);
      return meta.rfind(scenario_set_identity_template().format + "\n", 0) == 0;
    }
    return false;
  }
  return !a.empty() && a[0] != '-' && config::is_scenario_set_file(a);
}

namespace {

struct SetOptions {
  bool merge = false;
  std::string study_file;
  std::vector<std::string> inputs;
  int threads = 1;
  Shard shard;
  std::string out;
};

SetOptions parse_set_args(int argc, char** argv) {
  SetOptions o;
  int i = 1;
  if (std::string(argv[1]) == "merge") {
    o.merge = true;
    i = 2;
  }
  const auto bad = [](const std::string& key, const std::string& what) { throw InputError("<command line>", key, what); };
  const char* usage = "usage: monte_carlo SCENARIO_SET.yaml [--threads T] [--shard i/N] --out DIR | monte_carlo merge DIR... --out DIR";
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty()) bad(a, std::string("needs a value: ") + what);
      return argv[++i];
    };
    if (a == "--out") o.out = value("a directory");
    else if (!o.merge && a == "--threads") o.threads = parse_threads(a, value("an integer in [1, 256]"));
    else if (!o.merge && a == "--shard") o.shard = parse_shard(a, value("i/N, 0 <= i < N"));
    else if (!a.empty() && a[0] != '-' && o.merge) o.inputs.push_back(a);
    else if (!a.empty() && a[0] != '-' && o.study_file.empty()) o.study_file = a;
    else bad(a, std::string("not an argument of a scenario-set study; ") + usage);
  }
  if (o.out.empty()) bad("--out", std::string("is required; ") + usage);
  return o;
}

}  // namespace

int scenario_set_command(int argc, char** argv) {
  try {
    const SetOptions o = parse_set_args(argc, argv);
    if (o.merge) {
      const std::vector<fs::path> dirs(o.inputs.begin(), o.inputs.end());
      const Rows rows = merge_scenario_set(dirs, o.out);
      std::printf("monte_carlo: merged %zu trials from %zu shards into %s/{trials.csv,cases.csv,report.md}\n", rows.size(),
                  dirs.size(), o.out.c_str());
      return 0;
    }
    const config::ScenarioSetStudy st = config::load_scenario_set_file(o.study_file);
    RunOptions ro;
    ro.out = o.out;
    ro.threads = o.threads;
    ro.shard = o.shard;
    ro.progress = ::isatty(STDERR_FILENO) == 1;
    const RunSummary s = run_scenario_set(st, ro);
    const ScenarioSetTrials list(st);
    std::printf("%s", case_table_markdown(case_summaries(list.identity().columns, s.rows)).c_str());
    std::printf("monte_carlo: scenario set %s: %zu trials in %.1f s on %d thread%s", st.name.c_str(), s.ran, s.wall_s,
                s.threads, s.threads == 1 ? "" : "s");
    if (s.resumed) std::printf(" (%zu more resumed)", s.resumed);
    std::printf("\nmonte_carlo: shard %s of %zu trials; wrote %s/{trials.csv,cases.csv,report.md}\n", o.shard.text().c_str(),
                st.trials(), o.out.c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "monte_carlo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monte_carlo: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace inpipe::study
