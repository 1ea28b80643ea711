#include "mc_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "files.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/report/rates.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/mc_design.hpp"
#include "replay.hpp"

namespace inpipe::study {
namespace {

// The outcomes in report order: the monitor's six and `error` (a trial that threw).
const std::vector<std::string> kOutcomes{"passed", "stuck", "lost_contact", "unstable", "timeout", "physics_fault", "error"};
// Trials listed as the worst in report.md. Assumed: 5, as the issue suggests; enough to replay.
constexpr std::size_t kWorst = 5;

// The rows with the columns the report reads.
struct McTable {
  Table t;
  std::vector<std::size_t> params;  // columns of the drawn parameters (between seed and outcome)
  std::size_t c_outcome = 0, c_pitch = 0, c_yaw = 0, c_detail = 0, c_trial = 0;
  std::size_t c_tilt = 0, c_phase = 0, c_place = 0, c_half = 0, c_converged = 0, c_verdict = 0;
  bool passed(std::size_t r) const { return t.rows[r][c_outcome] == "passed"; }
};

McTable mc_table(const std::string& header, const Rows& rows) {
  McTable m;
  m.t = make_table(header, rows);
  m.c_trial = m.t.col("trial");
  m.c_outcome = m.t.col("outcome");
  m.c_pitch = m.t.col("max_abs_pitch_deg");
  m.c_yaw = m.t.col("max_abs_yaw_deg");
  m.c_detail = m.t.col("outcome_detail");
  m.c_tilt = m.t.col("max_tilt_deg");
  m.c_phase = m.t.col("end_phase");
  m.c_place = m.t.col("end_place");
  m.c_half = m.t.col("half_step_outcome");
  m.c_converged = m.t.col("converged_solver_outcome");
  m.c_verdict = m.t.col("artefact_check");
  for (std::size_t c = m.t.col("seed") + 1; c < m.c_outcome; ++c) m.params.push_back(c);
  return m;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// max |pitch|, |yaw| after the transient of row r.
double angle(const McTable& m, std::size_t r) {
  return std::max(num(m.t.rows[r][m.c_pitch]), num(m.t.rows[r][m.c_yaw]));
}

// The lowest tilt a log-axis plot draws (deg): a smaller value (0 when nothing tilted) is drawn
// on this line, and the axis label says so. Assumed: 0.01 deg, below any tilt that matters here.
constexpr double kTiltFloor_deg = 0.01;

// A parameter against the largest tilt of the whole run (margins.hpp), passed and failed trials
// apart; returns the PNG's name.
std::string plot_parameter(const fs::path& dir, const std::string& study, const McTable& m, std::size_t c) {
  const std::string name = m.t.header[c];
  std::string file = name;
  for (char& ch : file)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  std::ostringstream dat;
  dat << "# " << name << " against the largest tilt max(|pitch|, |yaw|) of the whole run [deg]; block 0 passed, "
      << "block 1 failed\n";
  bool floored = false;
  for (int failed = 0; failed < 2; ++failed) {
    dat << "# " << (failed ? "failed" : "passed") << "\n";
    for (std::size_t r = 0; r < m.t.rows.size(); ++r)
      if (!m.passed(r) == (failed == 1)) {
        dat << m.t.rows[r][c] << " " << m.t.rows[r][m.c_tilt] << "\n";
        floored = floored || !(num(m.t.rows[r][m.c_tilt]) >= kTiltFloor_deg);
      }
    dat << "\n\n";
  }
  analysis::write_plot_file(dir.string(), file + ".dat", dat.str());
  std::ostringstream gp;
  const std::string floor = format("%g", kTiltFloor_deg);
  gp << "set terminal pngcairo size 800,500\nset output '" << file << ".png'\nset grid\nset key outside right top\n"
     << "set title '" << study << ": " << name << "' noenhanced\nset xlabel '" << name << "' noenhanced\n"
     << "set ylabel 'largest tilt max(|pitch|, |yaw|), whole run [deg]"
     << (floored ? " (below " + floor + " drawn at " + floor + ")" : std::string()) << "'\nset logscale y\n"
     << "plot ";
  // Only the non-empty blocks: gnuplot warns about an empty one.
  int fails = 0;
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) fails += !m.passed(r);
  const bool any_pass = fails < static_cast<int>(m.t.rows.size()), any_fail = fails > 0;
  const std::string y = "($2>" + floor + "?$2:" + floor + ")";
  if (any_pass) gp << "'" << file << ".dat' index 0 using 1:" << y << " with points pt 7 ps 1 lc rgb '#1e8449' title 'passed'";
  if (any_pass && any_fail) gp << ", \\\n     ";
  if (any_fail) gp << "'" << file << ".dat' index 1 using 1:" << y << " with points pt 9 ps 1.3 lc rgb '#c0392b' title 'failed'";
  gp << "\n";
  analysis::run_gnuplot(dir.string(), file + ".gp", gp.str(), {file + ".png"});
  return file + ".png";
}

// The outcome table; returns the number of passed trials.
int outcome_rates(std::ostream& md, const McTable& m) {
  const std::size_t n = m.t.rows.size();
  md << "## Outcome rates\n\n| outcome | trials | rate | Wilson 95 % |\n|---|---|---|---|\n";
  std::map<std::string, int> count;
  for (const auto& r : m.t.rows) ++count[r[m.c_outcome]];
  for (const std::string& o : kOutcomes) {
    const int k = count.count(o) ? count[o] : 0;
    const report::RateInterval ci = report::wilson_interval(k, static_cast<int>(n));
    md << "| " << o << " | " << k << " | " << format("%.3f", ci.rate) << " | [" << format("%.3f", ci.low) << ", "
       << format("%.3f", ci.high) << "] |\n";
  }
  return count.count("passed") ? count["passed"] : 0;
}

std::string rate_cell(int k, int n) {
  const report::RateInterval ci = report::wilson_interval(k, n);
  return format("%d of %d = %.3f [%.3f, %.3f]", k, n, ci.rate, ci.low, ci.high);
}

// Failures by outcome x phase x place (margins.hpp, failure_place), each a share of all trials;
// then the failures before the studied obstacle apart, and the failure rate of the trials that
// reached it.
void failure_modes(std::ostream& md, const McTable& m) {
  const int n = static_cast<int>(m.t.rows.size());
  std::map<std::tuple<std::string, std::string, std::string>, int> modes;
  int failed = 0, before = 0, settle = 0;
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) {
    if (m.passed(r)) continue;
    const auto& row = m.t.rows[r];
    ++modes[{row[m.c_outcome], row[m.c_phase], row[m.c_place]}];
    ++failed;
    before += row[m.c_place] == "before_obstacle";
    settle += row[m.c_place] == "settle";
  }
  md << "\n## Failure modes\n\n"
     << "Each failure by its outcome, the phase it ended in (`settle` before the drive began, else the phase "
        "machine's) and where the body centre was (src/study/include/inpipe/study/margins.hpp: `at_obstacle` within "
        "a robot length, 0.3 m, of an obstacle; `before_obstacle` / `after_obstacle` outside that window; `bend`; "
        "`settle`). Rates are of all trials, Wilson 95 %.\n\n";
  if (failed == 0) {
    md << "(No failures.)\n";
    return;
  }
  md << "| outcome | phase | place | failures of all trials |\n|---|---|---|---|\n";
  for (const auto& [key, k] : modes)
    md << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key) << " | " << rate_cell(k, n)
       << " |\n";
  const int reached = n - before - settle;
  md << "\nFailures before the studied obstacle (the robot never reached it, so they say nothing of the obstacle): "
     << rate_cell(before + settle, n) << " of all trials (" << settle << " in the settle phase). Failures among the "
     << reached << " trials that reached the obstacle: "
     << (reached > 0 ? rate_cell(failed - before - settle, reached) : std::string("-")) << ".\n";
}

