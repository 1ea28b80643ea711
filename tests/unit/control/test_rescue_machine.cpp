// The self-rescue state machine on made-up observations: every transition, the failure path to
// `stuck`, the predictive trigger distance, the tension limit, noise rejection, and the height to
// arm-angle conversion by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "inpipe/control/rescue_machine.hpp"
#include "inpipe/core/rng.hpp"

namespace inpipe::control {
namespace {

constexpr double kDt = 0.01;  // assumed 100 Hz control loop
const double kDeg = M_PI / 180.0;

// ---------------------------------------------------------------------------------------------
// Geometry by hand.

TEST(RescueMachine, ReachAndClearanceConversionByHand) {
  const ArmReachModel m;  // r_pivot 0.080, L 0.082, r_w 0.052, stops 27.697..78.567 deg
  // r(46.4 deg) = 0.080 + 0.082 * 0.724172 + 0.052 = 0.191382 m.
  EXPECT_NEAR(wheel_reach_m(m, 46.4 * kDeg), 0.19138209263787231, 1e-12);
  // Clear 10 mm with a 5 mm margin on that wall: sin beta = 0.724172 - 0.015 / 0.082 = 0.541245,
  // beta = 32.768 deg.
  const ArmTarget a = arm_angle_for_clearance(m, 0.19138209263787231, 0.010, 0.005);
  EXPECT_NEAR(a.beta_rad, 0.5719170616008018, 1e-12);
  EXPECT_FALSE(a.clamped);
  EXPECT_EQ(a.shortfall_m, 0.0);
  // 30 mm: sin beta = 0.724172 - 0.035 / 0.082 = 0.297343 -> 17.3 deg, below the fold stop: clamped
  // to 27.697 deg with a shortfall of 0.082 (sin 27.697 deg - 0.297343) = 13.73 mm.
  const ArmTarget b = arm_angle_for_clearance(m, 0.19138209263787231, 0.030, 0.005);
  EXPECT_NEAR(b.beta_rad, 27.697 * kDeg, 1e-12);
  EXPECT_TRUE(b.clamped);
  EXPECT_NEAR(b.shortfall_m, 0.013731153612947578, 1e-9);

  // A model with round numbers: r_pivot 0.1, L 0.1, r_w 0.05, wall at 0.23 m (beta = asin 0.8),
  // 30 mm + 10 mm margin: sin beta = (0.19 - 0.15) / 0.1 = 0.4, beta = 0.411517 rad = 23.578 deg.
  ArmReachModel r{0.1, 0.1, 0.05, 10.0 * kDeg, 80.0 * kDeg};
  EXPECT_NEAR(wheel_reach_m(r, std::asin(0.8)), 0.23, 1e-15);
  EXPECT_NEAR(arm_angle_for_clearance(r, 0.23, 0.03, 0.01).beta_rad, 0.41151684606748806, 1e-12);
}

TEST(RescueMachine, ArmBlamedForADeviation) {
  // Tilt direction n = (yaw, -pitch) in the body's (y, z); wheel i at mu_i = 0, 120, 240 deg.
  const RescueParams p;  // upper arm only within 30 deg
  const double a = 0.2;
  auto toward = [&](double deg, int expected) {
    const double ny = a * std::cos(deg * kDeg), nz = a * std::sin(deg * kDeg);
    EXPECT_EQ(arm_for_deviation(p, -nz, ny), expected) << deg << " deg";
  };
  toward(0.0, 0);     // nose up: the upper wheel was held back
  toward(120.0, 1);
  toward(240.0, 2);
  toward(20.0, 0);    // within the upper arm's 30 deg sector
  toward(-20.0, 0);
  toward(45.0, 1);    // nearest is the upper arm (45 vs 75 deg), but outside its sector: lower arm 2 (index 1)
  toward(-45.0, 2);
  toward(100.0, 1);
  toward(200.0, 2);
  EXPECT_EQ(arm_for_deviation(p, 0.0, 0.0), -1);
}

TEST(RescueMachine, PredictiveTriggerDistanceByHand) {
  // margin 0.05 m + v 0.1 m/s * (asin 0.8 - asin 0.4) rad / 0.5 rad/s = 0.05 + 0.1 * 1.031556 = 0.153156 m.
  RescueParams p;
  p.predict_margin_m = 0.05;
  p.arm_retract_rate_rad_s = 0.5;
  EXPECT_NEAR(predictive_trigger_distance_m(p, 0.1, std::asin(0.8), std::asin(0.4)), 0.15315567438682487, 1e-12);
  EXPECT_NEAR(predictive_trigger_distance_m(p, -0.1, std::asin(0.8), std::asin(0.4)), 0.05, 1e-15);  // reversing
  EXPECT_NEAR(predictive_trigger_distance_m(p, 0.1, 0.3, 0.5), 0.05, 1e-15);  // already below the target
}

// ---------------------------------------------------------------------------------------------
// A scripted robot: the test writes the observations, the machine is stepped every 10 ms.

struct Script {
  RescueParams p;
  RescueState st;
  RescueInput in;
  RescueOutput out;
  std::vector<RescueEvent> events;

