#include "inpipe/study/sweep.hpp"

#include <algorithm>

#include "files.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/study/artefact.hpp"
#include "inpipe/study/columns.hpp"
#include "run_info.hpp"
#include "sweep_report.hpp"

namespace inpipe::study {
namespace {

const char* const kFormat = "inpipe-obstacle-sweep-shard 2";
const char* const kEmbeddedStudy = "<embedded default study>";

std::string mm(double m) { return format("%.6g", m * 1000.0); }

// What a row is made from: the trial and its result (the sweep records no run errors).
struct SweepTrial {
  std::size_t index;
  const config::TrialPoint& point;
  const std::string& obstacle;
  const sim::RunResult& result;
  const std::vector<Rerun>& reruns;  // the artefact check's (artefact.hpp); empty for a pass
};

// The outcome of rerun k of the artefact check, "-" when the trial was not checked.
std::string rerun_outcome(const SweepTrial& t, std::size_t k) { return k < t.reruns.size() ? t.reruns[k].outcome : "-"; }

// The rows' columns (trials.csv adds the scenario file and the replay command). The angles are
// the maxima including the start-up transient.
const std::vector<Column<SweepTrial>>& columns() {
  static const std::vector<Column<SweepTrial>> c{
      {"trial", FieldType::integer, [](const SweepTrial& t) { return std::to_string(t.index); }},
      {"obstacle", FieldType::word, [](const SweepTrial& t) { return t.obstacle; }},
      {"height_mm", FieldType::number, [](const SweepTrial& t) { return mm(t.point.height_m); }},
      {"rescue", FieldType::word, [](const SweepTrial& t) { return config::to_string(t.point.mode); }},
      {"replicate", FieldType::integer, [](const SweepTrial& t) { return std::to_string(t.point.replicate); }},
      {"seed", FieldType::integer, [](const SweepTrial& t) { return std::to_string(t.point.seed); }},
      {"outcome", FieldType::word, [](const SweepTrial& t) { return sim::to_string(t.result.outcome); }},
      {"distance_m", FieldType::number, [](const SweepTrial& t) { return format("%.4f", t.result.distance_m); }},
      {"sim_time_s", FieldType::number, [](const SweepTrial& t) { return format("%.3f", t.result.sim_time_s); }},
      {"rescue_activations", FieldType::integer,
       [](const SweepTrial& t) { return std::to_string(t.result.rescue_activations); }},
      {"max_abs_pitch_deg", FieldType::number,
       [](const SweepTrial& t) { return format("%.3f", t.result.max_abs_pitch_deg_all); }},
      {"max_abs_yaw_deg", FieldType::number,
       [](const SweepTrial& t) { return format("%.3f", t.result.max_abs_yaw_deg_all); }},
      // The artefact check of a failure (artefact.hpp): each rerun's outcome and the verdict
      // (held, artefact; "-" for a pass or a study without the check).
      {"half_step_outcome", FieldType::word, [](const SweepTrial& t) { return rerun_outcome(t, 0); }},
      {"converged_solver_outcome", FieldType::word, [](const SweepTrial& t) { return rerun_outcome(t, 1); }},
      {"artefact_check", FieldType::word,
       [](const SweepTrial& t) {
         return t.reruns.empty() ? std::string("-") : artefact_verdict(sim::to_string(t.result.outcome), t.reruns);
       }},
      {"outcome_detail", FieldType::text, [](const SweepTrial& t) { return one_line(t.result.outcome_detail); }},
  };
  return c;
}

// Four digits, more when the study has 10,000 trials or more.
std::string trial_name(std::size_t index, std::size_t total) {
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total ? total - 1 : 0).size()));
  return format("%0*zu", width, index);
}

std::vector<std::string> scenario_files(const SweepTrials& list) {
  std::vector<std::string> f;
  for (std::size_t i = 0; i < list.points().size(); ++i) f.push_back(list.scenario_file(i));
  return f;
}

