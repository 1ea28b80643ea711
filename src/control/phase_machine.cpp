#include "inpipe/control/phase_machine.hpp"

#include <algorithm>

#include "inpipe/core/error.hpp"

namespace inpipe::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Time comparisons allow for rounding of sums of control periods (0.01 is not a binary fraction).
constexpr double kTimeEps_s = 1e-9;

struct StopCandidate {
  StopTarget target = StopTarget::none;
  double stop_m = kInf;
};

bool junction_eligible(const PhaseState& s, const JunctionAhead& j) {
  return j.kind != JunctionAhead::none && j.s_end_m > s.completed_until_s_m;
}

// The nearer of the eligible junction's stop point and the goal.
StopCandidate nearest_stop(const PhaseParams& p, const PhaseState& s, const PhaseInput& in) {
  StopCandidate c;
  if (junction_eligible(s, in.junction)) c = {StopTarget::junction, junction_stop_point_m(p, in.junction)};
  if (std::isfinite(in.goal_s_m) && in.goal_s_m < c.stop_m) c = {StopTarget::goal, in.goal_s_m};
  return c;
}

// The stopped-and-stabilized hold with hysteresis. distance_m: to the stop point (-inf when position
// does not matter). Returns true once the hold has lasted stopped_hold_s.
bool update_hold(const PhaseParams& p, double& hold_since_s, const PhaseInput& in, double distance_m) {
  const double speed = std::abs(in.v_est_mps);
  const double angle = std::max(std::abs(in.pitch_rad), std::abs(in.yaw_rad));
  const bool angles_ok = angle <= p.stable_angle_rad;
  const bool place_ok = distance_m <= p.stop_tolerance_m;
  if (std::isnan(hold_since_s)) {
    if (speed <= p.stopped_speed_mps && angles_ok && place_ok) hold_since_s = in.t_s;
  } else if (speed > p.stopped_release_speed_mps || !angles_ok || !place_ok) {
    hold_since_s = kNaN;
  }
  return !std::isnan(hold_since_s) && in.t_s - hold_since_s >= p.stopped_hold_s - kTimeEps_s;
}

void check_junction(const JunctionAhead& j) {
  if (j.kind == JunctionAhead::none) return;
  check(std::isfinite(j.s_begin_m) && std::isfinite(j.s_end_m) && j.s_end_m >= j.s_begin_m,
        "phase machine: junction needs finite s_begin <= s_end");
  if (j.kind == JunctionAhead::bend) {
    check(j.bend_radius_m > 0.0, "phase machine: a bend needs bend_radius_m > 0");
    check(j.turn_toward_yz.norm() > 0.5, "phase machine: turn_toward_yz must be a unit vector");
  }
  if (j.kind == JunctionAhead::tee_branch) {
    check(j.angle_rad > 0.0, "phase machine: a tee branch needs angle_rad > 0");
    check(j.turn_toward_yz.norm() > 0.5, "phase machine: turn_toward_yz must be a unit vector");
  }
}

void finish_turn(PhaseState& s) {
  s.completed_until_s_m = s.junction.s_end_m;
  s.phase = Phase::straight;
  s.turn_step = TurnStep::none;
  s.target = StopTarget::none;
  s.hold_since_s = kNaN;
}

// straight -> approach once the nearest stop point is within approach_distance_m.
void step_straight(const PhaseParams& p, PhaseState& s, const PhaseInput& in) {
  const StopCandidate c = nearest_stop(p, s, in);
  if (c.target != StopTarget::none && c.stop_m - in.s_est_m <= p.approach_distance_m) {
    s.phase = Phase::approach;
    s.target = c.target;
    if (c.target == StopTarget::junction) s.junction = in.junction;
    s.hold_since_s = kNaN;
  }
}

// approach: back to straight when the stop point moved away (with hysteresis); once stopped there
// and held, done (the goal), blocked (a bore too narrow) or the junction's turn.
void step_approach(const PhaseParams& p, PhaseState& s, const PhaseInput& in) {
  const StopCandidate c = nearest_stop(p, s, in);
  const double d = c.stop_m - in.s_est_m;
  if (c.target == StopTarget::none || d > p.approach_distance_m + p.approach_hysteresis_m) {
    s.phase = Phase::straight;
    s.target = StopTarget::none;
    s.hold_since_s = kNaN;
    return;
  }
  if (c.target != s.target) s.hold_since_s = kNaN;
  s.target = c.target;
  if (c.target == StopTarget::junction) s.junction = in.junction;
  if (update_hold(p, s.hold_since_s, in, d)) {
    s.hold_since_s = kNaN;
    if (c.target == StopTarget::goal) {
      s.phase = Phase::done;
    } else if (junction_blocked(p, s.junction)) {
      s.phase = Phase::blocked;
    } else {
      s.phase = Phase::turn;
      s.turn_step = s.junction.kind == JunctionAhead::tee_branch ? TurnStep::rotate : TurnStep::drive_through;
      s.rotate_elapsed_s = 0.0;
    }
  }
}

