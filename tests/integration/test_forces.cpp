// Newton's second law at rest, as a check of the contact forces the testbed reports: a robot
// holding station in the pipe is pushed by the wall exactly as much as gravity and the flow push it
// the other way. Both friction directions and the normal impulses of every contact point enter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "inpipe/config/load.hpp"
#include "inpipe/control/linearize.hpp"
#include "inpipe/control/riccati.hpp"
#include "inpipe/control/stabilizer.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

void expect_wall_balances_weight_and_drag(double incline_deg) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.inclination_rad = deg2rad(incline_deg);
  sc.start.settle_s = 3.0;  // hold station the whole run
  sc.goal.timeout_s = 2.0;
  sc.sim.record_every_ticks = 1;
  sc.sensors = {};
  const sim::Assets a = sim::build_assets(sc);
  const sim::RunResult r = sim::run(a);
  ASSERT_EQ(r.outcome, sim::Outcome::timeout) << r.outcome_detail;

  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& s : r.trajectory)
    if (s.t_s >= 1.0) {
      mean += s.wheel_force_P_N;
      ++n;
    }
  mean /= n;
  // Expected, in the pipe frame: the wall carries the weight's components and the drag at rest.
  const double weight_N = a.model.mass_kg * sim::kGravity_mps2;
  const double alpha = sc.pipe.inclination_rad;
  const double drag_at_rest_N = a.drag.coeff_N_s2_per_m2 * a.flow_velocity_mps * a.flow_velocity_mps;
  const Eigen::Vector3d expected(drag_at_rest_N + weight_N * std::sin(alpha), weight_N * std::cos(alpha), 0.0);
  std::printf("[figures] incline %.0f deg: wall force on the wheels (%.3f, %.3f, %.3f) N, expected (%.3f, %.3f, 0)\n",
              incline_deg, mean.x(), mean.y(), mean.z(), expected.x(), expected.y());
  EXPECT_NEAR(mean.x(), expected.x(), 0.03 * expected.norm());
  EXPECT_NEAR(mean.y(), expected.y(), 0.03 * expected.norm());
  EXPECT_NEAR(mean.z(), 0.0, 0.03 * expected.norm());
}

TEST(Forces, TheWallBalancesWeightAndDragAtRestHorizontal) { expect_wall_balances_weight_and_drag(0.0); }
TEST(Forces, TheWallBalancesWeightAndDragAtRestOnThirtyDegrees) { expect_wall_balances_weight_and_drag(30.0); }

// --- The design model's force directions (docs/physics-findings.md section 5) ---
// control's rigid-body model applies traction and the wall's normal forces along body axes, fixed
// to the robot. The paper writes each force as R times a fixed vector (eq. 19-21), which can be read
// as directions fixed to the pipe. These helpers give the pipe-fixed reading's wrench: the trim's
// forces held constant in P, applied at the same body-fixed points (eq. 23's rho_i), drag along
// the pipe axis at G.
control::Wrench pipe_fixed_wrench(const control::RigidBodyModelParams& p, const Eigen::Vector3d& tau_Nm,
                                  const control::RigidBodyState& x) {
  const Eigen::Matrix3d R_PB = rotation_from_euler123({x(3), x(4), x(5)});
  control::Wrench w{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i;
    const Eigen::Vector3d f_P =
        tau_Nm(i) / p.wheel_radius_m * Eigen::Vector3d::UnitX() - p.normal_force_N[i] * Eigen::Vector3d(0, std::cos(mu), std::sin(mu));
    w.force_P_N += f_P;
    w.moment_B_Nm += control::wheel_contact_point_B_m(p, i).cross(R_PB.transpose() * f_P);
  }
  const double v_rel = x(6) - p.flow_velocity_mps;
  w.force_P_N.x() -= p.drag_coeff_N_s2_per_m2 * std::abs(v_rel) * v_rel;
  w.force_P_N += p.mass_kg * p.gravity_P_mps2;
  return w;
}

// [axial acceleration, body-frame angular acceleration] from a wrench at the trim (E = identity).
Eigen::Vector4d accelerations(const control::RigidBodyModelParams& p, const control::Wrench& w) {
  const Eigen::Vector3d alpha = p.inertia_G_kgm2.partialPivLu().solve(w.moment_B_Nm);
  return {w.force_P_N.x() / p.mass_kg, alpha.x(), alpha.y(), alpha.z()};
}

