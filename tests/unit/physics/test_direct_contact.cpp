// The direct contact solve (StepSpec::contact.kind = direct, physics/direct_contact_solver.hpp) on
// the default robot in the meshed 14 in pipe, driven by the stabilizer at the physics level
// (sim/physics_drive.hpp), against things that are not that solver:
//   - the statics oracle of docs/physics-findings.md section 3.1: at rest in still water, with the
//     creep law, the wall forces in the cross-section follow from hand statics (the upper arm's
//     moment balance, then the cross-section's force balance with the weight and no lateral
//     friction), within 2 %;
//   - Bullet's own sequential-impulse solver with the same creep rows (WheelCreepSolver) run to
//     3000 iterations on the same scene: the same wheel forces and the same motion;
//   - a joint stop holding a folding moment on a clamped base: impulse = net moment x dt;
//   - its own stopping rule: every step of a settle and a drive converges to the stated
//     tolerance (the residual per step is printed), and in a still-water drive at 0.1 m/s the lower
//     wheels use at most 0.2 of their friction.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "inpipe/config/load.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/analytic_wall.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/physics_drive.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

using Eigen::Vector3d;

// The default scenario in still water, with pipe.wall_model: mesh stated (the default is now the
// analytic wall): the meshed wall is this file's subject, and the analytic wall is built from it
// below for the cases that compare the two.
const sim::Assets& still_water_assets() {
  static const sim::Assets assets = [] {
    config::Scenario sc = config::default_scenario();
    sc.pipe.wall_model = config::WallModel::mesh;
    sc.flow.speed_fitted = false;
    sc.flow.speed_mps = 0.0;
    return sim::build_assets(sc);
  }();
  return assets;
}

// The same wall with the analytic pipe wall for the wheels (built once).
std::shared_ptr<const physics::Wall> analytic_wall() {
  static const std::shared_ptr<const physics::Wall> wall =
      std::make_shared<const physics::Wall>(sim::analytic_wall_spec(still_water_assets()));
  return wall;
}

physics::StepSpec direct_creep(const sim::Assets& a) {
  physics::StepSpec step = sim::step_spec(a);
  step.contact.kind = physics::ContactSolverKind::direct;
  step.wheel_lateral.kind = physics::WheelLateral::creep;
  return step;
}

struct Rest {
  std::array<double, 3> normal_N{}, oracle_N{};
  double upper_torque_Nm = 0.0;
  physics::ContactSolveStats stats;
};

