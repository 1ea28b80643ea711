#pragma once
// The statics of a design, computed from its parameters without simulation: what the design
// study's constraints and second objective read (docs/design-study.md section "Constraints").
// SI throughout (m, N, N m, kg, rad).
#include <string>

#include "inpipe/robot/params.hpp"

namespace inpipe::design {

// The module's pivot radius; std::invalid_argument when the robot has no such module.
double pivot_radius_m(const robot::RobotParams& r, const std::string& module);

// The arm angles of the joint stops (the theta range [theta_min, theta_max] of Sec. III-A mapped to
// beta, robot/spring.hpp): beta_min is the fold stop (theta_max), beta_max the raised stop.
double beta_min_rad(const robot::RobotParams& r);
double beta_max_rad(const robot::RobotParams& r);

// The radial reach of a wheel's outer point from the body's axis at arm angle beta:
// R_p + a sin(beta) + r_w (the reach model of control/rescue_machine.hpp).
double wheel_reach_m(const robot::RobotParams& r, const std::string& module, double beta_rad);
// Every arm on its fold stop, the body centred: the smallest bore radius the robot fits into (the
// phase machine's min_bore_radius_m; a junction into a narrower bore is blocked).
double folded_reach_m(const robot::RobotParams& r, const std::string& module);

// The bores in which the V stance (sim/stance.hpp: the lower arms, at 120 and 240 deg, on their fold
// stop, the upper arm pressing, the body sagging by s) exists. In closed form, with wheel centres
// c_f = R_p + a sin(beta_min) (folded) and c_max = R_p + a sin(beta_max), and x = R - r_w:
//   lower wheels on the wall:  0.75 c_f^2 + (0.5 c_f + s)^2 = x^2  =>  s = sqrt(x^2 - 0.75 c_f^2) - 0.5 c_f
//   upper wheel on the wall:   c_u = x + s, which must lie in [c_f, c_max]
// s >= 0 gives the smallest bore, x = c_f; c_u = c_max the largest:
//   x + sqrt(x^2 - 0.75 c_f^2) = c_max + 0.5 c_f  =>  x = ((c_max + 0.5 c_f)^2 + 0.75 c_f^2) / (2 (c_max + 0.5 c_f)).
struct BoreSpan {
  double min_diameter_m = 0.0, max_diameter_m = 0.0;
};
BoreSpan v_stance_span(const robot::RobotParams& r, const std::string& module);
// The upper arm's angle in the V stance in a bore of diameter D (NaN outside the span).
double v_stance_upper_beta_rad(const robot::RobotParams& r, const std::string& module, double diameter_m);
// The upper wheel's wall press there, eq. (4) with the arm's weight (as the stabilizer's model
// takes it, sim/assets.cpp), horizontal pipe.
double upper_wall_press_N(const robot::RobotParams& r, const std::string& module, double diameter_m);

// The wheel torque of the rigid-body model at steady drive in a horizontal pipe against the flow
// of the robot's drag fit: each of the three wheels carries a third of the drag,
// tau = F_D(v) r_w / 3, F_D = c (v_flow + v)^2 (robot/drag.hpp; Fig. 6 at v = 0: 0.11 N m).
double steady_wheel_torque_Nm(const robot::RobotParams& r, double ground_speed_mps);

// The largest moment of the spring about the arm pivot, eq. (1)-(3), over the arm's range
// [beta_min, beta_max] (sampled every 0.01 deg, then refined by golden section).
double max_spring_moment_Nm(const robot::RobotParams& r);

// Body + 3 (arm + wheel) [kg].
double total_mass_kg(const robot::RobotParams& r);

}  // namespace inpipe::design