// The stabilizer's design (control/stabilizer.cpp) on a given 6-state plant: ZOH, the three
// integrators, Bryson's weights, the DARE. Checked below to reproduce Stabilizer::gains().
Eigen::MatrixXd design_gains(const control::StabilizerPlant& plant, double dt_s, const control::StabilizerTuning& t) {
  const control::DiscreteModel d6 = control::zoh_discretize(plant.A, plant.B, dt_s);
  control::DiscreteModel d{Eigen::MatrixXd::Zero(8, 8), Eigen::MatrixXd::Zero(8, 3)};
  d.Ad.topLeftCorner(6, 6) = d6.Ad;
  d.Bd.topRows(6) = d6.Bd;
  d.Ad.row(5).setZero();
  d.Ad(5, 5) = 1.0;
  d.Ad(5, 4) = dt_s;
  d.Bd.row(5).setZero();
  d.Ad(6, 6) = d.Ad(7, 7) = 1.0;
  d.Ad(6, 0) = d.Ad(7, 1) = dt_s;
  const auto w = [](double tol) { return 1.0 / (tol * tol); };
  const double ai = t.max_angle_rad * t.angle_integral_time_s;
  Eigen::VectorXd q(8);
  q << w(t.max_angle_rad), w(t.max_angle_rad), w(t.max_rate_rad_s), w(t.max_rate_rad_s), w(t.max_speed_error_mps),
      w(t.max_speed_error_integral_m), w(ai), w(ai);
  const Eigen::MatrixXd Q = q.asDiagonal();
  return control::solve_dare(d.Ad, d.Bd, Q, Eigen::MatrixXd::Identity(3, 3) * w(t.max_torque_Nm)).K;
}

// The closed loop's spectral radius for gains K on a plant (the same discretization as the design).
double closed_loop_radius(const control::StabilizerPlant& plant, double dt_s, const Eigen::MatrixXd& K) {
  const control::DiscreteModel d6 = control::zoh_discretize(plant.A, plant.B, dt_s);
  Eigen::MatrixXd Ad = Eigen::MatrixXd::Zero(8, 8), Bd = Eigen::MatrixXd::Zero(8, 3);
  Ad.topLeftCorner(6, 6) = d6.Ad;
  Bd.topRows(6) = d6.Bd;
  Ad.row(5).setZero();
  Ad(5, 5) = Ad(6, 6) = Ad(7, 7) = 1.0;
  Ad(5, 4) = dt_s;
  Bd.row(5).setZero();
  Ad(6, 0) = Ad(7, 1) = dt_s;
  return control::spectral_radius(Ad - Bd * K);
}