// The artefact check (artefact.hpp): how many failures held at half the time step and at the
// converged solver setting; the failure rate with the artefacts counted apart.
void artefact_check(std::ostream& md, const McTable& m) {
  const int n = static_cast<int>(m.t.rows.size());
  int failed = 0, held = 0, artefacts = 0, errors = 0, unchecked = 0;
  std::map<std::string, int> half, converged;
  std::vector<std::string> listed;
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) {
    if (m.passed(r)) continue;
    const auto& row = m.t.rows[r];
    if (row[m.c_outcome] == "error") {
      ++errors;
      continue;
    }
    if (row[m.c_verdict] == "-") {
      ++unchecked;
      continue;
    }
    ++failed;
    ++half[row[m.c_half] == "passed" ? "passed" : "failed"];
    ++converged[row[m.c_converged] == "passed" ? "passed" : "failed"];
    if (row[m.c_verdict] == "held") ++held;
    if (row[m.c_verdict] == "artefact") {
      ++artefacts;
      listed.push_back("trial " + row[m.c_trial] + " (" + row[m.c_outcome] + "; half step: " + row[m.c_half] +
                       ", converged solver: " + row[m.c_converged] + ")");
    }
  }
  md << "\n## Artefact check\n\n"
     << "Every failure is run again at half the time step (sim.tick_hz doubled, the control and recording periods "
        "kept) and at a converged solver setting (Bullet: 300 solver iterations; the direct solver: a hundredth of "
        "its tolerance, four times its iterations); src/study/include/inpipe/study/artefact.hpp. A failure that "
        "either rerun does not repeat (the rerun passes) is a numerical artefact, counted apart from the robot's "
        "failures.\n\n";
  if (unchecked > 0) {
    md << "Not run (the study's artefact_check: false): " << unchecked << " failures are counted unchecked.\n";
    return;
  }
  if (failed == 0) {
    md << "(No failures to check" << (errors ? "; trials that threw are not rerun" : "") << ".)\n";
    return;
  }
  md << "| failures checked | held at half step | held at converged solver | held at both | artefacts |\n"
     << "|---|---|---|---|---|\n"
     << "| " << failed << " | " << half["failed"] << " | " << converged["failed"] << " | " << held << " | " << artefacts
     << " |\n\n"
     << "Robot failures (held at both): " << rate_cell(held, n) << " of all trials; numerical artefacts: "
     << rate_cell(artefacts, n) << ".";
  if (errors) md << " Trials that threw (" << errors << ") are not rerun.";
  md << "\n";
  if (!listed.empty()) {
    md << "\nThe artefacts:\n\n";
    for (const std::string& l : listed) md << "- " << l << "\n";
  }
}

