#pragma once
// Balancing on the two lower wheels while the upper arm (arm 1) is held off the wall by its rescue
// string: a wheeled inverted pendulum (cart-pole) about the lower wheels' axle line, plus the heading
// by their differential traction. The three-wheel stabilizer (stabilizer.hpp) does not hold this
// state: with wheel 1 off the wall the body tips about the lower contacts (docs/physics-findings.md
// section 9); this controller is designed on the model of that state. Gains computed, never typed.
// How the rescue machine and the loop use it: docs/controllers.md section 6.
//
// Model (planar, in the pipe's vertical plane through the axis; the lower arms rest on their fold
// stops, so body, arms and wheels are one rigid body except for the wheels' spin):
//  - The lower wheels are spheres at body-fixed centres that share body x and y (mu = 120, 240 deg),
//    so the body can turn about the line through both centres (body z) with the wheels on the wall:
//    their projected centre A moves along the pipe axis only. Coordinates q = (x_A, tilt), tilt = the
//    body's rotation about z (Euler 1-2-3 yaw of R_PB for small pitch).
//  - Rolling: the contact point of a sphere wheel is at the same x as its centre, and wheel i's spin
//    about its axle t_i = (0, -sin mu_i, cos mu_i) is x_A_dot / r_w (t_i x u_i = -x). Relative to the
//    body it spins by x_A_dot / r_w - t_i,z tilt_dot, t_z = -1/2 for both lower wheels.
//  - Kinetic energy: whole-robot translation of G and rotation (I_zz about G), corrected for the
//    spins: +I_a (x_A_dot / r_w)^2 - I_a (t_z tilt_dot)^2 per lower wheel, and -I_a tilt_dot^2 for the
//    lifted wheel 1, whose axle is body z and whose motor is commanded 0 (it does not turn with the body).
//    (In the rescue loop, sim/decide.cpp, a speed loop holds wheel 1's rim at the robot's speed instead;
//    its reaction on the body, I_a times its spin acceleration, 4e-5 kg m^2 here, is left out.)
//  - Generalized forces by virtual work: wheel torques tau_2 + tau_3 = tau_sum give Q_x = tau_sum / r_w
//    and Q_tilt = -t_z tau_sum = tau_sum / 2; gravity m g at G (horizontal pipe); drag -c|v|v along
//    the axis at the body centre O (where the testbed applies it), v relative to the water.
// Equilibrium at constant speed v: tau_sum = c v_rel |v_rel| r_w and a tilt that puts G nearly over
// A (tan tilt = (G-A)_x / (G-A)_y without drag): the robot leans back. Linearized there by central
// differences; states s = [tilt - tilt_trim, tilt rate, v_O - v_ref, integral of (v_O - v_ref)],
// v_O the body centre's axial speed (what the testbed measures); discrete LQR (riccati.hpp), Bryson's
// rule. Heading psi (Euler pitch, about body y): I_yy about the vertical line through the lower
// contacts' midpoint (I_yy,G + m (G-A)_x^2 + spins) psi_ddot = w (tau_2 - tau_3) / r_w, w the
// contacts' half-track; states [psi, psi rate, integral of psi], input tau_2 - tau_3.
// Roll is unactuated (the lower wheels' lateral friction holds it).
#include <Eigen/Core>
#include <cmath>

#include "inpipe/control/riccati.hpp"
#include "inpipe/control/stabilizer.hpp"

