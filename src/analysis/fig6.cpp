#include "inpipe/analysis/fig6.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "inpipe/core/text.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/control/rigid_body_model.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/parallel.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::analysis {
namespace {

// A run that reaches its end within this of its reference speed held station or tracked the speed
// (assumed: 1 cm/s, a third of the project's 5 % speed-error criterion at 0.3 m/s).
constexpr double kSpeedTolerance_mps = 0.01;
// A wheel whose rim runs this far off the body's speed is slipping (m/s; the criterion of
// docs/physics-findings.md, section 3).
constexpr double kSlip_mps = 0.1;
constexpr double kMetresPerInch = 0.0254;
// Slack on the goal distance and the pipe's length beyond the distance a case can drive (m).
constexpr double kMargin_m = 1.0;

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1));
  return v;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

config::Scenario torque_scenario(const config::Scenario& base, double speed_mps, double slope_deg, double hold_s) {
  config::Scenario sc = base;
  sc.name = format("torques_v%.3f_slope%.1f", speed_mps, slope_deg);
  sc.pipe.inclination_rad = deg2rad(slope_deg);
  if (speed_mps == 0.0) {
    // Never leaves the settle phase: zero speed reference throughout. goal.speed_mps stays the
    // base's (the stabilizer's gains are designed there; the trim follows the zero reference).
    sc.start.settle_s = sc.monitor.transient_s + hold_s;
    sc.goal.timeout_s = sc.start.settle_s;
  } else {
    sc.goal.speed_mps = speed_mps;
    const double drive_s = std::max(sc.monitor.transient_s, speed_mps / sc.goal.acceleration_mps2) + hold_s;
    sc.goal.timeout_s = sc.start.settle_s + drive_s;
    sc.goal.distance_m = speed_mps * drive_s + kMargin_m;
  }
  sc.pipe.length_m = std::max(sc.pipe.length_m, sc.start.axial_position_m + sc.goal.distance_m + kMargin_m);
  return sc;
}

namespace {

// Which wheel (1..3) runs more than kSlip_mps off the body's speed at this sample; 0 if none.
int slipping_wheel(const sim::Sample& s, double wheel_radius_m) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(s.wheel_rate_rad_s[i] * wheel_radius_m - s.speed_mps) > kSlip_mps) return i + 1;
  return 0;
}

// Fills the window and the means over it (see TorqueCase).
void measure(const sim::RunResult& res, double wheel_radius_m, double hold_s, TorqueCase& c) {
  const std::vector<sim::Sample>& traj = res.trajectory;
  std::size_t to = traj.size();  // samples [from, to)
  if (res.outcome != sim::Outcome::timeout) {
    while (to > 1 && slipping_wheel(traj[to - 1], wheel_radius_m)) --to;
    if (to < traj.size()) {
      c.grip_lost_s = traj[to].t_s;
      c.grip_lost_wheel = slipping_wheel(traj[to], wheel_radius_m);
    }
  }
  c.window_to_s = to < traj.size() ? traj[to].t_s : res.sim_time_s;
  std::size_t at_reference = 0;
  while (at_reference < to && traj[at_reference].speed_ref_mps < c.speed_mps) ++at_reference;
  c.reached_reference = at_reference < to;
  c.window_from_s = std::max(c.window_to_s - hold_s, c.reached_reference ? traj[at_reference].t_s : 0.0);

  int n = 0;
  std::array<int, 3> in_contact{};
  for (std::size_t k = 0; k < to; ++k) {
    const sim::Sample& s = traj[k];
    if (s.t_s < c.window_from_s) continue;
    ++n;
    for (int i = 0; i < 3; ++i) {
      c.sim_torque_per_wheel_Nm[i] += s.wheel_torque_Nm[i];
      c.wheel_normal_force_N += s.normal_force_N[i];
      if (s.contact[i]) {
        ++in_contact[i];
        c.wheel_friction_use[i] += s.friction_force_N[i] / (c.friction_assumed * s.normal_force_N[i]);
      }
    }
    c.mean_speed_mps += s.speed_mps;
  }
  check(n > 0, "the torque window holds samples");
  for (int i = 0; i < 3; ++i) {
    c.sim_torque_per_wheel_Nm[i] = c.reached_reference ? c.sim_torque_per_wheel_Nm[i] / n : NAN;
    c.wheel_friction_use[i] = in_contact[i] ? c.wheel_friction_use[i] / in_contact[i] : 0.0;
  }
  c.sim_torque_Nm = (c.sim_torque_per_wheel_Nm[0] + c.sim_torque_per_wheel_Nm[1] + c.sim_torque_per_wheel_Nm[2]) / 3.0;
  c.wheel_normal_force_N /= n;
  c.mean_speed_mps /= n;
  c.friction_needed = c.traction_needed_N / c.wheel_normal_force_N;
}