// The margins (margins.hpp): their spread among passed and among failed trials.
void margins(std::ostream& md, const McTable& m) {
  md << "\n## Margins\n\n"
     << "Per trial (trials.csv; src/study/include/inpipe/study/margins.hpp): the smallest wheel normal force over "
        "the drive (0: a wheel left the wall), the largest tilt over the whole run, the largest friction use over "
        "the steady ticks (1: a wheel at the limit of sliding), the largest traction use over the drive (the wheels' "
        "friction summed over mu times their normal forces summed; 1: the whole grip in use), the smallest clearance ahead reported by the "
        "predictive look-ahead (nan without it), the distance short of the goal. Minimum / median / maximum over "
        "the trials with a value.\n\n"
     << "| margin | passed: min / median / max | failed: min / median / max |\n|---|---|---|\n";
  for (const char* name : {"min_wheel_normal_N", "max_tilt_deg", "max_friction_use", "max_traction_use",
                           "min_clearance_ahead_m", "short_of_goal_m"}) {
    const std::size_t c = m.t.col(name);
    std::vector<double> v[2];
    for (std::size_t r = 0; r < m.t.rows.size(); ++r) {
      if (m.t.rows[r][m.c_outcome] == "error") continue;
      const double x = num(m.t.rows[r][c]);
      if (std::isfinite(x)) v[m.passed(r) ? 0 : 1].push_back(x);
    }
    md << "| " << name;
    for (auto& x : v) {
      if (x.empty()) {
        md << " | -";
        continue;
      }
      std::sort(x.begin(), x.end());
      const std::size_t k = x.size();
      const double median = k % 2 ? x[k / 2] : 0.5 * (x[k / 2 - 1] + x[k / 2]);
      md << " | " << format("%.3g", x.front()) << " / " << format("%.3g", median) << " / " << format("%.3g", x.back());
    }
    md << " |\n";
  }
}

// The outputs the sensitivity indices are computed for: failure (1 for any outcome but passed, 0
// for passed) and four margins (margins.hpp).
const std::vector<std::string> kSensitivityOutputs{"failed", "max_tilt_deg", "min_wheel_normal_N", "max_traction_use",
                                                   "short_of_goal_m"};

