#include "inpipe/robot/winch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inpipe::robot {

void validate(const WinchGeometry& g) {
  const double v[] = {g.anchor_from_pivot_m, g.anchor_dorsal_offset_m, g.spool_u_m, g.spool_w_m,
                      g.spool_radius_m};
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("WinchGeometry: all fields must be finite");
  if (!(g.anchor_from_pivot_m > 0.0))
    throw std::invalid_argument("WinchGeometry: anchor_from_pivot_m must be > 0");
  if (!(g.spool_radius_m > 0.0)) throw std::invalid_argument("WinchGeometry: spool_radius_m must be > 0");
}

Eigen::Vector2d anchor_point(const WinchGeometry& g, double beta_rad) {
  if (!std::isfinite(beta_rad)) throw std::invalid_argument("anchor_point: beta_rad must be finite");
  const double c = std::cos(beta_rad), s = std::sin(beta_rad);
  const Eigen::Vector2d e(-c, s);   // along the arm
  const Eigen::Vector2d n(-s, -c);  // dorsal, toward the body side
  return g.anchor_from_pivot_m * e + g.anchor_dorsal_offset_m * n;
}

namespace {
Eigen::Vector2d spool_point(const WinchGeometry& g) { return {g.spool_u_m, g.spool_w_m}; }
}  // namespace

double string_length_m(const WinchGeometry& g, double beta_rad) {
  return (anchor_point(g, beta_rad) - spool_point(g)).norm();
}

double string_moment_arm_m(const WinchGeometry& g, double beta_rad) {
  const Eigen::Vector2d P = anchor_point(g, beta_rad);
  const Eigen::Vector2d d = spool_point(g) - P;
  const double len = d.norm();
  if (!(len > 0.0)) throw std::invalid_argument("string_moment_arm_m: anchor coincides with the spool exit");
  return (P.x() * d.y() - P.y() * d.x()) / len;
}

double winch_joint_torque_Nm(const WinchGeometry& g, double tension_N, double beta_rad) {
  if (!(tension_N >= 0.0)) throw std::invalid_argument("winch_joint_torque_Nm: a string cannot push (T < 0)");
  return -tension_N * string_moment_arm_m(g, beta_rad);
}

RescueWinch::RescueWinch(const RescueWinchParams& params, double initial_free_length_m) : params_(params) {
  validate(params_.motor);
  validate(params_.geometry);
  if (!(std::isfinite(params_.string_stiffness_N_per_m) && params_.string_stiffness_N_per_m > 0.0))
    throw std::invalid_argument("RescueWinchParams: string_stiffness_N_per_m must be finite and > 0");
  if (!(std::isfinite(params_.string_damping_N_s_per_m) && params_.string_damping_N_s_per_m >= 0.0))
    throw std::invalid_argument("RescueWinchParams: string_damping_N_s_per_m must be finite and >= 0");
  if (!(std::isfinite(initial_free_length_m) && initial_free_length_m >= 0.0))
    throw std::invalid_argument("RescueWinch: initial_free_length_m must be finite and >= 0");
  state_.free_length_m = initial_free_length_m;
  state_.target_free_length_m = initial_free_length_m;
}

void RescueWinch::command_free_length_m(double target) {
  if (!(std::isfinite(target) && target >= 0.0))
    throw std::invalid_argument("RescueWinch::command_free_length_m: target must be finite and >= 0");
  state_.target_free_length_m = target;
  tension_mode_ = false;
}

void RescueWinch::command_tension_N(double tension_N) {
  if (!(std::isfinite(tension_N) && tension_N >= 0.0))
    throw std::invalid_argument("RescueWinch::command_tension_N: tension must be finite and >= 0");
  tension_mode_ = true;
  tension_target_N_ = tension_N;
}

void RescueWinch::command_arm_angle_rad(double beta_target_rad) {
  command_free_length_m(string_length_m(params_.geometry, beta_target_rad));
}