// The pipe-fixed reading against the model's body-fixed one, on the default scenario's design model
// (its mass, inertia, contact ring and normal forces from sim::build_assets). The difference of the
// two linearizations at the trim is in the angle columns only: d(acceleration)/d(pitch, yaw). It is
// computed by central differences of the two wrenches and checked against the hand derivation:
// for small pitch p (about body y) and yaw y (about body z), a force f fixed in P seen from the
// body is f - angle x f, so at r_i = (d, r_c cos mu_i, r_c sin mu_i) with N_i inward and traction F_i:
//   dM_y/dp = r_c sum N_i sin^2 mu_i - d sum F_i,   dM_z/dy = r_c sum N_i cos^2 mu_i - d sum F_i,
//   dM_x/dp = r_c sum F_i cos mu_i,  dM_x/dy = r_c sum F_i sin mu_i,
//   dM_z/dp = -r_c sum N_i sin mu_i cos mu_i,  dM_y/dy = -r_c sum N_i sin mu_i cos mu_i,
// and the body-fixed model's axial force gains d F_x / dy = -sum of the wall's y forces (its wall
// push turns with the body) and dF_x/dp = +sum of its z forces, which the pipe-fixed reading drops.
TEST(Forces, PipeFixedForceDirectionsAddATiltStiffness) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const control::RigidBodyModelParams& p = a.model;
  const double dt = a.spec.clock.control_period_s, v = a.spec.plan.speed_mps;
  const control::Stabilizer stab(p, dt, v, a.torque_limit_Nm, a.tuning);
  const Eigen::Vector3d tau = stab.trim_torques_Nm();
  const control::RigidBodyState x0 = control::trim_state(v);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();

  // Same wrench at the trim (the readings differ only once the body turns).
  const control::Wrench wb0 = control::external_wrench(p, x0, tau, zero), wp0 = pipe_fixed_wrench(p, tau, x0);
  EXPECT_LT((wb0.force_P_N - wp0.force_P_N).norm(), 1e-9);
  EXPECT_LT((wb0.moment_B_Nm - wp0.moment_B_Nm).norm(), 1e-9);

  // d(accelerations)/d(angle) for each reading; columns pitch (state 4), yaw (state 5).
  const double h = 1e-6;
  Eigen::Matrix<double, 4, 2> dA_body, dA_pipe, dM_pipe;
  for (int c = 0; c < 2; ++c) {
    control::RigidBodyState xp = x0, xm = x0;
    xp(4 + c) += h;
    xm(4 + c) -= h;
    dA_body.col(c) = (accelerations(p, control::external_wrench(p, xp, tau, zero)) -
                      accelerations(p, control::external_wrench(p, xm, tau, zero))) / (2 * h);
    dA_pipe.col(c) = (accelerations(p, pipe_fixed_wrench(p, tau, xp)) - accelerations(p, pipe_fixed_wrench(p, tau, xm))) / (2 * h);
    dM_pipe.col(c).tail<3>() = (pipe_fixed_wrench(p, tau, xp).moment_B_Nm - pipe_fixed_wrench(p, tau, xm).moment_B_Nm) / (2 * h);
  }
  // Hand derivation of the pipe-fixed moment's derivatives.
  double NsS = 0, NcC = 0, NsC = 0, F = 0, Fc = 0, Fs = 0;
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i, s = std::sin(mu), c = std::cos(mu), Fi = tau(i) / p.wheel_radius_m;
    NsS += p.normal_force_N[i] * s * s;
    NcC += p.normal_force_N[i] * c * c;
    NsC += p.normal_force_N[i] * s * c;
    F += Fi;
    Fc += Fi * c;
    Fs += Fi * s;
  }
  const double rc = p.contact_radius_m, d = p.contact_axial_offset_m;
  Eigen::Matrix3d dM_hand = Eigen::Matrix3d::Zero();  // columns: pitch, yaw (roll unused, zero)
  dM_hand.col(0) << rc * Fc, rc * NsS - d * F, -rc * NsC;
  dM_hand.col(1) << rc * Fs, -rc * NsC, rc * NcC - d * F;
  for (int c = 0; c < 2; ++c)
    EXPECT_LT((dM_pipe.col(c).tail<3>() - dM_hand.col(c)).norm(), 1e-6 * dM_hand.norm()) << "column " << c;
  // The body-fixed model: no moment change with the angles; the axial force follows the turned wall push.
  EXPECT_LT(dA_body.bottomRows<3>().norm(), 1e-6);

  // The difference of the two plants, placed in the stabilizer's reduced plant (rows: pitch rate 2,
  // yaw rate 3, speed 4; columns pitch 0, yaw 1).
  const control::StabilizerPlant body = stab.plant();
  control::StabilizerPlant pipe = body;
  const Eigen::Matrix<double, 4, 2> delta = dA_pipe - dA_body;
  for (int c = 0; c < 2; ++c) {
    pipe.A(2, c) += delta(2, c);
    pipe.A(3, c) += delta(3, c);
    pipe.A(4, c) += delta(0, c);
  }
  std::printf("[figures] design model: m %.4f kg, I_G diag (%.5f %.5f %.5f) kg m^2, r_c %.4f m, d %.4f m, "
              "N (%.3f %.3f %.3f) N, traction (%.3f %.3f %.3f) N\n",
              p.mass_kg, p.inertia_G_kgm2(0, 0), p.inertia_G_kgm2(1, 1), p.inertia_G_kgm2(2, 2), rc, d,
              p.normal_force_N[0], p.normal_force_N[1], p.normal_force_N[2], tau(0) / p.wheel_radius_m,
              tau(1) / p.wheel_radius_m, tau(2) / p.wheel_radius_m);
  std::printf("[figures] pipe-fixed minus body-fixed: d(pitch_ddot)/d(pitch) %+.1f s^-2, d(yaw_ddot)/d(yaw) %+.1f s^-2, "
              "cross %+.2f / %+.2f s^-2, d(v_dot)/d(pitch) %+.4f, d(v_dot)/d(yaw) %+.4f m/s^2/rad\n",
              delta(2, 0), delta(3, 1), delta(2, 1), delta(3, 0), delta(0, 0), delta(0, 1));
  // The axial row: the body-fixed wall push turns with a yaw by sum_i(wall y force) = m g here.
  double wall_y_N = 0.0;
  for (int i = 0; i < 3; ++i) wall_y_N -= p.normal_force_N[i] * std::cos(2.0 * M_PI / 3.0 * i);
  EXPECT_NEAR(delta(0, 1), wall_y_N / p.mass_kg, 1e-6);
  EXPECT_NEAR(delta(0, 0), 0.0, 1e-6);
  std::printf("[figures] of which the normal forces (diagonal inertia) %+.1f and %+.1f s^-2, the traction %+.1f and %+.1f s^-2\n",
              rc * NsS / p.inertia_G_kgm2(1, 1), rc * NcC / p.inertia_G_kgm2(2, 2), -d * F / p.inertia_G_kgm2(1, 1),
              -d * F / p.inertia_G_kgm2(2, 2));
  // Destabilizing: a pipe-fixed wall push turns the robot further the way it is already turned.
  EXPECT_GT(delta(2, 0), 0.0);
  EXPECT_GT(delta(3, 1), 0.0);

  // Open-loop: the tilt stiffness gives an unstable real pole of about sqrt(stiffness).
  const auto max_real = [](const Eigen::MatrixXd& A) { return Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff(); };
  std::printf("[figures] open-loop largest real eigenvalue: body-fixed %.3f s^-1, pipe-fixed %.3f s^-1 "
              "(sqrt of the pitch stiffness %.3f)\n",
              max_real(body.A), max_real(pipe.A), std::sqrt(delta(2, 0)));

  // Gains: the replica of the design reproduces the stabilizer's; then the pipe-fixed plant's.
  const Eigen::MatrixXd K_body = design_gains(body, dt, a.tuning);
  ASSERT_LT((K_body - stab.gains()).norm(), 1e-9 * stab.gains().norm());
  const Eigen::MatrixXd K_pipe = design_gains(pipe, dt, a.tuning);
  const double floor = 1e-3 * K_body.cwiseAbs().maxCoeff();  // entries below this are structural zeros
  double worst = 0.0;
  int wr = 0, wc = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 8; ++c)
      if (std::abs(K_body(r, c)) > floor) {
        const double rel = std::abs(K_pipe(r, c) - K_body(r, c)) / std::abs(K_body(r, c));
        if (rel > worst) worst = rel, wr = r, wc = c;
      }
  const char* names[] = {"pitch", "yaw", "pitch_rate", "yaw_rate", "speed_error", "speed_integral", "pitch_integral", "yaw_integral"};
  std::printf("[figures] gains: largest relative change %.1f %% (wheel %d, %s: %.4f -> %.4f), Frobenius %.1f %%\n",
              100 * worst, wr + 1, names[wc], K_body(wr, wc), K_pipe(wr, wc), 100 * (K_pipe - K_body).norm() / K_body.norm());
  for (int c = 0; c < 4; ++c)
    std::printf("[figures]   %-10s wheel 1 %9.4f -> %9.4f, wheel 2 %9.4f -> %9.4f\n", names[c], K_body(0, c), K_pipe(0, c),
                K_body(1, c), K_pipe(1, c));
  // Each design stabilizes its own plant; the body-fixed gains on the pipe-fixed plant, too?
  const double rho_bb = closed_loop_radius(body, dt, K_body), rho_pp = closed_loop_radius(pipe, dt, K_pipe),
               rho_pb = closed_loop_radius(pipe, dt, K_body);
  std::printf("[figures] closed-loop spectral radius: body gains on body plant %.6f, pipe gains on pipe plant %.6f, "
              "body gains on pipe plant %.6f\n", rho_bb, rho_pp, rho_pb);
  EXPECT_LT(rho_bb, 1.0);
  EXPECT_LT(rho_pp, 1.0);
  EXPECT_LT(rho_pb, 1.0);  // the body-fixed design still holds the pipe-fixed plant
  EXPECT_GT(worst, 0.0);
}

}  // namespace
}  // namespace inpipe
