// The self-rescue machine (control/rescue_machine.hpp) in the full loop: the sim feeds it the sensed
// state (and, in predictive mode, the clearance look-ahead), applies its winch targets and speed
// override, counts its activations and logs them in the trajectory; its `stuck` ends the run.
//
// The obstacle is a 10 mm step on the crown (span 75 deg centred on 180 deg) under wheel 1 of the
// upright robot, at s = 1.2 m, met at 0.2 m/s. Measured (docs: the rescue_demo finding in the
// report of this issue): the stabilizer alone is thrown out (unstable, yaw 30 deg); reactive
// detects the strike from the attitude and stops the robot without tipping, then gives up (stuck);
// predictive retracts the upper arm before the wheel reaches the step and gives up after its
// retries, because the upper arm's 0.15 s retraction budget ends every attempt (a retracted upper
// arm tips the free robot). No rescue_demo exists for this robot with the machine's defaults.
// The RescueCompliance tests below pin why a partial (compliant) retraction does not help either:
// the string can only take wall press away, and every loss is a shortage of it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "inpipe/config/load.hpp"
#include "inpipe/control/two_wheel_balance.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/sim/two_wheel.hpp"
#include "two_wheel_balance_run.hpp"

namespace inpipe {
namespace {

constexpr double kObstacleS_m = 1.2;

config::Scenario crown_step(config::RescueMode mode) {
  const std::string yaml =
      "name: rescue_loop\n"
      "robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}\n"
      "network: {file: ../../pipes/straight_14in.yaml}\n"
      "obstacles:\n"
      "  - {kind: step, at_s_m: 1.2, height_mm: 10, length_mm: 80, angle_deg: 180, span_deg: 75}\n"
      "goal: {distance_m: 1.3, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 40}\n"
      "start: {axial_position_m: 0.5, settle_s: 1}\n"
      "sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}\n";
  config::Scenario sc =
      config::load_scenario_text(yaml, "rescue_loop.yaml", std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios");
  sc.rescue.mode = mode;
  return sc;
}

// The trajectory's column `name`, as numbers.
std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  }
  std::size_t k = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) k = i;
  EXPECT_LT(k, header.size()) << "no column " << name;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string f;
    for (std::size_t i = 0; std::getline(r, f, ','); ++i)
      if (i == k) out.push_back(i == 2 ? 0.0 : std::stod(f));
  }
  return out;
}

struct LoopRun {
  sim::Assets assets;
  sim::RunResult result;
  std::string csv;
};

LoopRun run_loop(config::RescueMode mode) {
  LoopRun r{sim::build_assets(crown_step(mode)), {}, {}};
  r.result = sim::run(r.assets);
  r.csv = report::trajectory_csv(r.result);
  return r;
}

TEST(RescueLoop, ModeOffNeverActivatesAndTheStrikeThrowsTheRobot) {
  const LoopRun r = run_loop(config::RescueMode::off);
  EXPECT_EQ(r.result.outcome, sim::Outcome::unstable) << r.result.outcome_detail;
  EXPECT_EQ(r.result.rescue_activations, 0);
  EXPECT_TRUE(r.result.rescue_events.empty());
  for (const double v : column(r.csv, "rescue_state")) ASSERT_EQ(v, 0.0);
  for (const double v : column(r.csv, "rescue_target1_deg")) ASSERT_EQ(v, 0.0);  // string released
}

TEST(RescueLoop, ReactiveActivationAfterTheStrikeIsCountedAndLogged) {
  const LoopRun r = run_loop(config::RescueMode::reactive);
  ASSERT_GE(r.result.rescue_activations, 1);
  ASSERT_FALSE(r.result.rescue_events.empty());
  const control::RescueEvent& first = r.result.rescue_events.front();
  EXPECT_EQ(first.attempt, 1);
  EXPECT_NE(first.trigger, control::RescueTrigger::predicted);
  EXPECT_TRUE(first.arms[0]) << "wheel 1 meets the crown step";
  // Reactive: after the strike, i.e. with the body (and wheel 1, 17 mm behind it) near the step.
  EXPECT_GT(first.s_m, kObstacleS_m - 0.06);
  // Logged in the trajectory: the count steps up and the state leaves idle, the winch is commanded.
  const auto count = column(r.csv, "rescue_activations");
  const auto state = column(r.csv, "rescue_state");
  const auto target = column(r.csv, "rescue_target1_deg");
  EXPECT_EQ(count.front(), 0.0);
  EXPECT_EQ(count.back(), r.result.rescue_activations);
  bool active = false, commanded = false;
  for (std::size_t i = 0; i < state.size(); ++i) {
    active = active || state[i] >= 2.0;
    commanded = commanded || target[i] > 0.0;
  }
  EXPECT_TRUE(active);
  EXPECT_TRUE(commanded);
  // The machine's stop keeps the robot from tipping; it then gives up, which ends the run as stuck
  // (not a timeout, not the monitor's stuck window).
  EXPECT_EQ(r.result.outcome, sim::Outcome::stuck);
  EXPECT_NE(r.result.outcome_detail.find("self-rescue gave up"), std::string::npos) << r.result.outcome_detail;
  EXPECT_LT(r.result.max_abs_yaw_deg_all, 30.0);
}

