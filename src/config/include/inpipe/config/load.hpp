#pragma once
// Strict loading of scenarios and robot files. Every problem is an inpipe::InputError naming the file,
// the dotted key path and what is allowed: unknown or repeated keys, wrong types, units a key does
// not accept, values out of range. Nothing is defaulted silently: a missing scenario key takes the
// default of scenario.hpp, and the resolved file (write.hpp) spells it out.
#include <string>

#include "inpipe/config/scenario.hpp"
#include "inpipe/robot/params.hpp"

namespace inpipe::config {

// Relative robot.file paths are resolved against the scenario file's directory.
Scenario load_scenario_file(const std::string& path);
// `display_name` is the file named in errors and Scenario::source_file; `base_dir` resolves robot.file.
Scenario load_scenario_text(const std::string& yaml, const std::string& display_name,
                            const std::string& base_dir);
// benches/scenarios/default.yaml with robots/smartcrawler.yaml, compiled in at build time.
// Its source_file is "<embedded default>".
Scenario default_scenario();

robot::RobotParams load_robot_file(const std::string& path);

// An obstacles/*.yaml sediment recipe file: {sediment: RECIPE, octree: FILE.bt}. The result's
// recipe_file and octree_file are set (octree relative to the recipe's directory); at_s_m is 0.
// `spellings`, if given, receives how the file spells the recipe's keys (obstacles::validate's
// errors name them in SI: KeySpellings::as_given).
SedimentPlacement load_sediment_recipe_file(const std::string& path, KeySpellings* spellings = nullptr);

}  // namespace inpipe::config
