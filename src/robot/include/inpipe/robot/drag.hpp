#pragma once
// Quadratic hydrodynamic drag on the robot, fitted through the paper's two points
// (Section IV-C: 6.3 N with the robot stopped, 18 N moving at 0.3 m/s, the range of Fig. 6). The
// paper states the two forces but no drag law: the quadratic law through them is inferred.
//
// Model, robot moving against the flow at ground speed v (v >= 0 upstream), flow speed v_flow:
//   F = c (v_flow + v)^2,  relative speed v_flow + v > 0.
// Units: SI (m/s, N, N s^2/m^2).
namespace inpipe::robot {

struct QuadraticDrag {
  double coeff_N_s2_per_m2 = 0.0;  // c
  double flow_speed_mps = 0.0;     // v_flow (positive: the flow comes at the robot)
};

// Closed-form fit of F = c (v_flow + v)^2 through (robot_speed1, force1), (robot_speed2, force2):
//   r = sqrt(force2/force1) = (v_flow + v2)/(v_flow + v1)  =>  v_flow = (v2 - r v1)/(r - 1),
//   c = force1 / (v_flow + v1)^2.
// The root taken is the one with both relative speeds positive (the robot faces the flow at both
// points). Throws std::invalid_argument on impossible data: non-finite values, forces <= 0, equal
// speeds, equal forces (v_flow infinite), or data that would need a negative relative speed
// (e.g. the faster point having the smaller force). v_flow itself may come out negative (the flow
// goes the robot's way but slower than the robot); that is a consistent fit and is returned.
QuadraticDrag fit_drag_through_two_points(double robot_speed1_mps, double force1_N,
                                          double robot_speed2_mps, double force2_N);

// Signed drag [N] opposing the relative motion: -c |v_rel| v_rel, where v_rel is the robot's velocity
// relative to the water along the axis of interest (so a robot standing in a flow of speed v_flow
// has v_rel = -v_flow and is pushed downstream with c v_flow^2).
double drag_force_N(double coeff_N_s2_per_m2, double relative_velocity_mps);

// Magnitude of the fitted drag for a robot moving upstream at robot_speed_mps: c (v_flow + v)^2 for
// v_flow + v >= 0 (and the signed law otherwise, i.e. negative = pushed the other way).
double drag_against_flow_N(const QuadraticDrag& d, double robot_speed_mps);

}  // namespace inpipe::robot
