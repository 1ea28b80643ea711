// The monitors (src/sim/monitors.hpp, private to sim): each outcome's rule as the scenario's
// monitor keys state it, and the order that decides ties, on a run state set by hand (the default
// scenario at tick 0, then edited), not on a simulated run.
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "monitors.hpp"

namespace inpipe::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

const Assets& assets() {
  static const Assets a = build_assets(config::default_scenario());
  return a;
}

// Default scenario: 1 kHz, monitor.unstable_angle 30 deg, lost_contact 0.5 s (500 ticks), stuck
// window 5 s (5000 ticks) and 0.02 m, goal 3 m in 40 s (40000 ticks), settle 1 s (1000 ticks).
// The outcome the monitors name, "none" while the run goes on.
std::string outcome_of(const RunState& st) {
  const std::optional<Verdict> v = first_verdict(assets(), st);
  return v ? to_string(v->outcome) : "none";
}

TEST(Monitors, TheDefaultLimitsInTicks) {
  const RunSpec& s = assets().spec;
  EXPECT_EQ(s.monitor.lost_contact_ticks, 500);
  EXPECT_EQ(s.monitor.stuck_window_ticks, 5000);
  EXPECT_EQ(s.clock.timeout_ticks, 40000);
  EXPECT_EQ(s.clock.settle_ticks, 1000);
  EXPECT_NEAR(s.monitor.unstable_angle_deg, 30.0, 1e-12);
}

TEST(Monitors, NoneAtTheStart) {
  RunState st(assets());
  EXPECT_EQ(outcome_of(st), "none");
}

TEST(Monitors, UnstableBeyondTheAngleNotAtIt) {
  RunState st(assets());
  st.truth.euler.pitch_rad = 30.0 * kPi / 180.0 * (1.0 - 1e-12);
  EXPECT_EQ(outcome_of(st), "none");
  st.truth.euler.pitch_rad = -30.01 * kPi / 180.0;
  st.tick = 14200;
  st.truth.s_m = 2.98;
  auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::unstable);
  // The quantity, its value, the limit as the scenario states it, the tick's time and the true s.
  EXPECT_EQ(v->detail, "pitch -30.01 deg beyond monitor.unstable_angle 30 deg at t = 14.200 s, s = 2.980 m");
  st.truth.euler.pitch_rad = 0.0;
  st.truth.euler.yaw_rad = 31.0 * kPi / 180.0;
  v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->detail, "yaw 31.00 deg beyond monitor.unstable_angle 30 deg at t = 14.200 s, s = 2.980 m");
}

TEST(Monitors, LostContactLongerThanTheLimitNamesTheWheel) {
  RunState st(assets());
  st.tally.no_contact_run = {0, 500, 0};  // exactly the limit: not yet
  EXPECT_EQ(outcome_of(st), "none");
  st.tally.no_contact_run = {0, 501, 0};
  st.tick = 3000;
  st.truth.s_m = 1.25;
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::lost_contact);
  EXPECT_EQ(v->detail, "wheel 2 out of contact for 0.501 s, longer than monitor.lost_contact 0.5 s at t = 3.000 s, s = 1.250 m");
}

TEST(Monitors, PassedOnceTheGoalDistanceIsDriven) {
  RunState st(assets());
  st.tick = 2000;
  st.driving = true;
  st.s_drive_start_m = 0.5;
  st.truth.s_m = 3.49;
  EXPECT_EQ(outcome_of(st), "none");
  st.truth.s_m = 3.5;
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::passed);
  EXPECT_EQ(v->detail, "3.000 m driven, goal.distance 3 m, at t = 2.000 s, s = 3.500 m");
}

TEST(Monitors, TimeoutOnTheLastTick) {
  RunState st(assets());
  st.tick = 39998;  // the 39999th tick
  EXPECT_EQ(outcome_of(st), "none");
  st.tick = 39999;  // the 40000th: 40 s have passed after its step
  st.driving = true;
  st.s_drive_start_m = 0.5;
  st.truth.s_m = 2.75;
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::timeout);
  EXPECT_EQ(v->detail, "goal.timeout 40 s reached with 2.250 m of goal.distance 3 m driven at t = 39.999 s, s = 2.750 m");
}

