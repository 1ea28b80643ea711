#pragma once
// A designed robot: a robot file plus named overrides by key path of the robot schema, each with
// the schema's units and range, and provenance `designed` (never `paper`). The design study
// (src/design) builds its robots this way and writes them out as robot files
// (`base: <the robot file>` and the overrides); loading that file gives the same RobotParams.
//
// Keys: every scalar key of the robot schema ("spring.stiffness", "wheel.radius",
// "rescue.motor.gear_ratio", ...; docs/scenario-reference.md lists them), and
// "arm.modules.<module name>.pivot_radius". "arm.length" and "spring.a" are one length (OB, eq. 1):
// overriding either sets both.
#include <string>
#include <vector>

#include "inpipe/robot/params.hpp"

namespace inpipe::config {

struct RobotOverride {
  std::string key;   // as above
  double value = 0;  // in `unit`
  std::string unit;  // a unit the key accepts ("N/mm", "mm", "deg", "1")
};

// The units `key` accepts, SI first; empty when `key` is not an overridable robot key.
std::vector<std::string> robot_key_units(const std::string& key);
// Every overridable key (for messages): the scalar keys and "arm.modules.<name>.pivot_radius".
std::string robot_override_keys();
// `value` in `unit` converted to SI; InputError(file, where) when the unit is not one of the key's.
double robot_key_to_si(const std::string& key, double value, const std::string& unit, const std::string& file,
                       const std::string& where);
// The key's value in `r` (SI); InputError(file, where) for an unknown key or module.
double robot_key_si(const robot::RobotParams& r, const std::string& key, const std::string& file,
                    const std::string& where);

// The text of a designed robot file: a comment (`header`, each line prefixed "# "), `base: BASE`,
// `name: NAME`, then each override as {value, unit, source: designed, note: NOTE}. `base_robot` is
// the robot BASE names (its arm.modules list is written whole when a module is overridden).
std::string designed_robot_yaml(const robot::RobotParams& base_robot, const std::string& base,
                                const std::string& name, const std::vector<RobotOverride>& overrides,
                                const std::string& note, const std::string& header);

// A robot document given as text, loaded as the robot file at `path` would be (its `base:` resolved
// against path's directory, the base checked whole, then the merged document strictly); errors
// name `path`.
robot::RobotParams load_robot_text(const std::string& yaml, const std::string& path);

}  // namespace inpipe::config
