#include "evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "inpipe/config/robot_design.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/design/statics.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/stats/rates.hpp"
#include "inpipe/study/columns.hpp"

namespace inpipe::design {
namespace {

using config::ConstraintKind;

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

double parameter_value(const config::DesignStudy& st, const robot::RobotParams& r, const std::string& key) {
  for (const config::DesignParameter& p : st.parameters)
    if (p.key == key)
      return config::robot_key_si(r, key, st.source_file, "parameters") /
             config::robot_key_to_si(key, 1.0, p.unit, st.source_file, "parameters");
  throw std::logic_error("design: parameter_max names a parameter the loader checked");
}

// A constraint's value (<= 0 holds) and its normalising scale.
std::pair<double, double> constraint(const config::DesignStudy& st, const config::DesignConstraint& c,
                                     const robot::RobotParams& r) {
  switch (c.kind) {
    case ConstraintKind::bore_span: {
      const BoreSpan span = v_stance_span(r, c.module);
      const auto [lo, hi] = std::minmax_element(c.diameters_m.begin(), c.diameters_m.end());
      return {1000.0 * std::max(span.min_diameter_m - *lo, *hi - span.max_diameter_m), 1000.0 * *hi};
    }
    case ConstraintKind::enters_bore:
      return {1000.0 * (folded_reach_m(r, c.module) - 0.5 * c.diameters_m.front()), 500.0 * c.diameters_m.front()};
    case ConstraintKind::wheel_torque:
      return {steady_wheel_torque_Nm(r, c.speed_mps) - r.wheel_motor.max_continuous_torque_Nm,
              r.wheel_motor.max_continuous_torque_Nm};
    case ConstraintKind::rescue_capacity:
      return {max_spring_moment_Nm(r) - r.rescue_motor.stall_torque_Nm, r.rescue_motor.stall_torque_Nm};
    case ConstraintKind::mass_budget: return {total_mass_kg(r) - c.limit, c.limit};
    case ConstraintKind::length_budget: return {1000.0 * (r.body_length_m - c.limit), 1000.0 * c.limit};
    case ConstraintKind::parameter_max:
      return {parameter_value(st, r, c.parameter) - c.limit, std::max(1e-12, std::abs(c.limit))};
  }
  return {0.0, 1.0};
}

}  // namespace

std::string constraint_unit(const config::DesignConstraint& c) {
  switch (c.kind) {
    case ConstraintKind::bore_span:
    case ConstraintKind::enters_bore:
    case ConstraintKind::length_budget: return "mm";
    case ConstraintKind::wheel_torque:
    case ConstraintKind::rescue_capacity: return "N m";
    case ConstraintKind::mass_budget: return "kg";
    case ConstraintKind::parameter_max: return "parameter's unit";
  }
  return "";
}

std::vector<Case> make_cases(const config::DesignStudy& st, bool quick) {
  std::vector<Case> out;
  const config::DesignObjective& o = st.objective;
  if (!o.sweep_file.empty()) {
    for (const config::TrialPoint& p : config::study_trials(o.sweep, quick)) {
      Case c;
      c.sweep = true;
      c.name = o.sweep.obstacles.at(p.obstacle).name;
      c.height_mm = p.height_m * 1000.0;
      const std::vector<double>& hs = quick ? o.sweep.obstacles[p.obstacle].quick_heights_m : o.sweep.obstacles[p.obstacle].heights_m;
      c.height_index = static_cast<std::size_t>(std::find(hs.begin(), hs.end(), p.height_m) - hs.begin());
      c.mode = config::to_string(p.mode);
      c.seed = p.seed;
      c.scenario = config::trial_scenario(o.sweep, p);
      out.push_back(std::move(c));
    }
  }
  for (std::size_t f = 0; f < o.scenarios.size(); ++f)
    for (std::uint64_t seed : quick ? o.quick_scenario_seeds : o.scenario_seeds) {
      Case c;
      c.name = stem(o.scenario_files[f]);
      c.mode = config::to_string(o.scenarios[f].rescue.mode);
      c.seed = seed;
      c.scenario = o.scenarios[f];
      c.scenario.sim.seed = seed;
      out.push_back(std::move(c));
    }
  return out;
}

DesignedRobot designed_robot(const config::DesignStudy& st, const std::vector<double>& values, const std::string& name,
                             const std::string& base_ref, const std::string& note) {
  std::vector<config::RobotOverride> ov;
  for (std::size_t j = 0; j < st.parameters.size(); ++j) ov.push_back({st.parameters[j].key, values.at(j), st.parameters[j].unit});
  DesignedRobot d;
  d.yaml = config::designed_robot_yaml(st.base_robot, base_ref, name, ov, note, "");
  const std::filesystem::path at = std::filesystem::path(st.base_robot_file).parent_path() / (name + ".yaml");
  d.robot = config::load_robot_text(d.yaml, at.string());
  return d;
}

Statics evaluate_statics(const config::DesignStudy& st, const robot::RobotParams& r, const std::vector<Case>& cases,
                         bool check_stance) {
  Statics s;
  try {
    for (const config::DesignConstraint& c : st.constraints) {
      const auto [v, scale] = constraint(st, c, r);
      s.values.push_back(v);
      if (v > 0) s.violation += v / scale;
    }
    s.wall_press_N = upper_wall_press_N(r, st.objective.press_module, st.objective.press_diameter_m);
  } catch (const std::invalid_argument& e) {
    // A robot file the loader accepts whose spring geometry cannot realise its stops (e.g.
    // theta_min below atan(t/a), eq. 3): no arm angle exists, so the design is infeasible.
    s.values.assign(st.constraints.size(), std::nan(""));
    s.wall_press_N = std::nan("");
    s.start_stance = 1.0;
    s.stance_problem = std::string("spring geometry: ") + e.what();
    s.violation += 1.0;
    return s;
  }
  if (s.violation > 0 || !check_stance) return s;
  // The start of each distinct case pipe must have a V stance for some module (sim's own check,
  // which refuses the scenario otherwise): built once per scenario file and once for the sweep.
  std::vector<std::string> seen;
  for (const Case& c : cases) {
    const std::string key = c.sweep ? "sweep" : c.name;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    config::Scenario sc = c.scenario;
    sc.robot = r;
    try {
      (void)sim::build_assets(sc);
    } catch (const InputError& e) {
      s.start_stance = 1.0;
      s.stance_problem = c.name + ": " + e.detail();
      s.violation += 1.0;
      return s;
    }
  }
  return s;
}

double score_of(const config::DesignStudy& st, const Statics& s, const Results& r) {
  if (!s.feasible()) return -1000.0 - s.violation;
  double score = 1000.0 * r.scenarios_passed;
  if (!r.max_height_mm.empty())
    score += r.max_height_mm.front() + static_cast<double>(r.sweep_passed) / (r.sweep_trials + 1.0);
  (void)st;
  return score;
}

// ---- the batch's trial list ----

namespace {
struct RowView {
  std::size_t index, design;
  const Case* c;
  std::string outcome;
  double energy;
};
const std::vector<study::Column<RowView>>& row_columns() {
  using study::FieldType;
  static const std::vector<study::Column<RowView>> cols{
      {"trial", FieldType::integer, [](const RowView& v) { return std::to_string(v.index); }},
      {"design", FieldType::integer, [](const RowView& v) { return std::to_string(v.design); }},
      {"case", FieldType::word, [](const RowView& v) { return v.c->name; }},
      {"height_mm", FieldType::number, [](const RowView& v) { return format("%.6g", v.c->height_mm); }},
      {"mode", FieldType::word, [](const RowView& v) { return v.c->mode; }},
      {"seed", FieldType::integer, [](const RowView& v) { return std::to_string(v.c->seed); }},
      {"outcome", FieldType::word, [](const RowView& v) { return v.outcome; }},
      {"energy_J_per_m", FieldType::number, [](const RowView& v) { return format("%.6g", v.energy); }},
  };
  return cols;
}
}  // namespace

DesignTrials::DesignTrials(const config::DesignStudy& st, const std::vector<Case>& cases, std::vector<std::size_t> design_ids,
                           std::vector<robot::RobotParams> robots, const std::string& batch,
                           const std::string& designs_text, bool quick)
    : st_(st), cases_(cases), ids_(std::move(design_ids)), robots_(std::move(robots)) {
  id_.format = "inpipe-design-study-batch 1";
  id_.program = "design_study";
  id_.name = st.name + "_" + batch;
  id_.file = st.source_file;
  id_.hash = fnv1a64_hex(st.hash + "\n" + designs_text + (quick ? "\nquick" : ""));
  id_.extra = {{"batch", batch}, {"quick", quick ? "true" : "false"}};
  id_.trials = ids_.size() * cases_.size();
  id_.columns = study::header_text(row_columns());
  id_.types = study::column_types(row_columns());
}

std::string DesignTrials::scenario_file(std::size_t i) const { return format("trials/%06zu.yaml", i); }

config::Scenario DesignTrials::scenario(std::size_t i) const {
  const std::size_t k = i / cases_.size();
  config::Scenario sc = cases_.at(i % cases_.size()).scenario;
  sc.robot = robots_.at(k);
  sc.robot_file = st_.name + "_design_" + std::to_string(ids_[k]);
  sc.name = sc.name + "_design_" + std::to_string(ids_[k]);
  return sc;
}

std::string DesignTrials::row(std::size_t i, const config::Scenario& sc, const study::TrialRun& run) const {
  RowView v{i, ids_.at(i / cases_.size()), &cases_.at(i % cases_.size()), "error", std::nan("")};
  if (run.result) {
    v.outcome = sim::to_string(run.result->outcome);
    double torque = 0.0;
    for (double t : run.result->mean_wheel_torque_Nm) torque += std::abs(t);
    v.energy = torque / sc.robot.wheel_radius_m;  // sum tau_i omega_i / v = sum tau_i / r_w [J/m]
  }
  return study::row_text(row_columns(), v);
}

Results DesignTrials::results(std::size_t k, const study::Rows& rows, const std::string& dir) const {
  Results r;
  const study::Table t = study::make_table(id_.columns, rows);
  if (!st_.objective.sweep_file.empty())
    for (config::RescueMode m : st_.objective.sweep.modes) r.modes.push_back(config::to_string(m));
  double energy = 0.0;
  int energy_n = 0;
  std::size_t row = 0;
  for (const auto& [i, text] : rows) {
    const std::size_t idx = row++;
    if (i / cases_.size() != k) continue;
    const Case& c = cases_.at(i % cases_.size());
    const bool passed = t.rows[idx][t.col("outcome")] == "passed";
    r.trial_files.push_back(dir + "/" + scenario_file(i));
    if (c.sweep) {
      ++r.sweep_trials;
      r.sweep_passed += passed;
      auto& n = r.counts[{c.mode, c.height_index}];
      n.first += passed;
      ++n.second;
    } else {
      ++r.scenario_trials;
      r.scenarios_passed += passed;
    }
    const double e = std::strtod(t.rows[idx][t.col("energy_J_per_m")].c_str(), nullptr);
    if (passed && std::isfinite(e)) energy += e, ++energy_n;
  }
  if (energy_n) r.energy_J_per_m = energy / energy_n;
  if (!st_.objective.sweep_file.empty()) {
    const config::StudyObstacle& ob = st_.objective.sweep.obstacles.front();
    const bool quick = id_.extra.back().second == "true";
    const std::vector<double>& hs = quick ? ob.quick_heights_m : ob.heights_m;
    for (const std::string& mode : r.modes) {
      double best = 0.0;
      for (std::size_t h = 0; h < hs.size(); ++h) {
        const auto it = r.counts.find({mode, h});
        if (it == r.counts.end()) break;
        if (stats::wilson_interval(it->second.first, it->second.second).low < st_.objective.wilson_level) break;
        best = hs[h] * 1000.0;
      }
      r.max_height_mm.push_back(best);
    }
  }
  return r;
}

}  // namespace inpipe::design