  Script() {
    in.v_est_mps = 0.2;
    in.speed_reference_mps = 0.2;
    in.wheel_current_A = {0.3, 0.3, 0.3};
    in.arm_angle_rad = {46.4 * kDeg, 40.0 * kDeg, 40.0 * kDeg};
    in.string_tension_limit_N = {20.0, 20.0, 20.0};
  }
  // Steps at in.t_s, then advances time and s (by the speed the robot had).
  const RescueOutput& step() {
    const RescueStep r = rescue_step(p, st, in);
    st = r.state;
    out = r.output;
    if (out.event) events.push_back(*out.event);
    in.t_s += kDt;
    in.s_est_m += in.v_est_mps * kDt;
    return out;
  }
  void steps(int n) {
    for (int k = 0; k < n; ++k) step();
  }
  // A strike on lower wheel 2 (index 1) whose arm is retracted at once: after it the machine
  // should be in pass (the callers assert it).
  void strike_retracted_at_once() {
    steps(50);
    in.wheel_current_A[1] = 1.0;
    in.v_est_mps = 0.05;
    steps(4);
    in.wheel_current_A[1] = 0.3;
    in.arm_angle_rad[1] = 27.697 * kDeg;
    step();
  }
};

// A strike on lower wheel 2 (index 1): its current jumps to 1 A while the speed drops to 0.05 m/s.
// Runs the whole cycle idle -> detect -> retract -> pass -> extend -> recover -> idle with checks.
void strike_cycle(Script& sc, int expected_activation) {
  sc.steps(100);
  ASSERT_EQ(sc.out.state, RescueStateKind::idle);
  ASSERT_FALSE(sc.out.active);
  const size_t events_before = sc.events.size();

  sc.in.wheel_current_A[1] = 1.0;
  sc.in.v_est_mps = 0.05;
  const double t_strike = sc.in.t_s;
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::detect);
  EXPECT_FALSE(sc.out.active);
  EXPECT_FALSE(sc.out.speed_override_mps.has_value());
  sc.steps(2);  // t_strike + 0.01, + 0.02: not yet confirmed (0.03 s)
  EXPECT_EQ(sc.out.state, RescueStateKind::detect);
  const double s_act = sc.in.s_est_m;
  sc.step();  // t_strike + 0.03: activation
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_TRUE(sc.out.active);
  EXPECT_EQ(sc.out.activations, expected_activation);
  ASSERT_EQ(sc.events.size(), events_before + 1);
  const RescueEvent& e = sc.events.back();
  EXPECT_NEAR(e.t_s, t_strike + 0.03, 1e-9);
  EXPECT_NEAR(e.s_m, s_act, 1e-12);
  EXPECT_EQ(e.trigger, RescueTrigger::current);
  EXPECT_EQ(e.attempt, 1);
  EXPECT_EQ(e.arms, (std::array<bool, 3>{false, true, false}));
  // Unknown height: reactive 20 mm + 5 mm margin from the 40 deg arm: sin beta = 0.642788 - 0.304878 =
  // 0.337910 -> 19.7 deg, below the fold stop: target 27.697 deg, shortfall
  // 0.082 (sin 27.697 deg - 0.337910) = 10.40 mm.
  EXPECT_NEAR(e.target_beta_rad[1], 27.697 * kDeg, 1e-12);
  EXPECT_NEAR(e.shortfall_m[1], 0.010404662256523693, 1e-9);
  // Command: arm 2 to its target, the others released; reactive retract stands still.
  EXPECT_FALSE(sc.out.arm_target_rad[0].has_value());
  ASSERT_TRUE(sc.out.arm_target_rad[1].has_value());
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 27.697 * kDeg, 1e-12);
  EXPECT_FALSE(sc.out.arm_target_rad[2].has_value());
  ASSERT_TRUE(sc.out.speed_override_mps.has_value());
  EXPECT_EQ(*sc.out.speed_override_mps, 0.0);

  // The arm folds at 0.004 rad per step; the wheel is free again, the robot stands.
  sc.in.wheel_current_A[1] = 0.3;
  sc.in.v_est_mps = 0.0;
  int n = 0;
  while (sc.out.state == RescueStateKind::retract && n < 200) {
    sc.in.arm_angle_rad[1] = std::max(27.697 * kDeg, sc.in.arm_angle_rad[1] - 0.004);
    sc.step();
    ++n;
  }
  // Within 1 deg of the target after ceil((40 - 28.697) deg / 0.004 rad) = 50 steps.
  EXPECT_EQ(n, 50);
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  ASSERT_TRUE(sc.out.speed_override_mps.has_value());
  EXPECT_EQ(*sc.out.speed_override_mps, 0.05);
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 27.697 * kDeg, 1e-12);  // held

  // Pass at 0.05 m/s until s >= s_act + 0.06.
  sc.in.v_est_mps = 0.05;
  while (sc.out.state == RescueStateKind::pass && sc.in.s_est_m < s_act + 1.0) sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::extend);
  EXPECT_GE(sc.in.s_est_m - kDt * 0.05, s_act + 0.06 - 1e-12);  // s at the step that left pass
  EXPECT_LT(sc.in.s_est_m - kDt * 0.05, s_act + 0.06 + 0.0005 + 1e-12);
  EXPECT_FALSE(sc.out.arm_target_rad[1].has_value());  // released
  EXPECT_EQ(*sc.out.speed_override_mps, 0.0);
  EXPECT_TRUE(sc.out.active);

  // The spring brings the arm back to 40 deg: recover; then the stabilizer settles.
  sc.in.v_est_mps = 0.0;
  sc.in.arm_angle_rad[1] = 40.0 * kDeg;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::recover);
  EXPECT_TRUE(sc.out.active);
  const double t_recover = sc.in.t_s - kDt;
  while (sc.out.state == RescueStateKind::recover && sc.in.t_s < t_recover + 10.0) sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  EXPECT_EQ(sc.out.outcome, RescueOutcome::recovered);
  EXPECT_FALSE(sc.out.active);
  // Settled from the first step in recover (t_recover + 0.01), held 0.2 s.
  EXPECT_NEAR(sc.in.t_s - kDt, t_recover + 0.01 + 0.2, 1e-9);
  sc.in.v_est_mps = 0.2;
}

