#include "inpipe/control/slip_detector.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/error.hpp"
#include "wheel_contacts.hpp"

namespace inpipe::control {

namespace {

// First-order low-pass, backward Euler: exact for a constant input, stable for any dt.
double lowpass(double prev, double x, double dt_s, double tau_s) { return prev + (x - prev) * dt_s / (tau_s + dt_s); }

// The wheel that can be slipping least (see the header), among the candidates; -1 if none.
int reference_wheel(const std::array<bool, 3>& candidate, const std::array<double, 3>& w_mps,
                    const std::array<double, 3>& torque_Nm) {
  bool all_drive = true, all_brake = true, any = false;
  for (int i = 0; i < 3; ++i) {
    if (!candidate[i]) continue;
    any = true;
    all_drive = all_drive && torque_Nm[i] >= 0.0;
    all_brake = all_brake && torque_Nm[i] < 0.0;
  }
  if (!any) return -1;
  int best = -1;
  for (int i = 0; i < 3; ++i) {
    if (!candidate[i]) continue;
    if (best < 0) {
      best = i;
    } else if (all_drive) {
      if (w_mps[i] < w_mps[best]) best = i;
    } else if (all_brake) {
      if (w_mps[i] > w_mps[best]) best = i;
    } else if (std::abs(torque_Nm[i]) < std::abs(torque_Nm[best])) {
      best = i;  // mixed signs: the wheel carrying the least traction
    }
  }
  return best;
}

// A wheel's slip is over: its timers stop and its slow low-pass, which still remembers the slip,
// restarts from the fast one.
void forget_slip(SlipState& s, int i) {
  s.slipping[i] = false;
  s.over_since_s[i] = s.clear_since_s[i] = s.slip_started_s[i] = kSlipNoTime_s;
  s.w_slow1_mps[i] = s.w_slow_mps[i] = s.w_fast_mps[i];
  s.creeping[i] = false;
}

// Rim speeds less the rate term, through their low-passes; the IMU's prediction of the body speed
// through the same ones.
void update_speeds(const SlipParams& p, SlipState& s, const SlipInput& in, double dt) {
  for (int i = 0; i < 3; ++i) {
    const double u = p.wheel_radius_m * (in.encoder_angle_rad[i] - s.theta_prev_rad[i]) / dt -
                     detail::contact_rate_term_mps(detail::contact_yz_m(in.contact_yz_m, p.contact_radius_m, i), in.w_B_rad_s);
    s.w_fast_mps[i] = lowpass(s.w_fast_mps[i], u, dt, p.wheel_speed_fast_s);
    s.w_slow1_mps[i] = lowpass(s.w_slow1_mps[i], u, dt, 0.5 * p.wheel_speed_slow_s);
    s.w_slow_mps[i] = lowpass(s.w_slow_mps[i], s.w_slow1_mps[i], dt, 0.5 * p.wheel_speed_slow_s);
  }
  s.t_prev_s = in.t_s;
  s.theta_prev_rad = in.encoder_angle_rad;
  s.v_body_mps += (forward_acceleration_mps2(in.f_B_mps2, in.R_WB, p.gravity_W) - s.accel_bias_mps2) * dt;
  s.v_body_fast_mps = lowpass(s.v_body_fast_mps, s.v_body_mps, dt, p.wheel_speed_fast_s);
  s.v_body_slow1_mps = lowpass(s.v_body_slow1_mps, s.v_body_mps, dt, 0.5 * p.wheel_speed_slow_s);
  s.v_body_slow_mps = lowpass(s.v_body_slow_mps, s.v_body_slow1_mps, dt, 0.5 * p.wheel_speed_slow_s);
}

// Gross excess per wheel and the slipping state machine (events on its rising edges). Returns which
// wheels are over the gross gate this step.
std::array<bool, 3> update_slips(const SlipParams& p, SlipState& s, SlipOutput& o, const SlipInput& in) {
  const double t = in.t_s;
  const double gate_slip = p.slip_speed_mps + p.slip_relative * std::abs(s.v_body_fast_mps);
  std::array<bool, 3> gross{};
  for (int i = 0; i < 3; ++i) {
    o.excess_mps[i] = s.w_fast_mps[i] - s.v_body_fast_mps;
    if (in.off_wall[i]) {
      s.slipping[i] = false;
      s.over_since_s[i] = s.clear_since_s[i] = s.slip_started_s[i] = kSlipNoTime_s;
      continue;
    }
    gross[i] = std::abs(o.excess_mps[i]) > gate_slip;
    if (gross[i]) {
      if (std::isnan(s.over_since_s[i])) s.over_since_s[i] = t;
    } else {
      s.over_since_s[i] = kSlipNoTime_s;
    }
    if (!s.slipping[i]) {
      if (gross[i] && t - s.over_since_s[i] >= p.slip_hold_s) {
        s.slipping[i] = true;
        s.slip_started_s[i] = s.over_since_s[i];
        s.clear_since_s[i] = kSlipNoTime_s;
        o.events.push_back({SlipKind::spin, i, s.over_since_s[i], t, o.excess_mps[i], s.v_body_mps});
      }
    } else if (!gross[i]) {
      if (std::isnan(s.clear_since_s[i])) s.clear_since_s[i] = t;
      if (t - s.clear_since_s[i] >= p.release_hold_s) forget_slip(s, i);
    } else {
      s.clear_since_s[i] = kSlipNoTime_s;
    }
  }
  return gross;
}

// The complementary filter's anchor to the reference wheel, through the fast low-passes (the slow
// ones' lag would leave the loop no phase margin), with a bounded pull (Huber): beyond
// anchor_gate_mps the wheel is more likely starting to slip than the IMU wrong, and the bias is
// learnt only from agreeing speeds.
void anchor(const SlipParams& p, SlipState& s, int reference, double dt) {
  const double e = s.w_fast_mps[reference] - s.v_body_fast_mps;
  const double c = std::clamp(e, -p.anchor_gate_mps, p.anchor_gate_mps) * dt / p.body_speed_anchor_s;
  s.v_body_mps += c;
  s.v_body_fast_mps += c;
  s.v_body_slow1_mps += c;
  s.v_body_slow_mps += c;
  if (std::abs(e) <= p.anchor_gate_mps) s.accel_bias_mps2 -= c / p.accel_bias_time_s;
}

// Lock-in release: every wheel on the wall nearly stopped for release_hold_s while some slip is
// still flagged: the body is taken as stopped with them and the slips end.
void release_lock_in(const SlipParams& p, SlipState& s, const SlipInput& in) {
  int on_wall = 0, stopped = 0, slipping = 0;
  double stopped_sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (in.off_wall[i]) continue;
    ++on_wall;
    slipping += s.slipping[i];
    if (std::abs(s.w_fast_mps[i]) < p.slip_speed_mps) {
      ++stopped;
      stopped_sum += s.w_fast_mps[i];
    }
  }
  if (!(slipping > 0 && on_wall > 0 && stopped == on_wall)) {
    s.stopped_since_s = kSlipNoTime_s;
    return;
  }
  if (std::isnan(s.stopped_since_s)) s.stopped_since_s = in.t_s;
  if (in.t_s - s.stopped_since_s < p.release_hold_s) return;
  const double v = stopped_sum / on_wall;
  s.v_body_mps = s.v_body_fast_mps = s.v_body_slow1_mps = s.v_body_slow_mps = v;
  for (int i = 0; i < 3; ++i) forget_slip(s, i);
  s.stopped_since_s = kSlipNoTime_s;
}

// Stall: every wheel on the wall slipping, the body (nearly) still when it begins; an event at its
// start.
void update_stall(const SlipParams& p, SlipState& s, SlipOutput& o, const SlipInput& in) {
  int on_wall = 0, slipping = 0;
  for (int i = 0; i < 3; ++i) {
    if (in.off_wall[i]) continue;
    ++on_wall;
    slipping += s.slipping[i];
  }
  const bool all_slip = on_wall > 0 && slipping == on_wall;
  const bool stall = all_slip && (s.stalled || std::abs(s.v_body_fast_mps) < p.stall_body_speed_mps);
  if (stall && !s.stalled) {
    SlipEvent e{SlipKind::stall, -1, in.t_s, in.t_s, 0.0, s.v_body_mps};
    for (int i = 0; i < 3; ++i) {
      if (in.off_wall[i]) continue;
      e.t_start_s = std::min(e.t_start_s, s.slip_started_s[i]);
      if (std::abs(o.excess_mps[i]) > std::abs(e.excess_mps)) e.excess_mps = o.excess_mps[i];
    }
    o.events.push_back(e);
  }
  s.stalled = stall;
  o.stall = stall;
}

// Trust for the next step's readings: no gross excess, no slip, and not creeping against the
// reference wheel (which is trusted itself; without a reference no wheel is). Creep has a
// hysteresis: in beyond the gate, out below half of it.
void decide_trust(const SlipParams& p, SlipState& s, const std::array<bool, 3>& candidate, int reference) {
  s.trusted_next.fill(false);
  if (reference < 0) return;
  const double w_ref = s.w_slow_mps[reference];
  const double gate_trust = p.trust_speed_mps + p.trust_relative * std::abs(w_ref);
  for (int i = 0; i < 3; ++i) {
    const double d = std::abs(s.w_slow_mps[i] - w_ref);
    if (d > gate_trust) s.creeping[i] = true;
    if (d < 0.5 * gate_trust) s.creeping[i] = false;
    s.trusted_next[i] = candidate[i] && !s.creeping[i];
  }
}

}  // namespace

