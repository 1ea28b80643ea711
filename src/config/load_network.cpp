// Strict loading of pipe networks (pipes/*.yaml), sediment recipes and discrete obstacles
// (obstacles/*.yaml, or inline in a scenario). Types, units and per-value ranges are checked here;
// whether the pieces fit together (a bend tighter than the pipe, segments that do not join, an
// obstacle outside the bore) is checked by network::validate and obstacles::validate, which know
// the geometry. Those checks name values by their canonical keys (SI, the NetworkSpec's fields);
// the parsers record how the file spells each of them (Where::spelled, config::KeySpellings).
#include <algorithm>
#include <cmath>

#include "load_detail.hpp"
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

// A direction given as a name (key `name_key`) or an angle (`angle_base` + _deg|_rad); one required.
double direction(const Map& m, const std::string& name_key, const std::string& angle_base) {
  const std::string given = m.one_of({name_key, angle_base + "_deg", angle_base + "_rad"});
  if (given.empty())
    m.where().fail("missing " + name_key + "; give " + name_key + ": up|down|left|right or " + angle_base +
                   "_deg (0 = up, 90 = right, as seen looking along the pipe)");
  m.where().spelled(angle_base + "_rad", given);  // network::validate's turn_toward_rad, branch_toward_rad
  if (given == name_key) {
    std::vector<std::string> names;
    for (const NamedTurn& t : kTurns) names.push_back(t.name);
    const std::string s = choice(m, name_key, names);
    for (const NamedTurn& t : kTurns)
      if (s == t.name) return t.toward_rad;
  }
  double v = 0.0;
  quantity(m, angle_base, kAngle, closed(-180, 180, kDeg), v);
  return v;
}

const std::vector<std::string> kSegmentKinds{"straight", "bend", "reducer", "tee"};

std::vector<network::SegmentSpec> parse_chain(const YAML::Node& list, const Where& where, double diameter_m);

network::SegmentSpec parse_segment(const YAML::Node& node, const Where& where, double& diameter_m) {
  // First pass: which kind, so that the allowed keys can be stated per kind.
  if (!node.IsMap()) where.fail("expected a segment map {kind: straight|bend|reducer|tee, ...}");
  const YAML::Node kind_node = node["kind"];
  if (!kind_node) where.fail("missing kind; allowed: " + join(kSegmentKinds));
  const std::vector<std::string> common{"kind", "id", "expect_inner_diameter_m", "expect_inner_diameter_in",
                                        "expect_inclination_deg", "expect_inclination_rad"};
  std::vector<std::string> allowed = common;
  const std::string kind = to_text(kind_node, where.key("kind"));
  if (std::find(kSegmentKinds.begin(), kSegmentKinds.end(), kind) == kSegmentKinds.end())
    where.key("kind").fail("\"" + kind + "\" is not allowed; allowed: " + join(kSegmentKinds));
  if (kind == "straight") {
    allowed.insert(allowed.end(), {"length_m"});
  } else if (kind == "bend") {
    allowed.insert(allowed.end(), {"angle_deg", "angle_rad", "radius_m", "radius_D", "turn", "turn_toward_deg",
                                   "turn_toward_rad"});
  } else if (kind == "reducer") {
    allowed.insert(allowed.end(), {"length_m", "to_inner_diameter_m", "to_inner_diameter_in"});
  } else if (kind == "tee") {
    allowed.insert(allowed.end(), {"run_length_m", "branch_length_m", "branch_angle_deg", "branch_angle_rad",
                                   "branch", "branch_toward_deg", "branch_toward_rad", "branch_inner_diameter_m",
                                   "branch_inner_diameter_in", "branch_segments"});
  }
  const Map m(node, where, allowed);

  network::SegmentSpec seg;
  if (const YAML::Node* n = m.find("id")) {
    seg.id = to_text(*n, m.at("id"));
    if (seg.id.empty()) m.at("id").fail("must be a non-empty name");
  }
  {
    double d = std::nan("");
    quantity(m, "expect_inner_diameter", kDiameter, positive(si_unit("m")), d);
    if (!std::isnan(d)) seg.expect_inner_diameter_m = d;
    double incl = std::nan("");
    quantity(m, "expect_inclination", kAngle, closed(-90, 90, kDeg), incl);
    if (!std::isnan(incl)) seg.expect_inclination_rad = incl;
  }
  const Range length = open_closed(0, 1000, si_unit("m"));
  if (kind == "straight") {
    seg.kind = network::SegmentKind::straight;
    quantity(m, "length", kMeters, length, seg.length_m, true);
  } else if (kind == "bend") {
    seg.kind = network::SegmentKind::bend;
    // network::validate names the NetworkSpec's fields: bend_angle_rad, bend_radius_m.
    m.where().spelled("bend_angle_rad", quantity(m, "angle", kAngle, open_closed(0, 180, kDeg), seg.bend_angle_rad, true));
    const std::string r = m.one_of({"radius_m", "radius_D"});
    if (r.empty()) m.where().fail("missing radius; give radius_m (centreline radius) or radius_D (in inner diameters, e.g. 1.5)");
    m.where().spelled("bend_radius_m", r);
    if (r == "radius_m") {
      quantity(m, "radius", kMeters, positive(si_unit("m")), seg.bend_radius_m);
    } else {
      double multiple = 0.0;
      quantity(m, "radius_D", kPlain, positive(si_unit("")), multiple);
      m.where().written("radius_D", m.find("radius_D")->Scalar() + " D");
      seg.bend_radius_m = multiple * diameter_m;
    }
    seg.turn_toward_rad = direction(m, "turn", "turn_toward");
  } else if (kind == "reducer") {
    seg.kind = network::SegmentKind::reducer;
    quantity(m, "length", kMeters, length, seg.length_m, true);
    quantity(m, "to_inner_diameter", kDiameter, positive(si_unit("m")), seg.to_inner_diameter_m, true);
    diameter_m = seg.to_inner_diameter_m;
  } else {
    seg.kind = network::SegmentKind::tee;
    quantity(m, "run_length", kMeters, length, seg.length_m, true);
    m.where().spelled("length_m", "run_length_m");  // network::validate names the run's length length_m
    quantity(m, "branch_length", kMeters, length, seg.branch_length_m, true);
    quantity(m, "branch_angle", kAngle, open_closed(0, 180, kDeg), seg.branch_angle_rad);
    seg.branch_toward_rad = direction(m, "branch", "branch_toward");
    quantity(m, "branch_inner_diameter", kDiameter, positive(si_unit("m")), seg.branch_inner_diameter_m, true);
    if (const YAML::Node* n = m.find("branch_segments")) {
      seg.branch = parse_chain(*n, m.at("branch_segments"), seg.branch_inner_diameter_m);
      m.where().spelled("branch", "branch_segments");  // network::validate's branch[i]: branch_segments[i]
    }
  }
  return seg;
}