TEST(RescueMachine, CurrentStrikeGoesThroughEveryState) {
  Script sc;
  strike_cycle(sc, 1);
}

TEST(RescueMachine, ActivationsAreCountedAndLogged) {
  Script sc;
  strike_cycle(sc, 1);
  strike_cycle(sc, 2);
  EXPECT_EQ(sc.st.activations, 2);
  ASSERT_EQ(sc.events.size(), 2u);
  EXPECT_LT(sc.events[0].t_s, sc.events[1].t_s);
}

TEST(RescueMachine, GivesUpAfterTheRetriesAndIsStuck) {
  // The arm never moves (jammed). Each retract times out after 3 s, the robot backs up 0.1 m,
  // retries; the third failure exceeds max_retries = 2.
  Script sc;
  sc.steps(50);
  sc.in.wheel_current_A[1] = 1.0;
  sc.in.v_est_mps = 0.05;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  sc.in.wheel_current_A[1] = 0.3;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    ASSERT_EQ(sc.out.state, RescueStateKind::retract) << attempt;
    const double t0 = sc.events.back().t_s;
    EXPECT_EQ(sc.events.back().attempt, attempt);
    sc.in.v_est_mps = 0.0;
    while (sc.out.state == RescueStateKind::retract && sc.in.t_s < t0 + 10.0) sc.step();
    EXPECT_NEAR(sc.in.t_s - kDt - t0, 3.0, 1e-9) << attempt;  // retract_timeout_s
    if (attempt == 3) break;
    ASSERT_EQ(sc.out.state, RescueStateKind::backup) << attempt;
    EXPECT_EQ(*sc.out.speed_override_mps, -0.05);
    EXPECT_FALSE(sc.out.arm_target_rad[1].has_value());
    const double s_fail = sc.in.s_est_m;
    sc.in.v_est_mps = -0.05;
    int n = 0;
    while (sc.out.state == RescueStateKind::backup && n < 1000) {
      sc.step();
      ++n;
    }
    // 0.1 m at 0.5 mm per step: 200 steps after the failing one (s checked before it moves).
    EXPECT_NEAR(n, 201, 1);
    EXPECT_LE(sc.in.s_est_m + 0.05 * kDt, s_fail - 0.1 + 1e-9);
  }
  EXPECT_EQ(sc.out.state, RescueStateKind::stuck);
  EXPECT_EQ(sc.out.outcome, RescueOutcome::stuck);
  EXPECT_TRUE(sc.out.active);
  EXPECT_EQ(*sc.out.speed_override_mps, 0.0);
  EXPECT_FALSE(sc.out.arm_target_rad[1].has_value());
  EXPECT_EQ(sc.out.activations, 1);
  EXPECT_EQ(sc.events.size(), 3u);
  EXPECT_EQ(sc.st.failed_attempts, 3);
  sc.in.v_est_mps = 0.2;
  sc.steps(100);
  EXPECT_EQ(sc.out.state, RescueStateKind::stuck);  // absorbing
}

TEST(RescueMachine, WithoutBackupDistanceARetryRetractsInPlace) {
  Script sc;
  sc.p.backup_distance_m = 0.0;
  sc.steps(50);
  sc.in.wheel_current_A[1] = 1.0;
  sc.in.v_est_mps = 0.05;
  sc.steps(4);
  sc.in.wheel_current_A[1] = 0.3;
  sc.in.v_est_mps = 0.0;
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  sc.steps(300);  // 3 s
  EXPECT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_EQ(sc.events.size(), 2u);
  EXPECT_EQ(sc.events.back().attempt, 2);
}

TEST(RescueMachine, RecoverTimeoutRetriesWithoutBackingUp) {
  Script sc;
  sc.strike_retracted_at_once();
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  sc.in.v_est_mps = 0.05;
  while (sc.out.state == RescueStateKind::pass) sc.step();
  sc.in.arm_angle_rad[1] = 40.0 * kDeg;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::recover);
  sc.in.pitch_rad = 5.0 * kDeg;  // never settles
  const double t0 = sc.in.t_s - kDt;
  while (sc.out.state == RescueStateKind::recover) sc.step();
  EXPECT_NEAR(sc.in.t_s - kDt - t0, 5.0, 1e-9);  // recover_timeout_s
  EXPECT_EQ(sc.out.state, RescueStateKind::retract);  // attitude failure: no backup
  EXPECT_EQ(sc.events.back().attempt, 2);
}

