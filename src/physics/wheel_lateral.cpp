#include "inpipe/physics/wheel_lateral.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inpipe::physics {

double creep_damping_N_s_per_m(const WheelLateralModel& m, double travel_speed_mps) {
  if (!(m.cornering_stiffness_N_per_rad > 0.0) || !(m.min_speed_mps > 0.0))
    throw std::invalid_argument("creep model needs cornering stiffness > 0 and min speed > 0");
  return m.cornering_stiffness_N_per_rad / std::max(std::abs(travel_speed_mps), m.min_speed_mps);
}

double creep_force_N(const WheelLateralModel& m, double travel_speed_mps, double lateral_slip_mps) {
  return -creep_damping_N_s_per_m(m, travel_speed_mps) * lateral_slip_mps;
}

double creep_force_in_cone_N(const WheelLateralModel& m, double travel_speed_mps, double lateral_slip_mps,
                             double mu_normal_N, double longitudinal_N) {
  const double f = creep_force_N(m, travel_speed_mps, lateral_slip_mps);
  const double room2 = mu_normal_N * mu_normal_N - longitudinal_N * longitudinal_N;
  const double room = room2 > 0.0 ? std::sqrt(room2) : 0.0;
  return std::clamp(f, -room, room);
}

SoftRow damper_row(double inverse_mass_per_kg, double v0_mps, double damping_N_s_per_m, double dt_s) {
  const double g = 1.0 / (damping_N_s_per_m * dt_s);
  SoftRow r;
  r.jac_diag_inv = 1.0 / (inverse_mass_per_kg + g);
  r.rhs = -v0_mps * r.jac_diag_inv;
  r.cfm = g * r.jac_diag_inv;
  return r;
}

}  // namespace inpipe::physics
