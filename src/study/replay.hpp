#pragma once
// The command that replays one trial (private to the study module).
#include <string>

namespace inpipe::study {

// The inpipe binary beside this build's benches/ directory, relative to the working directory
// (build/inpipe for the usual build); "inpipe" when it is not there.
std::string inpipe_binary();

// `<inpipe> run SCENARIO --out OUT`, each path a word for /bin/sh.
std::string replay_command(const std::string& inpipe, const std::string& scenario, const std::string& out);

}  // namespace inpipe::study