void classify(const sim::RunResult& res, TorqueCase& c) {
  const std::string slip =
      c.grip_lost_s ? format("wheel %d lost its grip at t = %.2f s; ", c.grip_lost_wheel, *c.grip_lost_s) : "";
  const std::string reached = c.reached_reference ? "" : format("never reached %.2f m/s; ", c.speed_mps);
  if (res.outcome != sim::Outcome::timeout) {  // the monitor ended it: that is the outcome
    c.outcome = sim::to_string(res.outcome);
    c.outcome_detail = reached + slip + format("%s at t = %.2f s", res.outcome_detail.c_str(), res.sim_time_s);
  } else if (std::abs(c.mean_speed_mps - c.speed_mps) <= kSpeedTolerance_mps) {
    c.outcome = c.speed_mps == 0.0 ? "holding" : "tracking";
  } else {
    c.outcome = "slipping";
    c.outcome_detail = format("mean speed %.3f m/s over the window for a reference of %.2f m/s", c.mean_speed_mps,
                              c.speed_mps);
  }
}

}  // namespace

TorqueCase run_torque_case(const config::Scenario& base, double speed_mps, double slope_deg, double hold_s) {
  const config::Scenario sc = torque_scenario(base, speed_mps, slope_deg, hold_s);
  const sim::Assets assets = sim::build_assets(sc);
  const sim::RunResult res = sim::run(assets);

  TorqueCase c;
  c.speed_mps = speed_mps;
  c.slope_deg = slope_deg;
  c.drag_N = -robot::drag_force_N(assets.drag.coeff_N_s2_per_m2, speed_mps - assets.flow_velocity_mps);
  const Eigen::Vector3d trim = control::trim_wheel_torques(assets.model, speed_mps);
  for (int i = 0; i < 3; ++i) c.model_torque_per_wheel_Nm[i] = trim[i];
  c.model_torque_Nm = trim.mean();
  c.traction_needed_N = c.drag_N + assets.model.mass_kg * sim::kGravity_mps2 * std::sin(sc.pipe.inclination_rad);
  c.friction_assumed = sc.robot.wheel_friction * sc.pipe.wall_friction;
  for (double n : assets.model.normal_force_N) c.model_normal_force_N += n;
  c.friction_needed_model = c.traction_needed_N / c.model_normal_force_N;
  measure(res, sc.robot.wheel_radius_m, hold_s, c);
  classify(res, c);
  return c;
}

