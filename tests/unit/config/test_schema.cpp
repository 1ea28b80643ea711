// The schema tables drive the reader, the writer, the Monte Carlo field list and the reference:
// checked here against things made apart from them (the committed reference file, the catalog's
// scenario files, hand-converted values).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/reference.hpp"
#include "inpipe/config/write.hpp"

namespace inpipe::config {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;
const std::string kRobots = kSource + "/robots";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// docs/scenario-reference.md is generated; it must be the text the tables give today.
TEST(ScenarioReference, CommittedFileIsCurrent) {
  const std::string committed = read_text(kSource + "/docs/scenario-reference.md");
  const std::string generated = scenario_reference_markdown();
  EXPECT_EQ(committed, generated)
      << "docs/scenario-reference.md is out of date: regenerate it with "
         "build/inpipe schema --markdown > docs/scenario-reference.md";
}

// The reference's text from the heading `heading` to the next heading of its level or above.
std::string doc_part(const std::string& doc, const std::string& heading) {
  const std::size_t at = doc.find(heading + "\n");
  EXPECT_NE(at, std::string::npos) << heading;
  if (at == std::string::npos) return "";
  return doc.substr(at, doc.find("\n## ", at + 1) - at);
}

std::vector<std::string> yaml_files(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/" + dir))
    if (entry.path().extension() == ".yaml") out.push_back(entry.path().string());
  EXPECT_FALSE(out.empty()) << dir;
  return out;
}

// Every map key under `node` (in maps and in lists of maps) that holds a value rather than a
// section map, with its dotted path. Maps for which `stop_at` holds are values, not entered (a
// robot parameter's {value, unit, source, note}).
void collect_keys(const YAML::Node& node, const std::string& path, std::vector<std::pair<std::string, std::string>>& out,
                  const std::function<bool(const YAML::Node&)>& stop_at = nullptr) {
  if (node.IsSequence())
    for (const auto& item : node) collect_keys(item, path, out, stop_at);
  if (!node.IsMap() || (stop_at && stop_at(node))) return;
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    const bool section = kv.second.IsMap() && !(stop_at && stop_at(kv.second));
    if (!section) out.emplace_back(key, full);
    collect_keys(kv.second, full, out, stop_at);
  }
}

// Every key the repository's hand-written files use (the catalog's scenarios, the pipe networks,
// the obstacle and recipe files, the robots) is in the reference, in the part that documents it.
TEST(ScenarioReference, DocumentsEveryKeyTheRepositorysFilesUse) {
  const std::string doc = scenario_reference_markdown();
  std::size_t checked = 0;
  const auto expect_in = [&](const std::string& part, const std::string& key, const std::string& where) {
    ++checked;
    EXPECT_NE(part.find("`" + key + "`"), std::string::npos) << where << ": " << key;
  };
  const std::string obstacles = doc_part(doc, "## Discrete obstacles");
  const std::string recipes = doc_part(doc, "## Sediment recipes");
  for (const std::string& file : yaml_files("benches/scenarios")) {
    const YAML::Node root = YAML::LoadFile(file);
    for (const auto& kv : root) {
      const std::string section = kv.first.Scalar();
      const std::string text = doc_part(doc, "## `" + section + "`");
      if (section == "route" || section == "robot" || section == "network") continue;  // ids, documents
      if (kv.second.IsMap())
        for (const auto& inner : kv.second) expect_in(text, inner.first.Scalar(), file + ": " + section);
      if (kv.second.IsSequence())  // placements: their own keys, an obstacle's, an inline recipe's
        for (const auto& entry : kv.second)
          for (const auto& inner : entry) {
            const std::string key = inner.first.Scalar();
            if (key == "inline")
              for (const auto& r : inner.second) expect_in(recipes, r.first.Scalar(), file + ": inline recipe");
            expect_in(text + obstacles, key, file + ": " + section + " entry");
          }
    }
  }
  const std::string networks = doc_part(doc, "## Pipe networks");
  for (const std::string& file : yaml_files("pipes")) {
    std::vector<std::pair<std::string, std::string>> keys;
    collect_keys(YAML::LoadFile(file), "", keys);
    for (const auto& [key, full] : keys) expect_in(networks, key, file + ": " + full);
  }
  for (const std::string& file : yaml_files("obstacles")) {
    const YAML::Node root = YAML::LoadFile(file);
    for (const char* part : {"obstacle", "sediment"})
      if (root[part])
        for (const auto& kv : root[part]) expect_in(part == std::string("obstacle") ? obstacles : recipes,
                                                    kv.first.Scalar(), file);
  }
  const std::string robots = doc_part(doc, "## Robot files");
  for (const std::string& file : yaml_files("robots")) {
    std::vector<std::pair<std::string, std::string>> keys;
    collect_keys(YAML::LoadFile(file), "", keys, [](const YAML::Node& n) { return bool(n["value"]); });
    for (const auto& [key, full] : keys) {
      if (key == "base" || full.rfind("arm.modules.", 0) == 0) continue;  // the base file; a module's own keys
      expect_in(robots, full, file);
    }
  }
  EXPECT_GT(checked, 300u);
}

