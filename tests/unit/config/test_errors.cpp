// Bad input: every problem is an InputError naming the file, the exact key path and what is allowed.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>
#include <functional>
#include <sstream>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config {
namespace {

const std::string kFixtures = INPIPE_CONFIG_FIXTURES;
const std::string kRobots = std::string(INPIPE_SOURCE_DIR) + "/robots";

void expect_error(const std::function<void()>& load, const std::string& file, const std::string& key_path,
                  const std::string& message_part) {
  try {
    load();
    ADD_FAILURE() << "no InputError; expected one at " << file << ": " << key_path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.key_path(), key_path);
    EXPECT_NE(e.detail().find(message_part), std::string::npos) << "message: " << e.detail();
  }
}

// A scenario given as text ("test.yaml"), with the repository's robot unless it names its own.
void expect_scenario_error(const std::string& yaml, const std::string& key_path, const std::string& message_part) {
  const std::string text = yaml.find("robot:") == std::string::npos ? "robot: {file: smartcrawler.yaml}\n" + yaml : yaml;
  expect_error([&] { load_scenario_text(text, "test.yaml", kRobots); }, "test.yaml", key_path, message_part);
}

// The repository's robot file with `from` replaced by `to`, written to a temporary file.
std::string robot_variant(const std::string& from, const std::string& to) {
  std::ifstream in(kRobots + "/smartcrawler.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  // One file per test and process: ctest runs the cases of this binary in parallel processes.
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::string path = testing::TempDir() + "robot_variant_" + info->name() + "_" +
                           std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void expect_robot_error(const std::string& from, const std::string& to, const std::string& key_path,
                        const std::string& message_part) {
  const std::string path = robot_variant(from, to);
  expect_error([&] { load_robot_file(path); }, path, key_path, message_part);
}

TEST(Errors, MalformedYamlGivesLineAndColumn) {
  const std::string file = kFixtures + "/malformed.yaml";
  expect_error([&] { load_scenario_file(file); }, file, "", "line 5, column 5: end of map flow not found");
}

TEST(Errors, MissingScenarioFile) {
  const std::string file = kFixtures + "/no_such_scenario.yaml";
  expect_error([&] { load_scenario_file(file); }, file, "", "cannot open file");
}

TEST(Errors, MissingRobotFileIsResolvedAgainstTheScenarioDirectory) {
  expect_error([&] { load_scenario_file(kFixtures + "/missing_robot.yaml"); }, kFixtures + "/no_such_robot.yaml",
               "", "cannot open file (robot.file of " + kFixtures + "/missing_robot.yaml");
  expect_error([&] { load_robot_file(kFixtures + "/nothing.yaml"); }, kFixtures + "/nothing.yaml", "",
               "cannot open file");
}

TEST(Errors, UnknownScenarioKey) {
  expect_error([&] { load_scenario_file(kFixtures + "/unknown_key.yaml"); }, kFixtures + "/unknown_key.yaml",
               "pipe.lenght_m", "unknown key; allowed keys are: inner_diameter_m, inner_diameter_in, length_m");
  expect_scenario_error("colour: red\n", "colour", "allowed keys are: name, robot, network, route, pipe");
}

TEST(Errors, RobotProblemsNameTheRobotFile) {
  expect_error([&] { load_scenario_file(kFixtures + "/scenario_bad_robot.yaml"); }, kFixtures + "/robot_bad_unit.yaml",
               "body.mass.unit", "\"mm\" is not a unit of a mass; allowed: \"kg\", \"g\"");
}

TEST(Errors, UnknownRobotKey) {
  const std::string file = kFixtures + "/robot_unknown_key.yaml";
  expect_error([&] { load_robot_file(file); }, file, "body.colour", "allowed keys are: mass, radius, length, friction");
}

TEST(Errors, MissingNoteOrSource) {
  const std::string file = kFixtures + "/robot_missing_note.yaml";
  expect_error([&] { load_robot_file(file); }, file, "body.mass.note", "missing; a robot parameter is {value, unit, source, note}");
  expect_robot_error("mass:        {value: 0.40, unit: kg, source: assumed, ", "mass: {value: 0.40, unit: kg, ",
                     "body.mass.source", "missing");
  expect_robot_error("source: assumed, note: \"small spool on the gearhead shaft\"", "source: guessed, note: \"x\"",
                     "rescue.spool_radius.source", "paper, inferred, assumed or designed");
  expect_robot_error("note: \"t = OA, Sec. III-A\"", "note: \"\"", "spring.t.note", "non-empty");
}

TEST(Errors, UnitNotAllowedForTheKey) {
  expect_robot_error("stiffness:   {value: 3, unit: N/mm", "stiffness:   {value: 3, unit: N m", "spring.stiffness.unit",
                     "allowed: \"N/m\", \"N/mm\"");
  expect_robot_error("{name: 16in, pivot_radius: {value: 105, unit: mm", "{name: 16in, pivot_radius: {value: 105, unit: kg",
                     "arm.modules[2].pivot_radius.unit", "not a unit of a length");
}

TEST(Errors, ModulePivotRadiusMustBeOutsideTheBody) {
  const std::string file = kFixtures + "/robot_pivot_inside_body.yaml";
  expect_error([&] { load_robot_file(file); }, file, "arm.modules[1].pivot_radius",
               "must be greater than body.radius (0.04 m), got 0.04 m");
  expect_robot_error("{name: 18in,", "{name: 14in,", "arm.modules[3].name", "unique");
  expect_robot_error("modules:\n", "modules: []\n  old_modules:\n", "arm.old_modules", "unknown key");
}

TEST(Errors, RobotRangesAndCrossChecks) {
  expect_robot_error("mass:        {value: 0.40,", "mass:        {value: 0,", "body.mass", "must be > 0 kg, got 0 kg");
  expect_robot_error("efficiency:          {value: 0.75,", "efficiency:          {value: 75,", "wheel.motor.efficiency",
                     "must be in (0, 1], got 75");
  expect_robot_error("theta_max:   {value: 66, unit: deg", "theta_max:   {value: 95, unit: deg", "spring.theta_max",
                     "must be in (0, 90) deg (= (0, 1.5708) rad), got 95 deg");
  expect_robot_error("theta_max:   {value: 66,", "theta_max:   {value: 15,", "spring.theta_max",
                     "greater than spring.theta_min");
  expect_robot_error("a:           {value: 82,", "a:           {value: 83,", "spring.a", "must equal arm.length");
  expect_robot_error("force2:      {value: 18,", "force2:      {value: 6,", "drag.force2", "greater than drag.force1");
  expect_robot_error("speed2:      {value: 0.3,", "speed2:      {value: 0,", "drag.speed2", "must differ");
}

TEST(Errors, WrongType) {
  expect_scenario_error("goal: {distance_m: abc}\n", "goal.distance_m", "expected a number, got \"abc\"");
  expect_scenario_error("goal: {distance_m: \"3\"}\n", "goal.distance_m", "expected a number, got the quoted string");
  expect_scenario_error("goal: {distance_m: [3]}\n", "goal.distance_m", "expected a number, got a list");
  expect_scenario_error("goal: 3\n", "goal", "expected a map with keys distance_m, speed_mps, acceleration_mps2, timeout_s");
  expect_scenario_error("name: {a: 1}\n", "name", "expected a string");
  expect_scenario_error("flow: {speed_mps: fast}\n", "flow.speed_mps", "or \"fitted\"");
  expect_robot_error("value: 0.40,", "value: heavy,", "body.mass.value", "expected a number");
}

TEST(Errors, IntegerFieldGivenAFloat) {
  expect_scenario_error("sim: {tick_hz: 1000.5}\n", "sim.tick_hz", "expected an integer in [100, 20000], got \"1000.5\"");
  expect_scenario_error("sim: {contact_solver: bullet, solver_iterations: 1e2}\n", "sim.solver_iterations", "expected an integer in [1, 1000]");
  expect_scenario_error("sim: {seed: 1.5}\n", "sim.seed", "expected an integer in [0, 18446744073709551615]");
  expect_scenario_error("sim: {seed: -1}\n", "sim.seed", "expected an integer in [0, 18446744073709551615]");
  expect_scenario_error("sim: {seed: 18446744073709551616}\n", "sim.seed", "must be an integer in [0, 18446744073709551615]");
}

TEST(Errors, ValueOutOfRangeNamesTheRange) {
  expect_scenario_error("pipe: {inner_diameter_in: 30}\n", "pipe.inner_diameter_in",
                        "must be in [9, 22] in (= [0.2286, 0.5588] m), got 30 in");
  expect_scenario_error("pipe: {inner_diameter_m: 0.2}\n", "pipe.inner_diameter_m", "must be in [0.2286, 0.5588] m, got 0.2 m");
  expect_scenario_error("pipe: {inner_diameter_in: 14, inclination_deg: 91}\n", "pipe.inclination_deg",
                        "must be in [0, 90] deg (= [0, 1.5708] rad)");
  expect_scenario_error("pipe: {inner_diameter_in: 14, segments_around: 8}\n", "pipe.segments_around",
                        "must be an integer in [16, 1024], got 8");
  expect_scenario_error("goal: {speed_mps: 2}\n", "goal.speed_mps", "must be in (0, 1.56] m/s, got 2 m/s");
  expect_scenario_error("start: {pitch_deg: -61}\n", "start.pitch_deg", "must be in [-60, 60] deg");
  expect_scenario_error("sensors: {speed_noise_mps: -0.1}\n", "sensors.speed_noise_mps", "must be >= 0 m/s");
  expect_scenario_error("controller: {max_torque_Nm: 0}\n", "controller.max_torque_Nm", "must be > 0 N m");
  expect_scenario_error("flow: {speed_mps: 3.5}\n", "flow.speed_mps", "must be in [0, 3] m/s");
}

TEST(Errors, ContactKeys) {
  expect_scenario_error("pipe: {inner_diameter_in: 14, wall_model: facets}\n", "pipe.wall_model", "mesh, analytic");
  expect_scenario_error("sim: {contact_solver: mlcp}\n", "sim.contact_solver", "bullet, direct");
  expect_scenario_error("sim: {contact_solver: direct, solver_iterations: 30}\n", "sim.solver_iterations",
                        "with contact_solver: direct each step is solved to its tolerance");
}

// Every sensor setting is checked: a negative noise, an unknown localization, counts that are not a
// non-negative integer; each names its key (issue 15, milestone 2, item 4).
TEST(Errors, SensorSettingsAreChecked) {
  expect_scenario_error("sensors: {imu_angle_noise_deg: -0.05}\n", "sensors.imu_angle_noise_deg", "must be >= 0 deg");
  expect_scenario_error("sensors: {imu_angle_noise_rad: -1e-3}\n", "sensors.imu_angle_noise_rad", "must be >= 0 rad");
  expect_scenario_error("sensors: {imu_rate_noise_deg_s: -0.2}\n", "sensors.imu_rate_noise_deg_s", "must be >= 0 deg/s");
  expect_scenario_error("sensors: {speed_noise_mps: -0.002}\n", "sensors.speed_noise_mps", "must be >= 0 m/s");
  expect_scenario_error("sensors: {encoder_noise_deg: -0.1}\n", "sensors.encoder_noise_deg", "must be >= 0 deg");
  expect_scenario_error("sensors: {localization: gps}\n", "sensors.localization", "ground_truth, odometry");
  expect_scenario_error("sensors: {localization: 1}\n", "sensors.localization", "ground_truth, odometry");
  expect_scenario_error("sensors: {encoder_counts_per_rev: -1}\n", "sensors.encoder_counts_per_rev",
                        "integer in [0, 1000000]");
  expect_scenario_error("sensors: {encoder_counts_per_rev: 1000.5}\n", "sensors.encoder_counts_per_rev",
                        "integer in [0, 1000000]");
  expect_scenario_error("sensors: {imu_angle_noise_deg: .nan}\n", "sensors.imu_angle_noise_deg", "expected a finite number, got .nan");
  expect_scenario_error("sensors: {imu_noise_deg: 0.05}\n", "sensors.imu_noise_deg", "unknown key");
  expect_scenario_error("sensors: {accelerometer_noise_mps2: -0.05}\n", "sensors.accelerometer_noise_mps2",
                        "must be >= 0 m/s^2");
  expect_scenario_error("sensors: {accelerometer_bias_mps2: 2}\n", "sensors.accelerometer_bias_mps2",
                        "must be in [-1, 1] m/s^2");
  expect_scenario_error("rescue: {slip_trigger: sometimes}\n", "rescue.slip_trigger", "true");
}

TEST(Errors, WheelLateralKeys) {
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: brush}\n", "pipe.wheel_lateral", "coulomb, creep");
  // creep is the default: its parameters are refused only beside wheel_lateral: coulomb.
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: coulomb, wheel_cornering_stiffness_N_per_rad: 100}\n",
                        "pipe.wheel_cornering_stiffness_N_per_rad", "only allowed with wheel_lateral: creep");
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: coulomb, wheel_creep_min_speed_mps: 0.1}\n",
                        "pipe.wheel_creep_min_speed_mps", "only allowed with wheel_lateral: creep");
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: creep, wheel_cornering_stiffness_N_per_rad: 0}\n",
                        "pipe.wheel_cornering_stiffness_N_per_rad", "must be > 0 N/rad");
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: creep, wheel_creep_min_speed_mps: -1}\n",
                        "pipe.wheel_creep_min_speed_mps", "must be > 0 m/s");
  expect_scenario_error("pipe: {inner_diameter_in: 14, wheel_lateral: creep, wheel_cornering_stiffness: 100}\n",
                        "pipe.wheel_cornering_stiffness", "unknown key");
}

