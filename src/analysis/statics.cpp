#include "inpipe/analysis/statics.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "inpipe/core/text.hpp"
#include "inpipe/analysis/plot.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::analysis {
namespace {

constexpr double kCurveStep_deg = 1.0;
constexpr double kScanStep_deg = 0.001;    // maxima over the arm's range
constexpr double kBracketStep_deg = 0.1;   // search for the last contact angle, refined by bisection
constexpr double kSweepFrom_N_per_mm = 1.0, kSweepTo_N_per_mm = 6.0, kSweepStep_N_per_mm = 0.5;

robot::SpringGeometry spring_of(const robot::RobotParams& r, double stiffness_N_per_mm) {
  return {stiffness_N_per_mm * 1e3, r.spring_t_m, r.spring_a_m};
}

StaticsPoint point_at(const robot::SpringGeometry& g, double theta_deg, double arm_weight_N) {
  const double beta = robot::beta_from_theta_rad(g, deg2rad(theta_deg));
  StaticsPoint p;
  p.theta_deg = theta_deg;
  p.beta_deg = rad2deg(beta);
  p.spring_force_N = robot::spring_force_N(g, beta);
  p.spring_moment_Nmm = robot::spring_moment_Nm(g, beta) * 1e3;
  p.normal_force_N = robot::normal_force_N(g, beta, arm_weight_N);
  return p;
}

// Largest theta in (atan(t/a), 90 deg) with eq. (4)'s F_N above the weight. F_N diverges at the low
// end and tends to W_arm < W_total as the arm folds flat (theta -> 90 deg), so a crossing exists.
// A downward scan finds the last bracket (whatever the shape of F_N), bisection refines it.
double last_contact_theta_deg(const robot::SpringGeometry& g, double arm_weight_N, double total_weight_N) {
  const double lo_deg = rad2deg(std::atan2(g.t_m, g.a_m));
  const auto contact = [&](double theta_deg) {
    return robot::normal_force_N(g, robot::beta_from_theta_rad(g, deg2rad(theta_deg)), arm_weight_N) >
           total_weight_N;
  };
  double above = 90.0, below = 90.0 - kBracketStep_deg;  // no contact at `above` (limit), contact at `below`
  while (!contact(below)) {
    above = below;
    below -= kBracketStep_deg;
    if (below <= lo_deg) below = 0.5 * (lo_deg + above);  // F_N diverges near lo: contact comes
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (below + above);
    (contact(mid) ? below : above) = mid;
  }
  return below;
}

// Maximum of f(theta_deg) over [lo, hi] on a kScanStep_deg grid (ends included).
std::pair<double, double> max_over(double lo_deg, double hi_deg, const std::function<double(double)>& f) {
  const long n = std::lround(std::ceil((hi_deg - lo_deg) / kScanStep_deg));
  std::pair<double, double> best{-INFINITY, lo_deg};  // (value, theta)
  for (long i = 0; i <= n; ++i) {
    const double th = i == n ? hi_deg : lo_deg + i * kScanStep_deg;
    const double v = f(th);
    if (v > best.first) best = {v, th};
  }
  return best;
}

}  // namespace

