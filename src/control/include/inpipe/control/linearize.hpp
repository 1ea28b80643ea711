#pragma once
// Linearization of the rigid-body model (rigid_body_model.hpp) about a straight-line trim, and the
// reduced plant the stabilizer is designed on.
#include <Eigen/Core>

#include "inpipe/control/rigid_body_model.hpp"

namespace inpipe::control {

// Continuous model x_dot = A dx + B dtau about (x_trim, tau_trim); state order as RigidBodyState.
struct LinearModel {
  Eigen::Matrix<double, 12, 12> A;
  Eigen::Matrix<double, 12, 3> B;
  RigidBodyState x_trim;
  Eigen::Vector3d tau_trim_Nm;
};

// Central finite differences of state_derivative about trim_state(speed_mps) and tau_trim_Nm.
LinearModel linearize(const RigidBodyModelParams& p, double speed_mps, const Eigen::Vector3d& tau_trim_Nm);

// The LQR design model. States s = [pitch (rad), yaw (rad), pitch_rate (rad/s), yaw_rate (rad/s),
// v - v_ref (m/s), integral of (v - v_ref) (m)], inputs = wheel torque deviations from trim (N m).
// Pitch/yaw and their rates are the Euler angles and Euler-angle rates; v is the axial speed x_dot.
struct StabilizerPlant {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::Matrix<double, 6, 3> B;
};

// Picks the pitch, yaw, pitch/yaw-rate and axial-speed rows and columns of the linear model and
// appends the speed-error integrator. Roll, the radial position and their rates do not enter those
// rows at a straight-pipe trim (checked: throws std::logic_error if they do beyond rounding).
StabilizerPlant reduce(const LinearModel& lin);
// The same for any number of inputs (B: 12 x N, the result's B: 6 x N): a wheel layout of another
// topology (control/wheel_layout.hpp).
struct ReducedPlant {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::MatrixXd B;
};
ReducedPlant reduce(const Eigen::Matrix<double, 12, 12>& A, const Eigen::MatrixXd& B);

}  // namespace inpipe::control
