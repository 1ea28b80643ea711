// Designed robots: overrides by key path change exactly those values, with provenance designed;
// arm.length and spring.a move together; a module's pivot radius; the written file loads to the
// same robot; bad keys, units and topologies are refused naming the key.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "inpipe/config/load.hpp"
#include "inpipe/config/robot_design.hpp"
#include "inpipe/core/error.hpp"

namespace {

using namespace inpipe;
namespace fs = std::filesystem;

const std::string kRobots = std::string(INPIPE_SOURCE_DIR) + "/robots";

const robot::RobotParams& paper() {
  static const robot::RobotParams r = config::load_robot_file(kRobots + "/smartcrawler.yaml");
  return r;
}

const robot::Provenance& prov(const robot::RobotParams& r, const std::string& key) {
  for (const robot::Provenance& p : r.provenance)
    if (p.key == key) return p;
  throw std::runtime_error("no provenance " + key);
}

robot::RobotParams designed(const std::vector<config::RobotOverride>& ov, std::string* text = nullptr) {
  const std::string yaml = config::designed_robot_yaml(paper(), "smartcrawler.yaml", "d", ov, "test design", "a header");
  if (text) *text = yaml;
  return config::load_robot_text(yaml, kRobots + "/d.yaml");
}

TEST(RobotDesign, OverridesChangeOnlyTheirValuesWithProvenanceDesigned) {
  const robot::RobotParams r = designed({{"spring.stiffness", 4.5, "N/mm"}, {"wheel.radius", 60, "mm"},
                                         {"rescue.motor.gear_ratio", 300, "1"}});
  EXPECT_DOUBLE_EQ(r.spring_stiffness_N_per_m, 4500.0);
  EXPECT_DOUBLE_EQ(r.wheel_radius_m, 0.060);
  EXPECT_DOUBLE_EQ(r.rescue_motor.gear_ratio, 300.0);
  // The derived rescue torque follows the designed gear ratio.
  EXPECT_DOUBLE_EQ(r.rescue_motor.stall_torque_Nm, 0.00858 * 300 * 0.59);
  EXPECT_EQ(prov(r, "spring.stiffness").source, robot::Source::designed);
  EXPECT_EQ(prov(r, "spring.stiffness").note, "test design");
  EXPECT_EQ(prov(r, "wheel.radius").source, robot::Source::designed);
  // Everything else is the base robot's, provenance included.
  EXPECT_DOUBLE_EQ(r.arm_length_m, paper().arm_length_m);
  EXPECT_EQ(prov(r, "spring.t").source, robot::Source::paper);
  EXPECT_EQ(prov(r, "body.mass").source, robot::Source::assumed);
  EXPECT_EQ(r.name, "d");
}

TEST(RobotDesign, ArmLengthAndSpringAMoveTogether) {
  const robot::RobotParams r = designed({{"arm.length", 95, "mm"}});
  EXPECT_DOUBLE_EQ(r.arm_length_m, 0.095);
  EXPECT_DOUBLE_EQ(r.spring_a_m, 0.095);
  EXPECT_EQ(prov(r, "spring.a").source, robot::Source::designed);
}

TEST(RobotDesign, AModulesPivotRadius) {
  std::string text;
  const robot::RobotParams r = designed({{"arm.modules.14in.pivot_radius", 70, "mm"}, {"spring.theta_max", 75, "deg"}}, &text);
  ASSERT_EQ(r.arm_modules.size(), paper().arm_modules.size());
  for (std::size_t i = 0; i < r.arm_modules.size(); ++i)
    EXPECT_DOUBLE_EQ(r.arm_modules[i].pivot_radius_m, r.arm_modules[i].name == "14in" ? 0.070 : paper().arm_modules[i].pivot_radius_m);
  EXPECT_EQ(prov(r, "arm.modules[1].pivot_radius").source, robot::Source::designed);
  EXPECT_EQ(prov(r, "arm.modules[0].pivot_radius").source, robot::Source::assumed);
  EXPECT_NEAR(r.theta_max_rad, 75 * M_PI / 180, 1e-15);
  EXPECT_NE(text.find("source: designed"), std::string::npos);
  EXPECT_EQ(text.find("source: paper"), std::string::npos);  // a designed file never says paper for its values
}

TEST(RobotDesign, TheWrittenFileLoadsToTheSameRobot) {
  const std::vector<config::RobotOverride> ov{{"arm.length", 93, "mm"}, {"spring.theta_max", 79.2, "deg"}};
  const robot::RobotParams r = designed(ov);
  const fs::path dir = fs::temp_directory_path() / ("inpipe_design_robot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = fs::relative(kRobots + "/smartcrawler.yaml", dir).string();
  {
    std::ofstream o(dir / "d.yaml");
    o << config::designed_robot_yaml(paper(), base, "d", ov, "test design", "written");
  }
  const robot::RobotParams w = config::load_robot_file((dir / "d.yaml").string());
  EXPECT_EQ(w.arm_length_m, r.arm_length_m);
  EXPECT_EQ(w.spring_a_m, r.spring_a_m);
  EXPECT_EQ(w.theta_max_rad, r.theta_max_rad);
  ASSERT_EQ(w.provenance.size(), r.provenance.size());
  for (std::size_t i = 0; i < w.provenance.size(); ++i) {
    EXPECT_EQ(w.provenance[i].key, r.provenance[i].key);
    EXPECT_EQ(w.provenance[i].source, r.provenance[i].source);
  }
  fs::remove_all(dir);
}

template <class F>
void expect_input_error(F f, const std::string& key_part, const std::string& what_part) {
  try {
    f();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what_part), std::string::npos) << e.what();
  }
}

