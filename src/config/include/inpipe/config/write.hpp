#pragma once
// The resolved scenario: every value spelled out in SI keys, the robot inline, numbers written so
// that they read back as the same doubles. That file alone replays the run.
#include <string>

#include "inpipe/config/scenario.hpp"

namespace inpipe::config {

// Deterministic (fixed key order); load_scenario_text(write_resolved_yaml(s)) reproduces s bit for
// bit, except source_file / robot_file and the provenance's as-written values and units (now SI).
std::string write_resolved_yaml(const Scenario& s);

}  // namespace inpipe::config