const char* to_string(SlipKind k) {
  switch (k) {
    case SlipKind::spin: return "spin";
    case SlipKind::stall: return "stall";
  }
  return "unknown";
}

void validate(const SlipParams& p) {
  check(p.wheel_radius_m > 0.0 && p.contact_radius_m > 0.0, "slip detector: radii must be > 0");
  check(p.wheel_speed_fast_s > 0.0 && p.wheel_speed_slow_s > 0.0 && p.body_speed_anchor_s > 0.0 &&
            p.accel_bias_time_s > 0.0,
        "slip detector: time constants must be > 0");
  check(p.anchor_gate_mps > 0.0, "slip detector: the anchor gate must be > 0");
  check(p.slip_speed_mps > 0.0 && p.slip_relative >= 0.0 && p.trust_speed_mps > 0.0 && p.trust_relative >= 0.0,
        "slip detector: gates must be > 0 (relative parts >= 0)");
  check(p.slip_hold_s >= 0.0 && p.release_hold_s >= 0.0 && p.stall_body_speed_mps >= 0.0,
        "slip detector: holds and the stall speed must be >= 0");
}

double forward_acceleration_mps2(const Eigen::Vector3d& f_B_mps2, const Eigen::Matrix3d& R_WB,
                                 const Eigen::Vector3d& gravity_W) {
  return f_B_mps2.x() + (R_WB.transpose() * gravity_W).x();
}

