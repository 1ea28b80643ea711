#include "inpipe/config/write.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "robot_schema.hpp"
#include "units.hpp"
#include "inpipe/core/error.hpp"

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

// The pipe section's wheel_lateral keys, only when creep is chosen (a coulomb scenario's resolved
// file stays as it was before the key existed).
void write_wheel_lateral(std::ostream& o, const PipeConfig& p) {
  if (p.wheel_lateral.kind != physics::WheelLateral::creep) return;
  o << "  wheel_lateral: creep\n"
    << "  wheel_cornering_stiffness_N_per_rad: " << exact_number(p.wheel_lateral.cornering_stiffness_N_per_rad) << "\n"
    << "  wheel_creep_min_speed_mps: " << exact_number(p.wheel_lateral.min_speed_mps) << "\n";
}

// One network chain, as a YAML block list, at `indent`: each segment a flow map, except a tee with a
// branch chain, which is a block map so the chain can nest below it.
void write_chain(std::ostream& o, const std::vector<network::SegmentSpec>& chain, const std::string& indent) {
  for (const network::SegmentSpec& g : chain) {
    std::vector<std::pair<std::string, std::string>> kv;
    switch (g.kind) {
      case network::SegmentKind::straight:
        kv = {{"kind", "straight"}, {"length_m", exact_number(g.length_m)}};
        break;
      case network::SegmentKind::bend:
        kv = {{"kind", "bend"}, {"angle_rad", exact_number(g.bend_angle_rad)}, {"radius_m", exact_number(g.bend_radius_m)},
              {"turn_toward_rad", exact_number(g.turn_toward_rad)}};
        break;
      case network::SegmentKind::reducer:
        kv = {{"kind", "reducer"}, {"length_m", exact_number(g.length_m)},
              {"to_inner_diameter_m", exact_number(g.to_inner_diameter_m)}};
        break;
      case network::SegmentKind::tee:
        kv = {{"kind", "tee"}, {"run_length_m", exact_number(g.length_m)},
              {"branch_length_m", exact_number(g.branch_length_m)}, {"branch_angle_rad", exact_number(g.branch_angle_rad)},
              {"branch_toward_rad", exact_number(g.branch_toward_rad)},
              {"branch_inner_diameter_m", exact_number(g.branch_inner_diameter_m)}};
        break;
    }
    if (!g.id.empty()) kv.emplace_back("id", quoted(g.id));
    if (g.expect_inner_diameter_m) kv.emplace_back("expect_inner_diameter_m", exact_number(*g.expect_inner_diameter_m));
    if (g.expect_inclination_rad) kv.emplace_back("expect_inclination_rad", exact_number(*g.expect_inclination_rad));
    if (g.kind == network::SegmentKind::tee && !g.branch.empty()) {
      for (std::size_t k = 0; k < kv.size(); ++k)
        o << indent << (k == 0 ? "- " : "  ") << kv[k].first << ": " << kv[k].second << "\n";
      o << indent << "  branch_segments:\n";
      write_chain(o, g.branch, indent + "    ");
    } else {
      o << indent << "- {";
      for (std::size_t k = 0; k < kv.size(); ++k) o << (k ? ", " : "") << kv[k].first << ": " << kv[k].second;
      o << "}\n";
    }
  }
}

void write_network(std::ostream& o, const network::NetworkSpec& n, const std::string& indent) {
  o << indent << "name: " << quoted(n.name) << "\n";
  o << indent << "inner_diameter_m: " << exact_number(n.inner_diameter_m) << "\n";
  o << indent << "start: {origin_m: [" << exact_number(n.origin_W.x()) << ", " << exact_number(n.origin_W.y()) << ", "
    << exact_number(n.origin_W.z()) << "], heading_rad: " << exact_number(n.heading_rad)
    << ", inclination_rad: " << exact_number(n.inclination_rad) << "}\n";
  o << indent << "segments:\n";
  write_chain(o, n.segments, indent + "  ");
}

std::string recipe_map(const obstacles::SedimentRecipe& r) {
  std::string m = "{kind: " + obstacles::to_string(r.kind) + ", pipe_inner_diameter_m: " +
                  exact_number(r.pipe_inner_diameter_m) + ", resolution_m: " + exact_number(r.resolution_m) +
                  ", length_m: " + exact_number(r.length_m) + ", height_m: " + exact_number(r.height_m);
  if (r.kind == obstacles::SedimentKind::mound) m += ", width_m: " + exact_number(r.width_m);
  if (r.kind != obstacles::SedimentKind::mound) m += ", ramp_m: " + exact_number(r.ramp_m);
  if (r.kind == obstacles::SedimentKind::dunes)
    m += ", base_m: " + exact_number(r.base_m) + ", count: " + std::to_string(r.count) + ", seed: " + std::to_string(r.seed);
  return m + "}";
}

