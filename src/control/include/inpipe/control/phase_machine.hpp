#pragma once
// The multi-phase motion controller's decisions (the group's multi-phase control, paper Sec. I and
// refs. [9], [14]: it stops stabilized at junctions, tracks velocity on straights and turns in bends
// and tees). This decides WHAT to do: a phase, a speed reference and an attitude-rate feed-forward;
// the stabilizer (stabilizer.hpp) does the rest. No physics, no map access: the map's view of the
// junction ahead is an input. Arc lengths are along the route of the robot's reference point (what
// odometry.hpp measures); frames and signs as rigid_body_model.hpp (pitch about body y, yaw about z).
// Phases and transitions, stop points, the speed profile, the feed-forward and the parameters'
// provenance in short: docs/controllers.md section 4.
#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace inpipe::control {

struct JunctionAhead {
  enum Kind { none, bend, reducer, tee_run, tee_branch } kind = none;
  double s_begin_m = 0.0, s_end_m = 0.0;
  double angle_rad = 0.0;  // bend angle or tee branch angle
  Eigen::Vector2d turn_toward_yz = Eigen::Vector2d(1.0, 0.0);  // unit, in the pipe frame's y-z plane
  double bend_radius_m = 0.0;
  // The bore the route continues in after the junction (a reducer's end, a tee branch's bore);
  // +inf when not known. See PhaseParams::min_bore_radius_m.
  double bore_after_m = std::numeric_limits<double>::infinity();
};

enum class Phase { straight, approach, turn, rescue, blocked, done };
enum class TurnStep { none, drive_through, rotate, settle, exit };
enum class StopTarget { none, junction, goal };

const char* to_string(Phase p);
const char* to_string(TurnStep t);

struct PhaseParams {
  // Assumed: the middle of the 0.1-0.3 m/s the group's robot tracked (docs/background.md, related papers); the
  // testbed's 30 deg climb fails at 0.2 m/s (docs/physics-findings.md section 3), so slopes want less.
  double cruise_speed_mps = 0.2;
  // Inferred: the testbed's goal.acceleration_mps2 default, chosen because a step to 0.3 m/s saturated
  // the wheels (docs/physics-findings.md section 5). Used for ramping up and for the braking curve.
  double acceleration_mps2 = 0.2;
  // Assumed: where approach starts, measured to the stop point. Must be >= cruise^2 / (2 a) +
  // creep_distance (0.15 m at the defaults, 0.275 m at 0.3 m/s) so that the braking curve starts at the
  // cruise speed (validate() checks it); 0.3 m covers cruise speeds up to 0.3 m/s.
  double approach_distance_m = 0.3;
  // Assumed: leave approach only if the stop point moves this much beyond approach_distance (map
  // update, relocalization), so odometry noise cannot toggle the phase.
  double approach_hysteresis_m = 0.05;
  // Assumed: the last creep_distance before the stop point is covered at creep_speed, then a final
  // brake; a quarter of the cruise speed and 5 cm absorb the stabilizer's speed-tracking lag.
  double creep_speed_mps = 0.05;
  double creep_distance_m = 0.05;
  // Assumed: half the body length (240 mm, robots/smartcrawler.yaml): the reference point stops
  // 0.12 m before the junction so that the nose is at the junction's first ring when stopped.
  double stop_before_junction_m = 0.12;
  // Assumed: how close to the stop point counts as "there" (odometry-level accuracy).
  double stop_tolerance_m = 0.01;
  // Assumed: half the stabilizer's speed tolerance (StabilizerTuning::max_speed_error_mps = 0.01);
  // the hold restarts only above stopped_release_speed (hysteresis against noise at the threshold).
  double stopped_speed_mps = 0.005;
  double stopped_release_speed_mps = 0.01;
  // Assumed: about three times the stabilizer's half-decay time (docs/physics-findings.md section 5).
  double stopped_hold_s = 0.2;
  // Inferred: the group's robot settled within +-2 deg (docs/background.md, related papers); also the stabilizer's
  // Bryson angle tolerance.
  double stable_angle_rad = 2.0 * M_PI / 180.0;
  // Assumed: bends, reducers and tees are crossed at the creep speed.
  double turn_speed_mps = 0.05;
  // Assumed: half the stabilizer's Bryson rate tolerance (20 deg/s), so the commanded rotation stays
  // well inside what the LQR was weighted for. A 1D bend of a 14 in pipe (centreline radius 0.3556 m)
  // at 0.05 m/s turns at 0.05 / 0.3556 rad/s = 8.1 deg/s.
  double max_turn_rate_rad_s = 10.0 * M_PI / 180.0;
  // Assumed: same limit for the in-place rotation at a tee; 90 deg then takes 9 s.
  double branch_rotation_rate_rad_s = 10.0 * M_PI / 180.0;
  // Assumed: one body length (240 mm) into the branch before cruising again.
  double branch_exit_distance_m = 0.24;
  // The smallest bore radius the robot's wheels fit in (every arm on its fold stop, body centred):
  // a junction whose bore_after_m is smaller cannot be entered. 0 = no limit. The caller sets it
  // from the arm module (sim: pivot radius + arm length x sin(fold stop) + wheel radius, e.g.
  // 170.1 mm for the 14 in module; a 12 in bore has 152.4 mm).
  double min_bore_radius_m = 0.0;
};