TEST(Errors, BothDegreesAndRadians) {
  expect_scenario_error("pipe: {inner_diameter_in: 14, inclination_deg: 10, inclination_rad: 0.1}\n",
                        "pipe.inclination_rad", "both inclination_deg and inclination_rad are given; give only one of inclination_deg, inclination_rad");
  expect_scenario_error("pipe: {inner_diameter_m: 0.3556, inner_diameter_in: 14}\n", "pipe.inner_diameter_in",
                        "give only one of");
  expect_scenario_error("pipe: {length_m: 4}\n", "pipe", "missing inner_diameter; give one of inner_diameter_m, inner_diameter_in");
}

TEST(Errors, DuplicateKey) {
  expect_scenario_error("goal: {distance_m: 1, distance_m: 2}\n", "goal.distance_m", "duplicate key");
  expect_scenario_error("name: a\nname: b\n", "name", "duplicate key");
}

TEST(Errors, CrossFieldRoomForTheRobot) {
  expect_scenario_error("pipe: {inner_diameter_in: 14, length_m: 3.5}\n", "goal.distance_m",
                        "start.axial_position_m + goal.distance_m (3.5 m) must be <= pipe.length_m - 0.3 m (3.2 m)");
}

TEST(Errors, RobotSection) {
  expect_error([] { load_scenario_text("name: x\n", "test.yaml", kRobots); }, "test.yaml", "robot", "missing; give robot:");
  expect_scenario_error("robot: {arm_module: auto}\n", "robot", "give one of file");
  expect_scenario_error("robot: {file: smartcrawler.yaml, inline: {}}\n", "robot.inline", "give only one of file, inline");
  expect_scenario_error("robot: {file: smartcrawler.yaml, arm_module: 15in}\n", "robot.arm_module",
                        "allowed: auto, 12in, 14in, 16in, 18in, 20in, 22in");
  // An inline robot's problems are in the scenario file, under robot.inline.
  expect_scenario_error("robot: {inline: {name: x, body: {mass: {value: 1, unit: kg, source: paper}}}}\n",
                        "robot.inline.body.mass.note", "missing");
}

