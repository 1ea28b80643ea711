#include "inpipe/sim/wall_gaps.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <optional>

#include "inpipe/network/network.hpp"

namespace inpipe::sim {

namespace {
Eigen::Vector2d wheel_direction(const Assets& a, int i, double roll_rad) {
  const double angle = a.multibody.arms[i].mu_rad + roll_rad;
  return {std::cos(angle), std::sin(angle)};
}
}  // namespace

Eigen::Vector2d body_offset_from_arms(const Assets& a, const std::array<double, 3>& beta_rad, double roll_rad) {
  std::array<Eigen::Vector2d, 3> c;  // wheel centres from the body's axis
  for (int i = 0; i < 3; ++i)
    c[i] = (a.rescue.arm.pivot_radius_m + a.rescue.arm.arm_length_m * std::sin(beta_rad[i])) *
           wheel_direction(a, i, roll_rad);
  // |o + c_i| equal for all i: 2 (c_i - c_0) . o = |c_0|^2 - |c_i|^2, i = 1, 2.
  Eigen::Matrix2d M;
  M.row(0) = 2.0 * (c[1] - c[0]).transpose();
  M.row(1) = 2.0 * (c[2] - c[0]).transpose();
  const Eigen::Vector2d rhs(c[0].squaredNorm() - c[1].squaredNorm(), c[0].squaredNorm() - c[2].squaredNorm());
  return M.partialPivLu().solve(rhs);
}

std::array<control::WheelClearance, 3> wall_gaps_ahead(const Assets& a, double s_est_m, double roll_rad,
                                                       const Eigen::Vector2d& body_offset_P) {
  std::array<control::WheelClearance, 3> gaps{};
  const std::optional<network::Junction> n = a.route.next_junction(s_est_m);
  if (!n || n->kind != network::SegmentKind::tee || !n->choice || *n->choice != network::TeeChoice::run) return gaps;
  const double opening_angle = std::atan2(n->opening_toward_P.z(), n->opening_toward_P.y());
  const double r_w = a.multibody.wheel_radius_m;
  const double u_wheel = s_est_m - 0.5 * (n->s_begin_m + n->s_end_m);  // from the tee's centre
  const double rc = n->radius_begin_m - r_w;                           // circle of the wheel centres
  const Eigen::Vector2d& o = body_offset_P;
  for (int i = 0; i < 3; ++i) {
    // The ray o + t u (t > 0) meets |p| = rc where t^2 + 2 (o . u) t + |o|^2 - rc^2 = 0.
    const Eigen::Vector2d u = wheel_direction(a, i, roll_rad);
    const double b = o.dot(u), disc = b * b - (o.squaredNorm() - rc * rc);
    if (disc <= 0.0) continue;  // the body's axis outside the circle: no estimate
    const Eigen::Vector2d p = o + (-b + std::sqrt(disc)) * u;
    const std::optional<network::AxialInterval> gap = network::tee_opening_on_run_line(
        n->radius_begin_m, n->branch_radius_m, n->angle_rad, std::atan2(p.y(), p.x()) - opening_angle);
    if (!gap || gap->end_m - gap->begin_m < 2.0 * r_w) continue;
    const double distance = gap->begin_m - u_wheel;
    if (distance > a.spec.rescue.horizon_m || u_wheel > gap->end_m + r_w) continue;
    gaps[i].obstacle_ahead = true;
    gaps[i].wall_gap = true;
    gaps[i].distance_m = distance;
  }
  return gaps;
}

}  // namespace inpipe::sim
