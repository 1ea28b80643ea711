#pragma once
// The phases of one tick, in the order run() calls them:
//   sense -> [estimate -> decide, on control ticks] -> actuate -> one physics step -> record
// then the monitors (monitors.hpp). Each reads the assets (their RunSpec for the scenario's numbers)
// and the run's state, and writes only its own part of the state (run_state.hpp).
#include "run_state.hpp"

namespace inpipe::sim {

// Arc lengths are searched near the last one (the body moves far less than this window in one
// tick; the window keeps the cost independent of the route's length).
constexpr double kSearchWindow_m = 1.0;

// sense.cpp: the Bullet state at the start of the tick and the truth relative to the route; the
// drive begins at clock.settle_ticks.
void sense(const Assets& a, RunState& st);
// The robot relative to the route's frame at arc length s_m (clamped to the route).
Sensed sense_at(const Assets& a, const physics::RobotState& x, double s_m);

// estimate.cpp: where the controllers believe the robot is (the truth, or odometry from the
// encoders) and their noisy measurements.
void estimate(const Assets& a, RunState& st);

// decide.cpp: the speed plan (ramp or phase machine), the self-rescue, the speed reference and the
// wheel torques.
void decide(const Assets& a, RunState& st);
// self_rescue.cpp: the rescue machine's step (predictive: with its clearance look-ahead), on control
// ticks while driving with rescue.mode on; it writes the winch targets into st.controls.
void self_rescue(const Assets& a, RunState& st);

// actuate.cpp: springs, damping, strings, wheel motors and drag, applied to the world (every tick).
void actuate(const Assets& a, RunState& st);

// record.cpp: after the step, the contacts, the statistics, the progress window and (every
// record_every_ticks) one trajectory sample.
void record(const Assets& a, RunState& st);

}  // namespace inpipe::sim