StaticsReport compute_statics(const robot::RobotParams& r, std::optional<double> override_N_per_mm) {
  const double stiffness_N_per_mm = override_N_per_mm.value_or(r.spring_stiffness_N_per_m * 1e-3);
  if (!(std::isfinite(stiffness_N_per_mm) && stiffness_N_per_mm > 0.0))
    throw std::invalid_argument("compute_statics: stiffness must be a finite number > 0 N/mm");
  const robot::SpringGeometry g = spring_of(r, stiffness_N_per_mm);
  robot::validate(g);

  StaticsReport rep;
  rep.robot_name = r.name;
  rep.stiffness_N_per_mm = stiffness_N_per_mm;
  rep.stiffness_overridden = override_N_per_mm.has_value();
  rep.t_mm = g.t_m * 1e3;
  rep.a_mm = g.a_m * 1e3;
  rep.arm_theta_min_deg = rad2deg(r.theta_min_rad);
  rep.arm_theta_max_deg = rad2deg(r.theta_max_rad);
  rep.arm_weight_N = r.arm_mass_kg * sim::kGravity_mps2;
  rep.total_weight_N = (r.body_mass_kg + 3.0 * (r.arm_mass_kg + r.wheel_mass_kg)) * sim::kGravity_mps2;

  const double lo = rep.arm_theta_min_deg, hi = rep.arm_theta_max_deg;
  const long steps = std::lround(std::ceil((hi - lo) / kCurveStep_deg - 1e-9));
  for (long i = 0; i <= steps; ++i)
    rep.curve.push_back(point_at(g, i == steps ? hi : lo + i * kCurveStep_deg, rep.arm_weight_N));

  rep.theta_range_lo_deg = rad2deg(std::atan2(g.t_m, g.a_m));
  rep.theta_range_hi_deg = last_contact_theta_deg(g, rep.arm_weight_N, rep.total_weight_N);
  rep.weight_for_paper_theta_hi_N =
      point_at(spring_of(r, kPaperStatics.stiffness_N_per_mm), kPaperStatics.theta_hi_deg, rep.arm_weight_N)
          .normal_force_N;
  for (double k = kSweepFrom_N_per_mm; k <= kSweepTo_N_per_mm + 1e-9; k += kSweepStep_N_per_mm)
    rep.stiffness_sweep.push_back({k, last_contact_theta_deg(spring_of(r, k), rep.arm_weight_N, rep.total_weight_N)});

  const auto moment = max_over(lo, hi, [&](double th) { return point_at(g, th, 0.0).spring_moment_Nmm; });
  rep.max_spring_moment_Nmm = moment.first;
  rep.max_spring_moment_theta_deg = moment.second;
  rep.spring_moment_bound_Nmm = g.stiffness_N_per_m * (g.t_m + g.a_m - robot::rest_length_m(g)) * g.t_m * 1e3;
  const auto alt = max_over(lo, hi, [&](double th) {
    return point_at(g, th, 0.0).spring_force_N * g.a_m * std::cos(deg2rad(th)) * 1e3;
  });
  rep.alternative_max_moment_Nmm = alt.first;
  rep.alternative_max_moment_theta_deg = alt.second;

  rep.rescue_motor_capacity_Nmm =
      robot::max_output_torque_from_nominal_Nm(r.rescue_motor_nominal_torque_Nm, r.rescue_motor.gear_ratio, 1.0) * 1e3;
  rep.rescue_motor_efficiency = r.rescue_motor.gearbox_efficiency;
  rep.rescue_motor_capacity_with_efficiency_Nmm =
      robot::max_output_torque_from_nominal_Nm(r.rescue_motor_nominal_torque_Nm, r.rescue_motor.gear_ratio,
                                               r.rescue_motor.gearbox_efficiency) * 1e3;
  return rep;
}

namespace {

const char* kTestbedReading =
    "eq. (1)-(4) as printed (spring moment F t cos(theta)): they are the paper's stated model and "
    "follow from its stated geometry (OA = t, OB = a); the alternative reading is a guess at how "
    "the paper's ~2200 N mm arose, not a geometry the paper states";

}  // namespace