std::vector<double> output_values(const McTable& m, const std::string& name) {
  std::vector<double> y;
  const std::size_t c = name == "failed" ? m.c_outcome : m.t.col(name);
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) {
    const double v = name == "failed" ? (m.passed(r) ? 0.0 : 1.0) : num(m.t.rows[r][c]);
    y.push_back(std::isfinite(v) ? v : 0.0);
  }
  return y;
}

// The Sobol or Morris indices of the study's design (mc_design.hpp) for each output; m holds the
// design's rows only, in point order.
void sensitivity(std::ostream& md, const McTable& m, const config::McStudy& study, const McPoints& points) {
  const config::McDesign& d = *points.design();
  const std::size_t n_points = points.size() - points.design_offset();
  md << "\n## Sensitivity\n\n";
  if (points.design_offset() > 0) {
    int failed = 0;
    for (std::size_t r = 0; r < m.t.rows.size(); ++r) failed += !m.passed(r);
    md << "The study's `sensitivity` design: trials " << points.design_offset() << "-" << points.size() - 1
       << " (after the plain sample's " << points.design_offset() << " trials) are its " << n_points
       << " points; their values are the design's, not draws from the distributions, so they are left out of every "
          "rate, failure mode, margin and plot above (those are the plain sample's), and they are not rerun by the "
          "artefact check. "
       << failed << " of the " << m.t.rows.size() << " points failed.\n\n";
  }
  if (m.t.rows.size() != n_points) {
    md << "(" << m.t.rows.size() << " of the design's " << n_points << " points: the indices need them all.)\n";
    return;
  }
  std::vector<std::string> names;
  for (std::size_t k : d.parameters) names.push_back(study.parameters[k].name);
  std::string held;
  for (std::size_t k = 0; k < study.parameters.size(); ++k)
    if (std::find(d.parameters.begin(), d.parameters.end(), k) == d.parameters.end())
      held += (held.empty() ? "" : ", ") + study.parameters[k].name;
  if (points.sobol()) {
    md << "Sobol first-order (S) and total (ST) indices, Saltelli sampling (src/stats/include/inpipe/stats/"
          "sensitivity.hpp): "
       << d.replicates << " independent replicates of " << d.base_samples << " base rows, "
       << (d.sobol_sequence ? "the Sobol' sequence with a random digital shift per replicate"
                            : "pseudo-random rows")
       << ", " << n_points << " runs (" << d.replicates << " x " << d.base_samples << " x (k + 2), k = "
       << names.size() << "). Each index is the mean over the replicates with its Student t 95 % interval over them "
       << "(none with one replicate). The sensor noise follows the A rows (one seed for A_j and every AB_j): it acts as "
          "one more, unreported input, whose share is what the indices leave.";
  } else {
    md << "Morris elementary effects (src/stats/include/inpipe/stats/sensitivity.hpp): " << d.trajectories
       << " trajectories on a " << d.levels << "-level grid, step " << format("%.3g", points.morris()->delta())
       << " of each parameter's quantile range, " << n_points << " runs (r (k + 1), k = " << names.size()
       << "). mu* = mean |effect| (with its standard error), sigma = the effects' standard deviation (interaction or "
          "nonlinearity); an effect is the output's change per whole quantile range. Along a trajectory every run has "
          "the same simulation seed (common random numbers).";
  }
  md << (held.empty() ? std::string() : " Held at their medians: " + held + ".") << "\n";
  for (const std::string& out : kSensitivityOutputs) {
    const std::vector<double> y = output_values(m, out);
    md << "\n### " << out << "\n\n";
    try {
      if (points.sobol()) {
        const stats::SobolIndices s = points.sobol()->analyse(y);
        md << "| parameter | S [95 %] | ST [95 %] |\n|---|---|---|\n";
        const auto cell = [&](double v, double lo, double hi) {
          return std::isnan(lo) ? format("%.2f", v) : format("%.2f [%.2f, %.2f]", v, lo, hi);
        };
        for (std::size_t p = 0; p < names.size(); ++p)
          md << "| " << names[p] << " | " << cell(s.first[p], s.first_low[p], s.first_high[p]) << " | "
             << cell(s.total[p], s.total_low[p], s.total_high[p]) << " |\n";
        md << "\nOutput variance (mean over replicates): " << format("%.4g", s.variance) << ".\n";
      } else {
        const stats::MorrisIndices s = points.morris()->analyse(y);
        std::vector<std::size_t> order(names.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.mu_star[a] > s.mu_star[b]; });
        md << "| parameter (by mu*) | mu* (+- se) | mu | sigma |\n|---|---|---|---|\n";
        for (std::size_t p : order)
          md << "| " << names[p] << " | " << format("%.3g", s.mu_star[p]) << " +- " << format("%.2g", s.mu_star_se[p])
             << " | " << format("%+.3g", s.mu[p]) << " | " << format("%.3g", s.sigma[p]) << " |\n";
      }
    } catch (const std::invalid_argument& e) {
      md << "(Not computed: " << e.what() << ".)\n";
    }
  }
}

