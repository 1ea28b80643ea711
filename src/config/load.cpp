#include "inpipe/config/load.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "embedded_default.hpp"
#include "load_detail.hpp"
#include "units.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

const std::string kEmbedded = "<embedded default>";

// Returns a file's text, or throws InputError(path, "", "cannot open file<context>").
using ReadFile = std::function<std::string(const std::string& path, const std::string& context)>;

std::string read_disk(const std::string& path, const std::string& context) { return read_file(path, "file", context); }

// An optional top-level section.
std::optional<Map> section(const Map& root, const std::string& key, std::vector<std::string> allowed) {
  const YAML::Node* n = root.find(key);
  if (!n) return std::nullopt;
  return Map(*n, root.at(key), std::move(allowed));
}

// A robot file's document. A file may start from another robot file: `base: PATH` (relative to
// the file) takes every parameter of that file and the keys given here replace or add to them.
// The base must be a complete robot on its own (checked, with errors naming the base file); the
// merged document's errors name this file.
YAML::Node robot_document(const std::string& path, const std::string& context, const ReadFile& read) {
  return document_with_base(path, context, read, {"base", "robot files", "base files"},
                            [](YAML::Node& base, const std::string& base_file) {
                              parse_robot(base, Where{base_file, ""});  // the base is a whole robot by itself
                            });
}

void read_robot(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const Map m(root.need("robot", "give robot: {file: PATH} or robot: {inline: <robot document>}"),
              root.at("robot"), {"file", "inline", "arm_module"});
  const std::string source = m.one_of({"file", "inline"});
  if (source.empty())
    m.where().fail("give one of file (a robot file, relative to this file's directory) or inline (a robot document)");
  if (source == "inline") {
    s.robot = parse_robot(*m.find("inline"), m.at("inline"));
    s.robot_file = s.source_file;
  } else {
    s.robot_file = resolve(base_dir, to_text(*m.find("file"), m.at("file")));
    const YAML::Node doc = robot_document(s.robot_file, " (robot.file of " + s.source_file +
                                                          "; a relative path is resolved against its directory)",
                                          read);
    s.robot = parse_robot(doc, Where{s.robot_file, ""});
  }
  if (m.find("arm_module")) {
    std::vector<std::string> names{"auto"};
    for (const robot::ArmModule& a : s.robot.arm_modules) names.push_back(a.name);
    s.arm_module = choice(m, "arm_module", names);
  }
}

void read_pipe(const Map& m, bool has_network, PipeConfig& p) {
  if (has_network) {
    // The network gives the geometry; the pipe section only says how to mesh the wall.
    for (const char* key : {"inner_diameter_m", "inner_diameter_in", "length_m", "inclination_deg", "inclination_rad"})
      if (m.find(key)) m.at(key).fail("is given by the network; with a network, pipe: only sets segments_around, "
                                      "ring_spacing_m, bend_ring_spacing_m, chunk_length_m, wall_friction and the "
                                      "wheel_lateral keys");
  } else {
    quantity(m, "inner_diameter", kDiameter, closed(9, 22, kInch), p.inner_diameter_m, true);
    quantity(m, "length", kMeters, open_closed(0, 1000, si_unit("m")), p.length_m);
    quantity(m, "inclination", kAngle, closed(0, 90, kDeg), p.inclination_rad);
  }
  integer(m, "segments_around", 16, 1024, p.segments_around);
  quantity(m, "ring_spacing", kMeters, open_closed(0, 1.2, si_unit("m")), p.ring_spacing_m);
  quantity(m, "bend_ring_spacing", kMeters, open_closed(0, 0.3, si_unit("m")), p.bend_ring_spacing_m);
  quantity(m, "chunk_length", kMeters, open_closed(0, 100, si_unit("m")), p.chunk_length_m);
  quantity(m, "wall_friction", kPlain, open_closed(0, 2, si_unit("")), p.wall_friction);
  if (m.find("wheel_lateral"))
    p.wheel_lateral.kind = choice(m, "wheel_lateral", {"coulomb", "creep"}) == "creep" ? physics::WheelLateral::creep
                                                                                     : physics::WheelLateral::coulomb;
  for (const char* key : {"wheel_cornering_stiffness_N_per_rad", "wheel_creep_min_speed_mps"})
    if (m.find(key) && p.wheel_lateral.kind != physics::WheelLateral::creep)
      m.at(key).fail("is a parameter of the creep wheel contact; it is only allowed with wheel_lateral: creep");
  static const UnitKeys kNPerRad{{"_N_per_rad", si_unit("N/rad")}};
  quantity(m, "wheel_cornering_stiffness", kNPerRad, positive(si_unit("N/rad")),
           p.wheel_lateral.cornering_stiffness_N_per_rad);
  quantity(m, "wheel_creep_min_speed", kSpeed, positive(si_unit("m/s")), p.wheel_lateral.min_speed_mps);
}

