#pragma once
// The robot's outer diameter with every string pulled (issue 18 item 4; the paper's characteristic 2,
// "self-control over its outer diameter ... for the insertion and extraction of the robot").
//
// By the statics: the rescue winch folds an arm only while the largest string tension it holds
// (the rescue motor's output stall torque on the spool, Assets::string_tension_limit_N) times the
// string's moment arm about the pivot exceeds the spring's moment (eq. 1-3) at every angle on the
// way from the raised stop down to the fold stop; the arm stops at the first angle where it does not.
// The folded reach is then pivot radius + a sin(beta) + wheel radius (the wheels are spheres, so
// this is the wheels' outer envelope about the body axis), and the outer diameter twice that.
// Left out: the arm's own weight (its moment is about 1 % of the spring's) and the string's stretch
// (it changes the string length the winch must wind, not the angle the stop allows).
//
// In the simulation: the robot's base clamped on the axis of a straight pipe too wide for any wheel
// to touch, every string commanded to the fold stop through the winch model for hold_s, then each
// wheel centre's distance from the body's axis plus the wheel radius, read from the Bullet state.
#include <array>

#include "inpipe/config/scenario.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

struct FoldedStatics {
  double tension_limit_N = 0.0;         // the rescue motor's stall torque / spool radius
  double worst_margin = 0.0;            // min over beta of tension_limit x moment arm / spring moment
  double worst_margin_beta_rad = 0.0;   // where it is smallest
  bool reaches_fold_stop = false;       // worst_margin > 1 over the whole stroke
  double fold_beta_rad = 0.0;           // the fold stop, or where the winch stalls folding from the raised stop
  double reach_m = 0.0;                 // folded wheel reach from the body axis
  double outer_diameter_m = 0.0;        // 2 reach
  double raised_outer_diameter_m = 0.0; // every arm on its raised stop, for comparison
};
// Over `samples` angles evenly spaced from the raised stop to the fold stop (both included).
FoldedStatics folded_statics(const Assets& a, int samples = 2001);

// The string tension of "every string pulled" (the insertion sequence's fold and measure_folded):
// twice the largest tension the spring asks for over the stroke (spring moment / string moment arm),
// at most the winch's limit. Assumed: a margin of 2 seats every arm on its fold stop whatever the
// arm's weight does. Pulling to an angle instead (the rescue machine's command) leaves the arm short
// of the stop by the string's stretch under the spring's load (docs/design-study.md, Insertion and
// extraction).
double fold_tension_N(const Assets& a, int samples = 2001);

struct FoldedMeasurement {
  std::array<double, 3> beta_rad{};     // the arms after the hold
  std::array<double, 3> reach_m{};      // each wheel's outer point from the body axis
  double reach_m_max = 0.0;
  double outer_diameter_m = 0.0;        // 2 x the largest reach
  std::array<double, 3> string_tension_N{};  // the last trajectory sample's
  bool any_wheel_contact = false;       // a wheel touched the wide pipe (the measurement is then void)
};
// The robot of `scenario` (its robot file and arm module, built in its own pipe) folded in a
// straight 22 in pipe with its base clamped on the axis. Throws InputError when the scenario's
// own assets cannot be built, or when the robot's raised reach does not clear the wide pipe.
FoldedMeasurement measure_folded(const config::Scenario& scenario, double hold_s = 4.0);

}  // namespace inpipe::sim
