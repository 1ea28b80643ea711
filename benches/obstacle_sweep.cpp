// obstacle_sweep: negotiation rate against obstacle height, per obstacle kind and rescue mode.
//
// Runs the trials of a study (config/study.hpp; the compiled-in benches/studies/default.yaml, or
// STUDY.yaml): for each obstacle kind, each height, each rescue mode, `seeds` trials; replicate k
// of the p-th (obstacle, height) point has seed derive_seed(study seed, p * seeds + k) in every mode
// (paired draws). Each trial builds its own assets (they depend on the
// obstacle) and runs the full loop; results are stored by trial index, so every file below is the
// same byte for byte on any number of threads. Writes into DIR:
//   sweep.csv     one row per (obstacle, height, rescue mode): trials, negotiated, rate, Wilson 95 %
//                 interval, and the count of each failure outcome
//   trials.csv    one row per trial: its seed, outcome, and the command that replays it
//   trials/NNNN.yaml  each trial's resolved scenario (config::write_resolved_yaml)
//   report.md     rate-against-height plots with interval bands (plots/, gnuplot), the critical
//                 height (rate 50 %, interpolated) per mode, the failure outcomes
// Progress (done/total, trials/s, time left) goes to stderr when it is a terminal.
//
// usage: obstacle_sweep [STUDY.yaml] [--quick] [--threads T] [--out DIR]
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "inpipe/analysis/plot.hpp"
#include "bench_support.hpp"
#include "inpipe/config/scenario.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/report/rates.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using inpipe::bench::csv;
using inpipe::bench::inpipe_binary;

using namespace inpipe;
namespace fs = std::filesystem;

const char* const kUsage = "usage: obstacle_sweep [STUDY.yaml] [--quick] [--threads T] [--out DIR]";

// The failure outcomes, in the column order of sweep.csv.
const std::array<sim::Outcome, 5> kFailures{sim::Outcome::stuck, sim::Outcome::unstable, sim::Outcome::lost_contact,
                                            sim::Outcome::timeout, sim::Outcome::physics_fault};

struct Options {
  std::string study_file;  // "" = the embedded default study
  bool quick = false;
  int threads = 1;
  std::string out;         // "" = out/<study name>[_quick]
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--threads") {
      if (i + 1 >= argc) throw InputError("<command line>", "--threads", "needs a value: an integer in [1, 256]");
      const std::string v = argv[++i];
      char* end = nullptr;
      const long t = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || t < 1 || t > 256)
        throw InputError("<command line>", "--threads", "must be an integer in [1, 256], got \"" + v + "\"");
      o.threads = static_cast<int>(t);
    } else if (a == "--out") {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty())
        throw InputError("<command line>", "--out", "needs a directory");
      o.out = argv[++i];
    } else if (o.study_file.empty() && !a.empty() && a[0] != '-') {
      o.study_file = a;
    } else {
      throw InputError("<command line>", a, std::string("unknown argument; ") + kUsage);
    }
  }
  return o;
}

struct TrialResult {
  sim::Outcome outcome = sim::Outcome::timeout;
  std::string detail;
  double distance_m = 0.0, sim_time_s = 0.0;
  int rescue_activations = 0;
  double max_abs_pitch_deg = 0.0, max_abs_yaw_deg = 0.0;  // including the start-up transient
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string mm(double m) { return fmt("%.6g", m * 1000.0); }


// A word for /bin/sh: as is when it is plain, single-quoted otherwise.
std::string sh_word(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                       "0123456789_-./+:=") == std::string::npos;
  if (plain) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.good()) throw InputError(p.string(), "--out", "cannot write this file");
}


std::string trial_name(std::size_t index, std::size_t total) {
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total ? total - 1 : 0).size()));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*zu", width, index);
  return buf;
}

// One row of sweep.csv.
struct Point {
  std::size_t obstacle = 0;
  double height_m = 0.0;
  config::RescueMode mode = config::RescueMode::off;
  int trials = 0, negotiated = 0;
  std::map<sim::Outcome, int> failures;
  report::RateInterval ci;
};