TorqueReport compute_torques(const config::Scenario& base, const TorqueOptions& opt) {
  if (!(opt.grid_points >= 2) || !(std::isfinite(opt.hold_s) && opt.hold_s > 0.0))
    throw std::invalid_argument("compute_torques: need grid_points >= 2 and hold_s > 0");
  const robot::RobotParams& r = base.robot;
  TorqueReport rep;
  rep.hold_s = opt.hold_s;
  rep.pipe_diameter_m = base.pipe.inner_diameter_m;
  rep.grid_speeds_mps = linspace(std::min(r.drag_speed1_mps, r.drag_speed2_mps),
                                 std::max(r.drag_speed1_mps, r.drag_speed2_mps), opt.grid_points);
  rep.grid_slopes_deg = linspace(kPaperSlopeMin_deg, kPaperSlopeMax_deg, opt.grid_points);

  // Every (speed, slope) to run: the grid, then any paper case the grid does not contain.
  std::vector<std::pair<double, double>> specs;
  for (double v : rep.grid_speeds_mps)
    for (double a : rep.grid_slopes_deg) specs.emplace_back(v, a);
  const auto find = [&](double v, double a) {
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (same(specs[i].first, v) && same(specs[i].second, a)) return i;
    specs.emplace_back(v, a);
    return specs.size() - 1;
  };
  std::vector<std::size_t> paper_index;
  for (const PaperTorque& p : kPaperTorques) paper_index.push_back(find(p.speed_mps, p.slope_deg));

  // Independent runs on all cores; each is deterministic and stored by index.
  std::vector<TorqueCase> done(specs.size());
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  parallel_for(specs.size(), threads, [&](std::size_t i) {
    done[i] = run_torque_case(base, specs[i].first, specs[i].second, opt.hold_s);
  });

  rep.grid.assign(done.begin(), done.begin() + rep.grid_speeds_mps.size() * rep.grid_slopes_deg.size());
  for (std::size_t k = 0; k < kPaperTorques.size(); ++k) {
    TorqueCase c = done[paper_index[k]];
    c.paper_torque_Nm = kPaperTorques[k].torque_Nm;
    rep.cases.push_back(c);
  }
  rep.flow_speed_mps = base.flow.speed_fitted ? robot::fit_drag_through_two_points(r.drag_speed1_mps, r.drag_force1_N,
                                                                                   r.drag_speed2_mps, r.drag_force2_N)
                                                     .flow_speed_mps
                                               : base.flow.speed_mps;
  rep.flow_direction = config::to_string(base.flow.direction);
  return rep;
}

namespace {

nlohmann::ordered_json case_json(const TorqueCase& c) {
  const auto arr = [](const std::array<double, 3>& a) { return nlohmann::ordered_json{a[0], a[1], a[2]}; };
  nlohmann::ordered_json j;
  j["speed_mps"] = c.speed_mps;
  j["slope_deg"] = c.slope_deg;
  j["drag_N"] = c.drag_N;
  j["sim_torque_Nm"] = c.sim_torque_Nm;
  j["sim_torque_per_wheel_Nm"] = arr(c.sim_torque_per_wheel_Nm);
  j["model_torque_Nm"] = c.model_torque_Nm;
  j["model_torque_per_wheel_Nm"] = arr(c.model_torque_per_wheel_Nm);
  j["paper_torque_Nm"] = c.paper_torque_Nm ? nlohmann::ordered_json(*c.paper_torque_Nm) : nlohmann::ordered_json();
  j["traction_needed_N"] = c.traction_needed_N;
  j["wheel_normal_force_N"] = c.wheel_normal_force_N;
  j["friction_needed"] = c.friction_needed;
  j["friction_assumed"] = c.friction_assumed;
  j["wheel_friction_use"] = arr(c.wheel_friction_use);
  j["model_normal_force_N"] = c.model_normal_force_N;
  j["friction_needed_model"] = c.friction_needed_model;
  j["mean_speed_mps"] = c.mean_speed_mps;
  j["window_s"] = {c.window_from_s, c.window_to_s};
  j["reached_reference"] = c.reached_reference;
  j["grip_lost_s"] = c.grip_lost_s ? nlohmann::ordered_json(*c.grip_lost_s) : nlohmann::ordered_json();
  j["grip_lost_wheel"] = c.grip_lost_wheel;
  j["outcome"] = c.outcome;
  j["outcome_detail"] = c.outcome_detail;
  return j;
}

bool carried(const TorqueCase& c) { return c.outcome == "holding" || c.outcome == "tracking"; }

// The grid, then the paper's cases the grid does not contain: every run once.
std::vector<TorqueCase> distinct_runs(const TorqueReport& r) {
  std::vector<TorqueCase> all = r.grid;
  for (const auto& c : r.cases) {
    bool listed = false;
    for (const auto& g : r.grid) listed = listed || (same(g.speed_mps, c.speed_mps) && same(g.slope_deg, c.slope_deg));
    if (!listed) all.push_back(c);
  }
  return all;
}

}  // namespace

