// The self-rescue actuator: commanding a rescue winch retracts its arm against the wall-press
// spring, within the motor's limits; paying the string out lets the spring raise the arm again.
// (When to retract is the rescue controller's job, a later issue; here the command is scripted.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inpipe/config/load.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

TEST(RescueActuator, WinchRetractsTheUpperArmAndReleasesIt) {
  config::Scenario sc = config::default_scenario();
  // On a test stand: the central processor is clamped, so retracting the upper arm lifts its wheel
  // off the wall without the body moving. (In a free robot standing in the pipe, the upper wheel
  // leaving the wall leaves the stabilizer two wheels for three quantities and the body tips: see
  // docs/physics-findings.md.)
  sc.start.clamped = true;
  sc.start.settle_s = 6.0;
  sc.goal.timeout_s = 6.0;
  sc.sim.record_every_ticks = 10;
  sc.monitor.lost_contact_s = 10.0;  // the retracted wheel leaves the wall on purpose
  const sim::Assets a = sim::build_assets(sc);
  const double beta0 = a.stance.beta_rad[0];
  const double target = a.multibody.beta_min_rad + deg2rad(3.0);
  sim::RunHooks hooks;
  hooks.before_actuation = [&](std::int64_t tick, sim::RunControls& c) {
    c.winch_target_beta_rad[0] = (tick >= 500 && tick < 3000) ? target : NAN;  // retract 0.5-3.0 s
  };
  const sim::RunResult r = sim::run(a, hooks);

  double beta_retracted = 0.0, beta_released = 0.0, max_tension = 0.0;
  for (const auto& s : r.trajectory) {
    if (s.t_s > 2.8 && s.t_s < 3.0) beta_retracted = s.beta_rad[0];
    if (s.t_s > 5.5) beta_released = s.beta_rad[0];
    max_tension = std::max(max_tension, s.string_tension_N[0]);
  }
  // The string can only pull up to the motor's stall torque over the spool radius.
  const double tension_limit =
      robot::available_torque_Nm(a.winch.motor, 0.0, 1.0) / a.winch.geometry.spool_radius_m;
  std::printf("[figures] upper arm: settled %.2f deg, commanded %.2f deg, retracted %.2f deg, released %.2f deg; "
              "peak tension %.1f N (limit %.1f N)\n",
              rad2deg(beta0), rad2deg(target), rad2deg(beta_retracted), rad2deg(beta_released), max_tension,
              tension_limit);
  EXPECT_LT(beta_retracted, beta0 - deg2rad(10.0));           // it retracted
  EXPECT_NEAR(beta_retracted, target, deg2rad(2.0));          // to about the commanded angle
  EXPECT_NEAR(beta_released, beta0, deg2rad(1.5));            // the spring raised it again
  EXPECT_GT(max_tension, 0.0);
  EXPECT_LE(max_tension, tension_limit * (1.0 + 1e-9));
  // The string never pushes and is slack before the command.
  for (const auto& s : r.trajectory) {
    EXPECT_GE(s.string_tension_N[0], 0.0);
    if (s.t_s < 0.5) {
      EXPECT_EQ(s.string_tension_N[0], 0.0);
    }
  }
}

}  // namespace
}  // namespace inpipe
