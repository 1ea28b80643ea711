// self_rescue: the rescue machine's step and, in predictive mode, its clearance look-ahead.
// The machine runs every control step once the robot drives (the settle phase is the stabilizer's
// own start-up). Its inputs are the sensed state of the step: the previous tick's wheel currents and
// string tensions, the arm angles (encoders), the noisy attitude and speed. The arc length is the
// one the controllers believe (sensors.localization), as for the phase machine.
#include <algorithm>
#include <cmath>
#include <limits>

#include "inpipe/sim/wall_gaps.hpp"
#include "phases.hpp"

namespace inpipe::sim {

namespace {

// The clearance query of wheel i: the track line from the wheel's wall point (radially outward
// from the wheel centre in the route's cross-section through it) along the route's axis there.
clearance::TrackProbe wheel_probe(const Assets& a, const physics::RobotState& x, int i, double s_hint_m) {
  const Eigen::Vector3d c_W = x.wheel_centre_W[i];
  const double s_w = a.route.nearest_s(c_W, s_hint_m, kSearchWindow_m);
  const Eigen::Isometry3d X_WP = a.route.frame_at(s_w);
  const Eigen::Vector3d c_P = X_WP.inverse() * c_W;
  Eigen::Vector3d radial_P(0.0, c_P.y(), c_P.z());
  radial_P.normalize();
  const double R = a.route.radius_at(s_w);
  clearance::TrackProbe p;
  p.contact_W = X_WP * (R * radial_P);
  p.ahead_W = X_WP.linear().col(0).normalized();
  p.inward_W = -(X_WP.linear() * radial_P).normalized();
  p.horizon_m = a.spec.rescue.horizon_m;
  p.track_half_width_m = a.spec.rescue.track_half_width_m;
  p.max_height_m = R;  // anything taller is outside the bore
  p.want_height_at_first = false;  // the rescue machine reads the distance and the tallest height only
  return p;
}

// A query is due every clearance_every_ticks once the robot has moved clearance_min_travel_m since
// the last one (the scene is static: standing or creeping, the answer barely changes), and at least
// every clearance_max_every_ticks (the body can tilt without travelling).
bool query_due(const RunRescue& r, const LookAhead& look, std::int64_t tick, double s_m) {
  return tick >= look.next_query_tick &&
         (look.last_query_tick < 0 || std::abs(s_m - look.query_s_m) >= r.clearance_min_travel_m ||
          tick - look.last_query_tick >= r.clearance_max_every_ticks);
}

// One round of queries: each wheel's track through the clearance scene, and the wall gaps of the
// pipe map.
void query(const Assets& a, RunState& st) {
  LookAhead& look = st.look;
  const double s_m = st.truth.s_m;
  for (int i = 0; i < 3; ++i) {
    const clearance::TrackClearance c =
        clearance::look_ahead(*a.clearance, wheel_probe(a, st.x, i, s_m), look.last_look[i], s_m - look.query_s_m);
    look.last_look[i] = c;
  }
  // The body's offset from the pipe's axis is estimated from the arm encoders while every wheel is
  // on the wall (the rescue idle), and held while the rescue moves an arm.
  if (!st.rescue_out.active && !st.rescue_out.balance_two_wheels)
    look.body_offset_P = body_offset_from_arms(a, st.x.beta_rad, st.believed.euler.roll_rad);
  look.last_gap = wall_gaps_ahead(a, st.believed.s_m, st.believed.euler.roll_rad, look.body_offset_P);
  look.query_s_m = s_m;
  look.last_query_tick = st.tick;
  ++st.result.clearance_queries;
  look.next_query_tick = st.tick + a.spec.rescue.clearance_every_ticks;
}

// The answers in use: the last query's, dead-reckoned by the distance driven since (clamped at 0:
// over it). A wall gap nearer than the nearest obstacle is reported instead (the machine acts on
// the nearest hazard of a wheel).
void dead_reckon(LookAhead& look, double s_m) {
  for (int i = 0; i < 3; ++i) {
    const clearance::TrackClearance& c = look.last_look[i];
    control::WheelClearance& now = look.now[i];
    now.obstacle_ahead = c.obstacle_ahead;
    now.distance_m = c.obstacle_ahead ? std::max(0.0, c.distance_m - (s_m - look.query_s_m))
                                      : std::numeric_limits<double>::infinity();
    now.height_m = c.obstacle_ahead ? c.height_m : 0.0;
    now.wall_gap = false;
    const double gap_m = look.last_gap[i].distance_m - (s_m - look.query_s_m);
    if (look.last_gap[i].obstacle_ahead && (!c.obstacle_ahead || gap_m < now.distance_m)) {
      now = look.last_gap[i];
      now.distance_m = std::max(0.0, gap_m);
    }
  }
}

control::RescueInput rescue_input(const Assets& a, const RunState& st) {
  control::RescueInput in;
  in.t_s = static_cast<double>(st.tick) * a.dt_s;
  in.s_est_m = st.believed.s_m;
  in.v_est_mps = st.obs.forward_speed_mps;
  in.speed_reference_mps = st.planned_mps;
  in.pitch_rad = st.obs.pitch_rad;
  in.yaw_rad = st.obs.yaw_rad;
  in.pitch_rate_rad_s = st.obs.pitch_rate_rad_s;
  in.yaw_rate_rad_s = st.obs.yaw_rate_rad_s;
  in.wheel_current_A = st.wheel_current_A;    // actuate has not run yet this tick: the last tick's
  in.arm_angle_rad = st.x.beta_rad;
  in.string_tension_N = st.string_tension_N;  // the last tick's, likewise
  in.string_tension_limit_N.fill(a.string_tension_limit_N);
  in.clearance = st.look.now;
  in.stall = st.slip.out.stall;  // the slip detector's, this control tick (estimate ran first)
  in.wheel_slipping = st.slip.out.slipping;
  return in;
}

}  // namespace

void self_rescue(const Assets& a, RunState& st) {
  if (a.spec.rescue.predictive && query_due(a.spec.rescue, st.look, st.tick, st.truth.s_m)) query(a, st);
  dead_reckon(st.look, st.truth.s_m);
  // rescue.slip_trigger comes from the run spec (the machine's other parameters are Assets::rescue).
  st.rescue_params.slip_trigger = a.spec.rescue.slip_trigger;
  const control::RescueStep step = control::rescue_step(st.rescue_params, st.rescue_state, rescue_input(a, st));
  st.rescue_state = step.state;
  st.rescue_out = step.output;
  if (st.rescue_out.event) st.result.rescue_events.push_back(*st.rescue_out.event);
  st.result.rescue_activations = st.rescue_out.activations;
  if (st.rescue_out.outcome == control::RescueOutcome::stuck) st.rescue_gave_up = true;
  for (int i = 0; i < 3; ++i)
    st.controls.winch_target_beta_rad[i] = st.rescue_out.arm_target_rad[i] ? *st.rescue_out.arm_target_rad[i]
                                                                           : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace inpipe::sim