namespace inpipe::control {

struct TwoWheelBalanceParams {
  double mass_kg = 0.0;
  double inertia_zz_G_kgm2 = 0.0;  // whole robot about G, body z (the tilt axis)
  double inertia_yy_G_kgm2 = 0.0;  // whole robot about G, body y (the heading axis)
  Eigen::Vector2d com_from_axle_m = Eigen::Vector2d::Zero();     // G - A, body (x, y)
  Eigen::Vector2d centre_from_axle_m = Eigen::Vector2d::Zero();  // O - A, body (x, y)
  double wheel_radius_m = 0.0;
  double wheel_spin_inertia_kgm2 = 0.0;  // I_a, each wheel about its axle
  double half_track_m = 0.0;             // body z of the lower contacts, +-
  double drag_coeff_N_s2_per_m2 = 0.0;
  double flow_velocity_mps = 0.0;  // along pipe x, signed
  double gravity_mps2 = 9.81;      // horizontal pipe
};

// Bryson tolerances (1 / max^2): the stabilizer's defaults (StabilizerTuning, assumed there), taken
// from it so that the two controllers are tuned alike.
struct TwoWheelBalanceTuning {
  double max_tilt_rad = StabilizerTuning{}.max_angle_rad;
  double max_rate_rad_s = StabilizerTuning{}.max_rate_rad_s;
  double max_speed_error_mps = StabilizerTuning{}.max_speed_error_mps;
  double max_speed_error_integral_m = StabilizerTuning{}.max_speed_error_integral_m;
  double max_torque_Nm = StabilizerTuning{}.max_torque_Nm;
  // integral of psi weighted as max_tilt * this
  double heading_integral_time_s = StabilizerTuning{}.angle_integral_time_s;
  // engage(): the tilt reference moves to the trim at this rate. Assumed: the rate tolerance (20 deg/s);
  // how rescue_demo runs with it and with a faster rate: docs/physics-findings.md section 9.
  double engage_rate_rad_s = StabilizerTuning{}.max_rate_rad_s;
};

struct TwoWheelObservation {
  double tilt_rad = 0.0, tilt_rate_rad_s = 0.0;        // Euler 1-2-3 yaw of R_PB and its rate
  double heading_rad = 0.0, heading_rate_rad_s = 0.0;  // Euler 1-2-3 pitch and its rate
  double forward_speed_mps = 0.0;                      // body centre, along the pipe axis
};

// d/dt of x = (tilt, tilt_dot, x_A_dot) for wheel torque sum tau_sum_Nm (the full nonlinear model).
Eigen::Vector3d two_wheel_tilt_derivative(const TwoWheelBalanceParams& p, const Eigen::Vector3d& x, double tau_sum_Nm);

struct TwoWheelTrim {
  double tilt_rad = 0.0;
  double torque_sum_Nm = 0.0;
};
// Constant-speed equilibrium at body-centre speed speed_mps. Throws std::runtime_error if Newton's
// iteration does not converge.
TwoWheelTrim two_wheel_trim(const TwoWheelBalanceParams& p, double speed_mps);

class TwoWheelBalancer {
 public:
  static constexpr int kTiltStates = 4;
  static constexpr int kHeadingStates = 3;
  TwoWheelBalancer(const TwoWheelBalanceParams& p, double dt_s, double speed_reference_mps, double torque_limit_Nm,
                   const TwoWheelBalanceTuning& tuning = TwoWheelBalanceTuning{});
  // Wheel torques (N m) {0, tau_2, tau_3}, each clamped to +-torque_limit; integrals advance unless
  // a torque saturated (anti-windup).
  Eigen::Vector3d torques(const TwoWheelObservation& obs);
  void reset_integrals() { speed_integral_m_ = heading_integral_rad_s_ = 0.0; }
  // Taking over a robot at tilt_now_rad: the integrals start at 0 and the tilt the controller
  // regulates to starts at tilt_now and moves to the trim at engage_rate_rad_s, so that the
  // controller does not answer the whole difference at once (at the lift-off the robot can be far
  // from the trim; answered at once, the command saturates and both wheels slip:
  // docs/physics-findings.md section 9).
  void engage(double tilt_now_rad);
  // A new speed reference: the trim (tilt and torque) is recomputed for it, the gains stay those of
  // the design speed (the speed enters the linearization only through the drag, c |v - v_flow|).
  void track_speed_reference(double speed_mps);
  double speed_reference_mps() const { return speed_reference_mps_; }

  const TwoWheelTrim& trim() const { return trim_; }
  // Continuous tilt plant in the measured states [tilt, tilt rate, v_O] (before the integrator).
  const Eigen::Matrix3d& tilt_A() const { return A_; }
  const Eigen::Vector3d& tilt_B() const { return B_; }
  const LqrResult& tilt_design() const { return tilt_lqr_; }
  const LqrResult& heading_design() const { return heading_lqr_; }
  const DiscreteModel& tilt_discrete() const { return tilt_d_; }
  const DiscreteModel& heading_discrete() const { return heading_d_; }

 private:
  TwoWheelBalanceParams p_;
  double dt_s_, speed_reference_mps_, torque_limit_Nm_;
  TwoWheelTrim trim_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d B_;
  DiscreteModel tilt_d_, heading_d_;
  LqrResult tilt_lqr_, heading_lqr_;
  double speed_integral_m_ = 0.0, heading_integral_rad_s_ = 0.0;
  double engage_rate_rad_s_ = 0.0;
  double tilt_offset_rad_ = 0.0;  // tilt reference - trim, decaying to 0 after engage()
};

}  // namespace inpipe::control
