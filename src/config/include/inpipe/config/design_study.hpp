#pragma once
// A design study (benches/studies/design_*.yaml, run by benches/design_study; docs/design-study.md):
// a robot family (a base robot file and named parameters by key path, each with bounds), static
// constraints computed from the design, an objective from negotiation trials with common random
// numbers, and the search. Loaded strictly: unknown keys, wrong types, a parameter outside the
// robot schema, bounds that do not hold the base value's range, a constraint naming an unknown
// parameter or arm module, a topology other than the paper's: InputError naming the file and key.
#include <cstdint>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/robot/params.hpp"

namespace inpipe::config {

// One varied parameter: a robot key (config/robot_design.hpp), its unit, its bounds in that unit.
struct DesignParameter {
  std::string key;
  std::string unit;
  double lower = 0.0, upper = 0.0;        // in unit, lower < upper
  double lower_si = 0.0, upper_si = 0.0;  // in SI
  double base = 0.0;                      // the base robot's value, in unit
  double resolution = 0.0;                // designs are rounded to multiples of it (in unit, > 0)
};

enum class ConstraintKind {
  bore_span,       // the V stance exists in every named bore (module's pivot radius)
  enters_bore,     // the folded reach (every arm on its fold stop, body centred) <= the bore's radius
  wheel_torque,    // steady drive against the fitted flow: F_D r_w / 3 <= wheel.motor.max_continuous_torque
  rescue_capacity, // rescue output torque >= the largest spring moment of eq. 1-3 over the theta range
  mass_budget,     // body + 3 (arm + wheel) <= max_kg
  length_budget,   // body.length <= max_mm
  parameter_max,   // a named parameter <= a value (e.g. a ratio bound), in its unit
};

struct DesignConstraint {
  std::string name;             // the designs.csv column: [a-z0-9_]+, unique
  ConstraintKind kind = ConstraintKind::mass_budget;
  std::string module;           // bore_span, enters_bore: the arm module's name
  std::vector<double> diameters_m;  // bore_span: the bores; enters_bore: one bore
  double speed_mps = 0.2;       // wheel_torque: ground speed against the fitted flow
  double limit = 0.0;           // mass_budget [kg], length_budget [m], parameter_max [parameter's unit]
  std::string parameter;        // parameter_max: a key among the study's parameters
};

// What a design's trials are: a named obstacle of an obstacle-sweep study (its heights and seed
// derivation; the same seeds for every design: common random numbers) and/or scenario files x seeds.
struct DesignObjective {
  std::string sweep_file;              // obstacle-sweep study, relative to the study file ("" = none)
  Study sweep;                         // loaded; obstacles narrowed to `obstacle`, modes to `modes`
  std::string obstacle;                // the sweep's obstacle name
  int seeds = 4, quick_seeds = 1;      // replicates per height (replace the sweep's)
  double wilson_level = 0.5;           // a height counts when the Wilson 95 % lower bound >= this
  std::vector<std::string> scenario_files;  // resolved paths
  std::vector<Scenario> scenarios;          // loaded
  std::vector<std::uint64_t> scenario_seeds, quick_scenario_seeds;
  // The second objective (minimised) for the Pareto front: the upper wheel's wall press in the
  // V stance in press_diameter_m with press_module (eq. 4).
  std::string press_module;
  double press_diameter_m = 0.0;
};

struct DesignSearch {
  int initial_points = 8, quick_initial_points = 2;  // Sobol points after the base design
  std::string local_algorithm = "LN_SBPLX";          // an NLopt derivative-free local algorithm
  int local_evaluations = 8, quick_local_evaluations = 2;
  double local_initial_step = 0.25;                  // of each parameter's range (normalised)
};

struct DesignStudy {
  std::string name;
  std::string source_file;
  std::string hash;              // of the study text and every file it reads
  std::string base_robot_file;   // resolved
  robot::RobotParams base_robot;
  std::vector<DesignParameter> parameters;
  std::vector<DesignConstraint> constraints;
  DesignObjective objective;
  DesignSearch search;
  // Designs the study evaluates besides its search, e.g. a hand design: values in each parameter's
  // unit, in parameter order (a parameter left out takes the base robot's value); each inside the
  // bounds. The base robot's design is evaluated first when it lies inside every bound.
  std::vector<std::vector<double>> designs;
};

// Relative paths are resolved against the study file's directory.
DesignStudy load_design_study_file(const std::string& path);

// The names of the NLopt algorithms a study may name (derivative-free, local or global).
const std::vector<std::string>& design_local_algorithms();

}  // namespace inpipe::config
