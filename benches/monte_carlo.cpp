// monte_carlo: outcome rates of a robot whose parameters and surroundings are uncertain.
//
// Runs the trials of a Monte Carlo study (config/mc_study.hpp; benches/studies/monte_carlo*.yaml):
// trial i draws each uncertain parameter from its distribution with seeds derived from the study
// seed and i, applies the values to a copy of the base scenario, builds its assets and runs the full
// loop. Every trial's row depends only on (study, i), so trials.csv is the same byte for byte on any
// number of threads, any sharding, and across interruptions. Writes into DIR:
//   shard.meta     the study's name, file and hash, the number of trials, this shard (i/N)
//   rows.csv       one line per finished trial, appended and flushed as it finishes (any order):
//                  the resume journal. A rerun with the same --out reads it and skips those trials.
//   trials/NNNNNN.yaml  each trial's resolved scenario: `inpipe run DIR/trials/NNNNNN.yaml` replays it
//   trials.csv     when every trial of the shard is done: the header and rows.csv sorted by trial
//   report.md      outcome rates (Wilson 95 %), what separates failures from passes, the worst
//                  trials with their replay commands, plots (plots/, gnuplot; skipped without it)
// A trial that throws anything but an InputError is recorded as outcome `error` (the message in
// outcome_detail) and the others go on; an InputError (the drawn values make an invalid scenario)
// stops the run with exit 2.
//
// Sharding: shard i/N runs the trial indices k with k mod N == i (round robin, so every shard gets
// a similar mix of the study). `monte_carlo merge DIR... --out DIR` checks that the shards hold the
// same study (hash and trial count) and together every index exactly once, and writes the merged
// DIR as one unsharded run would (the same trials.csv byte for byte).
//
// usage: monte_carlo STUDY.yaml [--trials N] [--threads T] [--shard i/N] --out DIR
//        monte_carlo merge DIR... --out DIR
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "inpipe/analysis/plot.hpp"
#include "bench_support.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/scenario.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/report/rates.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using inpipe::bench::csv;
using inpipe::bench::csv_fields;
using inpipe::bench::inpipe_binary;

using namespace inpipe;
namespace fs = std::filesystem;

const char* const kUsage =
    "usage: monte_carlo STUDY.yaml [--trials N] [--threads T] [--shard i/N] --out DIR | "
    "monte_carlo merge DIR... --out DIR";
const char* const kMetaName = "shard.meta";
const char* const kRowsName = "rows.csv";
const char* const kMetaFormat = "inpipe-monte-carlo-shard 1";
// The outcomes in report order: the monitor's six and `error` (a trial that threw).
const std::vector<std::string> kOutcomes{"passed", "stuck", "lost_contact", "unstable", "timeout", "physics_fault", "error"};
// Trials listed as the worst in report.md. Assumed: 5, as the issue suggests; enough to replay.
constexpr std::size_t kWorst = 5;

[[noreturn]] void bad_arg(const std::string& key, const std::string& what) {
  throw InputError("<command line>", key, what);
}

long parse_long(const std::string& key, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  const long t = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || t < lo || t > hi)
    bad_arg(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got \"" + v + "\"");
  return t;
}

struct Options {
  bool merge = false;
  std::string study_file;
  std::vector<std::string> inputs;  // merge
  int trials = 0;                   // 0: the study's
  int threads = 1;
  int shard = 0, shards = 1;
  std::string out;
};