// turn: drive_through ends at the junction's end; rotate -> settle -> exit -> straight at a tee branch.
void step_turn(const PhaseParams& p, PhaseState& s, const PhaseInput& in) {
  const JunctionAhead& j = s.junction;
  switch (s.turn_step) {
    case TurnStep::drive_through:
      if (in.s_est_m >= j.s_end_m) finish_turn(s);
      break;
    case TurnStep::rotate:
      if (s.rotate_elapsed_s >= j.angle_rad / p.branch_rotation_rate_rad_s - kTimeEps_s) {
        s.turn_step = TurnStep::settle;
        s.hold_since_s = kNaN;
      }
      break;
    case TurnStep::settle:
      if (update_hold(p, s.hold_since_s, in, -kInf)) {
        s.turn_step = TurnStep::exit;
        s.hold_since_s = kNaN;
      }
      break;
    case TurnStep::exit:
      if (in.s_est_m >= j.s_end_m + p.branch_exit_distance_m) finish_turn(s);
      break;
    case TurnStep::none:
      check(false, "phase machine: turn without a turn step");
  }
}

// At most one transition: done and blocked absorb; rescue is entered from any other phase and
// left to the phase it interrupted (hold timers and the speed ramp restart).
void transition(const PhaseParams& p, PhaseState& s, const PhaseInput& in) {
  if (s.phase == Phase::done || s.phase == Phase::blocked) return;
  if (s.phase == Phase::rescue) {
    if (!in.rescue_active) {
      s.phase = s.resume_phase;
      s.hold_since_s = kNaN;
      s.v_ref_prev_mps = 0.0;
    }
    return;
  }
  if (in.rescue_active) {
    s.resume_phase = s.phase;
    s.phase = Phase::rescue;
    return;
  }
  switch (s.phase) {
    case Phase::straight: step_straight(p, s, in); break;
    case Phase::approach: step_approach(p, s, in); break;
    case Phase::turn: step_turn(p, s, in); break;
    default: break;
  }
}

// The speed target (before the ramp) and the attitude-rate feed-forward of a phase.
struct Command {
  double v_target_mps = 0.0;
  Eigen::Vector2d ff = Eigen::Vector2d::Zero();  // (pitch rate, yaw rate), body frame
};

Command turn_command(const PhaseParams& p, const PhaseState& s, const PhaseInput& in, PhaseOutput& o) {
  Command cmd;
  const JunctionAhead& j = s.junction;
  switch (s.turn_step) {
    case TurnStep::drive_through:
      cmd.v_target_mps = p.turn_speed_mps;
      if (j.kind == JunctionAhead::bend) {
        cmd.v_target_mps = std::min(cmd.v_target_mps, p.max_turn_rate_rad_s * j.bend_radius_m);
        if (in.s_est_m >= j.s_begin_m && in.s_est_m < j.s_end_m) {
          const double rate = std::clamp(in.v_est_mps / j.bend_radius_m, -p.max_turn_rate_rad_s,
                                         p.max_turn_rate_rad_s);
          cmd.ff = turn_rate_split(rate, j.turn_toward_yz, in.roll_rad);
        }
      }
      break;
    case TurnStep::rotate:
      cmd.ff = turn_rate_split(p.branch_rotation_rate_rad_s, j.turn_toward_yz, in.roll_rad);
      o.turn_angle_done_rad = std::min(j.angle_rad, p.branch_rotation_rate_rad_s * s.rotate_elapsed_s);
      break;
    case TurnStep::settle:
      o.turn_angle_done_rad = j.angle_rad;
      break;
    case TurnStep::exit:
      cmd.v_target_mps = p.turn_speed_mps;
      o.turn_angle_done_rad = j.angle_rad;
      break;
    case TurnStep::none:
      break;
  }
  return cmd;
}

// The command of the phase now in force; approach and turn also fill in their outputs.
Command phase_command(const PhaseParams& p, const PhaseState& s, const PhaseInput& in, PhaseOutput& o) {
  Command cmd;
  switch (s.phase) {
    case Phase::straight:
      cmd.v_target_mps = p.cruise_speed_mps;
      break;
    case Phase::approach: {
      const StopCandidate c = nearest_stop(p, s, in);
      o.distance_to_stop_m = c.stop_m - in.s_est_m;
      cmd.v_target_mps = approach_speed_mps(p, o.distance_to_stop_m);
      break;
    }
    case Phase::turn:
      cmd = turn_command(p, s, in, o);
      break;
    case Phase::rescue:
    case Phase::blocked:
    case Phase::done:
      break;
  }
  return cmd;
}

}  // namespace

const char* to_string(Phase p) {
  switch (p) {
    case Phase::straight: return "straight";
    case Phase::approach: return "approach";
    case Phase::turn: return "turn";
    case Phase::rescue: return "rescue";
    case Phase::blocked: return "blocked";
    case Phase::done: return "done";
  }
  return "?";
}

const char* to_string(TurnStep t) {
  switch (t) {
    case TurnStep::none: return "none";
    case TurnStep::drive_through: return "drive_through";
    case TurnStep::rotate: return "rotate";
    case TurnStep::settle: return "settle";
    case TurnStep::exit: return "exit";
  }
  return "?";
}

