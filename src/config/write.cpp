#include "inpipe/config/write.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "robot_schema.hpp"
#include "scenario_schema.hpp"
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

bool has_provenance(const robot::RobotParams& r, const std::string& key) {
  return std::any_of(r.provenance.begin(), r.provenance.end(), [&](const robot::Provenance& p) { return p.key == key; });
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
      if (p->optional && !has_provenance(r, rel)) continue;  // left out of the file
      o << indent << key << ": " << param(r, rel, p->field(r), p->dim->units.front().name) << "\n";
    } else {
      o << indent << key << ":\n";
      write_robot(o, r, rel, indent + "  ");
    }
  }
  // A topology block, when the file had one (load_robot.cpp records its counts' provenance).
  if (prefix.empty() && has_provenance(r, "topology.rings")) {
    const robot::Topology& t = r.topology;
    o << indent << "topology:\n" << indent << "  arms_per_ring: " << t.arms_per_ring << "\n"
      << indent << "  rings: " << t.rings << "\n";
    if (t.rings == 2)
      o << indent << "  ring_spacing: " << param(r, "topology.ring_spacing", t.ring_spacing_m, "m") << "\n"
        << indent << "  ring_roll_offset: " << param(r, "topology.ring_roll_offset", t.ring_roll_offset_rad, "rad") << "\n";
  }
}

// One network chain, as a YAML block list, at `indent`: each segment a flow map, except a tee with a
// branch chain, which is a block map so the chain can nest below it.
void write_chain(std::ostream& o, const std::vector<network::SegmentSpec>& chain, const std::string& indent) {
  const NetworkSchema& n = network_schema();
  for (const network::SegmentSpec& g : chain) {
    std::vector<std::pair<std::string, std::string>> kv{{n.kind.key, n.kinds.at(static_cast<std::size_t>(g.kind))}};
    const auto add = [&](const Field<network::SegmentSpec>& f, double v) { kv.emplace_back(f.si_key(), exact_number(v)); };
    switch (g.kind) {
      case network::SegmentKind::straight: add(n.length, g.length_m); break;
      case network::SegmentKind::bend:
        add(n.angle, g.bend_angle_rad);
        add(n.radius, g.bend_radius_m);
        add(n.turn_toward, g.turn_toward_rad);
        break;
      case network::SegmentKind::reducer:
        add(n.length, g.length_m);
        add(n.to_inner_diameter, g.to_inner_diameter_m);
        break;
      case network::SegmentKind::tee:
        add(n.run_length, g.length_m);
        add(n.branch_length, g.branch_length_m);
        add(n.branch_angle, g.branch_angle_rad);
        add(n.branch_toward, g.branch_toward_rad);
        add(n.branch_inner_diameter, g.branch_inner_diameter_m);
        break;
    }
    if (!g.id.empty()) kv.emplace_back(n.id.key, quoted(g.id));
    if (g.expect_inner_diameter_m) add(n.expect_inner_diameter, *g.expect_inner_diameter_m);
    if (g.expect_inclination_rad) add(n.expect_inclination, *g.expect_inclination_rad);
    if (g.kind == network::SegmentKind::tee && !g.branch.empty()) {
      for (std::size_t k = 0; k < kv.size(); ++k)
        o << indent << (k == 0 ? "- " : "  ") << kv[k].first << ": " << kv[k].second << "\n";
      o << indent << "  " << n.branch_segments.key << ":\n";
      write_chain(o, g.branch, indent + "    ");
    } else {
      o << indent << "- {";
      for (std::size_t k = 0; k < kv.size(); ++k) o << (k ? ", " : "") << kv[k].first << ": " << kv[k].second;
      o << "}\n";
    }
  }
}

void write_network(std::ostream& o, const network::NetworkSpec& spec, const std::string& indent) {
  const NetworkSchema& n = network_schema();
  o << indent << n.name.key << ": " << quoted(spec.name) << "\n";
  o << indent << n.inner_diameter.si_key() << ": " << exact_number(spec.inner_diameter_m) << "\n";
  o << indent << n.start.key << ": {" << n.origin.key << ": [" << exact_number(spec.origin_W.x()) << ", "
    << exact_number(spec.origin_W.y()) << ", " << exact_number(spec.origin_W.z()) << "], " << n.heading.si_key() << ": "
    << exact_number(spec.heading_rad) << ", " << n.inclination.si_key() << ": " << exact_number(spec.inclination_rad)
    << "}\n";
  o << indent << n.segments.key << ":\n";
  write_chain(o, spec.segments, indent + "  ");
}

