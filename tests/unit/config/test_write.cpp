// The resolved file: write -> load -> write gives the same text and bit-identical values.
#include "inpipe/config/write.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "inpipe/config/load.hpp"

namespace inpipe::config {
namespace {

const std::string kRobots = std::string(INPIPE_SOURCE_DIR) + "/robots";

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Every double of the scenario and its robot, bit for bit.
void expect_bit_identical(const Scenario& a, const Scenario& b) {
  const auto same = [](double x, double y, const char* what) { EXPECT_EQ(bits(x), bits(y)) << what; };
  same(a.pipe.inner_diameter_m, b.pipe.inner_diameter_m, "pipe.inner_diameter_m");
  same(a.pipe.length_m, b.pipe.length_m, "pipe.length_m");
  same(a.pipe.inclination_rad, b.pipe.inclination_rad, "pipe.inclination_rad");
  same(a.pipe.ring_spacing_m, b.pipe.ring_spacing_m, "pipe.ring_spacing_m");
  same(a.pipe.chunk_length_m, b.pipe.chunk_length_m, "pipe.chunk_length_m");
  same(a.pipe.wall_friction, b.pipe.wall_friction, "pipe.wall_friction");
  EXPECT_EQ(a.pipe.wheel_lateral.kind, b.pipe.wheel_lateral.kind);
  EXPECT_EQ(a.pipe.wall_model, b.pipe.wall_model);
  EXPECT_EQ(a.sim.contact_solver, b.sim.contact_solver);
  same(a.pipe.wheel_lateral.cornering_stiffness_N_per_rad, b.pipe.wheel_lateral.cornering_stiffness_N_per_rad,
       "pipe.wheel_cornering_stiffness_N_per_rad");
  same(a.pipe.wheel_lateral.min_speed_mps, b.pipe.wheel_lateral.min_speed_mps, "pipe.wheel_creep_min_speed_mps");
  same(a.flow.speed_mps, b.flow.speed_mps, "flow.speed_mps");
  same(a.goal.distance_m, b.goal.distance_m, "goal.distance_m");
  same(a.goal.speed_mps, b.goal.speed_mps, "goal.speed_mps");
  same(a.goal.timeout_s, b.goal.timeout_s, "goal.timeout_s");
  same(a.goal.acceleration_mps2, b.goal.acceleration_mps2, "goal.acceleration_mps2");
  EXPECT_EQ(a.start.clamped, b.start.clamped);
  same(a.start.axial_position_m, b.start.axial_position_m, "start.axial_position_m");
  same(a.start.settle_s, b.start.settle_s, "start.settle_s");
  same(a.start.roll_rad, b.start.roll_rad, "start.roll_rad");
  same(a.start.pitch_rad, b.start.pitch_rad, "start.pitch_rad");
  same(a.start.yaw_rad, b.start.yaw_rad, "start.yaw_rad");
  same(a.sensors.imu_angle_noise_rad, b.sensors.imu_angle_noise_rad, "sensors.imu_angle_noise_rad");
  same(a.sensors.imu_rate_noise_rad_s, b.sensors.imu_rate_noise_rad_s, "sensors.imu_rate_noise_rad_s");
  same(a.sensors.speed_noise_mps, b.sensors.speed_noise_mps, "sensors.speed_noise_mps");
  same(a.controller.max_angle_rad, b.controller.max_angle_rad, "controller.max_angle_rad");
  same(a.controller.max_rate_rad_s, b.controller.max_rate_rad_s, "controller.max_rate_rad_s");
  same(a.controller.max_speed_error_mps, b.controller.max_speed_error_mps, "controller.max_speed_error_mps");
  same(a.controller.max_speed_error_integral_m, b.controller.max_speed_error_integral_m, "controller.integral");
  same(a.controller.max_torque_Nm, b.controller.max_torque_Nm, "controller.max_torque_Nm");
  same(a.monitor.unstable_angle_rad, b.monitor.unstable_angle_rad, "monitor.unstable_angle_rad");
  same(a.monitor.stuck_window_s, b.monitor.stuck_window_s, "monitor.stuck_window_s");
  same(a.monitor.stuck_min_progress_m, b.monitor.stuck_min_progress_m, "monitor.stuck_min_progress_m");
  same(a.monitor.lost_contact_s, b.monitor.lost_contact_s, "monitor.lost_contact_s");
  same(a.monitor.transient_s, b.monitor.transient_s, "monitor.transient_s");
  same(a.monitor.max_speed_mps, b.monitor.max_speed_mps, "monitor.max_speed_mps");
  EXPECT_EQ(a.flow.speed_fitted, b.flow.speed_fitted);
  EXPECT_EQ(a.sim.seed, b.sim.seed);
  EXPECT_EQ(a.rescue.mode, b.rescue.mode);
  EXPECT_EQ(a.rescue.clearance_every_ticks, b.rescue.clearance_every_ticks);
  same(a.rescue.horizon_m, b.rescue.horizon_m, "rescue.horizon_m");
  same(a.rescue.track_half_width_m, b.rescue.track_half_width_m, "rescue.track_half_width_m");

  const robot::RobotParams &r = a.robot, &q = b.robot;
  same(r.body_mass_kg, q.body_mass_kg, "body.mass");
  same(r.arm_length_m, q.arm_length_m, "arm.length");
  same(r.pivot_axial_offset_m, q.pivot_axial_offset_m, "arm.pivot_axial_offset");
  same(r.spring_stiffness_N_per_m, q.spring_stiffness_N_per_m, "spring.stiffness");
  same(r.theta_min_rad, q.theta_min_rad, "spring.theta_min");
  same(r.theta_max_rad, q.theta_max_rad, "spring.theta_max");
  same(r.wheel_motor.no_load_speed_rad_s, q.wheel_motor.no_load_speed_rad_s, "wheel.motor.no_load_speed");
  same(r.rescue_motor_nominal_torque_Nm, q.rescue_motor_nominal_torque_Nm, "rescue.motor.nominal_torque");
  same(r.rescue_motor.stall_torque_Nm, q.rescue_motor.stall_torque_Nm, "rescue stall torque (derived)");
  same(r.spool_radial_from_pivot_m, q.spool_radial_from_pivot_m, "rescue.spool_radial_from_pivot");
  same(r.drag_force1_N, q.drag_force1_N, "drag.force1");
  ASSERT_EQ(r.arm_modules.size(), q.arm_modules.size());
  for (std::size_t i = 0; i < r.arm_modules.size(); ++i) {
    EXPECT_EQ(r.arm_modules[i].name, q.arm_modules[i].name);
    same(r.arm_modules[i].pivot_radius_m, q.arm_modules[i].pivot_radius_m, "module pivot radius");
  }
  ASSERT_EQ(r.provenance.size(), q.provenance.size());
  for (std::size_t i = 0; i < r.provenance.size(); ++i) {
    EXPECT_EQ(r.provenance[i].key, q.provenance[i].key);
    EXPECT_EQ(r.provenance[i].source, q.provenance[i].source);
    EXPECT_EQ(r.provenance[i].note, q.provenance[i].note);
  }
}

void expect_round_trip(const Scenario& s) {
  const std::string text = write_resolved_yaml(s);
  const Scenario again = load_scenario_text(text, "resolved.yaml", "");  // no base dir: robot is inline
  EXPECT_EQ(write_resolved_yaml(again), text);
  expect_bit_identical(s, again);
  // Once resolved, values are in SI as written: the provenance now says so.
  for (const robot::Provenance& p : again.robot.provenance) {
    if (p.key == "body.radius") {
      EXPECT_EQ(p.unit, "m");
      EXPECT_EQ(p.value, 0.04);
    }
  }
}

TEST(WriteResolved, DefaultRoundTripsBitForBit) { expect_round_trip(default_scenario()); }

TEST(WriteResolved, AwkwardValuesRoundTripBitForBit) {
  const Scenario s = load_scenario_text(
      "name: 'awkward \"name\" \\ with: colon # and hash'\n"
      "robot: {file: smartcrawler.yaml, arm_module: 22in}\n"
      "pipe: {inner_diameter_in: 21.999999999999996, length_m: 123.456789012345678, inclination_deg: 33.3333333,\n"
      "       segments_around: 17, ring_spacing_m: 0.1e-3, chunk_length_m: 0.7, wall_friction: 0.30000000000000004}\n"
      "flow: {speed_mps: 0.1, direction: with}\n"
      "goal: {distance_m: 1e-300, speed_mps: 1.56, timeout_s: 99999.99999999999}\n"
      "start: {axial_position_m: 0, settle_s: 0.333333333333333333, roll_deg: -59.99, pitch_rad: -0.0, yaw_deg: 7}\n"
      "sim: {tick_hz: 20000, control_every_ticks: 7, record_every_ticks: 100000, seed: 18446744073709551615,\n"
      "      contact_solver: bullet, solver_iterations: 1}\n"
      "sensors: {imu_angle_noise_deg: 0.123456789, imu_rate_noise_deg_s: 1e-9, speed_noise_mps: 2.5e-7}\n"
      "controller: {max_angle_deg: 3.3, max_rate_deg_s: 45, max_speed_error_mps: 0.011,\n"
      "             max_speed_error_integral_m: 1e-5, max_torque_Nm: 0.29999999999999999}\n"
      "monitor: {unstable_angle_deg: 45.5, stuck_window_s: 4.4, stuck_min_progress_m: 0.015, lost_contact_s: 0.25,\n"
      "          transient_s: 1.25, max_speed_mps: 7}\n"
      "rescue: {mode: predictive, clearance_every_ticks: 7, horizon_m: 0.30000000000000004,\n"
      "         track_half_width_mm: 12.345678901234567}\n",
      "awkward.yaml", kRobots);
  EXPECT_EQ(s.name, "awkward \"name\" \\ with: colon # and hash");
  expect_round_trip(s);
  const Scenario again = load_scenario_text(write_resolved_yaml(s), "resolved.yaml", "");
  EXPECT_EQ(again.name, s.name);
  EXPECT_EQ(again.arm_module, "22in");
  EXPECT_TRUE(std::signbit(again.start.pitch_rad));
  EXPECT_EQ(again.pipe.segments_around, 17);
  EXPECT_FALSE(again.flow.speed_fitted);
  EXPECT_EQ(again.flow.direction, FlowDirection::with);
  EXPECT_EQ(again.rescue.mode, RescueMode::predictive);
  EXPECT_EQ(again.rescue.clearance_every_ticks, 7);
}

// The creep wheel contact and its parameters are written with creep only, and read back bit for
// bit; a coulomb scenario's resolved file has no wheel_lateral key (it reads as before the key).
TEST(WriteResolved, WheelLateralCreepRoundTripsAndCoulombIsNotWritten) {
  const Scenario s = load_scenario_text(
      "robot: {file: smartcrawler.yaml}\n"
      "pipe: {inner_diameter_in: 14, wheel_lateral: creep, wheel_cornering_stiffness_N_per_rad: 123.45678901234567,\n"
      "       wheel_creep_min_speed_mps: 0.030000000000000002}\n",
      "creep.yaml", kRobots);
  EXPECT_EQ(s.pipe.wheel_lateral.kind, physics::WheelLateral::creep);
  EXPECT_EQ(s.pipe.wheel_lateral.cornering_stiffness_N_per_rad, 123.45678901234567);
  EXPECT_EQ(s.pipe.wheel_lateral.min_speed_mps, 0.030000000000000002);
  expect_round_trip(s);
  const std::string text = write_resolved_yaml(s);
  // creep is the default: its parameters are written, the kind is not.
  EXPECT_EQ(text.find("wheel_lateral:"), std::string::npos) << text;
  EXPECT_NE(text.find("  wheel_cornering_stiffness_N_per_rad: 123.45678901234567\n"
                      "  wheel_creep_min_speed_mps: 0.030000000000000002\n"),
            std::string::npos) << text;
  // Creep with the parameters' defaults.
  const Scenario d = load_scenario_text("robot: {file: smartcrawler.yaml}\npipe: {inner_diameter_in: 14, wheel_lateral: creep}\n",
                                        "creep_defaults.yaml", kRobots);
  EXPECT_EQ(d.pipe.wheel_lateral.cornering_stiffness_N_per_rad, 140.0);
  EXPECT_EQ(d.pipe.wheel_lateral.min_speed_mps, 0.05);
  expect_round_trip(d);
  // coulomb: the kind written, the creep parameters not.
  const Scenario c = load_scenario_text("robot: {file: smartcrawler.yaml}\npipe: {inner_diameter_in: 14, wheel_lateral: coulomb}\n",
                                        "coulomb.yaml", kRobots);
  EXPECT_EQ(c.pipe.wheel_lateral.kind, physics::WheelLateral::coulomb);
  EXPECT_NE(write_resolved_yaml(c).find("  wheel_lateral: coulomb\n"), std::string::npos);
  for (const char* key : {"wheel_cornering", "wheel_creep"})
    EXPECT_EQ(write_resolved_yaml(c).find(key), std::string::npos) << key;
  expect_round_trip(c);
  EXPECT_EQ(write_resolved_yaml(default_scenario()).find("wheel_lateral"), std::string::npos);
}

// The contact's keys: read, written only when they leave the default (analytic, direct, creep),
// and read back; stated at the default values they leave the resolved file as without them.
TEST(WriteResolved, ContactKeysRoundTripAndTheDefaultIsNotWritten) {
  const Scenario s = load_scenario_text(
      "robot: {file: smartcrawler.yaml}\npipe: {inner_diameter_in: 14, wall_model: mesh, wheel_lateral: coulomb}\n"
      "sim: {contact_solver: bullet, solver_iterations: 30}\n",
      "earlier.yaml", kRobots);
  EXPECT_EQ(s.pipe.wall_model, WallModel::mesh);
  EXPECT_EQ(s.sim.contact_solver, ContactSolver::bullet);
  expect_round_trip(s);
  const std::string text = write_resolved_yaml(s);
  EXPECT_NE(text.find("  wall_model: mesh\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  contact_solver: bullet\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  solver_iterations: 30\n"), std::string::npos) << text;
  const Scenario stated = load_scenario_text(
      "robot: {file: smartcrawler.yaml}\npipe: {inner_diameter_in: 14, wall_model: analytic, wheel_lateral: creep}\n"
      "sim: {contact_solver: direct}\n",
      "stated.yaml", kRobots);
  EXPECT_EQ(stated.pipe.wall_model, WallModel::analytic);
  EXPECT_EQ(stated.sim.contact_solver, ContactSolver::direct);
  const Scenario plain = load_scenario_text("robot: {file: smartcrawler.yaml}\npipe: {inner_diameter_in: 14}\n",
                                            "plain.yaml", kRobots);
  EXPECT_EQ(write_resolved_yaml(stated), write_resolved_yaml(plain));
  EXPECT_EQ(write_resolved_yaml(plain).find("solver_iterations"), std::string::npos);  // not Bullet's solver
  for (const char* key : {"wall_model", "contact_solver"})
    EXPECT_EQ(write_resolved_yaml(default_scenario()).find(key), std::string::npos) << key;
}

TEST(WriteResolved, SpellsEverythingOutInSiKeysWithAReplayHeader) {
  const std::string text = write_resolved_yaml(default_scenario());
  EXPECT_EQ(text.rfind("# Resolved scenario", 0), 0u);
  EXPECT_NE(text.find("inpipe run resolved.yaml"), std::string::npos);
  for (const char* line : {"  inner_diameter_m: 0.3556\n", "  inclination_rad: 0\n", "  speed_mps: fitted\n",
                           "  direction: against\n", "  seed: 1\n", "  mode: off\n", "  arm_module: \"auto\"\n",
                           "      length: {value: 0.082, unit: \"m\", source: paper, note: ",
                           "      stiffness: {value: 3000, unit: \"N/m\", source: paper, note: ",
                           "        - {name: \"14in\", pivot_radius: {value: 0.08, unit: \"m\", source: assumed, "})
    EXPECT_NE(text.find(line), std::string::npos) << line;
  for (const char* absent : {"_deg", "_in:", "unit: \"mm\"", "stall_torque: {value: 1.3"})
    EXPECT_EQ(text.find(absent), std::string::npos) << absent;
}

}  // namespace
}  // namespace inpipe::config
