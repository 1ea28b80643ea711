#include "sweep_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "files.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/report/rates.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/stats/paired.hpp"
#include "inpipe/stats/rates.hpp"
#include "inpipe/study/columns.hpp"
#include "replay.hpp"

namespace inpipe::study {
namespace {

// The failure outcomes, in the column order of sweep.csv.
const std::array<sim::Outcome, 5> kFailures{sim::Outcome::stuck, sim::Outcome::unstable, sim::Outcome::lost_contact,
                                            sim::Outcome::timeout, sim::Outcome::physics_fault};

std::string mm(double m) { return format("%.6g", m * 1000.0); }

// One row of sweep.csv: the trials of one (obstacle, height, mode).
struct Point {
  std::size_t obstacle = 0;
  double height_m = 0.0;
  config::RescueMode mode = config::RescueMode::off;
  int trials = 0, negotiated = 0;
  std::map<std::string, int> failures;  // by outcome name
  int held = 0, artefacts = 0;          // the artefact check's verdicts on its failures
  report::RateInterval ci;
};

// Consecutive trials of one (obstacle, height, mode) make a point, in the trials' order.
std::vector<Point> aggregate(const std::vector<config::TrialPoint>& trials, const Rows& rows, const std::string& columns) {
  const Table table = make_table(columns, rows);
  check(table.rows.size() == trials.size(), "sweep report: a row for every trial");
  const std::size_t c_outcome = table.col("outcome"), c_verdict = table.col("artefact_check");
  std::vector<Point> points;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const config::TrialPoint& t = trials[i];
    if (points.empty() || points.back().obstacle != t.obstacle || points.back().height_m != t.height_m ||
        points.back().mode != t.mode) {
      Point p;
      p.obstacle = t.obstacle;
      p.height_m = t.height_m;
      p.mode = t.mode;
      for (sim::Outcome f : kFailures) p.failures[sim::to_string(f)] = 0;
      points.push_back(p);
    }
    Point& p = points.back();
    const std::string& outcome = table.rows[i][c_outcome];
    ++p.trials;
    if (outcome == sim::to_string(sim::Outcome::passed)) ++p.negotiated;
    else ++p.failures[outcome];
    p.held += table.rows[i][c_verdict] == "held";
    p.artefacts += table.rows[i][c_verdict] == "artefact";
  }
  for (Point& p : points) p.ci = report::wilson_interval(p.negotiated, p.trials);
  return points;
}

std::string sweep_csv(const config::Study& study, const std::vector<Point>& points) {
  std::ostringstream s;
  s << "obstacle,height_mm,rescue,trials,negotiated,rate,ci_low,ci_high";
  for (sim::Outcome f : kFailures) s << "," << sim::to_string(f);
  s << "\n";
  for (const Point& p : points) {
    s << study.obstacles[p.obstacle].name << "," << mm(p.height_m) << "," << config::to_string(p.mode) << ","
      << p.trials << "," << p.negotiated << "," << format("%.4f", p.ci.rate) << "," << format("%.4f", p.ci.low) << ","
      << format("%.4f", p.ci.high);
    for (sim::Outcome f : kFailures) s << "," << p.failures.at(sim::to_string(f));
    s << "\n";
  }
  return s.str();
}

// A crossing in mm to a tenth (the heights are swept in whole or half millimetres and a rate of a
// few seeds places the crossing no finer), or where it is not bracketed.
std::string crossing_text(const stats::Crossing& c) {
  switch (c.kind) {
    case stats::Crossing::Kind::within: return format("%.1f", c.height_m * 1000.0);
    case stats::Crossing::Kind::below_lowest: return "< " + mm(c.height_m);
    case stats::Crossing::Kind::above_highest: return "> " + mm(c.height_m);
    case stats::Crossing::Kind::none: break;
  }
  return "-";
}

// "estimate [from the Wilson band's lower edge, from its upper edge] mm" (stats/rates.hpp).
std::string critical_interval_text(const stats::CriticalHeightInterval& c) {
  return crossing_text(c.estimate) + " [" + crossing_text(c.from_low_edge) + ", " + crossing_text(c.from_high_edge) +
         "] mm";
}

// Rate against height with interval bands, one curve per mode (plots/<obstacle>.png).
void plot_obstacle(const fs::path& dir, const config::Study& study, std::size_t o, const std::vector<Point>& points) {
  const std::string name = study.obstacles[o].name;
  std::ostringstream dat;
  dat << "# " << name << ": negotiation rate against height, one block per rescue mode\n"
      << "# height_mm rate ci_low ci_high\n";
  for (config::RescueMode mode : study.modes) {
    dat << "# rescue " << config::to_string(mode) << "\n";
    for (const Point& p : points)
      if (p.obstacle == o && p.mode == mode)
        dat << mm(p.height_m) << " " << format("%.6f", p.ci.rate) << " " << format("%.6f", p.ci.low) << " "
            << format("%.6f", p.ci.high) << "\n";
    dat << "\n\n";
  }
  analysis::write_plot_file(dir.string(), name + ".dat", dat.str());
  const char* colours[] = {"#c0392b", "#2471a3", "#1e8449", "#7d3c98"};
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,560\nset output '" << name << ".png'\nset grid\nset key right top\n"
     << "set title '" << study.name << ": " << name << " (Wilson 95 % bands)' noenhanced\n"
     << "set xlabel 'obstacle height [mm]'\nset ylabel 'negotiation rate'\nset yrange [-0.02:1.02]\n"
     << "set style fill transparent solid 0.18 noborder\nplot \\\n";
  for (std::size_t i = 0; i < study.modes.size(); ++i) {
    const std::string c = colours[i % 4];
    gp << "  '" << name << ".dat' index " << i << " using 1:3:4 with filledcurves lc rgb '" << c << "' notitle, \\\n"
       << "  '" << name << ".dat' index " << i << " using 1:2 with linespoints lw 2 pt 7 lc rgb '" << c << "' title '"
       << config::to_string(study.modes[i]) << "'" << (i + 1 < study.modes.size() ? ", \\\n" : "\n");
  }
  analysis::run_gnuplot(dir.string(), name + ".gp", gp.str(), {name + ".png"});
}

// The first paragraphs: the study, its trials and seeds, what a trial is.
void report_intro(std::ostream& md, const config::Study& study, bool quick, std::size_t total) {
  const int seeds = quick ? study.quick_seeds : study.seeds;
  md << "# Obstacle sweep: " << study.name << (quick ? " (quick)" : "") << "\n\n"
     << "Study `" << study.source_file << "`, base scenario `"
     << (study.base_scenario_file.empty() ? std::string("<embedded default>") : study.base_scenario_file) << "` ("
     << study.base.name << "). " << total << " trials (" << seeds
     << " seeds per point; replicate k of the p-th (obstacle, height) point has seed derive_seed(" << study.seed
     << ", p * " << seeds << " + k) in every rescue mode). How it ran (threads, time, resumes, merges) is in "
     << "`run-info.json`.\n\n"
     << "Each trial: the obstacle starts at s = " << format("%g", study.obstacle_at_s_m) << " m; the goal is the body centre "
     << format("%g", study.goal_past_obstacle_m) << " m past its far end; timeout = settle + speed ramp + drive at "
     << "the goal speed + " << format("%g", study.timeout_margin_s) << " s. Flow "
     << (study.base.flow.speed_fitted ? std::string("fitted") : format("%g", study.base.flow.speed_mps) + " m/s") << " "
     << config::to_string(study.base.flow.direction) << ", goal speed " << format("%g", study.base.goal.speed_mps)
     << " m/s, rescue.two_wheel_balance " << (study.base.rescue.two_wheel_balance ? "on" : "off")
     << ". Negotiated = outcome `passed`. "
     << "Intervals are Wilson 95 %. Replay any trial with the command in `trials.csv`.\n\n";
}

// The header of a table with one column per rescue mode after `first`.
void mode_header(std::ostream& md, const config::Study& study, const std::string& first) {
  md << "| " << first << " |";
  for (config::RescueMode m : study.modes) md << " " << config::to_string(m) << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < study.modes.size(); ++k) md << "---|";
  md << "\n";
}

