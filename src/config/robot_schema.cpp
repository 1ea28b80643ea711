#include "robot_schema.hpp"

#include <algorithm>
#include <cmath>

namespace inpipe::config::detail {
namespace {

const Dimension kLength{"a length", {si_unit("m"), {"mm", 1, 1000, "m"}, {"in", 254, 10000, "m"}}};
const Dimension kMass{"a mass", {si_unit("kg"), {"g", 1, 1000, "kg"}}};
const Dimension kAngle{"an angle", {si_unit("rad"), {"deg", M_PI, 180, "rad"}}};
const Dimension kForce{"a force", {si_unit("N")}};
const Dimension kTorque{"a torque", {si_unit("N m"), {"N mm", 1, 1000, "N m"}}};
const Dimension kStiffness{"a stiffness", {si_unit("N/m"), {"N/mm", 1000, 1, "N/m"}}};
const Dimension kRotDamping{"a rotational damping", {si_unit("N m s/rad")}};
const Dimension kLinDamping{"a linear damping", {si_unit("N s/m")}};
const Dimension kSpeed{"a speed", {si_unit("m/s")}};
const Dimension kAngularSpeed{"an angular speed", {si_unit("rad/s"), {"rpm", 2 * M_PI, 60, "rad/s"}}};
const Dimension kCurrent{"a current", {si_unit("A")}};
const Dimension kTorqueConstant{"a torque constant", {si_unit("N m/A")}};
const Dimension kRatio{"a dimensionless number", {si_unit("1")}};
const Dimension kVoltage{"a voltage", {si_unit("V")}};
const Dimension kResistance{"a resistance", {si_unit("ohm")}};
const Dimension kSpeedConstant{"a speed constant", {si_unit("rad/s/V"), {"rpm/V", 2 * M_PI, 60, "rad/s/V"}}};

enum class Bound { positive, non_negative, any, efficiency, friction, joint_angle };

RobotParam param(const char* key, const Dimension& dim, Bound b, double& (*field)(robot::RobotParams&)) {
  const Unit& si = dim.units.front();
  const Range range = b == Bound::positive       ? positive(si)
                      : b == Bound::non_negative ? non_negative(si)
                      : b == Bound::efficiency   ? open_closed(0, 1, si)
                      : b == Bound::friction     ? open_closed(0, 2, si)
                      : b == Bound::joint_angle  ? open(0, 90, kAngle.units[1])
                                                 : any_value();
  return RobotParam{key, &dim, range, field, false};
}
// A parameter a robot file may leave out (its field then stays 0).
RobotParam optional(RobotParam p) {
  p.optional = true;
  return p;
}

#define FIELD(member) [](robot::RobotParams& r) -> double& { return r.member; }
const std::vector<RobotParam>& robot_params() {
  using B = Bound;
  static const std::vector<RobotParam> params{
      param("body.mass", kMass, B::positive, FIELD(body_mass_kg)),
      param("body.radius", kLength, B::positive, FIELD(body_radius_m)),
      param("body.length", kLength, B::positive, FIELD(body_length_m)),
      param("body.friction", kRatio, B::friction, FIELD(body_friction)),
      param("arm.length", kLength, B::positive, FIELD(arm_length_m)),
      param("arm.mass", kMass, B::positive, FIELD(arm_mass_kg)),
      param("arm.com_from_pivot", kLength, B::positive, FIELD(arm_com_from_pivot_m)),
      param("arm.pivot_axial_offset", kLength, B::any, FIELD(pivot_axial_offset_m)),
      param("arm.damping", kRotDamping, B::non_negative, FIELD(arm_damping_Nm_s_per_rad)),
      param("spring.stiffness", kStiffness, B::positive, FIELD(spring_stiffness_N_per_m)),
      param("spring.t", kLength, B::positive, FIELD(spring_t_m)),
      param("spring.a", kLength, B::positive, FIELD(spring_a_m)),
      param("spring.theta_min", kAngle, B::joint_angle, FIELD(theta_min_rad)),
      param("spring.theta_max", kAngle, B::joint_angle, FIELD(theta_max_rad)),
      param("wheel.radius", kLength, B::positive, FIELD(wheel_radius_m)),
      param("wheel.mass", kMass, B::positive, FIELD(wheel_mass_kg)),
      param("wheel.friction", kRatio, B::friction, FIELD(wheel_friction)),
      param("wheel.motor.gear_ratio", kRatio, B::positive, FIELD(wheel_motor.gear_ratio)),
      param("wheel.motor.efficiency", kRatio, B::efficiency, FIELD(wheel_motor.gearbox_efficiency)),
      param("wheel.motor.torque_constant", kTorqueConstant, B::positive, FIELD(wheel_motor.torque_constant_Nm_per_A)),
      param("wheel.motor.no_load_current", kCurrent, B::non_negative, FIELD(wheel_motor.no_load_current_A)),
      param("wheel.motor.stall_torque", kTorque, B::positive, FIELD(wheel_motor.stall_torque_Nm)),
      param("wheel.motor.no_load_speed", kAngularSpeed, B::positive, FIELD(wheel_motor.no_load_speed_rad_s)),
      param("wheel.motor.max_continuous_torque", kTorque, B::positive, FIELD(wheel_motor.max_continuous_torque_Nm)),
      optional(param("wheel.motor.supply_voltage", kVoltage, B::positive, FIELD(wheel_motor.supply_voltage_V))),
      optional(param("wheel.motor.terminal_resistance", kResistance, B::positive,
                     FIELD(wheel_motor.terminal_resistance_ohm))),
      optional(param("wheel.motor.speed_constant", kSpeedConstant, B::positive,
                     FIELD(wheel_motor.speed_constant_rad_s_per_V))),
      param("rescue.motor.nominal_torque", kTorque, B::positive, FIELD(rescue_motor_nominal_torque_Nm)),
      param("rescue.motor.gear_ratio", kRatio, B::positive, FIELD(rescue_motor.gear_ratio)),
      param("rescue.motor.efficiency", kRatio, B::efficiency, FIELD(rescue_motor.gearbox_efficiency)),
      param("rescue.motor.torque_constant", kTorqueConstant, B::positive, FIELD(rescue_motor.torque_constant_Nm_per_A)),
      param("rescue.motor.no_load_current", kCurrent, B::non_negative, FIELD(rescue_motor.no_load_current_A)),
      param("rescue.motor.no_load_speed", kAngularSpeed, B::positive, FIELD(rescue_motor.no_load_speed_rad_s)),
      param("rescue.motor.max_continuous_torque", kTorque, B::positive, FIELD(rescue_motor.max_continuous_torque_Nm)),
      param("rescue.spool_radius", kLength, B::positive, FIELD(spool_radius_m)),
      param("rescue.anchor_from_pivot", kLength, B::positive, FIELD(anchor_from_pivot_m)),
      param("rescue.anchor_dorsal_offset", kLength, B::positive, FIELD(anchor_dorsal_offset_m)),
      param("rescue.spool_axial_from_pivot", kLength, B::any, FIELD(spool_axial_from_pivot_m)),
      param("rescue.spool_radial_from_pivot", kLength, B::any, FIELD(spool_radial_from_pivot_m)),
      param("rescue.string_stiffness", kStiffness, B::positive, FIELD(string_stiffness_N_per_m)),
      param("rescue.string_damping", kLinDamping, B::non_negative, FIELD(string_damping_N_s_per_m)),
      param("drag.speed1", kSpeed, B::any, FIELD(drag_speed1_mps)),
      param("drag.force1", kForce, B::positive, FIELD(drag_force1_N)),
      param("drag.speed2", kSpeed, B::any, FIELD(drag_speed2_mps)),
      param("drag.force2", kForce, B::positive, FIELD(drag_force2_N)),
  };
  return params;
}
#undef FIELD

}  // namespace

const Dimension& length_dimension() { return kLength; }
const Dimension& angle_dimension() { return kAngle; }

const RobotParam* find_robot_param(const std::string& key) {
  const auto& params = robot_params();
  const auto it = std::find_if(params.begin(), params.end(), [&](const RobotParam& p) { return p.key == key; });
  return it == params.end() ? nullptr : &*it;
}

std::vector<std::string> robot_children(const std::string& prefix) {
  std::vector<std::string> keys;
  if (prefix.empty()) keys.push_back("name");
  const std::string start = prefix.empty() ? "" : prefix + ".";
  for (const RobotParam& p : robot_params()) {
    if (p.key.compare(0, start.size(), start) != 0) continue;
    const std::string child = p.key.substr(start.size(), p.key.find('.', start.size()) - start.size());
    if (std::find(keys.begin(), keys.end(), child) == keys.end()) keys.push_back(child);
  }
  if (prefix == "arm") keys.push_back("modules");
  return keys;
}

const char* source_name(robot::Source s) {
  switch (s) {
    case robot::Source::paper: return "paper";
    case robot::Source::inferred: return "inferred";
    case robot::Source::assumed: return "assumed";
    case robot::Source::designed: return "designed";
  }
  return "?";
}

}  // namespace inpipe::config::detail