// One parameter's line of the separation table: the means, d, and the pass rate by quarter.
void separation_row(std::ostream& md, const McTable& m, std::size_t c) {
  std::vector<double> p, f;
  std::vector<std::pair<double, bool>> all;
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) {
    const double v = num(m.t.rows[r][c]);
    (m.passed(r) ? p : f).push_back(v);
    all.push_back({v, m.passed(r)});  // rows are by index, so a stable sort breaks ties by index
  }
  const auto mean = [](const std::vector<double>& v) {
    return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  };
  const auto ss = [](const std::vector<double>& v, double mu) {
    double s = 0;
    for (double x : v) s += (x - mu) * (x - mu);
    return s;
  };
  const double mp = mean(p), mf = mean(f);
  std::string d = "-";
  if (p.size() + f.size() > 2 && !p.empty() && !f.empty()) {
    const double pooled = std::sqrt((ss(p, mp) + ss(f, mf)) / (p.size() + f.size() - 2));
    d = pooled > 0 ? format("%+.2f", (mf - mp) / pooled) : "-";
  }
  md << "| " << m.t.header[c] << " | " << (p.empty() ? "-" : format("%.4g", mp)) << " | "
     << (f.empty() ? "-" : format("%.4g", mf)) << " | " << d << " |";
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int q = 0; q < 4; ++q) {
    const std::size_t lo = all.size() * q / 4, hi = all.size() * (q + 1) / 4;
    if (hi <= lo) {
      md << " -" << (q < 3 ? ";" : "");
      continue;
    }
    int ok = 0;
    for (std::size_t j = lo; j < hi; ++j) ok += all[j].second;
    md << " " << ok << "/" << (hi - lo) << " [" << format("%.4g", all[lo].first) << ", "
       << format("%.4g", all[hi - 1].first) << "]" << (q < 3 ? ";" : "");
  }
  md << " |\n";
}

void separation(std::ostream& md, const McTable& m, int passed) {
  const int failed = static_cast<int>(m.t.rows.size()) - passed;
  md << "\n## What separates failures from passes\n\n"
     << "Per parameter: the mean among passed and among failed trials, and the standardized difference "
        "d = (mean failed - mean passed) / pooled standard deviation (|d| > 0.8 is a large separation, below 0.2 "
        "none; with few failures it is noisy). Then the pass rate in each quarter of the trials ordered by the "
        "parameter (ties broken by trial index), with the quarter's value range.\n\n"
     << "| parameter | mean passed | mean failed | d | pass rate by quarter (low -> high) |\n|---|---|---|---|---|\n";
  for (std::size_t c : m.params) separation_row(md, m, c);
  if (failed == 0) md << "\n(No failures: nothing separates them.)\n";
  if (passed == 0) md << "\n(No passes: every trial failed.)\n";
}

