#include "inpipe/sim/stance.hpp"

#include <cmath>
#include <sstream>

namespace inpipe::sim {

namespace {
Eigen::Vector3d radial_B(int arm) {
  const double mu = 2.0 * M_PI / 3.0 * arm;
  return Eigen::Vector3d(0.0, std::cos(mu), std::sin(mu));
}
double distance_from_axis(const Eigen::Vector3d& p_P) { return std::hypot(p_P.y(), p_P.z()); }
}  // namespace

Eigen::Vector3d pivot_B(const StanceGeometry& g, int arm) {
  return Eigen::Vector3d(g.pivot_axial_offset_m, 0.0, 0.0) + g.pivot_radius_m * radial_B(arm);
}

Eigen::Vector3d wheel_centre_B(const StanceGeometry& g, int arm, double beta) {
  return pivot_B(g, arm) + g.arm_length_m * (Eigen::Vector3d(-std::cos(beta), 0.0, 0.0) +
                                             std::sin(beta) * radial_B(arm));
}

Stance v_stance(const StanceGeometry& g) {
  Stance s;
  const double rc = g.pipe_radius_m - g.wheel_radius_m;  // wheel-centre circle
  const double a_low = g.pivot_radius_m + g.arm_length_m * std::sin(g.beta_min_rad);
  std::ostringstream why;
  // Lower wheel centre (a_low u - sag y) at distance rc, with u.y = -1/2:
  //   a_low^2 + a_low sag + sag^2 = rc^2.
  if (a_low > rc) {
    why << "the pipe is too small: folded onto their stop, the arms still reach "
        << (a_low + g.wheel_radius_m) * 1e3 << " mm from the axis, beyond the wall at "
        << g.pipe_radius_m * 1e3 << " mm";
    s.reason = why.str();
    return s;
  }
  s.sag_m = 0.5 * (-a_low + std::sqrt(4.0 * rc * rc - 3.0 * a_low * a_low));
  const double h_top = rc - g.pivot_radius_m + s.sag_m;
  const double h_max = g.arm_length_m * std::sin(g.beta_max_rad);
  if (h_top > h_max) {
    why << "the pipe is too large: with the lower arms on their fold stop the body sags "
        << s.sag_m * 1e3 << " mm and the upper wheel would need a reach of " << h_top * 1e3
        << " mm, more than the raised stop allows (" << h_max * 1e3 << " mm)";
    s.reason = why.str();
    return s;
  }
  // h_top >= h_min always holds here (h_top = rc - R_p + sag >= a_low - R_p + sag), so the upper
  // arm never needs to fold beyond its stop.
  s.feasible = true;
  s.beta_rad = {std::asin(h_top / g.arm_length_m), g.beta_min_rad, g.beta_min_rad};
  return s;
}

ArmSolution arm_touching_wall(const StanceGeometry& g, const Eigen::Isometry3d& X_PB, int arm) {
  const double rc = g.pipe_radius_m - g.wheel_radius_m;
  const auto gap = [&](double beta) {  // > 0: the wheel is short of the wall
    return rc - distance_from_axis(X_PB * wheel_centre_B(g, arm, beta));
  };
  ArmSolution out;
  double lo = g.beta_min_rad, hi = g.beta_max_rad;
  const double g_lo = gap(lo), g_hi = gap(hi);
  if (g_lo <= 0.0) {
    out.beta_rad = lo;
    out.touching = g_lo == 0.0;
    out.penetration_m = -g_lo;
    return out;
  }
  if (g_hi > 0.0) {
    out.beta_rad = hi;
    return out;
  }
  // Reach grows monotonically with beta below 90 deg: bisect.
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0.0 ? lo : hi) = mid;
  }
  out.beta_rad = lo;  // the side that is just short of the wall
  out.touching = true;
  return out;
}

}  // namespace inpipe::sim
