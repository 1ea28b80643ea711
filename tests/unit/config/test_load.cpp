// Loading: the embedded default, the same files from disk, units converted to SI, provenance.
#include "inpipe/config/load.hpp"

#include <gtest/gtest.h>

#include <set>

#include <algorithm>
#include <cmath>

#include "inpipe/config/write.hpp"

namespace inpipe::config {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;

double deg(double d) { return d * M_PI / 180.0; }

const robot::Provenance& provenance(const robot::RobotParams& r, const std::string& key) {
  const auto it = std::find_if(r.provenance.begin(), r.provenance.end(),
                               [&](const robot::Provenance& p) { return p.key == key; });
  EXPECT_NE(it, r.provenance.end()) << key;
  return *it;
}

TEST(DefaultScenario, HasTheExpectedValues) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.source_file, "<embedded default>");
  EXPECT_EQ(s.robot_file, "<embedded default>/robots/smartcrawler.yaml");
  EXPECT_EQ(s.arm_module, "auto");

  EXPECT_EQ(s.pipe.inner_diameter_m, 0.3556);  // 14 in, exactly the nearest double
  EXPECT_EQ(s.pipe.length_m, 4.0);
  EXPECT_EQ(s.pipe.inclination_rad, 0.0);
  EXPECT_TRUE(s.flow.speed_fitted);
  EXPECT_EQ(s.flow.direction, FlowDirection::against);
  EXPECT_EQ(s.goal.distance_m, 3.0);
  EXPECT_EQ(s.goal.speed_mps, 0.2);
  EXPECT_EQ(s.goal.timeout_s, 40.0);
  EXPECT_EQ(s.start.axial_position_m, 0.5);
  EXPECT_EQ(s.start.settle_s, 1.0);
  EXPECT_EQ(s.sim.tick_hz, 1000);
  EXPECT_EQ(s.sim.control_every_ticks, 1);
  EXPECT_EQ(s.sim.record_every_ticks, 10);
  EXPECT_EQ(s.sim.seed, 1u);
  EXPECT_EQ(s.sensors.imu_angle_noise_rad, deg(0.05));
  EXPECT_EQ(s.sensors.imu_rate_noise_rad_s, deg(0.2));
  EXPECT_EQ(s.sensors.speed_noise_mps, 0.002);
  EXPECT_NEAR(s.controller.max_angle_rad, ControllerConfig{}.max_angle_rad, 1e-7);  // 2 deg
  EXPECT_NEAR(s.controller.max_rate_rad_s, ControllerConfig{}.max_rate_rad_s, 1e-6);
  EXPECT_NEAR(s.monitor.unstable_angle_rad, MonitorConfig{}.unstable_angle_rad, 1e-7);
  EXPECT_EQ(s.controller.max_torque_Nm, 0.3);
  EXPECT_EQ(s.rescue.mode, RescueMode::off);

  const robot::RobotParams& r = s.robot;
  EXPECT_EQ(r.name, "smartcrawler");
  EXPECT_EQ(r.arm_length_m, 0.082);               // 82 mm
  EXPECT_EQ(r.spring_a_m, 0.082);
  EXPECT_EQ(r.spring_stiffness_N_per_m, 3000.0);  // 3 N/mm
  EXPECT_EQ(r.theta_min_rad, deg(20));
  EXPECT_EQ(r.theta_max_rad, deg(66));
  EXPECT_DOUBLE_EQ(r.theta_max_rad, 1.1519173063162575);
  EXPECT_EQ(r.body_radius_m, 0.04);
  EXPECT_EQ(r.spool_axial_from_pivot_m, -0.06);
  EXPECT_EQ(r.wheel_motor.max_continuous_torque_Nm, 0.6);
  ASSERT_EQ(r.arm_modules.size(), 6u);
  EXPECT_EQ(r.arm_modules[1].name, "14in");
  EXPECT_EQ(r.arm_modules[1].pivot_radius_m, 0.08);
  EXPECT_EQ(r.drag_force2_N, 18.0);
}