// Per obstacle: its plot (or why not) and the rate at each height in each mode.
void report_rates(std::ostream& md, const fs::path& out, const config::Study& study, bool quick,
                  const std::vector<Point>& points, const std::string& no_plot) {
  md << "## Negotiation rate against height\n\n";
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    const config::StudyObstacle& ob = study.obstacles[o];
    md << "### " << ob.name << " (roll " << format("%g", ob.roll_rad * 180.0 / M_PI) << " deg)\n\n";
    if (no_plot.empty()) {
      plot_obstacle(out / "plots", study, o, points);
      md << "![" << ob.name << "](plots/" << ob.name << ".png)\n\n";
    } else {
      md << "(" << no_plot << ")\n\n";
    }
    mode_header(md, study, "height (mm)");
    for (double h : quick ? ob.quick_heights_m : ob.heights_m) {
      md << "| " << mm(h) << " |";
      for (config::RescueMode m : study.modes)
        for (const Point& p : points)
          if (p.obstacle == o && p.height_m == h && p.mode == m)
            md << " " << p.negotiated << "/" << p.trials << " = " << format("%.2f", p.ci.rate) << " ["
               << format("%.2f", p.ci.low) << ", " << format("%.2f", p.ci.high) << "] |";
      md << "\n";
    }
    md << "\n";
  }
}

