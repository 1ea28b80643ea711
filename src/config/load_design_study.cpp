// Design studies (config/design_study.hpp): strict loading; every check names the file and key.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "inpipe/config/design_study.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/config/robot_design.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "load_detail.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

const char* const kKind = "design_study";

bool is_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

int read_int(const Map& m, const std::string& key, long long lo, long long hi, int fallback) {
  const YAML::Node* n = m.find(key);
  return n ? static_cast<int>(to_integer(*n, m.at(key), lo, hi)) : fallback;
}

double read_number(const Map& m, const std::string& key, const std::string& what) {
  const double v = to_double(m.need(key, what), m.at(key));
  if (!std::isfinite(v)) m.at(key).fail("must be a finite number");
  return v;
}

void check_topology(const Map& root) {
  const YAML::Node* n = root.find("topology");
  if (!n) return;
  const Map m(*n, root.at("topology"), {"arms_per_ring", "rings"});
  const std::string why =
      ": a study runs the controller stack, whose stabilizer (eq. 6-23), V stance and rescue machine are "
      "derived for the paper's topology alone (one ring of three arms at 120 deg); other topologies run "
      "without them in build/benches/topology_drive (docs/design-study.md, \"Topologies\")";
  if (m.find("arms_per_ring") && to_integer(*m.find("arms_per_ring"), m.at("arms_per_ring"), 0, 1000) != 3)
    m.at("arms_per_ring").fail("must be 3" + why);
  if (m.find("rings") && to_integer(*m.find("rings"), m.at("rings"), 0, 1000) != 1) m.at("rings").fail("must be 1" + why);
}

DesignParameter read_parameter(const YAML::Node& node, const Where& w, const robot::RobotParams& base,
                               const std::vector<DesignParameter>& before) {
  const Map m(node, w, {"key", "unit", "lower", "upper", "resolution"});
  DesignParameter p;
  p.key = to_text(m.need("key", "a robot key, e.g. spring.stiffness"), m.at("key"));
  if (robot_key_units(p.key).empty())
    m.at("key").fail("\"" + p.key + "\" is not a robot key; allowed: " + robot_override_keys());
  const bool ob = p.key == "arm.length" || p.key == "spring.a";
  for (const DesignParameter& q : before)
    if (q.key == p.key || (ob && (q.key == "arm.length" || q.key == "spring.a")))
      m.at("key").fail("\"" + p.key + "\" is varied already (arm.length and spring.a are one length, OB)");
  p.unit = to_text(m.need("unit", "the unit of lower, upper and resolution"), m.at("unit"));
  p.lower = read_number(m, "lower", "the lower bound, in unit");
  p.upper = read_number(m, "upper", "the upper bound, in unit");
  if (!(p.lower < p.upper)) m.at("upper").fail("must be greater than lower (" + exact_number(p.lower) + ")");
  p.lower_si = robot_key_to_si(p.key, p.lower, p.unit, w.file, m.at("unit").path);
  p.upper_si = robot_key_to_si(p.key, p.upper, p.unit, w.file, m.at("unit").path);
  const double base_si = robot_key_si(base, p.key, w.file, m.at("key").path);
  p.base = base_si / robot_key_to_si(p.key, 1.0, p.unit, w.file, m.at("unit").path);
  p.resolution = m.find("resolution") ? read_number(m, "resolution", "") : 0.0;
  if (m.find("resolution") && !(p.resolution > 0)) m.at("resolution").fail("must be > 0");
  if (!m.find("resolution")) p.resolution = (p.upper - p.lower) / 1000.0;
  return p;
}

std::vector<double> read_diameters(const Map& m, const std::string& key, bool one) {
  const YAML::Node& n = m.need(key, "bore diameters in inches");
  std::vector<double> out;
  const auto add = [&](const YAML::Node& x, const Where& w) {
    const double d = to_double(x, w);
    if (!(d > 0 && d < 100)) w.fail("a bore diameter in inches in (0, 100)");
    out.push_back(d * 0.0254);
  };
  if (one) add(n, m.at(key));
  else {
    if (!n.IsSequence() || n.size() == 0) m.at(key).fail("expected a non-empty list of bore diameters in inches");
    for (std::size_t i = 0; i < n.size(); ++i) add(n[i], m.at(key).index(i));
  }
  return out;
}