// network: {file: PATH} | {inline: <network document>}
void read_network(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const Map m(*root.find("network"), root.at("network"), {"file", "inline"});
  const std::string source = m.one_of({"file", "inline"});
  if (source.empty()) m.where().fail("give one of file (a pipes/*.yaml network, relative to this file) or inline (a network document)");
  if (source == "inline") {
    s.network = parse_network(*m.find("inline"), m.at("inline"));
    s.network_file = "";
  } else {
    s.network_file = resolve(base_dir, to_text(*m.find("file"), m.at("file")));
    const std::string text = read(s.network_file, " (network.file of " + s.source_file +
                                                      "; a relative path is resolved against its directory)");
    s.network = parse_network(parse_document(text, s.network_file), Where{s.network_file, "", &s.key_spellings});
  }
}

// route: {TEE_ID: run|branch, ...}
void read_route(const Map& root, Scenario& s) {
  const YAML::Node& n = *root.find("route");
  if (!n.IsMap()) root.at("route").fail("expected a map {TEE_ID: run|branch, ...}");
  for (const auto& kv : n) {
    const std::string id = kv.first.Scalar();
    const Where w = root.at("route").key(id);
    if (s.route.choices.count(id)) w.fail("given twice");
    const std::string c = to_text(kv.second, w);
    if (c != "run" && c != "branch") w.fail("\"" + c + "\" is not allowed; allowed: run, branch");
    s.route.choices[id] = c == "run" ? network::TeeChoice::run : network::TeeChoice::branch;
  }
}

// An obstacles/*.yaml sediment recipe: {sediment: RECIPE, octree: FILE.bt}; its keys' spellings
// recorded in `spellings` (if any).
SedimentPlacement parse_sediment_file(const std::string& text, const std::string& path, KeySpellings* spellings) {
  SedimentPlacement p;
  p.recipe_file = path;
  const Map doc(parse_document(text, path), Where{path, "", spellings}, {"sediment", "octree"});
  p.recipe = parse_sediment_recipe(doc.need("sediment"), doc.at("sediment"));
  const std::string octree = to_text(doc.need("octree", "required: the stored .bt file, next to this recipe"),
                                     doc.at("octree"));
  if (octree.empty()) doc.at("octree").fail("must name the stored .bt file");
  p.octree_file = resolve(std::filesystem::path(path).parent_path().string(), octree);
  return p;
}

// sediment: [{file: obstacles/X.yaml, at_s_m: S} | {inline: <recipe>, at_s_m: S}, ...]
void read_sediment(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const YAML::Node& list = *root.find("sediment");
  if (!list.IsSequence()) root.at("sediment").fail("expected a list of {file: PATH | inline: RECIPE, at_s_m: S}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Map m(list[i], root.at("sediment").index(i), {"file", "inline", "at_s_m"});
    SedimentPlacement p;
    quantity(m, "at_s", kMeters, non_negative(si_unit("m")), p.at_s_m, true);
    const std::string source = m.one_of({"file", "inline"});
    if (source.empty()) m.where().fail("give one of file (an obstacles/*.yaml sediment recipe) or inline (a recipe map)");
    if (source == "inline") {
      p.recipe = parse_sediment_recipe(*m.find("inline"), m.at("inline"));
    } else {
      const std::string file = resolve(base_dir, to_text(*m.find("file"), m.at("file")));
      const SedimentPlacement from_file =
          parse_sediment_file(read(file, " (" + m.at("file").path + " of " + s.source_file +
                                             "; a relative path is resolved against its directory)"),
                              file, &s.key_spellings);
      p.recipe_file = from_file.recipe_file;
      p.octree_file = from_file.octree_file;
      p.recipe = from_file.recipe;
    }
    s.sediment.push_back(p);
  }
}

