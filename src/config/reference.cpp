// docs/scenario-reference.md, made from the schema tables (scenario_schema.cpp, robot_schema.cpp)
// and the Monte Carlo field list: the reference says what the loader accepts because it is
// generated from what the loader reads with.
#include "inpipe/config/reference.hpp"

#include <cstdio>
#include <sstream>

#include "inpipe/config/mc_study.hpp"
#include "robot_schema.hpp"
#include "scenario_schema.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

std::string g6(double v) {  // 6 significant digits, as the loader's messages state numbers
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Table cells: no line breaks, and '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string code_list(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "`" : ", `") + x + "`";
  return s;
}

std::string unit_name(const Unit& u) { return u.name.empty() ? "1" : u.name; }

// The unit a field's range and default are shown in besides SI: its first non-SI spelling.
template <typename T>
const Unit* other_unit(const Field<T>& f) {
  for (const UnitKey& u : *f.units)
    if (!u.unit.is_si()) return &u.unit;
  return nullptr;
}
template <typename T>
const Unit& si_of(const Field<T>& f) {
  for (const UnitKey& u : *f.units)
    if (u.unit.is_si()) return u.unit;
  return f.units->front().unit;
}

template <typename T>
std::string units_text(const Field<T>& f) {
  if (f.kind != FieldKind::number) return "-";
  std::vector<std::string> names;
  for (const UnitKey& u : *f.units) names.push_back(unit_name(u.unit));
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string range_text(const Range& r, const Unit& shown) {
  std::string s = r.describe(shown);
  return s.compare(0, 3, "in ") == 0 ? s.substr(3) : s;
}

template <typename T>
std::string range_text(const Field<T>& f) {
  switch (f.kind) {
    case FieldKind::number: {
      std::string s = range_text(f.range, f.range.stated);
      if (!f.word.empty()) s += ", or `" + f.word + "`";
      return s;
    }
    case FieldKind::integer: return "integer in [" + std::to_string(f.lo) + ", " + std::to_string(f.hi) + "]";
    case FieldKind::seed: return "integer in [0, 2^64 - 1]";
    case FieldKind::choice: return code_list(f.names);
  }
  return "";
}

template <typename T>
std::string default_text(const Field<T>& f) {
  if (!f.default_doc.empty()) return f.default_doc;
  if (f.required && !f.required_in_section) return "required";
  const std::string note = f.required ? "; required when the section is given" : "";
  if (f.kind == FieldKind::number && !f.number.get) return "none";  // a row with no member of its own
  const T t{};
  if (f.kind != FieldKind::number || (!f.word.empty() && f.is_word(t))) return "`" + f.text(t) + "`" + note;
  const double si = f.number.get(t);
  const Unit& unit = si_of(f);
  std::string s = exact_number(si) + (unit_name(unit) == "1" ? "" : " " + unit.name);
  if (const Unit* other = other_unit(f)) s += " (= " + g6(other->from_si(si)) + " " + other->name + ")";
  return s + note;
}

// One table of fields; a "where" column when some field applies only in some cases. `before` and
// `after` are rows of keys read by hand, shown with their meaning only.
template <typename T>
void field_table(std::ostream& o, const std::vector<Field<T>>& fields, const std::string& where_heading,
                 const std::vector<KeyDoc>& after = {}) {
  bool conditional = false;
  for (const Field<T>& f : fields) conditional = conditional || !f.applies_doc.empty();
  o << "| key | unit | range | default |" << (conditional ? " " + where_heading + " |" : "") << " meaning |\n"
    << "|---|---|---|---|" << (conditional ? "---|" : "") << "---|\n";
  for (const Field<T>& f : fields) {
    o << "| " << code_list(f.keys()) << " | " << cell(units_text(f)) << " | " << cell(range_text(f)) << " | "
      << cell(default_text(f)) << " |";
    if (conditional) o << " " << cell(f.applies_doc.empty() ? "always" : f.applies_doc) << " |";
    o << " " << cell(f.meaning) << " |\n";
  }
  for (const KeyDoc& k : after)
    o << "| `" << k.key << "` | - | - | - |" << (conditional ? " - |" : "") << " " << cell(k.meaning) << " |\n";
  o << "\n";
}

// A network map's entries: quantity rows in full, the keys read by hand with their meaning; for
// segments, the kinds each is allowed in.
template <typename T>
void network_table(std::ostream& o, const std::vector<NetworkEntry<T>>& entries, bool with_kinds) {
  o << "| key | unit | range | default |" << (with_kinds ? " kinds |" : "") << " meaning |\n"
    << "|---|---|---|---|" << (with_kinds ? "---|" : "") << "---|\n";
  for (const NetworkEntry<T>& e : entries) {
    std::string kinds = "every kind";
    if (!e.kinds.empty()) {
      kinds.clear();
      for (network::SegmentKind k : e.kinds)
        kinds += (kinds.empty() ? "" : ", ") + network_schema().kinds.at(static_cast<std::size_t>(k));
    }
    if (e.field) {
      o << "| " << code_list(e.keys()) << " | " << cell(units_text(*e.field)) << " | " << cell(range_text(*e.field))
        << " | " << cell(default_text(*e.field)) << " |";
    } else {
      o << "| `" << e.key.key << "` | - | - | - |";
    }
    if (with_kinds) o << " " << kinds << " |";
    o << " " << cell(e.field ? e.field->meaning : e.key.meaning) << " |\n";
  }
  o << "\n";
}

void key_table(std::ostream& o, const std::vector<KeyDoc>& keys) {
  o << "| key | meaning |\n|---|---|\n";
  for (const KeyDoc& k : keys) o << "| `" << k.key << "` | " << cell(k.meaning) << " |\n";
  o << "\n";
}

void robot_rows(std::ostream& o, const std::string& prefix) {
  for (const std::string& key : robot_children(prefix)) {
    const std::string rel = prefix.empty() ? key : prefix + "." + key;
    if (rel == "name") {
      o << "| `name` | - | a non-empty name |\n";
    } else if (rel == "arm.modules") {
      o << "| `arm.modules` | - | a non-empty list of {name, pivot_radius}: one entry per arm module size; "
           "pivot_radius is a length greater than body.radius, names unique |\n";
    } else if (const RobotParam* p = find_robot_param(rel)) {
      std::vector<std::string> units;
      for (const Unit& u : p->dim->units) units.push_back(unit_name(u));
      o << "| `" << rel << "` | " << cell(p->dim->what + ": " + code_list(units)) << " | "
        << cell(range_text(p->range, p->range.stated) + (p->optional ? "; optional" : "")) << " |\n";
    } else {
      robot_rows(o, rel);
    }
  }
}

void sections(std::ostream& o) {
  o << "## Top-level keys\n\n";
  std::vector<KeyDoc> top;
  for (const ScenarioSection& s : scenario_sections()) top.push_back({s.key, s.meaning});
  key_table(o, top);
  for (const ScenarioSection& s : scenario_sections()) {
    o << "## `" << s.key << "`\n\n" << s.meaning << ".\n\n";
    switch (s.kind) {
      case SectionKind::name: o << "A string, e.g. `name: my_run`.\n\n"; break;
      case SectionKind::route: o << "A map from tee ids to `run` or `branch`, e.g. `route: {tee1: branch}`.\n\n"; break;
      case SectionKind::robot:
      case SectionKind::network: key_table(o, s.keys); break;
      case SectionKind::fields: field_table(o, s.fields, "where"); break;
      case SectionKind::sediment:
        o << "Each entry:\n\n";
        field_table(o, sediment_placement_fields(), "where", s.keys);
        break;
      case SectionKind::obstacles:
        o << "Each entry is a discrete obstacle's keys (below) with its placement, or a file with the "
             "placement:\n\n";
        field_table(o, obstacle_placement_fields(), "where", s.keys);
        break;
    }
  }
}

void mc_rows(std::ostream& o) {
  o << "| field | unit | support |\n|---|---|---|\n";
  for (const McFieldInfo& f : mc_fields())
    o << "| `" << f.name << "` | " << f.unit << " | " << (f.lo_open ? "(" : "[") << exact_number(f.lo) << ", "
      << exact_number(f.hi) << "] |\n";
  o << "\n";
}

}  // namespace

