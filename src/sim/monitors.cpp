// The monitors, one small function each, and their order.
#include "monitors.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/text.hpp"

namespace inpipe::sim {

namespace {

// A non-finite state or a body faster than monitor.max_speed_mps (an explosion).
std::optional<Verdict> physics_fault(const Assets& a, const RunState& st) {
  const bool finite = st.world.state_is_finite();
  if (finite && !(st.world.read_state().v_WB_W.norm() > a.spec.monitor.max_speed_mps)) return std::nullopt;
  return Verdict{Outcome::physics_fault, finite ? "body speed beyond monitor.max_speed_mps" : "non-finite state"};
}

// The rescue machine ran out of retries.
std::optional<Verdict> rescue_gave_up(const Assets&, const RunState& st) {
  if (!st.rescue_gave_up) return std::nullopt;
  const std::vector<control::RescueEvent>& events = st.result.rescue_events;
  const control::RescueEvent* last = events.empty() ? nullptr : &events.back();
  return Verdict{Outcome::stuck,
                 "the self-rescue gave up: " + std::to_string(st.rescue_state.failed_attempts) +
                     " failed attempts (rescue machine max_retries " + std::to_string(st.rescue_params.max_retries) +
                     ")" + (last ? " (the last attempt began at s = " + std::to_string(last->s_m) + " m)" : std::string())};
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
                     " mm, arm module " + a.arm_module.name + ")"};
}

// A stabilizing angle (true pitch or yaw) beyond monitor.unstable_angle.
std::optional<Verdict> unstable(const Assets& a, const RunState& st) {
  const double pitch_deg = std::abs(rad2deg(st.truth.euler.pitch_rad));
  const double yaw_deg = std::abs(rad2deg(st.truth.euler.yaw_rad));
  if (!(pitch_deg > a.spec.monitor.unstable_angle_deg || yaw_deg > a.spec.monitor.unstable_angle_deg))
    return std::nullopt;
  return Verdict{Outcome::unstable, "a stabilizing angle passed monitor.unstable_angle"};
}

// A wheel out of contact longer than monitor.lost_contact_s (the last such wheel is named).
std::optional<Verdict> lost_contact(const Assets& a, const RunState& st) {
  const std::array<std::int64_t, 3>& run = st.tally.no_contact_run;
  const std::int64_t limit = a.spec.monitor.lost_contact_ticks;
  if (!(std::max({run[0], run[1], run[2]}) > limit)) return std::nullopt;
  int w = 0;
  for (int i = 0; i < 3; ++i)
    if (run[i] > limit) w = i + 1;
  return Verdict{Outcome::lost_contact, "wheel " + std::to_string(w) + " out of contact longer than monitor.lost_contact_s"};
}

// The goal distance driven (true arc length since the drive began).
std::optional<Verdict> passed(const Assets& a, const RunState& st) {
  if (!(st.driving && st.truth.s_m - st.s_drive_start_m >= a.spec.plan.goal_distance_m)) return std::nullopt;
  return Verdict{Outcome::passed, ""};
}

std::optional<Verdict> timeout(const Assets& a, const RunState& st) {
  if (!(st.tick + 1 >= a.spec.clock.timeout_ticks)) return std::nullopt;
  return Verdict{Outcome::timeout, "goal.timeout_s reached"};
}

// Less than monitor.stuck_min_progress_m over the window (record keeps it), looked at whenever
// record adds a point (every kProgressEvery_ticks), once the window spans monitor.stuck_window_s.
std::optional<Verdict> stuck(const Assets& a, const RunState& st) {
  if (!st.driving || (st.tick - a.spec.clock.settle_ticks) % kProgressEvery_ticks != 0) return std::nullopt;
  const auto& progress = st.tally.progress;
  if (progress.empty()) return std::nullopt;
  if (!(progress.front().first <= st.tick - a.spec.monitor.stuck_window_ticks &&
        st.truth.s_m - progress.front().second < a.spec.monitor.stuck_min_progress_m))
    return std::nullopt;
  return Verdict{Outcome::stuck, "less than monitor.stuck_min_progress_m in monitor.stuck_window_s"};
}

// The order decides ties.
constexpr Monitor kMonitors[] = {physics_fault, rescue_gave_up, junction_blocked, unstable,
                                 lost_contact,  passed,         timeout,          stuck};

}  // namespace

std::optional<Verdict> first_verdict(const Assets& a, const RunState& st) {
  for (const Monitor m : kMonitors)
    if (std::optional<Verdict> v = m(a, st)) return v;
  return std::nullopt;
}

}  // namespace inpipe::sim
