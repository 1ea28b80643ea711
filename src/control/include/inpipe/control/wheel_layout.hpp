#pragma once
// The rigid-body model of eq. 6-24 with any wheel layout, and the stabilizer designed on it the way
// Stabilizer is: beyond the paper (a fourth arm, a second ring; robot::Topology). Wheel i has its roll
// mu_i about the body axis, the axial place of its contact from G and its inward normal force; its
// traction is tau_i / r_w along body x at the contact (eq. 21), its normal force acts along -u_i at the
// contact (eq. 20, 24), and drag and gravity are the paper model's. With the paper's three wheels
// (paper_layout) it is rigid_body_model.hpp's model to the last bit, and so are the trim, the plant and
// the gains (tests/unit/control/test_wheel_layout.cpp).
// With more than three wheels the three trim conditions (axial force, pitch and yaw moments about G)
// leave the torques underdetermined: the trim is their least-norm solution, and the LQR weighs every
// wheel's deviation alike (R = I / max_torque^2), so that the wheels share the work. Like the
// paper's, the model is a free body under constant normal forces: the wall's stiffness, which a
// second ring adds, is not in it.
#include <Eigen/Core>
#include <vector>

#include "inpipe/control/linearize.hpp"
#include "inpipe/control/rigid_body_model.hpp"
#include "inpipe/control/stabilizer.hpp"

namespace inpipe::control {

struct WheelPlacement {
  double mu_rad = 0.0;          // roll of the wheel's radial direction u = (0, cos mu, sin mu)
  double axial_offset_m = 0.0;  // body-x place of its contact from G
  double normal_force_N = 0.0;  // inward wall push, held constant
};

struct WheelLayoutModel {
  RigidBodyModelParams body;  // mass, inertia, r_w, r_c, gravity, drag; its contact_axial_offset_m and
                              // normal_force_N are not read (the placements carry them)
  std::vector<WheelPlacement> wheels;
};

// The paper's three wheels of p (mu = 0, 120, 240 deg at p.contact_axial_offset_m).
WheelLayoutModel paper_layout(const RigidBodyModelParams& p);

Eigen::Vector3d contact_point_B_m(const WheelLayoutModel& m, int wheel);
Wrench layout_wrench(const WheelLayoutModel& m, const RigidBodyState& x, const Eigen::VectorXd& tau_Nm);
RigidBodyState layout_derivative(const WheelLayoutModel& m, const RigidBodyState& x, const Eigen::VectorXd& tau_Nm);
// Torques at trim_state(speed_mps) that zero the axial force and the pitch and yaw moments (the
// least-norm ones when there are more than three wheels).
Eigen::VectorXd layout_trim_torques(const WheelLayoutModel& m, double speed_mps);
// Central differences of layout_derivative about the trim (as linearize), reduced as reduce.
ReducedPlant layout_plant(const WheelLayoutModel& m, double speed_mps, const Eigen::VectorXd& tau_trim_Nm);

// Stabilizer's law for any layout: s as Stabilizer::kStates, tau = trim - K s clamped to the limit,
// integrators frozen while a wheel saturates. track_speed_reference moves the reference and the trim.
class LayoutStabilizer {
 public:
  LayoutStabilizer(const WheelLayoutModel& model, double dt_s, double speed_reference_mps, double torque_limit_Nm,
                   const StabilizerTuning& tuning = StabilizerTuning{});
  Eigen::VectorXd torques(const StabilizerObservation& obs);
  void track_speed_reference(double speed_mps);
  const Eigen::MatrixXd& gains() const { return K_; }
  const Eigen::VectorXd& trim_torques_Nm() const { return tau_trim_Nm_; }
  const ReducedPlant& plant() const { return plant_; }
  double dt_s() const { return dt_s_; }

 private:
  WheelLayoutModel model_;
  double dt_s_, torque_limit_Nm_, speed_reference_mps_;
  double integral_m_ = 0.0, pitch_integral_rad_s_ = 0.0, yaw_integral_rad_s_ = 0.0;
  Eigen::VectorXd tau_trim_Nm_;
  ReducedPlant plant_;
  Eigen::MatrixXd K_;
};

}  // namespace inpipe::control
