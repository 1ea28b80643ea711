#pragma once
// Internal to the config module: the default scenario and its robot file, compiled in by CMake
// (embedded_default.cpp.in) so that a binary needs no files at run time.
namespace inpipe::config::detail {

extern const char* const kEmbeddedScenario;  // benches/scenarios/default.yaml
extern const char* const kEmbeddedRobot;     // robots/smartcrawler.yaml

}  // namespace inpipe::config::detail
