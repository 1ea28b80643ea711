#pragma once
// The wall-press spring of one arm: paper Section III-A, eq. (1)-(4).
//
// Geometry, in the arm's plane (u along the pipe axis, w radial, origin at the arm pivot O):
//   - A: spring anchor on the body, OA = t, on the pipe-axis line through O, at (+t, 0).
//   - B: spring anchor on the arm,  OB = a. The arm is a trailing arm pointing (-cos beta, +sin beta),
//        so B = a(-cos beta, sin beta). The wheel contact is taken at distance a along the arm too,
//        as eq. (1) does.
//   - beta: angle between the arm and the pipe axis (0 = folded flat, pi/2 = radial).
//   - theta: angle between the radial direction and the spring's line of action.
//   L(beta) = |B - A| = sqrt((t + a cos beta)^2 + (a sin beta)^2) = sqrt(t^2 + a^2 + 2 a t cos beta)
//   L_rest  = sqrt(a^2 - t^2), i.e. the spring is at rest when theta = 0 (beta = acos(-t/a) > pi/2),
//   cos theta = a sin beta / L, tan theta = (t + a cos beta) / (a sin beta).
// For beta in [0, pi/2] the spring is always stretched (L^2 - L_rest^2 = 2t^2 + 2at cos beta > 0),
// and theta falls monotonically from pi/2 (beta = 0) to atan(t/a) (beta = pi/2; 9.0 deg for the
// paper's t = 13 mm, a = 82 mm).
//
// The tension pulls B toward A, which raises the arm (toward larger beta, wheel toward the wall).
// Its moment about O is F t cos(theta) = F a t sin(beta) / L, which can never exceed
// k (L_max - L_rest) t with L_max = t + a.
//
// Functions taking beta accept beta in [0, pi] (throw std::invalid_argument outside, or for NaN)
// unless they say otherwise; the paper's working range is theta in [20, 66] deg, i.e. beta in about
// [27.7, 78.6] deg.
// Units: SI throughout (m, N, N m, rad).
namespace inpipe::robot {

struct SpringGeometry {
  double stiffness_N_per_m = 0.0;  // k (paper: 3 N/mm = 3000 N/m)
  double t_m = 0.0;                // OA, pivot to body anchor (paper: 13 mm)
  double a_m = 0.0;                // OB, pivot to arm anchor / wheel (paper: 82 mm)
};

// Throws std::invalid_argument unless k > 0 and 0 < t < a (all finite).
void validate(const SpringGeometry& g);

// Spring length L(beta) [m], the square root in eq. (3).
double spring_length_m(const SpringGeometry& g, double beta_rad);

// Rest length sqrt(a^2 - t^2) [m] (eq. 3: the spring is at rest at theta = 0).
double rest_length_m(const SpringGeometry& g);

// theta(beta) [rad]: angle between the radial direction and the spring, cos theta = a sin beta / L,
// computed as atan2(t + a cos beta, a sin beta). For beta in [0, pi/2] it lies in [atan(t/a), pi/2];
// beyond pi/2 it falls through 0 at beta = acos(-t/a) (the rest position) and turns negative.
double theta_rad(const SpringGeometry& g, double beta_rad);

// Inverse of theta_rad on beta in (0, pi/2]. Closed form (not iterative): from
// tan theta = (t + a cos beta)/(a sin beta) one gets cos(beta + theta) = -(t/a) cos theta, and the
// branch taken is beta + theta = acos(-(t/a) cos theta) in (pi/2, pi), the only one with beta in
// (0, pi/2] when theta is in [atan(t/a), pi/2). Throws std::invalid_argument for theta outside
// that interval (no arm angle in (0, pi/2] produces it).
double beta_from_theta_rad(const SpringGeometry& g, double theta_rad);

// Spring tension [N], eq. (3): k (L(beta) - L_rest), clamped to >= 0 (an extension spring does not
// push).
double spring_force_N(const SpringGeometry& g, double beta_rad);

// Moment of the spring about the pivot O [N m], left side of eq. (1): F t cos(theta).
// Positive = tends to raise the arm (toward larger beta, pressing the wheel on the wall).
double spring_moment_Nm(const SpringGeometry& g, double beta_rad);

// Normal (wall-press) force at the wheel [N], eq. (4):
//   F_N = F t cos(theta) / (a cos beta) + W_arm.
// arm_weight_N is the W_arm term exactly as eq. (1)-(4) print it (added). beta in [0, pi/2):
// at beta = pi/2 the lever arm a cos beta vanishes and eq. (4) diverges; throws std::invalid_argument.
double normal_force_N(const SpringGeometry& g, double beta_rad, double arm_weight_N);

// d F_N / d(reach) [N/m], reach = a sin beta (radial reach of the wheel point from the pivot), from
// eq. (4) differentiated analytically (W_arm is constant and drops out):
//   F_N - W = k t tan(beta) (1 - L_rest/L)
//   dF_N/dbeta = k t [ (1 - L_rest/L)/cos^2(beta) - a t L_rest sin(beta) tan(beta) / L^3 ]
//   slope = (dF_N/dbeta) / (a cos beta).
// Positive means the press force grows as the arm extends: a three-arm body then has a negative
// centring stiffness (the arms on the far side push harder, the near-side arm pushes less).
// beta in (0, pi/2).
double press_force_slope_N_per_m(const SpringGeometry& g, double beta_rad);

}  // namespace inpipe::robot