TEST(RescueLoop, PredictiveRetractsBeforeTheWheelReachesTheObstacleWithinTheTensionLimit) {
  const LoopRun r = run_loop(config::RescueMode::predictive);
  ASSERT_GE(r.result.rescue_activations, 1);
  const control::RescueEvent& first = r.result.rescue_events.front();
  EXPECT_EQ(first.trigger, control::RescueTrigger::predicted);
  EXPECT_TRUE(first.arms[0]);
  EXPECT_FALSE(first.arms[1] || first.arms[2]);
  // Before the obstacle: the body is behind the step's leading edge (and wheel 1 behind the body).
  EXPECT_LT(first.s_m, kObstacleS_m - 0.05);
  // The query reported the step ahead of wheel 1 at the activation's time, about its height.
  const auto t = column(r.csv, "t_s");
  const auto d1 = column(r.csv, "clearance1_distance_m");
  const auto h1 = column(r.csv, "clearance1_height_mm");
  bool seen = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(t[i] - first.t_s) > 0.006) continue;
    seen = true;
    EXPECT_GT(d1[i], 0.0);
    EXPECT_NEAR(h1[i], 10.0, 1.5);
  }
  EXPECT_TRUE(seen);
  // The arm was pulled in by its string, never beyond what the winch can hold.
  const auto tension = column(r.csv, "string1_tension_N");
  const double limit = r.assets.string_tension_limit_N;
  double max_tension = 0.0;
  for (const double v : tension) max_tension = std::max(max_tension, v);
  EXPECT_GT(max_tension, 0.5);
  EXPECT_LE(max_tension, limit * (1.0 + 1e-9)) << "limit " << limit << " N";
  // It never struck: the attitude stayed in the stabilizer's band; the upper arm's retraction budget
  // ends every attempt, so the machine gives up in front of the step.
  EXPECT_LT(r.result.max_abs_yaw_deg, 5.0);
  EXPECT_EQ(r.result.outcome, sim::Outcome::stuck);
  EXPECT_NE(r.result.outcome_detail.find("self-rescue gave up"), std::string::npos) << r.result.outcome_detail;
  EXPECT_EQ(r.result.rescue_events.size(), static_cast<std::size_t>(r.assets.rescue.max_retries + 1));
  EXPECT_EQ(r.result.rescue_events.back().attempt, r.assets.rescue.max_retries + 1);
}

// ---- Why no rescue demo exists for this robot (docs/physics-findings.md section 9) ----
// The rescue string can only pull an arm in, i.e. take wall press away from a wheel. These runs put
// a constant string tension on arm 1 (the upper arm of the upright robot) through the run hook (the
// winch in tension mode, robot::RescueWinch::command_tension_N) from t = kTensionOn_s on, while the
// stabilizer drives at 0.05 m/s (the rescue's pass speed) in the default 14 in pipe.

using balance_run::Drive;
using balance_run::kTensionOn_s;  // 4 s after the drive starts: at s = 0.69 m, speed settled

config::Scenario drive_scenario(const Drive& d) {
  return balance_run::drive_scenario(d, std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios");
}

LoopRun run_with_tension(const Drive& d, double tension_N) {
  LoopRun r{sim::build_assets(drive_scenario(d)), {}, {}};
  const double dt = r.assets.dt_s;
  sim::RunHooks hooks;
  hooks.before_actuation = [&](std::int64_t tick, sim::RunControls& c) {
    if (tension_N > 0.0 && static_cast<double>(tick) * dt >= kTensionOn_s) c.winch_tension_N[0] = tension_N;
  };
  r.result = sim::run(r.assets, hooks);
  r.csv = report::trajectory_csv(r.result);
  return r;
}

double mean_between(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] < t1) sum += v[i], ++n;
  return n > 0 ? sum / n : std::nan("");
}

// Three contacts kept: 3 N on the string takes wall press off wheel 1 in the ratio of the string's
// moment arm about the pivot to the normal force's (a cos beta); the robot drives on. Measured
// (seeds 1-4): 7.4 N -> 5.5 N, 0.64 N per N of tension.
TEST(RescueCompliance, AStringTensionUnloadsTheUpperWheelByTheLeverRatio) {
  const LoopRun r = run_with_tension(Drive{}, 3.0);
  EXPECT_EQ(r.result.outcome, sim::Outcome::passed) << r.result.outcome_detail;
  EXPECT_EQ(run_with_tension(Drive{}, 3.0).csv, r.csv) << "same inputs and seed, same bytes (tension mode too)";
  const auto t = column(r.csv, "t_s");
  const auto n1 = column(r.csv, "wheel1_normal_N");
  const auto tension = column(r.csv, "string1_tension_N");
  const double before = mean_between(t, n1, kTensionOn_s - 2.0, kTensionOn_s);
  const double after = mean_between(t, n1, kTensionOn_s + 1.0, 1e9);
  const double beta1 = r.assets.stance.beta_rad[0];
  const double lever_ratio = robot::string_moment_arm_m(r.assets.winch.geometry, beta1) /
                             (r.assets.multibody.arm_length_m * std::cos(beta1));
  std::printf("[figures] 0.05 m/s against the flow, 3 N on string 1: wheel 1 press %.2f -> %.2f N (%.2f N/N; "
              "lever ratio %.2f)\n", before, after, (before - after) / 3.0, lever_ratio);
  EXPECT_NEAR((before - after) / 3.0, lever_ratio, 0.15);
  EXPECT_GT(after, 3.0);  // still in contact with margin
  double max_tension = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= kTensionOn_s + 0.3) {  // after taking up the string's 2 mm of slack (0.11 s)
      EXPECT_NEAR(tension[i], 3.0, 0.05) << "t " << t[i];
    }
    max_tension = std::max(max_tension, tension[i]);
  }
  std::printf("[figures] string 1 tension peak %.2f N, limit %.1f N (stall torque / spool radius)\n", max_tension,
              r.assets.string_tension_limit_N);
  EXPECT_LE(max_tension, r.assets.string_tension_limit_N);
}

// Lifting the upper wheel against the flow: the two lower wheels' contacts lie on one transverse line
// 75 mm below the centre of mass; the drag's moment about it (D h) exceeds the most the weight can
// hold by leaning (m g l, l the height of the centre of mass above the wheel axles), so no attitude
// is held, whatever the controller. Measured (seeds 1-4): wheel 1 leaves the wall 0.22 s after the
// pull begins (0.11 s of it winding in the string's 2 mm of slack) and the attitude passes 30 deg
// 0.12 s later, the robot pushed back by the flow.
TEST(RescueCompliance, TheUpperWheelLiftedAgainstTheFlowTipsTheRobotBackward) {
  const LoopRun r = run_with_tension(Drive{}, 8.0);
  EXPECT_EQ(r.result.outcome, sim::Outcome::unstable) << r.result.outcome_detail;
  EXPECT_LT(r.result.sim_time_s, kTensionOn_s + 0.4);
  const auto t = column(r.csv, "t_s");
  const auto contact1 = column(r.csv, "wheel1_contact");
  const auto speed = column(r.csv, "speed_mps");
  double t_off = std::nan("");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isnan(t_off) && t[i] > kTensionOn_s && contact1[i] == 0.0) t_off = t[i];
  EXPECT_FALSE(std::isnan(t_off)) << "wheel 1 never left the wall";
  EXPECT_LT(speed.back(), 0.0) << "the flow pushes the robot back";
  // The statics behind it, from the scenario's own numbers (centre of mass taken at the body centre).
  const sim::Assets& a = r.assets;
  const double R = a.stance_geometry.pipe_radius_m, rw = a.stance_geometry.wheel_radius_m;
  const double sag = a.stance.sag_m, c60 = 0.5;
  const double h = R * c60 - sag;           // centre of mass above the lower contacts' line
  const double l = (R - rw) * c60 - sag;    // ... above the lower wheels' axle line
  const double D = robot::drag_force_N(a.drag.coeff_N_s2_per_m2, 0.05 - a.flow_velocity_mps);
  const double mg = a.model.mass_kg * 9.81;
  std::printf("[figures] wheel 1 off the wall %.2f s after the pull, unstable at %.2f s; drag %.2f N x h %.1f mm "
              "= %.3f N m > m g l = %.2f N x %.1f mm = %.3f N m\n",
              t_off - kTensionOn_s, r.result.sim_time_s - kTensionOn_s, std::abs(D), h * 1e3, std::abs(D) * h, mg,
              l * 1e3, mg * l);
  EXPECT_GT(std::abs(D) * h, mg * l);
}

