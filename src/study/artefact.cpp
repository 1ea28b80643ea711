#include "inpipe/study/artefact.hpp"

#include <algorithm>
#include <exception>

#include "inpipe/core/error.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::study {

config::Scenario half_step_scenario(config::Scenario sc) {
  sc.sim.tick_hz *= 2;
  sc.sim.control_every_ticks *= 2;
  sc.sim.record_every_ticks *= 2;
  sc.rescue.clearance_every_ticks *= 2;
  sc.rescue.clearance_max_every_ticks *= 2;
  return sc;
}

config::Scenario converged_solver_scenario(config::Scenario sc) {
  sc.sim.solver_iterations = std::max(sc.sim.solver_iterations, kConvergedSolverIterations);
  return sc;
}

void converge_direct_solver(sim::Assets& a) {
  auto& s = a.spec.step.contact.settings;
  s.tolerance_Ns /= kDirectToleranceDivisor;
  s.max_iterations *= kDirectIterationFactor;
}

namespace {

std::string outcome_of(const config::Scenario& sc, bool converge_direct) {
  try {
    sim::Assets assets = sim::build_assets(sc);
    if (converge_direct && sc.sim.contact_solver == config::ContactSolver::direct) converge_direct_solver(assets);
    return sim::to_string(sim::run(assets).outcome);
  } catch (const InputError&) {
    throw;  // the rerun's scenario is invalid: our bug or a limit of the settings, never an outcome
  } catch (const std::exception&) {
    return "error";
  }
}

}  // namespace

std::vector<Rerun> artefact_reruns(const config::Scenario& sc) {
  return {{"half_step", outcome_of(half_step_scenario(sc), false)},
          {"converged_solver", outcome_of(converged_solver_scenario(sc), true)}};
}

std::string artefact_verdict(const std::string& outcome, const std::vector<Rerun>& reruns) {
  if (outcome == "passed") return "-";
  for (const Rerun& r : reruns)
    if (r.outcome == "passed") return "artefact";
  return "held";
}

}  // namespace inpipe::study
