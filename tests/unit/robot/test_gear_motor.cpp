// DC gear motor: speed-torque line, limits, winding current. Numbers worked by hand below.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "inpipe/robot/gear_motor.hpp"

namespace inpipe::robot {
namespace {

// A round-number motor so the hand arithmetic is easy to follow (not a catalogue motor).
GearMotorParams motor() {
  GearMotorParams p;
  p.gear_ratio = 100.0;
  p.gearbox_efficiency = 0.8;
  p.torque_constant_Nm_per_A = 0.01;   // 10 mN m / A at the motor shaft
  p.no_load_current_A = 0.05;
  p.stall_torque_Nm = 2.0;             // output
  p.no_load_speed_rad_s = 10.0;        // output
  p.max_continuous_torque_Nm = 0.5;
  return p;
}

TEST(GearMotor, AvailableTorqueEachQuadrant) {
  const GearMotorParams p = motor();
  // Driving forward at 2.5 rad/s: 2.0 x (1 - 2.5/10) = 1.5 N m
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 2.5, +1.0), 1.5);
  // Driving backward at -7.5 rad/s: 2.0 x (1 - 0.75) = 0.5 N m
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, -7.5, -1.0), 0.5);
  // Braking (torque against motion), either sense, any speed: full stall 2.0 N m
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 2.5, -1.0), 2.0);
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, -7.5, +1.0), 2.0);
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 30.0, -1.0), 2.0);
  // Standstill: stall torque
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 0.0, +1.0), 2.0);
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 0.0, -1.0), 2.0);
  // At and beyond the no-load speed in the driving sense: nothing
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 10.0, +1.0), 0.0);
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, 12.0, +1.0), 0.0);
  EXPECT_DOUBLE_EQ(available_torque_Nm(p, -12.0, -1.0), 0.0);
}

TEST(GearMotor, ApplyLimitsClampsToTheLine) {
  const GearMotorParams p = motor();
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, 1.0, 2.5), 1.0);    // inside the line
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, 3.0, 2.5), 1.5);    // clamped to 2 x (1 - 0.25)
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, -3.0, 2.5), -2.0);  // braking: full stall
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, -3.0, -5.0), -1.0); // driving backward at half speed
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, 0.3, 10.0), 0.0);   // the clamp at w0
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, 0.3, 9.0), 0.2);    // 2 x (1 - 0.9)
  EXPECT_DOUBLE_EQ(apply_limits_Nm(p, 0.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(max_driving_speed_rad_s(p, 0.5), 7.5);  // 10 x (1 - 0.5/2)
  EXPECT_DOUBLE_EQ(max_driving_speed_rad_s(p, 3.0), 0.0);
}

TEST(GearMotor, WindingCurrentFormula) {
  const GearMotorParams p = motor();
  // Driving: shaft = 0.8 / (100 x 0.8) = 0.01 N m -> 0.01/0.01 + 0.05 = 1.05 A
  EXPECT_NEAR(winding_current_A(p, 0.8, 3.0), 1.05, 1e-12);
  // Driving backward: same magnitude, negative
  EXPECT_NEAR(winding_current_A(p, -0.8, -3.0), -1.05, 1e-12);
  // Holding at standstill counts as driving
  EXPECT_NEAR(winding_current_A(p, 0.8, 0.0), 1.05, 1e-12);
  // Back-driven (torque against motion): shaft = 0.8 x 0.8 / 100 = 0.0064 N m -> 0.64 + 0.05 = 0.69 A
  EXPECT_NEAR(winding_current_A(p, 0.8, -3.0), 0.69, 1e-12);
  EXPECT_NEAR(winding_current_A(p, -0.8, 3.0), -0.69, 1e-12);
  // Zero torque: friction current along the speed, nothing at rest
  EXPECT_NEAR(winding_current_A(p, 0.0, 3.0), 0.05, 1e-12);
  EXPECT_NEAR(winding_current_A(p, 0.0, -3.0), -0.05, 1e-12);
  EXPECT_EQ(winding_current_A(p, 0.0, 0.0), 0.0);
}

TEST(GearMotor, PapersRescueMotorCapacity) {
  // Paper: 8.58 N mm x 270 = 2316.6 N mm (efficiency left out).
  EXPECT_NEAR(max_output_torque_from_nominal_Nm(8.58e-3, 270.0, 1.0), 2.3166, 1e-12);
  // With a gearbox efficiency, e.g. 0.73: 2.3166 x 0.73 = 1.691118 N m (below the ~2.2 N m the
  // paper asks for).
  EXPECT_NEAR(max_output_torque_from_nominal_Nm(8.58e-3, 270.0, 0.73), 1.691118, 1e-12);
  EXPECT_THROW(max_output_torque_from_nominal_Nm(8.58e-3, 270.0, 1.2), std::invalid_argument);
}

TEST(GearMotor, ContinuousRatingAndValidation) {
  GearMotorParams p = motor();
  EXPECT_DOUBLE_EQ(continuous_rating_ratio(p, -1.0), 2.0);
  EXPECT_NO_THROW(validate(p));
  p.gearbox_efficiency = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = motor();
  p.no_load_speed_rad_s = -1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// The relations on the round-number motor, by hand: U = 10.2 V, R = 4 ohm, k_n = 100 rad/s/V.
//   back-EMF at no-load k_t N w0 = 0.01 x 100 x 10 = 10 V;  U - I0 R = 10.2 - 0.05 x 4 = 10.0 V
//   stall from the constants: 0.01 x (10.2 / 4) x 100 x 0.8 = 2.04 N m (stated 2.0: 2 % off)
//   max power out at w0/2: 2 x 0.5 x 5 = 5 W; current there 1.0 / (100 x 0.8 x 0.01) + 0.05 = 1.3 A,
//   power in 10.2 x 1.3 = 13.26 W.
TEST(GearMotor, ConsistencyRelationsByHand) {
  const MotorConsistency c = motor_consistency(motor(), {10.2, 4.0, 100.0});
  EXPECT_NEAR(c.back_emf_at_no_load_V, 10.0, 1e-12);
  EXPECT_NEAR(c.supply_minus_I0R_V, 10.0, 1e-12);
  EXPECT_NEAR(c.stall_torque_from_constants_Nm, 2.04, 1e-12);
  EXPECT_DOUBLE_EQ(c.stall_torque_Nm, 2.0);
  EXPECT_NEAR(c.kt_times_kn, 1.0, 1e-12);
  EXPECT_NEAR(c.max_power_out_W, 5.0, 1e-12);
  EXPECT_NEAR(c.power_in_at_max_power_W, 13.26, 1e-12);
  EXPECT_GE(c.worst_power_ratio, 5.0 / 13.26);  // the max-power point is one of the speeds scanned
  EXPECT_LT(c.worst_power_ratio, 1.0);
  EXPECT_TRUE(is_consistent(c, 0.03));
  EXPECT_FALSE(is_consistent(c, 0.01));  // the stall torque is 2 % off
  // At 3 V the same line would deliver more than it draws: at w0/2, 5 W out for 3 x 1.3 = 3.9 W in.
  const MotorConsistency low = motor_consistency(motor(), {3.0, 4.0, 100.0});
  EXPECT_NEAR(low.power_in_at_max_power_W, 3.9, 1e-12);
  EXPECT_GT(low.worst_power_ratio, 1.0);
  EXPECT_FALSE(is_consistent(low, 10.0));  // fails on power whatever the tolerance
  EXPECT_THROW(motor_consistency(motor(), {12.0, 0.0, 100.0}), std::invalid_argument);
}

}  // namespace
}  // namespace inpipe::robot
