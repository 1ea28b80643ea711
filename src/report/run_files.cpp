#include "inpipe/report/run_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"

namespace inpipe::report {

namespace {
double start_diameter_m(const sim::Assets& a) { return 2.0 * a.route.radius_at(a.scenario.start.axial_position_m); }
double start_inclination_deg(const sim::Assets& a) {
  const double up = a.route.frame_at(a.scenario.start.axial_position_m).linear()(1, 0);  // world y of the axis
  return rad2deg(std::asin(std::max(-1.0, std::min(1.0, up))));
}

// The trajectory's numeric codes for the rescue machine's enums (documented at trajectory_csv).
static_assert(static_cast<int>(control::RescueStateKind::stuck) == 7, "rescue_state codes");
static_assert(static_cast<int>(control::RescueTrigger::predicted) == 4 &&
                  static_cast<int>(control::RescueTrigger::slip) == 5,
              "rescue_trigger codes");

// Fixed, locale-free number formatting so files are byte-identical across runs and thread counts.
std::string num(double v, int digits = 9) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
}  // namespace

std::string summary_json(const sim::Assets& a, const sim::RunResult& r) {
  nlohmann::ordered_json j;
  j["outcome"] = sim::to_string(r.outcome);
  j["outcome_detail"] = r.outcome_detail;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["ticks"] = r.ticks;
  j["distance_m"] = r.distance_m;
  j["goal_distance_m"] = a.scenario.goal.distance_m;
  j["speed_reference_mps"] = a.scenario.goal.speed_mps;
  j["seed"] = r.seed;
  j["max_abs_pitch_deg"] = r.max_abs_pitch_deg;
  j["max_abs_yaw_deg"] = r.max_abs_yaw_deg;
  j["max_abs_pitch_deg_including_transient"] = r.max_abs_pitch_deg_all;
  j["max_abs_yaw_deg_including_transient"] = r.max_abs_yaw_deg_all;
  j["transient_s"] = a.scenario.monitor.transient_s;
  j["mean_speed_mps"] = r.mean_speed_mps;
  j["speed_error_fraction"] = r.speed_error_fraction;
  j["wheel_contact_fraction"] = r.contact_fraction;
  j["mean_wheel_torque_Nm"] = r.mean_wheel_torque_Nm;
  j["mean_wheel_current_A"] = r.mean_wheel_current_A;
  j["max_wheel_current_A"] = r.max_wheel_current_A;
  j["mean_friction_use"] = r.mean_friction_use;
  j["max_friction_use"] = r.max_friction_use;
  j["rescue_mode"] = config::to_string(a.scenario.rescue.mode);
  j["rescue_two_wheel_balance"] = a.scenario.rescue.two_wheel_balance;
  // The balancer's trim lean at the pass speed (null without a balancer) and whether the lift was
  // refused for it (sim/start.cpp: beyond monitor.unstable_angle).
  if (std::isfinite(r.balance_trim_tilt_deg))
    j["rescue_balance_trim_tilt_deg"] = r.balance_trim_tilt_deg;
  else
    j["rescue_balance_trim_tilt_deg"] = nullptr;
  j["rescue_balanced_lift_refused"] = r.balanced_lift_refused;
  j["clearance_queries"] = r.clearance_queries;
  j["rescue_activations"] = r.rescue_activations;
  // Every activation and retry of the rescue machine, in order.
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const control::RescueEvent& e : r.rescue_events) {
    nlohmann::ordered_json ev;
    ev["t_s"] = e.t_s;
    ev["s_m"] = e.s_m;
    ev["attempt"] = e.attempt;
    ev["trigger"] = control::to_string(e.trigger);
    nlohmann::ordered_json arms = nlohmann::ordered_json::array(), targets = nlohmann::ordered_json::array(),
                           shortfalls = nlohmann::ordered_json::array();
    for (int i = 0; i < 3; ++i) {
      if (!e.arms[i]) continue;
      arms.push_back(i + 1);
      targets.push_back(rad2deg(e.target_beta_rad[i]));
      shortfalls.push_back(e.shortfall_m[i] * 1e3);
    }
    ev["arms"] = arms;
    ev["target_beta_deg"] = targets;
    ev["shortfall_mm"] = shortfalls;
    events.push_back(ev);
  }
  j["rescue_events"] = events;
  // Every slip and stall the slip detector raised (control/slip_detector.hpp), in order.
  nlohmann::ordered_json slips = nlohmann::ordered_json::array();
  for (const sim::SlipRecord& e : r.slip_events) {
    nlohmann::ordered_json ev;
    ev["kind"] = control::to_string(e.kind);
    if (e.wheel >= 0)
      ev["wheel"] = e.wheel + 1;
    else
      ev["wheel"] = nullptr;
    ev["t_start_s"] = e.t_start_s;
    ev["t_detected_s"] = e.t_detected_s;
    ev["s_m"] = e.s_m;
    ev["s_est_m"] = e.s_est_m;
    ev["wheel_speed_mps"] = e.wheel_speed_mps;
    ev["body_speed_mps"] = e.body_speed_mps;
    ev["true_speed_mps"] = e.true_speed_mps;
    slips.push_back(ev);
  }
  j["slip_events"] = slips;
  // Localization (sensors.localization): the largest |s_est - s| (0 with ground_truth), its sign, when
  // and where; and s_est - s as the truth left each junction of the route.
  j["localization"] = config::to_string(a.scenario.sensors.localization);
  j["max_abs_s_error_m"] = r.max_abs_s_error_m;
  j["max_s_error"] = {{"s_error_m", r.max_s_error_m}, {"t_s", r.max_s_error_t_s}, {"s_m", r.max_s_error_s_m}};
  nlohmann::ordered_json exits = nlohmann::ordered_json::array();
  for (const sim::RunResult::JunctionExitError& e : r.junction_exit_s_errors) {
    nlohmann::ordered_json ex;
    ex["id"] = e.id;
    ex["s_end_m"] = e.s_end_m;
    ex["t_s"] = e.t_s;
    ex["s_error_m"] = e.s_error_m;
    exits.push_back(ex);
  }
  j["junction_exit_s_errors"] = exits;
  j["arm_module"] = r.arm_module;
  j["settled_arm_beta_deg"] = r.settled_beta_deg;
  j["settled_sag_mm"] = r.settled_sag_mm;
  j["network"] = a.network->name();
  j["route_length_m"] = a.route.length_m();
  j["pipe_inner_diameter_m"] = start_diameter_m(a);   // at the start
  j["pipe_inclination_deg"] = start_inclination_deg(a);
  j["obstacles"] = a.obstacles.size();
  j["sediment_deposits"] = a.sediment.size();
  j["flow_velocity_mps"] = a.flow_velocity_mps;
  j["tick_hz"] = a.scenario.sim.tick_hz;
  // Only with sim.contact_solver: direct, so that a summary of Bullet's solver is as before. Worst
  // residual in N s; rows are three per contact point plus one per joint stop reached.
  if (r.contact_solve) {
    const physics::ContactSolveStats& c = *r.contact_solve;
    const double steps = c.steps > 0 ? static_cast<double>(c.steps) : 1.0;
    j["contact_solve"] = {{"steps", c.steps},
                          {"steps_not_converged", c.steps_not_converged},
                          {"steps_non_finite", c.steps_non_finite},
                          {"mean_rows", static_cast<double>(c.total_rows) / steps},
                          {"max_rows", c.max_rows},
                          {"mean_iterations", static_cast<double>(c.total_iterations) / steps},
                          {"max_iterations", c.max_iterations},
                          {"max_residual_Ns", c.max_residual_Ns}};
  }
  return j.dump(2) + "\n";
}

