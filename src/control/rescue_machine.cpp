#include "inpipe/control/rescue_machine.hpp"

#include <algorithm>

#include "inpipe/core/error.hpp"

namespace inpipe::control {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Time comparisons allow for rounding of sums of control periods (0.01 is not a binary fraction).
constexpr double kTimeEps_s = 1e-9;
constexpr double kWheelAngle_rad[3] = {0.0, 2.0 * M_PI / 3.0, 4.0 * M_PI / 3.0};  // mu_i, eq. (20)

struct Findings {
  RescueTrigger trigger = RescueTrigger::none;  // the most specific one that holds
  std::array<bool, 3> arms{};
};

bool any_of(const std::array<bool, 3>& a) { return a[0] || a[1] || a[2]; }

// Reactive conditions, most specific first: current (names the blocked wheel), arm angle (names the
// pushed arm), slip (a stall: the slipping wheels' arms, with slip_trigger), deviation (the arm
// inferred from the tilt).
Findings reactive_findings(const RescueParams& p, const RescueState& s, const RescueInput& in) {
  Findings f;
  std::array<bool, 3> current{}, pushed{};
  const bool speed_dropped = in.speed_reference_mps >= p.current_min_speed_reference_mps &&
                             in.v_est_mps < (1.0 - p.current_speed_drop_fraction) * in.speed_reference_mps;
  for (int i = 0; i < 3; ++i) {
    current[i] = speed_dropped && std::abs(in.wheel_current_A[i]) > p.current_threshold_A;
    pushed[i] = s.beta_baseline_rad[i] - in.arm_angle_rad[i] > p.arm_push_limit_rad;
  }
  const double dp = in.pitch_rad - in.pitch_ref_rad, dy = in.yaw_rad - in.yaw_ref_rad;
  if (any_of(current)) {
    f = {RescueTrigger::current, current};
  } else if (any_of(pushed)) {
    f = {RescueTrigger::arm_angle, pushed};
  } else if (p.slip_trigger && in.stall) {
    f = {RescueTrigger::slip, any_of(in.wheel_slipping) ? in.wheel_slipping : std::array<bool, 3>{true, true, true}};
  } else if (std::max(std::abs(dp), std::abs(dy)) > p.deviation_threshold_rad) {
    const int arm = arm_for_deviation(p, dp, dy);
    if (arm >= 0) {
      f.trigger = RescueTrigger::deviation;
      f.arms[arm] = true;
    }
  }
  return f;
}

// two_wheel_balance: the upper arm (arm 1) is lifted to its fold stop and balanced on the lower two.
bool balanced_lift(const RescueParams& p, int i) { return p.two_wheel_balance && i == 0; }

ArmTarget lift_target(const RescueParams& p) { return ArmTarget{lift_angle_rad(p), false, 0.0}; }

double pass_distance_m(const RescueParams& p, const std::array<bool, 3>& arms) {
  return balanced_lift(p, 0) && arms[0] ? p.balanced_pass_distance_m : p.pass_distance_m;
}

struct Prediction {
  std::array<bool, 3> candidate{};  // an obstacle worth acting on is reported ahead of the wheel
  std::array<bool, 3> within{};     // ... and it is within its trigger distance
  std::array<ArmTarget, 3> target{};
};

Prediction predict(const RescueParams& p, const RescueState& s, const RescueInput& in) {
  Prediction pr;
  if (p.mode != RescueMode::predictive) return pr;
  for (int i = 0; i < 3; ++i) {
    const WheelClearance& c = in.clearance[i];
    if (!c.obstacle_ahead) continue;
    if (c.wall_gap ? !balanced_lift(p, i) : !(c.height_m >= p.min_obstacle_height_m)) continue;
    pr.candidate[i] = true;
    pr.target[i] = balanced_lift(p, i) ? lift_target(p)
                                       : arm_angle_for_clearance(p.arm, wheel_reach_m(p.arm, s.beta_baseline_rad[i]),
                                                                 c.height_m, p.clearance_margin_m);
    const double d_trig = predictive_trigger_distance_m(p, in.v_est_mps, in.arm_angle_rad[i], pr.target[i].beta_rad);
    pr.within[i] = c.distance_m <= d_trig;
  }
  return pr;
}

bool is_active(RescueStateKind k) {
  return k != RescueStateKind::idle && k != RescueStateKind::detect;
}

void enter(RescueState& s, RescueStateKind k, double t_s) {
  s.kind = k;
  s.state_since_s = t_s;
  s.slow_since_s = kNaN;
  s.settled_since_s = kNaN;
}

RescueEvent make_event(const RescueState& s, const RescueInput& in) {
  RescueEvent e;
  e.t_s = in.t_s;
  e.s_m = in.s_est_m;
  e.arms = s.arms;
  e.trigger = s.trigger;
  e.attempt = s.failed_attempts + 1;
  for (int i = 0; i < 3; ++i) {
    if (s.arms[i]) {
      e.target_beta_rad[i] = s.beta_target_rad[i];
      e.shortfall_m[i] = s.shortfall_m[i];
    }
  }
  return e;
}

// Starts (or restarts, for a retry) the retraction of the affected arms; logs the event.
void start_retract(RescueState& s, const RescueInput& in, RescueOutput& o, bool log_event = true) {
  enter(s, RescueStateKind::retract, in.t_s);
  for (int i = 0; i < 3; ++i) {
    if (s.arms[i]) s.retract_started_s[i] = in.t_s;
    s.tension_relaxed[i] = false;
  }
  s.failure_pending = false;
  if (log_event) o.event = make_event(s, in);
}

void set_target(RescueState& s, int i, const ArmTarget& a) {
  s.beta_target_rad[i] = a.beta_rad;
  s.shortfall_m[i] = a.shortfall_m;
}

void activate(const RescueParams& p, RescueState& s, const RescueInput& in, RescueTrigger trigger,
              const std::array<bool, 3>& arms, const Prediction& pr, RescueOutput& o) {
  ++s.activations;
  s.failed_attempts = 0;
  s.trigger = trigger;
  s.arms = arms;
  double nearest_m = 0.0;  // reactive: the obstacle is at the wheel now
  bool first = true;
  for (int i = 0; i < 3; ++i) {
    if (!arms[i]) continue;
    if (trigger == RescueTrigger::predicted) {
      set_target(s, i, pr.target[i]);
      const double d = std::max(0.0, in.clearance[i].distance_m);
      nearest_m = first ? d : std::min(nearest_m, d);
      first = false;
    } else {
      const WheelClearance& c = in.clearance[i];
      const double h = c.obstacle_ahead && c.height_m > 0.0 ? c.height_m : p.reactive_height_m;
      set_target(s, i,
                 balanced_lift(p, i)
                     ? lift_target(p)
                     : arm_angle_for_clearance(p.arm, wheel_reach_m(p.arm, s.beta_baseline_rad[i]), h, p.clearance_margin_m));
    }
  }
  // Pass ends pass_distance beyond where the (first) obstacle's leading edge is.
  s.s_pass_end_m = in.s_est_m + nearest_m + pass_distance_m(p, arms);
  s.v_plan_mps = std::max(p.pass_speed_mps, in.v_est_mps);
  if (trigger != RescueTrigger::predicted && balanced_lift(p, 0) && arms[0] && p.backup_distance_m > 0.0) {
    // A reactive lift of wheel 1 starts with the robot stalled and tilted at the obstacle: back off
    // first on three wheels, so the stabilizer restores the stance before the lift.
    enter(s, RescueStateKind::backup, in.t_s);
    s.s_failure_m = in.s_est_m;
    s.pre_lift_backup = true;
    o.event = make_event(s, in);
  } else {
    start_retract(s, in, o);
  }
}

// Predictive: arms whose obstacle comes within its trigger distance during retract/pass join in.
void grow_arms(const RescueParams& p, RescueState& s, const RescueInput& in, const Prediction& pr) {
  for (int i = 0; i < 3; ++i) {
    if (s.arms[i] || !pr.within[i]) continue;
    s.arms[i] = true;
    set_target(s, i, pr.target[i]);
    s.retract_started_s[i] = in.t_s;
    s.tension_relaxed[i] = false;
    s.s_pass_end_m = std::max(s.s_pass_end_m, in.s_est_m + std::max(0.0, in.clearance[i].distance_m) + pass_distance_m(p, s.arms));
  }
}

bool over_budget(const RescueParams& p, const RescueState& s, double t_s) {
  for (int i = 0; i < 3; ++i) {
    const double budget_s = balanced_lift(p, i) ? p.balanced_max_retracted_time_s : p.max_retracted_time_s[i];
    if (s.arms[i] && t_s - s.retract_started_s[i] > budget_s + kTimeEps_s) return true;
  }
  return false;
}

enum class FailureKind { obstacle, attitude };

void fail(const RescueParams& p, RescueState& s, const RescueInput& in, FailureKind kind, RescueOutput& o) {
  ++s.failed_attempts;
  s.failure_pending = false;
  if (s.failed_attempts > p.max_retries) {
    enter(s, RescueStateKind::stuck, in.t_s);
    o.outcome = RescueOutcome::stuck;
  } else if (kind == FailureKind::obstacle && p.backup_distance_m > 0.0) {
    enter(s, RescueStateKind::backup, in.t_s);
    s.s_failure_m = in.s_est_m;
  } else {
    start_retract(s, in, o);
  }
}

void update_tension(const RescueParams& p, RescueState& s, const RescueInput& in) {
  for (int i = 0; i < 3; ++i) {
    if (!s.arms[i]) continue;
    const double limit = in.string_tension_limit_N[i];
    if (!s.tension_relaxed[i] && in.string_tension_N[i] >= limit) s.tension_relaxed[i] = true;
    if (s.tension_relaxed[i] && in.string_tension_N[i] < p.tension_release_fraction * limit)
      s.tension_relaxed[i] = false;
  }
}

// What one step has found before the state's transition: the reactive conditions, the prediction
// and whether wheel 1 landed this step (a balanced lift).
struct Observations {
  Findings reactive;
  Prediction prediction;
  bool landed_now = false;
};

void initialize(RescueState& s, const RescueInput& in) {
  s.initialized = true;
  s.t_prev_s = in.t_s;
  s.beta_baseline_rad = in.arm_angle_rad;
  s.state_since_s = in.t_s;
}

// Balancing: the landing of wheel 1 once its string is released (any state but retract/pass): its
// string slack and its arm below the raised stop for landing_hold_s. Returns true on the step the
// balancing ends.
bool update_landing(const RescueParams& p, RescueState& s, const RescueInput& in, RescueOutput& o) {
  if (!s.balancing || s.kind == RescueStateKind::retract || s.kind == RescueStateKind::pass) return false;
  const double t = in.t_s;
  const bool slack = in.string_tension_N[0] < p.landing_tension_N &&
                     in.arm_angle_rad[0] < p.arm.beta_max_rad - p.lift_detect_rad;
  if (!slack) {
    s.landed_since_s = kNaN;
  } else if (std::isnan(s.landed_since_s)) {
    s.landed_since_s = t;
  }
  if (slack && t - s.landed_since_s >= p.landing_hold_s - kTimeEps_s) {
    s.balancing = false;
    s.landed_since_s = kNaN;
    o.balance_ended = true;
    return true;
  }
  return false;
}

// idle -> detect on any reactive condition or predicted obstacle; otherwise the arms' baseline
// follows slow changes (only while nothing is detected).
void step_idle(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob, double dt_s) {
  const double t = in.t_s;
  if (ob.reactive.trigger != RescueTrigger::none || any_of(ob.prediction.candidate)) {
    enter(s, RescueStateKind::detect, t);
    s.detect_since_s = ob.reactive.trigger != RescueTrigger::none ? t : kNaN;
  } else {
    const double a = std::min(1.0, dt_s / p.arm_baseline_time_constant_s);
    for (int i = 0; i < 3; ++i) s.beta_baseline_rad[i] += a * (in.arm_angle_rad[i] - s.beta_baseline_rad[i]);
  }
}

// detect: a predicted obstacle within its trigger distance activates at once; a reactive condition
// once it has held detect_confirm_s; with neither left, back to idle.
void step_detect(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob,
                 RescueOutput& o) {
  const double t = in.t_s;
  const Prediction& pr = ob.prediction;
  const bool reactive_now = ob.reactive.trigger != RescueTrigger::none;
  if (!reactive_now) {
    s.detect_since_s = kNaN;
  } else if (std::isnan(s.detect_since_s)) {
    s.detect_since_s = t;
  }
  if (any_of(pr.within)) {
    activate(p, s, in, RescueTrigger::predicted, pr.within, pr, o);
  } else if (reactive_now && t - s.detect_since_s >= p.detect_confirm_s - kTimeEps_s) {
    activate(p, s, in, ob.reactive.trigger, ob.reactive.arms, pr, o);
  } else if (!reactive_now && !any_of(pr.candidate)) {
    enter(s, RescueStateKind::idle, t);
  }
}

// An affected arm retracted longer than its budget: extend now, fail when the extension ends.
void abort_retraction(RescueState& s, double t_s) {
  enter(s, RescueStateKind::extend, t_s);
  s.failure_pending = true;
}

// retract -> pass once every affected arm is within its tolerance of its target.
void step_retract(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob,
                  RescueOutput& o) {
  const double t = in.t_s;
  grow_arms(p, s, in, ob.prediction);
  bool at_target = true;
  for (int i = 0; i < 3; ++i) {
    const double tolerance_rad = balanced_lift(p, i) ? p.lift_tolerance_rad : p.retract_tolerance_rad;
    if (s.arms[i] && in.arm_angle_rad[i] > s.beta_target_rad[i] + tolerance_rad) at_target = false;
  }
  if (over_budget(p, s, t)) {
    abort_retraction(s, t);
  } else if (at_target) {
    enter(s, RescueStateKind::pass, t);
  } else if (t - s.state_since_s >= p.retract_timeout_s - kTimeEps_s) {
    fail(p, s, in, FailureKind::obstacle, o);
  }
}

// pass -> extend once past s_pass_end with no affected wheel over the obstacle; a stall fails.
void step_pass(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob,
               RescueOutput& o) {
  const double t = in.t_s;
  grow_arms(p, s, in, ob.prediction);
  bool over_obstacle = false;
  for (int i = 0; i < 3; ++i) {
    const WheelClearance& c = in.clearance[i];
    if (s.arms[i] && c.obstacle_ahead && c.distance_m <= 0.0) over_obstacle = true;
  }
  // The stall test by the travel over consecutive windows of pass_stall_s: the per-step speed
  // estimate is too noisy to stay below a threshold for a second even while the robot stands. Not
  // while balancing: the lifted wheel touches nothing, and the balancer's catch of the lean rolls
  // the robot back for a while (docs/physics-findings.md section 9); the lift's budget bounds it.
  bool stalled = false;
  if (s.balancing) {
    s.slow_since_s = kNaN;
  } else if (std::isnan(s.slow_since_s)) {
    s.slow_since_s = t;
    s.slow_from_s_m = in.s_est_m;
  } else if (t - s.slow_since_s >= p.pass_stall_s - kTimeEps_s) {
    stalled = in.s_est_m - s.slow_from_s_m < p.pass_stall_speed_fraction * p.pass_speed_mps * p.pass_stall_s;
    s.slow_since_s = t;
    s.slow_from_s_m = in.s_est_m;
  }
  if (over_budget(p, s, t)) {
    abort_retraction(s, t);
  } else if (in.s_est_m >= s.s_pass_end_m && !over_obstacle) {
    enter(s, RescueStateKind::extend, t);
  } else if (stalled) {
    fail(p, s, in, FailureKind::obstacle, o);
  }
}

// extend -> recover (or the pending failure) once the arms are back at their baselines, or on the
// timeout. A balanced lift ends on the landing instead: the tilted body may hold arm 1 off its
// baseline, and nothing ends while the robot still balances.
void step_extend(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob,
                 RescueOutput& o) {
  const double t = in.t_s;
  bool back = true;
  for (int i = 0; i < 3; ++i) {
    if (s.arms[i] && std::abs(in.arm_angle_rad[i] - s.beta_baseline_rad[i]) > p.extend_tolerance_rad) back = false;
  }
  if (ob.landed_now) back = true;
  if (s.balancing) back = false;
  if (back || t - s.state_since_s >= p.extend_timeout_s - kTimeEps_s) {
    if (s.failure_pending) {
      fail(p, s, in, FailureKind::obstacle, o);
    } else {
      enter(s, RescueStateKind::recover, t);
    }
  }
}

// recover -> idle (recovered) once the attitude has been settled for recover_hold_s; the timeout
// is an attitude failure.
void step_recover(const RescueParams& p, RescueState& s, const RescueInput& in, RescueOutput& o) {
  const double t = in.t_s;
  const double dp = in.pitch_rad - in.pitch_ref_rad, dy = in.yaw_rad - in.yaw_ref_rad;
  const bool settled = std::max(std::abs(dp), std::abs(dy)) <= p.recover_angle_rad &&
                       std::max(std::abs(in.pitch_rate_rad_s), std::abs(in.yaw_rate_rad_s)) <= p.recover_rate_rad_s;
  if (!settled) {
    s.settled_since_s = kNaN;
  } else if (std::isnan(s.settled_since_s)) {
    s.settled_since_s = t;
  }
  if (settled && !s.balancing && t - s.settled_since_s >= p.recover_hold_s - kTimeEps_s) {
    enter(s, RescueStateKind::idle, t);
    s.failed_attempts = 0;
    s.arms = {};
    s.detect_since_s = kNaN;
    o.outcome = RescueOutcome::recovered;
  } else if (t - s.state_since_s >= p.recover_timeout_s - kTimeEps_s) {
    fail(p, s, in, FailureKind::attitude, o);
  }
}

// backup -> retract once backup_distance_m behind the failure (or on the timeout).
void step_backup(const RescueParams& p, RescueState& s, const RescueInput& in, RescueOutput& o) {
  const double t = in.t_s;
  if (in.s_est_m <= s.s_failure_m - p.backup_distance_m || t - s.state_since_s >= p.backup_timeout_s - kTimeEps_s) {
    start_retract(s, in, o, !s.pre_lift_backup);  // the activation was logged when it began
    s.pre_lift_backup = false;
  }
}

// At most one transition, by the state in force.
void transition(const RescueParams& p, RescueState& s, const RescueInput& in, const Observations& ob, double dt_s,
                RescueOutput& o) {
  switch (s.kind) {
    case RescueStateKind::idle: step_idle(p, s, in, ob, dt_s); break;
    case RescueStateKind::detect: step_detect(p, s, in, ob, o); break;
    case RescueStateKind::retract: step_retract(p, s, in, ob, o); break;
    case RescueStateKind::pass: step_pass(p, s, in, ob, o); break;
    case RescueStateKind::extend: step_extend(p, s, in, ob, o); break;
    case RescueStateKind::recover: step_recover(p, s, in, o); break;
    case RescueStateKind::backup: step_backup(p, s, in, o); break;
    case RescueStateKind::stuck: o.outcome = RescueOutcome::stuck; break;
  }
}

// Balancing: the lift-off of wheel 1 while its arm is being folded (its angle lift_detect_rad below
// the baseline: the wall no longer sets it).
void update_lift_off(const RescueParams& p, RescueState& s, const RescueInput& in, RescueOutput& o) {
  if (p.two_wheel_balance && !s.balancing && s.arms[0] &&
      (s.kind == RescueStateKind::retract || s.kind == RescueStateKind::pass) &&
      in.arm_angle_rad[0] < s.beta_baseline_rad[0] - p.lift_detect_rad) {
    s.balancing = true;
    s.landed_since_s = kNaN;
    o.balance_started = true;
  }
}

// Predictive retract: the planned speed, braking so as to stand still predict_standoff_m before
// the nearest affected wheel's obstacle if the arm is late.
double predictive_retract_speed_mps(const RescueParams& p, const RescueState& s, const RescueInput& in) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (s.arms[i] && in.clearance[i].obstacle_ahead) nearest = std::min(nearest, in.clearance[i].distance_m);
  }
  const double room_m = nearest - p.predict_standoff_m;
  return room_m > 0.0 ? std::min(s.v_plan_mps, std::sqrt(2.0 * p.predict_brake_mps2 * room_m)) : 0.0;
}