void check_module(const Map& m, const robot::RobotParams& base, DesignConstraint& c) {
  const std::string key = m.find("press_module") ? "press_module" : "module";
  c.module = to_text(m.need(key, "an arm module of the base robot"), m.at(key));
  std::string names;
  for (const robot::ArmModule& a : base.arm_modules) {
    if (a.name == c.module) return;
    names += (names.empty() ? "" : ", ") + a.name;
  }
  m.at(key).fail("\"" + c.module + "\" is not an arm module of the base robot; allowed: " + names);
}

DesignConstraint read_constraint(const YAML::Node& node, const Where& w, const DesignStudy& st) {
  if (!node.IsMap() || !node["kind"]) w.fail("expected {name, kind, ...}");
  const std::string kind = to_text(node["kind"], w.key("kind"));
  std::vector<std::string> keys{"name", "kind"};
  DesignConstraint c;
  if (kind == "bore_span") { c.kind = ConstraintKind::bore_span; keys.insert(keys.end(), {"module", "diameters_in"}); }
  else if (kind == "enters_bore") { c.kind = ConstraintKind::enters_bore; keys.insert(keys.end(), {"module", "diameter_in"}); }
  else if (kind == "wheel_torque") { c.kind = ConstraintKind::wheel_torque; keys.push_back("speed_mps"); }
  else if (kind == "rescue_capacity") c.kind = ConstraintKind::rescue_capacity;
  else if (kind == "mass_budget") { c.kind = ConstraintKind::mass_budget; keys.push_back("max_kg"); }
  else if (kind == "length_budget") { c.kind = ConstraintKind::length_budget; keys.push_back("max_mm"); }
  else if (kind == "parameter_max") { c.kind = ConstraintKind::parameter_max; keys.insert(keys.end(), {"parameter", "max"}); }
  else
    w.key("kind").fail("\"" + kind + "\" is not allowed; allowed: bore_span, enters_bore, wheel_torque, "
                       "rescue_capacity, mass_budget, length_budget, parameter_max");
  const Map m(node, w, keys);
  c.name = to_text(m.need("name", "the designs.csv column: lower-case letters, digits and _"), m.at("name"));
  if (!is_name(c.name)) m.at("name").fail("\"" + c.name + "\": use lower-case letters, digits and _ only");
  for (const DesignConstraint& o : st.constraints)
    if (o.name == c.name) m.at("name").fail("\"" + c.name + "\" given twice");
  if (c.kind == ConstraintKind::bore_span || c.kind == ConstraintKind::enters_bore) {
    check_module(m, st.base_robot, c);
    c.diameters_m = read_diameters(m, c.kind == ConstraintKind::bore_span ? "diameters_in" : "diameter_in",
                                   c.kind == ConstraintKind::enters_bore);
  }
  if (c.kind == ConstraintKind::wheel_torque && m.find("speed_mps")) {
    c.speed_mps = read_number(m, "speed_mps", "");
    if (!(c.speed_mps >= 0 && c.speed_mps <= 2)) m.at("speed_mps").fail("a ground speed in [0, 2] m/s");
  }
  if (c.kind == ConstraintKind::mass_budget) c.limit = read_number(m, "max_kg", "the budget in kg");
  if (c.kind == ConstraintKind::length_budget) c.limit = read_number(m, "max_mm", "the budget in mm") / 1000.0;
  if (c.kind == ConstraintKind::parameter_max) {
    c.parameter = to_text(m.need("parameter", "a key among this study's parameters"), m.at("parameter"));
    std::string keys_given;
    bool found = false;
    for (const DesignParameter& p : st.parameters) {
      found = found || p.key == c.parameter;
      keys_given += (keys_given.empty() ? "" : ", ") + p.key;
    }
    if (!found)
      m.at("parameter").fail("\"" + c.parameter + "\" is not a parameter of this study; its parameters: " + keys_given);
    c.limit = read_number(m, "max", "the largest value, in the parameter's unit");
  }
  return c;
}