TEST(Errors, RescueModesOtherThanOff) {
  expect_scenario_error("rescue: {mode: on}\n", "rescue.mode", "\"on\" is not allowed; allowed: off, reactive, predictive");
  expect_scenario_error("rescue: {mode: 1}\n", "rescue.mode", "allowed: off, reactive, predictive");
  expect_scenario_error("rescue: {mode: reactive, clearance_every_ticks: 0}\n", "rescue.clearance_every_ticks", "");
  expect_scenario_error("rescue: {mode: predictive, horizon_m: 0}\n", "rescue.horizon_m", "");
  expect_scenario_error("rescue: {track_half_width_mm: -1}\n", "rescue.track_half_width_mm", "");
  expect_scenario_error("rescue: {mode: off, speed_mps: 1}\n", "rescue.speed_mps", "");
  expect_scenario_error("rescue: {two_wheel_balance: 1}\n", "rescue.two_wheel_balance", "allowed: true, false");
  expect_scenario_error("rescue: {clearance_min_travel_mm: -1}\n", "rescue.clearance_min_travel_mm", "");
  expect_scenario_error("rescue: {clearance_every_ticks: 200}\n", "rescue.clearance_max_every_ticks",
                        "must be >= rescue.clearance_every_ticks (200); it is 100 by default");
  // The implemented modes load, and so do the study keys.
  const std::string robot = "robot: {file: smartcrawler.yaml}\n";
  EXPECT_EQ(load_scenario_text(robot + "rescue: {mode: reactive}\n", "test.yaml", kRobots).rescue.mode, RescueMode::reactive);
  const Scenario p = load_scenario_text(
      robot + "rescue: {mode: predictive, clearance_every_ticks: 5, horizon_m: 0.3, track_half_width_mm: 20}\n",
      "test.yaml", kRobots);
  EXPECT_EQ(p.rescue.mode, RescueMode::predictive);
  EXPECT_EQ(p.rescue.clearance_every_ticks, 5);
  EXPECT_EQ(p.rescue.horizon_m, 0.3);
  EXPECT_DOUBLE_EQ(p.rescue.track_half_width_m, 0.02);
  EXPECT_FALSE(p.rescue.two_wheel_balance);
  EXPECT_TRUE(load_scenario_text(robot + "rescue: {two_wheel_balance: true}\n", "test.yaml", kRobots).rescue.two_wheel_balance);
}