std::vector<network::SegmentSpec> parse_chain(const YAML::Node& list, const Where& where, double diameter_m) {
  if (!list.IsSequence()) where.fail("expected a list of segments ({kind: straight|bend|reducer|tee, ...})");
  std::vector<network::SegmentSpec> chain;
  for (std::size_t i = 0; i < list.size(); ++i) chain.push_back(parse_segment(list[i], where.index(i), diameter_m));
  return chain;
}

}  // namespace

network::NetworkSpec parse_network(const YAML::Node& doc, const Where& where) {
  const Map m(doc, where, {"name", "inner_diameter_m", "inner_diameter_in", "start", "segments"});
  network::NetworkSpec n;
  if (const YAML::Node* v = m.find("name")) n.name = to_text(*v, m.at("name"));
  quantity(m, "inner_diameter", kDiameter, positive(si_unit("m")), n.inner_diameter_m, true);
  if (const YAML::Node* v = m.find("start")) {
    const Map st(*v, m.at("start"), {"origin_m", "heading_deg", "heading_rad", "inclination_deg", "inclination_rad"});
    if (const YAML::Node* o = st.find("origin_m")) {
      if (!o->IsSequence() || o->size() != 3) st.at("origin_m").fail("expected a point [x, y, z] in metres");
      for (int k = 0; k < 3; ++k) n.origin_W[k] = to_double((*o)[k], st.at("origin_m").index(k));
    }
    // network::validate names these NetworkSpec fields heading_rad and inclination_rad.
    const std::string heading = quantity(st, "heading", kAngle, closed(-360, 360, kDeg), n.heading_rad);
    const std::string inclination = quantity(st, "inclination", kAngle, closed(-90, 90, kDeg), n.inclination_rad);
    if (!heading.empty()) m.where().spelled("heading_rad", "start." + heading);
    if (!inclination.empty()) m.where().spelled("inclination_rad", "start." + inclination);
  }
  n.segments = parse_chain(m.need("segments", "give segments: a list of {kind: straight|bend|reducer|tee, ...}"),
                           m.at("segments"), n.inner_diameter_m);
  if (n.segments.empty()) m.at("segments").fail("needs at least one segment");
  return n;
}

