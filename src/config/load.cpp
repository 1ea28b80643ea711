#include "inpipe/config/load.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "embedded_default.hpp"
#include "load_detail.hpp"
#include "scenario_schema.hpp"
#include "units.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

const std::string kEmbedded = "<embedded default>";

// Returns a file's text, or throws InputError(path, "", "cannot open file<context>").
using ReadFile = std::function<std::string(const std::string& path, const std::string& context)>;

std::string read_disk(const std::string& path, const std::string& context) { return read_file(path, "file", context); }

// A robot file's document. A file may start from another robot file: `base: PATH` (relative to
// the file) takes every parameter of that file and the keys given here replace or add to them.
// The base must be a complete robot on its own (checked, with errors naming the base file); the
// merged document's errors name this file.
YAML::Node robot_document(const std::string& path, const std::string& context, const ReadFile& read) {
  return document_with_base(path, context, read, {"base", "robot files", "base files"},
                            [](YAML::Node& base, const std::string& base_file) {
                              parse_robot(base, Where{base_file, ""});  // the base is a whole robot by itself
                            });
}

void read_robot(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const ScenarioSection& section = scenario_section(SectionKind::robot);
  const Map m(root.need(section.key, "give robot: {file: PATH} or robot: {inline: <robot document>}"),
              root.at(section.key), section_keys(section));
  const std::string source = m.one_of({kFileKey, kInlineKey});
  if (source.empty())
    m.where().fail("give one of file (a robot file, relative to this file's directory) or inline (a robot document)");
  if (source == kInlineKey) {
    s.robot = parse_robot(*m.find(kInlineKey), m.at(kInlineKey));
    s.robot_file = s.source_file;
  } else {
    s.robot_file = resolve(base_dir, to_text(*m.find(kFileKey), m.at(kFileKey)));
    const YAML::Node doc = robot_document(s.robot_file, " (robot.file of " + s.source_file +
                                                          "; a relative path is resolved against its directory)",
                                          read);
    s.robot = parse_robot(doc, Where{s.robot_file, ""});
  }
  if (m.find(kArmModuleKey)) {
    std::vector<std::string> names{"auto"};
    for (const robot::ArmModule& a : s.robot.arm_modules) names.push_back(a.name);
    s.arm_module = choice(m, kArmModuleKey, names);
  }
}

// network: {file: PATH} | {inline: <network document>}
void read_network(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const ScenarioSection& section = scenario_section(SectionKind::network);
  const Map m(*root.find(section.key), root.at(section.key), section_keys(section));
  const std::string source = m.one_of({kFileKey, kInlineKey});
  if (source.empty()) m.where().fail("give one of file (a pipes/*.yaml network, relative to this file) or inline (a network document)");
  if (source == kInlineKey) {
    s.network = parse_network(*m.find(kInlineKey), m.at(kInlineKey));
    s.network_file = "";
  } else {
    s.network_file = resolve(base_dir, to_text(*m.find(kFileKey), m.at(kFileKey)));
    const std::string text = read(s.network_file, " (network.file of " + s.source_file +
                                                      "; a relative path is resolved against its directory)");
    s.network = parse_network(parse_document(text, s.network_file), Where{s.network_file, "", &s.key_spellings});
  }
}

// route: {TEE_ID: run|branch, ...}
void read_route(const Map& root, Scenario& s) {
  const std::string& key = scenario_section(SectionKind::route).key;
  if (!s.network) root.at(key).fail("a route chooses the way at a network's tees; this scenario has no network");
  const YAML::Node& n = *root.find(key);
  if (!n.IsMap()) root.at(key).fail("expected a map {TEE_ID: run|branch, ...}");
  for (const auto& kv : n) {
    const std::string id = kv.first.Scalar();
    const Where w = root.at(key).key(id);
    if (s.route.choices.count(id)) w.fail("given twice");
    const std::string c = to_text(kv.second, w);
    if (c != "run" && c != "branch") w.fail("\"" + c + "\" is not allowed; allowed: run, branch");
    s.route.choices[id] = c == "run" ? network::TeeChoice::run : network::TeeChoice::branch;
  }
}