std::string torques_json(const TorqueReport& r) {
  nlohmann::ordered_json j;
  j["pipe_inner_diameter_m"] = r.pipe_diameter_m;
  j["flow_speed_mps"] = r.flow_speed_mps;
  j["flow_direction"] = r.flow_direction;
  j["hold_s"] = r.hold_s;
  j["cases"] = nlohmann::ordered_json::array();
  for (const auto& c : r.cases) j["cases"].push_back(case_json(c));
  j["grid"] = nlohmann::ordered_json::array();
  for (const auto& c : r.grid) j["grid"].push_back(case_json(c));
  return j.dump(2) + "\n";
}

std::string torques_table(const TorqueReport& r) {
  std::ostringstream o;
  const double mu = r.grid.front().friction_assumed;
  o << format("Wheel-motor torques of the paper's Fig. 6 (Sec. IV-C), simulated in a %.1f in pipe, flow %.3f m/s\n"
              "%s the robot, wheel friction %.2f. Simulated torque: mean over the last %g s at the\n"
              "reference speed; model: the paper's rigid-body model (the stabilizer's trim); press: total wall\n"
              "press on the wheels, simulated and by eq. (4); friction needed: traction / press.\n",
              r.pipe_diameter_m / kMetresPerInch, r.flow_speed_mps, r.flow_direction.c_str(), mu, r.hold_s);
  // Columns: condition | simulated torque | model, paper | traction and press | friction needed | outcome.
  const auto header = [](const char* a, const char* b, const char* c, const char* d, const char* e, const char* f) {
    std::string h = format("  %-17s | %-23s | %-18s | %-20s | %-12s | %s", a, b, c, d, e, f);
    return h.erase(h.find_last_not_of(' ') + 1) + "\n";
  };
  const std::string head = header("speed slope  drag", "sim torque [N m]", "model  paper  sim/", "traction  press [N]",
                                  "friction", "outcome") +
                           header("[m/s] [deg]   [N]", " mean upper lower lower", "[N m]  [N m] paper",
                                  "     [N]   sim  eq.4", " sim  eq.4", "");
  const auto row = [&](const TorqueCase& c) {
    const auto torque = [](double t) { return std::isnan(t) ? std::string("    -") : format("%5.3f", t); };
    const std::string ratio = c.paper_torque_Nm && !std::isnan(c.sim_torque_Nm)
                                  ? format("%5.2f", c.sim_torque_Nm / *c.paper_torque_Nm)
                                  : std::string("    -");
    o << format("  %5.2f %5.0f %5.2f | %s %s %s %s | %5.3f  %5s %s | %8.1f %5.1f %5.1f | %5.2f  %5.2f | %s\n",
                c.speed_mps, c.slope_deg, c.drag_N, torque(c.sim_torque_Nm).c_str(),
                torque(c.sim_torque_per_wheel_Nm[0]).c_str(), torque(c.sim_torque_per_wheel_Nm[1]).c_str(),
                torque(c.sim_torque_per_wheel_Nm[2]).c_str(), c.model_torque_Nm,
                c.paper_torque_Nm ? format("%5.2f", *c.paper_torque_Nm).c_str() : "    -", ratio.c_str(),
                c.traction_needed_N, c.wheel_normal_force_N, c.model_normal_force_N, c.friction_needed,
                c.friction_needed_model, c.outcome.c_str());
  };
  o << "\nThe paper's four cases\n" << head;
  for (const auto& c : r.cases) row(c);
  o << format("\nFig. 6 grid (%zu speeds x %zu slopes)\n", r.grid_speeds_mps.size(), r.grid_slopes_deg.size()) << head;
  for (const auto& c : r.grid) row(c);

  o << "\nFindings\n";
  const std::vector<TorqueCase> runs = distinct_runs(r);
  std::string statics, failed, saved;
  for (const auto& c : runs) {
    const std::string at = format("    %.2f m/s on %.0f deg: ", c.speed_mps, c.slope_deg);
    if (c.friction_needed_model > c.friction_assumed)
      statics += at + format("friction %.2f needed (%.1f N of traction on %.1f N of press)\n", c.friction_needed_model,
                             c.traction_needed_N, c.model_normal_force_N);
    if (!carried(c))
      failed += at + c.outcome + " (" + c.outcome_detail +
                format(").\n      Friction needed %.2f of the simulated press (%.1f N); the wheels used "
                       "%.2f / %.2f / %.2f of their sliding limit.\n",
                       c.friction_needed, c.wheel_normal_force_N, c.wheel_friction_use[0], c.wheel_friction_use[1],
                       c.wheel_friction_use[2]);
    else if (c.friction_needed_model > c.friction_assumed)
      saved += at + format("%s with %.1f N of press where eq. (4) gives %.1f N\n", c.outcome.c_str(),
                           c.wheel_normal_force_N, c.model_normal_force_N);
  }
  o << format("  With the paper's statics (eq. 4 press) the wheels, at friction %.2f, cannot carry the traction at:\n", mu)
    << (statics.empty() ? "    none of the cases\n" : statics);
  if (!saved.empty())
    o << "  The simulated robot holds some of them all the same: traction on its trailing arms raises the\n"
         "  wall press above eq. (4)'s (docs/physics-findings.md, section 4):\n" << saved;
  o << "  In the simulation the robot does not hold or track its reference at:\n"
    << (failed.empty() ? "    none of the cases\n" : failed);
  return o.str();
}