// The arm commands and the speed override of the state now in force (docs/controllers.md section 5,
// "Outputs per state").
void write_commands(const RescueParams& p, const RescueState& s, const RescueInput& in, const Prediction& pr,
                    RescueOutput& o) {
  switch (s.kind) {
    case RescueStateKind::retract:
    case RescueStateKind::pass:
      for (int i = 0; i < 3; ++i) {
        if (!s.arms[i]) continue;
        o.arm_target_rad[i] = s.tension_relaxed[i]
                                  ? std::min(p.arm.beta_max_rad, in.arm_angle_rad[i] + p.tension_relax_rad)
                                  : s.beta_target_rad[i];
      }
      if (s.kind == RescueStateKind::pass) {
        o.speed_override_mps = p.pass_speed_mps;
      } else if (s.trigger == RescueTrigger::predicted) {
        o.speed_override_mps = predictive_retract_speed_mps(p, s, in);
      } else {
        o.speed_override_mps = 0.0;
      }
      break;
    case RescueStateKind::extend:
    case RescueStateKind::recover:
    case RescueStateKind::stuck:
      o.speed_override_mps = 0.0;
      break;
    case RescueStateKind::backup:
      o.speed_override_mps = -p.backup_speed_mps;
      break;
    case RescueStateKind::detect:
      // A balanced lift is made at pass speed, the balancer's design speed (a faster one can lean
      // the robot past the monitor's limit, docs/physics-findings.md section 9): slow down while it
      // is approached (never faster than the plan).
      if (p.two_wheel_balance && pr.candidate[0])
        o.speed_override_mps = std::min(p.pass_speed_mps, std::max(0.0, in.speed_reference_mps));
      break;
    case RescueStateKind::idle:
      break;
  }
}
}  // namespace