TEST(DefaultScenario, RescueMotorTorqueAtTheOutputIncludesGearboxLosses) {
  const robot::RobotParams r = default_scenario().robot;
  EXPECT_EQ(r.rescue_motor_nominal_torque_Nm, 0.00858);  // 8.58 N mm, motor shaft
  EXPECT_DOUBLE_EQ(r.rescue_motor.stall_torque_Nm, 0.00858 * 270 * 0.59);
  const robot::Provenance& p = provenance(r, "rescue.motor.stall_torque");
  EXPECT_EQ(p.source, robot::Source::inferred);
  EXPECT_EQ(p.unit, "N m");
  EXPECT_NE(p.note.find("nominal_torque x gear_ratio x efficiency"), std::string::npos);
}

TEST(DefaultScenario, ProvenanceRecordsValuesAsWritten) {
  const robot::RobotParams r = default_scenario().robot;
  EXPECT_EQ(r.provenance.size(), 42u + 3u + 6u + 1u);  // scalar parameters, the wheel motor's electrical
                                                         // constants, module radii, derived torque
  const robot::Provenance& radius = provenance(r, "body.radius");
  EXPECT_EQ(radius.value, 40.0);
  EXPECT_EQ(radius.unit, "mm");
  EXPECT_EQ(radius.source, robot::Source::assumed);
  const robot::Provenance& k = provenance(r, "spring.stiffness");
  EXPECT_EQ(k.value, 3.0);
  EXPECT_EQ(k.unit, "N/mm");
  EXPECT_EQ(k.source, robot::Source::paper);
  EXPECT_EQ(k.note, "Sec. III-A: 'We chose the stiffness to be 3 N/mm'");
  EXPECT_EQ(provenance(r, "arm.modules[5].pivot_radius").value, 180.0);
}

TEST(DefaultScenario, EmbeddedEqualsTheFilesOnDisk) {
  const Scenario disk = load_scenario_file(kSource + "/benches/scenarios/default.yaml");
  EXPECT_EQ(disk.robot_file, kSource + "/robots/smartcrawler.yaml");  // resolved against the file's directory
  EXPECT_EQ(write_resolved_yaml(disk), write_resolved_yaml(default_scenario()));

  const robot::RobotParams robot = load_robot_file(kSource + "/robots/smartcrawler.yaml");
  Scenario with_disk_robot = default_scenario();
  with_disk_robot.robot = robot;
  EXPECT_EQ(write_resolved_yaml(with_disk_robot), write_resolved_yaml(default_scenario()));
}

// robots/smartcrawler_9in.yaml starts from smartcrawler.yaml: the keys it gives replace the base's
// (with their own provenance), every other parameter is the base's, value and provenance alike.
TEST(LoadRobot, VariantTakesEveryParameterItDoesNotSetFromItsBase) {
  const robot::RobotParams base = load_robot_file(kSource + "/robots/smartcrawler.yaml");
  const robot::RobotParams nine = load_robot_file(kSource + "/robots/smartcrawler_9in.yaml");
  EXPECT_EQ(nine.name, "smartcrawler_9in");
  EXPECT_EQ(nine.body_radius_m, 0.030);
  EXPECT_EQ(nine.wheel_radius_m, 0.030);
  ASSERT_EQ(nine.arm_modules.size(), 1u);
  EXPECT_EQ(nine.arm_modules[0].name, "9in");
  EXPECT_EQ(nine.arm_modules[0].pivot_radius_m, 0.036);
  EXPECT_EQ(provenance(nine, "wheel.radius").source, robot::Source::assumed);
  EXPECT_NE(provenance(nine, "wheel.radius").note.find("9 in variant"), std::string::npos);
  const std::set<std::string> replaced{"body.radius", "wheel.radius", "arm.modules[0].pivot_radius"};
  int shared = 0;
  for (const robot::Provenance& p : base.provenance) {
    if (replaced.count(p.key) || p.key.rfind("arm.modules", 0) == 0) continue;
    const robot::Provenance& q = provenance(nine, p.key);
    EXPECT_EQ(q.value, p.value) << p.key;
    EXPECT_EQ(q.unit, p.unit) << p.key;
    EXPECT_EQ(q.note, p.note) << p.key;
    ++shared;
  }
  EXPECT_GT(shared, 30);
  EXPECT_EQ(nine.spring_stiffness_N_per_m, base.spring_stiffness_N_per_m);
  EXPECT_EQ(nine.arm_length_m, base.arm_length_m);
  EXPECT_EQ(nine.body_mass_kg, base.body_mass_kg);
}