void write_torques_plots(const TorqueReport& r, const std::string& dir) {
  // One data block per slope (gnuplot's `index`), rows by speed; NaN: no steady torque measured.
  std::ostringstream grid, paper;
  grid << "# speed_mps slope_deg drag_N sim_torque_Nm model_torque_Nm failed\n";
  for (std::size_t a = 0; a < r.grid_slopes_deg.size(); ++a) {
    if (a > 0) grid << "\n\n";
    for (const auto& c : r.grid)
      if (same(c.slope_deg, r.grid_slopes_deg[a]))
        grid << c.speed_mps << ' ' << c.slope_deg << ' ' << c.drag_N << ' '
             << (std::isnan(c.sim_torque_Nm) ? "NaN" : format("%.6g", c.sim_torque_Nm)) << ' ' << c.model_torque_Nm
             << ' ' << (carried(c) ? 0 : 1) << '\n';
  }
  paper << "# speed_mps slope_deg drag_N paper_torque_Nm\n";
  for (const auto& c : r.cases) paper << c.speed_mps << ' ' << c.slope_deg << ' ' << c.drag_N << ' ' << *c.paper_torque_Nm << '\n';
  write_plot_file(dir, "torques_grid.dat", grid.str());
  write_plot_file(dir, "torques_paper.dat", paper.str());
  std::ostringstream s;
  s << "set terminal pngcairo size 900,600\nset grid\nset key left top\nset datafile missing 'NaN'\n"
       "set output 'torques_fig6.png'\n"
       "set title 'Fig. 6: mean wheel-motor torque (simulation: solid, rigid-body model: dashed)'\n"
       "set xlabel 'drag [N]'\nset ylabel 'torque [N m]'\nplot ";
  for (std::size_t a = 0; a < r.grid_slopes_deg.size(); ++a)
    s << format("'torques_grid.dat' index %zu using 3:4 with linespoints linecolor %zu title 'sim, %.0f deg', "
                "'' index %zu using 3:5 with lines dashtype 2 linecolor %zu notitle, ",
                a, a + 1, r.grid_slopes_deg[a], a, a + 1);
  s << "'torques_grid.dat' using 3:($6 > 0 ? $4 : NaN) with points pointtype 6 pointsize 2.5 linecolor rgb 'red' "
       "title 'run failed (torque until a wheel lost its grip)', "
       "'torques_paper.dat' using 3:4 with points pointtype 7 pointsize 2 linecolor rgb 'black' title 'paper'\n";
  run_gnuplot(dir, "torques.gp", s.str(), {"torques_fig6.png"});
}

}  // namespace inpipe::analysis
