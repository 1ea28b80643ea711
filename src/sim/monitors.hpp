#pragma once
// The monitors: each looks at the state after a tick's step and either names the run's outcome
// or lets it go on. They are checked in list order and the first that speaks ends the run, so the
// order decides ties (a physics fault before anything else; the timeout and the stuck window last).
#include <optional>
#include <string>

#include "run_state.hpp"

namespace inpipe::sim {

struct Verdict {
  Outcome outcome = Outcome::timeout;
  std::string detail;  // what the monitor saw (RunResult::outcome_detail)
};

// A monitor: a function of the state that does not change it (the state it keeps, such as the stuck
// window, is kept by record).
using Monitor = std::optional<Verdict> (*)(const Assets& a, const RunState& st);

// The first verdict of the list (monitors.cpp), in order: physics fault, the rescue gave up, blocked
// before a junction, unstable, lost contact, passed, timeout, stuck. None while the run goes on.
std::optional<Verdict> first_verdict(const Assets& a, const RunState& st);

}  // namespace inpipe::sim
