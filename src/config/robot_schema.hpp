#pragma once
// Internal to the config module: the robot file's keys, shared by the loader and the writer so that
// what is written is exactly what is read. The key list is that of robots/smartcrawler.yaml.
#include <string>
#include <vector>

#include "units.hpp"
#include "inpipe/robot/params.hpp"

namespace inpipe::config::detail {

// A physical dimension and the units a robot file may give it in; units.front() is SI.
struct Dimension {
  std::string what;  // for messages: "a length"
  std::vector<Unit> units;
};
const Dimension& length_dimension();
const Dimension& angle_dimension();

// One scalar robot parameter: {value, unit, source, note} at `key`, stored in SI in `field`.
struct RobotParam {
  std::string key;  // dotted, relative to the robot document
  const Dimension* dim;
  Range range;
  double& (*field)(robot::RobotParams&);
  bool optional = false;  // may be left out (the wheel motor's electrical constants)
};
const RobotParam* find_robot_param(const std::string& key);

// The keys directly under `prefix` ("" is the document), in file order. Besides the scalar
// parameters and sections there are two special keys: "name" (root) and "arm.modules" (a list).
std::vector<std::string> robot_children(const std::string& prefix);

const char* source_name(robot::Source s);

}  // namespace inpipe::config::detail