// One summary table: a row per obstacle, a column per mode; `cell` reads that obstacle's points
// of one mode, in height order.
using Cell = std::function<std::string(const std::vector<const Point*>&)>;
void summary_table(std::ostream& md, const config::Study& study, const std::vector<Point>& points,
                   const std::string& title, const Cell& cell) {
  md << "## " << title << "\n\n";
  mode_header(md, study, "obstacle");
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    md << "| " << study.obstacles[o].name << " |";
    for (config::RescueMode m : study.modes) {
      std::vector<const Point*> series;
      for (const Point& p : points)
        if (p.obstacle == o && p.mode == m) series.push_back(&p);
      md << " " << cell(series) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// Cells in columns, left-aligned, two spaces apart, each line indented by two.
std::string aligned(const std::vector<std::vector<std::string>>& cells) {
  std::vector<std::size_t> width;
  for (const auto& row : cells)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], row[c].size());
    }
  std::string s;
  for (const auto& row : cells) {
    std::string line = " ";
    for (std::size_t c = 0; c < row.size(); ++c) line += " " + row[c] + std::string(width[c] - row[c].size() + 1, ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    s += line + "\n";
  }
  return s;
}

std::string critical_cell(const std::vector<const Point*>& series);

// The terminal's table: per obstacle the rate at each height in each mode, then the critical
// heights (the same numbers as report.md's tables).
std::string terminal_table(const config::Study& study, bool quick, const std::vector<Point>& points) {
  std::string s = "Negotiation rate against obstacle height: negotiated/trials = rate [Wilson 95 % interval]\n";
  std::vector<std::string> head{"height (mm)"};
  for (config::RescueMode m : study.modes) head.push_back(config::to_string(m));
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    const config::StudyObstacle& ob = study.obstacles[o];
    s += "\n" + ob.name + " (roll " + format("%g", ob.roll_rad * 180.0 / M_PI) + " deg)\n";
    std::vector<std::vector<std::string>> cells{head};
    for (double h : quick ? ob.quick_heights_m : ob.heights_m) {
      std::vector<std::string> row{mm(h)};
      for (config::RescueMode m : study.modes)
        for (const Point& p : points)
          if (p.obstacle == o && p.height_m == h && p.mode == m)
            row.push_back(format("%d/%d = %.2f [%.2f, %.2f]", p.negotiated, p.trials, p.ci.rate, p.ci.low, p.ci.high));
      cells.push_back(row);
    }
    s += aligned(cells);
  }
  s += "\nCritical height (negotiation rate 50 %, linear between swept heights) [where the Wilson band's lower, upper edge cross 50 %]\n";
  std::vector<std::vector<std::string>> cells{head};
  cells[0][0] = "obstacle";
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    std::vector<std::string> row{study.obstacles[o].name};
    for (config::RescueMode m : study.modes) {
      std::vector<const Point*> series;
      for (const Point& p : points)
        if (p.obstacle == o && p.mode == m) series.push_back(&p);
      row.push_back(critical_cell(series));
    }
    cells.push_back(row);
  }
  s += aligned(cells);
  if (study.artefact_check) {
    int failed = 0, held = 0, artefacts = 0;
    for (const Point& p : points) failed += p.trials - p.negotiated, held += p.held, artefacts += p.artefacts;
    s += format("\nArtefact check (half step, converged solver): %d failures, %d held, %d numerical artefacts\n", failed,
                held, artefacts);
  }
  return s;
}

std::string critical_cell(const std::vector<const Point*>& series) {
  std::vector<double> hs;
  std::vector<int> ns, ts;
  for (const Point* p : series) {
    hs.push_back(p->height_m);
    ns.push_back(p->negotiated);
    ts.push_back(p->trials);
  }
  if (hs.empty()) return "-";
  return critical_interval_text(stats::critical_height_interval(hs, ns, ts));
}

