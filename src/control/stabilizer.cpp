#include "inpipe/control/stabilizer.hpp"

#include <cmath>

#include "inpipe/core/error.hpp"

namespace inpipe::control {

Stabilizer::Stabilizer(const RigidBodyModelParams& params, double dt_s, double speed_reference_mps,
                       double torque_limit_Nm, const StabilizerTuning& tuning)
    : params_(params), tuning_(tuning), dt_s_(dt_s), torque_limit_Nm_(torque_limit_Nm) {
  check(dt_s > 0.0, "stabilizer: dt_s must be > 0");
  check(torque_limit_Nm > 0.0, "stabilizer: torque_limit_Nm must be > 0");
  check(tuning.max_angle_rad > 0.0 && tuning.max_rate_rad_s > 0.0 && tuning.max_speed_error_mps > 0.0 &&
            tuning.max_speed_error_integral_m > 0.0 && tuning.max_torque_Nm > 0.0 &&
            tuning.angle_integral_time_s > 0.0,
        "stabilizer: every tuning tolerance must be > 0");
  design(speed_reference_mps);
}

Eigen::MatrixXd design_stabilizer_gains(const Eigen::Matrix<double, 6, 6>& A, const Eigen::MatrixXd& B, double dt_s,
                                        const StabilizerTuning& tuning, LqrResult* lqr) {
  constexpr int kStates = Stabilizer::kStates;
  const int inputs = static_cast<int>(B.cols());
  // ZOH for the plant; the integral rows are the accumulators torques() runs:
  // z_v += dt (v - v_ref), z_pitch += dt pitch, z_yaw += dt yaw.
  const DiscreteModel d6 = zoh_discretize(A, B, dt_s);
  DiscreteModel d{Eigen::MatrixXd::Zero(kStates, kStates), Eigen::MatrixXd::Zero(kStates, inputs)};
  d.Ad.topLeftCorner(6, 6) = d6.Ad;
  d.Bd.topRows(6) = d6.Bd;
  d.Ad.row(5).setZero();
  d.Ad(5, 5) = 1.0;
  d.Ad(5, 4) = dt_s;
  d.Bd.row(5).setZero();
  d.Ad(6, 6) = 1.0;
  d.Ad(6, 0) = dt_s;
  d.Ad(7, 7) = 1.0;
  d.Ad(7, 1) = dt_s;

  // Bryson's rule.
  const auto w = [](double tol) { return 1.0 / (tol * tol); };
  const double max_angle_integral = tuning.max_angle_rad * tuning.angle_integral_time_s;
  Eigen::VectorXd q(kStates);
  q << w(tuning.max_angle_rad), w(tuning.max_angle_rad), w(tuning.max_rate_rad_s),
      w(tuning.max_rate_rad_s), w(tuning.max_speed_error_mps), w(tuning.max_speed_error_integral_m),
      w(max_angle_integral), w(max_angle_integral);
  const Eigen::MatrixXd Q = q.asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(inputs, inputs) * w(tuning.max_torque_Nm);
  LqrResult result = solve_dare(d.Ad, d.Bd, Q, R);
  Eigen::MatrixXd K = result.K;
  if (lqr) *lqr = std::move(result);
  return K;
}

void Stabilizer::design(double speed_mps) {
  speed_reference_mps_ = speed_mps;
  tau_trim_Nm_ = trim_wheel_torques(params_, speed_mps);
  plant_ = reduce(linearize(params_, speed_mps, tau_trim_Nm_));
  K_ = design_stabilizer_gains(plant_.A, plant_.B, dt_s_, tuning_, &lqr_);
}

void Stabilizer::set_speed_reference(double speed_mps) { design(speed_mps); }

void Stabilizer::track_speed_reference(double speed_mps) {
  speed_reference_mps_ = speed_mps;
  tau_trim_Nm_ = trim_wheel_torques(params_, speed_mps);
}

Eigen::Vector3d Stabilizer::torques(const StabilizerObservation& obs) {
  return stabilizer_law(K_, tau_trim_Nm_, obs, speed_reference_mps_, torque_limit_Nm_, dt_s_, integral_m_,
                        pitch_integral_rad_s_, yaw_integral_rad_s_);
}

}  // namespace inpipe::control
