// The design study's driver: stage 1 (a deterministic batch through the runner), stage 2 (NLopt),
// the trial cache, shards and merge. The outputs are written by report.cpp.
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>

#include "evaluate.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/design/design_study.hpp"
#include "inpipe/stats/sobol_sequence.hpp"
#include "report.hpp"

namespace inpipe::design {
namespace {

// The design's values rounded to each parameter's resolution (from the lower bound) and kept in
// the bounds.
std::vector<double> rounded(const config::DesignStudy& st, std::vector<double> v) {
  for (std::size_t j = 0; j < v.size(); ++j) {
    const config::DesignParameter& p = st.parameters[j];
    const double steps = std::round((v[j] - p.lower) / p.resolution);
    v[j] = std::min(p.upper, std::max(p.lower, p.lower + steps * p.resolution));
    // Print-stable: the shortest decimal of the value at 12 significant figures.
    v[j] = std::strtod(format("%.12g", v[j]).c_str(), nullptr);
  }
  return v;
}

std::string values_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + format("%.17g", x);
  return s;
}

bool inside(const config::DesignStudy& st, const std::vector<double>& v) {
  for (std::size_t j = 0; j < v.size(); ++j)
    if (!(v[j] >= st.parameters[j].lower && v[j] <= st.parameters[j].upper)) return false;
  return true;
}

// Stage 1's designs: the base robot's (inside the bounds), the study's own, then Sobol points.
std::vector<std::pair<std::string, std::vector<double>>> initial_designs(const config::DesignStudy& st, bool quick) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  std::vector<double> base;
  for (const config::DesignParameter& p : st.parameters) base.push_back(p.base);
  if (inside(st, base)) out.push_back({"base", rounded(st, base)});
  for (const std::vector<double>& d : st.designs) out.push_back({"given", rounded(st, d)});
  const int n = quick ? st.search.quick_initial_points : st.search.initial_points;
  for (int i = 1; i <= n; ++i) {
    std::vector<double> v;
    for (std::size_t j = 0; j < st.parameters.size(); ++j) {
      const double u = stats::sobol_unit(static_cast<std::uint64_t>(i), static_cast<int>(j) + 1, 0);
      v.push_back(st.parameters[j].lower + u * (st.parameters[j].upper - st.parameters[j].lower));
    }
    out.push_back({"sobol", rounded(st, v)});
  }
  return out;
}

class Study {
 public:
  Study(const config::DesignStudy& st, const DesignStudyOptions& opt)
      : st_(st), opt_(opt), cases_(make_cases(st, opt.quick)) {
    if (cases_.empty() && !opt.statics_only) throw InputError(st.source_file, "objective", "the objective gives no trials");
  }

  // Adds the design (or finds it in the cache); returns its index.
  std::size_t add(const std::string& stage, const std::vector<double>& values) {
    const std::string key = values_text(values);
    const auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    DesignRecord d;
    d.index = designs_.size();
    d.stage = stage;
    d.values = values;
    d.name = st_.name + "_" + std::to_string(d.index);
    d.robot = designed_robot(st_, values, d.name, std::filesystem::path(st_.base_robot_file).filename().string(),
                             "design study " + st_.name + ", design " + std::to_string(d.index));
    d.statics = evaluate_statics(st_, d.robot.robot, cases_, !opt_.statics_only);
    designs_.push_back(std::move(d));
    cache_[key] = designs_.back().index;
    return designs_.back().index;
  }

  // Runs the trials of the designs `ids` (the feasible ones) as one batch in dir.
  void run_batch(const std::vector<std::size_t>& ids, const std::string& batch, const fs::path& dir, const study::Shard& shard) {
    std::vector<std::size_t> run;
    std::vector<robot::RobotParams> robots;
    std::string text;
    for (std::size_t k : ids)
      if (designs_[k].statics.feasible() && !designs_[k].simulated) {
        run.push_back(k);
        robots.push_back(designs_[k].robot.robot);
        text += std::to_string(k) + " " + values_text(designs_[k].values) + "\n";
      }
    if (run.empty() || opt_.statics_only) return;
    const DesignTrials list(st_, cases_, run, robots, batch, text, opt_.quick);
    study::RunOptions ro;
    ro.out = dir;
    ro.threads = opt_.threads;
    ro.shard = shard;
    ro.progress = opt_.progress;
    const study::RunSummary s = study::run_shard(list, ro);
    ran_ += s.ran;
    resumed_ += s.resumed;
    if (shard.count > 1) return;
    const std::string rel = fs::relative(dir, opt_.out).string();
    for (std::size_t j = 0; j < run.size(); ++j) {
      DesignRecord& d = designs_[run[j]];
      d.results = list.results(j, s.rows, rel);
      d.simulated = true;
    }
  }

  const std::vector<Case>& cases() const { return cases_; }
  std::vector<DesignRecord>& designs() { return designs_; }
  double score(std::size_t k) const { return score_of(st_, designs_[k].statics, designs_[k].results); }
  std::size_t ran() const { return ran_; }
  std::size_t resumed() const { return resumed_; }