// A pass that stalls while the speed estimate is quantized the way odometry from 1000-count
// encoders on a 52 mm wheel is: 0 on most steps, one count (2 pi / 1000 x 0.052 m = 0.327 mm) per
// step on a step where a count arrives (0.327 m/s at the run's 1 kHz, 0.0327 m/s at this script's
// 10 ms). Here the robot creeps at 5 mm/s (below the stall speed, 0.2 x 0.05 = 10 mm/s): a count
// every 65 ms, each step with one far above the stall speed. The stall (travel under 10 mm in a window of 1 s) fails the pass within 2 s; a
// per-step speed test never saw one (the spikes kept restarting its timer). A pass that creeps at
// 20 mm/s with the same kind of estimate is not a stall.
TEST(RescueMachine, PassStallIsJudgedByTravelNotByTheNoisyStepSpeed) {
  for (const double creep_mps : {0.005, 0.02}) {
    Script sc;
    sc.strike_retracted_at_once();
    ASSERT_EQ(sc.out.state, RescueStateKind::pass);
    sc.st.s_pass_end_m = sc.in.s_est_m + 10.0;  // far: only a stall can end the pass
    const double count_m = 2.0 * M_PI / 1000.0 * 0.052;
    const double t0 = sc.in.t_s;
    double travelled_m = 0.0, counted_m = 0.0;
    while (sc.out.state == RescueStateKind::pass && sc.in.t_s < t0 + 4.0) {
      // One 10 ms control step: the true travel accrues, the estimate moves by whole counts.
      travelled_m += creep_mps * kDt;
      const double counts = std::floor((travelled_m - counted_m) / count_m);
      sc.in.v_est_mps = counts > 0.0 ? counts * count_m / kDt : 0.0;  // that step's estimate
      counted_m += counts * count_m;
      const double s_before = sc.in.s_est_m;
      sc.step();
      sc.in.s_est_m = s_before + counts * count_m;  // odometry integrates the counts
    }
    if (creep_mps < 0.2 * 0.05) {
      EXPECT_EQ(sc.out.state, RescueStateKind::backup) << creep_mps;  // an obstacle failure
      EXPECT_LE(sc.in.t_s - t0, 2.0 + 1e-9) << creep_mps;
      EXPECT_GE(sc.in.t_s - t0, 1.0 - 1e-9) << creep_mps;
    } else {
      EXPECT_EQ(sc.out.state, RescueStateKind::pass) << creep_mps;
    }
  }
}

TEST(RescueMachine, PredictiveTriggersAtTheRightDistanceAndPasses) {
  Script sc;
  sc.p.mode = RescueMode::predictive;
  sc.p.arm = ArmReachModel{0.1, 0.1, 0.05, 10.0 * kDeg, 80.0 * kDeg};
  sc.p.clearance_margin_m = 0.01;
  sc.p.predict_margin_m = 0.05;
  sc.p.arm_retract_rate_rad_s = 0.5;
  sc.in.arm_angle_rad = {std::asin(0.8), std::asin(0.8), std::asin(0.8)};  // wall at 0.23 m
  sc.in.v_est_mps = 0.1;
  sc.in.speed_reference_mps = 0.1;
  sc.steps(10);
  ASSERT_EQ(sc.out.state, RescueStateKind::idle);
  // A 30 mm obstacle ahead of wheel 2 (index 1). Trigger distance 0.153156 m (hand, above).
  WheelClearance& c = sc.in.clearance[1];
  c.obstacle_ahead = true;
  c.height_m = 0.03;
  for (double d : {0.30, 0.16, 0.1532}) {
    c.distance_m = d;
    sc.step();
    EXPECT_EQ(sc.out.state, RescueStateKind::detect) << d;
    EXPECT_FALSE(sc.out.active);
  }
  c.distance_m = 0.1531;
  const double s_act = sc.in.s_est_m;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  ASSERT_EQ(sc.events.size(), 1u);
  EXPECT_EQ(sc.events[0].trigger, RescueTrigger::predicted);
  EXPECT_EQ(sc.events[0].arms, (std::array<bool, 3>{false, true, false}));
  EXPECT_NEAR(sc.events[0].target_beta_rad[1], 0.41151684606748806, 1e-12);
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 0.41151684606748806, 1e-12);
  // Keeps the 0.1 m/s the trigger was computed for: min(0.1, sqrt(0.4 (0.1531 - 0.01)) = 0.239).
  EXPECT_NEAR(*sc.out.speed_override_mps, 0.1, 1e-15);
  c.distance_m = 0.02;  // the arm is late: brake, sqrt(0.4 * (0.02 - 0.01)) = 0.063246 m/s
  sc.step();
  EXPECT_NEAR(*sc.out.speed_override_mps, std::sqrt(0.004), 1e-15);
  c.distance_m = 0.005;  // inside the 10 mm standoff: stand
  sc.step();
  EXPECT_EQ(*sc.out.speed_override_mps, 0.0);
  // Arm reaches the target: pass; pass ends 0.06 m beyond the obstacle's leading edge,
  // s_act + 0.1531 + 0.06, and not while the wheel is still over the obstacle.
  sc.in.arm_angle_rad[1] = 0.41151684606748806;
  sc.in.v_est_mps = 0.05;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  c.distance_m = -0.01;  // the wheel is over it
  while (sc.in.s_est_m < s_act + 0.1531 + 0.06 + 0.01) sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::pass);
  c.obstacle_ahead = false;  // behind the wheel now
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
}

