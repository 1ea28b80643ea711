#include "inpipe/robot/drag.hpp"

#include <cmath>
#include <stdexcept>

namespace inpipe::robot {

QuadraticDrag fit_drag_through_two_points(double v1, double f1, double v2, double f2) {
  if (!(std::isfinite(v1) && std::isfinite(v2) && std::isfinite(f1) && std::isfinite(f2)))
    throw std::invalid_argument("fit_drag_through_two_points: all inputs must be finite");
  if (!(f1 > 0.0 && f2 > 0.0))
    throw std::invalid_argument("fit_drag_through_two_points: both forces must be > 0");
  if (v1 == v2)
    throw std::invalid_argument("fit_drag_through_two_points: the two robot speeds must differ");
  if (f1 == f2)
    throw std::invalid_argument(
        "fit_drag_through_two_points: equal forces at different speeds need an infinite flow speed");
  const double r = std::sqrt(f2 / f1);
  const double v_flow = (v2 - r * v1) / (r - 1.0);
  const double rel1 = v_flow + v1, rel2 = v_flow + v2;
  if (!(rel1 > 0.0 && rel2 > 0.0))
    throw std::invalid_argument(
        "fit_drag_through_two_points: no fit with the robot facing the flow at both points "
        "(the faster point must have the larger force)");
  QuadraticDrag d;
  d.flow_speed_mps = v_flow;
  d.coeff_N_s2_per_m2 = f1 / (rel1 * rel1);
  return d;
}

double drag_force_N(double coeff_N_s2_per_m2, double relative_velocity_mps) {
  return -coeff_N_s2_per_m2 * std::fabs(relative_velocity_mps) * relative_velocity_mps;
}

double drag_against_flow_N(const QuadraticDrag& d, double robot_speed_mps) {
  // The robot moves upstream at v, the water moves at -v_flow: v_rel = v + v_flow, and the drag on
  // the robot is -c |v_rel| v_rel (pointing downstream); its magnitude along upstream is returned.
  return -drag_force_N(d.coeff_N_s2_per_m2, d.flow_speed_mps + robot_speed_mps);
}

}  // namespace inpipe::robot
