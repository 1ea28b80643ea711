#pragma once
// Where each wheel touches the wall, as the robot knows it from its arm encoders: wheel i's contact
// lies on its arm's plane at mu_i = 2 pi/3 (i - 1) about the body's x axis (arm 1 toward body y),
// at the reach r_i = wheel_reach_m(beta_i) (rescue_machine.hpp) from the body's axis. The pipe's
// centreline is the centre of the circle through the three contacts (the body's y-z plane is taken
// as the pipe's cross-section: the body's tilt, a few degrees, is neglected), so the contacts
// measured from it, p_i - c, are what the slip detector and the localizer need
// (SlipInput::contact_yz_m, LocalizationInput::contact_yz_m): the body's offset from the pipe's
// axis (the V stance's sag) comes with them and needs no other sensor.
#include <Eigen/Core>
#include <array>

#include "inpipe/control/rescue_machine.hpp"

namespace inpipe::control {

struct ArmContacts {
  std::array<Eigen::Vector2d, 3> from_body_axis{};  // p_i in the body's y-z plane [m]
  Eigen::Vector2d centreline = Eigen::Vector2d::Zero();  // c, the circle's centre, from the body axis [m]
  double wall_radius_m = 0.0;                           // the circle's radius
  std::array<Eigen::Vector2d, 3> from_centreline{};     // p_i - c [m]
};

// From the three arm angles. Throws std::logic_error (check) when the contacts are collinear (never
// with three arms 120 deg apart and positive reaches).
ArmContacts arm_contacts(const ArmReachModel& m, const std::array<double, 3>& beta_rad);

}  // namespace inpipe::control
