#pragma once
// The paper's 6-DoF rigid-body model of the robot (Section IV, eq. 6-24): the design model of the
// stabilizer and an oracle for tests. It is a free body under constant wheel forces; the wall is not
// modelled, so only attitude and axial speed are meaningful near the trim.
//
// Frames: P = pipe frame (x along the axis, the robot drives +x; y up in a horizontal pipe; z = x cross y).
// B = body frame (x forward, y toward arm 1). R_PB = Rx(roll) Ry(pitch) Rz(yaw) (core/euler.hpp).
// Generalized coordinates q = [x, y, z, roll, pitch, yaw]: CoM G in P (m) and Euler 1-2-3 angles (rad).
// State = [q, q_dot] (m, rad, m/s, rad/s).
//
// Forces (all but gravity in body axes):
//  - drag (eq. 19): c|v_rel|v_rel against body x at G, v_rel = x_dot - flow_velocity. The paper applies
//    F_D along its R*[1,0,0]; we apply it along body x and take the axial relative velocity.
//  - traction (eq. 21): tau_i / r_w along body x at wheel i's contact point r_i. The paper prints
//    r*tau_i, which is not a force (a typo): the wheel torque over the wheel radius is.
//  - normal force (eq. 20, 24): (F_s^i - T^i) along -u_i (pushing inward) at r_i, with
//    u_i = (0, cos mu_i, sin mu_i), mu_i = 2 pi/3 (i-1), r_i = (contact_axial_offset, r_c u_i).
//  - gravity: m g_P at G, from U = -m g_P . p_G (eq. 16 for any pipe inclination).
// Lagrange's equations (eq. 18) with T = 1/2 m |p_dot|^2 + 1/2 eta_dot' E' I_G E eta_dot (eq. 13,
// eta = Euler angles, omega_B = E eta_dot) and generalized forces by virtual work (eq. 23):
// Q_trans = sum of forces in P, Q_rot = E' * (sum of body-frame moments about G).
#include <Eigen/Core>
#include <array>
#include <functional>

namespace inpipe::control {

using RigidBodyState = Eigen::Matrix<double, 12, 1>;

struct RigidBodyModelParams {
  double mass_kg = 0.0;
  Eigen::Matrix3d inertia_G_kgm2 = Eigen::Matrix3d::Zero();  // about G, body axes
  double wheel_radius_m = 0.0;                                 // r_w
  double contact_radius_m = 0.0;                               // r_c, axis to wheel contact
  double contact_axial_offset_m = 0.0;                         // body-x position of the contacts from G
  std::array<double, 3> normal_force_N{};  // F_s^i, inward wall push on wheel i, held constant
  Eigen::Vector3d gravity_P_mps2 = Eigen::Vector3d::Zero();  // e.g. (-g sin a, -g cos a, 0), incline a
  double drag_coeff_N_s2_per_m2 = 0.0;                          // c in F = c v_rel^2
  double flow_velocity_mps = 0.0;  // along pipe x, signed; < 0 flows against a robot driving +x
};

// Contact point r_i of wheel i (0-based) relative to G in body axes (m).
Eigen::Vector3d wheel_contact_point_B_m(const RigidBodyModelParams& p, int wheel);

// Net external force in P (N, including gravity) and moment about G in body axes (N m).
struct Wrench {
  Eigen::Vector3d force_P_N;
  Eigen::Vector3d moment_B_Nm;
};
Wrench external_wrench(const RigidBodyModelParams& p, const RigidBodyState& x,
                       const Eigen::Vector3d& tau_Nm, const Eigen::Vector3d& tension_N);

// Kinetic energy (J) of eq. 13 and angular momentum about G in P (N m s).
double kinetic_energy_J(const RigidBodyModelParams& p, const RigidBodyState& x);
Eigen::Vector3d angular_momentum_P_Nms(const RigidBodyModelParams& p, const RigidBodyState& x);

// d(state)/dt for wheel torques tau_Nm and string tensions tension_N (eq. 24). Requires |pitch| < 90 deg.
RigidBodyState state_derivative(const RigidBodyModelParams& p, const RigidBodyState& x,
                                const Eigen::Vector3d& tau_Nm,
                                const Eigen::Vector3d& tension_N = Eigen::Vector3d::Zero());

// The same from a given net wrench (eq. 18): the dynamics without the wheel forces, for models that
// place other wheels (control/wheel_layout.hpp). Uses p's mass and inertia only.
RigidBodyState derivative_from_wrench(const RigidBodyModelParams& p, const RigidBodyState& x, const Wrench& w);

// Classic RK4 over `steps` steps of dt_s with constant string tensions. simulate_with_law evaluates
// tau_of(t_s, x) at the start of each step (t_s from 0) and holds it over the step.
using TorqueLaw = std::function<Eigen::Vector3d(double t_s, const RigidBodyState& x)>;
RigidBodyState simulate_with_law(const RigidBodyModelParams& p, const RigidBodyState& x0,
                                 const TorqueLaw& tau_of, double dt_s, int steps,
                                 const Eigen::Vector3d& tension_N = Eigen::Vector3d::Zero());
RigidBodyState simulate(const RigidBodyModelParams& p, const RigidBodyState& x0,
                        const Eigen::Vector3d& tau_Nm, double dt_s, int steps,
                        const Eigen::Vector3d& tension_N = Eigen::Vector3d::Zero());

// Trim state: zero angles and rates, G at the origin, moving at speed_mps along pipe x.
RigidBodyState trim_state(double speed_mps);

// The constant wheel torques (N m) that, at trim_state(speed_mps), zero the axial force and the two
// in-plane moments: thrust = drag + weight component, and the pitch/yaw moments of the normal forces
// cancel. (The roll moment is then zero too; the radial force balance is the wall's, not the wheels'.)
Eigen::Vector3d trim_wheel_torques(const RigidBodyModelParams& p, double speed_mps);

}  // namespace inpipe::control