TEST(RobotDesign, BadKeysUnitsAndValuesNameTheKey) {
  EXPECT_TRUE(config::robot_key_units("spring.colour").empty());
  expect_input_error([] { config::robot_key_to_si("spring.colour", 1, "1", "s.yaml", "parameters[0].key"); },
                     "parameters[0].key", "is not a robot key");
  expect_input_error([] { config::robot_key_to_si("spring.stiffness", 1, "mm", "s.yaml", "parameters[0].unit"); },
                     "parameters[0].unit", "\"N/m\", \"N/mm\"");
  expect_input_error([] { config::robot_key_si(paper(), "arm.modules.15in.pivot_radius", "s.yaml", "k"); }, "k",
                     "no arm module \"15in\"");
  // A value outside the robot schema's range is the loader's refusal, naming the key.
  expect_input_error([] { designed({{"wheel.friction", 2.5, "1"}}); }, "wheel.friction", "must be");
}

// A robot file's topology block (load_robot.cpp): 3 or 4 arms per ring, 1 or 2 rings, a second
// ring's spacing and roll never of source paper; the counts' provenance says whose they are.
TEST(RobotDesign, TopologyBlock) {
  const auto load = [](const std::string& topology) {
    return config::load_robot_text("base: smartcrawler.yaml\ntopology: " + topology + "\n", kRobots + "/t.yaml");
  };
  expect_input_error([&] { load("{arms_per_ring: 5, rings: 1}"); }, "topology.arms_per_ring",
                     "must be 3 (the paper's ring, arms at 120 deg) or 4");
  expect_input_error([&] { load("{arms_per_ring: 3, rings: 3}"); }, "topology.rings", "must be 1 (the paper's) or 2");
  expect_input_error([&] { load("{arms_per_ring: 3, rings: 2}"); }, "topology.ring_spacing", "required with rings: 2");
  const std::string spacing = "ring_spacing: {value: 450, unit: mm, source: designed, note: n}";
  const std::string offset = "ring_roll_offset: {value: 60, unit: deg, source: designed, note: n}";
  expect_input_error([&] { load("{rings: 1, " + spacing + "}"); }, "topology.ring_spacing", "is for a second ring only");
  expect_input_error([&] { load("{rings: 2, ring_spacing: {value: 450, unit: mm, source: paper, note: n}, " + offset + "}"); },
                     "topology.ring_spacing.source", "cannot be paper");
  expect_input_error([&] { load("{rings: 2, " + spacing + ", ring_roll_offset: {value: 200, unit: deg, source: designed, note: n}}"); },
                     "topology.ring_roll_offset", "must be");
  expect_input_error([&] { load("{rings: 2, " + spacing + ", " + offset + ", arms: 3}"); }, "topology", "arms_per_ring, rings");

  const robot::RobotParams four = load("{arms_per_ring: 4, rings: 1}");
  EXPECT_EQ(four.topology.arms_per_ring, 4);
  EXPECT_FALSE(four.topology.is_paper());
  EXPECT_EQ(prov(four, "topology.arms_per_ring").source, robot::Source::designed);
  EXPECT_EQ(prov(four, "topology.rings").source, robot::Source::paper);

  const robot::RobotParams two = load("{rings: 2, " + spacing + ", " + offset + "}");
  EXPECT_EQ(two.topology.rings, 2);
  EXPECT_DOUBLE_EQ(two.topology.ring_spacing_m, 0.45);
  EXPECT_DOUBLE_EQ(two.topology.ring_roll_offset_rad, M_PI / 3.0);
  EXPECT_EQ(two.topology.arms(), 6);

  const robot::RobotParams ok = load("{arms_per_ring: 3, rings: 1}");
  EXPECT_TRUE(ok.topology.is_paper());
  EXPECT_EQ(ok.arm_length_m, paper().arm_length_m);
  EXPECT_TRUE(paper().topology.is_paper());
}

}  // namespace
