#pragma once
// The artefact check of a failure (docs/studies.md, "Artefact check"): the trial's scenario run
// again at half the time step, and again at a converged solver setting. A failure that either
// rerun does not repeat is a numerical artefact, not a robot failure. Both reruns depend only on
// the scenario, so the check is the same on any thread, shard or resume.
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::study {

// Half the time step: sim.tick_hz doubled, with every tick count doubled so that the control,
// recording and clearance-query periods stay the same in seconds.
config::Scenario half_step_scenario(config::Scenario sc);

// The converged solver setting. Bullet's sequential impulses: sim.solver_iterations raised to
// kConvergedSolverIterations (kept when higher). The direct solver: its tolerance divided by
// kDirectToleranceDivisor and its Newton iterations multiplied by kDirectIterationFactor (applied
// to the assets: they are not scenario keys).
config::Scenario converged_solver_scenario(config::Scenario sc);
void converge_direct_solver(sim::Assets& assets);
// Inferred (docs/physics-findings.md section 3.1): 300 sweeps converge the creep contact's wedge
// mode; the issue asks for 300 with Bullet.
inline constexpr int kConvergedSolverIterations = 300;
// Assumed: a hundredth of the tolerance and four times the iterations, a setting well past the
// default's convergence (the direct solve converges quadratically near its solution).
inline constexpr double kDirectToleranceDivisor = 100.0;
inline constexpr int kDirectIterationFactor = 4;

// One rerun's outcome: the monitor's outcome word, or "error" when it threw.
struct Rerun {
  std::string setting;  // "half_step" or "converged_solver"
  std::string outcome;
};

// Both reruns of sc, in that order.
std::vector<Rerun> artefact_reruns(const config::Scenario& sc);

// What the check says of a trial whose outcome is `outcome` (only failures are checked):
//   "-"          passed (not checked)
//   "held"       both reruns failed too (any failure outcome)
//   "artefact"   at least one rerun passed: the failure is numerical
// A rerun that threw counts as not repeating the failure only if it passed; an error is a failure.
std::string artefact_verdict(const std::string& outcome, const std::vector<Rerun>& reruns);

}  // namespace inpipe::study
