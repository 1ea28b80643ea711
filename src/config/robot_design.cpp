// Designed robots (config/robot_design.hpp): overrides by key path, written as a robot file with
// `base:` and loaded through the robot loader, so that the study's robot and the written file's
// are the same RobotParams.
#include "inpipe/config/robot_design.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "load_detail.hpp"
#include "robot_schema.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

const std::string kModules = "arm.modules.";
const std::string kPivot = ".pivot_radius";

// The module name of "arm.modules.<name>.pivot_radius", or "" when `key` is not of that form.
std::string module_of(const std::string& key) {
  if (key.size() <= kModules.size() + kPivot.size() || key.compare(0, kModules.size(), kModules) != 0 ||
      key.compare(key.size() - kPivot.size(), kPivot.size(), kPivot) != 0)
    return "";
  return key.substr(kModules.size(), key.size() - kModules.size() - kPivot.size());
}

const Dimension* dimension_of(const std::string& key) {
  if (!module_of(key).empty()) return &length_dimension();
  const RobotParam* p = find_robot_param(key);
  return p ? p->dim : nullptr;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += (c == '\n' ? ' ' : c);
  }
  return q + "\"";
}

// Every scalar key in schema order (the file order of robots/smartcrawler.yaml).
void scalar_keys(const std::string& prefix, std::vector<std::string>& out) {
  for (const std::string& child : robot_children(prefix)) {
    const std::string rel = prefix.empty() ? child : prefix + "." + child;
    if (rel == "name" || rel == "arm.modules") continue;
    if (find_robot_param(rel)) out.push_back(rel);
    else scalar_keys(rel, out);
  }
}

}  // namespace

std::vector<std::string> robot_key_units(const std::string& key) {
  std::vector<std::string> u;
  if (const Dimension* d = dimension_of(key))
    for (const Unit& x : d->units) u.push_back(x.name);
  return u;
}

std::string robot_override_keys() {
  std::vector<std::string> keys;
  scalar_keys("", keys);
  keys.push_back("arm.modules.<module name>.pivot_radius");
  return join(keys);
}

double robot_key_to_si(const std::string& key, double value, const std::string& unit, const std::string& file,
                       const std::string& where) {
  const Dimension* d = dimension_of(key);
  if (!d) throw InputError(file, where, "\"" + key + "\" is not a robot key; allowed: " + robot_override_keys());
  std::string allowed;
  for (const Unit& u : d->units) {
    if (u.name == unit) return u.to_si(value);
    allowed += (allowed.empty() ? "\"" : ", \"") + u.name + "\"";
  }
  throw InputError(file, where, "\"" + unit + "\" is not a unit of " + d->what + " (" + key + "); allowed: " + allowed);
}

double robot_key_si(const robot::RobotParams& r, const std::string& key, const std::string& file,
                    const std::string& where) {
  const std::string module = module_of(key);
  if (!module.empty()) {
    std::string names;
    for (const robot::ArmModule& m : r.arm_modules) {
      if (m.name == module) return m.pivot_radius_m;
      names += (names.empty() ? "" : ", ") + m.name;
    }
    throw InputError(file, where, "robot " + r.name + " has no arm module \"" + module + "\"; its modules: " + names);
  }
  const RobotParam* p = find_robot_param(key);
  if (!p) throw InputError(file, where, "\"" + key + "\" is not a robot key; allowed: " + robot_override_keys());
  robot::RobotParams copy = r;
  return p->field(copy);
}

std::string designed_robot_yaml(const robot::RobotParams& base_robot, const std::string& base,
                                const std::string& name, const std::vector<RobotOverride>& overrides,
                                const std::string& note, const std::string& header) {
  // arm.length and spring.a are one length: an override of either sets both.
  std::map<std::string, RobotOverride> by_key;
  for (const RobotOverride& o : overrides) {
    by_key[o.key] = o;
    if (o.key == "arm.length" || o.key == "spring.a") {
      RobotOverride twin = o;
      twin.key = o.key == "arm.length" ? "spring.a" : "arm.length";
      by_key[twin.key] = twin;
    }
  }
  const auto param_text = [&](const RobotOverride& o) {
    return "{value: " + exact_number(o.value) + ", unit: " + quoted(o.unit) + ", source: designed, note: " +
           quoted(note) + "}";
  };
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "base: " << quoted(base) << "\n";
  out << "name: " << quoted(name) << "\n";
  // Sections in schema order, each written only when it holds an override.
  std::vector<std::string> keys;
  scalar_keys("", keys);
  bool modules_changed = false;
  for (const auto& kv : by_key) modules_changed = modules_changed || !module_of(kv.first).empty();
  std::vector<std::string> open;  // the section path written so far
  const auto enter = [&](const std::vector<std::string>& path) {
    std::size_t common = 0;
    while (common < open.size() && common < path.size() && open[common] == path[common]) ++common;
    open.resize(common);
    for (std::size_t i = common; i < path.size(); ++i) {
      out << std::string(2 * i, ' ') << path[i] << ":\n";
      open.push_back(path[i]);
    }
  };
  const auto split = [](const std::string& k) {
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t dot; (dot = k.find('.', from)) != std::string::npos; from = dot + 1) parts.push_back(k.substr(from, dot - from));
    parts.push_back(k.substr(from));
    return parts;
  };
  bool modules_written = !modules_changed;
  const auto write_modules = [&] {
    enter({"arm"});
    out << "  modules:\n";
    for (std::size_t i = 0; i < base_robot.arm_modules.size(); ++i) {
      const robot::ArmModule& m = base_robot.arm_modules[i];
      const auto it = by_key.find(kModules + m.name + kPivot);
      std::string value;
      if (it != by_key.end()) {
        value = param_text(it->second);
      } else {
        const std::string pkey = "arm.modules[" + std::to_string(i) + "].pivot_radius";
        const auto p = std::find_if(base_robot.provenance.begin(), base_robot.provenance.end(),
                                    [&](const robot::Provenance& x) { return x.key == pkey; });
        check(p != base_robot.provenance.end(), "designed_robot_yaml: every module has a provenance entry");
        value = "{value: " + exact_number(p->value) + ", unit: " + quoted(p->unit) + ", source: " +
                source_name(p->source) + ", note: " + quoted(p->note) + "}";
      }
      out << "    - {name: " << quoted(m.name) << ", pivot_radius: " << value << "}\n";
    }
    modules_written = true;
  };
  // arm.modules follows the arm's scalar keys in the schema (one arm: section); the list is written
  // whole, since a list replaces the base's.
  bool in_arm = false;
  for (const std::string& k : keys) {
    const bool arm_key = k.compare(0, 4, "arm.") == 0;
    if (in_arm && !arm_key && !modules_written) write_modules();
    in_arm = arm_key;
    const auto it = by_key.find(k);
    if (it == by_key.end()) continue;
    std::vector<std::string> parts = split(k);
    const std::string leaf = parts.back();
    parts.pop_back();
    enter(parts);
    out << std::string(2 * parts.size(), ' ') << leaf << ": " << param_text(it->second) << "\n";
  }
  if (!modules_written) write_modules();
  return out.str();
}

robot::RobotParams load_robot_text(const std::string& yaml, const std::string& path) {
  const auto read = [&](const std::string& p, const std::string& context) {
    return p == path ? yaml : read_file(p, "file", context);
  };
  const YAML::Node doc = document_with_base(path, "", read, {"base", "robot files", "base files"},
                                            [](YAML::Node& base, const std::string& base_file) {
                                              parse_robot(base, Where{base_file, ""});
                                            });
  return parse_robot(doc, Where{path, ""});
}

}  // namespace inpipe::config
