// Strict loading of Monte Carlo studies (config/mc_study.hpp), the draws of each trial and the
// scenario they make. A trial's scenario is checked by the scenario loader itself: written resolved
// and loaded back, so that every rule of a scenario (an obstacle taller than the drawn bore, a
// placement outside the pipe, ...) holds for the file `inpipe run` replays.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "inpipe/config/load.hpp"
#include "load_detail.hpp"
#include "scenario_schema.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/core/rng.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

// First stream id of the parameter draws under a trial's seed. Assumed: far above the sim's own
// streams (RngStream 1..3), so that a parameter never shares a stream with the sensor noise.
constexpr std::uint64_t kParameterStreamBase = 1000;
// Smallest probability a truncated normal may keep inside its range. Assumed: at 1 % the rejection
// sampler's expected tries stay <= 100, and the cap below is never reached in practice.
constexpr double kMinNormalMass = 0.01;
constexpr int kMaxRejections = 1000000;

std::string read_disk(const std::string& path) { return read_file(path, "study file"); }

bool is_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

bool is_obstacle_field(McField f) {
  return f == McField::obstacle_height || f == McField::obstacle_at_s || f == McField::obstacle_angle;
}

// A study value in `unit` to SI. These are the study's own conversions, older than the schema:
// they differ from the scenario loader's decimal-exact factors (units.hpp) in the last bit for
// some values (14 in gives 0.35559999999999997 m here, 0.3556 m there); kept as they are so that
// a study's trials do not change.
double study_value_to_si(const std::string& unit, double v) {
  const double deg = M_PI / 180.0;
  if (unit == "in") return v * 0.0254;
  if (unit == "mm") return v / 1000.0;
  if (unit == "deg" || unit == "deg/s") return v * deg;
  return v;
}

// One perturbable field: its name in study files, its unit, its support, and where a drawn value
// goes (`apply`: into the trial's scenario; the obstacle fields into obstacle p.obstacle).
struct McSpec {
  McField field;
  std::string name;
  std::string unit;
  double lo, hi;
  bool lo_open;
  std::function<void(Scenario&, const McParameter&, double)> apply;
};

// The spelling of `f` whose unit is `unit` (a study names a field in one of the scenario's units).
const UnitKey& spelling(const std::vector<UnitKey>& units, const std::string& unit) {
  const auto it = std::find_if(units.begin(), units.end(), [&](const UnitKey& u) {
    return (u.unit.name.empty() ? "1" : u.unit.name) == unit;
  });
  check(it != units.end(), "a Monte Carlo field's unit is one of its scenario key's");
  return *it;
}

// A scenario quantity (the row that stores `at`), named section.key_unit as a scenario spells it.
template <typename F>
McSpec scenario_quantity(McField id, F at, const std::string& unit, double lo, double hi, bool lo_open) {
  const ScenarioField f = scenario_field(at);
  const Field<Scenario>* row = f.field;
  return {id, f.section->key + "." + row->key + spelling(*row->units, unit).suffix, unit, lo, hi, lo_open,
          [row, unit](Scenario& s, const McParameter&, double v) { row->number.ref(s) = study_value_to_si(unit, v); }};
}

// A quantity of one of the base scenario's discrete obstacles (or of its placement), named
// obstacle.key_unit.
template <typename T, typename F>
McSpec obstacle_quantity(McField id, const std::vector<Field<T>>& fields, F at, const std::string& unit, double lo,
                         double hi, bool lo_open, T& (*of)(ObstaclePlacement&)) {
  const Field<T>* row = &field_of(fields, at);
  return {id, "obstacle." + row->key + spelling(*row->units, unit).suffix, unit, lo, hi, lo_open,
          [row, unit, of](Scenario& s, const McParameter& p, double v) {
            row->number.ref(of(s.obstacles.at(p.obstacle))) = study_value_to_si(unit, v);
          }};
}

