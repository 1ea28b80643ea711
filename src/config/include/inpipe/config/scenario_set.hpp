#pragma once
// A scenario-set study (benches/studies/network.yaml, catalog.yaml; run by benches/monte_carlo):
// scenario files x seeds x named variants of overrides. Loaded strictly (config/load_detail.hpp):
// unknown keys, wrong types, out-of-range values and unknown scenario keys in an override are
// InputErrors naming the study file and the key path.
//
//   kind: scenario_set
//   name: network
//   scenarios: [../scenarios/bend_90_1p5D_up_14in.yaml, ...]   # relative to the study file
//   seeds: {first: 1, last: 16}                                 # sim.seed of each replicate
//   overrides: {pipe.wall_model: analytic}                      # optional: every trial
//   variants:                                                   # optional: axes of named variants
//     localization:
//       fused: {sensors.localization: fused}
//       odometry: {sensors.localization: odometry}
//
// An override is a scenario key "section.key" of a table section (the scenario schema's own
// rows: every spelling the scenario file accepts, e.g. sensors.imu_angle_noise_deg); it replaces
// whatever spelling of that value the scenario file gives, and the scenario is then loaded
// strictly as if the file had said it, so a value out of range is refused as in a scenario file.
// The value null removes the file's value (the scenario default applies; e.g. sim.solver_iterations
// where sim.contact_solver: direct refuses it).
// Variants of several axes combine as their cross product (names joined by "+", axes in file
// order). The seed is the scenario's own sim.seed (trial (case, variant, seed k) is replayed by
// `inpipe run CASE --seed k` with the overrides), the same in every variant: paired draws.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "inpipe/config/scenario.hpp"

namespace inpipe::config {

struct ScenarioSetCase {
  std::string name;  // the file's stem: the `case` column
  std::string file;  // resolved against the study file's directory
  std::string text;  // its bytes, read once (the trials are built from them; part of the hash)
};

// One override, as the study spells it: "sensors.localization" and the value's YAML text.
struct ScenarioOverride {
  std::string key;
  std::string value;
};

struct ScenarioSetVariant {
  std::string name;                          // "fused", "fused+creep"; "as_given" without variants
  std::vector<ScenarioOverride> overrides;   // the study's common overrides first, then the variant's
};

struct ScenarioSetStudy {
  std::string name;
  std::string source_file;
  std::vector<ScenarioSetCase> cases;
  std::vector<std::uint64_t> seeds;          // first..last
  std::vector<ScenarioSetVariant> variants;  // at least one
  // The scenario of each (case, variant), index case * variants.size() + variant, checked at load
  // time so that a bad override stops the study before any trial runs.
  std::vector<Scenario> built;
  // FNV-1a 64 (hex) of the study file's bytes and every case file's bytes: shards of one study
  // record it and a merge refuses shards whose hashes differ.
  std::string hash;

  std::size_t trials() const { return cases.size() * variants.size() * seeds.size(); }
};

// Trial index i = (case * variants + variant) * seeds + k.
struct ScenarioSetTrial {
  std::size_t case_index = 0, variant_index = 0, seed_index = 0;
};
ScenarioSetTrial scenario_set_trial(const ScenarioSetStudy& study, std::size_t index);
// The trial's scenario: the built (case, variant) scenario with sim.seed = seeds[k].
Scenario scenario_set_scenario(const ScenarioSetStudy& study, std::size_t index);

// Whether the file is a scenario-set study (a YAML map whose `kind` is scenario_set); false for
// any other file, including one that cannot be read or parsed (its own loader then says why).
bool is_scenario_set_file(const std::string& path);
ScenarioSetStudy load_scenario_set_file(const std::string& path);
ScenarioSetStudy load_scenario_set_text(const std::string& yaml, const std::string& display_name,
                                        const std::string& base_dir);

}  // namespace inpipe::config