const char* to_string(RescueStateKind k) {
  switch (k) {
    case RescueStateKind::idle: return "idle";
    case RescueStateKind::detect: return "detect";
    case RescueStateKind::retract: return "retract";
    case RescueStateKind::pass: return "pass";
    case RescueStateKind::extend: return "extend";
    case RescueStateKind::recover: return "recover";
    case RescueStateKind::backup: return "backup";
    case RescueStateKind::stuck: return "stuck";
  }
  return "?";
}

const char* to_string(RescueTrigger t) {
  switch (t) {
    case RescueTrigger::none: return "none";
    case RescueTrigger::deviation: return "deviation";
    case RescueTrigger::current: return "current";
    case RescueTrigger::arm_angle: return "arm_angle";
    case RescueTrigger::predicted: return "predicted";
    case RescueTrigger::slip: return "slip";
  }
  return "?";
}

double wheel_reach_m(const ArmReachModel& m, double beta_rad) {
  return m.pivot_radius_m + m.arm_length_m * std::sin(beta_rad) + m.wheel_radius_m;
}

ArmTarget arm_angle_for_reach(const ArmReachModel& m, double reach_m) {
  check(m.arm_length_m > 0.0 && m.beta_min_rad < m.beta_max_rad && m.beta_max_rad <= M_PI / 2.0,
        "arm reach model: need L > 0 and beta_min < beta_max <= pi/2");
  ArmTarget a;
  const double r_min = wheel_reach_m(m, m.beta_min_rad), r_max = wheel_reach_m(m, m.beta_max_rad);
  if (reach_m <= r_min) {
    a.beta_rad = m.beta_min_rad;
    a.clamped = reach_m < r_min;
    a.shortfall_m = r_min - reach_m;
  } else if (reach_m >= r_max) {
    a.beta_rad = m.beta_max_rad;
    a.clamped = reach_m > r_max;
  } else {
    a.beta_rad = std::asin((reach_m - m.pivot_radius_m - m.wheel_radius_m) / m.arm_length_m);
  }
  return a;
}