// The robot held at rest by the stabilizer for 3 s; forces averaged over the last 0.5 s and the
// oracle computed from the final pose, as tests/integration/test_wheel_creep.cpp does for the full
// loop: the upper arm's static moment balance about its pivot
//   N = M_s / (a cos b) - g (m_arm c / a + m_w) + tau (a sin b + r_w) / (r_w a cos b)
// (the mesh's crown is a vertex ridge: the reported force is along a facet, 1 / cos(pi / 64)
// larger), then the cross-section's force balance N_1 n_1 + N_2 n_2 + (0, -N) + m g = 0 with each
// lower wall force along the normal of the facet under its wheel centre. On the analytic wall the
// normals are radial (the upper one vertical, no facet factor).
Rest rest(const sim::Assets& a, const physics::StepSpec& step, bool analytic = false) {
  physics::PhysicsWorld world(a.multibody, analytic ? analytic_wall() : a.wall, step, sim::initial_state(a));
  sim::PhysicsDrive drive(a, 1e9, 0.0);
  Rest out;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    drive.actuate(k, world);
    world.step();
    if (k < 2500) continue;
    const auto c = world.read_wheel_contacts();
    for (int i = 0; i < 3; ++i) out.normal_N[i] += c[i].normal_force_N;
    out.upper_torque_Nm += drive.wheel_torques_Nm()[0];
    ++n;
  }
  for (double& v : out.normal_N) v /= n;
  out.upper_torque_Nm /= n;
  out.stats = world.read_contact_solve();

  const physics::RobotState x = world.read_state();
  const physics::MultibodySpec& m = a.multibody;
  const Eigen::Isometry3d X_PW = a.route.frame_at(a.route.nearest_s(x.X_WB.translation())).inverse();
  const double g = a.gravity_W.norm();
  const int N_around = a.scenario.pipe.segments_around;
  const double beta = x.beta_rad[0], lever = m.arm_length_m * std::cos(beta);
  const double upper_N = robot::spring_moment_Nm(a.spring, beta) / lever -
                         g * (m.arm_mass_kg * m.arm_com_from_pivot_m / m.arm_length_m + m.wheel_mass_kg) +
                         out.upper_torque_Nm * (m.arm_length_m * std::sin(beta) + m.wheel_radius_m) /
                             (m.wheel_radius_m * lever);
  out.oracle_N[0] = analytic ? upper_N : upper_N / std::cos(M_PI / N_around);
  const double dphi = 2.0 * M_PI / N_around;
  Eigen::Matrix2d A;
  for (int k = 0; k < 2; ++k) {
    const Vector3d c = X_PW * x.wheel_centre_W[k + 1];
    double phi = std::atan2(c.z(), c.y());
    if (phi < 0.0) phi += 2.0 * M_PI;
    const double mid = analytic ? phi : (std::floor(phi / dphi) + 0.5) * dphi;
    A.col(k) = -Eigen::Vector2d(std::cos(mid), std::sin(mid));
  }
  const double mass = m.base_mass_kg + 3.0 * (m.arm_mass_kg + m.wheel_mass_kg);
  const Vector3d w = mass * (X_PW.linear() * a.gravity_W);
  const Eigen::Vector2d lower = A.colPivHouseholderQr().solve(-Eigen::Vector2d(w.y() - upper_N, w.z()));
  out.oracle_N[1] = lower[0];
  out.oracle_N[2] = lower[1];
  return out;
}

TEST(DirectContact, AtRestTheNormalForcesAreTheFrictionlessLateralStatics) {
  const sim::Assets& a = still_water_assets();
  const Rest r = rest(a, direct_creep(a));
  std::printf("[figures] at rest, direct creep, meshed wall: normal forces %.4f / %.4f / %.4f N, statics %.4f / %.4f / "
              "%.4f N; %lld steps, %.2f Newton iterations per step, max residual %.2e N s\n",
              r.normal_N[0], r.normal_N[1], r.normal_N[2], r.oracle_N[0], r.oracle_N[1], r.oracle_N[2],
              static_cast<long long>(r.stats.steps), double(r.stats.total_iterations) / r.stats.steps,
              r.stats.max_residual_Ns);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.normal_N[i], r.oracle_N[i], 0.02 * r.oracle_N[i]) << "wheel " << i + 1;
  EXPECT_EQ(r.stats.steps_not_converged, 0);
}

TEST(DirectContact, AtRestOnTheAnalyticWallTheNormalForcesAreTheStatics) {
  const sim::Assets& a = still_water_assets();
  const Rest r = rest(a, direct_creep(a), true);
  std::printf("[figures] at rest, direct creep, analytic wall: normal forces %.4f / %.4f / %.4f N, statics %.4f / %.4f / "
              "%.4f N; %lld steps, %.2f Newton iterations per step, max residual %.2e N s\n",
              r.normal_N[0], r.normal_N[1], r.normal_N[2], r.oracle_N[0], r.oracle_N[1], r.oracle_N[2],
              static_cast<long long>(r.stats.steps), double(r.stats.total_iterations) / r.stats.steps,
              r.stats.max_residual_Ns);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.normal_N[i], r.oracle_N[i], 0.02 * r.oracle_N[i]) << "wheel " << i + 1;
  EXPECT_EQ(r.stats.steps_not_converged, 0);
}