// In still water there is no drag to carry, yet the robot on two wheels still tips (an inverted
// pendulum about the lower wheels' axles, which the three-wheel stabilizer does not hold), more
// slowly: a two-wheel stabilizing mode would be needed, and it could only work at low flow.
TEST(RescueCompliance, InStillWaterTheRobotOnTwoWheelsStillTips) {
  Drive d;
  d.still_water = true;
  const LoopRun r = run_with_tension(d, 6.0);
  EXPECT_EQ(r.result.outcome, sim::Outcome::unstable) << r.result.outcome_detail;
  EXPECT_LT(r.result.sim_time_s, kTensionOn_s + 1.0);
  std::printf("[figures] still water, 6 N on string 1: unstable %.2f s after the pull\n",
              r.result.sim_time_s - kTensionOn_s);
}

// A 6 mm step on the crown under wheel 1 at the pass speed: the stabilizer alone stalls with wheel 1
// spinning against the step face (its torque presses the trailing arm out, about 38 N per N m, so
// the arm does not fold), and unloading wheel 1 by 3 N of string (three contacts kept) stalls the
// same way: the string cannot add the traction the crossing lacks.
TEST(RescueCompliance, AnUnloadedUpperWheelStillStallsAtACrownStep) {
  Drive d;
  d.obstacle = "{kind: step, at_s_m: 1.2, height_mm: 6, length_mm: 80, angle_deg: 180, span_deg: 75}";
  d.distance_m = 1.4;
  for (const double tension : {0.0, 3.0}) {
    const LoopRun r = run_with_tension(d, tension);
    EXPECT_EQ(r.result.outcome, sim::Outcome::stuck) << "tension " << tension << ": " << r.result.outcome_detail;
    const auto s = column(r.csv, "s_m");
    const auto w1 = column(r.csv, "wheel1_rate_rad_s");
    double max_spin = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] > 1.15) max_spin = std::max(max_spin, std::abs(w1[i]));
    // Rolling at 0.05 m/s is about 1 rad/s.
    EXPECT_GT(max_spin, 15.0) << "tension " << tension;
    EXPECT_LT(r.result.distance_m, 0.72) << "stopped at the step (s = 1.2 m)";
  }
}

// A hook's wheel torque command replaces the stabilizer's for the ticks it is set (NaN hands back),
// through the wheel motor's speed-torque limits like the stabilizer's own command.
TEST(RunHooks, AWheelTorqueCommandReplacesTheStabilizersThroughTheMotorLimits) {
  Drive d;
  d.still_water = true;
  d.distance_m = 0.2;
  sim::Assets a = sim::build_assets(drive_scenario(d));
  const double dt = a.dt_s;
  const std::int64_t from = std::llround(3.0 / dt), to = std::llround(3.05 / dt);
  std::vector<std::array<double, 3>> applied;
  std::vector<std::int64_t> ticks;
  sim::RunHooks hooks;
  hooks.before_actuation = [&](std::int64_t tick, sim::RunControls& c) {
    if (tick >= from && tick < to) c.wheel_torque_Nm = {0.05, -0.05, 50.0};
    else c.wheel_torque_Nm.fill(std::numeric_limits<double>::quiet_NaN());
  };
  hooks.after_actuation = [&](std::int64_t tick, const sim::Actuation& act) {
    ticks.push_back(tick);
    applied.push_back(act.wheel_torque_Nm);
  };
  std::vector<double> rate3;  // wheel 3's rate after each step: the next tick's motor speed
  hooks.after_step = [&](std::int64_t, const physics::PhysicsWorld& w) { rate3.push_back(w.read_state().wheel_rate_rad_s[2]); };
  const sim::RunResult r = sim::run(a, hooks);
  ASSERT_GT(ticks.size(), static_cast<std::size_t>(to + 10)) << r.outcome_detail;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const std::int64_t t = ticks[k];
    if (t >= from && t < to) {
      ASSERT_EQ(applied[k][0], 0.05) << t;
      ASSERT_EQ(applied[k][1], -0.05) << t;
      // Far beyond stall: the motor's speed-torque line at the wheel's speed, below the stall torque.
      ASSERT_EQ(applied[k][2], robot::apply_limits_Nm(a.wheel_motor, 50.0, rate3[k - 1])) << t;
      ASSERT_LT(applied[k][2], a.wheel_motor.stall_torque_Nm) << t;
    }
  }
  // Before and after the window the stabilizer drives: small forward torques, not the hook's.
  const std::size_t before = static_cast<std::size_t>(from - 1), after = static_cast<std::size_t>(to + 5);
  ASSERT_EQ(ticks[before], from - 1);
  EXPECT_LT(std::abs(applied[before][2]), 0.2);
  EXPECT_NE(applied[before][0], 0.05);
  EXPECT_NE(applied[after][0], 0.05);
}

// ---- Balancing on two wheels in still water (control/two_wheel_balance.hpp, from a run hook) ----
// The winch folds arm 1 (the upper arm) onto its fold stop from t = kTensionOn_s (position mode),
// lifting wheel 1 off the wall; from the tick wheel 1 leaves the wall the hook drives wheels 2 and 3
// with the two-wheel balancer (designed on sim::two_wheel_balance_params at that arm angle, the
// scenario's IMU noise on its inputs) and wheel 1 with 0 N m. After kHold_s the string is released;
// 0.1 s after wheel 1 is back on the wall the stabilizer takes over again.
using balance_run::BalanceRun;
using balance_run::kHold_s;
using balance_run::Lift;

