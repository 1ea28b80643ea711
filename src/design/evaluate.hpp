#pragma once
// Private to the design module: one design's evaluation (statics, trials, objectives) and the
// trial list of a batch of designs.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "inpipe/config/design_study.hpp"
#include "inpipe/study/runner.hpp"

namespace inpipe::design {

// One trial of a design: a sweep point (obstacle height x rescue mode x replicate) or a scenario
// file with a seed. The same list for every design.
struct Case {
  bool sweep = false;
  std::string name;        // the obstacle's name or the scenario file's stem
  double height_mm = std::numeric_limits<double>::quiet_NaN();
  std::size_t height_index = 0;
  std::string mode;        // rescue mode
  std::uint64_t seed = 0;
  config::Scenario scenario;
};
std::vector<Case> make_cases(const config::DesignStudy& st, bool quick);

// A design's robot: the base robot file with the design's overrides (provenance designed).
struct DesignedRobot {
  std::string yaml;        // the robot file's text (base: the base robot's file name)
  robot::RobotParams robot;
};
DesignedRobot designed_robot(const config::DesignStudy& st, const std::vector<double>& values, const std::string& name,
                             const std::string& base_ref, const std::string& note);

// The static constraints of a design: value <= 0 holds (units in constraint_unit).
struct Statics {
  std::vector<double> values;  // one per study constraint
  double start_stance = 0.0;   // 1 when a case's start pipe has no V stance for any module, else 0
  std::string stance_problem;
  double wall_press_N = 0.0;
  double violation = 0.0;      // summed, each normalised by its limit (0 = feasible)
  bool feasible() const { return violation <= 0.0; }
};
// check_stance: also build each case's assets (sim's refusal of a pipe with no V stance).
Statics evaluate_statics(const config::DesignStudy& st, const robot::RobotParams& r, const std::vector<Case>& cases,
                         bool check_stance = true);
std::string constraint_unit(const config::DesignConstraint& c);

// A design's results, from its rows.
struct Results {
  std::vector<double> max_height_mm;   // per rescue mode of the sweep (its order); empty without a sweep
  std::vector<std::string> modes;
  int sweep_passed = 0, sweep_trials = 0;
  int scenarios_passed = 0, scenario_trials = 0;
  double energy_J_per_m = std::numeric_limits<double>::quiet_NaN();  // mean over passed trials
  // per (mode, height index): passed, trials (for the report)
  std::map<std::pair<std::string, std::size_t>, std::pair<int, int>> counts;
  std::vector<std::string> trial_files;  // relative to the study directory, in case order
};
double score_of(const config::DesignStudy& st, const Statics& s, const Results& r);

// The trials of a batch of designs: trial i is case i % C of design i / C.
class DesignTrials : public study::TrialList {
 public:
  DesignTrials(const config::DesignStudy& st, const std::vector<Case>& cases, std::vector<std::size_t> design_ids,
               std::vector<robot::RobotParams> robots, const std::string& batch, const std::string& designs_text,
               bool quick);
  const study::StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override;
  config::Scenario scenario(std::size_t i) const override;
  std::string row(std::size_t i, const config::Scenario& scenario, const study::TrialRun& run) const override;
  bool records_run_errors() const override { return true; }
  // The results of design k of this batch from the rows.
  Results results(std::size_t k, const study::Rows& rows, const std::string& dir) const;

 private:
  const config::DesignStudy& st_;
  const std::vector<Case>& cases_;
  std::vector<std::size_t> ids_;
  std::vector<robot::RobotParams> robots_;
  study::StudyIdentity id_;
};

}  // namespace inpipe::design

namespace inpipe::design {

// One evaluated design, in evaluation order (index = its number in designs.csv).
struct DesignRecord {
  std::size_t index = 0;
  std::string stage;            // base, given, sobol (stage 1), local (stage 2)
  std::vector<double> values;   // per parameter, in its unit
  std::string name;             // <study>_<index>
  DesignedRobot robot;
  Statics statics;
  Results results;
  bool simulated = false;
};

// Creates dir and its parents; InputError (dir, --out) when it cannot.
void make_directory(const std::filesystem::path& dir);
// Writes the file (beside, then renamed); InputError (the file, --out) when it cannot.
void write_text_file(const std::filesystem::path& p, const std::string& text);

}  // namespace inpipe::design