TEST(Errors, MoreThanOneDocument) {
  expect_scenario_error("name: a\n---\nname: b\n", "", "expected one YAML document, found 2");
}

// A document starting with a token no value starts with: yaml-cpp 0.7's LoadAll reported it as an
// empty document without consuming the token, again and again, until memory ran out (found by the
// robot harness, tests/fuzz/regressions/robot/top_level_comma.yaml). Before the fix these hang.
TEST(Errors, TopLevelCommaIsRefusedNotLoopedOn) {
  const auto scenario = [](const std::string& text) { return [text] { load_scenario_text(text, "test.yaml", kRobots); }; };
  expect_error(scenario(",\n"), "test.yaml", "", "line 1, column 1: \",\" cannot start a YAML value");
  expect_error(scenario("name: a\n---\n, b\n"), "test.yaml", "", "line 3, column 1: \",\" cannot start a YAML value");
  expect_robot_error("name: smartcrawler", ",", "", "\",\" cannot start a YAML value");
}


// Robot files that start from a base (robots/smartcrawler_9in.yaml is one): a temporary file with
// `text`, base paths relative to the repository's robots/ directory.
std::string variant_file(const std::string& tag, const std::string& text) {
  const std::string path = testing::TempDir() + "robot_base_" + tag + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Errors, RobotBaseThatDoesNotExist) {
  const std::string path = variant_file("missing", "base: no_such_base.yaml\nname: x\n");
  const std::string base = testing::TempDir() + "no_such_base.yaml";
  expect_error([&] { load_robot_file(path); }, base, "", "cannot open file (base of " + path + ")");
}