// An obstacles/*.yaml sediment recipe: {sediment: RECIPE, octree: FILE.bt}; its keys' spellings
// recorded in `spellings` (if any).
SedimentPlacement parse_sediment_file(const std::string& text, const std::string& path, KeySpellings* spellings) {
  SedimentPlacement p;
  p.recipe_file = path;
  const Map doc(parse_document(text, path), Where{path, "", spellings}, {"sediment", "octree"});
  p.recipe = parse_sediment_recipe(doc.need("sediment"), doc.at("sediment"));
  const std::string octree = to_text(doc.need("octree", "required: the stored .bt file, next to this recipe"),
                                     doc.at("octree"));
  if (octree.empty()) doc.at("octree").fail("must name the stored .bt file");
  p.octree_file = resolve(std::filesystem::path(path).parent_path().string(), octree);
  return p;
}

// sediment: [{file: obstacles/X.yaml, at_s_m: S} | {inline: <recipe>, at_s_m: S}, ...]
void read_sediment(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const ScenarioSection& section = scenario_section(SectionKind::sediment);
  const YAML::Node& list = *root.find(section.key);
  if (!list.IsSequence()) root.at(section.key).fail("expected a list of {file: PATH | inline: RECIPE, at_s_m: S}");
  std::vector<std::string> keys = section_keys(section);
  for (const std::string& k : allowed_keys(sediment_placement_fields(), SedimentPlacement{})) keys.push_back(k);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Map m(list[i], root.at(section.key).index(i), keys);
    SedimentPlacement p;
    read_fields(m, sediment_placement_fields(), p);
    const std::string source = m.one_of({kFileKey, kInlineKey});
    if (source.empty()) m.where().fail("give one of file (an obstacles/*.yaml sediment recipe) or inline (a recipe map)");
    if (source == kInlineKey) {
      p.recipe = parse_sediment_recipe(*m.find(kInlineKey), m.at(kInlineKey));
    } else {
      const std::string file = resolve(base_dir, to_text(*m.find(kFileKey), m.at(kFileKey)));
      const SedimentPlacement from_file =
          parse_sediment_file(read(file, " (" + m.at(kFileKey).path + " of " + s.source_file +
                                             "; a relative path is resolved against its directory)"),
                              file, &s.key_spellings);
      p.recipe_file = from_file.recipe_file;
      p.octree_file = from_file.octree_file;
      p.recipe = from_file.recipe;
    }
    s.sediment.push_back(p);
  }
}

// obstacles: [{kind: ..., at_s_m: S, height_mm: H, ...} | {file: obstacles/X.yaml, at_s_m: S}, ...]
void read_obstacles(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const ScenarioSection& section = scenario_section(SectionKind::obstacles);
  const YAML::Node& list = *root.find(section.key);
  if (!list.IsSequence()) root.at(section.key).fail("expected a list of {kind: step|weld_bead|debris_block|nodules, at_s_m: S, ...}");
  const std::vector<std::string> obstacle_keys = allowed_keys(obstacle_fields(), obstacles::ObstacleSpec{});
  std::vector<std::string> own = obstacle_keys;  // an obstacle given by its own keys
  for (const std::string& k : allowed_keys(obstacle_placement_fields(), ObstaclePlacement{})) own.push_back(k);
  std::vector<std::string> keys = own;
  for (const std::string& k : section_keys(section)) keys.push_back(k);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Map m(list[i], root.at(section.key).index(i), keys);
    ObstaclePlacement p;
    read_fields(m, obstacle_placement_fields(), p);
    if (const YAML::Node* f = m.find(kFileKey)) {
      for (const std::string& k : obstacle_keys)
        if (m.find(k)) m.at(k).fail("give either file or the obstacle's own keys, not both");
      const std::string path = resolve(base_dir, to_text(*f, m.at(kFileKey)));
      const std::string text = read(path, " (" + m.at(kFileKey).path + " of " + s.source_file + ")");
      const Map doc(parse_document(text, path), Where{path, "", &s.key_spellings}, {"obstacle"});
      p.spec = parse_obstacle(Map(doc.need("obstacle"), doc.at("obstacle"), obstacle_keys));
      p.file = path;
    } else {
      p.spec = parse_obstacle(Map(list[i], root.at(section.key).index(i), own));
    }
    s.obstacles.push_back(p);
  }
}