Options parse_args(int argc, char** argv) {
  Options o;
  int i = 1;
  if (argc > 1 && std::string(argv[1]) == "merge") {
    o.merge = true;
    i = 2;
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty()) bad_arg(a, std::string("needs a value: ") + what);
      return argv[++i];
    };
    if (a == "--out") {
      o.out = value("a directory");
    } else if (!o.merge && a == "--trials") {
      o.trials = static_cast<int>(parse_long(a, value("an integer in [1, 1000000]"), 1, 1000000));
    } else if (!o.merge && a == "--threads") {
      o.threads = static_cast<int>(parse_long(a, value("an integer in [1, 256]"), 1, 256));
    } else if (!o.merge && a == "--shard") {
      const std::string v = value("i/N, 0 <= i < N");
      const std::size_t slash = v.find('/');
      if (slash == std::string::npos) bad_arg(a, "must be i/N with 0 <= i < N, got \"" + v + "\"");
      o.shards = static_cast<int>(parse_long(a, v.substr(slash + 1), 1, 100000));
      o.shard = static_cast<int>(parse_long(a, v.substr(0, slash), 0, o.shards - 1));
    } else if (!a.empty() && a[0] != '-') {
      if (o.merge) o.inputs.push_back(a);
      else if (o.study_file.empty()) o.study_file = a;
      else bad_arg(a, std::string("a second study file; ") + kUsage);
    } else {
      bad_arg(a, std::string("unknown argument; ") + kUsage);
    }
  }
  if (o.out.empty()) bad_arg("--out", std::string("is required; ") + kUsage);
  if (o.merge && o.inputs.empty()) bad_arg("merge", "needs at least one shard directory");
  if (!o.merge && o.study_file.empty()) bad_arg("STUDY.yaml", std::string("is required; ") + kUsage);
  return o;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}



std::string sh_word(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                       "0123456789_-./+:=") == std::string::npos;
  if (plain) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  // Written beside and renamed, so that an interrupted write never leaves half a file.
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.good()) throw InputError(p.string(), "--out", "cannot write this file");
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) throw InputError(p.string(), "--out", "cannot write this file: " + ec.message());
}


// Six digits: a million trials at most (--trials' bound).
std::string trial_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu", index);
  return buf;
}

// ---- shard metadata ----

struct Meta {
  std::string study_name, study_file, study_hash, header;
  std::size_t trials = 0;
  int shard = 0, shards = 1;
};

std::string meta_text(const Meta& m) {
  std::ostringstream o;
  o << kMetaFormat << "\nstudy_name: " << m.study_name << "\nstudy_file: " << m.study_file
    << "\nstudy_hash: " << m.study_hash << "\ntrials: " << m.trials << "\nshard: " << m.shard << "/" << m.shards
    << "\nsharding: round_robin (trial k belongs to shard k mod N)\ncolumns: " << m.header << "\n";
  return o.str();
}

Meta read_meta(const fs::path& dir) {
  const fs::path p = dir / kMetaName;
  std::error_code ec;
  if (!fs::exists(p, ec)) throw InputError(p.string(), "", "missing: not the output of a monte_carlo run");
  std::istringstream in(read_file(p));
  std::string line;
  std::getline(in, line);
  if (line != kMetaFormat) throw InputError(p.string(), "", "not a monte_carlo shard file (first line \"" + line + "\")");
  Meta m;
  std::map<std::string, std::string> kv;
  while (std::getline(in, line)) {
    const std::size_t c = line.find(": ");
    if (c != std::string::npos) kv[line.substr(0, c)] = line.substr(c + 2);
  }
  for (const char* k : {"study_name", "study_file", "study_hash", "trials", "shard", "columns"})
    if (!kv.count(k)) throw InputError(p.string(), k, "missing");
  m.study_name = kv["study_name"];
  m.study_file = kv["study_file"];
  m.study_hash = kv["study_hash"];
  m.header = kv["columns"];
  m.trials = static_cast<std::size_t>(parse_long("trials", kv["trials"], 1, 1000000));
  const std::string s = kv["shard"];
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos) throw InputError(p.string(), "shard", "expected i/N");
  m.shards = static_cast<int>(parse_long("shard", s.substr(slash + 1), 1, 100000));
  m.shard = static_cast<int>(parse_long("shard", s.substr(0, slash), 0, m.shards - 1));
  return m;
}