TEST(RescueMachine, PredictiveIgnoresObstaclesTheWheelClimbs) {
  Script sc;
  sc.p.mode = RescueMode::predictive;
  sc.in.clearance[0] = {true, 0.01, 0.005};  // 5 mm < 7 mm
  sc.steps(100);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  EXPECT_EQ(sc.out.activations, 0);
  // The reactive mode does not look at the clearance query.
  Script rc;
  rc.in.clearance[1] = {true, 0.0, 0.05};
  rc.steps(100);
  EXPECT_EQ(rc.out.state, RescueStateKind::idle);
}

TEST(RescueMachine, TensionLimitRelaxesTheCommand) {
  Script sc;
  sc.steps(50);
  sc.in.wheel_current_A[1] = 1.0;
  sc.in.v_est_mps = 0.05;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  sc.in.wheel_current_A[1] = 0.3;
  sc.in.v_est_mps = 0.0;
  sc.in.arm_angle_rad[1] = 35.0 * kDeg;
  sc.in.string_tension_N[1] = 20.0;  // at the 20 N limit: pay out, command measured + 1 deg
  sc.step();
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 36.0 * kDeg, 1e-12);
  sc.in.string_tension_N[1] = 17.0;  // 0.85 of the limit: still relaxed (release below 0.8)
  sc.in.arm_angle_rad[1] = 35.5 * kDeg;
  sc.step();
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 36.5 * kDeg, 1e-12);
  sc.in.string_tension_N[1] = 15.0;  // 0.75: pull again
  sc.step();
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 27.697 * kDeg, 1e-12);
  sc.in.string_tension_N[1] = 19.0;  // below the limit: keeps pulling
  sc.step();
  EXPECT_NEAR(*sc.out.arm_target_rad[1], 27.697 * kDeg, 1e-12);
}

TEST(RescueMachine, UpperArmRetractionIsKeptShort) {
  // Nose up by 15 deg (yaw > 10 deg threshold): the upper arm is blamed. Its retraction may last
  // 0.15 s (the free robot tips within 0.2 s); then it is released and the attempt counts as failed.
  Script sc;
  sc.steps(50);
  sc.in.yaw_rad = 15.0 * kDeg;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_EQ(sc.events.back().trigger, RescueTrigger::deviation);
  EXPECT_EQ(sc.events.back().arms, (std::array<bool, 3>{true, false, false}));
  const double t0 = sc.events.back().t_s;
  sc.in.yaw_rad = 0.0;
  sc.in.v_est_mps = 0.0;
  while (sc.in.t_s < t0 + 0.15 + 1e-9) {  // through t0 + 0.15: still retracting (slowly)
    sc.in.arm_angle_rad[0] -= 0.004;
    sc.step();
    ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  }
  sc.step();  // t0 + 0.16
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
  EXPECT_FALSE(sc.out.arm_target_rad[0].has_value());
  sc.in.arm_angle_rad[0] = 46.4 * kDeg;
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::backup);  // failed at the obstacle
  EXPECT_EQ(sc.st.failed_attempts, 1);
}

// ---------------------------------------------------------------------------------------------
// two_wheel_balance: the upper wheel is lifted and the robot balanced on the lower two.