namespace {

// One cell of trajectory.csv: a number (%.9g, or `if_nan` for NaN when given), an integer, or text.
struct Cell {
  enum Kind { real, integer, text } kind = real;
  double real_value = 0.0;
  std::int64_t int_value = 0;
  const std::string* text_value = nullptr;
  const char* if_nan = nullptr;
};
Cell real(double v, const char* if_nan = nullptr) { return {Cell::real, v, 0, nullptr, if_nan}; }
Cell integer(std::int64_t v) { return {Cell::integer, 0.0, v, nullptr, nullptr}; }
Cell text(const std::string& v) { return {Cell::text, 0.0, 0, &v, nullptr}; }

void put(std::ostringstream& o, const Cell& c) {
  switch (c.kind) {
    case Cell::real:
      if (c.if_nan && std::isnan(c.real_value)) o << c.if_nan;
      else o << num(c.real_value);
      break;
    case Cell::integer: o << c.int_value; break;
    case Cell::text: o << *c.text_value; break;
  }
}

// A column: its name in the header ("{i}": the wheel's number 1-3 in a per-wheel group), its unit,
// what it holds, and how it is read from a sample (wheel: 0-2 in a per-wheel group).
struct Column {
  const char* name;
  const char* unit;
  const char* meaning;
  Cell (*read)(const sim::Sample& s, int wheel);
};
// Columns written once per row, or (per_wheel) once for each wheel in turn, the group's columns
// together for wheel 1, then wheel 2, then wheel 3.
struct ColumnGroup {
  bool per_wheel;
  std::vector<Column> columns;
};

// Every column of trajectory.csv, in file order; adding a column is one line here (and, for a new
// signal, its sim::Sample field). Samples are in SI; the file gives angles in degrees and small
// lengths in mm, as the names say.
std::vector<ColumnGroup> column_groups() {
  using S = const sim::Sample&;
  return {
      {false,
       {{"tick", "tick", "integer time, t = tick * dt", [](S s, int) { return integer(s.tick); }},
        {"t_s", "s", "sim time", [](S s, int) { return real(s.t_s); }},
        {"phase", "", "settle, or the phase machine's phase (drive without it)", [](S s, int) { return text(s.phase); }},
        {"s_m", "m", "body centre's true arc length along the route", [](S s, int) { return real(s.s_m); }},
        {"speed_mps", "m/s", "speed along the route's axis", [](S s, int) { return real(s.speed_mps); }},
        {"speed_ref_mps", "m/s", "the stabilizer's speed reference", [](S s, int) { return real(s.speed_ref_mps); }},
        {"roll_deg", "deg", "Euler 1-2-3 of R_PB, true", [](S s, int) { return real(rad2deg(s.roll_rad)); }},
        {"pitch_deg", "deg", "Euler 1-2-3 of R_PB, true", [](S s, int) { return real(rad2deg(s.pitch_rad)); }},
        {"yaw_deg", "deg", "Euler 1-2-3 of R_PB, true", [](S s, int) { return real(rad2deg(s.yaw_rad)); }},
        {"pitch_rate_deg_s", "deg/s", "Euler rate", [](S s, int) { return real(rad2deg(s.pitch_rate_rad_s)); }},
        {"yaw_rate_deg_s", "deg/s", "Euler rate", [](S s, int) { return real(rad2deg(s.yaw_rate_rad_s)); }},
        {"offset_y_mm", "mm", "body centre off the route's axis, y_P", [](S s, int) { return real(s.offset_y_m * 1e3); }},
        {"offset_z_mm", "mm", "body centre off the route's axis, z_P", [](S s, int) { return real(s.offset_z_m * 1e3); }}}},
      {true,
       {{"beta{i}_deg", "deg", "arm angle", [](S s, int i) { return real(rad2deg(s.beta_rad[i])); }},
        {"wheel{i}_rate_rad_s", "rad/s", "wheel spin rate", [](S s, int i) { return real(s.wheel_rate_rad_s[i]); }},
        {"wheel{i}_torque_Nm", "N m", "wheel motor torque applied", [](S s, int i) { return real(s.wheel_torque_Nm[i]); }},
        {"wheel{i}_current_A", "A", "wheel motor winding current", [](S s, int i) { return real(s.wheel_current_A[i]); }},
        {"wheel{i}_normal_N", "N", "wall's normal force on the wheel", [](S s, int i) { return real(s.normal_force_N[i]); }},
        {"wheel{i}_friction_N", "N", "wall's friction force on the wheel", [](S s, int i) { return real(s.friction_force_N[i]); }},
        {"wheel{i}_contact", "0/1", "1: the wheel touches the wall", [](S s, int i) { return integer(s.contact[i]); }},
        {"string{i}_tension_N", "N", "rescue string tension", [](S s, int i) { return real(s.string_tension_N[i]); }}}},
      {false,
       {{"wheel_force_x_N", "N", "sum of the wall's forces on the wheels, x_P", [](S s, int) { return real(s.wheel_force_P_N.x()); }},
        {"wheel_force_y_N", "N", "... y_P", [](S s, int) { return real(s.wheel_force_P_N.y()); }},
        {"wheel_force_z_N", "N", "... z_P", [](S s, int) { return real(s.wheel_force_P_N.z()); }},
        {"drag_N", "N", "the water's drag along the route's axis", [](S s, int) { return real(s.drag_N); }},
        {"hull_contact", "0/1", "1: the hull touches the wall", [](S s, int) { return integer(s.hull_contact); }},
        // Self-rescue columns (appended; every field numeric, as the viewer reads them).
        {"rescue_state", "code", "0 idle, 1 detect, 2 retract, 3 pass, 4 extend, 5 recover, 6 backup, 7 stuck",
         [](S s, int) { return integer(static_cast<int>(s.rescue_state)); }},
        {"rescue_activations", "count", "activations so far", [](S s, int) { return integer(s.rescue_activations); }},
        {"rescue_trigger", "code", "of the activation in force: 0 none, 1 deviation, 2 current, 3 arm_angle, 4 predicted, 5 slip",
         [](S s, int) { return integer(static_cast<int>(s.rescue_trigger)); }}}},
      {true,
       {{"rescue_target{i}_deg", "deg", "the winch's target arm angle, 0 = string released",
         [](S s, int i) { return real(rad2deg(s.rescue_target_beta_rad[i]), "0"); }}}},
      {true,
       {{"clearance{i}_distance_m", "m", "predictive mode's answer in use: distance to the obstacle's leading edge, -1 = nothing reported",
         [](S s, int i) { return real(s.clearance_distance_m[i], "-1"); }},
        {"clearance{i}_height_mm", "mm", "... the obstacle's height from the wall",
         [](S s, int i) { return real(s.clearance_height_m[i] * 1e3); }}}},
      {false,
       {{"s_est_m", "m", "where the controllers believe the body is (sensors.localization; = s_m with ground truth)",
         [](S s, int) { return real(s.s_est_m); }},
        {"rescue_balancing", "0/1", "1: wheel 1 lifted, the two-wheel balancer drives (rescue.two_wheel_balance)",
         [](S s, int) { return integer(s.rescue_balancing); }},
        {"slipping_wheels", "mask", "the slip detector's slipping wheels: bit 0 wheel 1, bit 1 wheel 2, bit 2 wheel 3",
         [](S s, int) { return integer(s.slipping_wheels); }},
        {"stall", "0/1", "1: a stall in force (every wheel on the wall slipping, the body standing)",
         [](S s, int) { return integer(s.stall); }}}},
  };
}

std::string column_name(const Column& c, int wheel) {
  std::string n = c.name;
  const std::size_t at = n.find("{i}");
  if (at != std::string::npos) n.replace(at, 3, std::to_string(wheel + 1));
  return n;
}

// Calls f(column, wheel) for every column of the file, in order.
template <class F>
void for_each_column(const std::vector<ColumnGroup>& groups, F f) {
  for (const ColumnGroup& g : groups)
    for (int wheel = 0; wheel < (g.per_wheel ? 3 : 1); ++wheel)
      for (const Column& c : g.columns) f(c, wheel);
}

}  // namespace