// The rows of a rows.csv journal by trial index. A last line without its line break (a run killed
// while writing it) is cut off the file; a row of another shard or a repeated index is an error.
std::map<std::size_t, std::string> read_rows(const fs::path& dir, const Meta& m, bool repair) {
  std::map<std::size_t, std::string> rows;
  const fs::path p = dir / kRowsName;
  std::error_code ec;
  if (!fs::exists(p, ec)) return rows;
  std::string text = read_file(p);
  const std::size_t end = text.rfind('\n');
  const std::size_t keep = end == std::string::npos ? 0 : end + 1;
  if (keep != text.size()) {
    if (repair) fs::resize_file(p, keep);
    text.resize(keep);
  }
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string first = line.substr(0, line.find(','));
    char* e = nullptr;
    const unsigned long long k = std::strtoull(first.c_str(), &e, 10);
    if (first.empty() || *e != '\0' || k >= m.trials || static_cast<int>(k % m.shards) != m.shard)
      throw InputError(p.string(), "line " + std::to_string(n),
                       "trial index \"" + first + "\" does not belong to shard " + std::to_string(m.shard) + "/" +
                           std::to_string(m.shards) + " of " + std::to_string(m.trials) + " trials");
    if (!rows.emplace(static_cast<std::size_t>(k), line).second)
      throw InputError(p.string(), "line " + std::to_string(n), "trial " + first + " recorded twice");
  }
  return rows;
}

// ---- the report, from the trials table alone (so that merge writes the same one) ----

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // by trial index
  std::vector<std::size_t> params;             // columns of the parameters
  std::size_t c_outcome = 0, c_pitch = 0, c_yaw = 0, c_detail = 0, c_trial = 0;
};

Table make_table(const std::string& header, const std::map<std::size_t, std::string>& rows) {
  Table t;
  t.header = csv_fields(header);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    check(it != t.header.end(), "trials.csv has its columns");
    return static_cast<std::size_t>(it - t.header.begin());
  };
  t.c_trial = col("trial");
  t.c_outcome = col("outcome");
  t.c_pitch = col("max_abs_pitch_deg");
  t.c_yaw = col("max_abs_yaw_deg");
  t.c_detail = col("outcome_detail");
  for (std::size_t c = col("seed") + 1; c < t.c_outcome; ++c) t.params.push_back(c);
  for (const auto& kv : rows) t.rows.push_back(csv_fields(kv.second));
  return t;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