// A reactive lift: the nose-up deviation blames arm 1; the machine backs off 0.1 m on three wheels
// first (one activation event), then folds arm 1 to its fold stop; balancing starts once the arm is
// lift_detect (0.5 deg) below its baseline; pass lasts 0.2 m beyond the strike, on the 15 s budget;
// after the release, balancing ends once string 1 has been slack (< 0.5 N) for 0.1 s with the arm
// below its raised stop, which also ends extend; recover hands back only after that.
TEST(RescueMachine, BalancedLiftOfTheUpperWheelReactive) {
  Script sc;
  sc.p.two_wheel_balance = true;
  sc.steps(50);
  const double beta0 = 46.4 * kDeg;
  sc.in.yaw_rad = 15.0 * kDeg;  // stalled at a crown obstacle, nose up
  sc.in.v_est_mps = 0.0;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::backup);
  ASSERT_EQ(sc.events.size(), 1u);
  EXPECT_EQ(sc.events[0].arms, (std::array<bool, 3>{true, false, false}));
  EXPECT_NEAR(sc.events[0].target_beta_rad[0], sc.p.arm.beta_min_rad, 1e-15);  // the fold stop
  EXPECT_EQ(*sc.out.speed_override_mps, -sc.p.backup_speed_mps);
  EXPECT_FALSE(sc.out.arm_target_rad[0].has_value());  // the string stays released while backing
  EXPECT_FALSE(sc.out.balance_two_wheels);
  const double s_strike = sc.events[0].s_m;
  sc.in.yaw_rad = 0.0;
  sc.in.v_est_mps = -0.05;
  while (sc.out.state == RescueStateKind::backup) sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_LE(sc.in.s_est_m - kDt * -0.05, s_strike - 0.1 + 1e-9);
  EXPECT_EQ(sc.events.size(), 1u) << "the retraction after the pre-lift backup is not a second event";
  EXPECT_NEAR(*sc.out.arm_target_rad[0], sc.p.arm.beta_min_rad, 1e-15);
  EXPECT_EQ(*sc.out.speed_override_mps, 0.0);
  sc.in.v_est_mps = 0.0;
  // The wheel leaves the wall: 0.4 deg below the baseline is not yet a lift, 0.6 deg is.
  sc.in.arm_angle_rad[0] = beta0 - 0.4 * kDeg;
  sc.step();
  EXPECT_FALSE(sc.out.balance_two_wheels);
  sc.in.arm_angle_rad[0] = beta0 - 0.6 * kDeg;
  sc.step();
  EXPECT_TRUE(sc.out.balance_two_wheels);
  EXPECT_TRUE(sc.out.balance_started);
  sc.step();
  EXPECT_FALSE(sc.out.balance_started);
  // Folded to 2 deg above the stop (the string's stretch), within lift_tolerance (2.5 deg): pass.
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_min_rad + 2.0 * kDeg;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  EXPECT_NEAR(*sc.out.speed_override_mps, 0.05, 1e-15);
  // Pass until 0.2 m beyond the strike (s moves at 0.05 m/s: 6 s, under the 15 s budget).
  sc.in.v_est_mps = 0.05;
  while (sc.out.state == RescueStateKind::pass) {
    ASSERT_TRUE(sc.out.balance_two_wheels);
    sc.step();
  }
  ASSERT_EQ(sc.out.state, RescueStateKind::extend);
  EXPECT_GE(sc.in.s_est_m - kDt * 0.05, s_strike + 0.2 - 1e-9);
  EXPECT_LT(sc.in.s_est_m - kDt * 0.05, s_strike + 0.2 + 0.05 * kDt + 1e-9);
  EXPECT_FALSE(sc.out.arm_target_rad[0].has_value());
  EXPECT_TRUE(sc.out.balance_two_wheels);
  // The string pays out (taut, 4 N) and the arm rises; the robot leans 12 deg, so the arm's angle
  // on the wall is not its baseline: only the landing ends extend.
  sc.in.v_est_mps = 0.0;
  sc.in.yaw_rad = -12.0 * kDeg;
  sc.in.string_tension_N[0] = 4.0;
  sc.in.arm_angle_rad[0] = beta0;  // back at the baseline, but the string still holds it
  sc.steps(20);
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
  EXPECT_TRUE(sc.out.balance_two_wheels);
  sc.in.arm_angle_rad[0] = 40.0 * kDeg;
  sc.in.string_tension_N[0] = 0.3;  // slack: landed
  sc.steps(10);                     // 0.09 s slack (the first slack step counts as 0)
  EXPECT_TRUE(sc.out.balance_two_wheels);
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
  sc.step();
  EXPECT_FALSE(sc.out.balance_two_wheels);
  EXPECT_TRUE(sc.out.balance_ended);
  EXPECT_EQ(sc.out.state, RescueStateKind::recover);
  sc.in.yaw_rad = 0.0;
  sc.steps(25);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  EXPECT_EQ(sc.out.activations, 1);
}

// A balanced pass that rolls back (the balancer catching the lean after the lift-off) is not a stall:
// the lifted wheel touches nothing and the lift's budget bounds the pass.
TEST(RescueMachine, ABalancedPassRollingBackIsNotAStall) {
  Script sc;
  sc.p.two_wheel_balance = true;
  sc.steps(50);
  sc.in.yaw_rad = 15.0 * kDeg;
  sc.in.v_est_mps = 0.0;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::backup);
  sc.in.yaw_rad = 0.0;
  sc.in.v_est_mps = -0.05;
  while (sc.out.state == RescueStateKind::backup) sc.step();
  sc.in.v_est_mps = 0.0;
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_min_rad + 2.0 * kDeg;  // off the wall and folded
  sc.steps(2);
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  ASSERT_TRUE(sc.out.balance_two_wheels);
  sc.in.v_est_mps = -0.02;  // rolling back for 3 s
  sc.steps(300);
  EXPECT_EQ(sc.out.state, RescueStateKind::pass);
  EXPECT_EQ(sc.st.failed_attempts, 0);
}

// A wheel that never lands (slack only at the raised stop: nothing under it) keeps the balancer in
// charge past extend's timeout, and recover does not hand back while balancing.
TEST(RescueMachine, BalancingOutlastsTheStatesUntilTheWheelLands) {
  Script sc;
  sc.p.two_wheel_balance = true;
  sc.p.backup_distance_m = 0.0;  // no pre-lift backup: retract at once
  sc.steps(50);
  sc.in.yaw_rad = 15.0 * kDeg;
  sc.in.v_est_mps = 0.0;
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  sc.in.yaw_rad = 0.0;
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_min_rad;
  sc.step();
  ASSERT_TRUE(sc.out.balance_two_wheels);
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  sc.in.v_est_mps = 0.05;
  while (sc.out.state == RescueStateKind::pass) sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::extend);
  sc.in.v_est_mps = 0.0;
  sc.in.string_tension_N[0] = 0.0;
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_max_rad;  // at the raised stop: not a landing
  sc.steps(301);                                   // extend_timeout_s 3 s
  EXPECT_EQ(sc.out.state, RescueStateKind::recover);
  EXPECT_TRUE(sc.out.balance_two_wheels);
  sc.steps(100);
  EXPECT_EQ(sc.out.state, RescueStateKind::recover) << "attitude settled, but the wheel is still up";
  EXPECT_TRUE(sc.out.balance_two_wheels);
  sc.in.arm_angle_rad[0] = 45.0 * kDeg;  // lands
  sc.steps(11);
  EXPECT_FALSE(sc.out.balance_two_wheels);
  sc.steps(21);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
}

