#include "inpipe/design/statics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/spring.hpp"

namespace inpipe::design {
namespace {

constexpr double kGravity_mps2 = 9.81;  // as sim's models take it

robot::SpringGeometry spring_of(const robot::RobotParams& r) {
  return {r.spring_stiffness_N_per_m, r.spring_t_m, r.spring_a_m};
}

}  // namespace

double pivot_radius_m(const robot::RobotParams& r, const std::string& module) {
  for (const robot::ArmModule& m : r.arm_modules)
    if (m.name == module) return m.pivot_radius_m;
  throw std::invalid_argument("design: robot " + r.name + " has no arm module " + module);
}

double beta_min_rad(const robot::RobotParams& r) { return robot::beta_from_theta_rad(spring_of(r), r.theta_max_rad); }
double beta_max_rad(const robot::RobotParams& r) { return robot::beta_from_theta_rad(spring_of(r), r.theta_min_rad); }

double wheel_reach_m(const robot::RobotParams& r, const std::string& module, double beta_rad) {
  return pivot_radius_m(r, module) + r.arm_length_m * std::sin(beta_rad) + r.wheel_radius_m;
}

double folded_reach_m(const robot::RobotParams& r, const std::string& module) {
  return wheel_reach_m(r, module, beta_min_rad(r));
}

BoreSpan v_stance_span(const robot::RobotParams& r, const std::string& module) {
  const double rp = pivot_radius_m(r, module);
  const double cf = rp + r.arm_length_m * std::sin(beta_min_rad(r));
  const double cmax = rp + r.arm_length_m * std::sin(beta_max_rad(r));
  const double q = cmax + 0.5 * cf;
  const double x_max = (q * q + 0.75 * cf * cf) / (2.0 * q);
  return {2.0 * (cf + r.wheel_radius_m), 2.0 * (x_max + r.wheel_radius_m)};
}

double v_stance_upper_beta_rad(const robot::RobotParams& r, const std::string& module, double diameter_m) {
  const BoreSpan span = v_stance_span(r, module);
  if (!(diameter_m >= span.min_diameter_m && diameter_m <= span.max_diameter_m))
    return std::numeric_limits<double>::quiet_NaN();
  const double rp = pivot_radius_m(r, module);
  const double cf = rp + r.arm_length_m * std::sin(beta_min_rad(r));
  const double x = 0.5 * diameter_m - r.wheel_radius_m;
  const double s = std::sqrt(std::max(0.0, x * x - 0.75 * cf * cf)) - 0.5 * cf;
  const double sin_beta = std::min(1.0, (x + s - rp) / r.arm_length_m);
  return std::asin(sin_beta);
}

double upper_wall_press_N(const robot::RobotParams& r, const std::string& module, double diameter_m) {
  const double beta = v_stance_upper_beta_rad(r, module, diameter_m);
  if (!std::isfinite(beta)) return std::numeric_limits<double>::quiet_NaN();
  return robot::normal_force_N(spring_of(r), beta, r.arm_mass_kg * kGravity_mps2);
}

double steady_wheel_torque_Nm(const robot::RobotParams& r, double ground_speed_mps) {
  const robot::QuadraticDrag d =
      robot::fit_drag_through_two_points(r.drag_speed1_mps, r.drag_force1_N, r.drag_speed2_mps, r.drag_force2_N);
  return robot::drag_against_flow_N(d, ground_speed_mps) * r.wheel_radius_m / 3.0;
}

double max_spring_moment_Nm(const robot::RobotParams& r) {
  const robot::SpringGeometry g = spring_of(r);
  const double lo = beta_min_rad(r), hi = beta_max_rad(r);
  const double step = 0.01 * M_PI / 180.0;
  double best_beta = lo, best = robot::spring_moment_Nm(g, lo);
  for (double b = lo + step; b < hi; b += step) {
    const double m = robot::spring_moment_Nm(g, b);
    if (m > best) best = m, best_beta = b;
  }
  if (robot::spring_moment_Nm(g, hi) > best) return robot::spring_moment_Nm(g, hi);
  // Golden section around the sampled maximum (the moment is smooth and has one peak there).
  double a = std::max(lo, best_beta - step), b = std::min(hi, best_beta + step);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 60; ++i) {
    const double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
    if (robot::spring_moment_Nm(g, x1) > robot::spring_moment_Nm(g, x2)) b = x2;
    else a = x1;
  }
  return std::max(best, robot::spring_moment_Nm(g, 0.5 * (a + b)));
}

double total_mass_kg(const robot::RobotParams& r) { return r.body_mass_kg + 3.0 * (r.arm_mass_kg + r.wheel_mass_kg); }

}  // namespace inpipe::design