std::string plot_parameter(const fs::path& dir, const std::string& study, const Table& t, std::size_t c) {
  const std::string name = t.header[c];
  std::string file = name;
  for (char& ch : file)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  std::ostringstream dat;
  dat << "# " << name << " against max |angle| after the transient; block 0 passed, block 1 failed\n";
  for (int failed = 0; failed < 2; ++failed) {
    dat << "# " << (failed ? "failed" : "passed") << "\n";
    for (const auto& r : t.rows)
      if ((r[t.c_outcome] != "passed") == (failed == 1))
        dat << r[c] << " " << fmt("%.3f", std::max(num(r[t.c_pitch]), num(r[t.c_yaw]))) << "\n";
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
  for (const auto& r : t.rows) fails += r[t.c_outcome] != "passed";
  const bool any_pass = fails < static_cast<int>(t.rows.size()), any_fail = fails > 0;
  if (any_pass) gp << "'" << file << ".dat' index 0 using 1:($2>0.001?$2:0.001) with points pt 7 ps 1 lc rgb '#1e8449' title 'passed'";
  if (any_pass && any_fail) gp << ", \\\n     ";
  if (any_fail) gp << "'" << file << ".dat' index 1 using 1:($2>0.001?$2:0.001) with points pt 9 ps 1.3 lc rgb '#c0392b' title 'failed'";
  gp << "\n";
  analysis::run_gnuplot(dir.string(), file + ".gp", gp.str(), {file + ".png"});
  return file + ".png";
}

std::string report_md(const Meta& meta, const Table& t, const fs::path& out, const std::string& how) {
  std::ostringstream md;
  const std::size_t n = t.rows.size();
  md << "# Monte Carlo: " << meta.study_name << "\n\n"
     << "Study `" << meta.study_file << "` (hash " << meta.study_hash << "), " << n << " trials; " << how << "\n\n"
     << "Trial i runs with seed derive_seed(study seed, i); each parameter is drawn from its own stream under that "
        "seed (src/config/mc_study.hpp). Intervals are Wilson 95 %. A failure is any outcome but `passed`.\n\n";
  md << "## Outcome rates\n\n| outcome | trials | rate | Wilson 95 % |\n|---|---|---|---|\n";
  std::map<std::string, int> count;
  for (const auto& r : t.rows) ++count[r[t.c_outcome]];
  for (const std::string& o : kOutcomes) {
    const int k = count.count(o) ? count[o] : 0;
    const report::RateInterval ci = report::wilson_interval(k, static_cast<int>(n));
    md << "| " << o << " | " << k << " | " << fmt("%.3f", ci.rate) << " | [" << fmt("%.3f", ci.low) << ", "
       << fmt("%.3f", ci.high) << "] |\n";
  }
  const int passed = count.count("passed") ? count["passed"] : 0;
  const int failed = static_cast<int>(n) - passed;

  md << "\n## What separates failures from passes\n\n"
     << "Per parameter: the mean among passed and among failed trials, and the standardized difference "
        "d = (mean failed - mean passed) / pooled standard deviation (|d| > 0.8 is a large separation, below 0.2 "
        "none; with few failures it is noisy). Then the pass rate in each quarter of the trials ordered by the "
        "parameter (ties broken by trial index), with the quarter's value range.\n\n"
     << "| parameter | mean passed | mean failed | d | pass rate by quarter (low -> high) |\n|---|---|---|---|---|\n";
  for (std::size_t c : t.params) {
    std::vector<double> p, f;
    std::vector<std::pair<double, bool>> all;
    for (const auto& r : t.rows) {
      const double v = num(r[c]);
      const bool ok = r[t.c_outcome] == "passed";
      (ok ? p : f).push_back(v);
      all.push_back({v, ok});  // rows are by index, so a stable sort breaks ties by index
    }
    const auto mean = [](const std::vector<double>& v) {
      return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    };
    const auto ss = [](const std::vector<double>& v, double m) {
      double s = 0;
      for (double x : v) s += (x - m) * (x - m);
      return s;
    };
    const double mp = mean(p), mf = mean(f);
    std::string d = "-";
    if (p.size() + f.size() > 2 && !p.empty() && !f.empty()) {
      const double pooled = std::sqrt((ss(p, mp) + ss(f, mf)) / (p.size() + f.size() - 2));
      d = pooled > 0 ? fmt("%+.2f", (mf - mp) / pooled) : "-";
    }
    md << "| " << t.header[c] << " | " << (p.empty() ? "-" : fmt("%.4g", mp)) << " | "
       << (f.empty() ? "-" : fmt("%.4g", mf)) << " | " << d << " |";
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (int q = 0; q < 4; ++q) {
      const std::size_t lo = all.size() * q / 4, hi = all.size() * (q + 1) / 4;
      if (hi <= lo) {
        md << " -" << (q < 3 ? ";" : "");
        continue;
      }
      int ok = 0;
      for (std::size_t j = lo; j < hi; ++j) ok += all[j].second;
      md << " " << ok << "/" << (hi - lo) << " [" << fmt("%.4g", all[lo].first) << ", " << fmt("%.4g", all[hi - 1].first)
         << "]" << (q < 3 ? ";" : "");
    }
    md << " |\n";
  }
  if (failed == 0) md << "\n(No failures: nothing separates them.)\n";
  if (passed == 0) md << "\n(No passes: every trial failed.)\n";

  md << "\n## Worst trials\n\nFailures first, then the largest max |pitch| or |yaw| after the transient; each "
        "with the command that replays it.\n\n";
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto angle = [&](std::size_t i) { return std::max(num(t.rows[i][t.c_pitch]), num(t.rows[i][t.c_yaw])); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = t.rows[a][t.c_outcome] != "passed", fb = t.rows[b][t.c_outcome] != "passed";
    if (fa != fb) return fa;
    return angle(a) > angle(b);
  });
  const std::string inpipe = inpipe_binary();
  for (std::size_t k = 0; k < std::min(kWorst, n); ++k) {
    const auto& r = t.rows[order[k]];
    const std::string name = trial_name(static_cast<std::size_t>(num(r[t.c_trial])));
    md << "- trial " << r[t.c_trial] << ": **" << r[t.c_outcome] << "**, max angle " << fmt("%.2f", angle(order[k]))
       << " deg";
    for (std::size_t c : t.params) md << ", " << t.header[c] << " = " << r[c];
    if (!r[t.c_detail].empty()) md << " (" << r[t.c_detail] << ")";
    md << "\n\n  `" << inpipe << " run " << sh_word((out / "trials" / (name + ".yaml")).string()) << " --out "
       << sh_word((out / "replay" / name).string()) << "`\n";
  }

  md << "\n## Plots\n\n";
  bool have_gnuplot = true;
  try {
    analysis::require_gnuplot();
  } catch (const InputError&) {
    have_gnuplot = false;
    md << "Plots skipped: gnuplot is not on PATH (install the Debian package gnuplot-nox).\n";
  }
  if (have_gnuplot) {
    std::error_code ec;
    fs::create_directories(out / "plots", ec);
    for (std::size_t c : t.params) {
      try {
        const std::string png = plot_parameter(out / "plots", meta.study_name, t, c);
        md << "![" << t.header[c] << "](plots/" << png << ")\n\n";
      } catch (const std::exception& e) {
        md << "Plot of " << t.header[c] << " failed: " << e.what() << "\n\n";
      }
    }
  }
  if (!have_gnuplot) std::fprintf(stderr, "monte_carlo: plots skipped: gnuplot is not on PATH (install gnuplot-nox)\n");
  return md.str();
}