std::string critical_text(const report::CriticalHeight& c) {
  switch (c.kind) {
    case report::CriticalHeight::Kind::within: return fmt("%.2f mm", c.height_m * 1000.0);
    case report::CriticalHeight::Kind::below_range: return "< " + mm(c.height_m) + " mm (below 50 % at the lowest height)";
    case report::CriticalHeight::Kind::above_range: return "> " + mm(c.height_m) + " mm (at or above 50 % at every height)";
    case report::CriticalHeight::Kind::none: break;
  }
  return "-";
}

// Rate against height with interval bands, one curve per mode; "" when written, else why not.
std::string plot_obstacle(const fs::path& dir, const config::Study& study, std::size_t o, const std::vector<Point>& points) {
  const std::string name = study.obstacles[o].name;
  std::ostringstream dat;
  dat << "# " << name << ": negotiation rate against height, one block per rescue mode\n"
      << "# height_mm rate ci_low ci_high\n";
  for (config::RescueMode mode : study.modes) {
    dat << "# rescue " << config::to_string(mode) << "\n";
    for (const Point& p : points)
      if (p.obstacle == o && p.mode == mode)
        dat << mm(p.height_m) << " " << fmt("%.6f", p.ci.rate) << " " << fmt("%.6f", p.ci.low) << " "
            << fmt("%.6f", p.ci.high) << "\n";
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
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options opt = parse_args(argc, argv);
    const config::Study study = opt.study_file.empty() ? config::default_study() : config::load_study_file(opt.study_file);
    const std::vector<config::TrialPoint> trials = config::study_trials(study, opt.quick);
    const fs::path out = opt.out.empty() ? fs::path("out") / (study.name + (opt.quick ? "_quick" : "")) : fs::path(opt.out);
    std::error_code ec;
    fs::create_directories(out / "trials", ec);
    if (ec || !fs::is_directory(out / "trials"))
      throw InputError((out / "trials").string(), "--out", "cannot create this directory");
    bool have_gnuplot = true;
    std::string no_plot;
    try {
      analysis::require_gnuplot();
    } catch (const InputError& e) {
      have_gnuplot = false;
      no_plot = "plots skipped: gnuplot is not on PATH (install the Debian package gnuplot-nox)";
    }

    // The trials, on opt.threads workers taking the next index; results by index.
    const std::size_t total = trials.size();
    std::vector<TrialResult> results(total);
    std::vector<std::exception_ptr> errors(total);
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> failed{false};
    const auto worker = [&]() {
      for (;;) {
        const std::size_t i = next.fetch_add(1);
        if (i >= total || failed) return;
        try {
          const config::Scenario sc = config::trial_scenario(study, trials[i]);
          write_file(out / "trials" / (trial_name(i, total) + ".yaml"), config::write_resolved_yaml(sc));
          const sim::Assets assets = sim::build_assets(sc);
          const sim::RunResult r = sim::run(assets);
          TrialResult& t = results[i];
          t.outcome = r.outcome;
          t.detail = r.outcome_detail;
          t.distance_m = r.distance_m;
          t.sim_time_s = r.sim_time_s;
          t.rescue_activations = r.rescue_activations;
          t.max_abs_pitch_deg = r.max_abs_pitch_deg_all;
          t.max_abs_yaw_deg = r.max_abs_yaw_deg_all;
        } catch (...) {
          errors[i] = std::current_exception();
          failed = true;
        }
        ++done;
      }
    };
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    const int nthreads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt.threads), std::max<std::size_t>(total, 1)));
    for (int k = 0; k < nthreads; ++k) pool.emplace_back(worker);
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    if (tty) {
      while (done < total && !failed) {
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        const std::size_t d = done;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = el > 0 ? d / el : 0.0;
        std::fprintf(stderr, "\robstacle_sweep: %zu/%zu trials, %.2f trials/s, %s left   ", d, total, rate,
                     d > 0 ? fmt("%.0f s", (total - d) / rate).c_str() : "?");
        std::fflush(stderr);
      }
      std::fprintf(stderr, "\n");
    }
    for (std::thread& t : pool) t.join();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);  // the lowest trial index that failed

    // Aggregate: one point per (obstacle, height, mode), in the trials' order.
    std::vector<Point> points;
    for (std::size_t i = 0; i < total; ++i) {
      const config::TrialPoint& t = trials[i];
      if (points.empty() || points.back().obstacle != t.obstacle || points.back().height_m != t.height_m ||
          points.back().mode != t.mode) {
        Point p;
        p.obstacle = t.obstacle;
        p.height_m = t.height_m;
        p.mode = t.mode;
        for (sim::Outcome f : kFailures) p.failures[f] = 0;
        points.push_back(p);
      }
      Point& p = points.back();
      ++p.trials;
      if (results[i].outcome == sim::Outcome::passed) ++p.negotiated;
      else ++p.failures[results[i].outcome];
    }
    for (Point& p : points) p.ci = report::wilson_interval(p.negotiated, p.trials);

    std::ostringstream sweep;
    sweep << "obstacle,height_mm,rescue,trials,negotiated,rate,ci_low,ci_high";
    for (sim::Outcome f : kFailures) sweep << "," << sim::to_string(f);
    sweep << "\n";
    for (const Point& p : points) {
      sweep << study.obstacles[p.obstacle].name << "," << mm(p.height_m) << "," << config::to_string(p.mode) << ","
            << p.trials << "," << p.negotiated << "," << fmt("%.4f", p.ci.rate) << "," << fmt("%.4f", p.ci.low) << ","
            << fmt("%.4f", p.ci.high);
      for (sim::Outcome f : kFailures) sweep << "," << p.failures.at(f);
      sweep << "\n";
    }
    write_file(out / "sweep.csv", sweep.str());

    const std::string inpipe = inpipe_binary();
    std::ostringstream tcsv;
    tcsv << "trial,obstacle,height_mm,rescue,replicate,seed,outcome,distance_m,sim_time_s,rescue_activations,"
            "max_abs_pitch_deg,max_abs_yaw_deg,outcome_detail,scenario,command\n";
    for (std::size_t i = 0; i < total; ++i) {
      const config::TrialPoint& t = trials[i];
      const TrialResult& r = results[i];
      const std::string name = trial_name(i, total);
      const std::string file = (out / "trials" / (name + ".yaml")).string();
      const std::string cmd = inpipe + " run " + sh_word(file) + " --out " + sh_word((out / "runs" / name).string());
      tcsv << i << "," << study.obstacles[t.obstacle].name << "," << mm(t.height_m) << "," << config::to_string(t.mode)
           << "," << t.replicate << "," << t.seed << "," << sim::to_string(r.outcome) << "," << fmt("%.4f", r.distance_m)
           << "," << fmt("%.3f", r.sim_time_s) << "," << r.rescue_activations << "," << fmt("%.3f", r.max_abs_pitch_deg)
           << "," << fmt("%.3f", r.max_abs_yaw_deg) << "," << csv(r.detail) << "," << csv(file) << "," << csv(cmd)
           << "\n";
    }
    write_file(out / "trials.csv", tcsv.str());

    // The report.
    std::ostringstream md;
    md << "# Obstacle sweep: " << study.name << (opt.quick ? " (quick)" : "") << "\n\n"
       << "Study `" << study.source_file << "`, base scenario `"
       << (study.base_scenario_file.empty() ? std::string("<embedded default>") : study.base_scenario_file) << "` ("
       << study.base.name << "). " << total << " trials (" << (opt.quick ? study.quick_seeds : study.seeds)
       << " seeds per point; replicate k of the p-th (obstacle, height) point has seed derive_seed(" << study.seed
       << ", p * " << (opt.quick ? study.quick_seeds : study.seeds) << " + k) in every rescue mode) on " << nthreads
       << " thread"
       << (nthreads == 1 ? "" : "s") << ": " << fmt("%.1f", wall_s) << " s wall, " << fmt("%.2f", total / wall_s)
       << " trials/s.\n\n"
       << "Each trial: the obstacle starts at s = " << fmt("%g", study.obstacle_at_s_m) << " m; the goal is the body centre "
       << fmt("%g", study.goal_past_obstacle_m) << " m past its far end; timeout = settle + speed ramp + drive at "
       << "the goal speed + " << fmt("%g", study.timeout_margin_s) << " s. Flow "
       << (study.base.flow.speed_fitted ? std::string("fitted") : fmt("%g", study.base.flow.speed_mps) + " m/s") << " "
       << config::to_string(study.base.flow.direction)
       << ", goal speed " << fmt("%g", study.base.goal.speed_mps) << " m/s, rescue.two_wheel_balance "
       << (study.base.rescue.two_wheel_balance ? "on" : "off") << ". Negotiated = outcome `passed`. "
       << "Intervals are Wilson 95 %. Replay any trial with the command in `trials.csv`.\n\n";
    md << "## Negotiation rate against height\n\n";
    fs::create_directories(out / "plots", ec);
    for (std::size_t o = 0; o < study.obstacles.size(); ++o) {
      const config::StudyObstacle& ob = study.obstacles[o];
      md << "### " << ob.name << " (roll " << fmt("%g", ob.roll_rad * 180.0 / M_PI) << " deg)\n\n";
      if (have_gnuplot) {
        plot_obstacle(out / "plots", study, o, points);
        md << "![" << ob.name << "](plots/" << ob.name << ".png)\n\n";
      } else {
        md << "(" << no_plot << ")\n\n";
      }
      md << "| height (mm) |";
      for (config::RescueMode m : study.modes) md << " " << config::to_string(m) << " |";
      md << "\n|---|";
      for (std::size_t k = 0; k < study.modes.size(); ++k) md << "---|";
      md << "\n";
      for (double h : opt.quick ? ob.quick_heights_m : ob.heights_m) {
        md << "| " << mm(h) << " |";
        for (config::RescueMode m : study.modes)
          for (const Point& p : points)
            if (p.obstacle == o && p.height_m == h && p.mode == m)
              md << " " << p.negotiated << "/" << p.trials << " = " << fmt("%.2f", p.ci.rate) << " ["
                 << fmt("%.2f", p.ci.low) << ", " << fmt("%.2f", p.ci.high) << "] |";
        md << "\n";
      }
      md << "\n";
    }
    // One table per summary: a row per obstacle, a column per mode; `cell` reads that obstacle's
    // points of one mode, in height order.
    const auto summary_table = [&](const std::string& title,
                                   const std::function<std::string(const std::vector<const Point*>&)>& cell) {
      md << "## " << title << "\n\n| obstacle |";
      for (config::RescueMode m : study.modes) md << " " << config::to_string(m) << " |";
      md << "\n|---|";
      for (std::size_t k = 0; k < study.modes.size(); ++k) md << "---|";
      md << "\n";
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
    };
    summary_table("Critical height (negotiation rate 50 %, linear between swept heights)",
                  [](const std::vector<const Point*>& series) {
                    std::vector<double> hs, rs;
                    for (const Point* p : series) {
                      hs.push_back(p->height_m);
                      rs.push_back(p->ci.rate);
                    }
                    return critical_text(report::critical_height(hs, rs));
                  });
    summary_table("Largest height negotiated in every trial (and at every lower height)",
                  [](const std::vector<const Point*>& series) {
                    std::vector<double> hs;
                    std::vector<int> ns, ts;
                    for (const Point* p : series) {
                      hs.push_back(p->height_m);
                      ns.push_back(p->negotiated);
                      ts.push_back(p->trials);
                    }
                    const std::optional<double> h = report::largest_height_always_negotiated(hs, ns, ts);
                    return h ? mm(*h) + " mm" : "none (lost at " + mm(hs.front()) + " mm)";
                  });
    md << "## Outcomes\n\n| obstacle | height (mm) | rescue | trials | passed |";
    for (sim::Outcome f : kFailures) md << " " << sim::to_string(f) << " |";
    md << "\n|---|---|---|---|---|";
    for (std::size_t k = 0; k < kFailures.size(); ++k) md << "---|";
    md << "\n";
    for (const Point& p : points) {
      md << "| " << study.obstacles[p.obstacle].name << " | " << mm(p.height_m) << " | " << config::to_string(p.mode)
         << " | " << p.trials << " | " << p.negotiated << " |";
      for (sim::Outcome f : kFailures) md << " " << p.failures.at(f) << " |";
      md << "\n";
    }
    write_file(out / "report.md", md.str());

    std::printf("obstacle_sweep: %zu trials in %.1f s on %d thread%s (%.2f trials/s); wrote %s/{sweep.csv,trials.csv,report.md}\n",
                total, wall_s, nthreads, nthreads == 1 ? "" : "s", total / wall_s, out.string().c_str());
    if (!have_gnuplot) std::printf("obstacle_sweep: %s\n", no_plot.c_str());
    std::printf("%s", sweep.str().c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "obstacle_sweep: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obstacle_sweep: internal error: %s\n", e.what());
    return 1;
  }
}
