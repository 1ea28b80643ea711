// The creep wheel contact (pipe.wheel_lateral: creep, physics/wheel_lateral.hpp; the default, solved
// by the direct solve against the analytic wall) in the full loop, against hand statics and against
// itself. The Bullet-solver cases state pipe.wall_model: mesh and sim.contact_solver: bullet:
//   - statics oracle: the robot at rest in the horizontal 14 in pipe in still water (stabilizer
//     holding station). With no lateral friction the wall's force on each wheel in the pipe's
//     cross-section is along its facet's normal only, so the three normal forces follow from three
//     equations worked by hand: the upper arm's moment balance about its pivot (spring, arm and
//     wheel weight, the traction of the stabilizer's wheel torque) gives the upper wheel's press;
//     the cross-section's force balance (y, z) with the weight then gives the two lower wheels',
//     each along the normal of the facet under its centre (64-sided mesh, vertex j at angle
//     2 pi j / 64 from y_P toward z_P, src/network/mesh.cpp). Forces along the pipe axis (rolling
//     friction, drag) have no cross-section component; springs, motor torques and joint stops are
//     internal. (The moment balance about the pipe axis adds nothing: all normals pass within a
//     facet's tilt of the axis; that is why the upper arm's balance is needed.) With creep the measured normals match; with coulomb they do
//     not: the lower wheels' lateral (circumferential) static friction carries part of the weight,
//     which is today's statically indeterminate "wedge" (docs/physics-findings.md s.3).
//   - determinism: the same creep scenario and seed give the same trajectory bytes, and its
//     resolved file replays it.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>

#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

using Eigen::Vector3d;

// The default scenario at rest: still water, noise-free sensors, 3 s of station keeping and no drive.
config::Scenario at_rest(physics::WheelLateral kind, int solver_iterations) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.wheel_lateral.kind = kind;
  sc.sim.solver_iterations = solver_iterations;
  sc.flow.speed_fitted = false;
  sc.flow.speed_mps = 0.0;
  sc.sensors.imu_angle_noise_rad = 0.0;
  sc.sensors.imu_rate_noise_rad_s = 0.0;
  sc.sensors.speed_noise_mps = 0.0;
  sc.sensors.encoder_noise_rad = 0.0;
  sc.start.settle_s = 3.0;
  sc.goal.timeout_s = 3.0;  // the run ends (timeout) at the end of the settle phase
  return sc;
}

int N_around(const sim::Assets& a) { return a.scenario.pipe.segments_around; }

struct Statics {
  std::array<double, 3> measured_N{}, oracle_N{};
  double worst_relative_error = 0.0;
};