// Supports: the scenario loader's and robot schema's ranges where they have one (friction (0, 2],
// flow [0, 3] m/s, diameter [9, 22] in); elsewhere wide bounds (assumed) that only catch
// mistakes: each trial's scenario is checked by the scenario loader anyway.
const std::vector<McSpec>& mc_specs() {
  using M = McField;
  const auto spec = [](ObstaclePlacement& p) -> obstacles::ObstacleSpec& { return p.spec; };
  const auto placement = [](ObstaclePlacement& p) -> ObstaclePlacement& { return p; };
  const auto none = [](Scenario&, const McParameter&, double) {};  // applied after the others
  static const std::vector<McSpec> specs{
      {M::wheel_friction, "robot.wheel_friction", "1", 0.0, 2.0, true,
       [](Scenario& s, const McParameter&, double v) { s.robot.wheel_friction = v; }},
      {M::body_mass, "robot.body_mass_kg", "kg", 0.0, 100.0, true,
       [](Scenario& s, const McParameter&, double v) { s.robot.body_mass_kg = v; }},
      {M::spring_stiffness_factor, "robot.spring_stiffness_factor", "1", 0.0, 10.0, true,
       [](Scenario& s, const McParameter&, double v) { s.robot.spring_stiffness_N_per_m *= v; }},
      {M::flow_speed, scenario_field(INPIPE_MEMBER(flow.speed_mps)).si_path(), "m/s", 0.0, 3.0, false,
       [](Scenario& s, const McParameter&, double v) {
         s.flow.speed_fitted = false;
         s.flow.speed_mps = v;
       }},
      scenario_quantity(M::pipe_diameter, INPIPE_MEMBER(pipe.inner_diameter_m), "in", 9.0, 22.0, false),
      obstacle_quantity<obstacles::ObstacleSpec>(M::obstacle_height, obstacle_fields(), INPIPE_MEMBER(height_m), "mm",
                                                 0.0, 1000.0, true, spec),
      obstacle_quantity<ObstaclePlacement>(M::obstacle_at_s, obstacle_placement_fields(), INPIPE_MEMBER(at_s_m), "m",
                                           0.0, 10000.0, true, placement),
      obstacle_quantity<obstacles::ObstacleSpec>(M::obstacle_angle, obstacle_fields(), INPIPE_MEMBER(angle_rad), "deg",
                                                 -360.0, 360.0, false, spec),
      scenario_quantity(M::start_roll, INPIPE_MEMBER(start.roll_rad), "deg", -180.0, 180.0, false),
      {M::sensor_noise_factor, "sensors.noise_factor", "1", 0.0, 100.0, false, none},
      scenario_quantity(M::imu_angle_noise, INPIPE_MEMBER(sensors.imu_angle_noise_rad), "deg", 0.0, 90.0, false),
      scenario_quantity(M::imu_rate_noise, INPIPE_MEMBER(sensors.imu_rate_noise_rad_s), "deg/s", 0.0, 1000.0, false),
      scenario_quantity(M::speed_noise, INPIPE_MEMBER(sensors.speed_noise_mps), "m/s", 0.0, 10.0, false),
      scenario_quantity(M::encoder_noise, INPIPE_MEMBER(sensors.encoder_noise_rad), "deg", 0.0, 360.0, false),
  };
  return specs;
}

const McSpec& mc_spec(McField f) {
  for (const McSpec& s : mc_specs())
    if (s.field == f) return s;
  check(false, "every McField has a spec");
  return mc_specs().front();
}

std::string support_text(const McFieldInfo& f) {
  return std::string(f.lo_open ? "(" : "[") + exact_number(f.lo) + ", " + exact_number(f.hi) + "] " + f.unit;
}

void check_in_support(const McFieldInfo& f, double v, const Where& w) {
  if (!std::isfinite(v) || v > f.hi || (f.lo_open ? !(v > f.lo) : !(v >= f.lo)))
    w.fail(std::string(f.name) + " must lie in " + support_text(f) + ", got " + exact_number(v));
}

double read_number(const Map& m, const std::string& key, const std::string& what) {
  return to_double(m.need(key, what), m.at(key));
}