BalanceRun run_balancing(bool balance, std::uint64_t seed = 1, Drive d = Drive{}, Lift lift = Lift{}) {
  return balance_run::run_balancing(balance, std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios", seed, d, lift);
}

// The model's numbers for this robot: the mass is the robot's, G lies ahead of and above the lower
// wheels' axle line, so the balanced robot leans back.
TEST(TwoWheelBalanceLoop, TheModelOfTheRobotWithWheel1Lifted) {
  Drive still;
  still.still_water = true;
  const sim::Assets a = sim::build_assets(drive_scenario(still));
  const control::TwoWheelBalanceParams p = sim::two_wheel_balance_params(a, a.multibody.beta_min_rad);
  EXPECT_EQ(p.flow_velocity_mps, 0.0);
  EXPECT_NEAR(p.mass_kg, a.model.mass_kg, 1e-12);
  EXPECT_GT(p.com_from_axle_m.x(), 0.0);
  EXPECT_GT(p.com_from_axle_m.y(), 0.0);
  // The lower contacts' half-track: R sin 60 deg on the (faceted) wall, within the wheel's size.
  EXPECT_NEAR(p.half_track_m, a.stance_geometry.pipe_radius_m * std::sin(M_PI / 3.0), 0.01);
  std::printf("[figures] two-wheel model: G - A = (%.1f, %.1f) mm, O - A = (%.1f, %.1f) mm, I_zz %.3e kg m^2, "
              "half-track %.1f mm, trim tilt at 0.05 m/s in still water %.2f deg\n",
              p.com_from_axle_m.x() * 1e3, p.com_from_axle_m.y() * 1e3, p.centre_from_axle_m.x() * 1e3,
              p.centre_from_axle_m.y() * 1e3, p.inertia_zz_G_kgm2, p.half_track_m * 1e3,
              control::two_wheel_trim(p, 0.05).tilt_rad * 180.0 / M_PI);
}

// Measured (seeds 1-4, and 0.02 and 0.1 m/s with a hold of 5 s in the exploratory runs): wheel 1 off
// the wall for the whole hold, tilt settled at 11.5-12.1 deg (the model's trim 13.7 deg), heading
// within 0.02 deg; the robot lands wheel 1 and drives on. Without the balancer it tips.
TEST(TwoWheelBalanceLoop, InStillWaterTheBalancerHoldsTheRobotOnTwoWheels) {
  const BalanceRun off = run_balancing(false);
  EXPECT_EQ(off.loop.result.outcome, sim::Outcome::unstable) << off.loop.result.outcome_detail;
  EXPECT_LT(off.loop.result.sim_time_s, kTensionOn_s + 1.0);

  const BalanceRun on = run_balancing(true);
  const sim::RunResult& r = on.loop.result;
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_GE(on.longest_off_s, 2.0);
  EXPECT_FALSE(std::isnan(on.t_handback_s)) << "wheel 1 landed and the stabilizer took over";
  ASSERT_GT(on.settled_ticks, 1000);
  const double r2d = 180.0 / M_PI;
  const double mean_speed = on.speed_sum_mps / on.settled_ticks;
  std::printf("[figures] two wheels in still water at 0.05 m/s: wheel 1 off %.2f s after the pull, off for %.2f s; "
              "settled tilt %.2f..%.2f deg (model trim %.2f), heading <= %.3f deg, mean speed %.4f m/s; "
              "stabilizer back at %.2f s\n",
              on.t_off_s - kTensionOn_s, on.longest_off_s, on.tilt_min_rad * r2d, on.tilt_max_rad * r2d,
              on.trim_tilt_rad * r2d, on.heading_max_rad * r2d, mean_speed, on.t_handback_s);
  EXPECT_LT((on.tilt_max_rad - on.tilt_min_rad) * r2d, 1.5);
  EXPECT_NEAR(0.5 * (on.tilt_max_rad + on.tilt_min_rad), on.trim_tilt_rad, 3.0 / r2d);
  EXPECT_LT(on.heading_max_rad * r2d, 0.5);
  EXPECT_NEAR(mean_speed, 0.05, 0.015);
}

// Against a low flow the balanced robot leans forward instead (drag at the body centre, above the
// axle line, tips it back; G moves ahead to hold it); the lean steers the lower wheels together
// (their axles are not parallel to the tilt axis), the body stays low and the lifted wheel 1 clears
// the crown by 24 mm. A 20 mm crown step at 0.05 m/s against a 0.2 m/s flow:
// the stabilizer alone stalls at it (stuck); lifting wheel 1 from s = 1.0 m to 1.4 m with the
// balancer passes it without touching, lands and drives on. Measured (seeds 1-4, 15 and 20 mm): the
// same outcomes; tilt -12.0 deg settled (model trim -10.6 deg).
TEST(TwoWheelBalanceLoop, AgainstALowFlowTheBalancedLiftPassesACrownStepTheStabilizerStallsAt) {
  Drive d;
  d.flow_mps = 0.2;
  d.distance_m = 1.2;
  d.obstacle = "{kind: step, at_s_m: 1.2, height_mm: 20, length_mm: 80, angle_deg: 180, span_deg: 75}";
  Lift never;
  never.from_s_m = never.to_s_m = 99.0;
  const BalanceRun off = run_balancing(false, 1, d, never);
  EXPECT_EQ(off.loop.result.outcome, sim::Outcome::stuck) << off.loop.result.outcome_detail;
  EXPECT_LT(off.loop.result.distance_m, 0.72) << "stopped at the step (s = 1.2 m)";
  Lift lift;
  lift.from_s_m = 1.0;
  lift.to_s_m = 1.4;
  const BalanceRun on = run_balancing(true, 1, d, lift);
  const sim::RunResult& r = on.loop.result;
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_FALSE(std::isnan(on.t_handback_s)) << "wheel 1 landed beyond the step and the stabilizer took over";
  EXPECT_GE(on.longest_off_s, 5.0) << "wheel 1 stayed off the wall over the whole step";
  const double r2d = 180.0 / M_PI;
  std::printf("[figures] 20 mm crown step, 0.2 m/s flow against, 0.05 m/s: off %s at %.3f m; balanced lift %s, wheel 1 "
              "off for %.2f s, settled tilt %.2f..%.2f deg (model trim %.2f), heading <= %.3f deg\n",
              sim::to_string(off.loop.result.outcome).c_str(), off.loop.result.distance_m, sim::to_string(r.outcome).c_str(),
              on.longest_off_s, on.tilt_min_rad * r2d, on.tilt_max_rad * r2d, on.trim_tilt_rad * r2d, on.heading_max_rad * r2d);
  EXPECT_LT(on.tilt_max_rad, 0.0) << "leaning forward";
  EXPECT_LT(on.heading_max_rad * r2d, 0.5);
}

// The predictive look-ahead's schedule (rescue.clearance_*): a round every clearance_every_ticks
// (10) once the robot has moved clearance_min_travel_m (1 mm) since the last, at least every
// clearance_max_every_ticks (100). On a clear straight at 0.2 m/s a round is due every 10 ticks
// (2 mm); at 0.05 m/s every 20 ticks (1 mm at 0.05 mm per tick); without the travel gate every 10.
// Counted over the whole drive (from the end of the settle phase), by hand below.
TEST(RescueLoop, TheLookAheadIsScheduledByTravel) {
  const auto rounds = [](double speed_mps, double min_travel_m) {
    Drive d;
    d.still_water = true;
    d.speed_mps = speed_mps;
    d.distance_m = 0.3;
    config::Scenario sc = drive_scenario(d);
    sc.rescue.mode = config::RescueMode::predictive;
    sc.rescue.clearance_min_travel_m = min_travel_m;
    const sim::RunResult r = sim::run(sim::build_assets(sc));
    EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
    const double drive_ticks = static_cast<double>(r.ticks) - std::round(sc.start.settle_s * sc.sim.tick_hz);
    return std::make_pair(static_cast<double>(r.clearance_queries), drive_ticks);
  };
  const auto [fast, fast_ticks] = rounds(0.2, 0.001);
  const auto [slow, slow_ticks] = rounds(0.05, 0.001);
  const auto [ungated, ungated_ticks] = rounds(0.05, 0.0);
  std::printf("[figures] look-ahead rounds: 0.2 m/s %.0f in %.0f drive ticks; 0.05 m/s %.0f in %.0f; 0.05 m/s "
              "without the travel gate %.0f in %.0f\n",
              fast, fast_ticks, slow, slow_ticks, ungated, ungated_ticks);
  // By hand. Without the gate: one round per 10 drive ticks, ceil(ticks / 10).
  EXPECT_NEAR(ungated, std::ceil(ungated_ticks / 10.0), 1.0);
  // 0.2 m/s: the reference ramps at 0.2 m/s^2. For the first 0.5 s, 10 ticks cover less than 1 mm,
  // so the gate spaces the rounds by 1 mm (0.025 m: 25 rounds). Then one every 10 ticks: 50 in the
  // rest of the ramp, and 100 in the 1 s at speed (0.2 m of the 0.3 m). 175 in all.
  EXPECT_NEAR(fast, 175.0, 3.0);
  // 0.05 m/s: the ramp takes 0.25 s (6.25 mm, about 6 rounds). After it, 20 ticks cover exactly
  // 1 mm, so a round comes every 20 or 21 ticks: between 5875 / 21 + 6 = 286 and 5875 / 20 + 7 = 301.
  EXPECT_GE(slow, 286.0);
  EXPECT_LE(slow, 301.0);
}

// ---- benches/scenarios/rescue_demo.yaml: the demonstration, run as the file says ----
// A 20 mm crown step in wheel 1's track, 0.2 m/s flow against, cruise 0.1 m/s, two_wheel_balance on.
// Measured (seeds 1-8, `inpipe run ... --seed N`): off stuck at s = 1.209 m every time, reactive and
// predictive passed every time with one activation; lean in the pass -18.3..-2.5 deg (reactive) and
// -17.1..-11.9 deg (predictive); odometry within 3.1 cm (reactive) and 1.1 cm (predictive).

config::Scenario demo_scenario(config::RescueMode mode) {
  config::Scenario sc = config::load_scenario_file(std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/rescue_demo.yaml");
  sc.rescue.mode = mode;
  return sc;
}

struct DemoFacts {
  sim::RunResult r;
  double step_s_m = 0.0;  // where the step begins (the scenario's at_s_m)
  config::Scenario sc;
  double drag_coeff_N_s2_per_m2 = 0.0, flow_velocity_mps = 0.0;  // the assets' drag law and flow
};

DemoFacts run_demo(config::RescueMode mode, bool still_water = false) {
  config::Scenario sc = demo_scenario(mode);
  if (still_water) {
    sc.flow.speed_fitted = false;
    sc.flow.speed_mps = 0.0;
  }
  DemoFacts f;
  f.step_s_m = sc.obstacles.at(0).at_s_m;
  const sim::Assets a = sim::build_assets(sc);
  f.r = sim::run(a);
  f.sc = sc;
  f.drag_coeff_N_s2_per_m2 = a.drag.coeff_N_s2_per_m2;
  f.flow_velocity_mps = a.flow_velocity_mps;
  return f;
}

// The stabilizer alone at the default contact (analytic wall, direct solve, creep): cruising, the
// lower wheels carry the drag well inside their friction limit, but wheel 1 cannot roll up the
// step's face: it spins, the robot stops at the step and tilts nose up past the monitor's 30 deg:
// unstable. (With the earlier rigid-Coulomb contact the wedge had the lower wheels at 0.96 of their
// limit already while cruising, and the robot ended stuck at 21 deg.) The scenario comment's
// figures are checked here.
TEST(RescueDemo, TheStabilizerAloneFailsAtTheCrownStep) {
  const DemoFacts f = run_demo(config::RescueMode::off);
  const sim::RunResult& r = f.r;
  EXPECT_EQ(r.outcome, sim::Outcome::unstable) << r.outcome_detail;
  EXPECT_EQ(r.rescue_activations, 0);
  const double s_end = r.trajectory.back().s_m;
  EXPECT_GT(s_end, f.step_s_m - 0.05);
  EXPECT_LT(s_end, f.step_s_m + 0.03) << "stopped at the step";
  double use_sum = 0.0, drag_sum = 0.0, wheel1_spin = 0.0, tilt = 0.0;
  int cruise = 0;
  const double mu = f.sc.robot.wheel_friction * f.sc.pipe.wall_friction;  // Bullet's combination
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.t_s >= 4.0 && smp.s_m < f.step_s_m - 0.1) {  // cruising, before the step
      for (int i = 1; i < 3; ++i) use_sum += 0.5 * smp.friction_force_N[i] / (mu * smp.normal_force_N[i]);
      drag_sum += -smp.drag_N;
      ++cruise;
    }
    if (smp.s_m > f.step_s_m - 0.05) {
      wheel1_spin = std::max(wheel1_spin, smp.wheel_rate_rad_s[0]);
      tilt = std::max(tilt, smp.yaw_rad);
    }
  }
  ASSERT_GT(cruise, 100);
  const double r2d = 180.0 / M_PI;
  const double use_low = use_sum / cruise;
  std::printf("[figures] rescue_demo off: drag %.2f N while cruising, lower wheels' mean friction use %.2f; at the "
              "step wheel 1 spins up to %.1f rad/s, tilt up to %.1f deg; stopped at s = %.3f m (%s)\n",
              drag_sum / cruise, use_low, wheel1_spin, tilt * r2d, s_end, sim::to_string(r.outcome).c_str());
  // The drag law at the cruise speed against the flow, c (v - v_flow)^2 (3.0 N).
  const double v_rel = f.sc.goal.speed_mps - f.flow_velocity_mps;
  EXPECT_NEAR(drag_sum / cruise, f.drag_coeff_N_s2_per_m2 * v_rel * v_rel, 0.1);
  // The drag's share at the lower wheels' press (about 8 N each at mu 0.6) is about 0.3 of their
  // limit; measured below it (the upper wheel carries a share): far from slipping while cruising.
  EXPECT_LT(use_low, 0.5);
  EXPECT_GT(wheel1_spin, 10.0 * f.sc.goal.speed_mps / f.sc.robot.wheel_radius_m) << "wheel 1 slips: ten times its rolling rate";
  EXPECT_GT(tilt * r2d, 15.0);
}