// Progress is looked at every 100 ticks after the drive began, once the window spans 5 s.
TEST(Monitors, StuckWhenTheWindowShowsTooLittleProgress) {
  RunState st(assets());
  st.driving = true;
  st.tick = 1000 + 5000;
  st.truth.s_m = 1.019;
  st.tally.progress = {{1000, 1.0}, {3000, 1.01}, {st.tick, st.truth.s_m}};
  auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::stuck);
  EXPECT_EQ(v->detail,
            "progress 0.019 m in 5.000 s, less than monitor.stuck_min_progress 0.02 m in monitor.stuck_window 5 s "
            "at t = 6.000 s, s = 1.019 m");
  st.truth.s_m = 1.021;  // 21 mm in 5 s: enough
  st.tally.progress.back().second = st.truth.s_m;
  EXPECT_EQ(outcome_of(st), "none");
  st.truth.s_m = 1.019;
  st.tally.progress = {{1100, 1.0}, {st.tick, st.truth.s_m}};  // a window shorter than 5 s
  EXPECT_EQ(outcome_of(st), "none");
  st.tally.progress = {{1000, 1.0}, {st.tick + 1, st.truth.s_m}};
  ++st.tick;  // not a multiple of 100 ticks after the drive began: not looked at
  EXPECT_EQ(outcome_of(st), "none");
}

// An explosion: a body faster than monitor.max_speed (5 m/s) names its speed, the limit and where.
TEST(Monitors, PhysicsFaultNamesTheSpeed) {
  RunState st(assets());
  st.world.add_base_force_W(Eigen::Vector3d(1.0e6, 0.0, 0.0));  // far beyond 5 m/s within one step
  st.world.step();
  ASSERT_TRUE(st.world.state_is_finite());
  const double speed_mps = st.world.read_state().v_WB_W.norm();
  ASSERT_GT(speed_mps, 5.0);
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::physics_fault);
  char expected[160];
  std::snprintf(expected, sizeof expected, "body speed %.3f m/s beyond monitor.max_speed 5 m/s at t = 0.000 s, s = %.3f m",
                speed_mps, st.truth.s_m);
  EXPECT_EQ(v->detail, expected);
}

// Several monitors would speak at once: the list's order decides (physics fault, the rescue gave
// up, blocked before a junction, unstable, lost contact, passed, timeout, stuck).
TEST(Monitors, TheOrderDecidesTies) {
  RunState st(assets());
  st.driving = true;
  st.tick = 39999;                        // timeout
  st.s_drive_start_m = 0.5;
  st.truth.s_m = 3.6;                     // passed
  st.tally.progress = {{st.tick - 5000, 3.6}, {st.tick, 3.6}};
  st.tally.no_contact_run = {600, 0, 0};  // lost contact
  EXPECT_EQ(outcome_of(st), "lost_contact");
  st.truth.euler.yaw_rad = 0.7;           // unstable (40 deg)
  EXPECT_EQ(outcome_of(st), "unstable");
  st.phase_blocked = true;                // stopped before a junction
  auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::stuck);
  EXPECT_EQ(v->detail.rfind("stopped before the junction", 0), 0u) << v->detail;
  EXPECT_NE(v->detail.find(") at t = 39.999 s, s = 3.600 m"), std::string::npos) << v->detail;
  st.rescue_gave_up = true;               // the rescue gave up
  v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::stuck);
  EXPECT_EQ(v->detail.rfind("the self-rescue gave up", 0), 0u) << v->detail;
  EXPECT_NE(v->detail.find(" at t = 39.999 s, s = 3.600 m"), std::string::npos) << v->detail;
  // A non-finite state is a physics fault before everything else.
  st.world.add_base_force_W(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  st.world.step();
  ASSERT_FALSE(st.world.state_is_finite());
  v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::physics_fault);
  EXPECT_EQ(v->detail, "non-finite state at t = 39.999 s, s = 3.600 m");
  // Without the earlier ones: passed before timeout before stuck. At tick 40000 all three would
  // speak (40001 ticks passed; 39000 ticks after the drive began, a multiple of 100).
  RunState late(assets());
  late.driving = true;
  late.tick = 40000;
  late.s_drive_start_m = 0.5;
  late.truth.s_m = 3.6;
  late.tally.progress = {{late.tick - 5000, 3.6}, {late.tick, 3.6}};
  EXPECT_EQ(outcome_of(late), "passed");
  late.truth.s_m = 3.4;  // 2.9 m driven: not passed, and no progress in the window
  late.tally.progress = {{late.tick - 5000, 3.4}, {late.tick, 3.4}};
  EXPECT_EQ(outcome_of(late), "timeout");
  late.tick = 39000;     // before the timeout: the stuck window speaks
  late.tally.progress = {{late.tick - 5000, 3.4}, {late.tick, 3.4}};
  EXPECT_EQ(outcome_of(late), "stuck");
}

}  // namespace
}  // namespace inpipe::sim