// obstacles: [{kind: ..., at_s_m: S, height_mm: H, ...} | {file: obstacles/X.yaml, at_s_m: S}, ...]
void read_obstacles(const Map& root, const std::string& base_dir, const ReadFile& read, Scenario& s) {
  const YAML::Node& list = *root.find("obstacles");
  if (!list.IsSequence()) root.at("obstacles").fail("expected a list of {kind: step|weld_bead|debris_block|nodules, at_s_m: S, ...}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::vector<std::string> keys = kObstacleKeys;
    keys.push_back("at_s_m");
    keys.push_back("file");
    const Map m(list[i], root.at("obstacles").index(i), keys);
    ObstaclePlacement p;
    quantity(m, "at_s", kMeters, non_negative(si_unit("m")), p.at_s_m, true);
    if (const YAML::Node* f = m.find("file")) {
      for (const std::string& k : kObstacleKeys)
        if (m.find(k)) m.at(k).fail("give either file or the obstacle's own keys, not both");
      const std::string path = resolve(base_dir, to_text(*f, m.at("file")));
      const std::string text = read(path, " (" + m.at("file").path + " of " + s.source_file + ")");
      const Map doc(parse_document(text, path), Where{path, "", &s.key_spellings}, {"obstacle"});
      p.spec = parse_obstacle(Map(doc.need("obstacle"), doc.at("obstacle"), kObstacleKeys));
      p.file = path;
    } else {
      std::vector<std::string> own = kObstacleKeys;
      own.push_back("at_s_m");
      p.spec = parse_obstacle(Map(list[i], root.at("obstacles").index(i), own));
    }
    s.obstacles.push_back(p);
  }
}

void read_flow(const Map& m, FlowConfig& f) {
  flow_speed(m, "speed", f);
  if (m.find("direction"))
    f.direction = choice(m, "direction", {"against", "with"}) == "against" ? FlowDirection::against : FlowDirection::with;
}

void read_goal(const Map& m, GoalConfig& g) {
  quantity(m, "distance", kMeters, open_closed(0, 1000, si_unit("m")), g.distance_m);
  // 1.56 m/s: the research group's stated top speed.
  quantity(m, "speed", kSpeed, open_closed(0, 1.56, si_unit("m/s")), g.speed_mps);
  quantity(m, "acceleration", kAcceleration, open_closed(0, 10, si_unit("m/s^2")), g.acceleration_mps2);
  quantity(m, "timeout", kSeconds, open_closed(0, 1e5, si_unit("s")), g.timeout_s);
}

void read_start(const Map& m, StartConfig& st) {
  quantity(m, "axial_position", kMeters, non_negative(si_unit("m")), st.axial_position_m);
  quantity(m, "settle", kSeconds, non_negative(si_unit("s")), st.settle_s);
  quantity(m, "roll", kAngle, closed(-60, 60, kDeg), st.roll_rad);
  quantity(m, "pitch", kAngle, closed(-60, 60, kDeg), st.pitch_rad);
  quantity(m, "yaw", kAngle, closed(-60, 60, kDeg), st.yaw_rad);
  if (m.find("clamped")) st.clamped = choice(m, "clamped", {"true", "false"}) == "true";
}

void read_sim(const Map& m, SimConfig& sim) {
  integer(m, "tick_hz", 100, 20000, sim.tick_hz);
  integer(m, "control_every_ticks", 1, 1000, sim.control_every_ticks);
  integer(m, "record_every_ticks", 1, 100000, sim.record_every_ticks);
  if (const YAML::Node* n = m.find("seed")) sim.seed = to_uint64(*n, m.at("seed"));
  integer(m, "solver_iterations", 1, 1000, sim.solver_iterations);
}

void read_sensors(const Map& m, SensorConfig& se) {
  quantity(m, "imu_angle_noise", kAngle, non_negative(si_unit("rad")), se.imu_angle_noise_rad);
  quantity(m, "imu_rate_noise", kRate, non_negative(si_unit("rad/s")), se.imu_rate_noise_rad_s);
  quantity(m, "speed_noise", kSpeed, non_negative(si_unit("m/s")), se.speed_noise_mps);
  if (m.find("localization"))
    se.localization = choice(m, "localization", {"ground_truth", "odometry"}) == "odometry" ? Localization::odometry
                                                                                         : Localization::ground_truth;
  quantity(m, "encoder_noise", kAngle, non_negative(si_unit("rad")), se.encoder_noise_rad);
  integer(m, "encoder_counts_per_rev", 0, 1000000, se.encoder_counts_per_rev);
}

