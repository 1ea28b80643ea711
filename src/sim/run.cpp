#include "inpipe/sim/run.hpp"

#include <chrono>
#include <cmath>

#include "inpipe/core/text.hpp"
#include "monitors.hpp"
#include "phases.hpp"

namespace inpipe::sim {

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::passed: return "passed";
    case Outcome::stuck: return "stuck";
    case Outcome::lost_contact: return "lost_contact";
    case Outcome::unstable: return "unstable";
    case Outcome::timeout: return "timeout";
    case Outcome::physics_fault: return "physics_fault";
  }
  return "unknown";
}

namespace {

// The result once a monitor named the outcome at tick st.tick (the run's last).
RunResult finish(const Assets& a, RunState& st, Verdict verdict) {
  RunResult res = std::move(st.result);
  const RunTally& t = st.tally;
  res.outcome = verdict.outcome;
  res.outcome_detail = std::move(verdict.detail);
  res.distance_m = st.driving ? st.truth.s_m - st.s_drive_start_m : 0.0;
  res.sim_time_s = static_cast<double>(st.tick + 1) * a.dt_s;
  if (res.balanced_lift_refused && res.outcome != Outcome::passed)
    res.outcome_detail += "; the balanced lift was refused before the run: its trim lean at the pass speed, " +
                          message_number(std::round(res.balance_trim_tilt_deg * 10.0) / 10.0) +
                          " deg, lies beyond monitor.unstable_angle";
  res.ticks = st.tick + 1;
  res.final_state = st.world.read_state();
  for (int i = 0; i < 3; ++i) {
    res.contact_fraction[i] = static_cast<double>(t.contact_ticks[i]) / static_cast<double>(res.ticks);
    if (t.steady_ticks > 0) {
      res.mean_wheel_torque_Nm[i] = t.torque_sum_Nm[i] / t.steady_ticks;
      res.mean_wheel_current_A[i] = t.current_sum_A[i] / t.steady_ticks;
      res.mean_friction_use[i] = t.friction_use_sum[i] / t.steady_ticks;
    }
  }
  if (t.steady_ticks > 0) {
    res.mean_speed_mps = t.speed_sum_mps / t.steady_ticks;
    res.speed_error_fraction = std::abs(res.mean_speed_mps - a.spec.plan.speed_mps) / a.spec.plan.speed_mps;
  }
  res.gains = st.stabilizer.gains();
  if (a.spec.step.contact.kind == physics::ContactSolverKind::direct) res.contact_solve = st.world.read_contact_solve();
  return res;
}

}  // namespace

RunResult run(const Assets& a, const RunHooks& hooks) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunState st(a);
  for (;; ++st.tick) {
    sense(a, st);
    if (st.tick % a.spec.clock.control_every_ticks == 0) {
      estimate(a, st);
      decide(a, st);
    }
    if (hooks.before_actuation) hooks.before_actuation(st.tick, st.controls);
    actuate(a, st);
    if (hooks.after_actuation) hooks.after_actuation(st.tick, st.applied);
    st.world.step();  // the one physics step (physics::PhysicsWorld checks that exactly one ran)
    if (hooks.after_step) hooks.after_step(st.tick, st.world);
    record(a, st);
    if (std::optional<Verdict> verdict = first_verdict(a, st)) {
      RunResult res = finish(a, st, std::move(*verdict));
      res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      return res;
    }
  }
}

}  // namespace inpipe::sim
