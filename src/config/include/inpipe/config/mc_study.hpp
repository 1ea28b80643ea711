#pragma once
// A Monte Carlo study (benches/studies/monte_carlo*.yaml, run by benches/monte_carlo): a base
// scenario, a study seed, a number of trials and a list of uncertain parameters, each a scenario
// field from a fixed set (mc_fields()) with a distribution: uniform, normal truncated to a range,
// or a choice from a list. Loaded strictly (config/load_detail.hpp): unknown keys, wrong types,
// out-of-range values and unknown fields are InputErrors naming the study file and the key path.
//
// Trial i runs with sim.seed = derive_seed(study seed, i) (core/rng.hpp; the sim's own streams 1..3
// drive sensor noise); parameter p of trial i is drawn from Rng(derive_seed(that seed, 1000 + p)),
// so a trial's values depend only on (study seed, i, p): the same on any thread and any shard, and
// adding a parameter at the end of the list leaves the others' draws unchanged.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"

namespace inpipe::config {

// The scenario fields a study may perturb. Their names in study files (mc_fields()) are the
// scenario's keys in the unit the study gives the value in (the schema's, src/config), prefixed by
// the section; values are in that unit.
enum class McField {
  wheel_friction,            // robot: RobotParams::wheel_friction [1]
  body_mass,                 // robot: RobotParams::body_mass_kg [kg] (central processor)
  spring_stiffness_factor,   // robot: multiplies RobotParams::spring_stiffness_N_per_m [1] (tolerance)
  flow_speed,                // FlowConfig::speed_mps [m/s] (no longer "fitted")
  pipe_diameter,             // PipeConfig::inner_diameter_m, given in inches (straight pipe only)
  obstacle_height,           // base obstacle `obstacle` (index): spec.height_m, given in mm
  obstacle_at_s,             // its at_s_m [m]
  obstacle_angle,            // its spec.angle_rad (around the wall, 0 = floor), given in degrees
  start_roll,                // StartConfig::roll_rad, given in degrees (which wheel meets a floor obstacle)
  sensor_noise_factor,       // sensors: multiplies the four noise stds below [1]
  imu_angle_noise,           // SensorConfig::imu_angle_noise_rad, given in degrees
  imu_rate_noise,            // SensorConfig::imu_rate_noise_rad_s, given in deg/s
  speed_noise,               // SensorConfig::speed_noise_mps [m/s]
  encoder_noise,             // SensorConfig::encoder_noise_rad, given in degrees
};

struct McFieldInfo {
  McField field;
  const char* name;          // as written in the study file, e.g. "robot.wheel_friction"
  const char* unit;          // "1", "kg", "m/s", "in", "mm", "m", "deg", "deg/s"
  double lo, hi;             // allowed support, in `unit`
  bool lo_open;              // lo excluded
};
const std::vector<McFieldInfo>& mc_fields();
std::string mc_field_names();  // "robot.wheel_friction, robot.body_mass_kg, ..."

enum class McDistribution { uniform, normal, choice };
std::string to_string(McDistribution d);

struct McParameter {
  McField field = McField::wheel_friction;
  std::string name;          // the column of trials.csv: the field's name ("obstacles[K]." for K > 0)
  std::string unit;
  std::size_t obstacle = 0;  // obstacle fields: index into the base scenario's obstacles
  McDistribution distribution = McDistribution::uniform;
  double low = 0.0, high = 0.0;     // uniform: the range; normal: the truncation range
  double mean = 0.0, stddev = 0.0;  // normal
  std::vector<double> values;       // choice (equally likely)
  std::string source;               // paper | inferred | assumed
  std::string note;                 // where the distribution comes from
};

// How the study's trials are chosen (the `design` key; docs/studies.md, "Sensitivity and rare
// failures"). monte_carlo (the default, no `design` key): trial i draws every parameter (mc_draw).
// sobol, morris: trial i is point i of a Sobol (Saltelli) or Morris design over `parameters` (all
// of the study's by default; the others held at their medians), run with the design's seed for
// point i (common random numbers where the design asks for them; stats/sensitivity.hpp). subset:
// subset simulation of P(margin crosses threshold) (stats/subset.hpp) in batches through the runner.
enum class McMethod { monte_carlo, sobol, morris, subset };
std::string to_string(McMethod m);

// The margins a subset simulation can target (columns of trials.csv, study/margins.hpp) and which
// way is failure: g = threshold - value for a largest-value margin, value - threshold for a
// smallest-value one; failure is g <= 0.
struct McMargin {
  const char* name;
  bool failure_above;  // true: the value failing is >= threshold (a largest-value margin)
};
const std::vector<McMargin>& mc_margins();

struct McDesign {
  McMethod method = McMethod::monte_carlo;
  std::vector<std::size_t> parameters;  // indices into McStudy::parameters that the design varies
  // sobol
  int base_samples = 8, replicates = 2;
  bool sobol_sequence = true;           // sampling: sobol_sequence | pseudo_random
  // morris
  int trajectories = 8, levels = 4;
  // subset
  std::string margin;                   // one of mc_margins()
  double threshold = 0.0;
  int samples_per_level = 20;
  double p0 = 0.1;
  int max_levels = 4;
};

struct McStudy {
  std::string name = "monte_carlo";
  std::string source_file;
  std::string base_scenario_file;   // "" for default / inline
  std::string base_description;     // "default", "inline", or the file
  Scenario base;
  std::uint64_t seed = 1;
  int trials = 20;
  std::vector<McParameter> parameters;
  McDesign design;
  // sensitivity: a Sobol or Morris design (method sobol or morris, with its size and parameters)
  // run after the plain sample of a monte_carlo study: trials 0..trials-1 are the plain draws,
  // trials `trials`.. the design's points (point j is trial trials + j, with the design's values
  // and seed for point j, so it depends only on (seed, j)); report.md gets their indices beside
  // the plain sample's rates. Empty: no sensitivity runs. Only with design.method monte_carlo.
  std::optional<McDesign> sensitivity;
  // artefact_check: every failure rerun at half the step and a converged solver (study/artefact.hpp);
  // with a sensitivity design, the failures of the plain sample only (its points are not rerun).
  bool artefact_check = true;
  // FNV-1a 64 (hex) of the study file's bytes and the base scenario's resolved YAML: shards of one
  // study record it, and `monte_carlo merge` refuses shards whose hashes differ.
  std::string hash;
};

// Relative base_scenario paths are resolved against the study file's directory. A base scenario
// given inline (base_scenario: {inline: {...}}) without a robot key gets the embedded robot
// (robots/smartcrawler.yaml).
McStudy load_mc_study_file(const std::string& path);
McStudy load_mc_study_text(const std::string& yaml, const std::string& display_name, const std::string& base_dir);

std::uint64_t mc_trial_seed(const McStudy& study, std::size_t index);

// The drawn value of each parameter of trial `index`, in the parameters' units.
std::vector<double> mc_draw(const McStudy& study, std::size_t index);
// The base scenario with the values applied, named "<study>_<index>", checked by writing it
// resolved and loading it back strictly (the scenario that `inpipe run trials/NNNNNN.yaml` loads).
// InputError (file "trial <index> of <study file>") when the values make an invalid scenario.
Scenario mc_trial_scenario(const McStudy& study, std::size_t index, const std::vector<double>& values);

}  // namespace inpipe::config
