// The multi-phase motion controller on made-up observations: a scripted route (bend, tee branch,
// tee run, reducer, goal) driven by a robot that tracks the speed reference perfectly, and single
// steps against hand-computed outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "inpipe/control/phase_machine.hpp"

namespace inpipe::control {
namespace {

constexpr double kDt = 0.01;  // assumed 100 Hz control loop, as the stabilizer tests
const double kDeg = M_PI / 180.0;

JunctionAhead bend(double s_begin, double radius, double angle, Eigen::Vector2d toward) {
  JunctionAhead j;
  j.kind = JunctionAhead::bend;
  j.s_begin_m = s_begin;
  j.s_end_m = s_begin + radius * angle;
  j.angle_rad = angle;
  j.bend_radius_m = radius;
  j.turn_toward_yz = toward;
  return j;
}

JunctionAhead straight_kind(JunctionAhead::Kind k, double s_begin, double s_end) {
  JunctionAhead j;
  j.kind = k;
  j.s_begin_m = s_begin;
  j.s_end_m = s_end;
  return j;
}

// ---------------------------------------------------------------------------------------------
// Profile and split, by hand.

TEST(PhaseMachine, ApproachSpeedProfileByHand) {
  const PhaseParams p;  // cruise 0.2, a 0.2, creep 0.05 over the last 0.05 m
  EXPECT_EQ(approach_speed_mps(p, 0.0), 0.0);
  EXPECT_EQ(approach_speed_mps(p, -0.01), 0.0);
  EXPECT_NEAR(approach_speed_mps(p, 0.001), std::sqrt(0.4 * 0.001), 1e-15);     // 0.02: final brake
  EXPECT_NEAR(approach_speed_mps(p, 0.05), 0.05, 1e-15);                        // creep
  EXPECT_NEAR(approach_speed_mps(p, 0.06), std::sqrt(0.4 * 0.01), 1e-15);       // 0.0632: braking to creep
  EXPECT_NEAR(approach_speed_mps(p, 0.10), std::sqrt(0.02), 1e-15);             // 0.1414
  EXPECT_NEAR(approach_speed_mps(p, 0.15), 0.2, 1e-15);                         // reaches cruise
  EXPECT_NEAR(approach_speed_mps(p, 0.30), 0.2, 1e-15);
  double prev = 0.0;
  for (int k = 0; k <= 400; ++k) {  // continuous enough and non-decreasing in d
    const double v = approach_speed_mps(p, 0.001 * k);
    EXPECT_GE(v, prev - 1e-15);
    EXPECT_LE(v - prev, 0.021);
    prev = v;
  }
}

TEST(PhaseMachine, TurnRateSplitByHand) {
  // omega = rate (x cross d) = rate (0, -d_z, d_y): (pitch, yaw) = (-rate d_z, rate d_y).
  const double r = 0.1;
  const double h = std::sqrt(0.5);
  const Eigen::Vector2d up = turn_rate_split(r, {1, 0});
  EXPECT_NEAR(up.x(), 0.0, 1e-15);
  EXPECT_NEAR(up.y(), 0.1, 1e-15);
  const Eigen::Vector2d left = turn_rate_split(r, {0, -1});  // network_spec: -pi/2 = left = -z
  EXPECT_NEAR(left.x(), 0.1, 1e-15);
  EXPECT_NEAR(left.y(), 0.0, 1e-15);
  const Eigen::Vector2d right = turn_rate_split(r, {0, 1});
  EXPECT_NEAR(right.x(), -0.1, 1e-15);
  const Eigen::Vector2d down = turn_rate_split(r, {-1, 0});
  EXPECT_NEAR(down.y(), -0.1, 1e-15);
  const Eigen::Vector2d up_right = turn_rate_split(r, {h, h});  // turn_toward = 45 deg
  EXPECT_NEAR(up_right.x(), -0.1 * h, 1e-15);
  EXPECT_NEAR(up_right.y(), 0.1 * h, 1e-15);
  const Eigen::Vector2d up_left = turn_rate_split(r, {h, -h});
  EXPECT_NEAR(up_left.x(), 0.1 * h, 1e-15);
  EXPECT_NEAR(up_left.y(), 0.1 * h, 1e-15);
  // Body rolled 90 deg (body y along pipe z): pipe "up" is body -z, so turning up about z_P is a
  // rotation about body +y: pitch rate +rate.
  const Eigen::Vector2d up_rolled = turn_rate_split(r, {1, 0}, M_PI / 2.0);
  EXPECT_NEAR(up_rolled.x(), 0.1, 1e-15);
  EXPECT_NEAR(up_rolled.y(), 0.0, 1e-15);
}

// A state in the middle of a bend, driving through it.
PhaseState in_bend(const JunctionAhead& j) {
  PhaseState st;
  st.initialized = true;
  st.phase = Phase::turn;
  st.turn_step = TurnStep::drive_through;
  st.junction = j;
  st.target = StopTarget::junction;
  st.v_ref_prev_mps = 0.05;
  return st;
}

TEST(PhaseMachine, BendFeedForwardIsSpeedOverRadiusSplitByDirection) {
  // v = 0.05 m/s in a bend of R_b = 0.5 m: 0.1 rad/s about x cross d.
  const PhaseParams p;
  const double h = std::sqrt(0.5);
  struct Case {
    Eigen::Vector2d toward;
    double pitch, yaw;
  } cases[] = {{{1, 0}, 0.0, 0.1}, {{0, -1}, 0.1, 0.0}, {{h, h}, -0.1 * h, 0.1 * h}};
  for (const Case& c : cases) {
    const JunctionAhead j = bend(2.0, 0.5, M_PI / 2.0, c.toward);
    PhaseInput in;
    in.t_s = 0.01;
    in.s_est_m = 2.3;
    in.v_est_mps = 0.05;
    in.junction = j;
    const PhaseStep st = phase_step(p, in_bend(j), in);
    EXPECT_EQ(st.output.phase, Phase::turn);
    EXPECT_NEAR(st.output.pitch_rate_ff_rad_s, c.pitch, 1e-15);
    EXPECT_NEAR(st.output.yaw_rate_ff_rad_s, c.yaw, 1e-15);
    EXPECT_NEAR(st.output.speed_reference_mps, 0.05, 1e-15);
    // Before the bend's first ring (still on the straight after the stop point): no feed-forward.
    in.s_est_m = 1.95;
    const PhaseStep before = phase_step(p, in_bend(j), in);
    EXPECT_EQ(before.output.pitch_rate_ff_rad_s, 0.0);
    EXPECT_EQ(before.output.yaw_rate_ff_rad_s, 0.0);
  }
}

TEST(PhaseMachine, TightBendLimitsSpeedAndRate) {
  // R_b = 0.2 m: the speed is held to max_rate * R_b = 10 deg/s * 0.2 = 0.034907 m/s, and a measured
  // 0.05 m/s (0.25 rad/s) is clamped to 10 deg/s = 0.174533 rad/s.
  const PhaseParams p;
  const JunctionAhead j = bend(2.0, 0.2, M_PI / 2.0, {1, 0});
  PhaseInput in;
  in.t_s = 0.01;
  in.s_est_m = 2.1;
  in.v_est_mps = 0.05;
  in.junction = j;
  const PhaseStep st = phase_step(p, in_bend(j), in);
  EXPECT_NEAR(st.output.speed_reference_mps, 10.0 * kDeg * 0.2, 1e-15);
  EXPECT_NEAR(st.output.yaw_rate_ff_rad_s, 10.0 * kDeg, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// The scripted route.

struct LogEntry {
  double t, s, v;
  PhaseOutput out;
};

struct Route {
  std::vector<JunctionAhead> junctions;
  double goal_s_m = 10.0;
  // The map reports the first junction that ends less than 0.3 m behind the robot: it keeps
  // reporting a junction the robot has just passed, which the machine must ignore.
  JunctionAhead ahead(double s) const {
    for (const JunctionAhead& j : junctions) {
      if (j.s_end_m + 0.3 > s) return j;
    }
    return JunctionAhead{};
  }
};

// A robot that tracks the speed reference exactly (v = last v_ref, s += v dt), attitude zero.
std::vector<LogEntry> drive(const PhaseParams& p, const Route& route, double t_end_s) {
  std::vector<LogEntry> log;
  PhaseState st;
  st.v_ref_prev_mps = p.cruise_speed_mps;  // already cruising at t = 0
  double s = 0.0, v = p.cruise_speed_mps;
  const int n = static_cast<int>(t_end_s / kDt);
  for (int k = 0; k <= n; ++k) {
    PhaseInput in;
    in.t_s = k * kDt;
    in.s_est_m = s;
    in.v_est_mps = v;
    in.junction = route.ahead(s);
    in.goal_s_m = route.goal_s_m;
    const PhaseStep step = phase_step(p, st, in);
    st = step.state;
    log.push_back({in.t_s, s, v, step.output});
    v = step.output.speed_reference_mps;
    s += v * kDt;
  }
  return log;
}

// Index of the first entry at or after `from` whose phase/turn step differs from the previous one.
size_t next_change(const std::vector<LogEntry>& log, size_t from) {
  for (size_t i = std::max<size_t>(from, 1); i < log.size(); ++i) {
    if (log[i].out.phase != log[i - 1].out.phase || log[i].out.turn_step != log[i - 1].out.turn_step) return i;
  }
  return log.size();
}

TEST(PhaseMachine, ScriptedRouteTransitionsAtTheRightPlaces) {
  const PhaseParams p;
  Route route;
  const double bend_end = 2.0 + 0.5 * M_PI / 2.0;  // 2.785398
  JunctionAhead tee_branch = straight_kind(JunctionAhead::tee_branch, 4.0, 4.2);  // centre at 4.2
  tee_branch.angle_rad = M_PI / 2.0;
  tee_branch.turn_toward_yz = {0, -1};  // left
  route.junctions = {bend(2.0, 0.5, M_PI / 2.0, {1, 0}), tee_branch,
                     straight_kind(JunctionAhead::tee_run, 6.0, 6.4),
                     straight_kind(JunctionAhead::reducer, 8.0, 8.3)};
  route.goal_s_m = 10.0;
  const std::vector<LogEntry> log = drive(p, route, 120.0);
  ASSERT_EQ(log.back().out.phase, Phase::done);

  const double step_m = p.cruise_speed_mps * kDt;  // 2 mm per step at cruise
  size_t i = 0;
  // Approach begins when the stop point is 0.3 m ahead; a stop is within 1 cm of the stop point
  // with the speed at most 5 mm/s, held 0.2 s.
  auto expect_approach_and_stop = [&](double stop_m, Phase next, TurnStep next_step, const char* what) {
    i = next_change(log, i + 1);
    ASSERT_LT(i, log.size()) << what;
    EXPECT_EQ(log[i].out.phase, Phase::approach) << what;
    EXPECT_GE(log[i].s, stop_m - 0.3 - 1e-9) << what;
    EXPECT_LT(log[i].s, stop_m - 0.3 + step_m + 1e-9) << what;
    // The reference starts at cruise (no step) and only ramps down until the stop.
    EXPECT_NEAR(log[i].out.speed_reference_mps, p.cruise_speed_mps, 1e-12) << what;
    const size_t a = i;
    i = next_change(log, i + 1);
    ASSERT_LT(i, log.size()) << what;
    for (size_t k = a + 1; k < i; ++k) {
      EXPECT_LE(log[k].out.speed_reference_mps, log[k - 1].out.speed_reference_mps + 1e-15) << what;
    }
    EXPECT_NEAR(log[i - 1].out.speed_reference_mps, 0.0, 0.005) << what;
    EXPECT_EQ(log[i].out.phase, next) << what;
    EXPECT_EQ(log[i].out.turn_step, next_step) << what;
    EXPECT_LE(std::abs(log[i].s - stop_m), 0.01) << what;
    EXPECT_LE(std::abs(log[i].v), 0.005) << what;
    // Stopped for the hold time before leaving approach.
    size_t first_slow = i;
    while (first_slow > a && std::abs(log[first_slow - 1].v) <= 0.005) --first_slow;
    EXPECT_GE(log[i].t - log[first_slow].t, p.stopped_hold_s - 1e-9) << what;
  };
  auto expect_leave_at = [&](double s_end, const char* what) {
    i = next_change(log, i + 1);
    ASSERT_LT(i, log.size()) << what;
    EXPECT_EQ(log[i].out.phase, Phase::straight) << what;
    EXPECT_GE(log[i].s, s_end - 1e-12) << what;
    EXPECT_LT(log[i].s, s_end + p.turn_speed_mps * kDt + 1e-9) << what;
  };

  // Bend: stop 0.12 m before its start, drive through with v / R_b about z (turning up), leave at its end.
  expect_approach_and_stop(2.0 - 0.12, Phase::turn, TurnStep::drive_through, "bend");
  const size_t bend_turn = i;
  expect_leave_at(bend_end, "bend");
  int checked = 0;
  for (size_t k = bend_turn; k < i; ++k) {
    const LogEntry& e = log[k];
    if (e.s >= 2.0 && e.s < bend_end) {
      EXPECT_NEAR(e.out.yaw_rate_ff_rad_s, e.v / 0.5, 1e-12);
      EXPECT_EQ(e.out.pitch_rate_ff_rad_s, 0.0);
      if (std::abs(e.v - 0.05) < 1e-12) {
        EXPECT_NEAR(e.out.yaw_rate_ff_rad_s, 0.1, 1e-12);
        ++checked;
      }
    } else {
      EXPECT_EQ(e.out.yaw_rate_ff_rad_s, 0.0);
    }
  }
  EXPECT_GT(checked, 100);

  // Tee branch: stop at the tee centre, rotate 90 deg left at 10 deg/s (9 s), settle, drive 0.24 m
  // into the branch.
  expect_approach_and_stop(4.2, Phase::turn, TurnStep::rotate, "tee branch");
  const size_t rot = i;
  EXPECT_NEAR(log[rot].out.pitch_rate_ff_rad_s, 10.0 * kDeg, 1e-15);
  EXPECT_EQ(log[rot].out.yaw_rate_ff_rad_s, 0.0);
  EXPECT_EQ(log[rot].out.speed_reference_mps, 0.0);
  i = next_change(log, i + 1);
  EXPECT_EQ(log[i].out.turn_step, TurnStep::settle);
  EXPECT_NEAR(log[i].t - log[rot].t, 9.0, kDt + 1e-9);
  EXPECT_NEAR(log[i].out.turn_angle_done_rad, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(log[i - 1].out.turn_angle_done_rad, M_PI / 2.0, 10.0 * kDeg * kDt + 1e-9);
  EXPECT_EQ(log[i].out.pitch_rate_ff_rad_s, 0.0);
  const size_t settle = i;
  i = next_change(log, i + 1);
  EXPECT_EQ(log[i].out.turn_step, TurnStep::exit);
  // One transition per step: the hold is first checked on the step after settle begins.
  EXPECT_NEAR(log[i].t - log[settle].t, p.stopped_hold_s + kDt, 1e-9);
  expect_leave_at(4.2 + 0.24, "tee branch");

  // Tee run and reducer: stop before, cross at turn speed with no feed-forward.
  expect_approach_and_stop(6.0 - 0.12, Phase::turn, TurnStep::drive_through, "tee run");
  const size_t run_turn = i;
  expect_leave_at(6.4, "tee run");
  for (size_t k = run_turn; k < i; ++k) EXPECT_EQ(log[k].out.yaw_rate_ff_rad_s + log[k].out.pitch_rate_ff_rad_s, 0.0);
  expect_approach_and_stop(8.0 - 0.12, Phase::turn, TurnStep::drive_through, "reducer");
  expect_leave_at(8.3, "reducer");

  // Goal: approach, stop at it, done for good.
  expect_approach_and_stop(10.0, Phase::done, TurnStep::none, "goal");
  EXPECT_EQ(next_change(log, i + 1), log.size());
}

// ---------------------------------------------------------------------------------------------
// Single steps.

PhaseInput at(double t, double s, double v, const JunctionAhead& j) {
  PhaseInput in;
  in.t_s = t;
  in.s_est_m = s;
  in.v_est_mps = v;
  in.junction = j;
  return in;
}

TEST(PhaseMachine, StaysInApproachUntilStoppedAndHeld) {
  const PhaseParams p;
  const JunctionAhead j = straight_kind(JunctionAhead::tee_run, 3.0, 3.4);  // stop point 2.88
  PhaseState st;
  st = phase_step(p, st, at(0.0, 2.6, 0.2, j)).state;  // d = 0.28 -> approach
  ASSERT_EQ(st.phase, Phase::approach);
  // At the stop point but still moving at 2 cm/s: stays.
  for (int k = 1; k <= 50; ++k) {
    st = phase_step(p, st, at(k * kDt, 2.879, 0.02, j)).state;
    ASSERT_EQ(st.phase, Phase::approach);
  }
  // Slow (4 mm/s) from t = 1.0; a wobble to 8 mm/s (between the 5 mm/s threshold and the 10 mm/s
  // release) does not restart the hold; 12 mm/s does.
  st = phase_step(p, st, at(1.00, 2.880, 0.004, j)).state;
  st = phase_step(p, st, at(1.10, 2.880, 0.008, j)).state;
  EXPECT_EQ(st.phase, Phase::approach);
  st = phase_step(p, st, at(1.19, 2.880, 0.004, j)).state;
  EXPECT_EQ(st.phase, Phase::approach);  // 0.19 s < 0.2 s
  st = phase_step(p, st, at(1.20, 2.880, 0.004, j)).state;
  EXPECT_EQ(st.phase, Phase::turn);  // held 0.2 s since 1.00

  // Again, with a release in between.
  PhaseState st2;
  st2 = phase_step(p, st2, at(0.0, 2.6, 0.2, j)).state;
  st2 = phase_step(p, st2, at(1.00, 2.880, 0.0, j)).state;
  st2 = phase_step(p, st2, at(1.10, 2.880, 0.012, j)).state;  // release
  st2 = phase_step(p, st2, at(1.20, 2.880, 0.0, j)).state;    // hold restarts here
  EXPECT_EQ(st2.phase, Phase::approach);
  st2 = phase_step(p, st2, at(1.39, 2.880, 0.0, j)).state;
  EXPECT_EQ(st2.phase, Phase::approach);
  st2 = phase_step(p, st2, at(1.40, 2.880, 0.0, j)).state;
  EXPECT_EQ(st2.phase, Phase::turn);

  // Stopped but 2 cm short of the stop point (tolerance 1 cm), or tilted 3 deg: stays.
  PhaseState st3;
  st3 = phase_step(p, st3, at(0.0, 2.6, 0.2, j)).state;
  for (int k = 1; k <= 100; ++k) st3 = phase_step(p, st3, at(k * kDt, 2.86, 0.0, j)).state;
  EXPECT_EQ(st3.phase, Phase::approach);
  PhaseInput tilted = at(2.0, 2.88, 0.0, j);
  tilted.pitch_rad = 3.0 * kDeg;
  for (int k = 0; k < 100; ++k) {
    tilted.t_s = 2.0 + k * kDt;
    st3 = phase_step(p, st3, tilted).state;
  }
  EXPECT_EQ(st3.phase, Phase::approach);
}

TEST(PhaseMachine, ApproachHysteresis) {
  const PhaseParams p;  // approach 0.3 m, hysteresis 0.05 m
  PhaseState st;
  PhaseInput in = at(0.0, 0.0, 0.2, {});
  in.goal_s_m = 0.30;
  st = phase_step(p, st, in).state;
  EXPECT_EQ(st.phase, Phase::approach);  // d = 0.30 <= 0.30
  in.t_s = 0.01;
  in.goal_s_m = 0.34;  // the map moves the goal: 0.34 <= 0.35, stays
  st = phase_step(p, st, in).state;
  EXPECT_EQ(st.phase, Phase::approach);
  in.t_s = 0.02;
  in.goal_s_m = 0.36;
  st = phase_step(p, st, in).state;
  EXPECT_EQ(st.phase, Phase::straight);
  in.t_s = 0.03;
  in.goal_s_m = 0.31;  // straight -> approach needs <= 0.30
  st = phase_step(p, st, in).state;
  EXPECT_EQ(st.phase, Phase::straight);
}

TEST(PhaseMachine, RescuePreemptsAndReturns) {
  const PhaseParams p;
  const JunctionAhead j = straight_kind(JunctionAhead::reducer, 3.0, 3.3);
  // From straight.
  PhaseState st;
  st.v_ref_prev_mps = 0.2;
  st = phase_step(p, st, at(0.0, 1.0, 0.2, j)).state;
  ASSERT_EQ(st.phase, Phase::straight);
  PhaseInput r = at(0.01, 1.002, 0.2, j);
  r.rescue_active = true;
  PhaseStep step = phase_step(p, st, r);
  EXPECT_EQ(step.output.phase, Phase::rescue);
  EXPECT_EQ(step.output.speed_reference_mps, 0.0);
  step = phase_step(p, step.state, at(0.02, 1.002, 0.0, j));
  EXPECT_EQ(step.output.phase, Phase::straight);
  // The ramp restarts from 0: 0.2 m/s^2 * 0.01 s = 0.002 m/s, then + 0.2 * 0.1 = 0.022 m/s.
  EXPECT_NEAR(step.output.speed_reference_mps, 0.002, 1e-15);
  step = phase_step(p, step.state, at(0.12, 1.002, 0.0, j));
  EXPECT_NEAR(step.output.speed_reference_mps, 0.022, 1e-15);

  // From approach, back to approach.
  st = PhaseState{};
  st = phase_step(p, st, at(0.0, 2.7, 0.1, j)).state;
  ASSERT_EQ(st.phase, Phase::approach);
  r = at(0.01, 2.7, 0.1, j);
  r.rescue_active = true;
  st = phase_step(p, st, r).state;
  EXPECT_EQ(st.phase, Phase::rescue);
  st = phase_step(p, st, at(0.02, 2.75, 0.0, j)).state;
  EXPECT_EQ(st.phase, Phase::approach);

  // During a tee rotation: the rotation pauses and resumes where it stopped (9 s of rotating in all).
  JunctionAhead tee = straight_kind(JunctionAhead::tee_branch, 5.0, 5.2);
  tee.angle_rad = M_PI / 2.0;
  tee.turn_toward_yz = {1, 0};
  PhaseState rs;
  rs.initialized = true;
  rs.phase = Phase::turn;
  rs.turn_step = TurnStep::rotate;
  rs.junction = tee;
  double t = 0.0;
  for (; t < 3.0 - 1e-9; t += 1.0) rs = phase_step(p, rs, at(t, 5.2, 0.0, tee)).state;  // t = 0, 1, 2
  PhaseInput during = at(3.0, 5.2, 0.0, tee);
  during.rescue_active = true;
  rs = phase_step(p, rs, during).state;  // 3 s rotated, then rescue
  during.t_s = 7.0;
  rs = phase_step(p, rs, during).state;
  EXPECT_EQ(rs.phase, Phase::rescue);
  PhaseStep back = phase_step(p, rs, at(8.0, 5.2, 0.0, tee));  // resumes; 3 s done
  EXPECT_EQ(back.output.turn_step, TurnStep::rotate);
  EXPECT_NEAR(back.output.turn_angle_done_rad, 30.0 * kDeg, 1e-12);
  back = phase_step(p, back.state, at(13.0, 5.2, 0.0, tee));  // 8 s
  EXPECT_EQ(back.output.turn_step, TurnStep::rotate);
  back = phase_step(p, back.state, at(14.0, 5.2, 0.0, tee));  // 9 s
  EXPECT_EQ(back.output.turn_step, TurnStep::settle);
}

TEST(PhaseMachine, DoneIsAbsorbing) {
  const PhaseParams p;
  PhaseState st;
  st.phase = Phase::done;
  PhaseInput in = at(0.0, 10.0, 0.0, {});
  in.rescue_active = true;
  in.goal_s_m = 20.0;
  const PhaseStep step = phase_step(p, st, in);
  EXPECT_EQ(step.output.phase, Phase::done);
  EXPECT_EQ(step.output.speed_reference_mps, 0.0);
}

TEST(PhaseMachine, ValidateRejectsAnApproachShorterThanTheBrakingCurve) {
  PhaseParams p;
  EXPECT_NO_THROW(validate(p));
  p.cruise_speed_mps = 0.4;  // needs 0.16 / 0.4 + 0.05 = 0.45 m > 0.3 m
  EXPECT_THROW(validate(p), std::logic_error);
  p.approach_distance_m = 0.45;
  EXPECT_NO_THROW(validate(p));
}

// A junction into a bore narrower than the wheels fit in (a 12 in tee branch, 152.4 mm, for the
// 14 in module's 170.1 mm of folded reach): the machine stops 0.12 m before the junction's start,
// not at the tee centre past the opening, and stays blocked (stopped) whatever comes after.
TEST(PhaseMachine, StopsBlockedBeforeAJunctionTooNarrowToEnter) {
  PhaseParams p;
  p.min_bore_radius_m = 0.1701;
  Route route;
  JunctionAhead tee = straight_kind(JunctionAhead::tee_branch, 2.5, 2.9);
  tee.angle_rad = M_PI / 2.0;
  tee.turn_toward_yz = {0, -1};
  tee.bore_after_m = 0.1524;
  route.junctions = {tee};
  route.goal_s_m = 6.0;
  const std::vector<LogEntry> log = drive(p, route, 20.0);
  ASSERT_EQ(log.back().out.phase, Phase::blocked);
  size_t first = 0;
  while (log[first].out.phase != Phase::blocked) ++first;
  EXPECT_EQ(log[first - 1].out.phase, Phase::approach);
  EXPECT_NEAR(log[first].s, 2.5 - 0.12, 0.01);
  for (size_t k = first; k < log.size(); ++k) {
    EXPECT_EQ(log[k].out.phase, Phase::blocked);
    EXPECT_EQ(log[k].out.speed_reference_mps, 0.0);
    EXPECT_LT(log[k].s, 2.5 - 0.12 + 0.011);
  }
  for (const LogEntry& e : log) EXPECT_NE(e.out.phase, Phase::turn);
  // Absorbing even against a rescue request.
  PhaseState st;
  st.phase = Phase::blocked;
  PhaseInput in = at(0.0, 2.38, 0.0, tee);
  in.rescue_active = true;
  EXPECT_EQ(phase_step(p, st, in).output.phase, Phase::blocked);
}

// The limit is strict: a bore exactly as wide as the folded reach is entered; no limit (0, the
// default) or an unknown bore (+inf) blocks nothing; a reducer into a narrow bore is blocked too.
TEST(PhaseMachine, BlockingFollowsTheBoreLimit) {
  PhaseParams p;
  p.min_bore_radius_m = 0.17;
  JunctionAhead j = straight_kind(JunctionAhead::reducer, 2.0, 2.4);
  j.bore_after_m = 0.17;
  EXPECT_FALSE(junction_blocked(p, j));
  EXPECT_NEAR(junction_stop_point_m(p, j), 2.0 - 0.12, 1e-15);
  j.bore_after_m = 0.1699;
  EXPECT_TRUE(junction_blocked(p, j));
  j.bore_after_m = INFINITY;
  EXPECT_FALSE(junction_blocked(p, j));
  JunctionAhead tee = straight_kind(JunctionAhead::tee_branch, 2.5, 2.9);
  tee.angle_rad = M_PI / 2.0;
  tee.turn_toward_yz = {0, -1};
  tee.bore_after_m = 0.1524;
  EXPECT_NEAR(junction_stop_point_m(p, tee), 2.5 - 0.12, 1e-15);
  p.min_bore_radius_m = 0.0;
  EXPECT_FALSE(junction_blocked(p, tee));
  EXPECT_NEAR(junction_stop_point_m(p, tee), 2.9, 1e-15);  // the tee centre, as before
  Route route;
  j.bore_after_m = 0.15;
  route.junctions = {j};
  p.min_bore_radius_m = 0.17;
  EXPECT_EQ(drive(p, route, 20.0).back().out.phase, Phase::blocked);
  p.min_bore_radius_m = -0.1;
  EXPECT_THROW(validate(p), std::logic_error);
}

TEST(PhaseMachine, TimeMustNotGoBackwards) {
  const PhaseParams p;
  PhaseState st = phase_step(p, PhaseState{}, at(1.0, 0.0, 0.0, {})).state;
  EXPECT_THROW(phase_step(p, st, at(0.5, 0.0, 0.0, {})), std::logic_error);
}

}  // namespace
}  // namespace inpipe::control