std::string largest_cell(const std::vector<const Point*>& series) {
  std::vector<double> hs;
  std::vector<int> ns, ts;
  for (const Point* p : series) {
    hs.push_back(p->height_m);
    ns.push_back(p->negotiated);
    ts.push_back(p->trials);
  }
  const std::optional<double> h = report::largest_height_always_negotiated(hs, ns, ts);
  return h ? mm(*h) + " mm" : "none (lost at " + mm(hs.front()) + " mm)";
}

// The modes compared pairwise on common random numbers: at each obstacle and height, replicate k
// of every mode ran with one seed, so seed k is one pair. Newcombe's paired interval of the rate
// difference and the exact McNemar p (stats/paired.hpp).
void report_paired(std::ostream& md, const config::Study& study, const std::vector<config::TrialPoint>& trials,
                   const Rows& rows, const std::string& columns) {
  if (study.modes.size() < 2) return;
  const Table table = make_table(columns, rows);
  const std::size_t c_outcome = table.col("outcome");
  // (obstacle, height, mode) -> negotiated by replicate.
  std::map<std::tuple<std::size_t, double, config::RescueMode>, std::map<int, bool>> by;
  for (std::size_t i = 0; i < trials.size(); ++i)
    by[{trials[i].obstacle, trials[i].height_m, trials[i].mode}][trials[i].replicate] =
        table.rows[i][c_outcome] == sim::to_string(sim::Outcome::passed);
  md << "## Rescue modes paired on seeds\n\n"
     << "Replicate k of an (obstacle, height) point runs with the same seed in every rescue mode, so the modes see "
        "the same sensor noise and each seed is one pair. Per pair of modes A, B: the pairs where both negotiated, "
        "only A, only B, neither; the difference of the rates A - B with Newcombe's paired 95 % interval (his "
        "method 10) and the exact two-sided McNemar p (src/stats/include/inpipe/stats/paired.hpp). Only the "
        "discordant pairs (only A, only B) carry the comparison.\n\n"
     << "| obstacle | height (mm) | A vs B | both / only A / only B / neither | A - B [95 %] | McNemar p |\n"
     << "|---|---|---|---|---|---|\n";
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    std::vector<double> heights;
    for (const config::TrialPoint& t : trials)
      if (t.obstacle == o && (heights.empty() || heights.back() != t.height_m)) heights.push_back(t.height_m);
    for (double h : heights)
      for (std::size_t a = 0; a < study.modes.size(); ++a)
        for (std::size_t b = a + 1; b < study.modes.size(); ++b) {
          const auto& ra = by.at({o, h, study.modes[a]});
          const auto& rb = by.at({o, h, study.modes[b]});
          std::vector<bool> va, vb;
          for (const auto& [k, ok] : ra) {
            va.push_back(ok);
            vb.push_back(rb.at(k));
          }
          const stats::PairedCounts pc = stats::count_pairs(va, vb);
          const stats::PairedRateDifference d = stats::paired_rate_difference(pc);
          md << "| " << study.obstacles[o].name << " | " << mm(h) << " | " << config::to_string(study.modes[a]) << " vs "
             << config::to_string(study.modes[b]) << " | " << pc.both << " / " << pc.only_a << " / " << pc.only_b << " / "
             << pc.neither << " | " << format("%+.2f [%+.2f, %+.2f]", d.difference, d.low, d.high) << " | "
             << format("%.2g", d.mcnemar_p) << " |\n";
        }
  }
  md << "\n";
}

void report_outcomes(std::ostream& md, const config::Study& study, const std::vector<Point>& points) {
  md << "## Outcomes\n\n| obstacle | height (mm) | rescue | trials | passed |";
  for (sim::Outcome f : kFailures) md << " " << sim::to_string(f) << " |";
  md << "\n|---|---|---|---|---|";
  for (std::size_t k = 0; k < kFailures.size(); ++k) md << "---|";
  md << "\n";
  for (const Point& p : points) {
    md << "| " << study.obstacles[p.obstacle].name << " | " << mm(p.height_m) << " | " << config::to_string(p.mode)
       << " | " << p.trials << " | " << p.negotiated << " |";
    for (sim::Outcome f : kFailures) md << " " << p.failures.at(sim::to_string(f)) << " |";
    md << "\n";
  }
}