// Predictive with a balanced lift: an obstacle reported ahead of wheel 1 slows the robot to the pass
// speed while it approaches (detect), the target is the fold stop, the trigger distance is computed
// for the full fold at the current speed, and the upper arm's budget is the balanced one.
TEST(RescueMachine, BalancedLiftPredictiveSlowsFirstAndUsesItsBudget) {
  Script sc;
  sc.p.mode = RescueMode::predictive;
  sc.p.two_wheel_balance = true;
  sc.steps(10);
  WheelClearance& c = sc.in.clearance[0];
  c = {true, 0.4, 0.02};
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::detect);
  EXPECT_NEAR(*sc.out.speed_override_mps, sc.p.pass_speed_mps, 1e-15);
  sc.in.v_est_mps = 0.05;
  // Trigger distance: 0.03 + 0.05 * (46.4 - 27.697) deg / 0.4 rad/s = 0.0708 m.
  const double d_trig = 0.03 + 0.05 * (46.4 - 27.697) * kDeg / 0.4;
  EXPECT_NEAR(predictive_trigger_distance_m(sc.p, 0.05, 46.4 * kDeg, lift_angle_rad(sc.p)), d_trig, 1e-12);
  c.distance_m = d_trig + 0.001;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::detect);
  c.distance_m = d_trig - 0.001;
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_NEAR(sc.events.back().target_beta_rad[0], sc.p.arm.beta_min_rad, 1e-15);
  // Held retracted well beyond the default upper-arm budget (0.15 s): still in pass after 5 s.
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_min_rad + 1.0 * kDeg;
  c.distance_m = -0.01;  // over it
  sc.steps(500);
  EXPECT_EQ(sc.out.state, RescueStateKind::pass);
  EXPECT_TRUE(sc.out.balance_two_wheels);
  // ... and released just after the 15 s budget, as a failed attempt.
  sc.steps(1000);  // 15.00 s after the activation: still within it
  EXPECT_EQ(sc.out.state, RescueStateKind::pass);
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
  EXPECT_TRUE(sc.st.failure_pending);
}

// A gap in the wall (a tee's opening, WheelClearance::wall_gap, height 0) is acted on only as a
// balanced lift of wheel 1: ahead of wheel 1 with two_wheel_balance it triggers like an obstacle
// (arm 1 to its fold stop at the trigger distance, held while the wheel is over the gap, released
// past it); ahead of a lower wheel, or of wheel 1 without the balancer, it is never acted on.
TEST(RescueMachine, WallGapsAreActedOnOnlyAsABalancedLift) {
  const WheelClearance gap{true, 0.3, 0.0, true};
  for (const bool balance : {false, true}) {
    for (int wheel = 0; wheel < 3; ++wheel) {
      SCOPED_TRACE(::testing::Message() << "balance " << balance << ", wheel " << wheel + 1);
      Script sc;
      sc.p.mode = RescueMode::predictive;
      sc.p.two_wheel_balance = balance;
      sc.in.v_est_mps = 0.05;
      sc.in.speed_reference_mps = 0.05;
      sc.steps(10);
      sc.in.clearance[wheel] = gap;
      for (double d = 0.3; d > -0.3; d -= 0.005) {
        sc.in.clearance[wheel].distance_m = d;
        sc.step();
      }
      const bool acted = balance && wheel == 0;
      EXPECT_EQ(sc.st.activations, acted ? 1 : 0);
      if (!acted) {
        EXPECT_EQ(sc.out.state, RescueStateKind::idle);
        continue;
      }
      ASSERT_EQ(sc.events.size(), 1u);
      EXPECT_EQ(sc.events[0].trigger, RescueTrigger::predicted);
      EXPECT_EQ(sc.events[0].arms, (std::array<bool, 3>{true, false, false}));
      EXPECT_NEAR(sc.events[0].target_beta_rad[0], sc.p.arm.beta_min_rad, 1e-15);
    }
  }
  // The balanced lift's pass lasts while the gap is reported under the wheel, beyond s_pass_end.
  Script sc;
  sc.p.mode = RescueMode::predictive;
  sc.p.two_wheel_balance = true;
  sc.in.v_est_mps = 0.05;
  sc.steps(10);
  sc.in.clearance[0] = WheelClearance{true, 0.01, 0.0, true};
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::detect);
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  sc.in.arm_angle_rad[0] = sc.p.arm.beta_min_rad + 1.0 * kDeg;
  sc.in.clearance[0].distance_m = 0.0;  // over the gap
  sc.step();
  ASSERT_EQ(sc.out.state, RescueStateKind::pass);
  const double s_pass_end = sc.st.s_pass_end_m;
  while (sc.in.s_est_m < s_pass_end + 0.1) sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::pass) << "released while the wheel is over the gap";
  sc.in.clearance[0] = WheelClearance{};  // past the gap
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::extend);
}

