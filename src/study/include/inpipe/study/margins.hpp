#pragma once
// What a trial came close to, and where it failed (docs/studies.md, "Margins and failure modes").
// Every figure is computed from the run's result (its recorded trajectory, one sample every
// sim.record_every_ticks, and its steady statistics) and the scenario it ran; nothing is added to
// the run itself.
#include <string>

#include "inpipe/config/scenario.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::study {

struct TrialMargins {
  // The smallest normal force of any wheel over the recorded samples of the drive (after the
  // settle phase; 0 when a wheel left the wall). NaN when no sample of the drive was recorded.
  double min_wheel_normal_N = 0.0;
  // The largest tilt, max(|pitch|, |yaw|) over the whole run, transient included (deg).
  double max_tilt_deg = 0.0;
  // The largest friction use |F_t| / (mu F_n) of any wheel over the steady ticks (the run's
  // max_friction_use; 1 = at the limit of sliding).
  double max_friction_use = 0.0;
  // The largest traction use over the drive's samples (transient included): the wheels' friction
  // forces summed over the wheels in contact, over mu times their normal forces summed, with
  // mu = robot.wheel_friction x pipe.wall_friction (Bullet's combination). 1: the robot's whole
  // grip is in use and it slides. NaN when no sample of the drive has a wheel pressing.
  double max_traction_use = 0.0;
  // The smallest clearance ahead: the closest obstacle edge any wheel's look-ahead reported (m);
  // NaN when nothing was reported (only rescue.mode predictive queries the clearance).
  double min_clearance_ahead_m = 0.0;
  // goal.distance_m - distance driven, at least 0 (m).
  double short_of_goal_m = 0.0;
};
TrialMargins trial_margins(const sim::RunResult& run, const config::Scenario& sc);

// Where a run ended, for failure modes: the last recorded sample's true arc length and phase
// ("settle" before the drive began; else the phase machine's label).
struct RunEnd {
  double s_m = 0.0;
  std::string phase;
};
RunEnd run_end(const sim::RunResult& run);

// The place of s along the route (one word):
//   settle            the run ended before the drive began (phase "settle")
//   bend              s inside a bend of the route (a network's bend segment)
//   before_obstacle   more than kObstacleReach_m before the first obstacle's start
//   at_obstacle       within kObstacleReach_m of an obstacle: [at_s - reach, at_s + length + reach]
//   after_obstacle    beyond the last such window
//   no_obstacle       the scenario places none
// Bends come first (a failure in a bend is the bend's); "at" any obstacle before "before" or "after".
// route: the run's route (its junctions give the bends); null: no bends are looked for.
std::string failure_place(double s_m, const std::string& phase, const config::Scenario& sc,
                          const network::Route* route);
// Assumed: 0.3 m, the robot's length (config::kRobotRoom_m): a failure whose body centre is this
// close to an obstacle has a wheel on or just at it.
inline constexpr double kObstacleReach_m = config::kRobotRoom_m;

}  // namespace inpipe::study
