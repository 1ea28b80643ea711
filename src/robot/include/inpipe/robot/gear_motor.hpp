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

}  // namespace inpipe::robot