// Mean normal forces over the last 0.5 s against the frictionless-lateral cross-section statics.
// analytic_direct: the scenario keys pipe.wall_model: analytic and sim.contact_solver: direct (the
// wall is then the true circle: every normal is radial, through the wheel centre).
// Otherwise the meshed wall with Bullet's solver (the earlier default path).
Statics rest_statics(physics::WheelLateral kind, int solver_iterations, bool analytic_direct = false) {
  config::Scenario sc = at_rest(kind, solver_iterations);
  if (!analytic_direct) {
    sc.pipe.wall_model = config::WallModel::mesh;
    sc.sim.contact_solver = config::ContactSolver::bullet;
  }
  const sim::Assets a = sim::build_assets(sc);
  const sim::RunResult r = sim::run(a);
  if (analytic_direct) {
    EXPECT_TRUE(a.wall->has_analytic());
    EXPECT_TRUE(r.contact_solve.has_value());
    if (r.contact_solve) {
      EXPECT_EQ(r.contact_solve->steps, r.ticks);
      EXPECT_EQ(r.contact_solve->steps_not_converged, 0);
      EXPECT_EQ(r.contact_solve->steps_non_finite, 0);
    }
    EXPECT_NE(report::summary_json(a, r).find("\"contact_solve\""), std::string::npos);
  } else {
    EXPECT_FALSE(r.contact_solve.has_value());
    EXPECT_EQ(report::summary_json(a, r).find("contact_solve"), std::string::npos);
  }
  Statics out;
  int n = 0;
  for (const sim::Sample& s : r.trajectory) {
    if (s.t_s < 2.5) continue;
    for (int i = 0; i < 3; ++i) out.measured_N[i] += s.normal_force_N[i];
    ++n;
  }
  EXPECT_GT(n, 40);
  for (double& v : out.measured_N) v /= n;
  double tau0 = 0.0;
  for (const sim::Sample& smp : r.trajectory)
    if (smp.t_s >= 2.5) tau0 += smp.wheel_torque_Nm[0] / n;

  // Geometry in the pipe frame (x along the axis, origin on it).
  const physics::RobotState& x = r.final_state;
  const Eigen::Isometry3d X_WP = a.route.frame_at(a.route.nearest_s(x.X_WB.translation()));
  const Eigen::Isometry3d X_PW = X_WP.inverse();
  const physics::MultibodySpec& m = a.multibody;
  const double g = a.gravity_W.norm();

  // Upper wheel (arm 0, at the crown; its arm plane is vertical at zero roll): the static moment
  // balance of arm + wheel about the pivot, as tests/unit/physics/test_world.cpp derives it,
  //   N = M_s / (a cos b) - g (m_arm c / a + m_w) + tau (a sin b + r_w) / (r_w a cos b),
  // with the stabilizer's mean wheel torque tau (the wheel does not slip: F_x = tau / r_w). The wall
  // force is vertical (the wheel rests on the mesh's crown ridge, two facets +-pi/64 off the
  // vertical); the reported normal force is along the facets, 1/cos(pi/64) larger.
  EXPECT_LT(std::abs(r.final_state.X_WB.linear()(2, 1)), 1e-3);  // roll about zero: arm 0 plane vertical
  const double beta = x.beta_rad[0], lever = m.arm_length_m * std::cos(beta);
  const double upper_N = robot::spring_moment_Nm(a.spring, beta) / lever -
                         g * (m.arm_mass_kg * m.arm_com_from_pivot_m / m.arm_length_m + m.wheel_mass_kg) +
                         tau0 * (m.arm_length_m * std::sin(beta) + m.wheel_radius_m) / (m.wheel_radius_m * lever);
  out.oracle_N[0] = analytic_direct ? upper_N : upper_N / std::cos(M_PI / N_around(a));

  // Lower wheels: the force balance in the cross-section (y, z), each wall force along the normal
  // of the facet under the wheel centre, no lateral friction:
  //   N_1 n_1 + N_2 n_2 + (0, -upper_N) + m g = 0.
  const double dphi = 2.0 * M_PI / N_around(a);
  Eigen::Matrix2d A;
  for (int k = 0; k < 2; ++k) {
    const Vector3d c = X_PW * x.wheel_centre_W[k + 1];
    double phi = std::atan2(c.z(), c.y());
    if (phi < 0.0) phi += 2.0 * M_PI;
    const double mid = (std::floor(phi / dphi) + 0.5) * dphi;  // the facet under the wheel centre
    const double n_angle = analytic_direct ? phi : mid;         // the circle's normal, or the facet's
    A.col(k) = -Eigen::Vector2d(std::cos(n_angle), std::sin(n_angle));  // into the pipe
  }
  double mass = m.base_mass_kg + 3.0 * (m.arm_mass_kg + m.wheel_mass_kg);
  const Vector3d w = mass * (X_PW.linear() * a.gravity_W);
  const Eigen::Vector2d lower = A.colPivHouseholderQr().solve(-Eigen::Vector2d(w.y() - upper_N, w.z()));
  out.oracle_N[1] = lower[0];
  out.oracle_N[2] = lower[1];
  for (int i = 0; i < 3; ++i)
    out.worst_relative_error = std::max(out.worst_relative_error, std::abs(out.measured_N[i] / out.oracle_N[i] - 1.0));
  const Eigen::Vector3d normals(out.oracle_N[0], out.oracle_N[1], out.oracle_N[2]);
  std::printf("[figures] at rest, %s, %s: normal forces %.3f / %.3f / %.3f N, frictionless-lateral "
              "statics %.3f / %.3f / %.3f N (worst %.1f%%), weight %.3f N\n",
              kind == physics::WheelLateral::creep ? "creep" : "coulomb",
              analytic_direct ? "analytic wall, direct solve" : (std::to_string(solver_iterations) + " iterations").c_str(),
              out.measured_N[0],
              out.measured_N[1], out.measured_N[2], normals[0], normals[1], normals[2],
              100 * out.worst_relative_error, w.norm());
  return out;
}

