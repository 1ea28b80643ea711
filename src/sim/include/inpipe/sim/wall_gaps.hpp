#pragma once
#include <Eigen/Core>
#include <array>

#include "inpipe/control/rescue_machine.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

// Where the body's axis lies off the pipe's axis, in the pipe frame's (y_P, z_P), estimated from
// the arm encoders: wheel i's centre is at o + (r_pivot + L_arm sin beta_i) u_i, u_i = (cos, sin)
// of mu_i + roll (mu_i the arm's angle about the body axis; core/euler.hpp: R_PB = Rx(roll) Ry Rz),
// and with every wheel on the wall of a round pipe the three centres lie on one circle about the
// pipe's axis. o is that circle's centre seen from the body (two linear equations; the pipe's
// radius cancels). Assumes the body's axis parallel to the pipe's and all three wheels on the wall;
// valid in the settled stance, not while a wheel is lifted. The V stance's sag puts the lower wheels
// farther from the crown than mu_i + roll (docs/physics-findings.md section 8 has by how much).
Eigen::Vector2d body_offset_from_arms(const Assets& a, const std::array<double, 3>& beta_rad, double roll_rad);

// Gaps in the wall from the pipe map, for the predictive rescue: where each wheel's track line crosses
// the opening of a tee that the route runs straight through (network::tee_opening_on_run_line), as
// a WheelClearance with wall_gap set: distance from the wheel's contact to the gap's near end (<= 0
// over it) while that end is within the look-ahead horizon, until the contact is one wheel radius
// past the far end (assumed: the landing wheel, a sphere of radius r_w, then clears the far rim).
// Gaps shorter than a wheel diameter are not reported (assumed: the tyre bridges them; the 14 x 12 in
// tee's measured roll window says it bridges a little more, so the threshold errs on the safe side,
// docs/physics-findings.md section 8).
// Like the phase machine, this works from where the robot believes it is: arc length s_est (the
// wheels' contact plane), roll, and the body's offset from the pipe's axis (body_offset_from_arms).
// Wheel i's track line is where the ray from the body's axis along u_i meets the circle of the
// wheel centres (radius R - r_w) about the pipe's axis: the wheel's own line while it is on the
// wall, and the line it lands on when lifted. A lean during a balanced pass, which moves the lifted
// wheel along the axis, does not move the gap.
// Tested against ray casts on the meshed wall (tests/integration/test_wall_gaps.cpp).
std::array<control::WheelClearance, 3> wall_gaps_ahead(const Assets& a, double s_est_m, double roll_rad,
                                                       const Eigen::Vector2d& body_offset_P);

}  // namespace inpipe::sim