 private:
  const config::DesignStudy& st_;
  const DesignStudyOptions& opt_;
  std::vector<Case> cases_;
  std::vector<DesignRecord> designs_;
  std::map<std::string, std::size_t> cache_;
  std::size_t ran_ = 0, resumed_ = 0;
};

// Stage 1: every initial design in one runner list (threads and shards spread it).
std::vector<std::size_t> stage_one(const config::DesignStudy& st, Study& s, const DesignStudyOptions& opt) {
  std::vector<std::size_t> ids;
  for (const auto& [stage, values] : initial_designs(st, opt.quick)) ids.push_back(s.add(stage, values));
  s.run_batch(ids, "initial", opt.out / "initial", opt.shard);
  return ids;
}

struct LocalState {
  const config::DesignStudy* st = nullptr;
  Study* s = nullptr;
  const DesignStudyOptions* opt = nullptr;
  int evaluations = 0;
  std::exception_ptr error;
  nlopt_opt handle = nullptr;
};

double local_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  LocalState& ls = *static_cast<LocalState*>(data);
  try {
    std::vector<double> v;
    for (unsigned j = 0; j < n; ++j) {
      const config::DesignParameter& p = ls.st->parameters[j];
      v.push_back(p.lower + std::min(1.0, std::max(0.0, x[j])) * (p.upper - p.lower));
    }
    const std::size_t before = ls.s->designs().size();
    const std::size_t k = ls.s->add("local", rounded(*ls.st, v));
    if (ls.s->designs().size() > before)
      ls.s->run_batch({k}, format("local_%04zu", k), ls.opt->out / "local" / format("%04zu", k), study::Shard{});
    ++ls.evaluations;
    return ls.s->score(k);
  } catch (...) {
    ls.error = std::current_exception();
    nlopt_force_stop(ls.handle);
    return 0.0;
  }
}

nlopt_algorithm algorithm_of(const std::string& name) {
  if (name == "LN_SBPLX") return NLOPT_LN_SBPLX;
  if (name == "LN_NELDERMEAD") return NLOPT_LN_NELDERMEAD;
  if (name == "LN_COBYLA") return NLOPT_LN_COBYLA;
  if (name == "LN_BOBYQA") return NLOPT_LN_BOBYQA;
  return NLOPT_GN_DIRECT_L;
}

// Stage 2: NLopt from the best stage-1 design; returns NLopt's result code's text.
std::string stage_two(const config::DesignStudy& st, Study& s, const DesignStudyOptions& opt, std::size_t start) {
  const int budget = opt.quick ? st.search.quick_local_evaluations : st.search.local_evaluations;
  if (budget <= 0) return "not run (no local evaluations)";
  const unsigned n = static_cast<unsigned>(st.parameters.size());
  LocalState ls;
  ls.st = &st;
  ls.s = &s;
  ls.opt = &opt;
  ls.handle = nlopt_create(algorithm_of(st.search.local_algorithm), n);
  std::vector<double> lo(n, 0.0), hi(n, 1.0), step(n, st.search.local_initial_step), x(n);
  for (unsigned j = 0; j < n; ++j) {
    const config::DesignParameter& p = st.parameters[j];
    x[j] = (s.designs()[start].values[j] - p.lower) / (p.upper - p.lower);
  }
  nlopt_set_lower_bounds(ls.handle, lo.data());
  nlopt_set_upper_bounds(ls.handle, hi.data());
  nlopt_set_initial_step(ls.handle, step.data());
  nlopt_set_max_objective(ls.handle, local_objective, &ls);
  nlopt_set_maxeval(ls.handle, budget);
  double best = 0.0;
  const nlopt_result r = nlopt_optimize(ls.handle, x.data(), &best);
  nlopt_destroy(ls.handle);
  if (ls.error) std::rethrow_exception(ls.error);
  const char* names[] = {"failure", "invalid arguments", "out of memory", "roundoff limited", "forced stop"};
  const std::string text = r < 0 ? names[-r - 1]
                           : r == NLOPT_MAXEVAL_REACHED ? "evaluation budget reached"
                           : r == NLOPT_SUCCESS ? "success"
                                                : "converged (tolerance reached)";
  return text + ", " + std::to_string(ls.evaluations) + " evaluations";
}

