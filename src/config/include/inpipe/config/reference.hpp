#pragma once
// The scenario file's reference: every section and key with its units, range, default and meaning,
// generated from the loader's own tables (so it cannot drift from what the loader accepts).
// docs/scenario-reference.md is this text (`inpipe schema --markdown`); a test keeps it current.
#include <string>

namespace inpipe::config {

std::string scenario_reference_markdown();

}  // namespace inpipe::config