// The artefact check (artefact.hpp): per obstacle, height and mode with a failure, how many held
// at both reruns and how many were numerical artefacts; the totals per obstacle and mode.
void report_artefacts(std::ostream& md, const config::Study& study, const std::vector<Point>& points) {
  md << "\n## Artefact check\n\n";
  if (!study.artefact_check) {
    md << "Not run (the study's artefact_check: false): the failures above are counted unchecked.\n";
    return;
  }
  md << "Every failure is run again at half the time step (sim.tick_hz doubled, the control and recording periods "
        "kept) and at a converged solver setting (Bullet: 300 solver iterations; the direct solver: a hundredth of "
        "its tolerance, four times its iterations); src/study/include/inpipe/study/artefact.hpp. A failure that "
        "either rerun does not repeat (the rerun passes) is a numerical artefact; one that both repeat held. The "
        "rates above count the recorded outcome; without the artefacts a point's robot failures are its held ones. "
        "Each rerun's outcome is in trials.csv (half_step_outcome, converged_solver_outcome, artefact_check).\n\n";
  int failed = 0, held = 0, artefacts = 0;
  for (const Point& p : points) {
    failed += p.trials - p.negotiated;
    held += p.held;
    artefacts += p.artefacts;
  }
  if (failed == 0) {
    md << "(No failures to check.)\n";
    return;
  }
  md << "Failures checked: " << failed << "; held at both reruns: " << held << "; numerical artefacts: " << artefacts
     << ".\n\n| obstacle | height (mm) | rescue | failures | held | artefacts |\n|---|---|---|---|---|---|\n";
  for (const Point& p : points)
    if (p.trials > p.negotiated)
      md << "| " << study.obstacles[p.obstacle].name << " | " << mm(p.height_m) << " | " << config::to_string(p.mode)
         << " | " << p.trials - p.negotiated << " | " << p.held << " | " << p.artefacts << " |\n";
  md << "\nPer obstacle and mode (held / artefacts of the failures, all heights):\n\n";
  mode_header(md, study, "obstacle");
  for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
    md << "| " << study.obstacles[o].name << " |";
    for (config::RescueMode m : study.modes) {
      int f = 0, h = 0, a = 0;
      for (const Point& p : points)
        if (p.obstacle == o && p.mode == m) f += p.trials - p.negotiated, h += p.held, a += p.artefacts;
      md << " " << f << " failed: " << h << " held, " << a << " artefact" << (a == 1 ? "" : "s") << " |";
    }
    md << "\n";
  }
}

}  // namespace

std::string sweep_trials_csv(const std::string& columns, const Rows& rows, const fs::path& out,
                             const std::vector<std::string>& scenario_files) {
  const std::string inpipe = inpipe_binary();
  std::string s = columns + ",scenario,command\n";
  for (const auto& [i, row] : rows) {
    const std::string file = (out / scenario_files.at(i)).string();
    const std::string runs = (out / "runs" / fs::path(scenario_files.at(i)).stem()).string();
    s += row + "," + csv_field(file) + "," + csv_field(replay_command(inpipe, file, runs)) + "\n";
  }
  return s;
}

SweepReport write_sweep_report(const config::Study& study, bool quick, const std::vector<config::TrialPoint>& points,
                               const Rows& rows, const std::string& columns, const fs::path& out) {
  SweepReport rep;
  try {
    analysis::require_gnuplot();
  } catch (const InputError&) {
    rep.no_plot = "plots skipped: gnuplot is not on PATH (install the Debian package gnuplot-nox)";
  }
  const std::vector<Point> agg = aggregate(points, rows, columns);
  rep.sweep_csv = sweep_csv(study, agg);
  rep.table = terminal_table(study, quick, agg);
  write_file(out / "sweep.csv", rep.sweep_csv);
  std::ostringstream md;
  report_intro(md, study, quick, points.size());
  make_directory(out / "plots");
  report_rates(md, out, study, quick, agg, rep.no_plot);
  summary_table(md, study, agg, "Critical height (negotiation rate 50 %, linear between swept heights; in brackets where the Wilson 95 % band's lower and upper edges cross 50 %)", critical_cell);
  summary_table(md, study, agg, "Largest height negotiated in every trial (and at every lower height)", largest_cell);
  report_paired(md, study, points, rows, columns);
  report_outcomes(md, study, agg);
  report_artefacts(md, study, agg);
  write_file(out / "report.md", md.str());
  return rep;
}

}  // namespace inpipe::study
