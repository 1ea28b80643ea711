// Strict loading of pipe networks (pipes/*.yaml), sediment recipes and discrete obstacles
// (obstacles/*.yaml, or inline in a scenario). Types, units and per-value ranges are checked here;
// whether the pieces fit together (a bend tighter than the pipe, segments that do not join, an
// obstacle outside the bore) is checked by network::validate and obstacles::validate, which know
// the geometry. Those checks name values by their canonical keys (SI, the NetworkSpec's fields);
// the parsers record how the file spells each of them (Where::spelled, config::KeySpellings).
#include <algorithm>
#include <cmath>

#include "load_detail.hpp"
#include "scenario_schema.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config::detail {
namespace {

// Turn directions by name: where the bend (or branch) turns toward in the pipe frame's y-z plane,
// as network_spec.hpp's turn_toward angle (0 = up toward +y_P, pi/2 = right toward +z_P).
struct NamedTurn {
  const char* name;
  double toward_rad;
};
const NamedTurn kTurns[] = {{"up", 0.0}, {"right", M_PI / 2.0}, {"down", M_PI}, {"left", -M_PI / 2.0}};

// A direction given by name (key `name`) or as an angle (`angle`'s spellings); one is required.
// `canonical` is the NetworkSpec field network::validate names it by.
double direction(const Map& m, const KeyDoc& name, const Field<network::SegmentSpec>& angle,
                 const std::string& canonical) {
  std::vector<std::string> keys{name.key};
  for (const std::string& k : angle.keys()) keys.push_back(k);
  const std::string given = m.one_of(keys);
  if (given.empty())
    m.where().fail("missing " + name.key + "; give " + name.key + ": up|down|left|right or " + angle.keys().front() +
                   " (0 = up, 90 = right, as seen looking along the pipe)");
  m.where().spelled(canonical, given);
  if (given == name.key) {
    std::vector<std::string> names;
    for (const NamedTurn& t : kTurns) names.push_back(t.name);
    const std::string s = choice(m, name.key, names);
    for (const NamedTurn& t : kTurns)
      if (s == t.name) return t.toward_rad;
  }
  double v = 0.0;
  read_number_as(m, angle, v);
  return v;
}

std::vector<network::SegmentSpec> parse_chain(const YAML::Node& list, const Where& where, double diameter_m);

std::string kinds_text(const NetworkSchema& n) {  // "straight|bend|reducer|tee"
  std::string s;
  for (const std::string& k : n.kinds) s += (s.empty() ? "" : "|") + k;
  return s;
}

network::SegmentSpec parse_segment(const YAML::Node& node, const Where& where, double& diameter_m) {
  const NetworkSchema& n = network_schema();
  // First pass: which kind, so that the allowed keys can be stated per kind.
  if (!node.IsMap()) where.fail("expected a segment map {" + n.kind.key + ": " + kinds_text(n) + ", ...}");
  const YAML::Node kind_node = node[n.kind.key];
  if (!kind_node) where.fail("missing " + n.kind.key + "; allowed: " + join(n.kinds));
  const std::string kind = to_text(kind_node, where.key(n.kind.key));
  const auto named = std::find(n.kinds.begin(), n.kinds.end(), kind);
  if (named == n.kinds.end())
    where.key(n.kind.key).fail("\"" + kind + "\" is not allowed; allowed: " + join(n.kinds));
  network::SegmentSpec seg;
  seg.kind = static_cast<network::SegmentKind>(named - n.kinds.begin());
  const Map m(node, where, n.segment_keys(seg.kind));

  if (const YAML::Node* v = m.find(n.id.key)) {
    seg.id = to_text(*v, m.at(n.id.key));
    if (seg.id.empty()) m.at(n.id.key).fail("must be a non-empty name");
  }
  {
    double d = std::nan("");
    read_number_as(m, n.expect_inner_diameter, d);
    if (!std::isnan(d)) seg.expect_inner_diameter_m = d;
    double incl = std::nan("");
    read_number_as(m, n.expect_inclination, incl);
    if (!std::isnan(incl)) seg.expect_inclination_rad = incl;
  }
  switch (seg.kind) {
    case network::SegmentKind::straight: read_number_as(m, n.length, seg.length_m); break;
    case network::SegmentKind::bend: {
      // network::validate names the NetworkSpec's fields: bend_angle_rad, bend_radius_m.
      m.where().spelled("bend_angle_rad", read_number_as(m, n.angle, seg.bend_angle_rad));
      std::vector<std::string> keys = n.radius.keys();
      for (const std::string& k : n.radius_D.keys()) keys.push_back(k);
      const std::string r = m.one_of(keys);
      if (r.empty())
        m.where().fail("missing " + n.radius.key + "; give " + n.radius.si_key() + " (centreline radius) or " +
                       n.radius_D.key + " (in inner diameters, e.g. 1.5)");
      m.where().spelled("bend_radius_m", r);
      if (r == n.radius_D.key) {
        double multiple = 0.0;
        read_number_as(m, n.radius_D, multiple);
        m.where().written(r, m.find(r)->Scalar() + " D");
        seg.bend_radius_m = multiple * diameter_m;
      } else {
        read_number_as(m, n.radius, seg.bend_radius_m);
      }
      seg.turn_toward_rad = direction(m, n.turn, n.turn_toward, "turn_toward_rad");
      break;
    }
    case network::SegmentKind::reducer:
      read_number_as(m, n.length, seg.length_m);
      read_number_as(m, n.to_inner_diameter, seg.to_inner_diameter_m);
      diameter_m = seg.to_inner_diameter_m;
      break;
    case network::SegmentKind::tee:
      read_number_as(m, n.run_length, seg.length_m);
      m.where().spelled("length_m", n.run_length.si_key());  // network::validate names the run's length length_m
      read_number_as(m, n.branch_length, seg.branch_length_m);
      read_number_as(m, n.branch_angle, seg.branch_angle_rad);
      seg.branch_toward_rad = direction(m, n.branch, n.branch_toward, "branch_toward_rad");
      read_number_as(m, n.branch_inner_diameter, seg.branch_inner_diameter_m);
      if (const YAML::Node* v = m.find(n.branch_segments.key)) {
        seg.branch = parse_chain(*v, m.at(n.branch_segments.key), seg.branch_inner_diameter_m);
        // network::validate's branch[i]: branch_segments[i]
        m.where().spelled("branch", n.branch_segments.key);
      }
      break;
  }
  return seg;
}

std::vector<network::SegmentSpec> parse_chain(const YAML::Node& list, const Where& where, double diameter_m) {
  if (!list.IsSequence())
    where.fail("expected a list of segments ({" + network_schema().kind.key + ": " + kinds_text(network_schema()) +
               ", ...})");
  std::vector<network::SegmentSpec> chain;
  for (std::size_t i = 0; i < list.size(); ++i) chain.push_back(parse_segment(list[i], where.index(i), diameter_m));
  return chain;
}

template <typename T>
std::vector<std::string> entry_keys(const std::vector<NetworkEntry<T>>& entries) {
  std::vector<std::string> keys;
  for (const NetworkEntry<T>& e : entries)
    for (const std::string& k : e.keys()) keys.push_back(k);
  return keys;
}

}  // namespace