std::string recipe_map(const obstacles::SedimentRecipe& r) { return "{" + flow_entries(sediment_fields(), r) + "}"; }

// The obstacle's kind, its placement, then the rest of its keys.
std::string obstacle_map(const ObstaclePlacement& p) {
  const auto& fields = obstacle_fields();
  return "{" + flow_entries(fields, p.spec, 0, 1) + ", " + flow_entries(obstacle_placement_fields(), p) + ", " +
         flow_entries(fields, p.spec, 1) + "}";
}

void write_robot_section(std::ostream& o, const Scenario& s, const ScenarioSection& section) {
  o << section.key << ":\n  " << kArmModuleKey << ": " << quoted(s.arm_module) << "\n  " << kInlineKey << ":\n";
  robot::RobotParams robot = s.robot;  // the field accessors take a mutable robot
  write_robot(o, robot, "", "    ");
}

void write_network_section(std::ostream& o, const Scenario& s, const ScenarioSection& section) {
  if (!s.network) return;
  if (!s.network_file.empty()) o << "# network from " << s.network_file << "\n";
  o << section.key << ":\n  " << kInlineKey << ":\n";
  write_network(o, *s.network, "    ");
}

void write_route_section(std::ostream& o, const Scenario& s, const ScenarioSection& section) {
  if (!s.network || s.route.choices.empty()) return;
  o << section.key << ":\n";
  for (const auto& [id, c] : s.route.choices)
    o << "  " << quoted(id) << ": " << (c == network::TeeChoice::run ? "run" : "branch") << "\n";
}

// Inline recipes: a stored octree was checked equal to its recipe's when it was loaded, so the
// recipe alone regenerates it.
void write_sediment_section(std::ostream& o, const Scenario& s, const ScenarioSection& section) {
  if (s.sediment.empty()) return;
  o << section.key << ":\n";
  for (const SedimentPlacement& p : s.sediment) {
    if (!p.recipe_file.empty()) o << "  # recipe from " << p.recipe_file << " (octree " << p.octree_file << ")\n";
    o << "  - " << flow_entries(sediment_placement_fields(), p) << "\n    " << kInlineKey << ": " << recipe_map(p.recipe)
      << "\n";
  }
}

void write_obstacles_section(std::ostream& o, const Scenario& s, const ScenarioSection& section) {
  if (s.obstacles.empty()) return;
  o << section.key << ":\n";
  for (const ObstaclePlacement& p : s.obstacles) o << "  - " << obstacle_map(p) << "\n";
}

}  // namespace

std::string write_resolved_yaml(const Scenario& s) {
  std::ostringstream o;
  o << "# Resolved scenario: every value spelled out, in SI units; the robot is inline.\n"
       "# This file alone replays the run: inpipe run resolved.yaml\n";
  for (const ScenarioSection& section : scenario_sections()) {
    switch (section.kind) {
      case SectionKind::name: o << section.key << ": " << quoted(s.name) << "\n"; break;
      case SectionKind::robot: write_robot_section(o, s, section); break;
      case SectionKind::network: write_network_section(o, s, section); break;
      case SectionKind::route: write_route_section(o, s, section); break;
      case SectionKind::fields: {
        // A section none of whose fields is written (insertion with mode off) is left out, so that
        // resolved files of runs that do not use it stay as they were.
        std::ostringstream block;
        write_block(block, section.fields, s, "  ");
        if (block.str().empty()) break;
        o << section.key << ":\n" << block.str();
        break;
      }
      case SectionKind::sediment: write_sediment_section(o, s, section); break;
      case SectionKind::obstacles: write_obstacles_section(o, s, section); break;
    }
  }
  return o.str();
}

}  // namespace inpipe::config