McParameter read_parameter(const YAML::Node& node, const Where& where, const Scenario& base) {
  const Map m(node, where, {"field", "distribution", "low", "high", "mean", "stddev", "values", "obstacle", "source", "note"});
  McParameter p;
  const std::string field = to_text(m.need("field", "required: one of " + mc_field_names()), m.at("field"));
  const McFieldInfo* info = nullptr;
  for (const McFieldInfo& f : mc_fields())
    if (field == f.name) info = &f;
  if (!info) m.at("field").fail("\"" + field + "\" is not a supported field; allowed: " + mc_field_names());
  p.field = info->field;
  p.name = info->name;
  p.unit = info->unit;
  if (const YAML::Node* n = m.find("obstacle")) {
    if (!is_obstacle_field(p.field)) m.at("obstacle").fail("only obstacle.* fields take an obstacle index");
    p.obstacle = static_cast<std::size_t>(to_integer(*n, m.at("obstacle"), 0, 1000));
  }
  if (is_obstacle_field(p.field)) {
    if (p.obstacle >= base.obstacles.size())
      m.at("field").fail("perturbs obstacle " + std::to_string(p.obstacle) + " of the base scenario, which has " +
                         std::to_string(base.obstacles.size()) + " obstacle(s)");
    if (p.obstacle > 0) p.name = "obstacles[" + std::to_string(p.obstacle) + "]." + std::string(info->name).substr(9);
  }
  if (p.field == McField::pipe_diameter && base.network)
    m.at("field").fail(p.name + " perturbs the straight pipe; the base scenario has a network");

  const std::string dist = choice(m, "distribution", {"uniform", "normal", "choice"});
  const std::vector<std::string> range_keys{"low", "high"}, normal_keys{"mean", "stddev"};
  const auto refuse = [&](const std::vector<std::string>& keys) {
    for (const std::string& k : keys)
      if (m.find(k)) m.at(k).fail("is not a key of a " + dist + " distribution");
  };
  if (dist == "uniform" || dist == "normal") {
    refuse({"values"});
    p.low = read_number(m, "low", "required: the lower end of the range, in " + p.unit);
    p.high = read_number(m, "high", "required: the upper end of the range, in " + p.unit);
    check_in_support(*info, p.low, m.at("low"));
    check_in_support(*info, p.high, m.at("high"));
    if (!(p.high > p.low)) m.at("high").fail("must be > low (" + exact_number(p.low) + ")");
  }
  if (dist == "uniform") {
    p.distribution = McDistribution::uniform;
    refuse(normal_keys);
  } else if (dist == "normal") {
    p.distribution = McDistribution::normal;
    p.mean = read_number(m, "mean", "required: the mean, in " + p.unit);
    p.stddev = read_number(m, "stddev", "required: the standard deviation, in " + p.unit);
    if (!std::isfinite(p.mean)) m.at("mean").fail("must be a finite number");
    if (!(p.stddev > 0.0) || !std::isfinite(p.stddev)) m.at("stddev").fail("must be > 0");
    const double mass = normal_cdf((p.high - p.mean) / p.stddev) - normal_cdf((p.low - p.mean) / p.stddev);
    if (!(mass >= kMinNormalMass))
      m.at("mean").fail("the normal keeps only " + exact_number(mass) + " of its probability in [low, high]; at least " +
                        exact_number(kMinNormalMass) + " is required (move the mean into the range)");
  } else {
    p.distribution = McDistribution::choice;
    refuse(range_keys);
    refuse(normal_keys);
    const YAML::Node& list = m.need("values", "required: a non-empty list of values in " + p.unit);
    if (!list.IsSequence() || list.size() == 0) m.at("values").fail("expected a non-empty list of values in " + p.unit);
    for (std::size_t j = 0; j < list.size(); ++j) {
      const double v = to_double(list[j], m.at("values").index(j));
      check_in_support(*info, v, m.at("values").index(j));
      p.values.push_back(v);
    }
  }
  p.source = choice(m, "source", {"paper", "inferred", "assumed"});
  p.note = to_text(m.need("note", "required: where this distribution comes from"), m.at("note"));
  if (p.note.empty()) m.at("note").fail("must say where this distribution comes from");
  return p;
}

