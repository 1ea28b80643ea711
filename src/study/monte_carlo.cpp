#include "inpipe/study/monte_carlo.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "files.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/study/artefact.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/margins.hpp"
#include "inpipe/study/mc_design.hpp"
#include "mc_report.hpp"
#include "mc_subset.hpp"
#include "run_info.hpp"

namespace inpipe::study {
namespace {

// What a row is made from: the trial, its drawn values and its run (a null result: it threw).
struct McTrial {
  std::size_t index;
  std::uint64_t seed;
  const std::vector<double>& values;
  const TrialRun& run;
  const config::Scenario& scenario;
  TrialMargins margins;  // zero when the run threw
  std::string place;     // failure_place of the run's end ("-" when it threw)
};

// A margin's text: "%.4g", "nan" when it is not defined.
std::string margin_text(double v) { return std::isnan(v) ? "nan" : format("%.4g", v); }

// The outcome of rerun k of the artefact check, "-" when the trial was not checked.
std::string rerun_outcome(const McTrial& t, std::size_t k) {
  return k < t.run.reruns.size() ? t.run.reruns[k].outcome : "-";
}

// A number of the run's result; "0" in the row of a trial that threw.
Column<McTrial> result_number(const char* name, const char* fmt, double sim::RunResult::*member) {
  return {name, FieldType::number,
          [fmt, member](const McTrial& t) { return t.run.result ? format(fmt, t.run.result->*member) : "0"; }};
}

// The rows' columns: the trial, one column per parameter, the run's outcome and figures.
std::vector<Column<McTrial>> columns(const config::McStudy& study) {
  std::vector<Column<McTrial>> c{
      {"trial", FieldType::integer, [](const McTrial& t) { return std::to_string(t.index); }},
      {"seed", FieldType::integer, [](const McTrial& t) { return std::to_string(t.seed); }},
  };
  for (std::size_t p = 0; p < study.parameters.size(); ++p)
    c.push_back({study.parameters[p].name, FieldType::number,
                 [p](const McTrial& t) { return format("%.6g", t.values.at(p)); }});
  const std::vector<Column<McTrial>> result{
      {"outcome", FieldType::word,
       [](const McTrial& t) { return t.run.result ? sim::to_string(t.run.result->outcome) : "error"; }},
      result_number("distance_m", "%.4f", &sim::RunResult::distance_m),
      result_number("sim_time_s", "%.3f", &sim::RunResult::sim_time_s),
      result_number("max_abs_pitch_deg", "%.3f", &sim::RunResult::max_abs_pitch_deg),
      result_number("max_abs_yaw_deg", "%.3f", &sim::RunResult::max_abs_yaw_deg),
      result_number("max_abs_pitch_deg_all", "%.3f", &sim::RunResult::max_abs_pitch_deg_all),
      result_number("max_abs_yaw_deg_all", "%.3f", &sim::RunResult::max_abs_yaw_deg_all),
      {"rescue_activations", FieldType::integer,
       [](const McTrial& t) { return t.run.result ? std::to_string(t.run.result->rescue_activations) : "0"; }},
      // Margins (margins.hpp) and where the run ended (failure modes).
      {"min_wheel_normal_N", FieldType::number, [](const McTrial& t) { return margin_text(t.margins.min_wheel_normal_N); }},
      {"max_tilt_deg", FieldType::number, [](const McTrial& t) { return margin_text(t.margins.max_tilt_deg); }},
      {"max_friction_use", FieldType::number, [](const McTrial& t) { return margin_text(t.margins.max_friction_use); }},
      {"max_traction_use", FieldType::number, [](const McTrial& t) { return margin_text(t.margins.max_traction_use); }},
      {"min_clearance_ahead_m", FieldType::number,
       [](const McTrial& t) { return margin_text(t.margins.min_clearance_ahead_m); }},
      {"short_of_goal_m", FieldType::number, [](const McTrial& t) { return margin_text(t.margins.short_of_goal_m); }},
      {"end_s_m", FieldType::number,
       [](const McTrial& t) { return t.run.result ? format("%.4f", run_end(*t.run.result).s_m) : "0"; }},
      {"end_phase", FieldType::word, [](const McTrial& t) { return t.run.result ? run_end(*t.run.result).phase : "-"; }},
      {"end_place", FieldType::word, [](const McTrial& t) { return t.place; }},
      // The artefact check of a failure (artefact.hpp): each rerun's outcome and the verdict.
      {"half_step_outcome", FieldType::word, [](const McTrial& t) { return rerun_outcome(t, 0); }},
      {"converged_solver_outcome", FieldType::word, [](const McTrial& t) { return rerun_outcome(t, 1); }},
      {"artefact_check", FieldType::word,
       [](const McTrial& t) {
         return t.run.result ? artefact_verdict(sim::to_string(t.run.result->outcome), t.run.reruns) : "-";
       }},
      {"outcome_detail", FieldType::text,
       [](const McTrial& t) { return one_line(t.run.result ? t.run.result->outcome_detail : t.run.error); }},
      {"scenario", FieldType::text, [](const McTrial& t) { return mc_scenario_file(t.index); }},
  };
  c.insert(c.end(), result.begin(), result.end());
  return c;
}

}  // namespace

McTrials::McTrials(const config::McStudy& study, std::size_t trials) : study_(study) {
  const bool design = study.design.method == config::McMethod::sobol || study.design.method == config::McMethod::morris;
  if (design && trials > 0)
    throw InputError("<command line>", "--trials",
                     "the study's design." + config::to_string(study.design.method) +
                         " sets the number of trials (its points); leave --trials out");
  points_ = std::make_shared<const McPoints>(study, trials);
  id_ = mc_identity_template();
  id_.name = study.name;
  id_.file = study.source_file;
  id_.hash = study.hash;
  // A sensitivity design after the plain sample: "monte_carlo+sobol" (a merge then reads the study
  // again for the design).
  id_.extra = {{"design", config::to_string(study.design.method) +
                              (study.sensitivity ? "+" + config::to_string(study.sensitivity->method) : std::string())}};
  id_.trials = points_->size();
  id_.columns = header_text(columns(study));
  id_.types = column_types(columns(study));
}

bool McTrials::checks_artefacts(std::size_t i) const {
  return study_.artefact_check && !(study_.sensitivity && points_->is_design_point(i));
}

std::string McTrials::scenario_file(std::size_t i) const { return mc_scenario_file(i); }

std::vector<double> McTrials::values(std::size_t i) const { return points_->values(i); }

config::Scenario McTrials::scenario(std::size_t i) const {
  config::Scenario sc = config::mc_trial_scenario(study_, i, points_->values(i));
  sc.sim.seed = points_->seed(i);
  return sc;
}

std::string McTrials::row(std::size_t i, const config::Scenario& scenario, const TrialRun& run) const {
  return row_with(i, scenario, run, points_->values(i));
}

std::string McTrials::row_with(std::size_t i, const config::Scenario& scenario, const TrialRun& run,
                               const std::vector<double>& values) const {
  McTrial t{i, scenario.sim.seed, values, run, scenario, {}, "-"};
  if (run.result) {
    t.margins = trial_margins(*run.result, scenario);
    const RunEnd end = run_end(*run.result);
    t.place = failure_place(end.s_m, end.phase, scenario, run.assets ? &run.assets->route : nullptr);
  }
  return row_text(columns(study_), t);
}

StudyIdentity mc_identity_template() {
  StudyIdentity id;
  id.format = "inpipe-monte-carlo-shard 2";
  id.program = "monte_carlo";
  id.extra = {{"design", ""}};
  return id;
}

std::string mc_scenario_file(std::size_t i) { return format("trials/%06zu.yaml", i); }

RunSummary run_monte_carlo(const config::McStudy& study, std::size_t trials, const RunOptions& opt) {
  if (study.design.method == config::McMethod::subset) {
    if (trials > 0)
      throw InputError("<command line>", "--trials",
                       "design.method subset sets its runs (samples_per_level and its levels); leave --trials out");
    return run_mc_subset(study, opt);
  }
  const McTrials list(study, trials);
  make_directory(opt.out);
  const DirLock lock(opt.out, DirLock::Mode::exclusive, "--out", list.identity().program);
  RunOptions locked = opt;
  locked.lock = &lock;
  RunSummary s = run_shard(list, locked);
  const ShardMeta meta{list.identity(), opt.shard};
  write_file(opt.out / "trials.csv", table_text(meta.study.columns, s.rows));
  write_file(opt.out / "report.md", mc_report(meta, s.rows, opt.out, &study));
  write_run_info(opt.out, RunInfo{meta.study.program, opt.shard.text(), &s, {}, s.rows.size()});
  return s;
}

Rows merge_monte_carlo(const std::vector<fs::path>& dirs, const fs::path& out) {
  const Merged m = merge_shards(dirs, out, mc_identity_template());
  make_directory(out / "trials");
  copy_scenarios(m, out, mc_scenario_file);
  write_store(out, m.meta, m.rows);
  write_file(out / "trials.csv", table_text(m.meta.study.columns, m.rows));
  // A design's report needs its design: the study file again, which must still be the shards' study.
  std::optional<config::McStudy> study;
  const std::string method = m.meta.study.extra.at(0).second;
  if (method != config::to_string(config::McMethod::monte_carlo)) {
    study.emplace(config::load_mc_study_file(m.meta.study.file));
    if (study->hash != m.meta.study.hash)
      throw InputError((dirs.front() / kMetaName).string(), "study_hash",
                       "the study " + m.meta.study.file + " changed since the shards ran (hash " + study->hash +
                           ", the shards' " + m.meta.study.hash + ")");
  }
  write_file(out / "report.md", mc_report(m.meta, m.rows, out, study ? &*study : nullptr));
  std::vector<std::string> from;
  for (const fs::path& d : dirs) from.push_back(d.string());
  write_run_info(out, RunInfo{m.meta.study.program, m.meta.shard.text(), nullptr, from, m.rows.size()});
  return m.rows;
}

}  // namespace inpipe::study