// In a world with the analytic wall the wheels touch it (chunk index = the number of chunks,
// triangle = the piece) and not the meshed pipe wall, at the wheel's radius from its centre (the
// contact is the step's, the centre read after the step has moved it by nanometres); the hull stays
// off both.
TEST(DirectContact, TheWheelsTouchTheAnalyticWallOnly) {
  const sim::Assets& a = still_water_assets();
  const physics::WallSpec spec = sim::analytic_wall_spec(a);
  physics::PhysicsWorld world(a.multibody, analytic_wall(), direct_creep(a), sim::analytic_initial_state(a));
  sim::PhysicsDrive drive(a, 1e9, 0.0);
  for (int k = 0; k < 200; ++k) {
    drive.actuate(k, world);
    world.step();
  }
  const auto points = world.read_contact_points();
  const physics::RobotState x = world.read_state();
  std::array<int, 3> per_wheel{};
  for (const physics::ContactPoint& c : points) {
    ASSERT_GE(c.collider, 0) << "the hull touches the wall";
    EXPECT_EQ(c.chunk, static_cast<int>(spec.chunks.size()));
    EXPECT_EQ(c.triangle, 0);  // the default network: one straight
    EXPECT_NEAR((c.point_on_wall_W - x.wheel_centre_W[c.collider]).norm(), a.multibody.wheel_radius_m + c.distance_m, 1e-9);
    ++per_wheel[c.collider];
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(per_wheel[i], 1) << "wheel " << i + 1;
}

// With the analytic wall nothing collides with the meshed pipe wall and its chunks stay out of the
// world, but ray_cast still meets them: the same rays hit the same points as in a world on the
// meshed wall alone (to rounding: Bullet's world query and its single-object query round the hit
// fraction differently).
TEST(DirectContact, TheMeshedPipeWallStillAnswersRaysOnTheAnalyticPath) {
  const sim::Assets& a = still_water_assets();
  const physics::InitialState init = sim::analytic_initial_state(a);
  physics::PhysicsWorld analytic(a.multibody, analytic_wall(), direct_creep(a), init);
  physics::PhysicsWorld meshed(a.multibody, a.wall, sim::step_spec(a), init);
  // A point on the pipe's axis 1.5 m ahead of the robot, rays out to 1 m in 12 directions.
  const Vector3d x = init.X_WB.linear().col(0);
  const Vector3d o = init.X_WB.translation() + 1.5 * x;
  int hits = 0;
  for (int k = 0; k < 12; ++k) {
    const double phi = 2.0 * M_PI * (k + 0.3) / 12.0;
    const Vector3d dir = std::cos(phi) * init.X_WB.linear().col(1) + std::sin(phi) * init.X_WB.linear().col(2);
    const auto h_analytic = analytic.ray_cast(o, o + dir);
    const auto h_meshed = meshed.ray_cast(o, o + dir);
    ASSERT_TRUE(h_meshed.has_value()) << "direction " << k;
    ASSERT_TRUE(h_analytic.has_value()) << "direction " << k;
    EXPECT_LT((*h_analytic - *h_meshed).norm(), 1e-12) << "direction " << k;
    ++hits;
  }
  EXPECT_EQ(hits, 12);
}

// Rigid Coulomb at rest is statically indeterminate (the V stance's wedge): the direct solve with a
// rigid lateral row does not meet the statics, so the oracle above can tell the two laws apart.
TEST(DirectContact, AtRestRigidCoulombDoesNotMeetTheStatics) {
  const sim::Assets& a = still_water_assets();
  physics::StepSpec step = direct_creep(a);
  step.wheel_lateral.kind = physics::WheelLateral::coulomb;
  const Rest r = rest(a, step);
  std::printf("[figures] at rest, direct coulomb: normal forces %.3f / %.3f / %.3f N (statics %.3f / %.3f / %.3f); %lld "
              "of %lld steps not converged, max residual %.2e N s\n",
              r.normal_N[0], r.normal_N[1], r.normal_N[2], r.oracle_N[0], r.oracle_N[1], r.oracle_N[2],
              static_cast<long long>(r.stats.steps_not_converged), static_cast<long long>(r.stats.steps),
              r.stats.max_residual_Ns);
  EXPECT_GT(std::max(std::abs(r.normal_N[1] / r.oracle_N[1] - 1.0), std::abs(r.normal_N[2] / r.oracle_N[2] - 1.0)), 0.1);
}

// Settle 1 s, then drive at 0.1 m/s in still water for 4 s: every step converges; the residual of
// each step is recorded and its largest value printed with the iteration counts. The lower wheels'
// mean friction use while driving (|friction| / (mu N), mu = wheel x wall friction), the issue's
// figure for the V stance, is at most 0.2 (issue 16; docs/physics-findings.md section 3.1 has
// rigid Coulomb's).
TEST(DirectContact, EveryStepConvergesWhileSettlingAndDriving) {
  const sim::Assets& a = still_water_assets();
  const physics::StepSpec step = direct_creep(a);
  physics::PhysicsWorld world(a.multibody, a.wall, step, sim::initial_state(a));
  sim::PhysicsDrive drive(a, 1.0, 0.1);
  const double tol = step.contact.settings.tolerance_Ns;
  const double mu = a.scenario.robot.wheel_friction * a.scenario.pipe.wall_friction;
  std::array<int, 8> histogram{};  // Newton iterations per step: 0, 1, ..., 6, >= 7
  double worst = 0.0, use_sum = 0.0;
  int use_n = 0, max_rows = 0;
  for (int k = 0; k < 5000; ++k) {
    drive.actuate(k, world);
    world.step();
    const physics::ContactSolveStats s = world.read_contact_solve();
    ASSERT_TRUE(s.converged) << "step " << k << ": residual " << s.residual_Ns << " N s after " << s.iterations;
    worst = std::max(worst, s.residual_Ns);
    ++histogram[std::min(s.iterations, 7)];
    max_rows = std::max(max_rows, s.contact_rows + s.stop_rows);
    if (k >= 3000) {
      const auto c = world.read_wheel_contacts();
      for (int i = 1; i < 3; ++i) {
        ASSERT_TRUE(c[i].in_contact());
        use_sum += c[i].friction_force_N / (mu * c[i].normal_force_N);
        ++use_n;
      }
    }
  }
  const double use = use_sum / use_n;
  std::printf("[figures] settle 1 s + drive 0.1 m/s, still water, direct creep: every step converged, worst residual "
              "%.2e N s (tolerance %.0e), at most %d rows; Newton iterations per step 0:%d 1:%d 2:%d 3:%d 4:%d 5:%d 6:%d "
              ">=7:%d; lower wheels' mean friction use %.3f; speed %.4f m/s\n",
              worst, tol, max_rows, histogram[0], histogram[1], histogram[2], histogram[3], histogram[4], histogram[5],
              histogram[6], histogram[7], use,
              world.read_state().v_WB_W.dot(a.route.frame_at(0.0).linear().col(0)));
  EXPECT_LE(worst, tol);
  EXPECT_LE(use, 0.2);
  EXPECT_NEAR(world.read_state().v_WB_W.x(), 0.1, 0.01);
}

// The same scene stepped by Bullet's sequential impulses with the same creep rows
// (WheelCreepSolver), 3000 iterations per step: where Bullet's solver converges, the two agree. On
// the analytic wall (one contact point per wheel; on the mesh a wheel on a facet ridge has two
// nearly parallel rolling rows, a mode Gauss-Seidel converges on only very slowly), from
// the V stance placed on it (no landing impact: a contact that slides has each solver's own force
// direction -- Bullet clips the rows' unclipped impulses radially, the direct solve puts the force
// against the slip -- and the two runs would part). 400 steps: 0.1 s at rest, then the drive's
// ramp. Every wheel's normal and friction force within 0.1 % (+ 0.1 mN), the base's position
// within 1 um.
TEST(DirectContact, AgreesWithBulletsSolverRunToConvergence) {
  const sim::Assets& a = still_water_assets();
  physics::StepSpec bullet = sim::step_spec(a);
  bullet.wheel_lateral.kind = physics::WheelLateral::creep;
  bullet.solver_iterations = 3000;
  const physics::InitialState init = sim::analytic_initial_state(a);
  physics::PhysicsWorld reference(a.multibody, analytic_wall(), bullet, init);
  physics::PhysicsWorld direct(a.multibody, analytic_wall(), direct_creep(a), init);
  sim::PhysicsDrive drive_ref(a, 0.1, 0.1), drive_direct(a, 0.1, 0.1);
  double worst_force = 0.0, worst_pos = 0.0;
  for (int k = 0; k < 400; ++k) {
    drive_ref.actuate(k, reference);
    drive_direct.actuate(k, direct);
    reference.step();
    direct.step();
    const auto cr = reference.read_wheel_contacts(), cd = direct.read_wheel_contacts();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(cd[i].normal_force_N, cr[i].normal_force_N, 1e-3 * cr[i].normal_force_N + 1e-4)
          << "step " << k << " wheel " << i + 1;
      EXPECT_NEAR(cd[i].friction_force_N, cr[i].friction_force_N, 1e-3 * cr[i].friction_force_N + 1e-4)
          << "step " << k << " wheel " << i + 1;
      worst_force = std::max({worst_force, std::abs(cd[i].normal_force_N - cr[i].normal_force_N),
                              std::abs(cd[i].friction_force_N - cr[i].friction_force_N)});
    }
    worst_pos = std::max(worst_pos, (reference.read_state().X_WB.translation() - direct.read_state().X_WB.translation()).norm());
  }
  std::printf("[figures] direct vs Bullet at 3000 iterations (creep, analytic wall), 400 steps: worst wheel "
              "force difference %.2e N, worst base position difference %.2e m\n",
              worst_force, worst_pos);
  EXPECT_LT(worst_pos, 1e-6);
}

