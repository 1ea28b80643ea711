#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "inpipe/analysis/plot.hpp"
#include "inpipe/config/robot_design.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"

namespace inpipe::design {

void make_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "--out", "cannot create the directory: " + ec.message());
}

void write_text_file(const std::filesystem::path& p, const std::string& text) {
  make_directory(p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path());
  const std::filesystem::path tmp = p.string() + ".part";
  {
    std::ofstream o(tmp, std::ios::binary);
    o << text;
    if (!o) throw InputError(p.string(), "--out", "cannot write the file");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, p, ec);
  if (ec) throw InputError(p.string(), "--out", "cannot write the file: " + ec.message());
}

namespace {

std::string num(double x) { return std::isfinite(x) ? format("%.6g", x) : "nan"; }

// The first objective as a number (the Pareto front's y): the sweep's height for the first
// rescue mode, else the scenarios passed.
double primary(const config::DesignStudy& st, const DesignRecord& d) {
  if (!st.objective.sweep_file.empty()) return d.results.max_height_mm.empty() ? 0.0 : d.results.max_height_mm.front();
  return d.results.scenarios_passed;
}
std::string primary_name(const config::DesignStudy& st) {
  return st.objective.sweep_file.empty() ? "scenarios passed"
                                         : "largest " + st.objective.obstacle + " height [mm] (rescue " +
                                               config::to_string(st.objective.sweep.modes.front()) + ")";
}
double score(const config::DesignStudy& st, const DesignRecord& d) { return score_of(st, d.statics, d.results); }

std::string designs_csv(const config::DesignStudy& st, const std::vector<DesignRecord>& designs) {
  std::ostringstream o;
  o << "design,stage";
  for (const config::DesignParameter& p : st.parameters) o << "," << csv_field(p.key + " [" + p.unit + "]");
  o << ",feasible";
  for (const config::DesignConstraint& c : st.constraints) {
    std::string unit = constraint_unit(c);
    for (const config::DesignParameter& p : st.parameters)
      if (c.kind == config::ConstraintKind::parameter_max && p.key == c.parameter) unit = p.unit;
    o << "," << csv_field(c.name + " [" + unit + "]");
  }
  o << ",start_stance";
  if (!st.objective.sweep_file.empty())
    for (config::RescueMode m : st.objective.sweep.modes) o << ",max_height_mm_" << config::to_string(m);
  o << ",sweep_passed,sweep_trials,scenarios_passed,scenario_trials,wall_press_N,energy_J_per_m,score\n";
  for (const DesignRecord& d : designs) {
    o << d.index << "," << d.stage;
    for (double v : d.values) o << "," << num(v);
    o << "," << (d.statics.feasible() ? "yes" : "no");
    for (double v : d.statics.values) o << "," << num(v);
    o << "," << num(d.statics.start_stance);
    if (!st.objective.sweep_file.empty())
      for (std::size_t m = 0; m < st.objective.sweep.modes.size(); ++m)
        o << "," << (d.simulated ? num(d.results.max_height_mm.at(m)) : "nan");
    o << "," << d.results.sweep_passed << "," << d.results.sweep_trials << "," << d.results.scenarios_passed << ","
      << d.results.scenario_trials << "," << num(d.statics.wall_press_N) << "," << num(d.results.energy_J_per_m) << ","
      << num(score(st, d)) << "\n";
  }
  return o.str();
}

// Feasible simulated designs that no other such design dominates (primary higher or equal and wall
// press lower or equal, one strictly), in index order.
std::vector<std::size_t> pareto_front(const config::DesignStudy& st, const std::vector<DesignRecord>& designs) {
  std::vector<std::size_t> front;
  for (const DesignRecord& a : designs) {
    if (!a.simulated) continue;
    bool dominated = false;
    for (const DesignRecord& b : designs) {
      if (!b.simulated || b.index == a.index) continue;
      const bool ge = primary(st, b) >= primary(st, a) && b.statics.wall_press_N <= a.statics.wall_press_N;
      const bool strict = primary(st, b) > primary(st, a) || b.statics.wall_press_N < a.statics.wall_press_N;
      if (ge && strict) dominated = true;
    }
    if (!dominated) front.push_back(a.index);
  }
  return front;
}

// The best design: the highest score, then the lower wall press, then the lower index.
std::size_t best_design(const config::DesignStudy& st, const std::vector<DesignRecord>& designs) {
  std::size_t best = 0;
  for (const DesignRecord& d : designs) {
    const DesignRecord& b = designs[best];
    if (score(st, d) > score(st, b) || (score(st, d) == score(st, b) && d.statics.wall_press_N < b.statics.wall_press_N))
      best = d.index;
  }
  return best;
}

std::string design_line(const config::DesignStudy& st, const DesignRecord& d) {
  std::string s;
  for (std::size_t j = 0; j < st.parameters.size(); ++j)
    s += (j ? ", " : "") + st.parameters[j].key + " = " + num(d.values[j]) + " " + st.parameters[j].unit;
  return s;
}

std::string result_line(const config::DesignStudy& st, const DesignRecord& d) {
  std::string s;
  if (!st.objective.sweep_file.empty())
    for (std::size_t m = 0; m < d.results.modes.size(); ++m)
      s += "largest " + st.objective.obstacle + " height with Wilson lower bound >= " + num(st.objective.wilson_level) +
           " (rescue " + d.results.modes[m] + "): " + num(d.results.max_height_mm[m]) + " mm; ";
  if (!st.objective.sweep_file.empty())
    s += "sweep trials passed " + std::to_string(d.results.sweep_passed) + "/" + std::to_string(d.results.sweep_trials) + "; ";
  if (!st.objective.scenarios.empty())
    s += "scenario trials passed " + std::to_string(d.results.scenarios_passed) + "/" +
         std::to_string(d.results.scenario_trials) + "; ";
  s += "upper wheel's wall press " + num(d.statics.wall_press_N) + " N";
  return s;
}

// The robot files of the reported designs; returns their paths as written (relative to the
// current directory when robots_dir is).
std::vector<std::string> write_robots(const config::DesignStudy& st, const DesignStudyOptions& opt,
                                      const std::vector<DesignRecord>& designs, const std::vector<std::size_t>& reported) {
  const std::filesystem::path dir = opt.robots_dir.empty() ? opt.out / "robots" : opt.robots_dir;
  make_directory(dir);
  std::error_code ec;
  const std::string base =
      std::filesystem::relative(std::filesystem::absolute(st.base_robot_file), std::filesystem::absolute(dir), ec).string();
  std::vector<std::string> files;
  for (std::size_t k : reported) {
    const DesignRecord& d = designs[k];
    // The base design is the base robot itself: no file that would mark its values `designed`.
    if (d.stage == "base") {
      files.push_back("the base robot, " + std::filesystem::path(st.base_robot_file).filename().string());
      continue;
    }
    std::vector<config::RobotOverride> ov;
    for (std::size_t j = 0; j < st.parameters.size(); ++j) ov.push_back({st.parameters[j].key, d.values[j], st.parameters[j].unit});
    const std::string header =
        "Designed by the design study " + st.name + " (" + std::filesystem::path(st.source_file).filename().string() +
        "), design " + std::to_string(k) + (opt.quick ? " (--quick)" : "") + ".\nResult: " + result_line(st, d) +
        ".\nEvery value below is source designed: chosen by the study, not the paper's; the rest is the base robot's.\n"
        "Replay: " + opt.command + "  (its designs.csv row " + std::to_string(k) + "; the trials' resolved scenarios,\n"
        "with this robot inline, are " + (d.results.trial_files.empty() ? std::string("-") : d.results.trial_files.front()) +
        " and the following files there; `inpipe run FILE` runs one).";
    const std::string text = config::designed_robot_yaml(st.base_robot, base, d.name, ov,
                                                         "design study " + st.name + ", design " + std::to_string(k), header);
    const std::filesystem::path file = dir / (d.name + ".yaml");
    write_text_file(file, text);
    // As the report names it: relative to the study directory, or as --robots gave it.
    files.push_back(opt.robots_dir.empty() ? "robots/" + d.name + ".yaml" : file.string());
  }
  return files;
}

void write_plot(const config::DesignStudy& st, const DesignStudyOptions& opt, const std::vector<DesignRecord>& designs,
                const std::vector<std::size_t>& front) {
  const std::filesystem::path dir = opt.out / "plots";
  make_directory(dir);
  std::ostringstream dat;
  dat << "# wall_press_N primary design (all simulated designs, then the Pareto front)\n";
  for (const DesignRecord& d : designs)
    if (d.simulated) dat << num(d.statics.wall_press_N) << " " << num(primary(st, d)) << " " << d.index << "\n";
  dat << "\n\n";
  std::vector<std::size_t> sorted = front;
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) {
    return designs[a].statics.wall_press_N < designs[b].statics.wall_press_N;
  });
  for (std::size_t k : sorted) dat << num(designs[k].statics.wall_press_N) << " " << num(primary(st, designs[k])) << " " << k << "\n";
  analysis::write_plot_file(dir.string(), "pareto.dat", dat.str());
  std::ostringstream gp;
  const std::string body =
      "set grid\nset key left top\nset title '" + st.name + ": designs and their Pareto front' noenhanced\n"
      "set xlabel 'upper wheel wall press in the V stance [N] (minimised)'\nset ylabel '" + primary_name(st) +
      " (maximised)' noenhanced\nplot 'pareto.dat' index 0 using 1:2 with points pt 7 lc rgb '#7f8c8d' title 'designs', \\\n"
      "  'pareto.dat' index 1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#c0392b' title 'Pareto front', \\\n"
      "  'pareto.dat' index 1 using 1:2:3 with labels offset 1,1 notitle\n";
  gp << "set terminal pngcairo size 900,560\nset output 'pareto.png'\n" << body
     << "set terminal svg size 900,560\nset output 'pareto.svg'\nreplot\n";
  analysis::run_gnuplot(dir.string(), "pareto.gp", gp.str(), {"pareto.png"});
}