void read_controller(const Map& m, ControllerConfig& c) {
  quantity(m, "max_angle", kAngle, positive(si_unit("rad")), c.max_angle_rad);
  quantity(m, "max_rate", kRate, positive(si_unit("rad/s")), c.max_rate_rad_s);
  quantity(m, "max_speed_error", kSpeed, positive(si_unit("m/s")), c.max_speed_error_mps);
  quantity(m, "max_speed_error_integral", kMeters, positive(si_unit("m")), c.max_speed_error_integral_m);
  quantity(m, "max_torque", kTorque, positive(si_unit("N m")), c.max_torque_Nm);
  if (m.find("phase_machine")) c.phase_machine = choice(m, "phase_machine", {"true", "false"}) == "true";
}

void read_monitor(const Map& m, MonitorConfig& mo) {
  quantity(m, "unstable_angle", kAngle, positive(si_unit("rad")), mo.unstable_angle_rad);
  quantity(m, "stuck_window", kSeconds, positive(si_unit("s")), mo.stuck_window_s);
  quantity(m, "stuck_min_progress", kMeters, positive(si_unit("m")), mo.stuck_min_progress_m);
  quantity(m, "lost_contact", kSeconds, positive(si_unit("s")), mo.lost_contact_s);
  quantity(m, "transient", kSeconds, positive(si_unit("s")), mo.transient_s);
  quantity(m, "max_speed", kSpeed, positive(si_unit("m/s")), mo.max_speed_mps);
}

void read_rescue(const Map& m, RescueConfig& r) {
  if (m.find("mode")) {
    const std::string mode = choice(m, "mode", {"off", "reactive", "predictive"});
    r.mode = mode == "off" ? RescueMode::off : mode == "reactive" ? RescueMode::reactive : RescueMode::predictive;
  }
  integer(m, "clearance_every_ticks", 1, 100000, r.clearance_every_ticks);
  quantity(m, "clearance_min_travel", kMillimeters, closed(0, 1, si_unit("m")), r.clearance_min_travel_m);
  integer(m, "clearance_max_every_ticks", 1, 100000, r.clearance_max_every_ticks);
  if (r.clearance_max_every_ticks < r.clearance_every_ticks)
    m.at("clearance_max_every_ticks").fail("must be >= rescue.clearance_every_ticks (" +
                                           std::to_string(r.clearance_every_ticks) + "); it is " +
                                           std::to_string(r.clearance_max_every_ticks) +
                                           (m.find("clearance_max_every_ticks") ? "" : " by default"));
  quantity(m, "horizon", kMeters, open_closed(0, 10, si_unit("m")), r.horizon_m);
  quantity(m, "track_half_width", kMillimeters, open_closed(0, 0.2, si_unit("m")), r.track_half_width_m);
  if (m.find("two_wheel_balance")) r.two_wheel_balance = choice(m, "two_wheel_balance", {"true", "false"}) == "true";
}