// The least change (--statics-only): for every subset of one and of two parameters, the others at
// the base robot's values, a grid over the subset's box (201 points for one, 31 x 31 for two, each
// rounded to the resolution); per subset the feasible grid design nearest the base (the summed
// normalised distance). Geometry only: the start-stance check of the trials is not run.
std::string least_change(const config::DesignStudy& st, const std::vector<Case>& cases, std::string& csv) {
  const std::size_t d = st.parameters.size();
  std::vector<double> base;
  for (const config::DesignParameter& p : st.parameters) base.push_back(p.base);
  std::ostringstream md, out;
  out << "subset,feasible_points,grid_points";
  for (const config::DesignParameter& p : st.parameters) out << "," << csv_field(p.key + " [" + p.unit + "]");
  out << ",distance\n";
  md << "| parameters varied | feasible grid points | nearest feasible design | distance |\n|---|---|---|---|\n";
  std::vector<std::vector<std::size_t>> subsets;
  for (std::size_t a = 0; a < d; ++a) subsets.push_back({a});
  for (std::size_t a = 0; a < d; ++a)
    for (std::size_t b = a + 1; b < d; ++b) subsets.push_back({a, b});
  for (const std::vector<std::size_t>& sub : subsets) {
    const int n = sub.size() == 1 ? 201 : 31;
    const int total = sub.size() == 1 ? n : n * n;
    int feasible = 0;
    double best = -1.0;
    std::vector<double> best_v;
    for (int g = 0; g < total; ++g) {
      std::vector<double> v = base;
      for (std::size_t q = 0; q < sub.size(); ++q) {
        const config::DesignParameter& p = st.parameters[sub[q]];
        const int idx = q == 0 ? g % n : g / n;
        v[sub[q]] = p.lower + (p.upper - p.lower) * idx / (n - 1.0);
      }
      v = rounded(st, v);
      const Statics s = evaluate_statics(st, designed_robot(st, v, st.name + "_grid", std::filesystem::path(st.base_robot_file).filename().string(), "grid").robot, cases, false);
      if (!s.feasible()) continue;
      ++feasible;
      double dist = 0.0;
      for (std::size_t j = 0; j < d; ++j) dist += std::abs(v[j] - base[j]) / (st.parameters[j].upper - st.parameters[j].lower);
      if (best < 0 || dist < best) best = dist, best_v = v;
    }
    std::string names, design = "-";
    for (std::size_t q : sub) names += (names.empty() ? "" : " + ") + st.parameters[q].key;
    if (best >= 0) {
      design.clear();
      for (std::size_t q : sub) design += (design.empty() ? "" : ", ") + st.parameters[q].key + " = " + format("%.6g", best_v[q]) + " " + st.parameters[q].unit;
    }
    md << "| " << names << " | " << feasible << " of " << total << " | " << design << " | " << (best >= 0 ? format("%.4g", best) : "-") << " |\n";
    out << csv_field(names) << "," << feasible << "," << total;
    for (std::size_t j = 0; j < d; ++j) out << "," << (best >= 0 ? format("%.6g", best_v[j]) : "nan");
    out << "," << (best >= 0 ? format("%.6g", best) : "nan") << "\n";
  }
  csv = out.str();
  return md.str();
}

void finish(const config::DesignStudy& st, const DesignStudyOptions& opt) {
  Study s(st, opt);
  const std::vector<std::size_t> initial = stage_one(st, s, opt);
  std::size_t best = initial.front();
  for (std::size_t k : initial)
    if (s.score(k) > s.score(best)) best = k;
  const std::string local = opt.statics_only ? "not run (--statics-only)" : stage_two(st, s, opt, best);
  std::string least_md, least_csv;
  if (opt.statics_only) {
    least_md = least_change(st, s.cases(), least_csv);
    write_text_file(opt.out / "least_change.csv", least_csv);
  }
  write_outputs(st, opt, s.cases(), s.designs(), local, s.ran(), s.resumed(), least_md);
}

}  // namespace

void run_design_study(const config::DesignStudy& study, const DesignStudyOptions& opt) {
  make_directory(opt.out);
  if (opt.shard.count > 1) {
    Study s(study, opt);
    stage_one(study, s, opt);
    return;
  }
  finish(study, opt);
}

void merge_design_study(const config::DesignStudy& study, const std::vector<fs::path>& shards,
                        const DesignStudyOptions& opt) {
  // The stage-1 identity of the study, for the merge's checks.
  Study s(study, opt);
  std::vector<fs::path> dirs;
  for (const fs::path& d : shards) dirs.push_back(d / "initial");
  std::vector<std::size_t> ids;
  for (const auto& [stage, values] : initial_designs(study, opt.quick)) ids.push_back(s.add(stage, values));
  std::vector<std::size_t> run;
  std::vector<robot::RobotParams> robots;
  std::string text;
  for (std::size_t k : ids)
    if (s.designs()[k].statics.feasible()) {
      run.push_back(k);
      robots.push_back(s.designs()[k].robot.robot);
      text += std::to_string(k) + " " + values_text(s.designs()[k].values) + "\n";
    }
  const DesignTrials list(study, s.cases(), run, robots, "initial", text, opt.quick);
  {
    study::Merged m = study::merge_shards(dirs, opt.out / "initial", list.identity());
    study::copy_scenarios(m, opt.out / "initial", [&](std::size_t i) { return list.scenario_file(i); });
    study::write_store(opt.out / "initial", m.meta, m.rows);
  }
  finish(study, opt);
}

}  // namespace inpipe::design
