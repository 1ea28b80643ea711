// The schema tables drive the reader, the writer, the Monte Carlo field list and the reference:
// checked here against things made apart from them (the committed reference file, the catalog's
// scenario files, hand-converted values).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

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

// Every key the catalog's scenario files use (benches/scenarios/*.yaml, written by hand over the
// project's history) is in the reference, in its section's table.
TEST(ScenarioReference, DocumentsEveryKeyTheCatalogUses) {
  const std::string doc = scenario_reference_markdown();
  // The reference's text from "## `SECTION`" to the next "## ".
  const auto section_text = [&](const std::string& key) {
    const std::size_t at = doc.find("## `" + key + "`");
    EXPECT_NE(at, std::string::npos) << key;
    if (at == std::string::npos) return std::string();
    return doc.substr(at, doc.find("\n## ", at + 1) - at);
  };
  int files = 0, keys = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/benches/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const YAML::Node root = YAML::LoadFile(entry.path().string());
    for (const auto& kv : root) {
      const std::string section = kv.first.Scalar();
      const std::string text = section_text(section);
      if (!kv.second.IsMap() || section == "route") continue;
      for (const auto& inner : kv.second) {
        ++keys;
        EXPECT_NE(text.find("`" + inner.first.Scalar() + "`"), std::string::npos)
            << entry.path().filename() << ": " << section << "." << inner.first.Scalar();
      }
    }
  }
  EXPECT_GT(files, 10);
  EXPECT_GT(keys, 50);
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