std::string statics_json(const StaticsReport& r) {
  nlohmann::ordered_json j;
  j["robot"] = r.robot_name;
  j["stiffness_N_per_mm"] = r.stiffness_N_per_mm;
  j["stiffness_overridden"] = r.stiffness_overridden;
  j["t_mm"] = r.t_mm;
  j["a_mm"] = r.a_mm;
  j["arm_range_deg"] = {r.arm_theta_min_deg, r.arm_theta_max_deg};
  j["arm_weight_N"] = r.arm_weight_N;
  j["total_weight_N"] = r.total_weight_N;
  j["curve"] = nlohmann::ordered_json::array();
  for (const auto& p : r.curve)
    j["curve"].push_back({{"theta_deg", p.theta_deg},
                          {"beta_deg", p.beta_deg},
                          {"spring_force_N", p.spring_force_N},
                          {"spring_moment_Nmm", p.spring_moment_Nmm},
                          {"normal_force_N", p.normal_force_N}});
  j["theta_range_deg"] = {r.theta_range_lo_deg, r.theta_range_hi_deg};
  j["weight_for_paper_theta_hi_N"] = r.weight_for_paper_theta_hi_N;
  j["max_spring_moment_Nmm"] = r.max_spring_moment_Nmm;
  j["max_spring_moment_theta_deg"] = r.max_spring_moment_theta_deg;
  j["spring_moment_bound_Nmm"] = r.spring_moment_bound_Nmm;
  j["rescue_motor_capacity_Nmm"] = r.rescue_motor_capacity_Nmm;
  j["rescue_motor_efficiency"] = r.rescue_motor_efficiency;
  j["rescue_motor_capacity_with_efficiency_Nmm"] = r.rescue_motor_capacity_with_efficiency_Nmm;
  j["stiffness_sweep"] = nlohmann::ordered_json::array();
  for (const auto& s : r.stiffness_sweep)
    j["stiffness_sweep"].push_back({{"stiffness_N_per_mm", s.stiffness_N_per_mm}, {"theta_max_deg", s.theta_max_deg}});
  j["alternative_reading"] = {{"description", "lever arm a instead of t in eq. (1): moment F a cos(theta)"},
                              {"max_spring_moment_Nmm", r.alternative_max_moment_Nmm},
                              {"theta_deg", r.alternative_max_moment_theta_deg},
                              {"used_by_testbed", false}};
  j["testbed_uses"] = kTestbedReading;
  j["paper"] = {{"stiffness_N_per_mm", kPaperStatics.stiffness_N_per_mm},
                {"theta_range_deg", {kPaperStatics.theta_lo_deg, kPaperStatics.theta_hi_deg}},
                {"required_moment_Nmm", kPaperStatics.required_moment_Nmm},
                {"rescue_motor_capacity_Nmm", kPaperStatics.rescue_capacity_Nmm}};
  return j.dump(2) + "\n";
}

std::string statics_table(const StaticsReport& r) {
  const PaperStatics& p = kPaperStatics;
  std::ostringstream o;
  o << format("Statics of one arm (paper Sec. III, eq. 1-5), robot '%s'\n", r.robot_name.c_str());
  o << format("  spring k = %g N/mm (%s), t = %g mm, a = %g mm; W_arm = %.3f N, W_total = %.3f N\n\n",
              r.stiffness_N_per_mm, r.stiffness_overridden ? "--stiffness" : "robot file", r.t_mm, r.a_mm,
              r.arm_weight_N, r.total_weight_N);
  o << "  theta    beta  spring force  spring moment    F_N  contact\n"
       "  [deg]   [deg]           [N]         [N mm]    [N]  (F_N > W_total)\n";
  for (const auto& c : r.curve)
    o << format("  %5.1f  %6.2f  %12.3f  %13.1f  %5.2f  %s\n", c.theta_deg, c.beta_deg, c.spring_force_N,
                c.spring_moment_Nmm, c.normal_force_N, c.normal_force_N > r.total_weight_N ? "yes" : "no");

  const auto line = [&](const std::string& label, const std::string& value, const std::string& paper) {
    std::string text = format("  %-56s %-16s %s", label.c_str(), value.c_str(), paper.c_str());
    o << text.erase(text.find_last_not_of(' ') + 1) << "\n";
  };
  const auto note = [&](const std::string& text) { o << "      " << text << "\n"; };
  o << "\n";
  line("", "the equations", "the paper");
  line(format("theta with F_N > W_total, eq. (5), k = %g N/mm", r.stiffness_N_per_mm),
       format("%.1f - %.1f deg", r.theta_range_lo_deg, r.theta_range_hi_deg),
       format("%g - %g deg at %g N/mm", p.theta_lo_deg, p.theta_hi_deg, p.stiffness_N_per_mm));
  note("lower end: not a contact limit; F_N grows without bound as the arm nears radial, theta ->");
  note(format("atan(t/a) = %.1f deg. The robot file's arm range (joint stops): %g - %g deg.", r.theta_range_lo_deg,
              r.arm_theta_min_deg, r.arm_theta_max_deg));
  note(format("upper end at the paper's %g deg (%g N/mm) if W_total were %.2f N (robot file: %.2f N)", p.theta_hi_deg,
              p.stiffness_N_per_mm, r.weight_for_paper_theta_hi_N, r.total_weight_N));
  line(format("max spring moment over %g - %g deg, eq. (1) as printed", r.arm_theta_min_deg, r.arm_theta_max_deg),
       format("%.1f N mm", r.max_spring_moment_Nmm), format("~%g N mm", p.required_moment_Nmm));
  note(format("at theta = %.2f deg; no arm angle exceeds k (t + a - L_rest) t = %.1f N mm",
              r.max_spring_moment_theta_deg, r.spring_moment_bound_Nmm));
  line("alternative reading: lever a for t, F a cos(theta)", format("%.1f N mm", r.alternative_max_moment_Nmm), "");
  note(format("at theta = %.2f deg; the reading closest to the paper's figure; not used",
              r.alternative_max_moment_theta_deg));
  line("rescue motor capacity: nominal torque x gear ratio", format("%.1f N mm", r.rescue_motor_capacity_Nmm),
       format("%g N mm", p.rescue_capacity_Nmm));
  line(format("  x gearbox efficiency %g (robot file, assumed)", r.rescue_motor_efficiency),
       format("%.1f N mm", r.rescue_motor_capacity_with_efficiency_Nmm), "");
  note(format("capacity / max spring moment: %.1f (nominal), %.1f (with efficiency)",
              r.rescue_motor_capacity_Nmm / r.max_spring_moment_Nmm,
              r.rescue_motor_capacity_with_efficiency_Nmm / r.max_spring_moment_Nmm));

  o << "\n  Fig. 4: largest theta with F_N > W_total\n  k [N/mm]  theta_max [deg]\n";
  for (const auto& s : r.stiffness_sweep) o << format("  %8.1f  %15.2f\n", s.stiffness_N_per_mm, s.theta_max_deg);
  o << "\n  The testbed uses " << kTestbedReading << ".\n";
  return o.str();
}