std::string obstacle_map(const obstacles::ObstacleSpec& b, double at_s_m) {
  using K = obstacles::ObstacleKind;
  std::string m = "{kind: " + obstacles::to_string(b.kind) + ", at_s_m: " + exact_number(at_s_m) +
                  ", height_m: " + exact_number(b.height_m) + ", length_m: " + exact_number(b.length_m);
  if (b.kind == K::debris_block) m += ", width_m: " + exact_number(b.width_m);
  if (b.kind != K::weld_bead) m += ", angle_rad: " + exact_number(b.angle_rad);
  if (b.kind == K::step || b.kind == K::nodules) m += ", span_rad: " + exact_number(b.span_rad);
  if (b.kind == K::nodules) m += ", count: " + std::to_string(b.count) + ", seed: " + std::to_string(b.seed);
  return m + "}";
}

}  // namespace

std::string write_resolved_yaml(const Scenario& s) {
  std::ostringstream o;
  o << "# Resolved scenario: every value spelled out, in SI units; the robot is inline.\n"
       "# This file alone replays the run: inpipe run resolved.yaml\n";
  o << "name: " << quoted(s.name) << "\n";
  o << "robot:\n  arm_module: " << quoted(s.arm_module) << "\n  inline:\n";
  robot::RobotParams robot = s.robot;  // the field accessors take a mutable robot
  write_robot(o, robot, "", "    ");
  if (s.network) {
    if (!s.network_file.empty()) o << "# network from " << s.network_file << "\n";
    o << "network:\n  inline:\n";
    write_network(o, *s.network, "    ");
    if (!s.route.choices.empty()) {
      o << "route:\n";
      for (const auto& [id, c] : s.route.choices) o << "  " << quoted(id) << ": " << (c == network::TeeChoice::run ? "run" : "branch") << "\n";
    }
    Section(o, "pipe")
        ("segments_around", s.pipe.segments_around)
        ("ring_spacing_m", s.pipe.ring_spacing_m)
        ("bend_ring_spacing_m", s.pipe.bend_ring_spacing_m)
        ("chunk_length_m", s.pipe.chunk_length_m)
        ("wall_friction", s.pipe.wall_friction);
    write_wheel_lateral(o, s.pipe);
  } else {
    Section(o, "pipe")
        ("inner_diameter_m", s.pipe.inner_diameter_m)
        ("length_m", s.pipe.length_m)
        ("inclination_rad", s.pipe.inclination_rad)
        ("segments_around", s.pipe.segments_around)
        ("ring_spacing_m", s.pipe.ring_spacing_m)
        ("bend_ring_spacing_m", s.pipe.bend_ring_spacing_m)
        ("chunk_length_m", s.pipe.chunk_length_m)
        ("wall_friction", s.pipe.wall_friction);
    write_wheel_lateral(o, s.pipe);
  }
  if (!s.sediment.empty()) {
    // Inline recipes: a stored octree was checked equal to its recipe's when it was loaded, so the
    // recipe alone regenerates it.
    o << "sediment:\n";
    for (const SedimentPlacement& p : s.sediment) {
      if (!p.recipe_file.empty()) o << "  # recipe from " << p.recipe_file << " (octree " << p.octree_file << ")\n";
      o << "  - at_s_m: " << exact_number(p.at_s_m) << "\n    inline: " << recipe_map(p.recipe) << "\n";
    }
  }
  if (!s.obstacles.empty()) {
    o << "obstacles:\n";
    for (const ObstaclePlacement& p : s.obstacles) o << "  - " << obstacle_map(p.spec, p.at_s_m) << "\n";
  }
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
      ("speed_noise_mps", s.sensors.speed_noise_mps)
      ("localization", to_string(s.sensors.localization))
      ("encoder_noise_rad", s.sensors.encoder_noise_rad)
      ("encoder_counts_per_rev", s.sensors.encoder_counts_per_rev);
  Section(o, "controller")
      ("max_angle_rad", s.controller.max_angle_rad)
      ("max_rate_rad_s", s.controller.max_rate_rad_s)
      ("max_speed_error_mps", s.controller.max_speed_error_mps)
      ("max_speed_error_integral_m", s.controller.max_speed_error_integral_m)
      ("max_torque_Nm", s.controller.max_torque_Nm)
      ("phase_machine", std::string(s.controller.phase_machine ? "true" : "false"));
  Section(o, "monitor")
      ("unstable_angle_rad", s.monitor.unstable_angle_rad)
      ("stuck_window_s", s.monitor.stuck_window_s)
      ("stuck_min_progress_m", s.monitor.stuck_min_progress_m)
      ("lost_contact_s", s.monitor.lost_contact_s)
      ("transient_s", s.monitor.transient_s)
      ("max_speed_mps", s.monitor.max_speed_mps);
  Section(o, "rescue")
      ("mode", to_string(s.rescue.mode))
      ("clearance_every_ticks", s.rescue.clearance_every_ticks)
      ("clearance_min_travel_m", s.rescue.clearance_min_travel_m)
      ("clearance_max_every_ticks", s.rescue.clearance_max_every_ticks)
      ("horizon_m", s.rescue.horizon_m)
      ("track_half_width_m", s.rescue.track_half_width_m)
      ("two_wheel_balance", std::string(s.rescue.two_wheel_balance ? "true" : "false"));
  return o.str();
}

}  // namespace inpipe::config