std::vector<TrajectoryColumn> trajectory_columns() {
  std::vector<TrajectoryColumn> out;
  for_each_column(column_groups(), [&](const Column& c, int wheel) {
    out.push_back({column_name(c, wheel), c.unit, c.meaning});
  });
  return out;
}

std::string trajectory_csv(const sim::RunResult& r) {
  const std::vector<ColumnGroup> groups = column_groups();
  std::ostringstream o;
  bool first = true;
  for_each_column(groups, [&](const Column& c, int wheel) {
    o << (first ? "" : ",") << column_name(c, wheel);
    first = false;
  });
  o << "\n";
  for (const sim::Sample& s : r.trajectory) {
    first = true;
    for_each_column(groups, [&](const Column& c, int wheel) {
      if (!first) o << ',';
      put(o, c.read(s, wheel));
      first = false;
    });
    o << '\n';
  }
  return o.str();
}

std::string human_summary(const sim::Assets& a, const sim::RunResult& r) {
  std::ostringstream o;
  char line[256];
  o << "inpipe run: " << a.scenario.name << "\n";
  std::snprintf(line, sizeof line, "  pipe      %.1f in (%.4f m) inner diameter, %.0f deg incline at the start, arm module %s\n",
                start_diameter_m(a) / 0.0254, start_diameter_m(a), start_inclination_deg(a), r.arm_module.c_str());
  o << line;
  std::snprintf(line, sizeof line, "  route     %s, %.2f m; %zu obstacle(s), %zu sediment deposit(s)\n",
                a.network->name().c_str(), a.route.length_m(), a.obstacles.size(), a.sediment.size());
  o << line;
  std::snprintf(line, sizeof line, "  outcome   %s%s%s\n", sim::to_string(r.outcome).c_str(),
                r.outcome_detail.empty() ? "" : " - ", r.outcome_detail.c_str());
  o << line;
  std::snprintf(line, sizeof line, "  distance  %.3f m of %.3f m in %.2f s sim (%.2f s wall, %.1fx real time)\n",
                r.distance_m, a.scenario.goal.distance_m, r.sim_time_s, r.wall_time_s,
                r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  o << line;
  std::snprintf(line, sizeof line, "  speed     mean %.4f m/s for %.3f m/s (error %.2f%%)\n", r.mean_speed_mps,
                a.scenario.goal.speed_mps, 100.0 * r.speed_error_fraction);
  o << line;
  std::snprintf(line, sizeof line, "  attitude  max |pitch| %.2f deg, max |yaw| %.2f deg after the %.1f s transient\n",
                r.max_abs_pitch_deg, r.max_abs_yaw_deg, a.scenario.monitor.transient_s);
  o << line;
  std::snprintf(line, sizeof line, "  contact   wheels in contact %.2f%% / %.2f%% / %.2f%% of ticks\n",
                100 * r.contact_fraction[0], 100 * r.contact_fraction[1], 100 * r.contact_fraction[2]);
  o << line;
  std::snprintf(line, sizeof line, "  torque    mean %.3f / %.3f / %.3f N m, current %.2f / %.2f / %.2f A\n",
                r.mean_wheel_torque_Nm[0], r.mean_wheel_torque_Nm[1], r.mean_wheel_torque_Nm[2],
                r.mean_wheel_current_A[0], r.mean_wheel_current_A[1], r.mean_wheel_current_A[2]);
  o << line;
  std::snprintf(line, sizeof line, "  friction  mean use %.2f / %.2f / %.2f of the sliding limit (max %.2f / %.2f / %.2f)\n",
                r.mean_friction_use[0], r.mean_friction_use[1], r.mean_friction_use[2], r.max_friction_use[0],
                r.max_friction_use[1], r.max_friction_use[2]);
  o << line;
  std::snprintf(line, sizeof line, "  rescue    %s, %d activations\n", config::to_string(a.scenario.rescue.mode).c_str(),
                r.rescue_activations);
  o << line;
  return o.str();
}

void write_run_dir(const std::string& dir, const sim::Assets& a, const sim::RunResult& r,
                   const std::string& resolved_yaml) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "--out", "cannot create the output directory: " + ec.message());
  const auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) throw InputError(path, "--out", "cannot write the file");
  };
  put("summary.json", summary_json(a, r));
  put("trajectory.csv", trajectory_csv(r));
  put("resolved.yaml", resolved_yaml);
}

}  // namespace inpipe::report