// With creep, converged (300 iterations: docs/physics-findings.md s.3.1 for why 30 are not enough
// on the V stance), the normals are the frictionless-lateral statics'. Tolerance 3%: the pose is
// the last tick's, the forces a 0.5 s mean, and the upper wheel sits on the mesh's vertex ridge,
// between two facets 5.6 deg apart (the oracle takes one of them: cos(pi/64) = 0.9988).
TEST(WheelCreep, AtRestTheNormalForcesAreTheFrictionlessLateralStatics) {
  const Statics s = rest_statics(physics::WheelLateral::creep, 300);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.measured_N[i], s.oracle_N[i], 0.03 * s.oracle_N[i]) << "wheel " << i + 1;
}

// The same at the default contact (pipe.wall_model: analytic, sim.contact_solver: direct, creep;
// the test checks the defaults are those): every step converged, and the normals within 2% of the
// statics (issue 16's target; the upper wheel now rests on the circle, not on a vertex ridge).
TEST(WheelCreep, AtRestOnTheAnalyticWallWithTheDirectSolveTheNormalsAreTheStatics) {
  const config::Scenario d = config::default_scenario();
  EXPECT_EQ(d.pipe.wall_model, config::WallModel::analytic);
  EXPECT_EQ(d.sim.contact_solver, config::ContactSolver::direct);
  EXPECT_EQ(d.pipe.wheel_lateral.kind, physics::WheelLateral::creep);
  const Statics s = rest_statics(d.pipe.wheel_lateral.kind, d.sim.solver_iterations, true);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.measured_N[i], s.oracle_N[i], 0.02 * s.oracle_N[i]) << "wheel " << i + 1;
}

// Today's rigid Coulomb contact does not reach that solution, at 30 iterations or at 300: a lower
// wheel carries at least 20% less normal force than the statics without lateral friction, the
// difference carried by circumferential static friction. Pins the indeterminacy the creep model
// removes (if this starts failing, Bullet's contact changed and s.3 needs a new look).
TEST(WheelCreep, AtRestRigidCoulombCarriesWeightInLateralFriction) {
  for (const int iterations : {30, 300}) {
    SCOPED_TRACE(testing::Message() << iterations << " iterations");
    const Statics s = rest_statics(physics::WheelLateral::coulomb, iterations);
    EXPECT_LT(std::min(s.measured_N[1] / s.oracle_N[1], s.measured_N[2] / s.oracle_N[2]), 0.8);
  }
}