// Same inputs, same result: two worlds on the direct solve and the analytic wall, driven alike,
// end in the same state bit for bit (the warm-start cache, the merge of duplicate points and the
// Newton iterations depend on nothing else).
TEST(DirectContact, SameInputsGiveTheSameStateBitForBit) {
  const sim::Assets& a = still_water_assets();
  std::array<physics::RobotState, 2> end;
  for (int w = 0; w < 2; ++w) {
    physics::PhysicsWorld world(a.multibody, analytic_wall(), direct_creep(a), sim::analytic_initial_state(a));
    sim::PhysicsDrive drive(a, 0.2, 0.2);
    for (int k = 0; k < 1500; ++k) {
      drive.actuate(k, world);
      world.step();
    }
    end[w] = world.read_state();
  }
  EXPECT_TRUE(end[0].X_WB.matrix() == end[1].X_WB.matrix());
  EXPECT_TRUE(end[0].v_WB_W == end[1].v_WB_W);
  EXPECT_TRUE(end[0].w_WB_W == end[1].w_WB_W);
  EXPECT_EQ(end[0].beta_rad, end[1].beta_rad);
  EXPECT_EQ(end[0].wheel_rate_rad_s, end[1].wheel_rate_rad_s);
  EXPECT_GT(end[0].X_WB.translation().x() - sim::analytic_initial_state(a).X_WB.translation().x(), 0.1);
}

