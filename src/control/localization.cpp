#include "inpipe/control/localization.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "inpipe/core/error.hpp"
#include "wheel_contacts.hpp"

namespace inpipe::control {

namespace {

constexpr double kMaxSlipFraction = 0.5;

// Whether [lo, hi] overlaps a feature that changes the route's direction.
bool window_meets_turn(const RouteMap& route, double lo_m, double hi_m) {
  for (const RouteFeature& f : route.features())
    if (f.changes_direction && f.s_end_m >= lo_m && f.s_begin_m <= hi_m) return true;
  return false;
}

// The direction-changing feature nearest to s (distance 0 inside it), -1 if none.
int nearest_turn(const RouteMap& route, double s_m) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  const std::vector<RouteFeature>& fs = route.features();
  for (size_t i = 0; i < fs.size(); ++i) {
    if (!fs[i].changes_direction) continue;
    const double d = std::max({fs[i].s_begin_m - s_m, s_m - fs[i].s_end_m, 0.0});
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

void validate(const LocalizationParams& p) {
  check(p.wheel_radius_m > 0.0 && p.contact_radius_m > 0.0, "localization: radii must be > 0");
  check(p.odometry_walk_m2_per_m >= 0.0 && p.slip_fraction_sigma0 >= 0.0 && p.slip_fraction_walk_per_m >= 0.0 &&
            p.imu_speed_walk_m2_per_s >= 0.0,
        "localization: noise densities must be >= 0");
  check(p.attitude_deviation_sigma_rad > 0.0 && p.map_update_spacing_m > 0.0 && p.attitude_gate_rad > 0.0,
        "localization: the deviation sigma, update spacing and gate must be > 0");
  check(p.window_sigmas > 0.0 && p.grid_points >= 3 && p.speed_time_constant_s > 0.0,
        "localization: window_sigmas > 0, grid_points >= 3, speed time constant > 0");
}

LocalizationState initial_localization(const LocalizationParams& p, double s0_m, double sigma_s0_m) {
  LocalizationState st;
  st.x = Eigen::Vector2d(s0_m, 0.0);
  st.P = Eigen::Matrix2d::Zero();
  st.P(0, 0) = sigma_s0_m * sigma_s0_m;
  st.P(1, 1) = p.slip_fraction_sigma0 * p.slip_fraction_sigma0;
  return st;
}

std::optional<ArcLengthPosterior> attitude_posterior(const LocalizationParams& p, const RouteMap& route,
                                                     double s_m, double var_m2, const Eigen::Vector3d& u_W,
                                                     bool* unexplained) {
  if (unexplained) *unexplained = false;
  const double sigma = std::sqrt(std::max(var_m2, 0.0));
  if (sigma < 1e-6) return std::nullopt;  // the prior already pins s far below the map's resolution
  const double lo = std::max(0.0, s_m - p.window_sigmas * sigma);
  const double hi = std::min(route.length_m(), s_m + p.window_sigmas * sigma);
  if (!(hi > lo)) return std::nullopt;
  const int n = p.grid_points;
  const double h = (hi - lo) / (n - 1);

  // Angle between the body axis and the tangent at each grid point.
  std::vector<double> sj(n), alpha(n);
  double a_min = std::numeric_limits<double>::infinity(), a_max = 0.0;
  for (int j = 0; j < n; ++j) {
    sj[j] = lo + h * j;
    const Eigen::Vector3d t = route.R_WP(sj[j]).col(0);
    alpha[j] = std::atan2(u_W.cross(t).norm(), u_W.dot(t));
    a_min = std::min(a_min, alpha[j]);
    a_max = std::max(a_max, alpha[j]);
  }
  if (a_min > p.attitude_gate_rad) {
    if (unexplained) *unexplained = true;
    return std::nullopt;
  }
  if (a_max - a_min < 1e-12) return std::nullopt;  // the same tangent everywhere: no information

  // Moments of the prior alone and of prior x likelihood on the same grid; their difference and
  // ratio carry the update, so a flat likelihood changes nothing whatever the grid.
  const double sd2 = p.attitude_deviation_sigma_rad * p.attitude_deviation_sigma_rad;
  std::vector<double> lp(n), lq(n);
  double lp_max = -std::numeric_limits<double>::infinity(), lq_max = lp_max;
  for (int j = 0; j < n; ++j) {
    lp[j] = -0.5 * (sj[j] - s_m) * (sj[j] - s_m) / var_m2;
    lq[j] = lp[j] - 0.5 * alpha[j] * alpha[j] / sd2;
    lp_max = std::max(lp_max, lp[j]);
    lq_max = std::max(lq_max, lq[j]);
  }
  const auto moments = [&](const std::vector<double>& l, double l_max, double* mean, double* var) {
    double w_sum = 0.0, m = 0.0;
    for (int j = 0; j < n; ++j) {
      const double w = std::exp(l[j] - l_max);
      w_sum += w;
      m += w * sj[j];
    }
    m /= w_sum;
    double v = 0.0;
    for (int j = 0; j < n; ++j) v += std::exp(l[j] - l_max) * (sj[j] - m) * (sj[j] - m);
    *mean = m;
    *var = v / w_sum;
  };
  double m0 = 0.0, v0 = 0.0, m1 = 0.0, v1 = 0.0;
  moments(lp, lp_max, &m0, &v0);
  moments(lq, lq_max, &m1, &v1);
  if (!(v0 > 0.0)) return std::nullopt;
  return ArcLengthPosterior{s_m + (m1 - m0), var_m2 * (v1 / v0)};
}

LocalizationStep localization_step(const LocalizationParams& p, const LocalizationState& state,
                                   const LocalizationInput& in, const RouteMap& route) {
  LocalizationStep out{state, {}};
  LocalizationState& st = out.state;
  LocalizationOutput& o = out.output;
  const auto finish = [&]() {
    o.s_est_m = st.x(0);
    o.sigma_s_m = std::sqrt(std::max(st.P(0, 0), 0.0));
    o.slip_fraction = st.x(1);
    o.sigma_slip_fraction = std::sqrt(std::max(st.P(1, 1), 0.0));
    o.v_est_mps = st.v_mps;
    return out;
  };
  if (!st.initialized) {
    st.initialized = true;
    st.t_prev_s = in.t_s;
    st.theta_prev_rad = in.encoder_angle_rad;
    return finish();
  }
  const double dt = in.t_s - st.t_prev_s;
  check(dt > 0.0, "localization: time must increase between steps");

  // Prediction: the trusted wheels' travel, or the IMU's speed when there is none.
  double ds_w = 0.0;
  int used = 0;
  for (int i = 0; i < 3; ++i) {
    o.wheels_used[i] = in.wheel_trusted[i];
    if (!in.wheel_trusted[i]) continue;
    ds_w += p.wheel_radius_m * (in.encoder_angle_rad[i] - st.theta_prev_rad[i]) -
            detail::contact_rate_term_mps(detail::contact_yz_m(in.contact_yz_m, p.contact_radius_m, i), in.w_B_rad_s) * dt;
    ++used;
  }
  st.t_prev_s = in.t_s;
  st.theta_prev_rad = in.encoder_angle_rad;
  double ds = 0.0;
  if (used > 0) {
    ds_w /= used;
    const double scale = 1.0 + st.x(1);
    ds = ds_w / scale;
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    F(0, 1) = -ds_w / (scale * scale);
    st.P = F * st.P * F.transpose();
  } else {
    ds = in.body_speed_mps * dt;
    st.P(0, 0) += p.imu_speed_walk_m2_per_s * dt;
    ++st.imu_steps;
    o.imu_only = true;
  }
  st.x(0) = std::clamp(st.x(0) + ds, 0.0, route.length_m());
  st.v_mps += (ds / dt - st.v_mps) * dt / (p.speed_time_constant_s + dt);
  // The random walks grow with the distance driven, measured by the smoothed speed: the readings'
  // jitter of a robot at rest (|ds| of a count back and forth) is not travel.
  if (used > 0) {
    const double travel_m = std::abs(st.v_mps) * dt;
    st.P(0, 0) += p.odometry_walk_m2_per_m * travel_m;
    st.P(1, 1) += p.slip_fraction_walk_per_m * travel_m;
  }
  // Net travel since the last update: standing (or rocking) in a bend repeats one attitude, which
  // must not count as new measurements.
  st.travel_since_update_m += ds;

  // Map update where the route turns.
  if (p.map_update && std::abs(st.travel_since_update_m) >= p.map_update_spacing_m) {
    st.travel_since_update_m = 0.0;
    const double sigma = std::sqrt(std::max(st.P(0, 0), 0.0));
    const double s = st.x(0);
    if (window_meets_turn(route, s - p.window_sigmas * sigma, s + p.window_sigmas * sigma)) {
      bool unexplained = false;
      const std::optional<ArcLengthPosterior> post =
          attitude_posterior(p, route, s, st.P(0, 0), in.R_WB.col(0).normalized(), &unexplained);
      if (unexplained) {
        o.attitude_unexplained = true;
        ++st.unexplained;
      }
      if (post) {
        // k follows s through their covariance: E[k | s] is linear under the Gaussian prior.
        const double beta = st.P(1, 0) / st.P(0, 0);
        MapCorrection c;
        c.t_s = in.t_s;
        c.s_before_m = s;
        c.sigma_before_m = sigma;
        // Slip fractions beyond +-0.5 are gross slip, the slip detector's business: k stays within.
        st.x(1) = std::clamp(st.x(1) + beta * (post->mean_m - s), -kMaxSlipFraction, kMaxSlipFraction);
        st.P(1, 1) -= beta * beta * (st.P(0, 0) - post->var_m2);
        st.P(1, 0) = st.P(0, 1) = beta * post->var_m2;
        st.P(0, 0) = post->var_m2;
        st.x(0) = std::clamp(post->mean_m, 0.0, route.length_m());
        c.s_after_m = st.x(0);
        c.sigma_after_m = std::sqrt(post->var_m2);
        c.feature = nearest_turn(route, st.x(0));
        o.correction = c;
        ++st.map_updates;
      }
    }
  }
  return finish();
}

}  // namespace inpipe::control