// tests/integration/test_drive.cpp's TractionLimited cases (14 in, 30 deg, 0.2 and 0.3 m/s against
// the fitted flow, the robot file's friction 0.6): lost with rigid Coulomb (a lower wheel slips at
// about 0.14 m/s of the ramp), passed with creep -- the lower wheels' friction budget is no longer
// spent on the V stance's wedge. Pins the finding of docs/physics-findings.md s.3.1.
// On Bullet's solver and the meshed wall, where s.3.1 measured it.
TEST(WheelCreep, ThirtyDegreeClimbsLostWithCoulombPassWithCreep) {
  for (const double v : {0.2, 0.3}) {
    config::Scenario sc = config::default_scenario();
    sc.pipe.wall_model = config::WallModel::mesh;
    sc.sim.contact_solver = config::ContactSolver::bullet;
    sc.pipe.inclination_rad = 30.0 * M_PI / 180.0;
    sc.pipe.wheel_lateral.kind = physics::WheelLateral::creep;
    sc.sim.solver_iterations = 300;
    sc.goal.speed_mps = v;
    sc.goal.timeout_s = sc.start.settle_s + sc.goal.distance_m / v + 10.0;
    const sim::RunResult r = sim::run(sim::build_assets(sc));
    std::printf("[figures] 14 in, 30 deg, %.1f m/s, creep: %s after %.2f m, max |pitch| %.3f deg, max |yaw| %.3f deg, "
                "friction use %.2f / %.2f / %.2f\n",
                v, sim::to_string(r.outcome).c_str(), r.distance_m, r.max_abs_pitch_deg, r.max_abs_yaw_deg,
                r.mean_friction_use[0], r.mean_friction_use[1], r.mean_friction_use[2]);
    EXPECT_EQ(r.outcome, sim::Outcome::passed) << v << " m/s: " << r.outcome_detail;
    EXPECT_LE(r.max_abs_pitch_deg, 2.0);
    EXPECT_LE(r.max_abs_yaw_deg, 2.0);
    for (int i = 0; i < 3; ++i) EXPECT_LT(r.mean_friction_use[i], 0.9) << "wheel " << i + 1;
  }
}

// Issue 16's second figure at the default contact: in a still-water drive at 0.1 m/s the lower
// wheels' mean friction use (summary.json mean_friction_use) is at most 0.2. Compared against the
// rigid-Coulomb wedge's ~0.9 (docs/physics-findings.md s.3.1) and a V-block without lateral
// friction, which needs only the rolling resistance's traction.
TEST(WheelCreep, StillWaterDriveAtTheDefaultContactUsesLittleFriction) {
  config::Scenario sc = config::default_scenario();
  sc.flow.speed_fitted = false;
  sc.flow.speed_mps = 0.0;
  sc.goal.speed_mps = 0.1;
  sc.goal.distance_m = 1.0;
  sc.goal.timeout_s = sc.start.settle_s + 1.0 / 0.1 + 10.0;
  const sim::RunResult r = sim::run(sim::build_assets(sc));
  std::printf("[figures] still water, 0.1 m/s, default contact: %s, friction use %.3f / %.3f / %.3f\n",
              sim::to_string(r.outcome).c_str(), r.mean_friction_use[0], r.mean_friction_use[1],
              r.mean_friction_use[2]);
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_LE(r.mean_friction_use[1], 0.2);
  EXPECT_LE(r.mean_friction_use[2], 0.2);
}

TEST(WheelCreep, SameSeedSameTrajectoryAndTheResolvedFileReplaysIt) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.wheel_lateral.kind = physics::WheelLateral::creep;
  sc.goal.distance_m = 0.5;
  sc.goal.timeout_s = 10.0;
  const sim::Assets assets = sim::build_assets(sc);
  const std::string first = report::trajectory_csv(sim::run(assets));
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, report::trajectory_csv(sim::run(assets)));
  const std::string resolved = config::write_resolved_yaml(assets.scenario);
  EXPECT_EQ(resolved.find("wheel_lateral:"), std::string::npos);  // the default is not written
  const config::Scenario again = config::load_scenario_text(resolved, "resolved.yaml", ".");
  EXPECT_EQ(resolved, config::write_resolved_yaml(again));
  EXPECT_EQ(first, report::trajectory_csv(sim::run(sim::build_assets(again))));
  // And creep is not coulomb: the same scenario with rigid Coulomb sideways differs, and says so.
  sc.pipe.wheel_lateral.kind = physics::WheelLateral::coulomb;
  const sim::Assets coulomb = sim::build_assets(sc);
  EXPECT_NE(config::write_resolved_yaml(coulomb.scenario).find("wheel_lateral: coulomb"), std::string::npos);
  EXPECT_NE(first, report::trajectory_csv(sim::run(coulomb)));
}

}  // namespace
}  // namespace inpipe