// Writes trials.csv and, when the rows hold every trial, sweep.csv and report.md.
SweepResult write_outputs(const SweepTrials& list, const Rows& rows, const fs::path& out) {
  SweepResult r;
  const std::string& columns = list.identity().columns;
  write_file(out / "trials.csv", sweep_trials_csv(columns, rows, out, scenario_files(list)));
  r.complete = rows.size() == list.points().size();
  if (!r.complete) return r;
  const SweepReport rep = write_sweep_report(list.study(), list.quick(), list.points(), rows, columns, out);
  r.sweep_csv = rep.sweep_csv;
  r.table = rep.table;
  r.no_plot = rep.no_plot;
  return r;
}

}  // namespace

SweepTrials::SweepTrials(const config::Study& study, bool quick)
    : study_(study), quick_(quick), points_(config::study_trials(study, quick)) {
  id_ = sweep_identity_template();
  id_.name = study.name;
  id_.file = study.source_file;
  id_.extra = {{"quick", quick ? "true" : "false"}};
  id_.trials = points_.size();
  id_.columns = header_text(columns());
  id_.types = column_types(columns());
  // The hash covers every trial's resolved scenario, so a changed study, base study, base scenario
  // or robot file all show.
  std::string all = std::string(kFormat) + "\n" + (study.artefact_check ? "artefact_check\n" : "");
  for (std::size_t i = 0; i < points_.size(); ++i) all += config::write_resolved_yaml(scenario(i));
  id_.hash = fnv1a64_hex(all);
}

std::string SweepTrials::scenario_file(std::size_t i) const {
  return "trials/" + trial_name(i, points_.size()) + ".yaml";
}

config::Scenario SweepTrials::scenario(std::size_t i) const { return config::trial_scenario(study_, points_.at(i)); }

std::string SweepTrials::row(std::size_t i, const config::Scenario&, const TrialRun& run) const {
  check(run.result != nullptr, "sweep: a row has its run's result");
  const config::TrialPoint& p = points_.at(i);
  return row_text(columns(), SweepTrial{i, p, study_.obstacles.at(p.obstacle).name, *run.result, run.reruns});
}

StudyIdentity sweep_identity_template() {
  StudyIdentity id;
  id.format = kFormat;
  id.program = "obstacle_sweep";
  id.extra = {{"quick", ""}};
  return id;
}

SweepResult run_sweep(const config::Study& study, bool quick, const RunOptions& opt) {
  const SweepTrials list(study, quick);
  make_directory(opt.out);
  const DirLock lock(opt.out, DirLock::Mode::exclusive, "--out", list.identity().program);
  RunOptions locked = opt;
  locked.lock = &lock;
  RunSummary run = run_shard(list, locked);
  SweepResult r = write_outputs(list, run.rows, opt.out);
  write_run_info(opt.out, RunInfo{list.identity().program, opt.shard.text(), &run, {}, run.rows.size()});
  if (r.complete && opt.shard.count == 1) remove_store(opt.out);
  r.run = std::move(run);
  return r;
}

SweepResult merge_sweep(const std::vector<fs::path>& dirs, const fs::path& out) {
  const Merged m = merge_shards(dirs, out, sweep_identity_template());
  const StudyIdentity& id = m.meta.study;
  const fs::path meta_file = dirs.front() / kMetaName;
  const std::string quick = id.extra.at(0).second;
  if (quick != "true" && quick != "false") throw InputError(meta_file.string(), "quick", "must be true or false");
  const config::Study study = id.file == kEmbeddedStudy ? config::default_study() : config::load_study_file(id.file);
  const SweepTrials list(study, quick == "true");
  if (!list.identity().same_study(id))
    throw InputError(meta_file.string(), "study_hash",
                     "the study " + id.file + " now gives other trials (hash " + list.identity().hash + ", " +
                         std::to_string(list.identity().trials) + " trials) than the shards ran (hash " + id.hash +
                         ", " + std::to_string(id.trials) + " trials): it changed since");
  make_directory(out / "trials");
  copy_scenarios(m, out, [&](std::size_t i) { return list.scenario_file(i); });
  SweepResult r = write_outputs(list, m.rows, out);
  std::vector<std::string> from;
  for (const fs::path& d : dirs) from.push_back(d.string());
  write_run_info(out, RunInfo{id.program, m.meta.shard.text(), nullptr, from, m.rows.size()});
  return r;
}

}  // namespace inpipe::study
