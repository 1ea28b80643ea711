// The robot document: every parameter is {value, unit, source, note}; all are required.
// Problems are reported in file order (robot_children); cross-field checks follow the whole document,
// except the module radii, checked against body.radius as they are read.
#include <cmath>
#include <cstdio>
#include <set>

#include "load_detail.hpp"
#include "robot_schema.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/robot/gear_motor.hpp"

namespace inpipe::config::detail {
namespace {

using robot::RobotParams;

std::string join_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

robot::Source parse_source(const YAML::Node& n, const Where& w) {
  const std::string s = to_text(n, w);
  if (s == "paper") return robot::Source::paper;
  if (s == "inferred") return robot::Source::inferred;
  if (s == "assumed") return robot::Source::assumed;
  if (s == "designed") return robot::Source::designed;
  w.fail("source must be paper, inferred, assumed or designed, got \"" + s + "\"");
}

// Reads {value, unit, source, note} at `w` (robot-relative key `key`), checks its unit and range,
// records its provenance and returns the value in SI.
double read_param(const YAML::Node& node, const Where& w, const std::string& key, const Dimension& dim,
                  const Range& range, RobotParams& r) {
  const Map m(node, w, {"value", "unit", "source", "note"});
  const std::string every = "a robot parameter is {value, unit, source, note}";
  const double value = to_double(m.need("value", every), m.at("value"));
  const std::string unit_name = to_text(m.need("unit", every), m.at("unit"));
  const robot::Source source = parse_source(m.need("source", every), m.at("source"));
  const std::string note = to_text(m.need("note", every), m.at("note"));
  if (note.empty()) m.at("note").fail("must say where the value comes from (non-empty text)");

  const Unit* unit = nullptr;
  std::string allowed;
  for (const Unit& u : dim.units) {
    if (u.name == unit_name) unit = &u;
    allowed += (allowed.empty() ? "\"" : ", \"") + u.name + "\"";
  }
  if (!unit) m.at("unit").fail("\"" + unit_name + "\" is not a unit of " + dim.what + "; allowed: " + allowed);
  const double si = unit->to_si(value);
  if (!range.contains(si))
    w.fail("must be " + range.describe(*unit) + ", got " + m.need("value").Scalar() +
           (unit_name == "1" ? "" : " " + unit_name));
  r.provenance.push_back({key, value, unit_name, source, note});
  return si;
}

void read_modules(const YAML::Node& node, const Where& w, RobotParams& r) {
  if (!node.IsSequence() || node.size() == 0)
    w.fail("expected a non-empty list of {name, pivot_radius} (one entry per arm module size)");
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const Where wi = w.index(i);
    const Map m(node[i], wi, {"name", "pivot_radius"});
    robot::ArmModule module;
    module.name = to_text(m.need("name"), m.at("name"));
    if (module.name.empty() || !names.insert(module.name).second)
      m.at("name").fail("module names must be non-empty and unique; \"" + module.name + "\" is not");
    const std::string key = "arm.modules[" + std::to_string(i) + "].pivot_radius";
    module.pivot_radius_m = read_param(m.need("pivot_radius"), m.at("pivot_radius"), key,
                                       length_dimension(), any_value(), r);
    if (!(module.pivot_radius_m > r.body_radius_m))
      m.at("pivot_radius").fail("must be greater than body.radius (" + exact_number(r.body_radius_m) +
                                " m), got " + exact_number(module.pivot_radius_m) + " m");
    r.arm_modules.push_back(module);
  }
}

void read_section(const YAML::Node& node, const Where& w, const std::string& prefix, RobotParams& r) {
  const std::vector<std::string> keys = robot_children(prefix);
  const Map m(node, w, keys);
  for (const std::string& key : keys) {
    const std::string rel = join_path(prefix, key);
    const RobotParam* optional = find_robot_param(rel);
    if (optional && optional->optional && !m.find(key)) continue;  // left out: its field stays 0
    const YAML::Node& child = m.need(key, "every robot parameter is required");
    if (rel == "name") {
      r.name = to_text(child, m.at(key));
      if (r.name.empty()) m.at(key).fail("must be a non-empty name");
    } else if (rel == "arm.modules") {
      read_modules(child, m.at(key), r);
    } else if (const RobotParam* p = find_robot_param(rel)) {
      p->field(r) = read_param(child, m.at(key), rel, *p->dim, p->range, r);
    } else {
      read_section(child, m.at(key), rel, r);
    }
  }
}

// Four significant figures, for the motor's messages (the relations hold to about three).
std::string figures(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// The wheel motor's electrical constants: all three or none; when given, the mechanical constants
// must agree with them (robot::motor_consistency) within kMotorTolerance, the rounding of a
// catalogue's three significant figures with margin.
void check_wheel_motor(const RobotParams& r, const Where& where) {
  const robot::GearMotor& g = r.wheel_motor;
  const int given = (g.supply_voltage_V > 0.0) + (g.terminal_resistance_ohm > 0.0) + (g.speed_constant_rad_s_per_V > 0.0);
  if (given == 0) return;
  const char* keys[] = {"wheel.motor.supply_voltage", "wheel.motor.terminal_resistance", "wheel.motor.speed_constant"};
  const double values[] = {g.supply_voltage_V, g.terminal_resistance_ohm, g.speed_constant_rad_s_per_V};
  for (int i = 0; i < 3; ++i)
    if (!(values[i] > 0.0))
      where.key(keys[i]).fail("missing: the wheel motor's supply_voltage, terminal_resistance and speed_constant "
                              "are given all three or none");
  robot::GearMotorParams p;
  p.gear_ratio = g.gear_ratio;
  p.gearbox_efficiency = g.gearbox_efficiency;
  p.torque_constant_Nm_per_A = g.torque_constant_Nm_per_A;
  p.no_load_current_A = g.no_load_current_A;
  p.stall_torque_Nm = g.stall_torque_Nm;
  p.no_load_speed_rad_s = g.no_load_speed_rad_s;
  p.max_continuous_torque_Nm = g.max_continuous_torque_Nm;
  const robot::MotorConsistency c =
      robot::motor_consistency(p, {g.supply_voltage_V, g.terminal_resistance_ohm, g.speed_constant_rad_s_per_V});
  constexpr double kMotorTolerance = 0.01;
  const auto off = [](double a, double b) { return std::abs(a - b) > kMotorTolerance * std::abs(b); };
  const std::string within = " within 1 %";
  if (off(c.back_emf_at_no_load_V, c.supply_minus_I0R_V))
    where.key("wheel.motor.no_load_speed").fail(
        "must agree with the electrical constants" + within + ": back-EMF at no-load torque_constant x gear_ratio x "
        "no_load_speed = " + figures(c.back_emf_at_no_load_V) + " V, supply_voltage - no_load_current x "
        "terminal_resistance = " + figures(c.supply_minus_I0R_V) + " V");
  if (off(c.stall_torque_Nm, c.stall_torque_from_constants_Nm))
    where.key("wheel.motor.stall_torque").fail(
        "must agree with the electrical constants" + within + ": torque_constant x supply_voltage / "
        "terminal_resistance x gear_ratio x efficiency = " + figures(c.stall_torque_from_constants_Nm) +
        " N m, stated " + figures(c.stall_torque_Nm) + " N m");
  if (off(c.kt_times_kn, 1.0))
    where.key("wheel.motor.speed_constant").fail(
        "must be the inverse of torque_constant" + within + " (in SI): their product is " + figures(c.kt_times_kn));
  if (!(c.worst_power_ratio <= 1.0))
    where.key("wheel.motor.supply_voltage").fail(
        "too low for the speed-torque line: the motor would deliver " + figures(c.worst_power_ratio) +
        " times the electrical power it draws");
}

// The robot's topology, optional in a robot file (robot::Topology): `topology: {arms_per_ring: 3 or
// 4, rings: 1 or 2}`, and with rings: 2 also ring_spacing and ring_roll_offset, each {value, unit,
// source, note} with a source other than paper (the paper has one ring). Counts are plain integers;
// they are recorded with source paper when they are the paper's, designed otherwise. Whether a
// topology can run is the consumer's check: the full controller stack refuses any but the paper's
// (sim::build_assets), the passive drive runs them all.
void read_topology(const YAML::Node& node, const Where& w, RobotParams& r) {
  const Map m(node, w, {"arms_per_ring", "rings", "ring_spacing", "ring_roll_offset"});
  robot::Topology& t = r.topology;
  if (m.find("arms_per_ring")) {
    const long long n = to_integer(*m.find("arms_per_ring"), m.at("arms_per_ring"), 0, 1000);
    if (n != 3 && n != 4)
      m.at("arms_per_ring").fail("must be 3 (the paper's ring, arms at 120 deg) or 4 (designed, arms at 90 deg), got " +
                                 std::to_string(n));
    t.arms_per_ring = static_cast<int>(n);
  }
  if (m.find("rings")) {
    const long long n = to_integer(*m.find("rings"), m.at("rings"), 0, 1000);
    if (n != 1 && n != 2)
      m.at("rings").fail("must be 1 (the paper's) or 2 (designed: a second ring behind the first), got " + std::to_string(n));
    t.rings = static_cast<int>(n);
  }
  const auto count = [&](const std::string& key, int value, int paper) {
    r.provenance.push_back({"topology." + key, static_cast<double>(value), "1",
                            value == paper ? robot::Source::paper : robot::Source::designed,
                            value == paper ? "the paper's robot (Sec. II: one ring of three arms at 120 deg)"
                                           : "a topology beyond the paper's (one ring of three arms)"});
  };
  count("arms_per_ring", t.arms_per_ring, 3);
  count("rings", t.rings, 1);
  const auto ring_param = [&](const std::string& key, const Dimension& dim, const Range& range, double& si) {
    if (t.rings == 1) {
      if (m.find(key)) m.at(key).fail("is for a second ring only (rings: 2); this robot has one ring");
      return;
    }
    const std::string what = "required with rings: 2 ({value, unit, source, note})";
    si = read_param(m.need(key, what), m.at(key), "topology." + key, dim, range, r);
    if (r.provenance.back().source == robot::Source::paper)
      m.at(key).key("source").fail("cannot be paper: the paper's robot has one ring (designed, assumed or inferred)");
  };
  ring_param("ring_spacing", length_dimension(), positive(length_dimension().units.front()), t.ring_spacing_m);
  ring_param("ring_roll_offset", angle_dimension(), closed(-180, 180, angle_dimension().units[1]), t.ring_roll_offset_rad);
}

}  // namespace

robot::RobotParams parse_robot(const YAML::Node& given, const Where& where) {
  RobotParams r;
  YAML::Node doc = given;
  const bool has_topology = given.IsMap() && given["topology"];
  YAML::Node topology;
  if (has_topology) {
    topology = given["topology"];
    doc = YAML::Clone(given);
    doc.remove("topology");
  }
  read_section(doc, where, "", r);
  if (has_topology) read_topology(topology, where.key("topology"), r);

  if (!(r.theta_min_rad < r.theta_max_rad))
    where.key("spring.theta_max").fail("must be greater than spring.theta_min (0 < theta_min < theta_max < 90 deg)");
  if (std::abs(r.spring_a_m - r.arm_length_m) > 1e-9)
    where.key("spring.a").fail("must equal arm.length within 1e-9 m (both are OB in the paper); spring.a = " +
                               exact_number(r.spring_a_m) + " m, arm.length = " + exact_number(r.arm_length_m) + " m");
  if (r.drag_speed1_mps == r.drag_speed2_mps)
    where.key("drag.speed2").fail("must differ from drag.speed1 (two distinct points of the drag law)");
  if (!(r.drag_force2_N > r.drag_force1_N))
    where.key("drag.force2").fail("must be greater than drag.force1 (" + exact_number(r.drag_force1_N) + " N)");

  check_wheel_motor(r, where);

  // Derived: the rescue actuator's continuous output torque, with gearbox losses.
  r.rescue_motor.stall_torque_Nm =
      r.rescue_motor_nominal_torque_Nm * r.rescue_motor.gear_ratio * r.rescue_motor.gearbox_efficiency;
  r.provenance.push_back({"rescue.motor.stall_torque", r.rescue_motor.stall_torque_Nm, "N m",
                          robot::Source::inferred,
                          "rescue.motor.nominal_torque x gear_ratio x efficiency: the motor's continuous "
                          "torque at the output shaft, with gearbox losses"});
  return r;
}

}  // namespace inpipe::config::detail
