// The monitors, one small function each, and their order.
#include "monitors.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/text.hpp"

namespace inpipe::sim {

namespace {

// Where and when: the time of the tick the monitor judged and the true arc length sensed at it.
std::string at_where(const Assets& a, const RunState& st) {
  return format("at t = %.3f s, s = %.3f m", static_cast<double>(st.tick) * a.dt_s, st.truth.s_m);
}

// A limit as the scenario states it: the key, its value, its unit ("monitor.unstable_angle 30 deg").
std::string limit(const char* key, double value, const char* unit) {
  return std::string(key) + " " + message_number(value) + " " + unit;
}

// The last stall the slip detector raised, for a run that ends stuck: when it began and was seen,
// where, and the wheels' and the body's speeds then; none when there was no stall.
std::string stall_note(const RunState& st) {
  const std::vector<SlipRecord>& events = st.result.slip_events;
  const auto last = std::find_if(events.rbegin(), events.rend(),
                                 [](const SlipRecord& e) { return e.kind == control::SlipKind::stall; });
  if (last == events.rend()) return "";
  const SlipRecord& e = *last;
  return format("; stalled: every wheel on the wall slipping from t = %.3f s, seen at t = %.3f s, s = %.3f m "
                "(wheel speeds %.3f, %.3f, %.3f m/s, body %.3f m/s)%s",
                e.t_start_s, e.t_detected_s, e.s_m, e.wheel_speed_mps[0], e.wheel_speed_mps[1], e.wheel_speed_mps[2],
                e.body_speed_mps, st.slip.out.stall ? ", still stalled" : ", since ended");
}

// A non-finite state or a body faster than monitor.max_speed_mps (an explosion).
std::optional<Verdict> physics_fault(const Assets& a, const RunState& st) {
  const bool finite = st.world.state_is_finite();
  if (!finite) return Verdict{Outcome::physics_fault, "non-finite state " + at_where(a, st)};
  const double speed_mps = st.world.read_base_velocity_W().norm();
  if (!(speed_mps > a.spec.monitor.max_speed_mps)) return std::nullopt;
  return Verdict{Outcome::physics_fault, format("body speed %.3f m/s beyond ", speed_mps) +
                                             limit("monitor.max_speed", a.spec.monitor.max_speed_mps, "m/s") + " " +
                                             at_where(a, st)};
}

// The rescue machine ran out of retries.
std::optional<Verdict> rescue_gave_up(const Assets& a, const RunState& st) {
  if (!st.rescue_gave_up) return std::nullopt;
  const std::vector<control::RescueEvent>& events = st.result.rescue_events;
  const control::RescueEvent* last = events.empty() ? nullptr : &events.back();
  return Verdict{Outcome::stuck,
                 "the self-rescue gave up: " + std::to_string(st.rescue_state.failed_attempts) +
                     " failed attempts (rescue machine max_retries " + std::to_string(st.rescue_params.max_retries) +
                     ")" + (last ? format(" (the last attempt began at the believed s = %.3f m)", last->s_m) : std::string()) + " " +
                     at_where(a, st) + stall_note(st)};
}

// The phase machine stopped before a junction into a bore the folded wheels do not fit.
std::optional<Verdict> junction_blocked(const Assets& a, const RunState& st) {
  if (!st.phase_blocked) return std::nullopt;
  const control::JunctionAhead& j = st.phase_state.junction;
  return Verdict{Outcome::stuck,
                 "stopped before the junction at s = " + message_number(j.s_begin_m) +
                     " m: the bore it leads into (radius " + message_number(std::round(j.bore_after_m * 1e4) / 10.0) +
                     " mm) is narrower than the wheels fit in with every arm folded (" +
                     message_number(std::round(a.spec.plan.phase.min_bore_radius_m * 1e4) / 10.0) +
                     " mm, arm module " + a.arm_module.name + ") " + at_where(a, st)};
}

// A step of the insertion or extraction sequence that did not end in time (insertion.hpp).
std::optional<Verdict> insertion_failed(const Assets& a, const RunState& st) {
  if (st.insertion.failure.empty()) return std::nullopt;
  return Verdict{Outcome::stuck, st.insertion.failure + " " + at_where(a, st)};
}

// A stabilizing angle (true pitch or yaw) beyond monitor.unstable_angle.
std::optional<Verdict> unstable(const Assets& a, const RunState& st) {
  const double pitch_deg = std::abs(rad2deg(st.truth.euler.pitch_rad));
  const double yaw_deg = std::abs(rad2deg(st.truth.euler.yaw_rad));
  if (!(pitch_deg > a.spec.monitor.unstable_angle_deg || yaw_deg > a.spec.monitor.unstable_angle_deg))
    return std::nullopt;
  // The larger of the two is named (pitch on a tie), with its sign.
  const bool pitch = pitch_deg >= yaw_deg;
  const double value_deg = rad2deg(pitch ? st.truth.euler.pitch_rad : st.truth.euler.yaw_rad);
  return Verdict{Outcome::unstable, format("%s %.2f deg beyond ", pitch ? "pitch" : "yaw", value_deg) +
                                        limit("monitor.unstable_angle", a.spec.monitor.unstable_angle_deg, "deg") + " " +
                                        at_where(a, st)};
}

// A wheel out of contact longer than monitor.lost_contact_s (the last such wheel is named).
std::optional<Verdict> lost_contact(const Assets& a, const RunState& st) {
  // With every string pulled a wheel off the wall is the point (insertion.hpp).
  if (st.insertion.arms_folded) return std::nullopt;
  const std::array<std::int64_t, 3>& run = st.tally.no_contact_run;
  const std::int64_t limit_ticks = a.spec.monitor.lost_contact_ticks;
  if (!(std::max({run[0], run[1], run[2]}) > limit_ticks)) return std::nullopt;
  int w = 0;
  for (int i = 0; i < 3; ++i)
    if (run[i] > limit_ticks) w = i + 1;
  return Verdict{Outcome::lost_contact,
                 format("wheel %d out of contact for %.3f s, longer than ", w, static_cast<double>(run[w - 1]) * a.dt_s) +
                     limit("monitor.lost_contact", static_cast<double>(limit_ticks) * a.dt_s, "s") + " " + at_where(a, st)};
}

// The goal distance driven (true arc length since the drive began).
std::optional<Verdict> passed(const Assets& a, const RunState& st) {
  if (!(st.driving && st.truth.s_m - st.s_drive_start_m >= a.spec.plan.goal_distance_m)) return std::nullopt;
  // Extracting, the goal is the fitting, reached folded and pulled (insertion.hpp).
  if (a.spec.insertion.mode == RunInsertionMode::extract && st.insertion.step != InsertionStep::withdraw)
    return std::nullopt;
  return Verdict{Outcome::passed, format("%.3f m driven, ", st.truth.s_m - st.s_drive_start_m) +
                                      limit("goal.distance", a.spec.plan.goal_distance_m, "m") + ", " + at_where(a, st)};
}

// The time limit, settle included; the distance driven by then is named.
std::optional<Verdict> timeout(const Assets& a, const RunState& st) {
  if (!(st.tick + 1 >= a.spec.clock.timeout_ticks)) return std::nullopt;
  const double driven_m = st.driving ? st.truth.s_m - st.s_drive_start_m : 0.0;
  return Verdict{Outcome::timeout, limit("goal.timeout", static_cast<double>(a.spec.clock.timeout_ticks) * a.dt_s, "s") +
                                       format(" reached with %.3f m of ", driven_m) +
                                       limit("goal.distance", a.spec.plan.goal_distance_m, "m") + " driven " +
                                       at_where(a, st)};
}

// Less than monitor.stuck_min_progress_m over the window (record keeps it), looked at whenever
// record adds a point (every kProgressEvery_ticks), once the window spans monitor.stuck_window_s.
std::optional<Verdict> stuck(const Assets& a, const RunState& st) {
  if (!st.driving || (st.tick - st.drive_start_tick) % kProgressEvery_ticks != 0) return std::nullopt;
  // A deliberate stop before folding, and the fold, are not stuck (insertion.hpp).
  if (st.insertion.step == InsertionStep::stop || st.insertion.step == InsertionStep::fold) return std::nullopt;
  const auto& progress = st.tally.progress;
  if (progress.empty()) return std::nullopt;
  if (!(progress.front().first <= st.tick - a.spec.monitor.stuck_window_ticks &&
        st.truth.s_m - progress.front().second < a.spec.monitor.stuck_min_progress_m))
    return std::nullopt;
  const double window_s = static_cast<double>(st.tick - progress.front().first) * a.dt_s;
  return Verdict{Outcome::stuck, format("progress %.3f m in %.3f s, less than ", st.truth.s_m - progress.front().second,
                                        window_s) +
                                     limit("monitor.stuck_min_progress", a.spec.monitor.stuck_min_progress_m, "m") +
                                     " in " +
                                     limit("monitor.stuck_window", static_cast<double>(a.spec.monitor.stuck_window_ticks) * a.dt_s, "s") +
                                     " " + at_where(a, st) + stall_note(st)};
}

// The order decides ties.
constexpr Monitor kMonitors[] = {physics_fault, rescue_gave_up, junction_blocked, insertion_failed, unstable,
                                 lost_contact,  passed,         timeout,          stuck};

}  // namespace

std::optional<Verdict> first_verdict(const Assets& a, const RunState& st) {
  for (const Monitor m : kMonitors)
    if (std::optional<Verdict> v = m(a, st)) return v;
  return std::nullopt;
}

}  // namespace inpipe::sim
