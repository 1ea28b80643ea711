#pragma once
// The self-rescue actuator (paper Section III-B, Fig. 5; its tension T^i enters eq. (24) as
// F_N^i = (F_s^i - T^i) R [0 cos mu_i sin mu_i]^T): a gear motor on the central processor winds a
// monofilament string on a spool; the string runs from the spool's exit point S to an anchor P on
// the arm's dorsal side and can only pull, folding the arm (decreasing beta) against the wall-press
// spring.
//
// Geometry, 2-D in the arm's plane: u axial, w radial (outward), origin at the arm pivot O, same
// frame as spring.hpp. The arm is a trailing arm with unit direction e = (-cos beta, +sin beta);
// its dorsal normal (toward the body side, i.e. the arm's underside that faces the body) is
// n = (-sin beta, -cos beta). The anchor is P = d e + h n (d along the arm, h dorsal offset).
// Rotation sense: increasing beta turns the arm clockwise in (u, w), so a positive z-moment
// (u x w) folds the arm.
// Units: SI (m, rad, N, N m, s).
#include <Eigen/Core>

#include "inpipe/robot/gear_motor.hpp"

namespace inpipe::robot {

struct WinchGeometry {
  double anchor_from_pivot_m = 0.0;      // d: distance of P along the arm from O
  double anchor_dorsal_offset_m = 0.0;   // h: offset of P from the arm's centreline toward the body side
  double spool_u_m = 0.0;                // S relative to O, axial
  double spool_w_m = 0.0;                // S relative to O, radial
  double spool_radius_m = 0.0;           // r_s: effective winding radius of the spool
};

// Throws std::invalid_argument unless all fields are finite, d > 0, r_s > 0.
void validate(const WinchGeometry& g);

// Anchor point P(beta) = d e + h n [m], relative to O in (u, w).
Eigen::Vector2d anchor_point(const WinchGeometry& g, double beta_rad);

// Geometric string length |P - S| [m] (the straight segment from the spool exit to the anchor).
double string_length_m(const WinchGeometry& g, double beta_rad);

// Signed moment arm [m] about O of a unit pull at P toward S: (P x (S - P)/|S - P|)_z.
// Positive = the pull tends to DECREASE beta (fold/retract the arm). Its magnitude is the
// perpendicular distance from O to the line PS, and it equals d(string_length)/d(beta) (virtual
// work), so it is also the rate at which the geometric length grows as the arm rises.
double string_moment_arm_m(const WinchGeometry& g, double beta_rad);

// Moment about the arm joint [N m] in the +beta sense from a string tension T >= 0:
// -T * moment_arm (negative = folding). Throws std::invalid_argument for T < 0.
double winch_joint_torque_Nm(const WinchGeometry& g, double tension_N, double beta_rad);

struct RescueWinchParams {
  GearMotorParams motor;                // the gear motor at the spool (output shaft = spool)
  WinchGeometry geometry;
  double string_stiffness_N_per_m = 0.0;    // k_s of the free string segment (> 0)
  double string_damping_N_s_per_m = 0.0;    // c_s (>= 0), on the string's stretch rate
  // The spool's speed limit is the motor's no-load speed (motor.no_load_speed_rad_s) when free,
  // lowered along the speed-torque line by the load torque T r_s when winding in.
};

// Everything the winch knows after a step, for logging. Spool sign: + = winding in (free length
// shrinking); motor torque + = in the winding sense (the motor holds the string's pull).
struct RescueWinchState {
  double free_length_m = 0.0;         // string paid out from the spool (the unstretched free length)
  double target_free_length_m = 0.0;  // the current command
  double geometric_length_m = 0.0;    // |P - S| at the last step
  double tension_N = 0.0;             // >= 0
  bool slack = true;                  // geometric length <= free length
  bool torque_limited = false;        // the speed-torque line slowed or back-drove the spool
  double spool_angle_rad = 0.0;       // accumulated winding angle since construction
  double spool_speed_rad_s = 0.0;     // during the last step
  double motor_torque_Nm = 0.0;       // output torque = tension * r_s
  double motor_current_A = 0.0;       // winding_current_A(motor, motor_torque, spool_speed)
};

class RescueWinch {
 public:
  // initial_free_length_m >= 0; the target starts equal to it (the spool holds).
  RescueWinch(const RescueWinchParams& params, double initial_free_length_m);

  // Command a free length (>= 0) [m]. The spool moves toward it at most at the motor's
  // speed-limited rate; it reaches it in one step when that is fast enough (dead-beat position loop).
  void command_free_length_m(double target_free_length_m);
  // Convenience: target free length = geometric length at beta_target_rad. With a taut string the
  // arm then settles slightly above beta_target (the string stretches by spring load / k_s).
  void command_arm_angle_rad(double beta_target_rad);
  // Tension mode (a torque-controlled motor, torque = T r_s): each step the spool runs at the speed
  // that makes the step's tension equal tension_N (>= 0): it winds in as the arm folds (an obstacle
  // pushing the wheel in) and pays out as the spring raises the arm, at most at the no-load speed and
  // within the same speed-torque line as the position mode, so the tension falls short of the
  // command when the spool cannot keep up. A later command_free_length_m / command_arm_angle_rad
  // returns to the position mode.
  void command_tension_N(double tension_N);
  bool tension_mode() const { return tension_mode_; }

  // Advance by dt_s with the arm at beta_rad moving at beta_rate_rad_s; returns the tension [N].
  // The string is a tension-only spring-damper on its free segment:
  //   slack (geometric <= free length): T = 0
  //   taut: T = max(0, k_s (L_geo - L_free) + c_s (dL_geo/dt - dL_free/dt)),
  //     dL_geo/dt = moment_arm * beta_rate, L_free at the end of the step (implicit in the spool).
  // The spool runs at the commanded speed when the motor can hold T r_s at that speed; otherwise it
  // runs at the speed where T r_s equals the available torque (slower winding, or back-driven and
  // paying out when even the full stall torque cannot hold), so T never exceeds available / r_s.
  double step(double dt_s, double beta_rad, double beta_rate_rad_s);

  // -T * moment_arm at beta [N m] (negative = folding); see winch_joint_torque_Nm.
  double joint_torque_Nm(double tension_N, double beta_rad) const;

  const RescueWinchState& state() const { return state_; }
  const RescueWinchParams& params() const { return params_; }

 private:
  RescueWinchParams params_;
  RescueWinchState state_;
  bool tension_mode_ = false;
  double tension_target_N_ = 0.0;
};

}  // namespace inpipe::robot
