#pragma once
// An obstacle-negotiation study (benches/studies/*.yaml, run by benches/obstacle_sweep): obstacle
// kinds, each with the heights to sweep, the rescue modes, and the number of seeds per point, in the
// pipe of a base scenario. Loaded strictly (config/load_detail.hpp): unknown keys, wrong types and
// out-of-range values are InputErrors naming the study file and the key path.
//
// Optional flow_speed_mps (a number or "fitted"), goal_speed_mps and two_wheel_balance (true|false)
// replace the base scenario's flow speed, speed reference and rescue.two_wheel_balance in every trial.
//
// A trial is the base scenario with one obstacle (or sediment deposit) of one height placed at
// obstacle_at_s_m, the robot rolled by the kind's roll, the goal just past the obstacle, the rescue
// mode set and the seed derive_seed(seed, p * seeds + k) for replicate k of the p-th (obstacle,
// height) point (core/rng.hpp; the seed drives sensor noise): the same in every rescue mode, so the
// modes are compared on paired draws.
#include <cstdint>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"

namespace inpipe::config {

struct StudyObstacle {
  std::string name;                      // the `obstacle` column of sweep.csv: [a-z0-9_]+, unique
  bool is_sediment = false;              // a sediment deposit (recipe) rather than a discrete obstacle
  obstacles::ObstacleSpec obstacle;      // height_m set per trial
  obstacles::SedimentRecipe sediment;    // height_m set per trial; made for the base pipe's bore
  std::vector<double> heights_m;         // strictly increasing
  std::vector<double> quick_heights_m;   // --quick; strictly increasing
  double roll_rad = 0.0;                 // start.roll of its trials
  double length_m() const { return is_sediment ? sediment.length_m : obstacle.length_m; }
};

struct Study {
  std::string name = "obstacle_sweep";
  std::string source_file;               // "<embedded default study>" for the compiled-in one
  std::string base_scenario_file;        // "" when the base is the embedded default scenario
  Scenario base;
  std::uint64_t seed = 1;                // replicate k of point p runs with derive_seed(seed, p * seeds + k)
  int seeds = 4;                         // trials per (obstacle, height, rescue mode)
  int quick_seeds = 2;
  std::vector<RescueMode> modes{RescueMode::off, RescueMode::reactive, RescueMode::predictive};
  double obstacle_at_s_m = 1.2;          // route arc length where each obstacle (deposit) starts
  double goal_past_obstacle_m = 1.0;     // the goal: body centre this far past the obstacle's end
  double timeout_margin_s = 10.0;        // timeout = settle + ramp + drive at goal speed + margin
  std::vector<StudyObstacle> obstacles;
  // artefact_check: every failed trial run again at half the time step and at a converged solver
  // setting (study/artefact.hpp), counted in report.md as held or a numerical artefact.
  bool artefact_check = true;
};

// Relative base_scenario paths are resolved against the study file's directory.
Study load_study_file(const std::string& path);
Study load_study_text(const std::string& yaml, const std::string& display_name, const std::string& base_dir);
// benches/studies/default.yaml, compiled in (its base is the embedded default scenario).
Study default_study();

// One trial of a study. `index` is the trial's position in the sweep's order
// (obstacle, height, mode, replicate); the seed depends on the point and the replicate, not the mode.
struct TrialPoint {
  std::size_t obstacle = 0;  // into Study::obstacles
  double height_m = 0.0;
  RescueMode mode = RescueMode::off;
  int replicate = 0;
  std::size_t index = 0;
  std::uint64_t seed = 0;
};

// Every trial of the study (quick: quick_heights_m and quick_seeds), in the sweep's order.
std::vector<TrialPoint> study_trials(const Study& study, bool quick);

// The scenario of one trial, named "<study>_<obstacle>_<height>mm_<mode>_<replicate>".
Scenario trial_scenario(const Study& study, const TrialPoint& trial);

}  // namespace inpipe::config
