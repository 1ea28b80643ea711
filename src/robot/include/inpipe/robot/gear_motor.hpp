#pragma once
// A DC gear motor (motor + gearhead), as seen from the gearhead's output shaft. Used for the wheel
// motors and the self-rescue winch motors (paper Section III-B: EC 20 flat, 8.58 N mm nominal,
// GP 22 C 270:1).
//
// Sign conventions: torque and speed are signed about the same output axis. "Driving" means the
// motor delivers mechanical power (torque along the motion, or any torque at standstill);
// "braking"/"back-driven" means power flows in from the load (torque opposing the motion).
// Units: SI (N m, rad/s, A).
namespace inpipe::robot {

struct GearMotorParams {
  double gear_ratio = 1.0;                // N, motor turns per output turn (paper: 270)
  double gearbox_efficiency = 1.0;        // eta in (0, 1]
  double torque_constant_Nm_per_A = 0.0;  // k_t at the MOTOR shaft
  double no_load_current_A = 0.0;         // I_0, the friction current
  double stall_torque_Nm = 0.0;           // at the OUTPUT shaft, at rated voltage
  double no_load_speed_rad_s = 0.0;       // w0, at the OUTPUT shaft, at rated voltage
  double max_continuous_torque_Nm = 0.0;  // the gearhead's continuous rating (output). Not a clamp:
                                          // the line above is the instantaneous limit; compare
                                          // with continuous_rating_ratio() for monitoring.
};

// Throws std::invalid_argument unless every field is finite, N > 0, 0 < eta <= 1, k_t > 0,
// I_0 >= 0, stall > 0, w0 > 0, max continuous > 0.
void validate(const GearMotorParams& p);

// Largest torque magnitude [N m] the motor can apply at the output in the direction given by the
// sign of torque_direction (any value; only its sign matters, 0 counts as driving), at output
// speed output_speed_rad_s. Linear speed-torque line:
//   driving (torque_direction * w >= 0): stall * max(0, 1 - |w|/w0)  (0 at and beyond w0)
//   braking (torque_direction * w <  0): stall (full stall torque, whatever the speed).
double available_torque_Nm(const GearMotorParams& p, double output_speed_rad_s, double torque_direction);

// The commanded output torque clamped to [-available, +available] for its own sign [N m].
double apply_limits_Nm(const GearMotorParams& p, double commanded_torque_Nm, double output_speed_rad_s);

// Highest output speed [rad/s] at which the motor can still deliver load_torque_Nm (>= 0) in the
// driving quadrant: w0 * max(0, 1 - load/stall).
double max_driving_speed_rad_s(const GearMotorParams& p, double load_torque_Nm);

// Winding current [A] for an output torque and speed. Motor-shaft torque:
//   driving (tau * w >= 0, including standstill): tau / (N eta)
//   back-driven (tau * w < 0):                    tau * eta / N
// current = sign(shaft torque) * (|shaft torque| / k_t + I_0). At zero torque the current is
// I_0 * sign(w) (the friction current, 0 at standstill). The gear's possible reversal of the
// rotation sense is ignored: the sign is that of the output torque.
double winding_current_A(const GearMotorParams& p, double output_torque_Nm, double output_speed_rad_s);

// Output torque [N m] from a motor's nominal torque: nominal * N * eta. The paper's
// 8.58 N mm x 270 = 2316.6 N mm takes eta = 1.
double max_output_torque_from_nominal_Nm(double nominal_motor_torque_Nm, double gear_ratio, double efficiency);

// |torque| / max_continuous_torque: > 1 means the gearhead is above its continuous rating.
double continuous_rating_ratio(const GearMotorParams& p, double output_torque_Nm);

// The motor's electrical side, as a catalogue sheet states it (the line above uses none of it; it
// is what the mechanical constants must agree with).
struct MotorElectrical {
  double supply_voltage_V = 0.0;            // U, the winding's rated (supply) voltage
  double terminal_resistance_ohm = 0.0;     // R
  double speed_constant_rad_s_per_V = 0.0;  // k_n at the motor shaft; k_t k_n = 1 in SI
};

// How far a gear motor's stated constants are from the DC motor's relations at supply U:
//   back-EMF at no-load:  k_t * N * w0 = U - I_0 R           (motor speed N w0, k_e = k_t in SI)
//   stall torque:         stall = k_t (U / R) N eta          (the catalogue convention)
//   speed constant:       k_t k_n = 1
//   power:                on the driving line 0 <= w <= w0, U * winding_current_A >= tau * w
struct MotorConsistency {
  double back_emf_at_no_load_V = 0.0;       // k_t N w0
  double supply_minus_I0R_V = 0.0;          // U - I_0 R
  double stall_torque_Nm = 0.0;             // stated (output)
  double stall_torque_from_constants_Nm = 0.0;  // k_t U / R N eta
  double kt_times_kn = 0.0;                 // 1 when consistent
  double max_power_out_W = 0.0;             // stall w0 / 4, at w0 / 2
  double power_in_at_max_power_W = 0.0;     // U * winding_current_A there
  double worst_power_ratio = 0.0;           // max over the driving line of (tau w) / (U I); <= 1
};
// Throws std::invalid_argument unless p is valid and U, R, k_n are finite and > 0. The power ratio
// is taken at 1001 evenly spaced speeds from 0 to w0.
MotorConsistency motor_consistency(const GearMotorParams& p, const MotorElectrical& e);
// True when the three equalities hold within rel_tol (relative) and the power ratio is <= 1.
bool is_consistent(const MotorConsistency& c, double rel_tol);

}  // namespace inpipe::robot
