#pragma once
// Insertion and extraction through a launch fitting (scenario key insertion.mode; issue 18 item 4,
// the paper's characteristic 2: "self-control over its outer diameter ... for the insertion and
// extraction of the robot"). A sequence of steps run on control ticks in decide, each with
// insertion.step_timeout_s:
//   insert:  push   every string pulled (arms on their fold stop), wheels free, the external push
//                   along the route, until the body centre's true s reaches release_at_m;
//            release every string paid out, no push, the stabilizer holding zero speed, until every
//                   wheel has been on the wall for kContactHold_s;
//            settle  the same for insertion.settle_s; then the drive begins (goal.distance counts from here).
//   extract: drive  the plan, until the believed s reaches stop_at_m;
//            stop   speed reference 0 until |speed| < kStopSpeed_mps for kContactHold_s;
//            fold   every string pulled to the fold stop, until every arm is within kFoldTolerance_rad;
//            withdraw wheels free, the external pull along the route; the run passes once the body
//                   centre is goal.distance beyond its start (the fitting).
// A step that times out ends the run stuck, naming the step and what it waited for.
#include <cstdint>
#include <optional>
#include <string>

namespace inpipe::sim {

struct Assets;
struct RunState;

enum class InsertionStep { none, push, release, settle, done, drive, stop, fold, withdraw };
const char* to_string(InsertionStep s);

// Assumed: the rescue machine's settling tolerance and its recover hold (docs/controllers.md
// section 5); a stop is a speed under 5 mm/s.
constexpr double kFoldTolerance_rad = 1.0 * 3.14159265358979323846 / 180.0;
constexpr double kContactHold_s = 0.2;
constexpr double kStopSpeed_mps = 0.005;
// insertion.fold lower_arms: the speed on its own wheels through the fitting. Assumed: the phase
// machine's creep speed through junctions (docs/controllers.md section 4).
constexpr double kOwnWheelsSpeed_mps = 0.05;

struct InsertionWatch {
  InsertionStep step = InsertionStep::none;
  std::int64_t step_start_tick = 0;
  std::int64_t held_ticks = 0;          // control ticks the step's end condition has held in a row
  double push_force_N = 0.0;            // applied this tick along the route's axis (+: increasing s)
  std::optional<double> speed_override_mps;  // the stabilizer's reference while set
  bool arms_folded = false;             // strings pulled: a wheel off the wall is expected (lost_contact waits)
  bool may_drive = true;                // insert: false until the settle after the release ends
  std::string failure;                  // set: the monitor ends the run stuck with it
};

// The sequence's start at tick 0 (start.cpp): insert begins folded and pushing.
void start_insertion(const Assets& a, RunState& st);
// One control step of the sequence: writes the winch targets and wheel-torque overrides into
// st.controls, the push force and the speed override.
void insertion_step(const Assets& a, RunState& st);

}  // namespace inpipe::sim