TEST(LoadScenario, MissingKeysTakeTheHeaderDefaults) {
  const Scenario s = load_scenario_text("robot: {file: smartcrawler.yaml}\n", "minimal.yaml", kSource + "/robots");
  const Scenario defaults;
  EXPECT_EQ(s.name, defaults.name);
  EXPECT_EQ(s.source_file, "minimal.yaml");
  EXPECT_EQ(s.pipe.inner_diameter_m, defaults.pipe.inner_diameter_m);
  EXPECT_EQ(s.pipe.segments_around, defaults.pipe.segments_around);
  EXPECT_EQ(s.controller.max_angle_rad, defaults.controller.max_angle_rad);
  EXPECT_EQ(s.monitor.max_speed_mps, defaults.monitor.max_speed_mps);
  EXPECT_EQ(s.sim.solver_iterations, defaults.sim.solver_iterations);
  EXPECT_EQ(s.sensors.imu_angle_noise_rad, 0.0);
}

// The creep contact on Bullet's solver needs 300 iterations (docs/physics-findings.md section 3.1):
// without sim.solver_iterations it gets them; a number the file gives is kept, and the Coulomb
// contact keeps the default 30. With the default direct solver the count is not read (stays 30).
TEST(LoadScenario, CreepWithoutSolverIterationsGetsThreeHundred) {
  const auto iterations = [](const std::string& extra) {
    return load_scenario_text("robot: {file: smartcrawler.yaml}\n" + extra, "creep.yaml", kSource + "/robots")
        .sim.solver_iterations;
  };
  const std::string bullet = "sim: {contact_solver: bullet}\n";
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14, wheel_lateral: creep}\n" + bullet), 300);
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14, wheel_lateral: creep}\nsim: {contact_solver: bullet, seed: 3}\n"), 300);
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14, wheel_lateral: creep}\n"
                       "sim: {contact_solver: bullet, solver_iterations: 30}\n"), 30);
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14, wheel_lateral: coulomb}\n" + bullet), 30);
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14}\n" + bullet), 300);  // creep is the default
  EXPECT_EQ(iterations("pipe: {inner_diameter_in: 14}\n"), 30);
}

TEST(LoadScenario, AcceptsAlternativeUnitsAndNumberForms) {
  const Scenario s = load_scenario_text(
      "robot: {file: smartcrawler.yaml, arm_module: 16in}\n"
      "pipe: {inner_diameter_m: 0.4064, length_m: 1.5e1, inclination_rad: 0.5}\n"
      "flow: {speed_mps: .25, direction: with}\n"
      "start: {pitch_deg: -10, yaw_rad: +0.1}\n"
      "sim: {seed: 18446744073709551615}\n",
      "alt.yaml", kSource + "/robots");
  EXPECT_EQ(s.arm_module, "16in");
  EXPECT_EQ(s.pipe.inner_diameter_m, 0.4064);
  EXPECT_EQ(s.pipe.length_m, 15.0);
  EXPECT_EQ(s.pipe.inclination_rad, 0.5);
  EXPECT_FALSE(s.flow.speed_fitted);
  EXPECT_EQ(s.flow.speed_mps, 0.25);
  EXPECT_EQ(s.flow.direction, FlowDirection::with);
  EXPECT_EQ(s.start.pitch_rad, deg(-10));
  EXPECT_EQ(s.start.yaw_rad, 0.1);
  EXPECT_EQ(s.sim.seed, 18446744073709551615u);
}

}  // namespace
}  // namespace inpipe::config
