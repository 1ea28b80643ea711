#include "inpipe/control/odometry.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/error.hpp"

namespace inpipe::control {

namespace {

constexpr double kWheelAngle_rad[3] = {0.0, 2.0 * M_PI / 3.0, 4.0 * M_PI / 3.0};  // mu_i, eq. (20)

// r_c (omega_y sin mu_i - omega_z cos mu_i): how much faster than the axis wheel i's contact moves.
double rate_term_mps(double contact_radius_m, int wheel, double pitch_rate_rad_s, double yaw_rate_rad_s) {
  const double mu = kWheelAngle_rad[wheel];
  return contact_radius_m * (pitch_rate_rad_s * std::sin(mu) - yaw_rate_rad_s * std::cos(mu));
}

double median3(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

double quantize(double angle_rad, int counts_per_rev) {
  if (counts_per_rev <= 0) return angle_rad;
  const double count_rad = 2.0 * M_PI / counts_per_rev;
  return std::floor(angle_rad / count_rad) * count_rad;
}

}  // namespace

void validate(const OdometryParams& p) {
  check(p.wheel_radius_m > 0.0 && p.contact_radius_m > 0.0, "odometry: radii must be > 0");
  check(p.slip_speed_tolerance_mps >= 0.0 && p.quantum_tolerance_m >= 0.0 && p.relative_tolerance >= 0.0,
        "odometry: tolerances must be >= 0");
}

double combine_wheel_travel(OdometryCombine rule, const std::array<double, 3>& ds_m, double tolerance_m,
                            std::array<bool, 3>* used) {
  std::array<bool, 3> u{true, true, true};
  double result = 0.0;
  const double med = median3(ds_m[0], ds_m[1], ds_m[2]);
  switch (rule) {
    case OdometryCombine::mean:
      result = (ds_m[0] + ds_m[1] + ds_m[2]) / 3.0;
      break;
    case OdometryCombine::median: {
      // Mark only the wheel that is the median (the first one, if values tie).
      u = {false, false, false};
      for (int i = 0; i < 3; ++i) {
        if (ds_m[i] == med) {
          u[i] = true;
          break;
        }
      }
      result = med;
      break;
    }
    case OdometryCombine::reject_outlier: {
      double sum = 0.0;
      int n = 0;
      for (int i = 0; i < 3; ++i) {
        u[i] = std::abs(ds_m[i] - med) <= tolerance_m;  // the median itself always passes
        if (u[i]) {
          sum += ds_m[i];
          ++n;
        }
      }
      result = sum / n;
      break;
    }
  }
  if (used) *used = u;
  return result;
}

OdometryStep odometry_step(const OdometryParams& p, const OdometryState& state, const OdometryInput& in) {
  OdometryStep out{state, {}};
  OdometryState& s = out.state;
  if (!s.initialized) {
    s.initialized = true;
    s.t_prev_s = in.t_s;
    s.theta_prev_rad = in.encoder_angle_rad;
    s.v_mps = 0.0;
    out.output.s_est_m = s.s_m;
    out.output.v_est_mps = 0.0;
    return out;
  }
  const double dt_s = in.t_s - s.t_prev_s;
  check(dt_s > 0.0, "odometry: time must increase between steps");

  std::array<double, 3> ds{};
  for (int i = 0; i < 3; ++i) {
    const double rim_m = p.wheel_radius_m * (in.encoder_angle_rad[i] - s.theta_prev_rad[i]);
    ds[i] = rim_m - rate_term_mps(p.contact_radius_m, i, in.pitch_rate_rad_s, in.yaw_rate_rad_s) * dt_s;
  }
  const double med = median3(ds[0], ds[1], ds[2]);
  const double tol_m = p.slip_speed_tolerance_mps * dt_s + p.quantum_tolerance_m + p.relative_tolerance * std::abs(med);
  std::array<bool, 3> used{};
  double travel_m = 0.0;
  const int on_wall = !in.off_wall[0] + !in.off_wall[1] + !in.off_wall[2];
  check(on_wall > 0, "odometry: at least one wheel must be on the wall");
  if (on_wall < 3) {
    for (int i = 0; i < 3; ++i) {
      used[i] = !in.off_wall[i];
      if (used[i]) travel_m += ds[i] / on_wall;
    }
  } else {
    travel_m = combine_wheel_travel(p.combine, ds, tol_m, &used);
  }
  if (on_wall == 3 && p.combine == OdometryCombine::reject_outlier) {
    for (int i = 0; i < 3; ++i) {
      if (!used[i]) ++s.rejected_steps[i];
    }
  }

  s.s_m += travel_m;
  s.v_mps = travel_m / dt_s;
  s.t_prev_s = in.t_s;
  s.theta_prev_rad = in.encoder_angle_rad;
  out.output = {s.s_m, s.v_mps, ds, used};
  return out;
}

std::array<double, 3> encoder_readings(const EncoderModelParams& p, const EncoderModelState& state, Rng& rng) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) {
    const double noise = p.noise_stddev_rad > 0.0 ? rng.normal(0.0, p.noise_stddev_rad) : 0.0;
    r[i] = quantize(state.true_angle_rad[i] + noise, p.counts_per_rev);
  }
  return r;
}

EncoderModelStep encoder_step(const EncoderModelParams& p, const EncoderModelState& state,
                              const EncoderModelInput& in, Rng& rng) {
  check(p.wheel_radius_m > 0.0, "encoder model: wheel radius must be > 0");
  EncoderModelStep out{state, {}};
  for (int i = 0; i < 3; ++i) {
    const double contact_travel_m =
        in.axis_travel_m + rate_term_mps(p.contact_radius_m, i, in.pitch_rate_rad_s, in.yaw_rate_rad_s) * in.dt_s;
    out.state.true_angle_rad[i] += contact_travel_m / p.wheel_radius_m * (1.0 + in.slip_ratio[i]);
  }
  out.reading_rad = encoder_readings(p, out.state, rng);
  return out;
}

}  // namespace inpipe::control