TEST(Errors, RobotBaseCycleIsRefused) {
  // A file that names itself as its base.
  const std::string path = variant_file("cycle", "");
  const std::string name = path.substr(path.rfind('/') + 1);
  std::ofstream(path) << "base: " << name << "\nname: loop\n";
  expect_error([&] { load_robot_file(path); }, path, "base", "at most 4 deep (is there a cycle of base files?)");
}

TEST(Errors, RobotBaseMustBeText) {
  const std::string path = variant_file("list", "base: [a, b]\n");
  expect_error([&] { load_robot_file(path); }, path, "base", "");
}

TEST(Errors, RobotVariantKeysAreCheckedAndNamedInTheVariant) {
  const std::string base = kRobots + "/smartcrawler.yaml";
  const std::string typo = variant_file("typo", "base: " + base + "\nbody:\n  colour: {value: 1, unit: kg, source: assumed, note: x}\n");
  expect_error([&] { load_robot_file(typo); }, typo, "body.colour", "allowed keys are: mass, radius, length, friction");
  const std::string bad = variant_file("bad", "base: " + base + "\nwheel:\n  radius: {value: 30, unit: mm, source: guessed, note: x}\n");
  expect_error([&] { load_robot_file(bad); }, bad, "wheel.radius.source", "must be paper, inferred, assumed or designed");
}

