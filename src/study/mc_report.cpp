#include "mc_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

#include "files.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/report/rates.hpp"
#include "inpipe/study/columns.hpp"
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
  for (std::size_t c = m.t.col("seed") + 1; c < m.c_outcome; ++c) m.params.push_back(c);
  return m;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// max |pitch|, |yaw| after the transient of row r.
double angle(const McTable& m, std::size_t r) {
  return std::max(num(m.t.rows[r][m.c_pitch]), num(m.t.rows[r][m.c_yaw]));
}

// A parameter against the largest angle, passed and failed trials apart; returns the PNG's name.
std::string plot_parameter(const fs::path& dir, const std::string& study, const McTable& m, std::size_t c) {
  const std::string name = m.t.header[c];
  std::string file = name;
  for (char& ch : file)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  std::ostringstream dat;
  dat << "# " << name << " against max |angle| after the transient; block 0 passed, block 1 failed\n";
  for (int failed = 0; failed < 2; ++failed) {
    dat << "# " << (failed ? "failed" : "passed") << "\n";
    for (std::size_t r = 0; r < m.t.rows.size(); ++r)
      if (!m.passed(r) == (failed == 1)) dat << m.t.rows[r][c] << " " << format("%.3f", angle(m, r)) << "\n";
    dat << "\n\n";
  }
  analysis::write_plot_file(dir.string(), file + ".dat", dat.str());
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,500\nset output '" << file << ".png'\nset grid\nset key outside right top\n"
     << "set title '" << study << ": " << name << "' noenhanced\nset xlabel '" << name << "' noenhanced\n"
     << "set ylabel 'max |pitch|, |yaw| after transient [deg]'\nset logscale y\n"
     << "plot ";
  // Only the non-empty blocks: gnuplot warns about an empty one.
  int fails = 0;
  for (std::size_t r = 0; r < m.t.rows.size(); ++r) fails += !m.passed(r);
  const bool any_pass = fails < static_cast<int>(m.t.rows.size()), any_fail = fails > 0;
  if (any_pass) gp << "'" << file << ".dat' index 0 using 1:($2>0.001?$2:0.001) with points pt 7 ps 1 lc rgb '#1e8449' title 'passed'";
  if (any_pass && any_fail) gp << ", \\\n     ";
  if (any_fail) gp << "'" << file << ".dat' index 1 using 1:($2>0.001?$2:0.001) with points pt 9 ps 1.3 lc rgb '#c0392b' title 'failed'";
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

std::string mc_report(const ShardMeta& meta, const Rows& rows, const fs::path& out) {
  const McTable m = mc_table(meta.study.columns, rows);
  std::ostringstream md;
  const std::string shard =
      meta.shard.count == 1 ? "" : format(" of shard %s (trials k with k mod %d = %d)", meta.shard.text().c_str(),
                                          meta.shard.count, meta.shard.index);
  md << "# Monte Carlo: " << meta.study.name << "\n\n"
     << "Study `" << meta.study.file << "` (hash " << meta.study.hash << "), " << m.t.rows.size() << " trials" << shard
     << ". How it ran (threads, time, resumes, merges) is in `run-info.json`.\n\n"
     << "Trial i runs with seed derive_seed(study seed, i); each parameter is drawn from its own stream under that "
        "seed (src/config/mc_study.hpp). Intervals are Wilson 95 %. A failure is any outcome but `passed`.\n\n";
  const int passed = outcome_rates(md, m);
  separation(md, m, passed);
  worst_trials(md, m, out);
  plots(md, m, meta.study.name, out);
  return md.str();
}

}  // namespace inpipe::study
