// catalog_check: the ctest label `catalog` (tests/catalog/README.md). Every benches/scenarios file
// at seeds 1-16 (benches/studies/catalog.yaml, a scenario-set study) against the outcomes pinned
// in tests/catalog/outcomes.csv, and the README's catalog table against those pins.
//
//   catalog_check run STUDY PINS OUT --shard i/N   run the shard's trials afresh into OUT (one
//                                                 thread) and compare each outcome with its pin;
//                                                 exit 1 naming every case whose counts differ
//   catalog_check list STUDY SCENARIO_DIR          the study lists exactly the directory's *.yaml
//   catalog_check readme PINS README               README's block between the catalog-table
//                                                 markers is the table made from the pins
//   catalog_check table PINS                       print that block
//   catalog_check pin TRIALS_CSV PINS              write the pins from a finished run's trials.csv
//   catalog_check resolve STUDY DIR                write every trial's resolved scenario into
//                                                 DIR/trials/ without running it (to compare two
//                                                 builds' trials file by file)
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inpipe/config/scenario_set.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/command_line.hpp"
#include "inpipe/study/scenario_set.hpp"

namespace {

using namespace inpipe;
namespace fs = std::filesystem;

const char* const kPinHeader = "trial,case,variant,seed,rescue,outcome";
const char* const kBegin = "<!-- catalog-table: generated from tests/catalog/outcomes.csv by catalog_check table -->";
const char* const kEnd = "<!-- /catalog-table -->";

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "", "cannot read this file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string line;
  while (std::getline(s, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

// The pins (or a trials.csv) as rows by trial index, projected on the pin columns.
study::Rows pin_rows(const std::string& text, const std::string& file) {
  const std::vector<std::string> lines = lines_of(text);
  if (lines.empty()) throw InputError(file, "", "empty");
  study::Rows rows;
  for (std::size_t i = 1; i < lines.size(); ++i) rows[i - 1] = lines[i];
  const study::Table t = study::make_table(lines[0], rows);
  study::Rows out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::string row;
    for (const std::string& c : csv_fields(kPinHeader)) row += (row.empty() ? "" : ",") + csv_field(t.rows[r][t.col(c)]);
    const std::size_t index = std::stoul(t.rows[r][t.col("trial")]);
    if (out.count(index)) throw InputError(file, "", "trial " + std::to_string(index) + " is given twice");
    out[index] = row;
  }
  return out;
}

std::string counts_text(const std::vector<study::CaseSummary>& s) {
  return s.empty() ? std::string("nothing") : study::outcome_counts_text(s.front());
}

int run_shard(const std::string& study_file, const std::string& pins_file, const fs::path& out, const study::Shard& shard) {
  const config::ScenarioSetStudy st = config::load_scenario_set_file(study_file);
  const study::Rows pins = pin_rows(read_all(pins_file), pins_file);
  if (pins.size() != st.trials())
    throw InputError(pins_file, "", "holds " + std::to_string(pins.size()) + " trials, the study " + std::to_string(st.trials()) +
                                        ": re-pin (tests/catalog/README.md)");
  fs::remove_all(out);  // always afresh: a journal of an earlier build would be resumed
  study::RunOptions ro;
  ro.out = out;
  ro.shard = shard;
  const study::RunSummary s = study::run_scenario_set(st, ro);
  const std::string got_text = read_all(out / "trials.csv");
  const study::Rows got = pin_rows(got_text, (out / "trials.csv").string());
  // Per case: the pinned and the measured rows of this shard, and the seeds that moved.
  std::map<std::string, study::Rows> want_by_case, got_by_case;
  std::map<std::string, std::string> moved;
  std::vector<std::string> order;
  for (const auto& kv : got) {
    const std::vector<std::string> g = csv_fields(kv.second), w = csv_fields(pins.at(kv.first));
    if (g[1] != w[1] || g[3] != w[3])
      throw InputError(pins_file, "", "trial " + std::to_string(kv.first) + " is " + g[1] + " seed " + g[3] + ", pinned as " +
                                          w[1] + " seed " + w[3] + ": re-pin (tests/catalog/README.md)");
    if (!want_by_case.count(g[1])) order.push_back(g[1]);
    want_by_case[g[1]][kv.first] = pins.at(kv.first);
    got_by_case[g[1]][kv.first] = kv.second;
    if (g[5] != w[5]) moved[g[1]] += (moved[g[1]].empty() ? "" : ", ") + ("seed " + g[3] + ": " + w[5] + " -> " + g[5]);
  }
  for (const std::string& c : order) {
    if (!moved.count(c)) continue;
    std::printf("catalog: %s (shard %s): pinned %s, measured %s (%s)\n", c.c_str(), shard.text().c_str(),
                counts_text(study::case_summaries(kPinHeader, want_by_case[c])).c_str(),
                counts_text(study::case_summaries(kPinHeader, got_by_case[c])).c_str(), moved[c].c_str());
  }
  std::printf("catalog: shard %s: %zu trials of %zu cases in %.1f s, %zu case%s differ from the pins\n", shard.text().c_str(),
              s.rows.size(), order.size(), s.wall_s, moved.size(), moved.size() == 1 ? "" : "s");
  return moved.empty() ? 0 : 1;
}

int list(const std::string& study_file, const fs::path& dir) {
  const config::ScenarioSetStudy st = config::load_scenario_set_file(study_file);
  std::set<std::string> listed, present;
  for (const config::ScenarioSetCase& c : st.cases) listed.insert(fs::weakly_canonical(c.file).string());
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") present.insert(fs::weakly_canonical(e.path()).string());
  int bad = 0;
  for (const std::string& p : present)
    if (!listed.count(p)) std::printf("catalog: %s is not in %s\n", p.c_str(), study_file.c_str()), ++bad;
  for (const std::string& p : listed)
    if (!present.count(p)) std::printf("catalog: %s lists %s, which is not in %s\n", study_file.c_str(), p.c_str(), dir.c_str()), ++bad;
  std::printf("catalog: %zu scenario files, %zu listed, %d problem%s\n", present.size(), listed.size(), bad, bad == 1 ? "" : "s");
  return bad ? 1 : 0;
}

// The README block: one row per scenario, its rescue mode, passed k/n with the Wilson 95 %
// interval, the other outcomes with their seeds.
std::string table(const std::string& pins_file) {
  const study::Rows pins = pin_rows(read_all(pins_file), pins_file);
  const std::vector<study::CaseSummary> cases = study::case_summaries(kPinHeader, pins);
  std::set<std::string> seeds;
  std::string o = std::string(kBegin) + "\n| scenario | rescue | passed | Wilson 95 % | other outcomes (seeds) |\n|---|---|---|---|---|\n";
  for (const study::CaseSummary& c : cases) {
    std::string other;
    for (const auto& kv : c.seeds) {
      std::string list;
      for (long k : kv.second) list += (list.empty() ? "" : ", ") + std::to_string(k);
      other += (other.empty() ? "" : "; ") + kv.first + " " + std::to_string(kv.second.size()) +
               (static_cast<int>(kv.second.size()) == c.trials ? " (all)" : " (" + list + ")");
    }
    o += "| `" + c.case_name + "` | " + c.rescue + " | " + std::to_string(c.passed) + "/" + std::to_string(c.trials) + " | " +
         format("%.2f-%.2f", c.wilson_low, c.wilson_high) + " | " + (other.empty() ? "—" : other) + " |\n";
  }
  return o + kEnd + "\n";
}

int readme(const std::string& pins_file, const std::string& readme_file) {
  const std::string text = read_all(readme_file), want = table(pins_file);
  const std::size_t b = text.find(kBegin), e = text.find(kEnd);
  if (b != std::string::npos && e != std::string::npos && e > b &&
      text.compare(b, e + std::string(kEnd).size() + 1 - b, want) == 0) {
    std::printf("catalog: %s's catalog table is the one of %s\n", readme_file.c_str(), pins_file.c_str());
    return 0;
  }
  std::printf("catalog: %s's catalog table is stale or missing; between its markers it should read:\n%s", readme_file.c_str(),
              want.c_str());
  return 1;
}

int pin(const std::string& trials_file, const std::string& pins_file) {
  const study::Rows rows = pin_rows(read_all(trials_file), trials_file);
  std::ofstream out(pins_file, std::ios::binary);
  out << kPinHeader << "\n" << study::rows_text(rows);
  std::printf("catalog: pinned %zu trials from %s into %s\n", rows.size(), trials_file.c_str(), pins_file.c_str());
  return out ? 0 : 1;
}

int resolve(const std::string& study_file, const fs::path& dir) {
  const config::ScenarioSetStudy st = config::load_scenario_set_file(study_file);
  const study::ScenarioSetTrials list(st);
  fs::create_directories(dir / "trials");
  for (std::size_t i = 0; i < st.trials(); ++i) {
    std::ofstream out(dir / list.scenario_file(i), std::ios::binary);
    out << config::write_resolved_yaml(list.scenario(i));
  }
  std::printf("catalog: wrote %zu resolved trial scenarios into %s/trials\n", st.trials(), dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> a(argv + 1, argv + argc);
    if (a.size() == 6 && a[0] == "run" && a[4] == "--shard") return run_shard(a[1], a[2], a[3], study::parse_shard("--shard", a[5]));
    if (a.size() == 3 && a[0] == "list") return list(a[1], a[2]);
    if (a.size() == 3 && a[0] == "readme") return readme(a[1], a[2]);
    if (a.size() == 2 && a[0] == "table") return std::printf("%s", table(a[1]).c_str()) < 0;
    if (a.size() == 3 && a[0] == "pin") return pin(a[1], a[2]);
    if (a.size() == 3 && a[0] == "resolve") return resolve(a[1], a[2]);
    std::fprintf(stderr, "usage: catalog_check run STUDY PINS OUT --shard i/N | list STUDY DIR | readme PINS README | "
                         "table PINS | pin TRIALS_CSV PINS | resolve STUDY DIR\n");
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "catalog_check: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "catalog_check: internal error: %s\n", e.what());
    return 1;
  }
}