TEST(RescueMachine, ArmPushedBeyondItsLimitTriggers) {
  Script sc;
  sc.steps(100);  // baseline 46.4 deg
  sc.in.arm_angle_rad[0] = 40.3 * kDeg;  // 6.1 deg: a 6 mm weld bead, passed by the suspension
  sc.steps(10);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  sc.in.arm_angle_rad[0] = 46.4 * kDeg;
  sc.steps(300);  // the baseline settles back
  sc.in.arm_angle_rad[0] = 38.0 * kDeg;  // 8.4 deg > 8 deg
  sc.steps(4);
  ASSERT_EQ(sc.out.state, RescueStateKind::retract);
  EXPECT_EQ(sc.events.back().trigger, RescueTrigger::arm_angle);
  EXPECT_EQ(sc.events.back().arms, (std::array<bool, 3>{true, false, false}));
}

// A stall (every wheel slipping, the body standing) is a reactive condition only with slip_trigger;
// it retracts the slipping wheels' arms once it has held detect_confirm_s (0.03 s: 3 steps + 1).
TEST(RescueMachine, StallTriggersOnlyWhenEnabled) {
  for (const bool enabled : {false, true}) {
    Script sc;
    sc.p.slip_trigger = enabled;
    sc.steps(100);
    sc.in.stall = true;
    sc.in.wheel_slipping = {false, true, true};
    sc.in.v_est_mps = 0.25;  // odometry on spinning wheels reads high: no speed drop for the current rule
    sc.steps(3);
    EXPECT_NE(sc.out.state, RescueStateKind::retract);
    sc.steps(1);
    if (!enabled) {
      EXPECT_EQ(sc.out.state, RescueStateKind::idle);
      EXPECT_TRUE(sc.events.empty());
      continue;
    }
    ASSERT_EQ(sc.out.state, RescueStateKind::retract);
    ASSERT_EQ(sc.events.size(), 1u);
    EXPECT_EQ(sc.events.back().trigger, RescueTrigger::slip);
    EXPECT_EQ(sc.events.back().arms, (std::array<bool, 3>{false, true, true}));
    EXPECT_STREQ(to_string(RescueTrigger::slip), "slip");
  }
  // No wheel named: every arm.
  Script sc;
  sc.p.slip_trigger = true;
  sc.steps(100);
  sc.in.stall = true;
  sc.steps(4);
  ASSERT_EQ(sc.events.size(), 1u);
  EXPECT_EQ(sc.events.back().arms, (std::array<bool, 3>{true, true, true}));
}

TEST(RescueMachine, NoActivationOnSmallNoise) {
  // 20 s of noise well inside the thresholds: attitude 1 deg rms (threshold 10), currents 0.3 +- 0.05 A
  // (0.68), arm angles 0.5 deg rms (8 deg), speed 0.2 +- 0.005 m/s.
  Script sc;
  Rng rng(5);
  for (int k = 0; k < 2000; ++k) {
    sc.in.pitch_rad = rng.normal(0.0, 1.0 * kDeg);
    sc.in.yaw_rad = rng.normal(0.0, 1.0 * kDeg);
    for (int i = 0; i < 3; ++i) {
      sc.in.wheel_current_A[i] = rng.normal(0.3, 0.05);
      sc.in.arm_angle_rad[i] = (i == 0 ? 46.4 : 40.0) * kDeg + rng.normal(0.0, 0.5 * kDeg);
    }
    sc.in.v_est_mps = rng.normal(0.2, 0.005);
    sc.step();
    ASSERT_FALSE(sc.out.active) << k;
    ASSERT_EQ(sc.out.state, RescueStateKind::idle) << k;
  }
  EXPECT_EQ(sc.out.activations, 0);
  EXPECT_TRUE(sc.events.empty());
}

TEST(RescueMachine, ASingleSpikeDoesNotActivate) {
  Script sc;
  sc.steps(20);
  sc.in.wheel_current_A[2] = 1.5;
  sc.in.v_est_mps = 0.01;
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::detect);
  sc.in.wheel_current_A[2] = 0.3;
  sc.in.v_est_mps = 0.2;
  sc.step();
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  sc.steps(100);
  EXPECT_EQ(sc.out.activations, 0);
}

TEST(RescueMachine, HighCurrentWithoutASpeedDropIsNotAStrike) {
  Script sc;
  sc.in.wheel_current_A = {0.9, 0.9, 0.9};  // e.g. a steep climb at speed
  sc.steps(100);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
  sc.in.speed_reference_mps = 0.0;  // holding station at a junction
  sc.in.v_est_mps = 0.0;
  sc.steps(100);
  EXPECT_EQ(sc.out.state, RescueStateKind::idle);
}

TEST(RescueMachine, ModeOffNeverActivates) {
  Script sc;
  sc.p.mode = RescueMode::off;
  sc.in.wheel_current_A[1] = 2.0;
  sc.in.v_est_mps = 0.0;
  sc.in.yaw_rad = 30.0 * kDeg;
  sc.steps(200);
  EXPECT_FALSE(sc.out.active);
  EXPECT_EQ(sc.out.activations, 0);
}

TEST(RescueMachine, DefaultsValidate) {
  EXPECT_NO_THROW(validate(RescueParams{}));
  RescueParams p;
  p.max_retries = -1;
  EXPECT_THROW(validate(p), std::logic_error);
}

}  // namespace
}  // namespace inpipe::control