void write_statics_plots(const StaticsReport& r, const std::string& dir) {
  std::ostringstream curve, sweep;
  curve << "# theta_deg normal_force_N total_weight_N spring_moment_Nmm\n";
  for (const auto& c : r.curve)
    curve << c.theta_deg << ' ' << c.normal_force_N << ' ' << r.total_weight_N << ' ' << c.spring_moment_Nmm << '\n';
  sweep << "# stiffness_N_per_mm theta_max_deg\n";
  for (const auto& s : r.stiffness_sweep) sweep << s.stiffness_N_per_mm << ' ' << s.theta_max_deg << '\n';
  write_plot_file(dir, "statics_curve.dat", curve.str());
  write_plot_file(dir, "statics_fig4.dat", sweep.str());
  const std::string script = format(
      "set terminal pngcairo size 900,600\n"
      "set grid\n"
      "set autoscale xfix\n"
      "set output 'statics_normal_force.png'\n"
      "set title \"Wall-press force, eq. (4), k = %g N/mm\"\n"
      "set xlabel 'theta [deg]'\nset ylabel 'force [N]'\n"
      "plot 'statics_curve.dat' using 1:2 with linespoints title 'F_N', \\\n"
      "     '' using 1:3 with lines dashtype 2 title 'W_{total} (eq. 5)'\n"
      "set output 'statics_fig4.png'\n"
      "set autoscale x\n"
      "set title 'Fig. 4: largest theta with F_N > W_{total}'\n"
      "set xlabel 'spring stiffness k [N/mm]'\nset ylabel 'theta_{max} [deg]'\n"
      "plot 'statics_fig4.dat' using 1:2 with linespoints title 'from eq. (4)-(5)', \\\n"
      "     '-' using 1:2 with points pointtype 7 pointsize 2 title 'paper (%g N/mm: %g deg)'\n"
      "%g %g\ne\n",
      r.stiffness_N_per_mm, kPaperStatics.stiffness_N_per_mm, kPaperStatics.theta_hi_deg,
      kPaperStatics.stiffness_N_per_mm, kPaperStatics.theta_hi_deg);
  run_gnuplot(dir, "statics.gp", script, {"statics_normal_force.png", "statics_fig4.png"});
}

}  // namespace inpipe::analysis
