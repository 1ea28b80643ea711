#pragma once
// The two-wheel balance model (control/two_wheel_balance.hpp) of this robot: wheel 1 (the upper
// arm of the upright V stance) held at upper_beta_rad off the wall, the lower arms at their settled
// (fold-stop) angles. Mass properties recombined (robot::combine, eq. 14) with arm 1 at that angle.
#include "inpipe/control/two_wheel_balance.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

control::TwoWheelBalanceParams two_wheel_balance_params(const Assets& a, double upper_beta_rad);

}  // namespace inpipe::sim