obstacles::SedimentRecipe parse_sediment_recipe(const YAML::Node& node, const Where& where) {
  if (!node.IsMap()) where.fail("expected a sediment recipe map {kind: mound|bed|dunes, ...}");
  const YAML::Node kind_node = node["kind"];
  if (!kind_node) where.fail("missing kind; allowed: mound, bed, dunes");
  const std::string kind = to_text(kind_node, where.key("kind"));
  if (kind != "mound" && kind != "bed" && kind != "dunes")
    where.key("kind").fail("\"" + kind + "\" is not allowed; allowed: mound, bed, dunes");
  std::vector<std::string> allowed{"kind", "pipe_inner_diameter_m", "pipe_inner_diameter_in", "resolution_m",
                                   "resolution_mm", "length_m", "height_m", "height_mm"};
  if (kind == "mound") allowed.insert(allowed.end(), {"width_m", "width_mm"});
  if (kind == "bed") allowed.insert(allowed.end(), {"ramp_m"});
  if (kind == "dunes") allowed.insert(allowed.end(), {"ramp_m", "base_m", "base_mm", "count", "seed"});
  const Map m(node, where, allowed);
  const std::string k = choice(m, "kind", {"mound", "bed", "dunes"});
  obstacles::SedimentRecipe r;
  r.kind = k == "mound" ? obstacles::SedimentKind::mound
                        : k == "bed" ? obstacles::SedimentKind::bed : obstacles::SedimentKind::dunes;
  quantity(m, "pipe_inner_diameter", kDiameter, positive(si_unit("m")), r.pipe_inner_diameter_m, true);
  quantity(m, "resolution", kMillimeters, positive(si_unit("m")), r.resolution_m, true);
  quantity(m, "length", kMeters, positive(si_unit("m")), r.length_m, true);
  quantity(m, "height", kMillimeters, positive(si_unit("m")), r.height_m, true);
  if (r.kind == obstacles::SedimentKind::mound) quantity(m, "width", kMillimeters, positive(si_unit("m")), r.width_m, true);
  if (r.kind != obstacles::SedimentKind::mound) quantity(m, "ramp", kMeters, non_negative(si_unit("m")), r.ramp_m);
  if (r.kind == obstacles::SedimentKind::dunes) {
    quantity(m, "base", kMillimeters, non_negative(si_unit("m")), r.base_m);
    if (!m.find("count")) m.where().fail("missing count (the number of dunes, >= 1)");
    integer(m, "count", 1, 1000, r.count);
    if (!m.find("seed")) m.where().fail("missing seed (dunes are drawn from it)");
    r.seed = to_uint64(*m.find("seed"), m.at("seed"));
  }
  return r;
}

const std::vector<std::string> kObstacleKeys{"kind", "height_m", "height_mm", "length_m", "length_mm", "width_m",
                                             "width_mm", "angle_deg", "angle_rad", "span_deg", "span_rad",
                                             "count", "seed"};

obstacles::ObstacleSpec parse_obstacle(const Map& m) {
  const std::string k = choice(m, "kind", {"step", "weld_bead", "debris_block", "nodules"});
  obstacles::ObstacleSpec o;
  o.kind = k == "step" ? obstacles::ObstacleKind::step
           : k == "weld_bead" ? obstacles::ObstacleKind::weld_bead
           : k == "debris_block" ? obstacles::ObstacleKind::debris_block : obstacles::ObstacleKind::nodules;
  // Keys that the kind does not use are refused, so that a typo'd intention is not ignored.
  auto refuse = [&](const std::vector<std::string>& keys) {
    for (const std::string& key : keys)
      if (m.find(key)) m.at(key).fail("is not used by a " + k);
  };
  quantity(m, "height", kMillimeters, positive(si_unit("m")), o.height_m, true);
  quantity(m, "length", kMillimeters, positive(si_unit("m")), o.length_m, true);
  if (o.kind == obstacles::ObstacleKind::debris_block) {
    quantity(m, "width", kMillimeters, positive(si_unit("m")), o.width_m, true);
  } else {
    refuse({"width_m", "width_mm"});
  }
  if (o.kind == obstacles::ObstacleKind::weld_bead) {
    refuse({"angle_deg", "angle_rad", "span_deg", "span_rad"});
  } else {
    quantity(m, "angle", kAngle, closed(-360, 360, kDeg), o.angle_rad);
  }
  if (o.kind == obstacles::ObstacleKind::step || o.kind == obstacles::ObstacleKind::nodules) {
    quantity(m, "span", kAngle, open_closed(0, 360, kDeg), o.span_rad);
  } else {
    refuse({"span_deg", "span_rad"});
  }
  if (o.kind == obstacles::ObstacleKind::nodules) {
    if (!m.find("count")) m.where().fail("missing count (the number of nodules, >= 1)");
    integer(m, "count", 1, 500, o.count);
    if (!m.find("seed")) m.where().fail("missing seed (nodules are placed from it)");
    o.seed = to_uint64(*m.find("seed"), m.at("seed"));
  } else {
    refuse({"count", "seed"});
  }
  return o;
}

}  // namespace inpipe::config::detail