// Checks after loading (network::validate, obstacles::validate) name a value by its canonical key:
// its SI spelling and the NetworkSpec's field names. The loaded scenario records how its files
// spell those keys, per file; unrecorded paths come back unchanged.
TEST(Errors, KeySpellingsOfALoadedScenario) {
  const Scenario s = load_scenario_text(R"(robot: {file: smartcrawler.yaml}
network:
  inline:
    inner_diameter_in: 14
    start: {heading_deg: 0}
    segments:
      - {kind: straight, length_m: 2.5}
      - kind: tee
        id: tee
        run_length_m: 0.8
        branch_length_m: 0.5
        branch_angle_deg: 90
        branch: left
        branch_inner_diameter_in: 12
        branch_segments:
          - {kind: bend, angle_deg: 45, radius_D: 3, turn_toward_deg: 90}
          - {kind: straight, length_m: 1, expect_inner_diameter_m: 0.3048}
      - {kind: bend, angle_rad: 0.5, radius_m: 1, turn: up}
      - {kind: straight, length_m: 2.5}
route: {tee: run}
obstacles:
  - {kind: weld_bead, at_s_m: 1, height_mm: 5, length_m: 0.01}
sediment:
  - inline: {kind: mound, pipe_inner_diameter_in: 14, resolution_mm: 10, length_m: 0.3, height_mm: 30, width_mm: 200}
    at_s_m: 2
)",
                                        "test.yaml", kRobots);
  const KeySpellings& k = s.key_spellings;
  const auto given = [&](const std::string& canonical) { return k.as_given("test.yaml", canonical); };
  EXPECT_EQ(given("obstacles[0].height_m"), "obstacles[0].height_mm");
  EXPECT_EQ(given("obstacles[0].length_m"), "obstacles[0].length_m");  // given in SI
  EXPECT_EQ(given("obstacles[0].at_s_m"), "obstacles[0].at_s_m");
  EXPECT_EQ(given("sediment[0].inline.height_m"), "sediment[0].inline.height_mm");
  EXPECT_EQ(given("sediment[0].inline.resolution_m"), "sediment[0].inline.resolution_mm");
  EXPECT_EQ(given("sediment[0].inline.pipe_inner_diameter_m"), "sediment[0].inline.pipe_inner_diameter_in");
  const std::string n = "network.inline.";
  EXPECT_EQ(given(n + "inner_diameter_m"), n + "inner_diameter_in");
  EXPECT_EQ(given(n + "heading_rad"), n + "start.heading_deg");
  EXPECT_EQ(given(n + "segments[1].length_m"), n + "segments[1].run_length_m");
  EXPECT_EQ(given(n + "segments[1].branch_angle_rad"), n + "segments[1].branch_angle_deg");
  EXPECT_EQ(given(n + "segments[1].branch_toward_rad"), n + "segments[1].branch");
  EXPECT_EQ(given(n + "segments[1].branch_inner_diameter_m"), n + "segments[1].branch_inner_diameter_in");
  EXPECT_EQ(given(n + "segments[1].branch_length_m"), n + "segments[1].branch_length_m");
  EXPECT_EQ(given(n + "segments[1].branch[0]"), n + "segments[1].branch_segments[0]");
  EXPECT_EQ(given(n + "segments[1].branch[0].bend_radius_m"), n + "segments[1].branch_segments[0].radius_D");
  EXPECT_EQ(given(n + "segments[1].branch[0].bend_angle_rad"), n + "segments[1].branch_segments[0].angle_deg");
  EXPECT_EQ(given(n + "segments[1].branch[0].turn_toward_rad"), n + "segments[1].branch_segments[0].turn_toward_deg");
  EXPECT_EQ(given(n + "segments[1].branch[1].expect_inner_diameter_m"),
            n + "segments[1].branch_segments[1].expect_inner_diameter_m");
  EXPECT_EQ(given(n + "segments[2].bend_radius_m"), n + "segments[2].radius_m");
  EXPECT_EQ(given(n + "segments[2].bend_angle_rad"), n + "segments[2].angle_rad");
  EXPECT_EQ(given(n + "segments[2].turn_toward_rad"), n + "segments[2].turn");
  EXPECT_EQ(given("goal.distance_m"), "goal.distance_m");
  EXPECT_EQ(given(""), "");
  // Another file's keys are its own.
  EXPECT_EQ(k.as_given("other.yaml", "obstacles[0].height_m"), "obstacles[0].height_m");
  // An InputError keeps its file and message; a quantity the file wrote in another unit than SI is
  // quoted as written, since the checks state SI values.
  const InputError e = k.as_given(InputError("test.yaml", "obstacles[0].height_m", "too tall, got 0.005 m"));
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.key_path(), "obstacles[0].height_mm");
  EXPECT_EQ(e.detail(), "too tall, got 0.005 m (given as 5 mm)");
  EXPECT_EQ(std::string(e.what()), "test.yaml: obstacles[0].height_mm: too tall, got 0.005 m (given as 5 mm)");
  const auto detail = [&](const std::string& canonical) {
    return k.as_given(InputError("test.yaml", canonical, "d")).detail();
  };
  EXPECT_EQ(detail("obstacles[0].length_m"), "d");  // given in SI: nothing to add
  EXPECT_EQ(detail("sediment[0].inline.pipe_inner_diameter_m"), "d (given as 14 in)");
  EXPECT_EQ(detail(n + "segments[1].branch_inner_diameter_m"), "d (given as 12 in)");
  EXPECT_EQ(detail(n + "segments[1].branch[0].bend_radius_m"), "d (given as 3 D)");
  EXPECT_EQ(detail(n + "segments[1].branch[0].bend_angle_rad"), "d (given as 45 deg)");
  EXPECT_EQ(detail(n + "segments[2].bend_angle_rad"), "d");  // angle_rad: SI
  EXPECT_EQ(detail(n + "segments[1]"), "d");                 // a segment, not a quantity
  EXPECT_EQ(k.as_given(InputError("other.yaml", "obstacles[0].height_m", "d")).detail(), "d");
  // A message that already quotes the value as written gets no trailer; "15 mm" is not "5 mm".
  const auto height = [&](const std::string& d) {
    return k.as_given(InputError("test.yaml", "obstacles[0].height_m", d)).detail();
  };
  EXPECT_EQ(height("got 0.005 m = 5 mm"), "got 0.005 m = 5 mm");
  EXPECT_EQ(height("5 mm is too tall"), "5 mm is too tall");
  EXPECT_EQ(height("at most 15 mm"), "at most 15 mm (given as 5 mm)");
  EXPECT_EQ(height("at most 0.5 mm"), "at most 0.5 mm (given as 5 mm)");
  EXPECT_EQ(height("got 5 mmHg"), "got 5 mmHg (given as 5 mm)");
}

