// The insertion and extraction sequence (insertion.hpp): steps, their end conditions and what each
// step commands.
#include "insertion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "inpipe/core/text.hpp"
#include "run_state.hpp"

namespace inpipe::sim {

const char* to_string(InsertionStep s) {
  switch (s) {
    case InsertionStep::none: return "none";
    case InsertionStep::push: return "push";
    case InsertionStep::release: return "release";
    case InsertionStep::settle: return "settle";
    case InsertionStep::done: return "done";
    case InsertionStep::drive: return "drive";
    case InsertionStep::stop: return "stop";
    case InsertionStep::fold: return "fold";
    case InsertionStep::withdraw: return "withdraw";
  }
  return "?";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every string pulled with the fold tension (folded.hpp), or every string paid out.
void fold_all(const Assets& a, RunState& st) {
  for (int i = 0; i < 3; ++i) st.controls.winch_tension_N[i] = a.spec.insertion.folds[i] ? a.spec.insertion.fold_tension_N : kNaN;
}
void release_all(RunState& st) {
  st.controls.winch_tension_N.fill(kNaN);
  st.controls.winch_target_beta_rad.fill(kNaN);
}
void wheels_free(RunState& st) { st.controls.wheel_torque_Nm.fill(0.0); }
void wheels_stabilized(RunState& st) { st.controls.wheel_torque_Nm.fill(kNaN); }

void enter(RunState& st, InsertionStep s) {
  st.insertion.step = s;
  st.insertion.step_start_tick = st.tick;
  st.insertion.held_ticks = 0;
}

// Whether `condition` has held for hold_s of control steps in a row.
bool held(const Assets& a, RunState& st, bool condition, double hold_s) {
  st.insertion.held_ticks = condition ? st.insertion.held_ticks + 1 : 0;
  return static_cast<double>(st.insertion.held_ticks) * a.spec.clock.control_period_s >= hold_s;
}

// insertion.fold lower_arms: the robot rides the fitting in its V stance and moves on its own wheels
// (the stabilizer's reference ramped at the goal's acceleration to kOwnWheelsSpeed_mps, then back to
// 0 after the release), there being no folded robot to push. A free-wheeling robot in its V stance is
// not held in yaw (the paper's robot needs its stabilizer, docs/controllers.md section 2).
void own_wheels_toward(const Assets& a, RunState& st, double target_mps) {
  const double v = st.stabilizer.speed_reference_mps();
  st.stabilizer.track_speed_reference(v + std::clamp(target_mps - v, -a.spec.plan.speed_step_mps, a.spec.plan.speed_step_mps));
}

bool timed_out(const Assets& a, const RunState& st) {
  return st.tick - st.insertion.step_start_tick > a.spec.insertion.step_timeout_ticks;
}

std::string arms_now(const RunState& st) {
  return format("arm angles %.1f, %.1f, %.1f deg, wheels in contact %s%s%s", rad2deg(st.x.beta_rad[0]),
                rad2deg(st.x.beta_rad[1]), rad2deg(st.x.beta_rad[2]), st.contacts[0].in_contact() ? "1" : "-",
                st.contacts[1].in_contact() ? "2" : "-", st.contacts[2].in_contact() ? "3" : "-");
}

void fail(const Assets& a, RunState& st, const std::string& what) {
  st.insertion.failure = format("insertion step %s: ", to_string(st.insertion.step)) + what + "; " + arms_now(st) +
                         format("; within insertion.step_timeout %s s",
                                message_number(static_cast<double>(a.spec.insertion.step_timeout_ticks) * a.dt_s).c_str());
}

// A deliberate hold ends: the stuck monitor's progress window starts again from here.
void restart_progress_window(RunState& st) { st.tally.progress.clear(); }

}  // namespace

void start_insertion(const Assets& a, RunState& st) {
  InsertionWatch& w = st.insertion;
  switch (a.spec.insertion.mode) {
    case RunInsertionMode::off: return;
    case RunInsertionMode::insert:
      enter(st, InsertionStep::push);
      w.arms_folded = a.spec.insertion.folds[0];
      w.may_drive = false;
      fold_all(a, st);
      if (a.spec.insertion.folds[0]) {
        wheels_free(st);
        w.push_force_N = a.spec.insertion.push_force_N;
      }
      return;
    case RunInsertionMode::extract: enter(st, InsertionStep::drive); return;
  }
}

void insertion_step(const Assets& a, RunState& st) {
  const RunInsertion& p = a.spec.insertion;
  InsertionWatch& w = st.insertion;
  if (p.mode == RunInsertionMode::off || !w.failure.empty()) return;
  // The trajectory's phase column names the step (after this step's transition, below).
  struct Label {
    RunState& st;
    ~Label() {
      const InsertionStep s = st.insertion.step;
      if (s != InsertionStep::none && s != InsertionStep::done && s != InsertionStep::drive)
        st.phase_label = std::string("insertion_") + to_string(s);
      else if (st.phase_label.rfind("insertion_", 0) == 0)
        st.phase_label = "drive";
    }
  } label{st};
  switch (w.step) {
    case InsertionStep::none:
    case InsertionStep::done: return;
    case InsertionStep::push:
      if (!p.folds[0]) own_wheels_toward(a, st, kOwnWheelsSpeed_mps);
      if (st.truth.s_m >= p.release_at_m) {
        enter(st, InsertionStep::release);
        release_all(st);
        wheels_stabilized(st);
        w.push_force_N = 0.0;
        // The stabilizer's integrals ran while the wheels were free: it starts afresh.
        if (p.folds[0]) st.stabilizer.reset_integral();
      } else if (timed_out(a, st)) {
        fail(a, st, format("the push did not bring the body centre to insertion.release_at %s m (s = %.3f m)",
                           message_number(p.release_at_m).c_str(), st.truth.s_m));
      }
      return;
    case InsertionStep::release: {
      if (!p.folds[0]) own_wheels_toward(a, st, 0.0);
      bool all = true;
      for (int i = 0; i < 3; ++i) all = all && st.contacts[i].in_contact();
      if (held(a, st, all, kContactHold_s)) {
        enter(st, InsertionStep::settle);
        w.arms_folded = false;
      } else if (timed_out(a, st)) {
        fail(a, st, "with the strings paid out not every wheel came back onto the wall");
      }
      return;
    }
    case InsertionStep::settle:
      if (!p.folds[0]) own_wheels_toward(a, st, 0.0);
      if (st.tick - w.step_start_tick >= p.settle_ticks) {
        enter(st, InsertionStep::done);
        w.may_drive = true;
      }
      return;
    case InsertionStep::drive:
      if (st.believed.s_m >= p.stop_at_m) {
        enter(st, InsertionStep::stop);
        w.speed_override_mps = 0.0;
      }
      return;
    case InsertionStep::stop:
      if (held(a, st, std::abs(st.truth.speed_mps) < kStopSpeed_mps, kContactHold_s)) {
        enter(st, InsertionStep::fold);
        fold_all(a, st);
        w.arms_folded = p.folds[0];
        restart_progress_window(st);
      } else if (timed_out(a, st)) {
        fail(a, st, format("the robot did not stop (speed %.3f m/s)", st.truth.speed_mps));
      }
      return;
    case InsertionStep::fold: {
      bool all = true;
      for (int i = 0; i < 3; ++i)
        all = all && (!p.folds[i] || std::abs(st.x.beta_rad[i] - p.fold_beta_rad) <= kFoldTolerance_rad);
      if (all) {
        enter(st, InsertionStep::withdraw);
        wheels_free(st);
        w.push_force_N = p.push_force_N;
        restart_progress_window(st);
      } else if (timed_out(a, st)) {
        fail(a, st, format("the strings did not bring every arm to its fold stop (%.1f deg)", rad2deg(p.fold_beta_rad)));
      }
      return;
    }
    case InsertionStep::withdraw:
      if (timed_out(a, st))
        fail(a, st, format("the pull did not bring the robot into the fitting (s = %.3f m)", st.truth.s_m));
      return;
  }
}

}  // namespace inpipe::sim
