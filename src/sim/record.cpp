// record: what the run keeps after each step: contact counters, the statistics behind RunResult,
// the monitor's progress window, and every record_every_ticks one trajectory sample.
#include <algorithm>
#include <cmath>
#include <limits>

#include "phases.hpp"

namespace inpipe::sim {

namespace {

// Ticks in and out of contact. A wheel lifted on purpose (the balanced lift of wheel 1) is not a
// lost contact; the rescue machine's own budget bounds the lift.
void count_contacts(RunState& st) {
  RunTally& t = st.tally;
  for (int i = 0; i < 3; ++i) {
    if (st.contacts[i].in_contact()) {
      ++t.contact_ticks[i];
      t.no_contact_run[i] = 0;
    } else {
      ++t.no_contact_run[i];
    }
  }
  if (st.rescue_out.balance_two_wheels) t.no_contact_run[0] = 0;
}

// Extremes over the whole run; sums over the steady ticks (after the transient, while driving).
void accumulate(const Assets& a, RunState& st) {
  RunTally& t = st.tally;
  RunResult& res = st.result;
  const bool steady = st.driving && st.tick >= st.drive_start_tick + a.spec.clock.transient_ticks;
  const double pitch_deg = std::abs(rad2deg(st.truth.euler.pitch_rad));
  const double yaw_deg = std::abs(rad2deg(st.truth.euler.yaw_rad));
  res.max_abs_pitch_deg_all = std::max(res.max_abs_pitch_deg_all, pitch_deg);
  res.max_abs_yaw_deg_all = std::max(res.max_abs_yaw_deg_all, yaw_deg);
  if (steady) {
    for (int i = 0; i < 3; ++i) {
      const physics::WheelContact& c = st.contacts[i];
      if (!c.in_contact()) continue;
      const double use = c.friction_force_N / (a.spec.actuation.contact_friction * c.normal_force_N);
      t.friction_use_sum[i] += use;
      res.max_friction_use[i] = std::max(res.max_friction_use[i], use);
    }
    res.max_abs_pitch_deg = std::max(res.max_abs_pitch_deg, pitch_deg);
    res.max_abs_yaw_deg = std::max(res.max_abs_yaw_deg, yaw_deg);
    t.speed_sum_mps += st.truth.speed_mps;
    for (int i = 0; i < 3; ++i) {
      t.torque_sum_Nm[i] += st.wheel_torque_Nm[i];
      t.current_sum_A[i] += st.wheel_current_A[i];
    }
    ++t.steady_ticks;
  }
  for (int i = 0; i < 3; ++i) res.max_wheel_current_A = std::max(res.max_wheel_current_A, std::abs(st.wheel_current_A[i]));
}

// The stuck monitor's window: (tick, true s) every kProgressEvery_ticks while driving, back to
// monitor.stuck_window_s. While the rescue is in charge (retract .. backup) its own failure logic
// decides; the window restarts when it hands back.
void keep_progress_window(const Assets& a, RunState& st) {
  auto& progress = st.tally.progress;
  if (st.rescue_out.active) progress.clear();
  if (!st.driving || (st.tick - st.drive_start_tick) % kProgressEvery_ticks != 0) return;
  progress.emplace_back(st.tick, st.truth.s_m);
  while (progress.size() > 1 && progress[1].first <= st.tick - a.spec.monitor.stuck_window_ticks) progress.pop_front();
}

double nan_if_none(const std::optional<double>& v) { return v ? *v : std::numeric_limits<double>::quiet_NaN(); }

Sample sample_of(const Assets& a, const RunState& st) {
  const Sensed& s = st.truth;
  Sample smp;
  smp.tick = st.tick;
  smp.t_s = static_cast<double>(st.tick) * a.dt_s;
  smp.s_m = s.s_m;
  smp.s_est_m = a.spec.sensing.odometry || a.spec.sensing.fused ? st.s_estimate_m : s.s_m;
  smp.speed_mps = s.speed_mps;
  smp.speed_ref_mps = st.stabilizer.speed_reference_mps();
  smp.roll_rad = s.euler.roll_rad;
  smp.pitch_rad = s.euler.pitch_rad;
  smp.yaw_rad = s.euler.yaw_rad;
  smp.pitch_rate_rad_s = s.euler_rates.y();
  smp.yaw_rate_rad_s = s.euler_rates.z();
  smp.offset_y_m = s.offset_P.y();
  smp.offset_z_m = s.offset_P.z();
  for (int i = 0; i < 3; ++i) {
    const physics::WheelContact& c = st.contacts[i];
    smp.beta_rad[i] = st.x.beta_rad[i];
    smp.wheel_rate_rad_s[i] = st.x.wheel_rate_rad_s[i];
    smp.wheel_torque_Nm[i] = st.wheel_torque_Nm[i];
    smp.wheel_current_A[i] = st.wheel_current_A[i];
    smp.normal_force_N[i] = c.normal_force_N;
    smp.friction_force_N[i] = c.friction_force_N;
    smp.wheel_force_P_N += s.X_WP.linear().transpose() * c.force_W;
    smp.string_tension_N[i] = st.string_tension_N[i];
    smp.contact[i] = c.in_contact() ? 1 : 0;
  }
  smp.drag_N = st.drag_N;
  smp.hull_contact = st.world.read_body_contact().points > 0 ? 1 : 0;
  // An insertion's steps are named while the robot is not yet driving too (insertion.hpp).
  const bool sequence = st.phase_label.rfind("insertion_", 0) == 0;
  smp.phase = st.driving || sequence ? st.phase_label : "settle";
  const control::RescueOutput& r = st.rescue_out;
  smp.rescue_state = r.state;
  smp.rescue_activations = r.activations;
  smp.rescue_trigger = r.active ? st.rescue_state.trigger : control::RescueTrigger::none;
  smp.rescue_balancing = r.balance_two_wheels ? 1 : 0;
  for (int i = 0; i < 3; ++i) {
    const control::WheelClearance& c = st.look.now[i];
    smp.rescue_target_beta_rad[i] = nan_if_none(r.arm_target_rad[i]);
    smp.clearance_distance_m[i] = c.obstacle_ahead ? c.distance_m : std::numeric_limits<double>::quiet_NaN();
    smp.clearance_height_m[i] = c.obstacle_ahead ? c.height_m : 0.0;
  }
  for (int i = 0; i < 3; ++i)
    if (st.slip.out.slipping[i]) smp.slipping_wheels |= 1 << i;
  smp.stall = st.slip.out.stall ? 1 : 0;
  return smp;
}

}  // namespace

void record(const Assets& a, RunState& st) {
  st.contacts = st.world.read_wheel_contacts();
  count_contacts(st);
  accumulate(a, st);
  if (st.tick % a.spec.clock.record_every_ticks == 0) st.result.trajectory.push_back(sample_of(a, st));
  keep_progress_window(a, st);
}

}  // namespace inpipe::sim