Scenario read_base(const Map& root, const std::string& file, const std::string& base_dir, McStudy& st) {
  const YAML::Node& n = root.need("base_scenario", "required: \"default\" (the embedded default scenario), a scenario "
                                                   "file relative to this file, or {inline: <scenario document>}");
  const Where w = root.at("base_scenario");
  if (n.IsMap()) {
    const Map m(n, w, {"inline"});
    const YAML::Node& doc = m.need("inline", "required: a scenario document");
    if (!doc.IsMap()) m.at("inline").fail("expected a scenario map");
    YAML::Node copy = YAML::Clone(doc);
    const std::string& robot = scenario_section(SectionKind::robot).key;
    if (!copy[robot]) {
      // The embedded robot, as its resolved (inline) robot section.
      const YAML::Node def = YAML::Load(write_resolved_yaml(default_scenario()));
      copy[robot] = def[robot];
    }
    YAML::Emitter e;
    e << copy;
    st.base_description = "inline";
    return load_scenario_text(e.c_str(), file + " (base_scenario.inline)", base_dir);
  }
  const std::string b = to_text(n, w);
  if (b.empty()) w.fail("give \"default\", a scenario file or {inline: ...}");
  if (b == "default") {
    st.base_description = "default";
    return default_scenario();
  }
  st.base_scenario_file = resolve(base_dir, b);
  st.base_description = st.base_scenario_file;
  return load_scenario_file(st.base_scenario_file);
}