void read_objective(const Map& root, const std::string& file, const std::string& dir, DesignStudy& st, std::string& hashed) {
  const Map m(root.need("objective", "required: {sweep, obstacle, seeds, ... | scenarios, scenario_seeds}"),
              root.at("objective"),
              {"sweep", "obstacle", "seeds", "quick_seeds", "wilson_level", "scenarios", "scenario_seeds",
               "quick_scenario_seeds", "press_module", "press_diameter_in"});
  DesignObjective& o = st.objective;
  if (m.find("sweep")) {
    o.sweep_file = resolve(dir, to_text(*m.find("sweep"), m.at("sweep")));
    o.sweep = load_study_file(o.sweep_file);
    hashed += "\n" + read_file(o.sweep_file, "file");
    o.obstacle = to_text(m.need("obstacle", "the name of one of the sweep's obstacles"), m.at("obstacle"));
    std::string names;
    std::vector<StudyObstacle> keep;
    for (const StudyObstacle& x : o.sweep.obstacles) {
      names += (names.empty() ? "" : ", ") + x.name;
      if (x.name == o.obstacle) keep.push_back(x);
    }
    if (keep.empty()) m.at("obstacle").fail("\"" + o.obstacle + "\" is not an obstacle of the sweep; allowed: " + names);
    o.sweep.obstacles = keep;
    o.seeds = read_int(m, "seeds", 1, 1000, o.sweep.seeds);
    o.quick_seeds = read_int(m, "quick_seeds", 1, 1000, o.sweep.quick_seeds);
    o.sweep.seeds = o.seeds;
    o.sweep.quick_seeds = o.quick_seeds;
    if (m.find("wilson_level")) o.wilson_level = read_number(m, "wilson_level", "");
    if (!(o.wilson_level > 0 && o.wilson_level < 1)) m.at("wilson_level").fail("must be in (0, 1)");
  } else {
    for (const char* k : {"obstacle", "seeds", "quick_seeds", "wilson_level"})
      if (m.find(k)) m.at(k).fail("belongs to a sweep objective: give sweep too");
  }
  if (const YAML::Node* n = m.find("scenarios")) {
    if (!n->IsSequence() || n->size() == 0) m.at("scenarios").fail("expected a non-empty list of scenario files");
    for (std::size_t i = 0; i < n->size(); ++i) {
      const std::string f = resolve(dir, to_text((*n)[i], m.at("scenarios").index(i)));
      o.scenario_files.push_back(f);
      o.scenarios.push_back(load_scenario_file(f));
      hashed += "\n" + read_file(f, "file");
    }
    const auto seeds = [&](const char* key, std::vector<std::uint64_t>& out) {
      const Map s(m.need(key, "{first: N, last: M}: the sim.seed of each replicate"), m.at(key), {"first", "last"});
      const std::uint64_t a = to_uint64(s.need("first"), s.at("first")), b = to_uint64(s.need("last"), s.at("last"));
      if (b < a || b - a >= 1000) m.at(key).fail("needs first <= last and at most 1000 seeds");
      for (std::uint64_t k = a; k <= b; ++k) out.push_back(k);
    };
    seeds("scenario_seeds", o.scenario_seeds);
    seeds("quick_scenario_seeds", o.quick_scenario_seeds);
  }
  if (o.sweep_file.empty() && o.scenario_files.empty())
    m.where().fail("give a sweep (with obstacle) or scenarios (with scenario_seeds), or both");
  // The second objective's pipe: the upper wheel's press in the V stance (eq. 4).
  DesignConstraint press;
  if (!m.find("press_module")) m.where().fail("missing press_module: the arm module of the second objective's wall press");
  check_module(m, st.base_robot, press);
  o.press_module = press.module;
  o.press_diameter_m = read_diameters(m, "press_diameter_in", true).front();
  (void)file;
}

}  // namespace

const std::vector<std::string>& design_local_algorithms() {
  static const std::vector<std::string> a{"LN_SBPLX", "LN_NELDERMEAD", "LN_COBYLA", "LN_BOBYQA", "GN_DIRECT_L"};
  return a;
}