// Both rescue modes: wheel 1 lifted by its string, the robot balanced on the lower two, the step
// passed without wheel 1 touching anything, wheel 1 landed beyond it, the stabilizer back in charge.
void expect_balanced_pass(const DemoFacts& f, control::RescueTrigger trigger, const char* label = "rescue_demo") {
  const sim::RunResult& r = f.r;
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_EQ(r.rescue_activations, 1);
  ASSERT_EQ(r.rescue_events.size(), 1u);
  EXPECT_EQ(r.rescue_events[0].trigger, trigger);
  EXPECT_EQ(r.rescue_events[0].arms, (std::array<bool, 3>{true, false, false}));
  double lean_min = 0.0, lean_max = -1.0, pitch_max = 0.0, s_first = -1.0, s_last = -1.0;
  int pass_samples = 0, pass_contacts = 0, backup_samples = 0;
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.rescue_state == control::RescueStateKind::backup) ++backup_samples;
    if (!smp.rescue_balancing) continue;
    if (s_first < 0.0) s_first = smp.s_m;
    s_last = smp.s_m;
    pitch_max = std::max(pitch_max, std::abs(smp.pitch_rad));
    if (smp.rescue_state == control::RescueStateKind::pass) {
      ++pass_samples;
      pass_contacts += smp.contact[0];
      lean_min = std::min(lean_min, smp.yaw_rad);
      lean_max = pass_samples == 1 ? smp.yaw_rad : std::max(lean_max, smp.yaw_rad);
    }
  }
  const double r2d = 180.0 / M_PI;
  std::printf("[figures] %s %s: balanced from s = %.3f to %.3f m (step at %.2f m), %d pass samples with "
              "wheel 1 touching in %d; lean in the pass %.1f..%.1f deg; |pitch| <= %.2f deg; backup samples %d; %s\n",
              label, control::to_string(trigger), s_first, s_last, f.step_s_m, pass_samples, pass_contacts, lean_min * r2d,
              lean_max * r2d, pitch_max * r2d, backup_samples, sim::to_string(r.outcome).c_str());
  ASSERT_GT(pass_samples, 200);
  EXPECT_EQ(pass_contacts, 0) << "wheel 1 stayed off the wall and the step over the whole pass";
  EXPECT_LT(s_first, f.step_s_m - 0.05) << "lifted before wheel 1 (behind the body centre) reached the step";
  EXPECT_GT(s_last, f.step_s_m + 0.15) << "landed beyond the 80 mm step";
  EXPECT_LT(lean_max, 0.0) << "leaning forward against the flow";
  EXPECT_GT(lean_min * r2d, -25.0);
  EXPECT_LT(pitch_max * r2d, 1.0);
  // Back on three wheels at the end.
  EXPECT_EQ(r.trajectory.back().contact, (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(r.trajectory.back().rescue_balancing, 0);
  if (trigger == control::RescueTrigger::predicted) EXPECT_EQ(backup_samples, 0);
  else EXPECT_GT(backup_samples, 100) << "the reactive lift backs off the step first";
}

TEST(RescueDemo, TheReactiveRescueBacksOffLiftsWheel1AndPasses) {
  expect_balanced_pass(run_demo(config::RescueMode::reactive), control::RescueTrigger::deviation);
}

TEST(RescueDemo, ThePredictiveRescueLiftsWheel1BeforeTheStepAndPasses) {
  expect_balanced_pass(run_demo(config::RescueMode::predictive), control::RescueTrigger::predicted);
}

// The same lift on the 9 in variant (robots/smartcrawler_9in.yaml in benches/scenarios/
// straight_9in.yaml, its balancer designed from its own mass properties): rescue_demo's step, flow,
// speed and rescue settings. Measured (benches/studies/nine_inch_crown_step.yaml, 4 seeds): the
// stabilizer alone is stuck from 10 mm, both rescue modes pass up to 25 mm.
TEST(RescueDemo, TheNineInchVariantLiftsWheel1OverTheSameStep) {
  const config::Scenario demo = demo_scenario(config::RescueMode::off);
  config::Scenario sc = config::load_scenario_file(std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/straight_9in.yaml");
  sc.obstacles = demo.obstacles;
  sc.flow = demo.flow;
  sc.goal = demo.goal;
  sc.rescue = demo.rescue;
  ASSERT_TRUE(sc.rescue.two_wheel_balance);
  const sim::RunResult off = sim::run(sim::build_assets(sc));
  EXPECT_EQ(off.outcome, sim::Outcome::stuck) << off.outcome_detail;
  sc.rescue.mode = config::RescueMode::predictive;
  DemoFacts pred;
  pred.r = sim::run(sim::build_assets(sc));
  pred.step_s_m = demo.obstacles.at(0).at_s_m;
  pred.sc = sc;
  EXPECT_EQ(pred.r.arm_module, "9in");
  expect_balanced_pass(pred, control::RescueTrigger::predicted, "9 in variant, rescue_demo's step");
}

// The finding the scenario's comment states: in still water the balanced robot leans back instead
// and the lifted wheel meets the step. At the default contact the reactive rescue still passes,
// scraping wheel 1 over the edge (measured; with the earlier rigid-Coulomb contact it ended stuck
// after three attempts).
TEST(RescueDemo, InStillWaterTheLiftedWheelMeetsTheStep) {
  const DemoFacts f = run_demo(config::RescueMode::reactive, true);
  EXPECT_EQ(f.r.outcome, sim::Outcome::passed) << f.r.outcome_detail;
  int touching = 0;
  double lean_max = -1.0;
  for (const sim::Sample& smp : f.r.trajectory) {
    if (!smp.rescue_balancing || smp.rescue_state != control::RescueStateKind::pass) continue;
    touching += smp.contact[0];
    lean_max = std::max(lean_max, smp.yaw_rad);
  }
  std::printf("[figures] rescue_demo in still water, reactive: %s; lean in the pass up to %.1f deg; wheel 1 touching "
              "in %d pass samples\n",
              sim::to_string(f.r.outcome).c_str(), lean_max * 180.0 / M_PI, touching);
  EXPECT_GT(lean_max, 0.0) << "leaning back";
  EXPECT_GT(touching, 0);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RescueLoop, CliRescueOverridesTheScenarioAndRefusesBadValues) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / ("inpipe_rescue_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bin = INPIPE_CLI_BINARY;
  EXPECT_EQ(shell("'" + bin + "' run --rescue sometimes 2>'" + (dir / "bad.err").string() + "' >/dev/null"), 2);
  const std::string err = slurp(dir / "bad.err");
  EXPECT_NE(err.find("--rescue"), std::string::npos) << err;
  EXPECT_NE(err.find("allowed: off, reactive, predictive"), std::string::npos) << err;

  std::ofstream(dir / "short.yaml") << "name: short\nrobot: {file: " << INPIPE_SOURCE_DIR
                                    << "/robots/smartcrawler.yaml}\ngoal: {distance_m: 0.2}\n"
                                       "start: {settle_s: 0.2}\nrescue: {mode: off}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(shell("'" + bin + "' run '" + (dir / "short.yaml").string() + "' --rescue predictive --quiet --out '" +
                  out.string() + "'"),
            0);
  const std::string resolved = slurp(out / "resolved.yaml");
  EXPECT_NE(resolved.find("rescue:\n  mode: predictive\n  clearance_every_ticks: 10\n  clearance_min_travel_m: 0.001\n"
                          "  clearance_max_every_ticks: 100\n  horizon_m: 0.5\n"),
            std::string::npos)
      << resolved;
  EXPECT_NE(slurp(out / "summary.json").find("\"rescue_mode\": \"predictive\""), std::string::npos);
  const std::string csv = slurp(out / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",drag_N,hull_contact,rescue_state,rescue_activations,rescue_trigger,rescue_target1_deg,"),
            std::string::npos)
      << header;
  EXPECT_EQ(header.rfind("tick,t_s,phase,s_m,", 0), 0u);
  fs::remove_all(dir);
}

