// The robot files' wheel gear motors against the DC motor's relations (robot::motor_consistency):
// robots/smartcrawler_inconsistent_motor.yaml's set (the default before issue 16 item 4) fails them,
// robots/smartcrawler.yaml's meets them, and the loader refuses an electrical set that disagrees
// with the mechanical one.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/robot/gear_motor.hpp"

namespace inpipe::robot {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;

GearMotorParams params(const GearMotor& g) {
  GearMotorParams p;
  p.gear_ratio = g.gear_ratio;
  p.gearbox_efficiency = g.gearbox_efficiency;
  p.torque_constant_Nm_per_A = g.torque_constant_Nm_per_A;
  p.no_load_current_A = g.no_load_current_A;
  p.stall_torque_Nm = g.stall_torque_Nm;
  p.no_load_speed_rad_s = g.no_load_speed_rad_s;
  p.max_continuous_torque_Nm = g.max_continuous_torque_Nm;
  return p;
}

// The earlier set states no electrical constants; its note calls it a "small 12 V DC motor". At 12 V:
//   back-EMF at no-load 0.0136 x 100 x 35 = 47.6 V, against at most 12 V (U - I0 R <= U for any R);
//   the R that would make the stall relation hold, k_t U N eta / stall = 0.0136 x 12 x 70 / 1 = 11.424 ohm,
//   leaves U - I0 R = 12 - 0.05 x 11.424 = 11.4288 V;
//   at the max-power point (0.5 N m, 17.5 rad/s) 8.75 W out; current 0.5 / (100 x 0.7 x 0.0136) + 0.05
//   = 0.57521 A, 12 x that = 6.9025 W in.
TEST(WheelMotorSets, TheEarlierSetFailsTheRelations) {
  const RobotParams r = config::load_robot_file(kSource + "/robots/smartcrawler_inconsistent_motor.yaml");
  const GearMotor& g = r.wheel_motor;
  EXPECT_EQ(g.supply_voltage_V, 0.0);  // not stated: the file keeps the earlier constants unchanged
  const double U = 12.0;
  const double R = g.torque_constant_Nm_per_A * U * g.gear_ratio * g.gearbox_efficiency / g.stall_torque_Nm;
  EXPECT_NEAR(R, 11.424, 1e-9);
  const MotorConsistency c = motor_consistency(params(g), {U, R, 1.0 / g.torque_constant_Nm_per_A});
  EXPECT_NEAR(c.back_emf_at_no_load_V, 47.6, 1e-9);
  EXPECT_NEAR(c.supply_minus_I0R_V, 11.4288, 1e-9);
  EXPECT_GT(c.back_emf_at_no_load_V, 3.9 * U);  // nearly four times any supply minus I0 R
  EXPECT_NEAR(c.stall_torque_from_constants_Nm, c.stall_torque_Nm, 1e-12);  // by the choice of R
  EXPECT_NEAR(c.max_power_out_W, 8.75, 1e-12);
  EXPECT_NEAR(c.power_in_at_max_power_W, 12.0 * (0.5 / (100 * 0.7 * 0.0136) + 0.05), 1e-12);
  EXPECT_NEAR(c.power_in_at_max_power_W, 6.9025, 1e-4);
  EXPECT_GT(c.worst_power_ratio, 1.0);  // more power out than in
  EXPECT_FALSE(is_consistent(c, 0.01));
  EXPECT_FALSE(is_consistent(c, 1.0));  // not a matter of tolerance
}

// The consistent set, by hand: U = 12 V, R = 3 ohm, k_t = 0.0117 N m/A, k_n = 816 rpm/V, I0 = 0.05 A,
// N = 29, eta = 0.75, w0 = 333 rpm = 34.872 rad/s, stall 1.02 N m:
//   back-EMF 0.0117 x 29 x 34.872 = 11.832 V; U - I0 R = 11.85 V (0.15 % apart)
//   stall from the constants 0.0117 x 4 x 29 x 0.75 = 1.0179 N m (0.21 % from 1.02)
//   k_t k_n = 0.0117 x 816 x 2 pi / 60 = 0.99978
//   max power out 1.02 x 34.872 / 4 = 8.892 W; in: 12 x (0.51 / (29 x 0.75 x 0.0117) + 0.05) = 24.65 W
TEST(WheelMotorSets, TheDefaultSetMeetsTheRelations) {
  const RobotParams r = config::load_robot_file(kSource + "/robots/smartcrawler.yaml");
  const GearMotor& g = r.wheel_motor;
  const MotorConsistency c =
      motor_consistency(params(g), {g.supply_voltage_V, g.terminal_resistance_ohm, g.speed_constant_rad_s_per_V});
  EXPECT_NEAR(c.back_emf_at_no_load_V, 0.0117 * 29 * 333 * 2 * M_PI / 60, 1e-12);
  EXPECT_NEAR(c.back_emf_at_no_load_V, 11.832, 1e-3);
  EXPECT_NEAR(c.supply_minus_I0R_V, 11.85, 1e-12);
  EXPECT_NEAR(c.stall_torque_from_constants_Nm, 1.0179, 1e-12);
  EXPECT_NEAR(c.kt_times_kn, 0.99978, 1e-5);
  EXPECT_NEAR(c.max_power_out_W, 8.892, 1e-3);
  EXPECT_NEAR(c.power_in_at_max_power_W, 24.65, 1e-2);
  EXPECT_LT(c.worst_power_ratio, 1.0);
  EXPECT_TRUE(is_consistent(c, 0.01));
  EXPECT_FALSE(is_consistent(c, 0.001));  // the rounding of three significant figures shows
  // Only the wheel motor differs from the earlier file.
  const RobotParams earlier = config::load_robot_file(kSource + "/robots/smartcrawler_inconsistent_motor.yaml");
  EXPECT_EQ(r.wheel_radius_m, earlier.wheel_radius_m);
  EXPECT_EQ(r.rescue_motor.torque_constant_Nm_per_A, earlier.rescue_motor.torque_constant_Nm_per_A);
  EXPECT_EQ(r.provenance.size(), earlier.provenance.size() + 3);  // the three electrical constants
}

// A robot file in a temporary folder starting from robots/<base> with `motor` as its
// wheel.motor overrides; returns the loader's error text ("" when it loads).
std::string load_error(const std::string& motor, const std::string& base = "smartcrawler_inconsistent_motor.yaml") {
  const auto dir = std::filesystem::temp_directory_path() / ("inpipe_wheel_motor_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "robot.yaml").string();
  std::ofstream(path) << "base: " << kSource << "/robots/" << base << "\nname: t\nwheel:\n  motor:\n" << motor;
  try {
    config::load_robot_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WheelMotorSets, LoaderRefusesElectricalConstantsThatDisagree) {
  const std::string u = "    supply_voltage: {value: 12, unit: V, source: assumed, note: x}\n";
  const std::string r = "    terminal_resistance: {value: 11.424, unit: ohm, source: assumed, note: x}\n";
  const std::string k = "    speed_constant: {value: 73.529411764705882, unit: rad/s/V, source: assumed, note: x}\n";
  // The earlier mechanical constants with the electrical ones that fit their stall torque: the
  // back-EMF relation fails, and the message names the key and both numbers.
  const std::string e = load_error(u + r + k);
  EXPECT_NE(e.find("wheel.motor.no_load_speed"), std::string::npos) << e;
  EXPECT_NE(e.find("47.6 V"), std::string::npos) << e;
  EXPECT_NE(e.find("11.43 V"), std::string::npos) << e;
  // Two of the three: refused, naming the missing one.
  const std::string partial = load_error(u + r);
  EXPECT_NE(partial.find("wheel.motor.speed_constant"), std::string::npos) << partial;
  EXPECT_NE(partial.find("all three or none"), std::string::npos) << partial;
  // A unit that is not a voltage.
  EXPECT_NE(load_error("    supply_voltage: {value: 12, unit: A, source: assumed, note: x}\n" + r + k)
                .find("not a unit of a voltage"),
            std::string::npos);
  // On the consistent set: a stall torque 10 % high, a speed constant in the wrong unit's number.
  const std::string c = "smartcrawler.yaml";
  const std::string stall = load_error("    stall_torque: {value: 1.12, unit: N m, source: assumed, note: x}\n", c);
  EXPECT_NE(stall.find("wheel.motor.stall_torque"), std::string::npos) << stall;
  EXPECT_NE(stall.find("1.018 N m"), std::string::npos) << stall;
  const std::string kn = load_error("    speed_constant: {value: 816, unit: rad/s/V, source: assumed, note: x}\n", c);
  EXPECT_NE(kn.find("wheel.motor.speed_constant"), std::string::npos) << kn;
  EXPECT_EQ(load_error("    stall_torque: {value: 1.02, unit: N m, source: assumed, note: y}\n", c), "");
  // Nothing stated: the earlier file loads.
  EXPECT_EQ(load_error("    stall_torque: {value: 1.0, unit: N m, source: assumed, note: x}\n"), "");
}

}  // namespace
}  // namespace inpipe::robot