void validate(const PhaseParams& p) {
  check(p.cruise_speed_mps > 0.0 && p.acceleration_mps2 > 0.0 && p.creep_speed_mps > 0.0 &&
            p.turn_speed_mps > 0.0,
        "phase machine: speeds and acceleration must be > 0");
  check(p.creep_speed_mps <= p.cruise_speed_mps, "phase machine: creep speed must not exceed cruise");
  check(p.creep_distance_m >= 0.0 && p.stop_before_junction_m >= 0.0 && p.stop_tolerance_m >= 0.0 &&
            p.approach_hysteresis_m >= 0.0 && p.branch_exit_distance_m >= 0.0 && p.stopped_hold_s >= 0.0,
        "phase machine: distances and hold time must be >= 0");
  check(p.stopped_speed_mps > 0.0 && p.stopped_release_speed_mps >= p.stopped_speed_mps,
        "phase machine: need 0 < stopped_speed <= stopped_release_speed");
  check(p.stable_angle_rad > 0.0 && p.max_turn_rate_rad_s > 0.0 && p.branch_rotation_rate_rad_s > 0.0,
        "phase machine: angle tolerance and rates must be > 0");
  check(p.min_bore_radius_m >= 0.0, "phase machine: min_bore_radius_m must be >= 0");
  const double braking_m =
      p.cruise_speed_mps * p.cruise_speed_mps / (2.0 * p.acceleration_mps2) + p.creep_distance_m;
  check(p.approach_distance_m >= braking_m - 1e-12,
        "phase machine: approach_distance_m shorter than the braking curve from cruise");
}

Eigen::Vector2d turn_rate_split(double rate_rad_s, const Eigen::Vector2d& toward_yz, double roll_rad) {
  const double n = toward_yz.norm();
  check(n > 0.0, "turn_rate_split: direction must be nonzero");
  const Eigen::Vector2d d = toward_yz / n;
  // d_B = Rx(roll)^T d_P
  const double c = std::cos(roll_rad), s = std::sin(roll_rad);
  const double dy = c * d.x() + s * d.y();
  const double dz = -s * d.x() + c * d.y();
  // omega = rate (x cross d) = rate (0, -d_z, d_y)
  return Eigen::Vector2d(-rate_rad_s * dz, rate_rad_s * dy);
}

double approach_speed_mps(const PhaseParams& p, double d) {
  if (!(d > 0.0)) return 0.0;
  const double a2 = 2.0 * p.acceleration_mps2;
  const double final_brake = std::min(p.creep_speed_mps, std::sqrt(a2 * d));
  const double to_creep = d > p.creep_distance_m ? std::sqrt(a2 * (d - p.creep_distance_m)) : 0.0;
  return std::min(p.cruise_speed_mps, std::max(final_brake, to_creep));
}

bool junction_blocked(const PhaseParams& p, const JunctionAhead& j) {
  return j.kind != JunctionAhead::none && j.bore_after_m < p.min_bore_radius_m;
}

double junction_stop_point_m(const PhaseParams& p, const JunctionAhead& j) {
  if (junction_blocked(p, j)) return j.s_begin_m - p.stop_before_junction_m;
  switch (j.kind) {
    case JunctionAhead::none: return kInf;
    case JunctionAhead::tee_branch: return j.s_end_m;
    default: return j.s_begin_m - p.stop_before_junction_m;
  }
}

PhaseStep phase_step(const PhaseParams& p, const PhaseState& state, const PhaseInput& in) {
  PhaseStep out{state, {}};
  PhaseState& s = out.state;
  if (!s.initialized) {
    s.initialized = true;
    s.t_prev_s = in.t_s;
  }
  const double dt_s = in.t_s - s.t_prev_s;
  check(dt_s >= 0.0, "phase machine: time went backwards");
  check(std::isfinite(in.s_est_m) && std::isfinite(in.v_est_mps), "phase machine: non-finite s or v");
  check_junction(in.junction);

  // The rotation commanded over the last period happened, whatever this step decides.
  if (s.phase == Phase::turn && s.turn_step == TurnStep::rotate) s.rotate_elapsed_s += dt_s;

  transition(p, s, in);

  PhaseOutput& o = out.output;
  const Command cmd = phase_command(p, s, in, o);
  // Increases are limited to acceleration_mps2; decreases are immediate.
  const double v_target = cmd.v_target_mps;
  double v_out = v_target;
  if (v_target > s.v_ref_prev_mps) v_out = std::min(v_target, s.v_ref_prev_mps + p.acceleration_mps2 * dt_s);

  o.phase = s.phase;
  o.turn_step = s.phase == Phase::turn ? s.turn_step : TurnStep::none;
  o.speed_reference_mps = v_out;
  o.pitch_rate_ff_rad_s = cmd.ff.x();
  o.yaw_rate_ff_rad_s = cmd.ff.y();
  s.t_prev_s = in.t_s;
  s.v_ref_prev_mps = v_out;
  return out;
}

}  // namespace inpipe::control
