#pragma once
// The attitude stabilizer and speed tracker: a discrete LQR with integral action on the speed error,
// designed at start-up on the linearized rigid-body model (linearize.hpp) about the straight-pipe trim
// at the speed reference. Three wheel torques hold pitch, yaw (differential traction) and the axial
// speed (total traction); roll is unactuated. The gains are computed here, never typed in.
#include <Eigen/Core>
#include <cmath>

#include "inpipe/control/linearize.hpp"
#include "inpipe/control/riccati.hpp"
#include "inpipe/control/rigid_body_model.hpp"

namespace inpipe::control {

// Bryson's rule tolerances: each LQR weight is 1 / (largest acceptable value)^2. The defaults are
// assumed values (not from the paper), kept as parameters.
struct StabilizerTuning {
  double max_angle_rad = 2.0 * M_PI / 180.0;      // pitch, yaw
  double max_rate_rad_s = 20.0 * M_PI / 180.0;    // pitch rate, yaw rate
  double max_speed_error_mps = 0.01;              // v - v_ref
  double max_speed_error_integral_m = 0.01;       // integral of v - v_ref
  double max_torque_Nm = 0.3;                     // deviation of each wheel torque from trim
  // The integrals of pitch and yaw are weighted as max_angle_rad * angle_integral_time_s: integral
  // action on the angles removes the steady tilt a constant unmodelled moment would leave.
  double angle_integral_time_s = 1.0;
};

// What the stabilizer reads each control period. Angles are Euler 1-2-3 of R_PB (pipe to body),
// rates are Euler-angle rates, forward speed is the CoM's velocity along the pipe axis.
struct StabilizerObservation {
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double pitch_rate_rad_s = 0.0;
  double yaw_rate_rad_s = 0.0;
  double forward_speed_mps = 0.0;
};

// The stabilizer's LQR design on a reduced plant (linearize.hpp) with any number of wheel torques:
// ZOH over dt_s, the speed-error and angle integrators appended (s of Stabilizer::kStates), Bryson's
// weights from `tuning`, the discrete Riccati equation. Returns K (inputs x 8); `lqr` gets the
// solver's figures when given.
Eigen::MatrixXd design_stabilizer_gains(const Eigen::Matrix<double, 6, 6>& A, const Eigen::MatrixXd& B, double dt_s,
                                        const StabilizerTuning& tuning, LqrResult* lqr = nullptr);

// The stabilizer's state vector length (Stabilizer::kStates).
constexpr int kStabilizerStates = 8;

// The stabilizer's law, shared by Stabilizer (three wheels, fixed-size) and LayoutStabilizer (any
// number, control/wheel_layout.hpp): tau = trim - K s, clamped to +-limit_Nm; the speed-error,
// pitch and yaw integrals advance by one period of dt_s only while no wheel saturates (anti-windup).
template <class Torques, class Gains>
Torques stabilizer_law(const Gains& K, const Torques& trim_Nm, const StabilizerObservation& obs,
                       double speed_reference_mps, double limit_Nm, double dt_s, double& speed_integral_m,
                       double& pitch_integral_rad_s, double& yaw_integral_rad_s) {
  const double speed_error_mps = obs.forward_speed_mps - speed_reference_mps;
  Eigen::Matrix<double, kStabilizerStates, 1> s;
  s << obs.pitch_rad, obs.yaw_rad, obs.pitch_rate_rad_s, obs.yaw_rate_rad_s, speed_error_mps, speed_integral_m,
      pitch_integral_rad_s, yaw_integral_rad_s;
  const Torques tau = trim_Nm - K * s;
  const Torques clamped = tau.cwiseMax(-limit_Nm).cwiseMin(limit_Nm);
  if (clamped == tau) {
    speed_integral_m += dt_s * speed_error_mps;
    pitch_integral_rad_s += dt_s * obs.pitch_rad;
    yaw_integral_rad_s += dt_s * obs.yaw_rad;
  }
  return clamped;
}

class Stabilizer {
 public:
  // s = [pitch, yaw, pitch_rate, yaw_rate, v - v_ref, integral of (v - v_ref),
  //      integral of pitch, integral of yaw]
  static constexpr int kStates = kStabilizerStates;
  // dt_s: control period (the torques are held over it); torque_limit_Nm: hard limit |tau_i| <= limit.
  Stabilizer(const RigidBodyModelParams& params, double dt_s, double speed_reference_mps,
             double torque_limit_Nm, const StabilizerTuning& tuning = StabilizerTuning{});

  // Wheel torques (N m) for this period: trim - K s, clamped to +-torque_limit_Nm. Advances the
  // speed-error integral by one period unless a torque saturated (anti-windup).
  Eigen::Vector3d torques(const StabilizerObservation& obs);

  // Re-trims and re-designs K at the new reference. The integral is kept (it carries the correction
  // for what the model misses), so the command does not jump beyond the change of trim and gains.
  void set_speed_reference(double speed_mps);
  // Moves the speed reference (and the trim torques with it) but keeps the gains designed at the
  // last set_speed_reference: for ramping the reference every control period without a redesign.
  void track_speed_reference(double speed_mps);
  void reset_integral() { integral_m_ = pitch_integral_rad_s_ = yaw_integral_rad_s_ = 0.0; }

  // Gains on s (see kStates), N m per state unit.
  const Eigen::Matrix<double, 3, kStates>& gains() const { return K_; }
  const LqrResult& design() const { return lqr_; }
  const StabilizerPlant& plant() const { return plant_; }
  const Eigen::Vector3d& trim_torques_Nm() const { return tau_trim_Nm_; }
  double speed_reference_mps() const { return speed_reference_mps_; }
  double speed_error_integral_m() const { return integral_m_; }
  double dt_s() const { return dt_s_; }

 private:
  void design(double speed_mps);

  RigidBodyModelParams params_;
  StabilizerTuning tuning_;
  double dt_s_;
  double torque_limit_Nm_;
  double speed_reference_mps_ = 0.0;
  double integral_m_ = 0.0;
  double pitch_integral_rad_s_ = 0.0;
  double yaw_integral_rad_s_ = 0.0;
  Eigen::Vector3d tau_trim_Nm_;
  StabilizerPlant plant_;
  LqrResult lqr_;
  Eigen::Matrix<double, 3, kStates> K_;
};

}  // namespace inpipe::control