// name: a non-empty string.
void read_name(const Map& root, Scenario& s) {
  const std::string& key = scenario_section(SectionKind::name).key;
  if (const YAML::Node* n = root.find(key)) {
    s.name = to_text(*n, root.at(key));
    if (s.name.empty()) root.at(key).fail("must be a non-empty name");
  }
}

// A section read by its field table; absent, its fields' when_absent rules still apply.
void read_table(const Map& root, const ScenarioSection& section, Scenario& s) {
  if (const YAML::Node* n = root.find(section.key))
    read_fields(Map(*n, root.at(section.key), section_keys(section)), section.fields, s);
  else
    absent_fields(section.fields, s);
}

Scenario parse_scenario(const std::string& text, const std::string& file, const std::string& base_dir,
                        const ReadFile& read) {
  Scenario s;
  s.source_file = file;
  std::vector<std::string> top;
  for (const ScenarioSection& section : scenario_sections()) top.push_back(section.key);
  const Map root(parse_document(text, file), Where{file, "", &s.key_spellings}, top);
  // In file order: the pipe's keys depend on whether there is a network, the route needs it.
  for (const ScenarioSection& section : scenario_sections()) {
    const bool given = root.find(section.key) != nullptr;
    switch (section.kind) {
      case SectionKind::name: read_name(root, s); break;
      case SectionKind::robot: read_robot(root, base_dir, read, s); break;
      case SectionKind::network: if (given) read_network(root, base_dir, read, s); break;
      case SectionKind::route: if (given) read_route(root, s); break;
      case SectionKind::fields: read_table(root, section, s); break;
      case SectionKind::sediment: if (given) read_sediment(root, base_dir, read, s); break;
      case SectionKind::obstacles: if (given) read_obstacles(root, base_dir, read, s); break;
    }
  }

  // A straight pipe's length is known here; a network's route length only once it is compiled
  // (sim::build_assets checks it there).
  const double end_m = s.start.axial_position_m + s.goal.distance_m;
  if (!s.network && !(end_m <= s.pipe.length_m - kRobotRoom_m)) {
    const std::string distance = scenario_field(INPIPE_MEMBER(goal.distance_m)).si_path();
    root.at(distance).fail(scenario_field(INPIPE_MEMBER(start.axial_position_m)).si_path() + " + " + distance + " (" +
                           exact_number(end_m) + " m) must be <= " +
                           scenario_field(INPIPE_MEMBER(pipe.length_m)).si_path() + " - " +
                           exact_number(kRobotRoom_m) + " m (" + exact_number(s.pipe.length_m - kRobotRoom_m) +
                           " m), leaving room for the robot");
  }
  return s;
}

}  // namespace

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(read_disk(path, ""), path, std::filesystem::path(path).parent_path().string(), read_disk);
}

Scenario load_scenario_text(const std::string& yaml, const std::string& display_name, const std::string& base_dir) {
  return parse_scenario(yaml, display_name, base_dir, read_disk);
}

Scenario default_scenario() {
  // The embedded scenario names ../../robots/smartcrawler.yaml, resolved in a virtual tree.
  const std::string robot_path = kEmbedded + "/robots/smartcrawler.yaml";
  const ReadFile read = [&](const std::string& path, const std::string&) {
    check(path == robot_path, "the embedded default scenario names the embedded robot file");
    return std::string(kEmbeddedRobot);
  };
  return parse_scenario(kEmbeddedScenario, kEmbedded, kEmbedded + "/benches/scenarios", read);
}

SedimentPlacement load_sediment_recipe_file(const std::string& path, KeySpellings* spellings) {
  return parse_sediment_file(read_disk(path, ""), path, spellings);
}

robot::RobotParams load_robot_file(const std::string& path) {
  return parse_robot(robot_document(path, "", read_disk), Where{path, ""});
}

}  // namespace inpipe::config