// The crown tees (benches/scenarios/tee_run_crown_*.yaml): straight through a near-equal tee whose
// branch leaves upward, so that the opening lies across wheel 1's track only, against a 0.2 m/s
// flow. The opening on wheel 1's line, from the tee's geometry (network::tee_opening_on_run_line at
// phi = 0, a brute-force-checked formula), is [centre - r, centre + r]. The stabilizer alone loses
// the wall there (not passed, and the run ends over the opening); the paper's reactive rescue acts
// only once the wheel has dropped (not passed); the predictive rescue, told of the gap by the pipe
// map, lifts wheel 1 before it and carries the robot across on the balancer: passed, one
// activation of arm 1, balanced over the whole opening with wheel 1 touching nothing there, the
// stabilizing angles back within 2 deg after the tee. Started 1.5 m in to keep the suite short.
struct CrownRun {
  sim::RunResult r;
  double gap_begin_m = 0.0, gap_end_m = 0.0;  // arc lengths of the opening on wheel 1's line
  double tee_end_m = 0.0;
};
CrownRun run_crown(const char* scenario, config::RescueMode mode,
                   const std::function<void(config::Scenario&)>& change = nullptr) {
  config::Scenario sc =
      config::load_scenario_file(std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/" + scenario + ".yaml");
  sc.rescue.mode = mode;
  if (change) change(sc);
  sc.start.axial_position_m = 1.5;
  sc.goal.distance_m -= 1.0;
  const sim::Assets a = sim::build_assets(sc);
  CrownRun out;
  const auto tee = a.route.next_junction(0.0);
  EXPECT_TRUE(tee && tee->kind == network::SegmentKind::tee && tee->choice == network::TeeChoice::run);
  if (!tee) return out;
  EXPECT_NEAR(tee->opening_toward_P.y(), 1.0, 1e-12) << "the branch leaves upward";
  const auto gap = network::tee_opening_on_run_line(tee->radius_begin_m, tee->branch_radius_m, tee->angle_rad, 0.0);
  EXPECT_TRUE(gap.has_value());
  if (!gap) return out;
  const double centre = 0.5 * (tee->s_begin_m + tee->s_end_m);
  out.gap_begin_m = centre + gap->begin_m;
  out.gap_end_m = centre + gap->end_m;
  out.tee_end_m = tee->s_end_m;
  out.r = sim::run(a);
  return out;
}

class CrownTee : public ::testing::TestWithParam<const char*> {};

TEST_P(CrownTee, OnlyThePredictiveBalancedLiftCrossesTheOpening) {
  for (const config::RescueMode mode : {config::RescueMode::off, config::RescueMode::reactive}) {
    const CrownRun c = run_crown(GetParam(), mode);
    const double s_end = c.r.trajectory.back().s_m;
    std::printf("[figures] %s, rescue %s: %s at s = %.3f m (opening on wheel 1's line %.3f..%.3f m)\n", GetParam(),
                config::to_string(mode).c_str(), sim::to_string(c.r.outcome).c_str(), s_end, c.gap_begin_m,
                c.gap_end_m);
    EXPECT_NE(c.r.outcome, sim::Outcome::passed);
    EXPECT_GT(s_end, c.gap_begin_m - 0.05) << "lost before the opening";
    EXPECT_LT(s_end, c.gap_end_m) << "lost beyond the opening";
  }
  const CrownRun c = run_crown(GetParam(), config::RescueMode::predictive);
  const sim::RunResult& r = c.r;
  EXPECT_FALSE(r.balanced_lift_refused) << "trim lean " << r.balance_trim_tilt_deg << " deg";
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_EQ(r.rescue_activations, 1);
  ASSERT_EQ(r.rescue_events.size(), 1u);
  EXPECT_EQ(r.rescue_events[0].trigger, control::RescueTrigger::predicted);
  EXPECT_EQ(r.rescue_events[0].arms, (std::array<bool, 3>{true, false, false}));
  double s_first = -1.0, s_last = -1.0, lean = 0.0, after = 0.0;
  int over_gap = 0, touching_over_gap = 0, unbalanced_over_gap = 0;
  for (const sim::Sample& smp : r.trajectory) {
    if (smp.s_m > c.gap_begin_m && smp.s_m < c.gap_end_m) {
      ++over_gap;
      touching_over_gap += smp.contact[0];
      unbalanced_over_gap += smp.rescue_balancing == 0;
    }
    if (smp.s_m > c.tee_end_m + 0.3)
      after = std::max(after, std::max(std::abs(smp.pitch_rad), std::abs(smp.yaw_rad)) * 180.0 / M_PI);
    if (!smp.rescue_balancing) continue;
    if (s_first < 0.0) s_first = smp.s_m;
    s_last = smp.s_m;
    lean = std::min(lean, smp.yaw_rad * 180.0 / M_PI);
  }
  std::printf("[figures] %s, rescue predictive: %s; balanced from s = %.3f to %.3f m, %d samples over the opening "
              "with wheel 1 touching in %d; lean down to %.1f deg; max |angle| %.2f deg after the tee\n",
              GetParam(), sim::to_string(r.outcome).c_str(), s_first, s_last, over_gap, touching_over_gap, lean, after);
  ASSERT_GT(over_gap, 300);
  EXPECT_EQ(unbalanced_over_gap, 0) << "balanced over the whole opening";
  EXPECT_EQ(touching_over_gap, 0) << "wheel 1 touched nothing over the opening";
  EXPECT_LT(s_first, c.gap_begin_m);
  EXPECT_GT(s_last, c.gap_end_m);
  EXPECT_LT(after, 2.0);
  EXPECT_EQ(r.trajectory.back().contact, (std::array<int, 3>{1, 1, 1}));
}

// Against the drag fit's 0.43 m/s flow the balanced lift cannot end in a pass: the balancer's trim
// at the pass speed leans the robot beyond monitor.unstable_angle (physics-findings section 9). The
// run refuses the lift before it starts (sim/start.cpp) and the machine runs as the paper's: it acts
// only once wheel 1 has dropped into the opening, backs off and retries, and gives up (stuck)
// instead of losing the robot before the opening (without the refusal: unstable, s = 2.42 m in
// 14 in). The refusal follows the scenario's own angle: with monitor.unstable_angle raised past the
// trim, the lift is made again.
TEST_P(CrownTee, AgainstTheFittedFlowTheLiftIsRefusedAndTheRunEndsStuck) {
  const auto fitted = [](config::Scenario& sc) { sc.flow.speed_fitted = true; };
  const CrownRun c = run_crown(GetParam(), config::RescueMode::predictive, fitted);
  const sim::RunResult& r = c.r;
  const double s_end = r.trajectory.back().s_m;
  std::printf("[figures] %s, fitted flow, rescue predictive: trim lean %.1f deg, %s at s = %.3f m (opening on wheel "
              "1's line %.3f..%.3f m): %s\n",
              GetParam(), r.balance_trim_tilt_deg, sim::to_string(r.outcome).c_str(), s_end, c.gap_begin_m,
              c.gap_end_m, r.outcome_detail.c_str());
  EXPECT_GT(std::abs(r.balance_trim_tilt_deg), 30.0);
  EXPECT_TRUE(r.balanced_lift_refused);
  EXPECT_EQ(r.outcome, sim::Outcome::stuck) << r.outcome_detail;
  EXPECT_NE(r.outcome_detail.find("the balanced lift was refused"), std::string::npos) << r.outcome_detail;
  for (const control::RescueEvent& e : r.rescue_events)
    EXPECT_NE(e.trigger, control::RescueTrigger::predicted) << "a gap is acted on only by a balanced lift";
  if (!r.rescue_events.empty()) {
    EXPECT_GT(r.rescue_events[0].s_m, c.gap_begin_m - 0.05) << "activated before the opening";
  }
  // Behind the opening by at most the machine's backups (one per retry), not beyond it.
  const control::RescueParams defaults;
  EXPECT_GT(s_end, c.gap_begin_m - 0.05 - defaults.max_retries * defaults.backup_distance_m);
  EXPECT_LT(s_end, c.gap_end_m);
  for (const sim::Sample& smp : r.trajectory) ASSERT_EQ(smp.rescue_balancing, 0);

  const CrownRun wide = run_crown(GetParam(), config::RescueMode::predictive, [&](config::Scenario& sc) {
    fitted(sc);
    sc.monitor.unstable_angle_rad = (std::abs(r.balance_trim_tilt_deg) + 5.0) * M_PI / 180.0;
  });
  std::printf("[figures] %s, fitted flow, monitor angle %.1f deg: %s, %d activations\n", GetParam(),
              std::abs(r.balance_trim_tilt_deg) + 5.0, sim::to_string(wide.r.outcome).c_str(),
              wide.r.rescue_activations);
  EXPECT_FALSE(wide.r.balanced_lift_refused);
  EXPECT_EQ(wide.r.balance_trim_tilt_deg, r.balance_trim_tilt_deg);
  EXPECT_GE(wide.r.rescue_activations, 1);
}

INSTANTIATE_TEST_SUITE_P(Catalog, CrownTee, ::testing::Values("tee_run_crown_14x13p5in", "tee_run_crown_18x17p46in"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

}  // namespace
}  // namespace inpipe