network::NetworkSpec parse_network(const YAML::Node& doc, const Where& where) {
  const NetworkSchema& s = network_schema();
  const Map m(doc, where, entry_keys(s.document_entries()));
  network::NetworkSpec n;
  if (const YAML::Node* v = m.find(s.name.key)) n.name = to_text(*v, m.at(s.name.key));
  read_number_as(m, s.inner_diameter, n.inner_diameter_m);
  if (const YAML::Node* v = m.find(s.start.key)) {
    const Map st(*v, m.at(s.start.key), entry_keys(s.start_entries()));
    if (const YAML::Node* o = st.find(s.origin.key)) {
      if (!o->IsSequence() || o->size() != 3) st.at(s.origin.key).fail("expected a point [x, y, z] in metres");
      for (int k = 0; k < 3; ++k) n.origin_W[k] = to_double((*o)[k], st.at(s.origin.key).index(k));
    }
    // network::validate names these NetworkSpec fields heading_rad and inclination_rad.
    const std::string heading = read_number_as(st, s.heading, n.heading_rad);
    const std::string inclination = read_number_as(st, s.inclination, n.inclination_rad);
    if (!heading.empty()) m.where().spelled("heading_rad", s.start.key + "." + heading);
    if (!inclination.empty()) m.where().spelled("inclination_rad", s.start.key + "." + inclination);
  }
  n.segments = parse_chain(m.need(s.segments.key, "give " + s.segments.key + ": a list of {" + s.kind.key + ": " +
                                                      kinds_text(s) + ", ...}"),
                           m.at(s.segments.key), n.inner_diameter_m);
  if (n.segments.empty()) m.at(s.segments.key).fail("needs at least one segment");
  return n;
}

obstacles::SedimentRecipe parse_sediment_recipe(const YAML::Node& node, const Where& where) {
  // The kind first: the keys a recipe allows are its kind's.
  const auto& fields = sediment_fields();
  const Field<obstacles::SedimentRecipe>& kind = fields.front();
  std::string kinds;
  for (const std::string& k : kind.names) kinds += (kinds.empty() ? "" : "|") + k;
  if (!node.IsMap()) where.fail("expected a sediment recipe map {" + kind.key + ": " + kinds + ", ...}");
  const YAML::Node kind_node = node[kind.key];
  if (!kind_node) where.fail("missing " + kind.key + "; allowed: " + join(kind.names));
  const std::string k = to_text(kind_node, where.key(kind.key));
  const auto named = std::find(kind.names.begin(), kind.names.end(), k);
  if (named == kind.names.end())
    where.key(kind.key).fail("\"" + k + "\" is not allowed; allowed: " + join(kind.names));
  obstacles::SedimentRecipe r;
  kind.set_choice(r, static_cast<int>(named - kind.names.begin()));
  read_fields(Map(node, where, allowed_keys(fields, r)), fields, r);
  return r;
}

// Keys that the kind does not use are refused (obstacle_fields()), so that a typo'd intention is
// not ignored.
obstacles::ObstacleSpec parse_obstacle(const Map& m) {
  obstacles::ObstacleSpec o;
  read_fields(m, obstacle_fields(), o);
  return o;
}

}  // namespace inpipe::config::detail