std::string margin_names() {
  std::string s;
  for (const McMargin& m : mc_margins()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

// The `design` key, or (`key` "sensitivity", methods sobol and morris only) the `sensitivity` key
// (mc_study.hpp, McDesign); the study's parameters are read already.
McDesign read_design(const YAML::Node& node, const Where& where, const McStudy& st, const std::string& key,
                     const std::vector<std::string>& methods) {
  const Map m(node, where, {"method", "parameters", "base_samples", "replicates", "sampling", "trajectories", "levels",
                            "margin", "threshold", "samples_per_level", "p0", "max_levels"});
  McDesign d;
  const std::string method = choice(m, "method", methods);
  d.method = method == "sobol" ? McMethod::sobol : method == "morris" ? McMethod::morris
             : method == "subset" ? McMethod::subset : McMethod::monte_carlo;
  std::string with;
  for (const McParameter& p : st.parameters) with += (with.empty() ? "" : ", ") + p.name;
  if (const YAML::Node* list = m.find("parameters")) {
    if (!list->IsSequence() || list->size() == 0) m.at("parameters").fail("expected a non-empty list of parameter names");
    for (std::size_t j = 0; j < list->size(); ++j) {
      const std::string name = to_text((*list)[j], m.at("parameters").index(j));
      std::size_t k = 0;
      while (k < st.parameters.size() && st.parameters[k].name != name) ++k;
      if (k == st.parameters.size())
        m.at("parameters").index(j).fail("\"" + name + "\" has no distribution in this study's parameters; a " + method +
                                         " design varies only those with one: " + with);
      if (std::find(d.parameters.begin(), d.parameters.end(), k) != d.parameters.end())
        m.at("parameters").index(j).fail("\"" + name + "\" is listed twice");
      d.parameters.push_back(k);
    }
  } else {
    for (std::size_t k = 0; k < st.parameters.size(); ++k) d.parameters.push_back(k);
  }
  // Keys of one method only.
  const auto only = [&](const std::vector<std::string>& keys, McMethod of) {
    for (const std::string& k : keys)
      if (m.find(k) && d.method != of) m.at(k).fail("is a key of " + key + ".method " + to_string(of) + ", not " + method);
  };
  only({"base_samples", "replicates", "sampling"}, McMethod::sobol);
  only({"trajectories", "levels"}, McMethod::morris);
  only({"margin", "threshold", "samples_per_level", "p0", "max_levels"}, McMethod::subset);
  if (m.find("parameters") && d.method == McMethod::monte_carlo)
    m.at("parameters").fail("design.method monte_carlo draws every parameter; parameters is a key of sobol, morris and subset");
  integer(m, "base_samples", 2, 100000, d.base_samples);
  integer(m, "replicates", 1, 1000, d.replicates);
  if (m.find("sampling")) d.sobol_sequence = choice(m, "sampling", {"sobol_sequence", "pseudo_random"}) == "sobol_sequence";
  if (d.method == McMethod::sobol && d.sobol_sequence && 2 * d.parameters.size() > 25)
    m.at("parameters").fail("the Sobol' sequence has 25 dimensions: at most 12 parameters (or sampling: pseudo_random)");
  integer(m, "trajectories", 2, 100000, d.trajectories);
  integer(m, "levels", 2, 100, d.levels);
  if (d.levels % 2 != 0) m.at("levels").fail("must be even (the Morris step is levels / (2 (levels - 1)))");
  if (d.method == McMethod::subset) {
    d.margin = to_text(m.need("margin", "required: the margin whose crossing is the rare failure, one of " + margin_names()),
                       m.at("margin"));
    bool known = false;
    for (const McMargin& g : mc_margins()) known = known || d.margin == g.name;
    if (!known) m.at("margin").fail("\"" + d.margin + "\" is not a margin; allowed: " + margin_names());
    d.threshold = to_double(m.need("threshold", "required: the margin's value at which the trial fails"), m.at("threshold"));
    if (!std::isfinite(d.threshold)) m.at("threshold").fail("must be a finite number");
    integer(m, "samples_per_level", 2, 100000, d.samples_per_level);
    if (const YAML::Node* n = m.find("p0")) d.p0 = to_double(*n, m.at("p0"));
    integer(m, "max_levels", 1, 20, d.max_levels);
    const double seeds = d.p0 * d.samples_per_level, chain = 1.0 / d.p0;
    if (!(d.p0 > 0.0 && d.p0 < 1.0) || std::fabs(seeds - std::round(seeds)) > 1e-9 || std::round(seeds) < 1 ||
        std::fabs(chain - std::round(chain)) > 1e-9)
      m.at("p0").fail("must lie in (0, 1) with p0 * samples_per_level and 1 / p0 whole numbers");
  }
  return d;
}

McStudy parse(const std::string& text, const std::string& file, const std::string& base_dir) {
  const Map root(parse_document(text, file), Where{file, ""},
                 {"name", "base_scenario", "seed", "trials", "parameters", "design", "sensitivity", "artefact_check"});
  McStudy st;
  st.source_file = file;
  if (const YAML::Node* n = root.find("name")) {
    st.name = to_text(*n, root.at("name"));
    if (!is_name(st.name)) root.at("name").fail("\"" + st.name + "\": use lower-case letters, digits and _ only");
  }
  st.base = read_base(root, file, base_dir, st);
  if (const YAML::Node* n = root.find("seed")) st.seed = to_uint64(*n, root.at("seed"));
  integer(root, "trials", 1, 1000000, st.trials);
  const YAML::Node& list = root.need("parameters", "required: a list of {field, distribution, ...}; fields: " + mc_field_names());
  if (!list.IsSequence() || list.size() == 0) root.at("parameters").fail("expected a non-empty list of parameters");
  for (std::size_t i = 0; i < list.size(); ++i) {
    McParameter p = read_parameter(list[i], root.at("parameters").index(i), st.base);
    for (const McParameter& q : st.parameters)
      if (q.name == p.name) root.at("parameters").index(i).key("field").fail("\"" + p.name + "\" is perturbed twice");
    st.parameters.push_back(std::move(p));
  }
  if (const YAML::Node* n = root.find("design")) {
    if (!n->IsMap()) root.at("design").fail("expected a map {method: monte_carlo | sobol | morris | subset, ...}");
    st.design = read_design(*n, root.at("design"), st, "design", {"monte_carlo", "sobol", "morris", "subset"});
  }
  if (const YAML::Node* n = root.find("sensitivity")) {
    if (!n->IsMap()) root.at("sensitivity").fail("expected a map {method: sobol | morris, its size, parameters: [...]}");
    if (st.design.method != McMethod::monte_carlo)
      root.at("sensitivity").fail("is a key of a plain Monte Carlo study (design.method monte_carlo, or no design); this "
                                  "study's design.method " + to_string(st.design.method) +
                                  " is a design itself (its report has its own indices where it is sobol or morris)");
    st.sensitivity = read_design(*n, root.at("sensitivity"), st, "sensitivity", {"sobol", "morris"});
    // Trial files are trials/NNNNNN.yaml: the plain trials and the design's points together at most a million.
    const McDesign& d = *st.sensitivity;
    const double k = static_cast<double>(d.parameters.size());
    const double points = d.method == McMethod::sobol ? double(d.base_samples) * d.replicates * (k + 2)
                                                      : double(d.trajectories) * (k + 1);
    if (points + st.trials > 1e6)
      root.at("sensitivity").fail(format("has %.0f points, with the %d plain trials more than 1000000 (the trial files' "
                                         "six digits); allowed: a design of at most %.0f points",
                                         points, st.trials, 1e6 - st.trials));
  }
  if (root.find("artefact_check")) st.artefact_check = choice(root, "artefact_check", {"true", "false"}) == "true";
  st.hash = fnv1a64_hex("inpipe-monte-carlo-study-v1\n" + text + "\n--- base ---\n" + write_resolved_yaml(st.base));
  return st;
}

}  // namespace

const std::vector<McFieldInfo>& mc_fields() {
  static const std::vector<McFieldInfo> fields = [] {
    std::vector<McFieldInfo> out;
    for (const McSpec& s : mc_specs()) out.push_back({s.field, s.name.c_str(), s.unit.c_str(), s.lo, s.hi, s.lo_open});
    return out;
  }();
  return fields;
}

std::string mc_field_names() {
  std::string s;
  for (const McFieldInfo& f : mc_fields()) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

std::string to_string(McDistribution d) {
  switch (d) {
    case McDistribution::uniform: return "uniform";
    case McDistribution::normal: return "normal";
    case McDistribution::choice: return "choice";
  }
  return "?";
}

std::string to_string(McMethod m) {
  switch (m) {
    case McMethod::monte_carlo: return "monte_carlo";
    case McMethod::sobol: return "sobol";
    case McMethod::morris: return "morris";
    case McMethod::subset: return "subset";
  }
  return "?";
}

const std::vector<McMargin>& mc_margins() {
  static const std::vector<McMargin> m{{"min_wheel_normal_N", false},
                                       {"max_tilt_deg", true},
                                       {"max_friction_use", true},
                                       {"max_traction_use", true},
                                       {"short_of_goal_m", true}};
  return m;
}

McStudy load_mc_study_file(const std::string& path) {
  return parse(read_disk(path), path, std::filesystem::path(path).parent_path().string());
}

McStudy load_mc_study_text(const std::string& yaml, const std::string& display_name, const std::string& base_dir) {
  return parse(yaml, display_name, base_dir);
}

std::uint64_t mc_trial_seed(const McStudy& study, std::size_t index) { return derive_seed(study.seed, index); }

std::vector<double> mc_draw(const McStudy& study, std::size_t index) {
  const std::uint64_t seed = mc_trial_seed(study, index);
  std::vector<double> v;
  for (std::size_t k = 0; k < study.parameters.size(); ++k) {
    const McParameter& p = study.parameters[k];
    Rng rng(derive_seed(seed, kParameterStreamBase + k));
    double x = 0.0;
    switch (p.distribution) {
      case McDistribution::uniform: x = p.low + (p.high - p.low) * rng.uniform01(); break;
      case McDistribution::normal: {
        int tries = 0;
        do {
          x = rng.normal(p.mean, p.stddev);
          check(++tries < kMaxRejections, "mc_draw: truncated normal rejection cap");
        } while (!(x >= p.low && x <= p.high));
        break;
      }
      case McDistribution::choice: {
        const std::size_t j = std::min(p.values.size() - 1, static_cast<std::size_t>(rng.uniform01() * p.values.size()));
        x = p.values[j];
        break;
      }
    }
    v.push_back(x);
  }
  return v;
}

Scenario mc_trial_scenario(const McStudy& study, std::size_t index, const std::vector<double>& values) {
  check(values.size() == study.parameters.size(), "mc_trial_scenario: one value per parameter");
  Scenario s = study.base;
  s.name = study.name + "_" + std::to_string(index);
  s.sim.seed = mc_trial_seed(study, index);
  double noise_factor = 1.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const McParameter& p = study.parameters[k];
    mc_spec(p.field).apply(s, p, values[k]);
    if (p.field == McField::sensor_noise_factor) noise_factor = values[k];
  }
  s.sensors.imu_angle_noise_rad *= noise_factor;
  s.sensors.imu_rate_noise_rad_s *= noise_factor;
  s.sensors.speed_noise_mps *= noise_factor;
  s.sensors.encoder_noise_rad *= noise_factor;
  // The scenario loader's own checks, on exactly the file a replay loads. The robot and any network
  // are inline in the resolved text, so the base directory only matters for file-based sediment.
  const std::string dir = std::filesystem::path(study.source_file).parent_path().string();
  Scenario checked = load_scenario_text(write_resolved_yaml(s), "trial " + std::to_string(index) + " of " + study.source_file, dir);
  checked.source_file = study.source_file;
  return checked;
}

}  // namespace inpipe::config