SlipStep slip_step(const SlipParams& p, const SlipState& state, const SlipInput& in) {
  SlipStep out{state, {}};
  SlipState& s = out.state;
  SlipOutput& o = out.output;
  if (!s.initialized) {
    s.initialized = true;
    s.t_prev_s = in.t_s;
    s.theta_prev_rad = in.encoder_angle_rad;
    s.v_body_fast_mps = s.v_body_slow1_mps = s.v_body_slow_mps = s.v_body_mps;
    s.w_fast_mps.fill(s.v_body_mps);
    s.w_slow1_mps.fill(s.v_body_mps);
    s.w_slow_mps.fill(s.v_body_mps);
    o.body_speed_mps = s.v_body_mps;
    o.wheel_speed_mps = s.w_fast_mps;
    for (int i = 0; i < 3; ++i) s.trusted_next[i] = o.trusted[i] = !in.off_wall[i];
    return out;
  }
  const double dt = in.t_s - s.t_prev_s;
  check(dt > 0.0, "slip detector: time must increase between steps");
  // This step's readings are used as decided on the speeds up to the last step (see the header).
  for (int i = 0; i < 3; ++i) o.trusted[i] = s.trusted_next[i] && !in.off_wall[i];

  update_speeds(p, s, in, dt);
  const std::array<bool, 3> gross = update_slips(p, s, o, in);

  // Anchor the IMU's speed to the wheel that can be slipping least.
  std::array<bool, 3> candidate{};
  for (int i = 0; i < 3; ++i) candidate[i] = !in.off_wall[i] && !gross[i] && !s.slipping[i];
  o.reference_wheel = reference_wheel(candidate, s.w_slow_mps, in.wheel_torque_Nm);
  if (o.reference_wheel >= 0) anchor(p, s, o.reference_wheel, dt);

  release_lock_in(p, s, in);
  update_stall(p, s, o, in);
  s.events += static_cast<int>(o.events.size());
  decide_trust(p, s, candidate, o.reference_wheel);

  o.wheel_speed_mps = s.w_fast_mps;
  o.body_speed_mps = s.v_body_mps;
  o.accel_bias_mps2 = s.accel_bias_mps2;
  o.slipping = s.slipping;
  return out;
}

}  // namespace inpipe::control
