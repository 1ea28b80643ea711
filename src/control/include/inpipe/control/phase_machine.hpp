#pragma once
// The multi-phase motion controller's decisions (the group's multi-phase control, paper Sec. I and
// refs. [9], [14]; NOTES "related papers": it stops stabilized at junctions, tracks velocity on
// straights and commands rotation about two axes to turn in bends and tees). This decides WHAT to
// do: a phase, a speed reference and an attitude-rate feed-forward. The stabilizer (stabilizer.hpp)
// does the rest. No physics, no map access: the map's view of the junction ahead is an input.
//
// Arc lengths: s_est, the junction's s_begin/s_end and the goal are arc lengths along the route of
// the robot's reference point, the axis point in the wheels' contact plane (what odometry.hpp
// measures).
//
// Frames and signs (core/euler.hpp, rigid_body_model.hpp): body x forward, y toward arm 1, z = x cross y;
// pitch phi about body y, yaw psi about body z. A junction turns toward d = d_y y_P + d_z z_P
// (network_spec.hpp: turn 0 = up, pi/2 = right, -pi/2 = left). A bend of centreline radius R_b
// rotates the pipe frame about x cross d at v / R_b, so the body must turn at
//   omega = (v / R_b) (x cross d) = (v / R_b) (0, -d_z, d_y)  ->  pitch rate = -(v/R_b) d_z,
//                                                              yaw rate   = +(v/R_b) d_y
// (turning up is a positive yaw rate in this convention, turning left a positive pitch rate). When the
// body has rolled by roll_rad about x, d is first rotated into the body frame: d_B = Rx(roll)^T d_P.
//
// Phases and transitions (one transition per step; the output is that of the phase after it):
//   straight --(nearest stop point within approach_distance_m)--------------------------> approach
//   approach --(stop point farther than approach_distance_m + approach_hysteresis_m)-----> straight
//   approach --(stopped: |v| <= stopped_speed, |pitch|,|yaw| <= stable_angle,
//               distance to stop <= stop_tolerance, all held stopped_hold_s; a speed above
//               stopped_release_speed or a violated angle/distance restarts the hold)
//                  target = goal ----------------------------------------------------> done
//                  target = bend / reducer / tee_run ---------------> turn (drive_through)
//                  target = tee_branch ---------------------------------> turn (rotate)
//   turn/drive_through --(s_est >= s_end)------------------------------------------------> straight
//   turn/rotate        --(time spent rotating >= angle / branch_rotation_rate)-----> turn/settle
//   turn/settle        --(stopped, as above, held stopped_hold_s)---------------------> turn/exit
//   turn/exit          --(s_est >= s_end + branch_exit_distance_m)-------------------> straight
//   approach --(stopped as above, target = a junction whose bore_after_m < min_bore_radius_m)-->
//                  blocked (absorbing: the robot stays stopped before a junction it cannot enter;
//                  the caller ends the run)
//   any but done/blocked --(rescue_active)-------------> rescue (the phase it left is remembered)
//   rescue             --(!rescue_active)------------> the remembered phase (hold timers restart,
//                                                        the speed ramp restarts from 0)
//   done: absorbing.
// A junction whose s_end is at or before the last completed junction's s_end is ignored (the map may
// keep reporting the junction just passed). The junction is latched when a turn starts.
//
// Stop points: bend, reducer, tee_run and any junction too narrow to enter (blocked):
// s_begin - stop_before_junction_m. tee_branch: the tee centre,
// which the map reports as s_end (contract: for tee_branch, s_begin = the tee's start, s_end = where
// the branch axis meets the run axis, i.e. where the route's arc length leaves the run). Goal: goal_s_m.
//
// Speed reference: straight: cruise. approach: the braking curve of approach_speed_mps() toward the
// stop point. turn/drive_through and turn/exit: turn_speed (bends: no faster than
// max_turn_rate * R_b). rotate/settle/rescue/blocked/done: 0 (in rescue the rescue machine's override
// applies). Increases are limited to acceleration_mps2 in time; decreases are immediate (the braking
// curve is itself a constant-deceleration profile).
//
// Feed-forward: turn/drive_through in a bend while s_begin <= s_est < s_end: v_est / R_b split as
// above, clamped to max_turn_rate (v_est, not the reference: the body must turn with the distance it
// actually covers). turn/rotate: branch_rotation_rate about x cross d. Else 0.
//
// During and after a tee rotation the caller must measure pitch/yaw relative to the commanded
// attitude (the run frame rotated by turn_angle_done_rad about x cross d), both for the stabilizer
// and for this machine's settle check; output.turn_angle_done_rad says how far that is.
//
// Measured since (docs/physics-findings.md section 8): no reducing tee's branch of the catalog can
// be entered by this robot at all (each arm module spans about 1.2 in of bore), so the machine
// stops blocked before such a junction (min_bore_radius_m). A near-equal tee whose branch the
// module fits (14 x 13.5 in, 18 x 17.46 in) opens 149-152 deg of the run's wall: the robot is lost
// over the opening at every roll before it reaches the tee's centre. So the rotation below is never
// reached in a physics run; it is kept, untested in physics, for a robot that could get there.
// Crossing a tee's run works only with the opening between two wheels (a roll window), which the
// machine cannot command: roll is unactuated; or, with the opening across wheel 1's track, with the
// predictive rescue's balanced lift at low flow (rescue_machine.hpp, WheelClearance::wall_gap).
// Doubts, not resolved here (the logic does what the brief specifies):
//  - Rotating in place at a tee tilts the wheels' contact ring: a wheel at angle 90 deg from the
//    rotation axis sits at r_c cos(alpha) from the pipe axis after a rotation alpha, so it needs a
//    reach of about R / cos(alpha). The arms' stroke (reach 0.170-0.212 m for the 14 in module, pipe
//    radius about 0.178 m) keeps contact only to about alpha = 33 deg; beyond that the body is held
//    by fewer than three wheels unless its nose is already in the branch. And at the tee centre the
//    wheel facing the branch is over the branch opening (up to 0.9 D wide), off the wall.
//  - Crossing a tee run, the wheel whose track passes the branch opening loses the wall for about the
//    branch diameter: two wheels for three quantities, the condition that tips the free robot when
//    the upper arm is retracted (docs/physics-findings.md section 1).
//  - The stabilizer (unchanged) has no feed-forward input: the caller must use the rates here, e.g.
//    by feeding it (measured rate - feed-forward) with deviations measured from the local pipe frame.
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
  // Assumed: the middle of the 0.1-0.3 m/s the group's robot tracked (NOTES, related papers); the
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
  // Assumed: three times the stabilizer's half-decay time (0.065 s, docs/physics-findings.md section 5).
  double stopped_hold_s = 0.2;
  // Inferred: the group's robot settled within +-2 deg (NOTES, related papers); also the stabilizer's
  // Bryson angle tolerance.
  double stable_angle_rad = 2.0 * M_PI / 180.0;
  // Assumed: bends, reducers and tees are crossed at the creep speed.
  double turn_speed_mps = 0.05;
  // Assumed: half the stabilizer's Bryson rate tolerance (20 deg/s), so the commanded rotation stays
  // well inside what the LQR was weighted for. A 1D bend of a 14 in pipe at 0.05 m/s needs 7.7 deg/s.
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
  double pitch_rad = 0.0;  // deviations (see the header note for tees)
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

// Where the machine means to stop for a junction (see the header note); +inf for none.
double junction_stop_point_m(const PhaseParams& p, const JunctionAhead& j);

// Whether the junction leads into a bore narrower than the robot fits in (bore_after_m <
// min_bore_radius_m).
bool junction_blocked(const PhaseParams& p, const JunctionAhead& j);

}  // namespace inpipe::control
