#pragma once
// The design study (benches/design_study; docs/design-study.md): a robot family searched for
// robots that negotiate. A design is a value per study parameter (in its unit); its robot is the
// base robot file with those overrides (config/robot_design.hpp, provenance `designed`).
//
// Evaluation of one design: the static constraints (statics.hpp; a design that violates one is not
// simulated), then its trials, the same for every design (common random numbers: the sweep's seed
// derivation and the scenarios' seeds do not depend on the design): the named obstacle of an
// obstacle sweep at each of its heights x rescue modes x seeds, and scenario files x seeds.
// Objectives:
//   max_height_mm: the largest sweep height h such that at every height <= h the trials' Wilson
//                  95 % lower bound of the pass rate is >= the study's wilson_level (0 when none);
//   scenarios_passed: scenario trials passed;
//   wall_press_N (minimised, the second objective of the Pareto front): upper_wall_press_N.
// The search's score (maximised) is 1000 x scenarios_passed + max_height_mm + the sweep's passes /
// (its trials + 1) (a tie-break below one height step); an infeasible design scores
// -1000 - its summed violation, each normalised by its limit, so the search walks back inside.
//
// Search: stage 1, a deterministic batch (the base design when inside the bounds, the study's
// `designs`, then Sobol points 1..n of the box), all its trials in one runner list, so threads and
// --shard spread it; stage 2, an NLopt derivative-free local search (default LN_SBPLX, Rowan's
// subplex: robust on the piecewise-constant score of pass counts, no gradients, bound
// constraints) from the best stage-1 design in the box normalised to [0, 1]^d, each evaluation a
// runner batch of its own (local/NNNN). Designs are rounded to each parameter's resolution and
// cached, so a repeated point costs nothing, and a rerun replays the same sequence from the stored
// rows (resume).
#include <filesystem>
#include <string>
#include <vector>

#include "inpipe/config/design_study.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe::design {

namespace fs = std::filesystem;

struct DesignStudyOptions {
  fs::path out;                 // the study's directory
  fs::path robots_dir;          // where the reported designs' robot files go ("" = out/robots)
  int threads = 1;
  study::Shard shard;           // > 1 shards: stage 1 of this shard only (then `merge`)
  bool quick = false;           // the study's quick_* counts
  bool progress = false;
  bool statics_only = false;    // evaluate the constraints only (no trials, no stage 2): a geometry answer
  std::string command;          // how the study was invoked, for the replay lines (no paths of the machine)
};

// Runs (or resumes) the study; writes designs.csv, report.md, plots/ and the robot files, unless
// sharded. InputError for bad input (exit 2).
void run_design_study(const config::DesignStudy& study, const DesignStudyOptions& opt);

// Merges stage-1 shards into opt.out, then finishes the study there as run_design_study does.
void merge_design_study(const config::DesignStudy& study, const std::vector<fs::path>& shards,
                        const DesignStudyOptions& opt);

}  // namespace inpipe::design