std::string trials_csv(const std::string& header, const std::map<std::size_t, std::string>& rows) {
  std::string s = header + "\n";
  for (const auto& kv : rows) s += kv.second + "\n";
  return s;
}

// ---- run ----

std::string header_of(const config::McStudy& st) {
  std::string h = "trial,seed";
  for (const config::McParameter& p : st.parameters) h += "," + csv(p.name);
  h += ",outcome,distance_m,sim_time_s,max_abs_pitch_deg,max_abs_yaw_deg,max_abs_pitch_deg_all,max_abs_yaw_deg_all,"
       "rescue_activations,outcome_detail,scenario";
  return h;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

int run_study(const Options& opt) {
  const config::McStudy study = config::load_mc_study_file(opt.study_file);
  const std::size_t total = static_cast<std::size_t>(opt.trials > 0 ? opt.trials : study.trials);
  if (static_cast<std::size_t>(opt.shards) > total)
    bad_arg("--shard", "N = " + std::to_string(opt.shards) + " shards for " + std::to_string(total) + " trials: N must be <= the trials");
  const fs::path out(opt.out);
  std::error_code ec;
  fs::create_directories(out / "trials", ec);
  if (ec || !fs::is_directory(out / "trials")) throw InputError((out / "trials").string(), "--out", "cannot create this directory");

  Meta meta;
  meta.study_name = study.name;
  meta.study_file = study.source_file;
  meta.study_hash = study.hash;
  meta.trials = total;
  meta.shard = opt.shard;
  meta.shards = opt.shards;
  meta.header = header_of(study);
  if (fs::exists(out / kMetaName)) {
    const Meta old = read_meta(out);
    if (old.study_hash != meta.study_hash || old.trials != meta.trials || old.shard != meta.shard ||
        old.shards != meta.shards || old.header != meta.header)
      throw InputError((out / kMetaName).string(), "--out",
                       "this directory holds shard " + std::to_string(old.shard) + "/" + std::to_string(old.shards) +
                           " of " + std::to_string(old.trials) + " trials of study " + old.study_name + " (hash " +
                           old.study_hash + "), not shard " + std::to_string(meta.shard) + "/" +
                           std::to_string(meta.shards) + " of " + std::to_string(total) + " trials of " + study.name +
                           " (hash " + study.hash + "); give another --out or remove it");
  } else {
    write_file(out / kMetaName, meta_text(meta));
  }
  std::map<std::size_t, std::string> rows = read_rows(out, meta, true);
  const std::size_t resumed = rows.size();
  std::vector<std::size_t> todo;
  for (std::size_t k = static_cast<std::size_t>(opt.shard); k < total; k += static_cast<std::size_t>(opt.shards))
    if (!rows.count(k)) todo.push_back(k);
  std::size_t shard_total = resumed + todo.size();

  std::FILE* journal = std::fopen((out / kRowsName).c_str(), "ab");
  if (!journal) throw InputError((out / kRowsName).string(), "--out", "cannot open for appending");
  std::mutex mu;
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr input_error;
  std::size_t input_error_index = 0;
  const auto worker = [&]() {
    for (;;) {
      const std::size_t j = next.fetch_add(1);
      if (j >= todo.size() || stop) return;
      const std::size_t i = todo[j];
      std::ostringstream row;
      try {
        const std::vector<double> v = config::mc_draw(study, i);
        const config::Scenario sc = config::mc_trial_scenario(study, i, v);
        write_file(out / "trials" / (trial_name(i) + ".yaml"), config::write_resolved_yaml(sc));
        row << i << "," << sc.sim.seed;
        for (double x : v) row << "," << fmt("%.6g", x);
        try {
          const sim::Assets assets = sim::build_assets(sc);
          const sim::RunResult r = sim::run(assets);
          row << "," << sim::to_string(r.outcome) << "," << fmt("%.4f", r.distance_m) << "," << fmt("%.3f", r.sim_time_s)
              << "," << fmt("%.3f", r.max_abs_pitch_deg) << "," << fmt("%.3f", r.max_abs_yaw_deg) << ","
              << fmt("%.3f", r.max_abs_pitch_deg_all) << "," << fmt("%.3f", r.max_abs_yaw_deg_all) << ","
              << r.rescue_activations << "," << csv(one_line(r.outcome_detail));
        } catch (const InputError&) {
          throw;
        } catch (const std::exception& e) {
          row << ",error,0,0,0,0,0,0,0," << csv(one_line(std::string("exception: ") + e.what()));
        } catch (...) {
          row << ",error,0,0,0,0,0,0,0,exception of unknown type";
        }
        row << "," << csv("trials/" + trial_name(i) + ".yaml");
        const std::string line = row.str();
        std::lock_guard<std::mutex> lock(mu);
        std::fputs((line + "\n").c_str(), journal);
        std::fflush(journal);
        ::fdatasync(::fileno(journal));
        rows.emplace(i, line);
      } catch (const InputError&) {
        std::lock_guard<std::mutex> lock(mu);
        if (!input_error || i < input_error_index) {
          input_error = std::current_exception();
          input_error_index = i;
        }
        stop = true;
      } catch (const std::exception& e) {
        // Drawing or checking the trial's scenario failed for a reason of our own: a bug (exit 1).
        std::lock_guard<std::mutex> lock(mu);
        if (!input_error) {
          input_error = std::current_exception();
          input_error_index = i;
        }
        stop = true;
      }
      ++done;
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int nthreads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt.threads), std::max<std::size_t>(todo.size(), 1)));
  std::vector<std::thread> pool;
  for (int k = 0; k < nthreads; ++k) pool.emplace_back(worker);
  if (::isatty(STDERR_FILENO) == 1) {
    while (done < todo.size() && !stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      const std::size_t d = done;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = el > 0 ? d / el : 0.0;
      std::fprintf(stderr, "\rmonte_carlo: %zu/%zu trials, %.2f trials/s, %s left   ", resumed + d, shard_total, rate,
                   d > 0 ? fmt("%.0f s", (todo.size() - d) / rate).c_str() : "?");
      std::fflush(stderr);
    }
    std::fprintf(stderr, "\n");
  }
  for (std::thread& th : pool) th.join();
  std::fclose(journal);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (input_error) std::rethrow_exception(input_error);
  const std::size_t ran = todo.size();

  write_file(out / "trials.csv", trials_csv(meta.header, rows));
  const std::string how = "shard " + std::to_string(opt.shard) + "/" + std::to_string(opt.shards) + ", " +
                          std::to_string(ran) + " run here on " + std::to_string(nthreads) + " thread(s) in " +
                          fmt("%.1f", wall_s) + " s" + (resumed ? ", " + std::to_string(resumed) + " resumed from rows.csv" : "") + ".";
  write_file(out / "report.md", report_md(meta, make_table(meta.header, rows), out, how));
  std::printf("monte_carlo: %zu trials in %.1f s: %.2f trials/min on %d thread%s", ran, wall_s,
              wall_s > 0 ? ran / wall_s * 60.0 : 0.0, nthreads, nthreads == 1 ? "" : "s");
  if (resumed) std::printf(" (%zu more resumed from %s)", resumed, (out / kRowsName).c_str());
  std::printf("\nmonte_carlo: shard %d/%d of %zu trials; wrote %s/{trials.csv,report.md}\n", opt.shard, opt.shards, total,
              out.string().c_str());
  return 0;
}

