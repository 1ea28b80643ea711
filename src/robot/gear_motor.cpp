#include "inpipe/robot/gear_motor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inpipe::robot {

void validate(const GearMotorParams& p) {
  const double v[] = {p.gear_ratio,       p.gearbox_efficiency,  p.torque_constant_Nm_per_A,
                      p.no_load_current_A, p.stall_torque_Nm,     p.no_load_speed_rad_s,
                      p.max_continuous_torque_Nm};
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("GearMotorParams: all fields must be finite");
  if (!(p.gear_ratio > 0.0)) throw std::invalid_argument("GearMotorParams: gear_ratio must be > 0");
  if (!(p.gearbox_efficiency > 0.0 && p.gearbox_efficiency <= 1.0))
    throw std::invalid_argument("GearMotorParams: gearbox_efficiency must be in (0, 1]");
  if (!(p.torque_constant_Nm_per_A > 0.0))
    throw std::invalid_argument("GearMotorParams: torque_constant_Nm_per_A must be > 0");
  if (!(p.no_load_current_A >= 0.0))
    throw std::invalid_argument("GearMotorParams: no_load_current_A must be >= 0");
  if (!(p.stall_torque_Nm > 0.0)) throw std::invalid_argument("GearMotorParams: stall_torque_Nm must be > 0");
  if (!(p.no_load_speed_rad_s > 0.0))
    throw std::invalid_argument("GearMotorParams: no_load_speed_rad_s must be > 0");
  if (!(p.max_continuous_torque_Nm > 0.0))
    throw std::invalid_argument("GearMotorParams: max_continuous_torque_Nm must be > 0");
}

double available_torque_Nm(const GearMotorParams& p, double w, double torque_direction) {
  if (std::isnan(w) || std::isnan(torque_direction))
    throw std::invalid_argument("available_torque_Nm: NaN speed or direction");
  if (torque_direction * w < 0.0) return p.stall_torque_Nm;  // braking quadrant
  return p.stall_torque_Nm * std::max(0.0, 1.0 - std::fabs(w) / p.no_load_speed_rad_s);
}

double apply_limits_Nm(const GearMotorParams& p, double commanded, double w) {
  if (std::isnan(commanded)) throw std::invalid_argument("apply_limits_Nm: NaN command");
  const double lim = available_torque_Nm(p, w, commanded);
  return std::clamp(commanded, -lim, lim);
}

double max_driving_speed_rad_s(const GearMotorParams& p, double load_torque_Nm) {
  return p.no_load_speed_rad_s * std::max(0.0, 1.0 - std::fabs(load_torque_Nm) / p.stall_torque_Nm);
}

double winding_current_A(const GearMotorParams& p, double tau_out, double w) {
  const double shaft = (tau_out * w >= 0.0) ? tau_out / (p.gear_ratio * p.gearbox_efficiency)
                                            : tau_out * p.gearbox_efficiency / p.gear_ratio;
  if (shaft == 0.0) return w > 0.0 ? p.no_load_current_A : (w < 0.0 ? -p.no_load_current_A : 0.0);
  const double mag = std::fabs(shaft) / p.torque_constant_Nm_per_A + p.no_load_current_A;
  return shaft > 0.0 ? mag : -mag;
}

double max_output_torque_from_nominal_Nm(double nominal, double gear_ratio, double efficiency) {
  if (!(nominal >= 0.0 && gear_ratio > 0.0 && efficiency > 0.0 && efficiency <= 1.0))
    throw std::invalid_argument(
        "max_output_torque_from_nominal_Nm: need nominal >= 0, gear_ratio > 0, efficiency in (0, 1]");
  return nominal * gear_ratio * efficiency;
}

double continuous_rating_ratio(const GearMotorParams& p, double output_torque_Nm) {
  return std::fabs(output_torque_Nm) / p.max_continuous_torque_Nm;
}

MotorConsistency motor_consistency(const GearMotorParams& p, const MotorElectrical& e) {
  validate(p);
  const double v[] = {e.supply_voltage_V, e.terminal_resistance_ohm, e.speed_constant_rad_s_per_V};
  for (double x : v)
    if (!(std::isfinite(x) && x > 0.0))
      throw std::invalid_argument("motor_consistency: supply voltage, resistance and speed constant must be > 0");
  const double U = e.supply_voltage_V, R = e.terminal_resistance_ohm;
  const double N = p.gear_ratio, eta = p.gearbox_efficiency, kt = p.torque_constant_Nm_per_A;
  MotorConsistency c;
  c.back_emf_at_no_load_V = kt * N * p.no_load_speed_rad_s;
  c.supply_minus_I0R_V = U - p.no_load_current_A * R;
  c.stall_torque_Nm = p.stall_torque_Nm;
  c.stall_torque_from_constants_Nm = kt * (U / R) * N * eta;
  c.kt_times_kn = kt * e.speed_constant_rad_s_per_V;
  const double w_half = 0.5 * p.no_load_speed_rad_s;
  c.max_power_out_W = available_torque_Nm(p, w_half, 1.0) * w_half;
  c.power_in_at_max_power_W = U * winding_current_A(p, available_torque_Nm(p, w_half, 1.0), w_half);
  constexpr int kSteps = 1000;
  for (int k = 0; k <= kSteps; ++k) {
    const double w = p.no_load_speed_rad_s * k / kSteps;
    const double tau = available_torque_Nm(p, w, 1.0);
    const double in = U * winding_current_A(p, tau, w);
    if (in > 0.0) c.worst_power_ratio = std::max(c.worst_power_ratio, tau * w / in);
  }
  return c;
}

bool is_consistent(const MotorConsistency& c, double rel_tol) {
  const auto near = [rel_tol](double a, double b) { return std::fabs(a - b) <= rel_tol * std::fabs(b); };
  return near(c.back_emf_at_no_load_V, c.supply_minus_I0R_V) &&
         near(c.stall_torque_Nm, c.stall_torque_from_constants_Nm) && near(c.kt_times_kn, 1.0) &&
         c.worst_power_ratio <= 1.0;
}

}  // namespace inpipe::robot