ArmTarget arm_angle_for_clearance(const ArmReachModel& m, double r_wall_m, double height_m, double margin_m) {
  return arm_angle_for_reach(m, r_wall_m - height_m - margin_m);
}

int arm_for_deviation(const RescueParams& p, double pitch_rad, double yaw_rad) {
  const double ny = yaw_rad, nz = -pitch_rad;  // tilt direction in the body's (y, z)
  if (ny == 0.0 && nz == 0.0) return -1;
  int best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double score = std::cos(kWheelAngle_rad[i]) * ny + std::sin(kWheelAngle_rad[i]) * nz;
    if (score > best_score) {
      best_score = score;
      best = i;
    }
  }
  if (best == 0) {
    const double off_upper_rad = std::abs(std::atan2(nz, ny));  // angle from arm 1 (mu = 0)
    if (off_upper_rad > p.upper_arm_sector_rad) best = nz > 0.0 ? 1 : 2;  // mu = 120 deg is on +z
  }
  return best;
}

double lift_angle_rad(const RescueParams& p) { return p.arm.beta_min_rad; }

double predictive_trigger_distance_m(const RescueParams& p, double v_mps, double beta_now_rad, double beta_target_rad) {
  const double travel_rad = std::max(0.0, beta_now_rad - beta_target_rad);
  return p.predict_margin_m + std::max(0.0, v_mps) * travel_rad / p.arm_retract_rate_rad_s;
}

