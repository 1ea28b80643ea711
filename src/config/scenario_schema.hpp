#pragma once
// Internal to the config module: the scenario file's schema. Its top-level keys in file order, each
// either a table of fields (schema.hpp) or a section of special structure whose keys are listed
// here and read by hand (load.cpp), and the tables of a discrete obstacle map, a sediment recipe
// and their placements. load.cpp reads, write.cpp writes, load_mc_study.cpp perturbs and
// reference.cpp documents the scenario from these tables alone.
#include <string>
#include <vector>

#include "schema.hpp"
#include "inpipe/config/scenario.hpp"

namespace inpipe::config::detail {

// How a top-level key is read and written.
enum class SectionKind {
  name,       // a scalar: the scenario's name
  robot,      // {file | inline, arm_module}
  network,    // {file | inline}: a pipe network document
  route,      // {TEE_ID: run | branch, ...}
  fields,     // a map read by its field table
  sediment,   // a list of placements {file | inline, at_s_m}
  obstacles,  // a list of placements {file | <obstacle keys>, at_s_m}
};

// A key of a hand-read section, for its map's allowed keys and the reference.
struct KeyDoc {
  std::string key;
  std::string meaning;
};

struct ScenarioSection {
  std::string key;
  SectionKind kind = SectionKind::fields;
  std::string meaning;
  std::vector<Field<Scenario>> fields;  // kind fields
  std::vector<KeyDoc> keys;             // the others: the keys of their map or list entries
};

// Every top-level key of a scenario file, in file order (the order of reading and writing).
const std::vector<ScenarioSection>& scenario_sections();
// The section of `kind` (the hand-read ones are unique).
const ScenarioSection& scenario_section(SectionKind kind);
std::vector<std::string> section_keys(const ScenarioSection& s);  // its map's allowed keys

// The keys shared by the sections that name a file or give a document inline.
extern const char* const kFileKey;
extern const char* const kInlineKey;
extern const char* const kArmModuleKey;  // robot: the arm module

// The row of a table section that stores `at` (INPIPE_MEMBER of Scenario), with its section: code
// that needs a scenario key (the Monte Carlo field names, messages) names it by its member.
struct ScenarioField {
  const ScenarioSection* section;
  const Field<Scenario>* field;
  std::string si_path() const { return section->key + "." + field->si_key(); }  // "goal.distance_m"
};
template <typename F>
ScenarioField scenario_field(F at) {
  for (const ScenarioSection& s : scenario_sections())
    if (const Field<Scenario>* f = s.kind == SectionKind::fields ? find_field(s.fields, at) : nullptr) return {&s, f};
  check(false, "scenario_field: the member has a row in a section's table");
  return {nullptr, nullptr};
}

// A discrete obstacle's map (obstacles[i], an obstacle file's `obstacle`, a study's obstacle):
// every key is allowed whatever the kind; a key the kind does not use is refused.
const std::vector<Field<obstacles::ObstacleSpec>>& obstacle_fields();
// A sediment recipe's map: the keys a kind does not use are not allowed (allowed_keys()).
const std::vector<Field<obstacles::SedimentRecipe>>& sediment_fields();
// The placement of each along the route (at_s_m), beside the obstacle's keys or the recipe.
const std::vector<Field<ObstaclePlacement>>& obstacle_placement_fields();
const std::vector<Field<SedimentPlacement>>& sediment_placement_fields();

// A pipe network document (pipes/*.yaml, network.inline), read by hand (load_network.cpp) for
// its special keys (a direction by name or angle, a bend radius in diameters, a tee's branch
// chain), from these rows: its quantities as rows read with read_number_as, and the keys read by
// hand, each listed once with the segment kinds that allow it.
template <typename T>
struct NetworkEntry {
  const Field<T>* field = nullptr;           // a quantity; or
  KeyDoc key;                                // a key read by hand
  std::vector<network::SegmentKind> kinds;   // segments: the kinds that allow it (empty: every kind)
  std::vector<std::string> keys() const { return field ? field->keys() : std::vector<std::string>{key.key}; }
};

struct NetworkSchema {
  // The document's map and its start map.
  KeyDoc name, start, segments, origin;
  Field<network::NetworkSpec> inner_diameter, heading, inclination;
  // A segment's map. kinds: its kind names, in SegmentKind order.
  KeyDoc kind, id, turn, branch, branch_segments;
  std::vector<std::string> kinds;
  Field<network::SegmentSpec> expect_inner_diameter, expect_inclination, length, angle, radius, radius_D,
      turn_toward, to_inner_diameter, run_length, branch_length, branch_angle, branch_toward, branch_inner_diameter;

  std::vector<NetworkEntry<network::NetworkSpec>> document_entries() const;
  std::vector<NetworkEntry<network::NetworkSpec>> start_entries() const;
  std::vector<NetworkEntry<network::SegmentSpec>> segment_entries() const;  // file order
  std::vector<std::string> segment_keys(network::SegmentKind kind) const;  // the kind's allowed keys
};
const NetworkSchema& network_schema();

}  // namespace inpipe::config::detail