// The feasible design with the fewest parameters changed from the base robot's values (off by more
// than their resolution), then the least normalised distance sum |value - base| / (upper - lower).
struct Nearest {
  std::ptrdiff_t index = -1;
  int changed = 0;
  double distance = 0.0;
};
Nearest nearest_feasible(const config::DesignStudy& st, const std::vector<DesignRecord>& designs) {
  Nearest n;
  for (const DesignRecord& d : designs) {
    if (!d.statics.feasible()) continue;
    double dist = 0.0;
    int changed = 0;
    for (std::size_t j = 0; j < st.parameters.size(); ++j) {
      const config::DesignParameter& p = st.parameters[j];
      dist += std::abs(d.values[j] - p.base) / (p.upper - p.lower);
      changed += std::abs(d.values[j] - p.base) > p.resolution;
    }
    if (n.index < 0 || changed < n.changed || (changed == n.changed && dist < n.distance))
      n = {static_cast<std::ptrdiff_t>(d.index), changed, dist};
  }
  return n;
}

}  // namespace

void write_outputs(const config::DesignStudy& st, const DesignStudyOptions& opt, const std::vector<Case>& cases,
                   const std::vector<DesignRecord>& designs, const std::string& local_result, std::size_t ran,
                   std::size_t resumed, const std::string& least_change_md) {
  write_text_file(opt.out / "designs.csv", designs_csv(st, designs));
  const std::vector<std::size_t> front = pareto_front(st, designs);
  const std::size_t best = best_design(st, designs);
  std::vector<std::size_t> reported{best};
  for (std::size_t k : front)
    if (k != best) reported.push_back(k);
  const bool any = designs[best].simulated;
  if (!any) reported.clear();
  const Nearest near = nearest_feasible(st, designs);
  if (opt.statics_only && near.index >= 0) reported = {static_cast<std::size_t>(near.index)};
  const std::vector<std::string> files = write_robots(st, opt, designs, reported);
  std::string no_plot;
  try {
    analysis::require_gnuplot();
    if (any) write_plot(st, opt, designs, front);
  } catch (const InputError&) {
    no_plot = "plots skipped: gnuplot is not on PATH (install the Debian package gnuplot-nox)";
  }
  std::ostringstream md;
  md << "# Design study: " << st.name << (opt.quick ? " (quick)" : "") << "\n\n"
     << "Study `" << std::filesystem::path(st.source_file).filename().string() << "` (hash " << st.hash << "), base robot `"
     << std::filesystem::path(st.base_robot_file).filename().string() << "`, topology: one ring of three arms (the paper's; "
     << "the only one built). " << designs.size() << " designs evaluated, " << cases.size()
     << " trials per feasible design (the same cases and seeds for every design). Search: stage 1, the base design "
        "(when inside the bounds), the study's designs and Sobol points; stage 2, NLopt "
     << st.search.local_algorithm << " from the best stage-1 design: " << local_result
     << ". Every design is a row of `designs.csv` (a constraint holds at a value <= 0).\n\n";
  md << "## Best design\n\n";
  if (opt.statics_only) md << "--statics-only: the constraints alone, no trials; the robot file written is the nearest feasible design's (below).\n\n";
  else if (!any) md << "No design satisfied every constraint; none was simulated.\n\n";
  else
    md << "Design " << best << " (" << designs[best].stage << "): " << design_line(st, designs[best]) << ".\n\n"
       << result_line(st, designs[best]) << ".\n\n";
  md << "## Pareto front (" << primary_name(st) << " against the upper wheel's wall press)\n\n"
     << "| design | stage | parameters | " << primary_name(st) << " | wall press [N] | energy [J/m] | robot file |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k : front) {
    const auto it = std::find(reported.begin(), reported.end(), k);
    md << "| " << k << " | " << designs[k].stage << " | " << design_line(st, designs[k]) << " | " << num(primary(st, designs[k]))
       << " | " << num(designs[k].statics.wall_press_N) << " | " << num(designs[k].results.energy_J_per_m) << " | `"
       << files[static_cast<std::size_t>(it - reported.begin())] << "` |\n";
  }
  if (any && !no_plot.empty()) md << "\n" << no_plot << "\n";
  else if (any) md << "\n![Pareto front](plots/pareto.png) (also `plots/pareto.svg`)\n";
  md << "\n## The feasible design nearest the base robot\n\n"
     << "Distance: the sum over parameters of |value - base| / (upper - lower); parameters changed: those off "
        "the base by more than their resolution.\n\n";
  {
    const Nearest n = nearest_feasible(st, designs);
    if (n.index < 0) md << "No evaluated design satisfies every constraint.\n";
    else {
      const DesignRecord& d = designs[static_cast<std::size_t>(n.index)];
      md << "Design " << d.index << " (" << n.changed << " parameter(s) changed, distance " << num(n.distance) << "): "
         << design_line(st, d) << ". Constraint values:";
      for (std::size_t c = 0; c < st.constraints.size(); ++c) md << " " << st.constraints[c].name << " " << num(d.statics.values[c]) << ";";
      md << "\n";
    }
  }
  if (!least_change_md.empty())
    md << "\n## The least change, one and two parameters at a time (`least_change.csv`)\n\n"
       << "Each subset of one or two parameters varied over a grid of its box (201 points; 31 x 31), the others at "
          "the base robot's values; the constraints alone.\n\n"
       << least_change_md;
  md << "\n## Infeasible designs\n\n";
  int infeasible = 0;
  for (const DesignRecord& d : designs)
    if (!d.statics.feasible()) {
      ++infeasible;
      std::string why;
      for (std::size_t c = 0; c < st.constraints.size(); ++c)
        if (d.statics.values[c] > 0) why += (why.empty() ? "" : ", ") + st.constraints[c].name + " " + num(d.statics.values[c]);
      if (d.statics.start_stance > 0) why += (why.empty() ? "" : ", ") + std::string("start stance: ") + d.statics.stance_problem;
      if (infeasible <= 40) md << "- design " << d.index << ": " << why << "\n";
    }
  if (!infeasible) md << "None.\n";
  else if (infeasible > 40) md << "- ... " << infeasible << " infeasible designs in all (designs.csv has each).\n";
  md << "\nReplay: `" << opt.command << "`; the trials' resolved scenarios are under `initial/trials/` and `local/NNNN/trials/`.\n";
  write_text_file(opt.out / "report.md", md.str());
  std::printf("design_study %s: %zu designs, %zu trials run, %zu resumed; best design %zu (score %s); report %s\n",
              st.name.c_str(), designs.size(), ran, resumed, best, num(score(st, designs[best])).c_str(),
              (opt.out / "report.md").c_str());
}

}  // namespace inpipe::design