// Throws std::logic_error (check) on non-positive speeds/rates/times, on a stopped_release below
// stopped_speed, or on an approach distance shorter than the braking curve needs.
void validate(const PhaseParams& p);

struct PhaseInput {
  double t_s = 0.0;
  double s_est_m = 0.0;
  double v_est_mps = 0.0;
  JunctionAhead junction;
  double goal_s_m = std::numeric_limits<double>::infinity();  // arc length of the goal on the route
  bool rescue_active = false;
  double pitch_rad = 0.0;  // deviations; at tees from the commanded attitude (docs/controllers.md section 4)
  double yaw_rad = 0.0;
  double roll_rad = 0.0;   // to carry the turn direction into the body frame; 0 if unknown
};

struct PhaseState {
  Phase phase = Phase::straight;
  Phase resume_phase = Phase::straight;  // where rescue returns to
  TurnStep turn_step = TurnStep::none;
  bool initialized = false;
  double t_prev_s = 0.0;
  double v_ref_prev_mps = 0.0;  // for the ramp-up limit
  double hold_since_s = std::numeric_limits<double>::quiet_NaN();  // stopped-hold timer (NaN = off)
  double rotate_elapsed_s = 0.0;  // time spent in turn/rotate (pauses during rescue)
  StopTarget target = StopTarget::none;
  JunctionAhead junction;  // latched at the start of a turn (and tracked in approach)
  double completed_until_s_m = -std::numeric_limits<double>::infinity();
};

struct PhaseOutput {
  Phase phase = Phase::straight;
  TurnStep turn_step = TurnStep::none;
  double speed_reference_mps = 0.0;
  double pitch_rate_ff_rad_s = 0.0;  // body y
  double yaw_rate_ff_rad_s = 0.0;    // body z
  double turn_angle_done_rad = 0.0;  // tee rotation so far (0 outside a tee branch)
  double distance_to_stop_m = std::numeric_limits<double>::infinity();  // approach only
};

struct PhaseStep {
  PhaseState state;
  PhaseOutput output;
};

// One control step: (params, state, input) -> (state, output). Pure. Time must not go backwards.
PhaseStep phase_step(const PhaseParams& p, const PhaseState& state, const PhaseInput& in);

// Body-frame (pitch rate, yaw rate) of a rotation at rate_rad_s about x cross d, d = toward_yz in the
// pipe frame's y-z plane (normalized here; must be nonzero), for a body rolled by roll_rad.
Eigen::Vector2d turn_rate_split(double rate_rad_s, const Eigen::Vector2d& toward_yz, double roll_rad = 0.0);

// The approach speed profile at distance d to the stop point (m):
//   d <= 0: 0;  else min(cruise, max(min(creep, sqrt(2 a d)), sqrt(2 a (d - creep_distance))))
// i.e. constant deceleration a from cruise to creep speed ending creep_distance before the stop,
// creep, and a final constant-deceleration stop. Continuous and non-decreasing in d.
double approach_speed_mps(const PhaseParams& p, double distance_to_stop_m);

// Where the machine means to stop for a junction (docs/controllers.md section 4, "Stop points"); +inf
// for none.
double junction_stop_point_m(const PhaseParams& p, const JunctionAhead& j);

// Whether the junction leads into a bore narrower than the robot fits in (bore_after_m <
// min_bore_radius_m).
bool junction_blocked(const PhaseParams& p, const JunctionAhead& j);

}  // namespace inpipe::control