Scenario parse_scenario(const std::string& text, const std::string& file, const std::string& base_dir,
                        const ReadFile& read) {
  Scenario s;
  s.source_file = file;
  const Map root(parse_document(text, file), Where{file, "", &s.key_spellings},
                 {"name", "robot", "network", "route", "pipe", "sediment", "obstacles", "flow", "goal", "start", "sim",
                  "sensors", "controller", "monitor", "rescue"});
  if (const YAML::Node* n = root.find("name")) {
    s.name = to_text(*n, root.at("name"));
    if (s.name.empty()) root.at("name").fail("must be a non-empty name");
  }
  read_robot(root, base_dir, read, s);
  if (root.find("network")) read_network(root, base_dir, read, s);
  if (root.find("route")) {
    if (!s.network) root.at("route").fail("a route chooses the way at a network's tees; this scenario has no network");
    read_route(root, s);
  }
  if (const auto m = section(root, "pipe", {"inner_diameter_m", "inner_diameter_in", "length_m", "inclination_deg",
                                            "inclination_rad", "segments_around", "ring_spacing_m",
                                            "bend_ring_spacing_m", "chunk_length_m", "wall_friction",
                                            "wheel_lateral", "wheel_cornering_stiffness_N_per_rad",
                                            "wheel_creep_min_speed_mps"}))
    read_pipe(*m, s.network.has_value(), s.pipe);
  if (root.find("sediment")) read_sediment(root, base_dir, read, s);
  if (root.find("obstacles")) read_obstacles(root, base_dir, read, s);
  if (const auto m = section(root, "flow", {"speed_mps", "direction"})) read_flow(*m, s.flow);
  if (const auto m = section(root, "goal", {"distance_m", "speed_mps", "acceleration_mps2", "timeout_s"})) read_goal(*m, s.goal);
  if (const auto m = section(root, "start", {"axial_position_m", "settle_s", "roll_deg", "roll_rad", "pitch_deg",
                                             "pitch_rad", "yaw_deg", "yaw_rad", "clamped"}))
    read_start(*m, s.start);
  bool iterations_given = false;
  if (const auto m = section(root, "sim", {"tick_hz", "control_every_ticks", "record_every_ticks", "seed",
                                           "solver_iterations"})) {
    read_sim(*m, s.sim);
    iterations_given = m->find("solver_iterations") != nullptr;
  }
  if (s.pipe.wheel_lateral.kind == physics::WheelLateral::creep && !iterations_given)
    s.sim.solver_iterations = kCreepSolverIterations;
  if (const auto m = section(root, "sensors", {"imu_angle_noise_deg", "imu_angle_noise_rad", "imu_rate_noise_deg_s",
                                               "imu_rate_noise_rad_s", "speed_noise_mps", "localization",
                                               "encoder_noise_deg", "encoder_noise_rad", "encoder_counts_per_rev"}))
    read_sensors(*m, s.sensors);
  if (const auto m = section(root, "controller", {"max_angle_deg", "max_angle_rad", "max_rate_deg_s", "max_rate_rad_s",
                                                  "max_speed_error_mps", "max_speed_error_integral_m",
                                                  "max_torque_Nm", "phase_machine"}))
    read_controller(*m, s.controller);
  if (const auto m = section(root, "monitor", {"unstable_angle_deg", "unstable_angle_rad", "stuck_window_s",
                                               "stuck_min_progress_m", "lost_contact_s", "transient_s",
                                               "max_speed_mps"}))
    read_monitor(*m, s.monitor);
  if (const auto m = section(root, "rescue", {"mode", "clearance_every_ticks", "clearance_min_travel_m",
                                              "clearance_min_travel_mm", "clearance_max_every_ticks",
                                              "horizon_m", "track_half_width_m",
                                              "track_half_width_mm", "two_wheel_balance"}))
    read_rescue(*m, s.rescue);

  // A straight pipe's length is known here; a network's route length only once it is compiled
  // (sim::build_assets checks it there).
  const double end_m = s.start.axial_position_m + s.goal.distance_m;
  if (!s.network && !(end_m <= s.pipe.length_m - kRobotRoom_m))
    root.at("goal.distance_m")
        .fail("start.axial_position_m + goal.distance_m (" + exact_number(end_m) +
              " m) must be <= pipe.length_m - 0.3 m (" + exact_number(s.pipe.length_m - kRobotRoom_m) +
              " m), leaving room for the robot");
  return s;
}

}  // namespace

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(read_disk(path, ""), path, std::filesystem::path(path).parent_path().string(), read_disk);
}

Scenario load_scenario_text(const std::string& yaml, const std::string& display_name, const std::string& base_dir) {
  return parse_scenario(yaml, display_name, base_dir, read_disk);
}

Scenario default_scenario() {
  // The embedded scenario names ../../robots/smartcrawler.yaml, resolved in a virtual tree.
  const std::string robot_path = kEmbedded + "/robots/smartcrawler.yaml";
  const ReadFile read = [&](const std::string& path, const std::string&) {
    check(path == robot_path, "the embedded default scenario names the embedded robot file");
    return std::string(kEmbeddedRobot);
  };
  return parse_scenario(kEmbeddedScenario, kEmbedded, kEmbedded + "/benches/scenarios", read);
}

SedimentPlacement load_sediment_recipe_file(const std::string& path, KeySpellings* spellings) {
  return parse_sediment_file(read_disk(path, ""), path, spellings);
}

robot::RobotParams load_robot_file(const std::string& path) {
  return parse_robot(robot_document(path, "", read_disk), Where{path, ""});
}

}  // namespace inpipe::config
