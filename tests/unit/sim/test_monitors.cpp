// The monitors (src/sim/monitors.hpp, private to sim): each outcome's rule as the scenario's
// monitor keys state it, and the order that decides ties, on a run state set by hand (the default
// scenario at tick 0, then edited), not on a simulated run.
#include <cmath>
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
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::unstable);
  st.truth.euler.pitch_rad = 0.0;
  st.truth.euler.yaw_rad = 31.0 * kPi / 180.0;
  EXPECT_EQ(outcome_of(st), "unstable");
}

TEST(Monitors, LostContactLongerThanTheLimitNamesTheWheel) {
  RunState st(assets());
  st.tally.no_contact_run = {0, 500, 0};  // exactly the limit: not yet
  EXPECT_EQ(outcome_of(st), "none");
  st.tally.no_contact_run = {0, 501, 0};
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::lost_contact);
  EXPECT_EQ(v->detail, "wheel 2 out of contact longer than monitor.lost_contact_s");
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
  EXPECT_EQ(v->detail, "");
}

TEST(Monitors, TimeoutOnTheLastTick) {
  RunState st(assets());
  st.tick = 39998;  // the 39999th tick
  EXPECT_EQ(outcome_of(st), "none");
  st.tick = 39999;  // the 40000th: 40 s have passed after its step
  const auto v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::timeout);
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
  EXPECT_EQ(v->detail, "less than monitor.stuck_min_progress_m in monitor.stuck_window_s");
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
  st.rescue_gave_up = true;               // the rescue gave up
  v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::stuck);
  EXPECT_EQ(v->detail.rfind("the self-rescue gave up", 0), 0u) << v->detail;
  // A non-finite state is a physics fault before everything else.
  st.world.add_base_force_W(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  st.world.step();
  ASSERT_FALSE(st.world.state_is_finite());
  v = first_verdict(assets(), st);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->outcome, Outcome::physics_fault);
  EXPECT_EQ(v->detail, "non-finite state");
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