void validate(const RescueParams& p) {
  check(p.arm.arm_length_m > 0.0 && p.arm.beta_min_rad < p.arm.beta_max_rad && p.arm.beta_max_rad <= M_PI / 2.0,
        "rescue: arm model needs L > 0 and beta_min < beta_max <= pi/2");
  check(p.deviation_threshold_rad > 0.0 && p.current_threshold_A > 0.0 && p.arm_push_limit_rad > 0.0,
        "rescue: thresholds must be > 0");
  check(p.current_speed_drop_fraction > 0.0 && p.current_speed_drop_fraction < 1.0,
        "rescue: current_speed_drop_fraction in (0, 1)");
  check(p.arm_baseline_time_constant_s > 0.0 && p.detect_confirm_s >= 0.0, "rescue: detection times");
  check(p.min_obstacle_height_m >= 0.0 && p.predict_margin_m >= 0.0 && p.predict_standoff_m >= 0.0 &&
            p.predict_brake_mps2 > 0.0 &&
            p.clearance_margin_m >= 0.0 && p.reactive_height_m > 0.0,
        "rescue: predictive distances");
  check(p.arm_retract_rate_rad_s > 0.0 && p.retract_tolerance_rad >= 0.0 && p.retract_timeout_s > 0.0 &&
            p.tension_relax_rad >= 0.0 && p.tension_release_fraction > 0.0 && p.tension_release_fraction <= 1.0,
        "rescue: retract parameters");
  for (double b : p.max_retracted_time_s) check(b > 0.0, "rescue: max_retracted_time_s must be > 0");
  check(p.pass_speed_mps > 0.0 && p.pass_distance_m >= 0.0 && p.pass_stall_speed_fraction >= 0.0 &&
            p.pass_stall_s > 0.0,
        "rescue: pass parameters");
  check(p.extend_tolerance_rad >= 0.0 && p.extend_timeout_s > 0.0 && p.recover_angle_rad > 0.0 &&
            p.recover_rate_rad_s > 0.0 && p.recover_hold_s >= 0.0 && p.recover_timeout_s > 0.0,
        "rescue: extend/recover parameters");
  check(p.max_retries >= 0 && p.backup_distance_m >= 0.0 && p.backup_speed_mps > 0.0 && p.backup_timeout_s > 0.0,
        "rescue: failure parameters");
  check(p.upper_arm_sector_rad >= 0.0 && p.upper_arm_sector_rad <= M_PI / 3.0,
        "rescue: upper_arm_sector_rad in [0, 60] deg");
  check(p.lift_detect_rad > 0.0 && p.lift_tolerance_rad >= 0.0 && p.landing_tension_N > 0.0 && p.landing_hold_s >= 0.0 &&
            p.balanced_max_retracted_time_s > 0.0 && p.balanced_pass_distance_m >= 0.0,
        "rescue: two-wheel balance parameters");
}

RescueStep rescue_step(const RescueParams& p, const RescueState& state, const RescueInput& in) {
  RescueStep out{state, {}};
  RescueState& s = out.state;
  RescueOutput& o = out.output;
  if (!s.initialized) initialize(s, in);
  const double dt_s = in.t_s - s.t_prev_s;
  check(dt_s >= 0.0, "rescue machine: time went backwards");

  if (p.mode == RescueMode::off) {
    s.kind = RescueStateKind::idle;
  } else {
    Observations ob;
    ob.reactive = reactive_findings(p, s, in);
    ob.prediction = predict(p, s, in);
    if (s.kind == RescueStateKind::retract || s.kind == RescueStateKind::pass) update_tension(p, s, in);
    ob.landed_now = update_landing(p, s, in, o);
    transition(p, s, in, ob, dt_s, o);
    update_lift_off(p, s, in, o);
    write_commands(p, s, in, ob.prediction, o);
  }

  o.state = s.kind;
  o.active = is_active(s.kind);
  o.balance_two_wheels = s.balancing;
  o.activations = s.activations;
  s.t_prev_s = in.t_s;
  return out;
}

}  // namespace inpipe::control
