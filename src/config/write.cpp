#include "config/write.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "config/robot_schema.hpp"
#include "config/units.hpp"
#include "core/error.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

// A YAML double-quoted string.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      q += buf;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

const robot::Provenance& provenance(const robot::RobotParams& r, const std::string& key) {
  const auto it = std::find_if(r.provenance.begin(), r.provenance.end(),
                               [&](const robot::Provenance& p) { return p.key == key; });
  check(it != r.provenance.end(), "every robot parameter has a provenance entry (robot loaded by config)");
  return *it;
}

// {value, unit, source, note} with the value in SI.
std::string param(const robot::RobotParams& r, const std::string& key, double si, const std::string& si_unit) {
  const robot::Provenance& p = provenance(r, key);
  return "{value: " + exact_number(si) + ", unit: " + quoted(si_unit) + ", source: " + source_name(p.source) +
         ", note: " + quoted(p.note) + "}";
}

void write_robot(std::ostream& o, robot::RobotParams& r, const std::string& prefix, const std::string& indent) {
  for (const std::string& key : robot_children(prefix)) {
    const std::string rel = prefix.empty() ? key : prefix + "." + key;
    if (rel == "name") {
      o << indent << "name: " << quoted(r.name) << "\n";
    } else if (rel == "arm.modules") {
      o << indent << "modules:\n";
      for (std::size_t i = 0; i < r.arm_modules.size(); ++i) {
        const robot::ArmModule& m = r.arm_modules[i];
        o << indent << "  - {name: " << quoted(m.name) << ", pivot_radius: "
          << param(r, "arm.modules[" + std::to_string(i) + "].pivot_radius", m.pivot_radius_m, "m") << "}\n";
      }
    } else if (const RobotParam* p = find_robot_param(rel)) {
      o << indent << key << ": " << param(r, rel, p->field(r), p->dim->units.front().name) << "\n";
    } else {
      o << indent << key << ":\n";
      write_robot(o, r, rel, indent + "  ");
    }
  }
}

// Writes "  key: value" lines of one section.
class Section {
 public:
  Section(std::ostream& o, const char* name) : o_(o) { o_ << name << ":\n"; }
  Section& operator()(const char* key, double v) { return line(key, exact_number(v)); }
  Section& operator()(const char* key, int v) { return line(key, std::to_string(v)); }
  Section& operator()(const char* key, std::uint64_t v) { return line(key, std::to_string(v)); }
  Section& operator()(const char* key, const std::string& v) { return line(key, v); }

 private:
  Section& line(const char* key, const std::string& v) {
    o_ << "  " << key << ": " << v << "\n";
    return *this;
  }
  std::ostream& o_;
};

}  // namespace

std::string write_resolved_yaml(const Scenario& s) {
  std::ostringstream o;
  o << "# Resolved scenario: every value spelled out, in SI units; the robot is inline.\n"
       "# This file alone replays the run: inpipe run resolved.yaml\n";
  o << "name: " << quoted(s.name) << "\n";
  o << "robot:\n  arm_module: " << quoted(s.arm_module) << "\n  inline:\n";
  robot::RobotParams robot = s.robot;  // the field accessors take a mutable robot
  write_robot(o, robot, "", "    ");
  Section(o, "pipe")
      ("inner_diameter_m", s.pipe.inner_diameter_m)
      ("length_m", s.pipe.length_m)
      ("inclination_rad", s.pipe.inclination_rad)
      ("segments_around", s.pipe.segments_around)
      ("ring_spacing_m", s.pipe.ring_spacing_m)
      ("chunk_length_m", s.pipe.chunk_length_m)
      ("wall_friction", s.pipe.wall_friction);
  Section(o, "flow")
      ("speed_mps", s.flow.speed_fitted ? std::string("fitted") : exact_number(s.flow.speed_mps))
      ("direction", to_string(s.flow.direction));
  Section(o, "goal")
      ("distance_m", s.goal.distance_m)
      ("speed_mps", s.goal.speed_mps)
      ("acceleration_mps2", s.goal.acceleration_mps2)
      ("timeout_s", s.goal.timeout_s);
  Section(o, "start")
      ("axial_position_m", s.start.axial_position_m)
      ("settle_s", s.start.settle_s)
      ("roll_rad", s.start.roll_rad)
      ("pitch_rad", s.start.pitch_rad)
      ("yaw_rad", s.start.yaw_rad)
      ("clamped", std::string(s.start.clamped ? "true" : "false"));
  Section(o, "sim")
      ("tick_hz", s.sim.tick_hz)
      ("control_every_ticks", s.sim.control_every_ticks)
      ("record_every_ticks", s.sim.record_every_ticks)
      ("seed", s.sim.seed)
      ("solver_iterations", s.sim.solver_iterations);
  Section(o, "sensors")
      ("imu_angle_noise_rad", s.sensors.imu_angle_noise_rad)
      ("imu_rate_noise_rad_s", s.sensors.imu_rate_noise_rad_s)
      ("speed_noise_mps", s.sensors.speed_noise_mps);
  Section(o, "controller")
      ("max_angle_rad", s.controller.max_angle_rad)
      ("max_rate_rad_s", s.controller.max_rate_rad_s)
      ("max_speed_error_mps", s.controller.max_speed_error_mps)
      ("max_speed_error_integral_m", s.controller.max_speed_error_integral_m)
      ("max_torque_Nm", s.controller.max_torque_Nm);
  Section(o, "monitor")
      ("unstable_angle_rad", s.monitor.unstable_angle_rad)
      ("stuck_window_s", s.monitor.stuck_window_s)
      ("stuck_min_progress_m", s.monitor.stuck_min_progress_m)
      ("lost_contact_s", s.monitor.lost_contact_s)
      ("transient_s", s.monitor.transient_s)
      ("max_speed_mps", s.monitor.max_speed_mps);
  Section(o, "rescue")("mode", to_string(s.rescue.mode));
  return o.str();
}

}  // namespace inpipe::config