std::string scenario_reference_markdown() {
  std::ostringstream o;
  o << "# Scenario file reference\n\n"
       "Generated by `inpipe schema --markdown` from the tables the loader reads with (src/config:\n"
       "scenario_schema.cpp, robot_schema.cpp, load_mc_study.cpp); do not edit it by hand. A test fails\n"
       "when this file differs from the generated text: regenerate it with\n"
       "`build/inpipe schema --markdown > docs/scenario-reference.md`.\n\n"
       "A scenario file is one YAML map. Loading is strict: an unknown key, a key given twice, a wrong\n"
       "type, a unit a key does not take or a value out of range is an error naming the file, the key\n"
       "path and what is allowed (exit code 2). A quantity's key carries its unit (`inclination_deg` or\n"
       "`inclination_rad`): give one of its spellings. A range is shown in the unit the loader states it\n"
       "in, with SI beside it. A key left out takes the default shown; every run writes `resolved.yaml`,\n"
       "which spells every value out under its SI key and alone replays the run.\n\n";
  sections(o);
  o << "## Discrete obstacles\n\n"
       "The keys of an obstacle (an entry of `obstacles`, the `obstacle` map of an obstacles/*.yaml\n"
       "file, or an obstacle of an obstacle-negotiation study, without its height). Every key is\n"
       "allowed whatever the kind; a key the kind does not use is refused. Angles around the wall: 0\n"
       "is the floor, increasing toward the right looking along the pipe.\n\n";
  field_table(o, obstacle_fields(), "kinds");
  o << "## Sediment recipes\n\n"
       "The keys of a sediment recipe (an entry's `inline`, or the `sediment` map of an obstacles/*.yaml\n"
       "file, beside `octree`, the stored .bt file). A kind allows only its own keys.\n\n";
  field_table(o, sediment_fields(), "kinds");
  const NetworkSchema& n = network_schema();
  o << "## Pipe networks\n\n"
       "A pipe network document (pipes/*.yaml, or `network.inline`): a chain of segments from a start\n"
       "pose, branching into a tree at tees (network/network_spec.hpp has the frames). Whether the\n"
       "pieces fit together (a bend tighter than the pipe, a branch wider than its run) is checked when\n"
       "the network is compiled (network::validate).\n\n";
  network_table(o, n.document_entries(), false);
  o << "### `start`\n\n";
  network_table(o, n.start_entries(), false);
  o << "### A segment of `segments` (or of a tee's `branch_segments`)\n\n"
       "A kind allows only its own keys.\n\n";
  network_table(o, n.segment_entries(), true);
  o << "## Robot files\n\n"
       "A robot document (robots/*.yaml, or `robot.inline`). Every parameter is required (except those\n"
       "marked optional: the wheel motor's electrical constants, all three or none, checked against its\n"
       "mechanical constants when given) and is\n"
       "`{value, unit, source, note}`: the value in one of the units listed, its source one of `paper`,\n"
       "`inferred`, `assumed` or `designed` (chosen by a design or a design study, never the paper's), and a\n"
       "non-empty note saying where it comes from. A file may start from\n"
       "another with `base: PATH`: the keys it gives replace the base's. The resolved file writes every\n"
       "value in the first (SI) unit.\n\n"
       "| key | units | range |\n|---|---|---|\n";
  robot_rows(o, "");
  o << "| `topology.arms_per_ring` | - | optional, a plain integer: 3 (the default, the paper's ring) or 4 "
       "(designed) |\n"
       "| `topology.rings` | - | optional, a plain integer: 1 (the default, the paper's) or 2 (designed) |\n"
       "| `topology.ring_spacing` | a length: `m`, `mm`, `in` | > 0 m; with rings: 2 only, and its source not "
       "`paper` |\n"
       "| `topology.ring_roll_offset` | an angle: `rad`, `deg` | [-180, 180] deg; with rings: 2 only, and its "
       "source not `paper` |\n\n"
       "A topology other than the paper's (one ring of three arms) is built by the physics but runs only in\n"
       "`build/benches/topology_drive` (sim/passive_drive.hpp, without the stabilizer); `inpipe run`, the\n"
       "studies and the design study refuse it with exit 2 (docs/design-study.md, \"Topologies\").\n";
  o << "\n## Monte Carlo fields\n\n"
       "The scenario fields a Monte Carlo study's parameter may perturb (`field:`), in the unit its\n"
       "name carries, and the support its distribution must lie in. A trial's scenario is checked by\n"
       "the scenario loader as well.\n\n";
  mc_rows(o);
  return o.str();
}

}  // namespace inpipe::config