// --- insertion (issue 18 item 4): its own block ---
TEST(ScenarioErrors, InsertionKeys) {
  // A key of a mode that is not on is refused, naming what allows it.
  expect_scenario_error("insertion: {push_force_N: 10}\n", "insertion.push_force_N",
                        "only allowed with insertion.mode insert or extract");
  expect_scenario_error("insertion: {mode: extract, stop_at_m: 1, release_at_m: 1}\n", "insertion.release_at_m",
                        "only allowed with insertion.mode insert");
  expect_scenario_error("insertion: {mode: insert, release_at_m: 1, stop_at_m: 1}\n", "insertion.stop_at_m",
                        "only allowed with insertion.mode extract");
  expect_scenario_error("insertion: {mode: push}\n", "insertion.mode", "insert");
  // The arc lengths a mode needs are required and must lie after the start.
  expect_scenario_error("insertion: {mode: insert}\n", "insertion", "missing insertion.release_at_m");
  expect_scenario_error("insertion: {mode: extract}\n", "insertion", "missing insertion.stop_at_m");
  expect_scenario_error("start: {axial_position_m: 0.5}\ninsertion: {mode: insert, release_at_m: 0.4}\n",
                        "insertion.release_at", "must lie beyond start.axial_position (0.5 m)");
  expect_scenario_error("start: {axial_position_m: 0.5}\ngoal: {distance_m: 2}\ninsertion: {mode: extract, stop_at_m: 3}\n",
                        "insertion.stop_at", "and the withdrawn point start + goal.distance (2.5 m)");
  expect_scenario_error("insertion: {mode: insert, release_at_m: 1, push_force_N: 0}\n", "insertion.push_force_N", "");
  expect_scenario_error("insertion: {mode: insert, release_at_m: 1, step_timeout_s: -1}\n", "insertion.step_timeout_s", "");
  // Given in full, the keys load in SI.
  const Scenario s = load_scenario_text(
      "robot: {file: smartcrawler.yaml}\ninsertion: {mode: insert, release_at_m: 1.2, push_force_N: 9, settle_s: 2}\n",
      "test.yaml", kRobots);
  EXPECT_EQ(s.insertion.mode, InsertionMode::insert);
  EXPECT_EQ(s.insertion.release_at_m, 1.2);
  EXPECT_EQ(s.insertion.push_force_N, 9.0);
  EXPECT_EQ(s.insertion.settle_s, 2.0);
}
// --- end insertion ---

}  // namespace
}  // namespace inpipe::config