// The reference states each quantity's range in the unit the loader states it in (SI beside a
// non-SI one), and its default in SI with the other unit beside it, as converted by hand.
TEST(ScenarioReference, StatesRangesAndDefaultsInBothUnits) {
  const std::string doc = scenario_reference_markdown();
  for (const char* row :
       {"| `inner_diameter_m`, `inner_diameter_in` | m, in | [9, 22] in (= [0.2286, 0.5588] m) | 0.3556 m (= 14 in); "
        "required when the section is given |",
        "| `inclination_deg`, `inclination_rad` | deg, rad | [0, 90] deg (= [0, 1.5708] rad) | 0 rad (= 0 deg) |",
        "| `speed_mps` | m/s | [0, 3] m/s, or `fitted` | `fitted` |",
        "| `seed` | - | integer in [0, 2^64 - 1] | `1` |",
        "| `mode` | - | `off`, `reactive`, `predictive` | `off` |",
        "| `clearance_min_travel_m`, `clearance_min_travel_mm` | m, mm | [0, 1] m | 0.001 m (= 1 mm) |",
        "| `height_m`, `height_mm` | m, mm | > 0 m | required | always |",
        "| `radius_D` | 1 | > 0 | required, or radius_m | bend |",
        "| `expect_inclination_deg`, `expect_inclination_rad` | deg, rad | [-90, 90] deg (= [-1.5708, 1.5708] rad) | "
        "none | every kind |"})
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  // 2 deg, 20 deg/s, 30 deg as the struct's radians, and back.
  EXPECT_NE(doc.find("| 0.03490658503988659 rad (= 2 deg) |"), std::string::npos);
  EXPECT_NE(doc.find("| 0.3490658503988659 rad/s (= 20 deg/s) |"), std::string::npos);
  EXPECT_NE(doc.find("| 0.5235987755982988 rad (= 30 deg) |"), std::string::npos);
}

// A Monte Carlo field named after a scenario key is that key, in the unit its name says: a
// scenario file giving the same key and value loads to the value converted by hand.
TEST(McFields, ScenarioNamedFieldsAreScenarioKeysInTheirUnits) {
  struct Case {
    double value;
    double expected_si;
    double (*loaded)(const Scenario&);
  };
  const std::map<std::string, Case> cases{
      {"flow.speed_mps", {0.3, 0.3, [](const Scenario& s) { return s.flow.speed_mps; }}},
      {"pipe.inner_diameter_in", {12, 0.3048, [](const Scenario& s) { return s.pipe.inner_diameter_m; }}},
      {"start.roll_deg", {45, 45 * M_PI / 180, [](const Scenario& s) { return s.start.roll_rad; }}},
      {"sensors.imu_angle_noise_deg", {0.5, 0.5 * M_PI / 180, [](const Scenario& s) { return s.sensors.imu_angle_noise_rad; }}},
      {"sensors.imu_rate_noise_deg_s", {2, 2 * M_PI / 180, [](const Scenario& s) { return s.sensors.imu_rate_noise_rad_s; }}},
      {"sensors.speed_noise_mps", {0.01, 0.01, [](const Scenario& s) { return s.sensors.speed_noise_mps; }}},
      {"sensors.encoder_noise_deg", {0.1, 0.1 * M_PI / 180, [](const Scenario& s) { return s.sensors.encoder_noise_rad; }}},
      // The obstacle fields name a key of the base scenario's obstacle entries.
      {"obstacle.height_mm", {5, 0.005, [](const Scenario& s) { return s.obstacles.at(0).spec.height_m; }}},
      {"obstacle.at_s_m", {1.5, 1.5, [](const Scenario& s) { return s.obstacles.at(0).at_s_m; }}},
      {"obstacle.angle_deg", {30, 30 * M_PI / 180, [](const Scenario& s) { return s.obstacles.at(0).spec.angle_rad; }}},
  };
  std::set<std::string> seen;
  for (const McFieldInfo& f : mc_fields()) {
    const std::string name = f.name;
    const std::string section = name.substr(0, name.find('.'));
    if (section == "robot" || name == "sensors.noise_factor") continue;
    const auto it = cases.find(name);
    ASSERT_NE(it, cases.end()) << name << ": a new scenario-named field needs a case here";
    seen.insert(name);
    const std::string key = name.substr(name.find('.') + 1);
    const std::string given = key + ": " + std::to_string(it->second.value);
    std::string yaml = "robot: {file: smartcrawler.yaml}\n";
    if (section == "obstacle") {
      std::string entry = "kind: step, length_m: 0.1, " + given;
      if (key.rfind("height", 0) != 0) entry += ", height_mm: 4";
      if (key.rfind("at_s", 0) != 0) entry += ", at_s_m: 1.5";
      yaml += "obstacles:\n  - {" + entry + "}\n";
    } else {
      yaml += section + ": {" + given + (section == "pipe" ? ", length_m: 4" : "") + "}\n";
    }
    const Scenario s = load_scenario_text(yaml, "mc_field.yaml", kRobots);
    EXPECT_DOUBLE_EQ(it->second.loaded(s), it->second.expected_si) << name;
  }
  EXPECT_EQ(seen.size(), cases.size());
}

}  // namespace
}  // namespace inpipe::config
