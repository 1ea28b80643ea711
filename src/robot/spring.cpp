#include "inpipe/robot/spring.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace inpipe::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_beta(double beta_rad, double hi, const char* fn) {
  if (!(beta_rad >= 0.0 && beta_rad <= hi))
    throw std::invalid_argument(std::string(fn) + ": beta_rad = " + std::to_string(beta_rad) +
                                " is outside [0, " + std::to_string(hi) + "]");
}

}  // namespace

void validate(const SpringGeometry& g) {
  if (!(std::isfinite(g.stiffness_N_per_m) && g.stiffness_N_per_m > 0.0))
    throw std::invalid_argument("SpringGeometry: stiffness_N_per_m must be finite and > 0");
  if (!(std::isfinite(g.t_m) && std::isfinite(g.a_m) && g.t_m > 0.0 && g.t_m < g.a_m))
    throw std::invalid_argument("SpringGeometry: need finite 0 < t_m < a_m (rest length sqrt(a^2 - t^2))");
}

double spring_length_m(const SpringGeometry& g, double beta_rad) {
  validate(g);
  require_beta(beta_rad, kPi, "spring_length_m");
  const double du = g.t_m + g.a_m * std::cos(beta_rad);
  const double dw = g.a_m * std::sin(beta_rad);
  return std::sqrt(du * du + dw * dw);
}

double rest_length_m(const SpringGeometry& g) {
  validate(g);
  return std::sqrt(g.a_m * g.a_m - g.t_m * g.t_m);
}

double theta_rad(const SpringGeometry& g, double beta_rad) {
  require_beta(beta_rad, kPi, "theta_rad");
  return std::atan2(g.t_m + g.a_m * std::cos(beta_rad), g.a_m * std::sin(beta_rad));
}

double beta_from_theta_rad(const SpringGeometry& g, double theta) {
  validate(g);
  const double theta_min = std::atan2(g.t_m, g.a_m);  // theta at beta = pi/2
  // Allow a few ulps at the closed end so that theta_rad(pi/2) round-trips.
  if (!(theta >= theta_min * (1.0 - 1e-12) && theta < kPi / 2))
    throw std::invalid_argument("beta_from_theta_rad: theta_rad = " + std::to_string(theta) +
                                " is outside [atan(t/a), pi/2) = [" + std::to_string(theta_min) +
                                ", pi/2); no arm angle in (0, pi/2] gives it");
  const double beta = std::acos(-(g.t_m / g.a_m) * std::cos(theta)) - theta;
  return std::fmin(beta, kPi / 2);
}

double spring_force_N(const SpringGeometry& g, double beta_rad) {
  const double stretch_m = spring_length_m(g, beta_rad) - rest_length_m(g);
  return stretch_m > 0.0 ? g.stiffness_N_per_m * stretch_m : 0.0;
}

double spring_moment_Nm(const SpringGeometry& g, double beta_rad) {
  // F t cos(theta), with cos(theta) = a sin(beta) / L.
  const double L = spring_length_m(g, beta_rad);
  return spring_force_N(g, beta_rad) * g.t_m * (g.a_m * std::sin(beta_rad) / L);
}

double normal_force_N(const SpringGeometry& g, double beta_rad, double arm_weight_N) {
  require_beta(beta_rad, kPi / 2, "normal_force_N");
  const double lever_m = g.a_m * std::cos(beta_rad);
  if (!(lever_m > 1e-12 * g.a_m))
    throw std::invalid_argument("normal_force_N: eq. (4) diverges at beta = pi/2 (a cos beta = 0)");
  return spring_moment_Nm(g, beta_rad) / lever_m + arm_weight_N;
}

double press_force_slope_N_per_m(const SpringGeometry& g, double beta_rad) {
  require_beta(beta_rad, kPi / 2, "press_force_slope_N_per_m");
  const double c = std::cos(beta_rad), s = std::sin(beta_rad);
  if (!(c > 1e-12) || !(s > 0.0))
    throw std::invalid_argument("press_force_slope_N_per_m: beta_rad must be in (0, pi/2)");
  const double L = spring_length_m(g, beta_rad);
  const double L0 = rest_length_m(g);
  const double k = g.stiffness_N_per_m, t = g.t_m, a = g.a_m;
  if (L <= L0) return 0.0;  // slack: cannot happen for beta in (0, pi/2), kept for safety
  const double dFN_dbeta = k * t * ((1.0 - L0 / L) / (c * c) - a * t * L0 * s * (s / c) / (L * L * L));
  return dFN_dbeta / (a * c);
}

}  // namespace inpipe::robot
