#include "inpipe/report/run_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
static_assert(static_cast<int>(control::RescueTrigger::predicted) == 4, "rescue_trigger codes");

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
  // refused for it (sim/run.cpp: beyond monitor.unstable_angle).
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
  return j.dump(2) + "\n";
}

std::string trajectory_csv(const sim::RunResult& r) {
  std::ostringstream o;
  o << "tick,t_s,phase,s_m,speed_mps,speed_ref_mps,roll_deg,pitch_deg,yaw_deg,pitch_rate_deg_s,"
       "yaw_rate_deg_s,offset_y_mm,offset_z_mm";
  for (int i = 1; i <= 3; ++i)
    o << ",beta" << i << "_deg,wheel" << i << "_rate_rad_s,wheel" << i << "_torque_Nm,wheel" << i
      << "_current_A,wheel" << i << "_normal_N,wheel" << i << "_friction_N,wheel" << i << "_contact,string" << i
      << "_tension_N";
  o << ",wheel_force_x_N,wheel_force_y_N,wheel_force_z_N,drag_N,hull_contact";
  // Self-rescue columns (appended; every field numeric, as the viewer reads them):
  //   rescue_state: 0 idle, 1 detect, 2 retract, 3 pass, 4 extend, 5 recover, 6 backup, 7 stuck
  //   rescue_activations: activations so far; rescue_trigger of the activation in force:
  //   0 none, 1 deviation, 2 current, 3 arm_angle, 4 predicted
  //   rescue_target<i>_deg: the winch's target arm angle, 0 = string released
  //   clearance<i>_distance_m / _height_mm: predictive mode's answer in use for wheel i
  //   (distance to the obstacle's leading edge, -1 = nothing reported; height from the wall)
  o << ",rescue_state,rescue_activations,rescue_trigger";
  for (int i = 1; i <= 3; ++i) o << ",rescue_target" << i << "_deg";
  for (int i = 1; i <= 3; ++i) o << ",clearance" << i << "_distance_m,clearance" << i << "_height_mm";
  // s_est_m: where the controllers believe the body is (sensors.localization; = s_m with ground truth).
  o << ",s_est_m";
  // rescue_balancing: 1 while wheel 1 is lifted and the two-wheel balancer drives (rescue.two_wheel_balance).
  o << ",rescue_balancing";
  o << "\n";
  for (const auto& s : r.trajectory) {
    o << s.tick << ',' << num(s.t_s) << ',' << s.phase << ',' << num(s.s_m) << ',' << num(s.speed_mps)
      << ',' << num(s.speed_ref_mps) << ',' << num(rad2deg(s.roll_rad)) << ','
      << num(rad2deg(s.pitch_rad)) << ',' << num(rad2deg(s.yaw_rad)) << ','
      << num(rad2deg(s.pitch_rate_rad_s)) << ',' << num(rad2deg(s.yaw_rate_rad_s)) << ','
      << num(s.offset_y_m * 1e3) << ',' << num(s.offset_z_m * 1e3);
    for (int i = 0; i < 3; ++i)
      o << ',' << num(rad2deg(s.beta_rad[i])) << ',' << num(s.wheel_rate_rad_s[i]) << ','
        << num(s.wheel_torque_Nm[i]) << ',' << num(s.wheel_current_A[i]) << ','
        << num(s.normal_force_N[i]) << ',' << num(s.friction_force_N[i]) << ',' << s.contact[i] << ','
        << num(s.string_tension_N[i]);
    o << ',' << num(s.wheel_force_P_N.x()) << ',' << num(s.wheel_force_P_N.y()) << ',' << num(s.wheel_force_P_N.z())
      << ',' << num(s.drag_N) << ',' << s.hull_contact;
    o << ',' << static_cast<int>(s.rescue_state) << ',' << s.rescue_activations << ','
      << static_cast<int>(s.rescue_trigger);
    for (int i = 0; i < 3; ++i)
      o << ',' << (std::isnan(s.rescue_target_beta_rad[i]) ? std::string("0") : num(rad2deg(s.rescue_target_beta_rad[i])));
    for (int i = 0; i < 3; ++i)
      o << ',' << (std::isnan(s.clearance_distance_m[i]) ? std::string("-1") : num(s.clearance_distance_m[i])) << ','
        << num(s.clearance_height_m[i] * 1e3);
    o << ',' << num(s.s_est_m);
    o << ',' << s.rescue_balancing;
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