DesignStudy load_design_study_file(const std::string& path) {
  const std::string text = read_file(path, "file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const Map root(parse_document(text, path), Where{path, ""},
                 {"kind", "name", "base_robot", "topology", "parameters", "constraints", "objective", "search", "designs"});
  if (to_text(root.need("kind"), root.at("kind")) != kKind) root.at("kind").fail(std::string("expected ") + kKind);
  DesignStudy st;
  st.source_file = path;
  st.name = to_text(root.need("name"), root.at("name"));
  if (!is_name(st.name)) root.at("name").fail("\"" + st.name + "\": use lower-case letters, digits and _ only");
  check_topology(root);
  std::string hashed = "inpipe-design-study-v1\n" + text;
  st.base_robot_file = resolve(dir, to_text(root.need("base_robot", "a robot file, relative to this file"), root.at("base_robot")));
  st.base_robot = load_robot_file(st.base_robot_file);
  if (!st.base_robot.topology.is_paper())
    root.at("base_robot").fail("has the topology arms_per_ring " + std::to_string(st.base_robot.topology.arms_per_ring) +
                               ", rings " + std::to_string(st.base_robot.topology.rings) +
                               ": a study runs the controller stack, which runs the paper's topology only "
                               "(arms_per_ring 3, rings 1); other topologies run in build/benches/topology_drive "
                               "(docs/design-study.md, \"Topologies\")");
  hashed += "\n" + read_file(st.base_robot_file, "file");

  const YAML::Node& params = root.need("parameters", "a list of {key, unit, lower, upper}");
  if (!params.IsSequence() || params.size() == 0) root.at("parameters").fail("expected a non-empty list of {key, unit, lower, upper}");
  for (std::size_t i = 0; i < params.size(); ++i)
    st.parameters.push_back(read_parameter(params[i], root.at("parameters").index(i), st.base_robot, st.parameters));

  if (const YAML::Node* n = root.find("constraints")) {
    if (!n->IsSequence()) root.at("constraints").fail("expected a list of constraints");
    for (std::size_t i = 0; i < n->size(); ++i)
      st.constraints.push_back(read_constraint((*n)[i], root.at("constraints").index(i), st));
  }
  read_objective(root, path, dir, st, hashed);

  if (const YAML::Node* n = root.find("search")) {
    const Map m(*n, root.at("search"), {"initial_points", "quick_initial_points", "local_algorithm", "local_evaluations",
                                        "quick_local_evaluations", "local_initial_step"});
    DesignSearch& s = st.search;
    s.initial_points = read_int(m, "initial_points", 0, 100000, s.initial_points);
    s.quick_initial_points = read_int(m, "quick_initial_points", 0, 100000, s.quick_initial_points);
    s.local_evaluations = read_int(m, "local_evaluations", 0, 100000, s.local_evaluations);
    s.quick_local_evaluations = read_int(m, "quick_local_evaluations", 0, 100000, s.quick_local_evaluations);
    if (m.find("local_algorithm")) {
      s.local_algorithm = to_text(*m.find("local_algorithm"), m.at("local_algorithm"));
      const auto& a = design_local_algorithms();
      if (std::find(a.begin(), a.end(), s.local_algorithm) == a.end())
        m.at("local_algorithm").fail("\"" + s.local_algorithm + "\" is not allowed; allowed: " + join(a));
    }
    if (m.find("local_initial_step")) s.local_initial_step = read_number(m, "local_initial_step", "");
    if (!(s.local_initial_step > 0 && s.local_initial_step <= 1)) m.at("local_initial_step").fail("must be in (0, 1]");
  }
  if (const YAML::Node* n = root.find("designs")) {
    if (!n->IsSequence()) root.at("designs").fail("expected a list of designs, each a map {parameter key: value in its unit}");
    std::vector<std::string> keys;
    for (const DesignParameter& p : st.parameters) keys.push_back(p.key);
    for (std::size_t i = 0; i < n->size(); ++i) {
      const Where w = root.at("designs").index(i);
      const Map m((*n)[i], w, keys);
      std::vector<double> d;
      for (const DesignParameter& p : st.parameters) {
        const double v = m.find(p.key) ? to_double(*m.find(p.key), m.at(p.key)) : p.base;
        if (!(v >= p.lower && v <= p.upper))
          (m.find(p.key) ? m.at(p.key) : w)
              .fail(p.key + " = " + exact_number(v) + " " + p.unit + (m.find(p.key) ? "" : " (the base robot's)") +
                    " is outside the parameter's bounds [" + exact_number(p.lower) + ", " + exact_number(p.upper) +
                    "] " + p.unit);
        d.push_back(v);
      }
      st.designs.push_back(d);
    }
  }
  st.hash = fnv1a64_hex(hashed);
  return st;
}

}  // namespace inpipe::config