// Failures first, then the largest angles; each with its replay command.
void worst_trials(std::ostream& md, const McTable& m, const fs::path& out) {
  md << "\n## Worst trials\n\nFailures first, then the largest max |pitch| or |yaw| after the transient; each "
        "with the command that replays it.\n\n";
  std::vector<std::size_t> order(m.t.rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = !m.passed(a), fb = !m.passed(b);
    if (fa != fb) return fa;
    return angle(m, a) > angle(m, b);
  });
  const std::string inpipe = inpipe_binary();
  for (std::size_t k = 0; k < std::min(kWorst, order.size()); ++k) {
    const auto& r = m.t.rows[order[k]];
    const std::size_t index = static_cast<std::size_t>(num(r[m.c_trial]));
    md << "- trial " << r[m.c_trial] << ": **" << r[m.c_outcome] << "**, max angle " << format("%.2f", angle(m, order[k]))
       << " deg";
    for (std::size_t c : m.params) md << ", " << m.t.header[c] << " = " << r[c];
    if (!r[m.c_detail].empty()) md << " (" << r[m.c_detail] << ")";
    const std::string name = format("%06zu", index);
    md << "\n\n  `" << replay_command(inpipe, (out / "trials" / (name + ".yaml")).string(), (out / "replay" / name).string())
       << "`\n";
  }
}

void plots(std::ostream& md, const McTable& m, const std::string& study, const fs::path& out) {
  md << "\n## Plots\n\n";
  try {
    analysis::require_gnuplot();
  } catch (const InputError&) {
    md << "Plots skipped: gnuplot is not on PATH (install the Debian package gnuplot-nox).\n";
    std::fprintf(stderr, "monte_carlo: plots skipped: gnuplot is not on PATH (install gnuplot-nox)\n");
    return;
  }
  make_directory(out / "plots");
  for (std::size_t c : m.params) {
    try {
      const std::string png = plot_parameter(out / "plots", study, m, c);
      md << "![" << m.t.header[c] << "](plots/" << png << ")\n\n";
    } catch (const std::exception& e) {
      md << "Plot of " << m.t.header[c] << " failed: " << e.what() << "\n\n";
    }
  }
}

}  // namespace

std::string mc_report(const ShardMeta& meta, const Rows& rows, const fs::path& out, const config::McStudy* study) {
  // The design's points (a sobol or morris study: every row; a sensitivity design: the rows after
  // the plain sample's) and the plain sample's rows.
  std::optional<McPoints> points;
  if (study && study->sensitivity) {
    const McPoints whole(*study, 0);
    const std::size_t n_design = whole.size() - whole.design_offset();
    points.emplace(*study, meta.study.trials > n_design ? meta.study.trials - n_design : 1);
  } else if (study && (study->design.method == config::McMethod::sobol || study->design.method == config::McMethod::morris)) {
    points.emplace(*study, 0);
  }
  Rows plain, design;
  for (const auto& [i, row] : rows) (points && points->is_design_point(i) ? design : plain).emplace(i, row);
  const McTable m = mc_table(meta.study.columns, points && points->design_offset() == 0 ? rows : plain);
  std::ostringstream md;
  const std::string shard =
      meta.shard.count == 1 ? "" : format(" of shard %s (trials k with k mod %d = %d)", meta.shard.text().c_str(),
                                          meta.shard.count, meta.shard.index);
  md << "# Monte Carlo: " << meta.study.name << "\n\n"
     << "Study `" << meta.study.file << "` (hash " << meta.study.hash << "), " << m.t.rows.size() << " trials"
     << (points && points->design_offset() > 0
             ? format(" of the plain sample and %zu points of its %s sensitivity design (trials %zu-%zu; the Sensitivity "
                      "section)", design.size(), config::to_string(points->design()->method).c_str(),
                      points->design_offset(), points->size() - 1)
             : std::string())
     << shard << ". How it ran (threads, time, resumes, merges) is in `run-info.json`.\n\n"
     << (study && study->design.method != config::McMethod::monte_carlo
             ? "Trial i is point i of the study's " + config::to_string(study->design.method) +
                   " design, run with that design's seed for point i (the Sensitivity section). "
             : std::string("Trial i runs with seed derive_seed(study seed, i); each parameter is drawn from its own "
                           "stream under that seed (src/config/mc_study.hpp). "))
     << "Intervals are Wilson 95 %. A failure is any outcome but `passed`.\n\n";
  const int passed = outcome_rates(md, m);
  failure_modes(md, m);
  artefact_check(md, m);
  margins(md, m);
  if (points) {
    if (points->design_offset() == 0) sensitivity(md, m, *study, *points);
    else sensitivity(md, mc_table(meta.study.columns, design), *study, *points);
  }
  separation(md, m, passed);
  worst_trials(md, m, out);
  plots(md, m, meta.study.name, out);
  return md.str();
}

}  // namespace inpipe::study