double RescueWinch::joint_torque_Nm(double tension_N, double beta_rad) const {
  return winch_joint_torque_Nm(params_.geometry, tension_N, beta_rad);
}

double RescueWinch::step(double dt_s, double beta_rad, double beta_rate_rad_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) throw std::invalid_argument("RescueWinch::step: dt_s must be > 0");
  if (!std::isfinite(beta_rate_rad_s)) throw std::invalid_argument("RescueWinch::step: beta_rate must be finite");
  const WinchGeometry& g = params_.geometry;
  const GearMotorParams& m = params_.motor;
  const double r = g.spool_radius_m;
  const double k = params_.string_stiffness_N_per_m;
  const double c = params_.string_damping_N_s_per_m;
  const double w0 = m.no_load_speed_rad_s;

  const double L_geo = string_length_m(g, beta_rad);
  const double L_geo_rate = string_moment_arm_m(g, beta_rad) * beta_rate_rad_s;
  const double L_free0 = state_.free_length_m;

  // Spool speed w (+ = winding in) sets the free length at the end of the step: L_free0 - w r dt.
  // Linear tension law in w while taut: A0 + B w.
  const double A0 = k * (L_geo - L_free0) + c * L_geo_rate;
  const double B = k * r * dt_s + c * r;
  auto taut_at = [&](double w) { return L_geo > L_free0 - w * r * dt_s; };
  auto tension_at = [&](double w) { return taut_at(w) ? std::max(0.0, A0 + B * w) : 0.0; };
  // Largest tension the motor can hold at spool speed w (winding sense).
  auto limit_at = [&](double w) { return available_torque_Nm(m, w, +1.0) / r; };

  // Dead-beat command, limited to the no-load speed. Position mode: the free length at the end of
  // the step is the target. Tension mode: the taut tension law A0 + B w equals the target; when that
  // speed would leave the string slack (a zero target, or the damping term alone exceeding it), the
  // spool goes to the length where the string is just taut.
  double w_cmd;
  if (tension_mode_) {
    double w_t = (tension_target_N_ - A0) / B;
    if (!taut_at(w_t)) w_t = (L_free0 - L_geo) / (r * dt_s);
    w_cmd = std::clamp(w_t, -w0, w0);
    state_.target_free_length_m = std::max(0.0, L_free0 - w_cmd * r * dt_s);
  } else {
    w_cmd = std::clamp((L_free0 - state_.target_free_length_m) / (r * dt_s), -w0, w0);
  }

  double w = w_cmd;
  double T = tension_at(w_cmd);
  bool limited = false;
  if (T > limit_at(w_cmd)) {
    // tension_at - limit_at is non-decreasing in w: find where it crosses zero (below w_cmd).
    limited = true;
    const double S = m.stall_torque_Nm / r;
    double w_star;
    if (A0 >= S) w_star = (S - A0) / B;        // back-driven (w <= 0): braking limit is the stall torque
    else w_star = (S - A0) / (B + S / w0);     // slowed winding, 0 < w < w0
    if (!taut_at(w_star)) {
      // The crossing lies in the jump where the string just becomes taut: the spool stops at the
      // taut length and the (damping) tension is capped at the motor's limit there.
      w_star = (L_free0 - L_geo) / (r * dt_s);
    }
    w = w_star;
    T = std::min(limit_at(w), std::max(0.0, A0 + B * w));
  }

  state_.free_length_m = std::max(0.0, L_free0 - w * r * dt_s);
  state_.geometric_length_m = L_geo;
  state_.tension_N = T;
  state_.slack = !(L_geo > state_.free_length_m);
  state_.torque_limited = limited;
  state_.spool_speed_rad_s = w;
  state_.spool_angle_rad += w * dt_s;
  state_.motor_torque_Nm = T * r;
  state_.motor_current_A = winding_current_A(m, state_.motor_torque_Nm, w);
  return T;
}

}  // namespace inpipe::robot