// A non-finite state (here a NaN force on the base, with the wheels on the wall and the creep law,
// whose lateral compliance then comes from a NaN velocity) is not solved and not thrown on: the
// step applies no impulse and is counted non-finite, and the world says its state is not finite (the
// run's monitor turns that into a physics fault). Stepping on stays quiet.
TEST(DirectContact, ANonFiniteStateIsCountedNotThrown) {
  const sim::Assets& a = still_water_assets();
  for (const bool analytic : {false, true}) {
    SCOPED_TRACE(analytic ? "analytic wall" : "meshed wall");
    physics::PhysicsWorld world(a.multibody, analytic ? analytic_wall() : a.wall, direct_creep(a),
                                analytic ? sim::analytic_initial_state(a) : sim::initial_state(a));
    sim::PhysicsDrive drive(a, 1e9, 0.0);
    for (int k = 0; k < 50; ++k) {
      drive.actuate(k, world);
      world.step();
    }
    ASSERT_TRUE(world.state_is_finite());
    ASSERT_EQ(world.read_contact_solve().steps_non_finite, 0);
    ASSERT_FALSE(world.read_contact_points().empty());
    world.add_base_force_W(Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_NO_THROW(world.step());
    EXPECT_FALSE(world.state_is_finite());
    EXPECT_GE(world.read_contact_solve().steps_non_finite, 1);
    for (int k = 0; k < 3; ++k) EXPECT_NO_THROW(world.step());
    EXPECT_FALSE(world.state_is_finite());
  }
}

// A clamped base, every arm on the wall, arm 1 (the upper one, its plane vertical) folded onto its
// stop by 1 N m: the stop's row holds the net folding moment, impulse = net x dt, with
//   net = 1 N m - M_s(beta_min) + g (m_arm c + m_w a) cos(beta_min)
// (the spring opens the arm; the weight of arm and wheel, lever c cos(beta) and a cos(beta)
// horizontally from the pivot, folds it); the other arms' stops make no row.
TEST(DirectContact, AJointStopHoldsTheFoldingMoment) {
  const sim::Assets& a = still_water_assets();
  physics::MultibodySpec spec = a.multibody;
  spec.fixed_base = true;
  physics::PhysicsWorld world(spec, a.wall, direct_creep(a), sim::initial_state(a));
  const double damping = a.scenario.robot.arm_damping_Nm_s_per_rad;
  for (int k = 0; k < 600; ++k) {
    const physics::RobotState x = world.read_state();
    for (int i = 0; i < 3; ++i)
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, x.beta_rad[i]) - damping * x.beta_rate_rad_s[i] -
                                  (i == 0 && k >= 300 ? 1.0 : 0.0));
    world.step();
    if (k == 299) {
      for (const double l : world.read_arm_limit_impulses()) EXPECT_EQ(l, 0.0);
    }
  }
  EXPECT_NEAR(world.read_state().beta_rad[0], spec.beta_min_rad, 1e-3);
  const auto limits = world.read_arm_limit_impulses();
  const double weight_Nm = a.gravity_W.norm() * (spec.arm_mass_kg * spec.arm_com_from_pivot_m + spec.wheel_mass_kg * spec.arm_length_m) *
                           std::cos(spec.beta_min_rad);
  const double net_Nm = 1.0 - robot::spring_moment_Nm(a.spring, spec.beta_min_rad) + weight_Nm;
  std::printf("[figures] stop of arm 1: %.6f N m held, statics %.6f N m (spring %.6f, weight %.6f), beta %.6f rad "
              "(stop %.6f)\n",
              limits[0] / world.dt_s(), net_Nm, robot::spring_moment_Nm(a.spring, spec.beta_min_rad), weight_Nm,
              world.read_state().beta_rad[0], spec.beta_min_rad);
  EXPECT_NEAR(limits[0] / world.dt_s(), net_Nm, 1e-3 * net_Nm) << limits[0];
  EXPECT_EQ(limits[1], 0.0);
  EXPECT_EQ(limits[2], 0.0);
  EXPECT_EQ(world.read_contact_solve().steps_not_converged, 0);
}

}  // namespace
}  // namespace inpipe
