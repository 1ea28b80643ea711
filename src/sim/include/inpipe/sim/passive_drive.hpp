#pragma once
// The passive drive: a robot of any topology (robot::Topology: 3 or 4 arms per ring, 1 or 2 rings)
// driven through a scenario's network with no phase machine and no rescue. Every wheel's motor
// tracks the same wheel speed (the cruise speed over the wheel radius) with its own PI speed loop,
// through the motor's speed-torque limits, or (PassiveDriveTuning::stabilized) takes the torques
// of the stabilizer re-derived for the topology's wheels; every arm carries its spring (eq. 1-3)
// and damping; the flow's drag acts on the body as in the full loop.
//
// Why this loop exists: the stabilizer (eq. 6-23) is derived for one ring of three wheels at 120
// deg and holds pitch and yaw by differential traction. A topology beyond the paper's needs that
// model re-derived (control/wheel_layout.hpp does, for any wheel layout); this loop runs every
// topology with the speed loops alone, so that "which topology holds its attitude by itself" is
// measured, not assumed, and with the re-derived stabilizer. The paper's topology runs here too,
// as the control. docs/design-study.md, "Topologies", has the results.
//
// Start: the body on the pipe axis at start.axial_position_m, rolled by roll_rad, every arm at the
// angle at which its wheel touches the wall (clamped to its stops); then start.settle_s with every
// wheel's speed reference at zero (the body settles under gravity into whatever stance the springs
// give), then the reference ramps at goal.acceleration_mps2 to goal.speed_mps.
// Outcomes, with the scenario's monitor limits: physics_fault (non-finite state or faster than
// monitor.max_speed), unstable (true pitch or yaw relative to the route beyond
// monitor.unstable_angle), lost_contact (fewer than three wheels on the wall for longer than
// monitor.lost_contact: a wheel crossing an opening alone is expected of two rings, so this is not
// the full loop's per-wheel test), passed (goal.distance driven), timeout (goal.timeout), stuck
// (less than monitor.stuck_min_progress in monitor.stuck_window). Deterministic: no noise is drawn.
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::sim {

// The wheels' speed loop (assumed values: a motor driver's PI loop on the output shaft's speed, fast
// against the body's motion, whose integral term supplies the torque the drag and the slope need).
struct PassiveDriveTuning {
  double speed_gain_Nm_s_per_rad = 0.05;  // proportional, on the wheel's speed error
  double integral_gain_Nm_per_rad = 0.5;  // integral, on the wheel's angle error
  // Instead of the speed loops: the stabilizer re-derived for the topology's wheels
  // (control/wheel_layout.hpp), on the true pitch, yaw, their rates and the axial speed at every
  // control tick, its torques through the motors' limits. Designed at the cruise speed on the
  // centred pose (every arm at its wall-touching angle, each wheel pressing as eq. 4 with W_arm = 0;
  // whole-robot mass and inertia from the hull, arms and wheels there), with the scenario's
  // controller tolerances; the reference ramps as the speed loops' does.
  bool stabilized = false;
};

struct PassiveDriveResult {
  Outcome outcome = Outcome::timeout;
  std::string detail;
  double distance_m = 0.0;       // true arc length driven since the drive began
  double s_end_m = 0.0;          // true arc length of the body centre at the end
  double sim_time_s = 0.0;
  double max_tilt_deg = 0.0;     // largest |pitch| or |yaw| relative to the route while driving
  int min_wheels_on_wall = 0;    // fewest wheels in contact at once while driving
  int arms = 0;
  // At the end, per arm (ring 1's first): its angle and whether its wheel touched the wall.
  std::vector<double> final_beta_rad;
  std::vector<bool> final_on_wall;
};

// The assets of a scenario whose robot may have any topology: the scenario's wall, route, flow and
// robot, with the multibody's arms laid out as the topology says. The full stack's parts (the
// stabilizer's model, the V stance, the rescue's) are those of ring 1 and are not used here.
// Throws InputError (exit 2) when ring 2's pivots lie beyond the hull's ends
// (robot.topology.ring_spacing) or the route behind the start does not hold the robot.
Assets build_passive_assets(const config::Scenario& scenario);

PassiveDriveResult passive_drive(const Assets& a, double roll_rad, const PassiveDriveTuning& tuning = {});

}  // namespace inpipe::sim