int merge(const Options& opt) {
  const fs::path out(opt.out);
  std::vector<Meta> metas;
  std::map<std::size_t, std::string> rows;
  std::map<std::size_t, std::string> from;  // index -> shard directory
  std::error_code ec;
  for (const std::string& d : opt.inputs) {
    if (fs::exists(out, ec) && fs::equivalent(out, d, ec))
      bad_arg("--out", "is one of the shard directories (" + d + "); give a new directory");
    const Meta m = read_meta(d);
    if (!metas.empty()) {
      const Meta& f = metas.front();
      if (m.study_hash != f.study_hash || m.trials != f.trials || m.header != f.header)
        throw InputError((fs::path(d) / kMetaName).string(), "study_hash",
                         "shard of study " + m.study_name + " (hash " + m.study_hash + ", " + std::to_string(m.trials) +
                             " trials), but " + opt.inputs.front() + " holds study " + f.study_name + " (hash " +
                             f.study_hash + ", " + std::to_string(f.trials) + " trials): not the same study");
    }
    metas.push_back(m);
    for (auto& kv : read_rows(d, m, false)) {
      if (from.count(kv.first))
        throw InputError(d, "trial " + std::to_string(kv.first), "also in " + from[kv.first] + ": a trial index given twice");
      from[kv.first] = d;
      rows.emplace(kv.first, kv.second);
    }
  }
  const Meta& first = metas.front();
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < first.trials; ++k)
    if (!rows.count(k)) missing.push_back(k);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t j = 0; j < std::min<std::size_t>(missing.size(), 10); ++j) list += (j ? ", " : "") + std::to_string(missing[j]);
    if (missing.size() > 10) list += ", ...";
    throw InputError("<command line>", "merge", std::to_string(missing.size()) + " of " + std::to_string(first.trials) +
                                                    " trial indices are missing (" + list +
                                                    "): a shard not given, or not finished (rerun it to resume)");
  }
  fs::create_directories(out / "trials", ec);
  if (ec || !fs::is_directory(out / "trials")) throw InputError((out / "trials").string(), "--out", "cannot create this directory");
  for (const auto& kv : from) {
    const std::string name = trial_name(kv.first) + ".yaml";
    const fs::path src = fs::path(kv.second) / "trials" / name;
    if (!fs::exists(src, ec)) throw InputError(src.string(), "", "missing: the trial's scenario file");
    fs::copy_file(src, out / "trials" / name, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError((out / "trials" / name).string(), "--out", "cannot write: " + ec.message());
  }
  Meta m = first;
  m.shard = 0;
  m.shards = 1;
  write_file(out / kMetaName, meta_text(m));
  write_file(out / kRowsName, [&] {
    std::string s;
    for (const auto& kv : rows) s += kv.second + "\n";
    return s;
  }());
  write_file(out / "trials.csv", trials_csv(m.header, rows));
  const std::string how = "merged from " + std::to_string(opt.inputs.size()) + " shard director" +
                          (opt.inputs.size() == 1 ? "y" : "ies") + ".";
  write_file(out / "report.md", report_md(m, make_table(m.header, rows), out, how));
  std::printf("monte_carlo: merged %zu trials from %zu shards into %s/{trials.csv,report.md}\n", rows.size(),
              opt.inputs.size(), out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options opt = parse_args(argc, argv);
    return opt.merge ? merge(opt) : run_study(opt);
  } catch (const InputError& e) {
    std::fprintf(stderr, "monte_carlo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monte_carlo: internal error: %s\n", e.what());
    return 1;
  }
}
