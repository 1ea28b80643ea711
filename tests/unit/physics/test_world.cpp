// The Bullet wrapper (physics::PhysicsWorld) against mechanics worked by hand, never against
// another run of the simulation:
//   - free fall: semi-implicit Euler, v_n = v_0 + g n dt, p_n = p_0 + v_0 n dt + g dt^2 n(n+1)/2,
//     exactly (to rounding), for any gravity vector; catches Bullet's hidden damping and a gravity
//     that does not reach the world;
//   - the multibody's geometry: wheel centres and pivots from the arm kinematics of the robot file;
//   - joint torques: the 2-DoF arm + wheel dynamics on a clamped base (and coasting at constant
//     rates), conservation of the linear and angular momentum of a free-floating robot under
//     internal torques (first-order convergence in dt); the CoM under a base force, F / m;
//   - stepping: one Bullet step per call;
//   - the upper wheel's press force in the meshed 14 in pipe against the static moment balance of
//     its arm (and, reported, the paper's eq. 4).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/sim/stance.hpp"

namespace inpipe {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// The default scenario's assets (14 in pipe, arm module 14in), built once for the whole binary.
const sim::Assets& default_assets() {
  static const sim::Assets assets = sim::build_assets(config::default_scenario());
  return assets;
}

// The earlier default contact, stated: the meshed wall, Bullet's solver with 30 iterations and the
// rigid-Coulomb lateral law (for the tests about the 64-gon mesh's facets).
const sim::Assets& mesh_coulomb_assets() {
  static const sim::Assets assets = [] {
    config::Scenario sc = config::default_scenario();
    sc.pipe.wall_model = config::WallModel::mesh;
    sc.pipe.wheel_lateral = physics::WheelLateralModel{physics::WheelLateral::coulomb};
    sc.sim.contact_solver = config::ContactSolver::bullet;
    sc.sim.solver_iterations = 30;
    return sim::build_assets(sc);
  }();
  return assets;
}

std::shared_ptr<const physics::Wall> empty_wall() {
  return std::make_shared<const physics::Wall>(physics::WallSpec{});
}

// robots/smartcrawler.yaml, by hand (m, kg): arm a = 82 mm, arm mass 0.05 kg with its CoM 60 mm
// from the pivot, wheel r_w = 52 mm and 0.03 kg, pivots 55 mm ahead of the body centre and, for
// the 14in module, 80 mm from the robot's axis; arms at mu_i = 0, 120, 240 deg.
constexpr double kArm_m = 0.082;
constexpr double kArmMass_kg = 0.05;
constexpr double kArmCom_m = 0.060;
constexpr double kWheelRadius_m = 0.052;
constexpr double kWheelMass_kg = 0.03;
constexpr double kPivotAxial_m = 0.055;
constexpr double kPivotRadius_m = 0.080;

Vector3d radial_B(int i) {
  const double mu = 2.0 * kPi / 3.0 * i;
  return Vector3d(0.0, std::cos(mu), std::sin(mu));
}
Vector3d hand_pivot_B(int i) { return Vector3d(kPivotAxial_m, 0.0, 0.0) + kPivotRadius_m * radial_B(i); }
// Trailing arm: at beta = 0 along -x, rising toward +u_i.
Vector3d hand_wheel_centre_B(int i, double beta) {
  return hand_pivot_B(i) + kArm_m * (Vector3d(-std::cos(beta), 0.0, 0.0) + std::sin(beta) * radial_B(i));
}

Eigen::Isometry3d pose(double angle, const Vector3d& axis, const Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// The robot's centre of mass in W from its observed state: base CoM (the body centre, by
// symmetry), arm CoMs at kArmCom_m along pivot -> wheel centre, wheel CoMs at the wheel centres.
Vector3d centre_of_mass_W(const physics::MultibodySpec& s, const physics::RobotState& x) {
  Vector3d sum = s.base_mass_kg * x.X_WB.translation();
  for (int i = 0; i < 3; ++i) {
    const Vector3d dir = (x.wheel_centre_W[i] - x.arm_pivot_W[i]) / s.arm_length_m;
    sum += s.arm_mass_kg * (x.arm_pivot_W[i] + s.arm_com_from_pivot_m * dir);
    sum += s.wheel_mass_kg * x.wheel_centre_W[i];
  }
  return sum / (s.base_mass_kg + 3.0 * (s.arm_mass_kg + s.wheel_mass_kg));
}

// ------------------------------------------------------------------------------------------------
// The spec derived from the robot file carries the robot file's numbers (so that the hand formulas
// below describe the multibody that is actually built).
TEST(PhysicsSpec, DefaultMultibodyCarriesTheRobotFilesGeometry) {
  const physics::MultibodySpec& s = default_assets().multibody;
  EXPECT_EQ(default_assets().arm_module.name, "14in");
  EXPECT_FALSE(s.fixed_base);
  EXPECT_DOUBLE_EQ(s.arm_length_m, kArm_m);
  EXPECT_DOUBLE_EQ(s.arm_mass_kg, kArmMass_kg);
  EXPECT_DOUBLE_EQ(s.arm_com_from_pivot_m, kArmCom_m);
  EXPECT_DOUBLE_EQ(s.wheel_radius_m, kWheelRadius_m);
  EXPECT_DOUBLE_EQ(s.wheel_mass_kg, kWheelMass_kg);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.arms[i].mu_rad, 2.0 * kPi / 3.0 * i, 1e-15);
    EXPECT_LT((s.arms[i].pivot_B - hand_pivot_B(i)).norm(), 1e-15) << "arm " << i;
  }
  // Wheel as a disc: axle inertia m r^2 / 2 = 0.03 x 0.052^2 / 2 = 4.056e-5 kg m^2.
  EXPECT_NEAR(s.wheel_inertia_kgm2.z(), 4.056e-5, 1e-12);
  // Arm as a thin rod about its CoM: m a^2 / 12 = 0.05 x 0.082^2 / 12 = 2.80167e-5 kg m^2.
  EXPECT_NEAR(s.arm_inertia_kgm2.z(), 0.05 * 0.082 * 0.082 / 12.0, 1e-15);
}

// ------------------------------------------------------------------------------------------------
// (a) Free fall. With nothing to touch, every part of the robot accelerates at g and no joint
// moves. Bullet's multibody integrator is semi-implicit Euler: v_{k+1} = v_k + g dt, then
// p_{k+1} = p_k + v_{k+1} dt, hence after n steps
//   v_n = v_0 + g n dt,   p_n = p_0 + v_0 n dt + g dt^2 n (n + 1) / 2.
// (The exact parabola g (n dt)^2 / 2 differs by g dt^2 n / 2 = 0.98 mm at n = 200, dt = 1 ms.)
// Bullet's default multibody damping (0.04 linear + quadratic) would change v_n by about 1%
// here; the tolerance is rounding.
TEST(PhysicsFreeFall, BaseVelocityAndPositionFollowSemiImplicitEulerExactly) {
  const physics::MultibodySpec& spec = default_assets().multibody;
  struct Case {
    Vector3d g;
    double dt;
  };
  const Case cases[] = {{Vector3d(0.0, -9.81, 0.0), 0.001},
                        {Vector3d(1.7, -8.9, -3.2), 0.001},
                        {Vector3d(-4.0, 2.5, 6.0), 0.0025}};
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << "g = " << c.g.transpose() << ", dt = " << c.dt);
    physics::StepSpec step;
    step.dt_s = c.dt;
    step.gravity_W = c.g;
    physics::InitialState init;
    init.X_WB = pose(0.4, Vector3d(0.3, -1.0, 0.5), Vector3d(0.2, 1.0, -0.3));
    init.beta_rad = {0.6, 0.9, 1.2};
    init.v_WB_W = Vector3d(0.3, 0.1, -0.2);
    physics::PhysicsWorld world(spec, empty_wall(), step, init);
    const int n = 200;
    for (int k = 0; k < n; ++k) world.step();
    const physics::RobotState x = world.read_state();
    const Vector3d v_expected = init.v_WB_W + c.g * (n * c.dt);
    const Vector3d p_expected = init.X_WB.translation() + init.v_WB_W * (n * c.dt) +
                                c.g * (c.dt * c.dt * n * (n + 1) / 2.0);
    EXPECT_LT((x.v_WB_W - v_expected).norm(), 1e-12) << "v = " << x.v_WB_W.transpose();
    EXPECT_LT((x.X_WB.translation() - p_expected).norm(), 1e-12)
        << "p = " << x.X_WB.translation().transpose() << ", expected " << p_expected.transpose();
    EXPECT_LT(x.w_WB_W.norm(), 1e-12);
    EXPECT_LT((x.X_WB.linear() - init.X_WB.linear()).norm(), 1e-12);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(x.beta_rad[i], init.beta_rad[i], 1e-12) << "arm " << i;
      EXPECT_NEAR(x.beta_rate_rad_s[i], 0.0, 1e-12) << "arm " << i;
      EXPECT_NEAR(x.wheel_rate_rad_s[i], 0.0, 1e-12) << "wheel " << i;
      // Every wheel falls with the base: its centre keeps its offset from the base.
      const Vector3d offset = x.wheel_centre_W[i] - x.X_WB.translation();
      const Vector3d offset0 = init.X_WB.linear() * (hand_wheel_centre_B(i, init.beta_rad[i]));
      EXPECT_LT((offset - offset0).norm(), 1e-12) << "wheel " << i;
    }
  }
}

// The same without gravity: nothing accelerates (a gravity that is not zeroed elsewhere, or
// damping, would show). Uniform motion p_n = p_0 + v_0 n dt.
TEST(PhysicsFreeFall, ZeroGravityMeansUniformMotion) {
  physics::StepSpec step;
  step.gravity_W = Vector3d::Zero();
  physics::InitialState init;
  init.beta_rad = {0.7, 0.7, 0.7};
  init.v_WB_W = Vector3d(1.5, -0.5, 0.25);
  physics::PhysicsWorld world(default_assets().multibody, empty_wall(), step, init);
  for (int k = 0; k < 500; ++k) world.step();
  const physics::RobotState x = world.read_state();
  EXPECT_LT((x.v_WB_W - init.v_WB_W).norm(), 1e-13);
  EXPECT_LT((x.X_WB.translation() - init.v_WB_W * (500 * step.dt_s)).norm(), 1e-12);
}

// ------------------------------------------------------------------------------------------------
// (b) Geometry: after construction the wheel centres and pivots are where the arm kinematics put
// them, X_WB (O_i + a(-cos beta, 0, 0) + a sin(beta) u_i), u_i = (0, cos mu_i, sin mu_i), for
// arm angles across the range (both stops included) and a rotated, translated base.
TEST(PhysicsGeometry, WheelCentresMatchTheArmKinematics) {
  const physics::MultibodySpec& spec = default_assets().multibody;
  const double lo = spec.beta_min_rad, hi = spec.beta_max_rad;
  const std::array<double, 3> betas[] = {{lo, 0.5 * (lo + hi), hi}, {0.6, 1.0, 1.3}, {hi, lo, 0.9}};
  const Eigen::Isometry3d poses[] = {Eigen::Isometry3d::Identity(),
                                     pose(kPi / 2, Vector3d(1, 0, 0), Vector3d(0.0, 0.0, 0.0)),
                                     pose(0.9, Vector3d(1, 2, 3), Vector3d(0.3, -0.2, 1.5)),
                                     pose(-2.5, Vector3d(-0.2, 1, 0.4), Vector3d(-4.0, 0.7, 0.05))};
  for (const auto& X_WB : poses) {
    for (const auto& beta : betas) {
      physics::InitialState init;
      init.X_WB = X_WB;
      init.beta_rad = beta;
      physics::PhysicsWorld world(spec, empty_wall(), physics::StepSpec{}, init);
      const physics::RobotState x = world.read_state();
      EXPECT_LT((x.X_WB.translation() - X_WB.translation()).norm(), 1e-14);
      EXPECT_LT((x.X_WB.linear() - X_WB.linear()).norm(), 1e-14);
      for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(testing::Message() << "arm " << i << ", beta " << beta[i]);
        EXPECT_NEAR(x.beta_rad[i], beta[i], 1e-15);
        const Vector3d expected = X_WB * hand_wheel_centre_B(i, beta[i]);
        EXPECT_LT((x.wheel_centre_W[i] - expected).norm(), 1e-13)
            << "Bullet " << x.wheel_centre_W[i].transpose() << ", hand " << expected.transpose();
        EXPECT_LT((x.arm_pivot_W[i] - X_WB * hand_pivot_B(i)).norm(), 1e-13);
        // The stance module's body-frame formula agrees with the hand one.
        EXPECT_LT((sim::wheel_centre_B(default_assets().stance_geometry, i, beta[i]) -
                   hand_wheel_centre_B(i, beta[i])).norm(), 1e-15);
      }
    }
  }
}

// Numbers for one configuration, worked by hand: identity pose, arm 0 (mu = 0) at beta = 30 deg:
//   O_0 = (55, 80, 0) mm; wheel = O_0 + 82 (-cos 30, sin 30, 0) = (55 - 71.014083, 80 + 41, 0)
//       = (-16.0140831, 121, 0) mm.
// Arm 1 (mu = 120 deg) at beta = 60 deg: u_1 = (0, -1/2, sqrt(3)/2), reach 80 + 82 sin 60 =
//   151.014083 mm -> (55 - 41, -75.5070416, 130.7820323) mm.
TEST(PhysicsGeometry, HandWorkedWheelCentres) {
  physics::InitialState init;
  init.beta_rad = {30.0 * kPi / 180.0, 60.0 * kPi / 180.0, 45.0 * kPi / 180.0};
  physics::PhysicsWorld world(default_assets().multibody, empty_wall(), physics::StepSpec{}, init);
  const physics::RobotState x = world.read_state();
  EXPECT_LT((x.wheel_centre_W[0] - Vector3d(-0.0160140831, 0.121, 0.0)).norm(), 1e-9);
  EXPECT_LT((x.wheel_centre_W[1] - Vector3d(0.014, -0.0755070416, 0.1307820323)).norm(), 1e-9);
}

// ------------------------------------------------------------------------------------------------
// (c) Joint torques. Clamped base, zero gravity, no wall: arm i and its wheel form a planar 2-DoF
// chain about parallel axes (arm joint about -w_i, wheel joint about +w_i), independent of beta.
//   I_p = I_arm,zz + m_arm c^2 + m_w a^2   (arm about its pivot, wheel as a point at the tip)
//       = 2.80167e-5 + 0.05 x 0.06^2 + 0.03 x 0.082^2 = 2.80167e-5 + 1.8e-4 + 2.0172e-4
//       = 4.097367e-4 kg m^2,
//   I_w = m_w r_w^2 / 2 = 4.056e-5 kg m^2 (wheel about its axle).
// The wheel's absolute spin about +w_i is q_w - beta', so
//   T = 1/2 I_p beta'^2 + 1/2 I_w (q_w' - beta')^2,  M = [[I_p + I_w, -I_w], [-I_w, I_w]],
//   M^-1 = [[1/I_p, 1/I_p], [1/I_p, 1/I_p + 1/I_w]].
// A wheel torque tau (generalized force (0, tau)) gives beta'' = tau/I_p and
// q_w'' = tau (1/I_p + 1/I_w); an arm torque tau_a ((tau_a, 0)) gives beta'' = q_w'' = tau_a/I_p
// (the wheel keeps its absolute orientation). One step from rest: rates = accelerations x dt.
TEST(PhysicsTorque, ClampedBaseArmAndWheelRatesAfterOneStep) {
  physics::MultibodySpec spec = default_assets().multibody;
  spec.fixed_base = true;
  const double I_p = spec.arm_inertia_kgm2.z() + spec.arm_mass_kg * std::pow(spec.arm_com_from_pivot_m, 2) +
                     spec.wheel_mass_kg * spec.arm_length_m * spec.arm_length_m;
  const double I_w = spec.wheel_inertia_kgm2.z();
  EXPECT_NEAR(I_p, 4.097367e-4, 1e-9);
  EXPECT_NEAR(I_w, 4.056e-5, 1e-12);
  physics::StepSpec step;
  step.gravity_W = Vector3d::Zero();
  physics::InitialState init;
  init.X_WB = pose(0.8, Vector3d(1, -1, 2), Vector3d(0.1, 0.2, 0.3));
  init.beta_rad = {0.7, 0.9, 1.1};
  const double tau = 0.02, tau_a = -0.03;
  physics::PhysicsWorld world(spec, empty_wall(), step, init);
  world.add_wheel_torque(0, tau);   // wheel on arm 0
  world.add_arm_torque(1, tau_a);   // arm 1
  world.step();
  const physics::RobotState x = world.read_state();
  const double dt = step.dt_s;
  // Arm 0 / wheel 0: 0.02 x 1e-3 / 4.097367e-4 = 0.0488118 rad/s and
  // 0.02 x 1e-3 x (2440.59 + 24654.8) = 0.541908 rad/s.
  EXPECT_NEAR(x.beta_rate_rad_s[0], dt * tau / I_p, 1e-12);
  EXPECT_NEAR(x.wheel_rate_rad_s[0], dt * tau * (1.0 / I_p + 1.0 / I_w), 1e-12);
  EXPECT_NEAR(x.beta_rate_rad_s[0], 0.0488118, 1e-6);
  EXPECT_NEAR(x.wheel_rate_rad_s[0], 0.541908, 1e-5);
  // Arm 1 / wheel 1: -0.03 x 1e-3 / 4.097367e-4 = -0.0732178 rad/s for both.
  EXPECT_NEAR(x.beta_rate_rad_s[1], dt * tau_a / I_p, 1e-12);
  EXPECT_NEAR(x.wheel_rate_rad_s[1], dt * tau_a / I_p, 1e-12);
  // Arm 2 untouched; the base is clamped.
  EXPECT_NEAR(x.beta_rate_rad_s[2], 0.0, 1e-15);
  EXPECT_NEAR(x.wheel_rate_rad_s[2], 0.0, 1e-15);
  EXPECT_LT(x.v_WB_W.norm(), 1e-15);
  EXPECT_LT(x.w_WB_W.norm(), 1e-15);
  // Semi-implicit position update: beta_1 = beta_0 + beta' dt.
  EXPECT_NEAR(x.beta_rad[0], init.beta_rad[0] + dt * dt * tau / I_p, 1e-14);
  // Coasting: M does not depend on beta, so without torques the rates stay constant (no hidden
  // joint or angular damping); 100 steps move the arms by < 0.01 rad, far from their stops.
  for (int k = 0; k < 100; ++k) world.step();
  const physics::RobotState y = world.read_state();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(y.beta_rate_rad_s[i], x.beta_rate_rad_s[i], 1e-13) << "arm " << i;
    EXPECT_NEAR(y.wheel_rate_rad_s[i], x.wheel_rate_rad_s[i], 1e-13) << "wheel " << i;
    EXPECT_NEAR(y.beta_rad[i], x.beta_rad[i] + 100 * dt * x.beta_rate_rad_s[i], 1e-13) << "arm " << i;
  }
}

// A free-floating robot in zero gravity: joint torques are internal, so the total linear and
// angular momentum stay zero. Both are computed here from the observed state by rigid-body
// kinematics (link velocities from the base twist and the joint rates about the documented axes:
// arm joint about -w_i, wheel joint about +w_i, w_i = x cross u_i) and the spec's masses and
// inertias. The integrator is semi-implicit Euler, so the momentum is conserved to first order in
// dt: after one step from rest the error is O(dt^3) (J(q_0) a_0 = 0 exactly), and over 0.1 s it
// must halve with dt. A missing reaction torque would leave tau t = 2e-3 N m s, 20% of the
// angular momentum scale, however small dt.
struct Momentum {
  Vector3d P = Vector3d::Zero(), L = Vector3d::Zero(), com = Vector3d::Zero();
  double P_scale = 0.0, L_scale = 0.0;  // sum of the bodies' |m v| and |I w| + |m r x v|
};

Momentum momentum(const physics::MultibodySpec& s, const physics::RobotState& x) {
  struct Body {
    double m;
    Vector3d r, v, w;
    Eigen::Matrix3d I;
  };
  std::vector<Body> bodies;
  const Eigen::Matrix3d R = x.X_WB.linear();
  const Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  bodies.push_back({s.base_mass_kg, x.X_WB.translation(), x.v_WB_W, x.w_WB_W,
                    R * s.base_inertia_kgm2.asDiagonal() * R.transpose()});
  for (int i = 0; i < 3; ++i) {
    const double mu = s.arms[i].mu_rad;
    const Vector3d w = R * Vector3d(0.0, -std::sin(mu), std::cos(mu));  // x cross u_i
    const Vector3d d = (x.wheel_centre_W[i] - x.arm_pivot_W[i]) / s.arm_length_m;
    const Vector3d arm_com = x.arm_pivot_W[i] + s.arm_com_from_pivot_m * d;
    const Vector3d w_arm = x.w_WB_W - x.beta_rate_rad_s[i] * w;
    const Vector3d w_wheel = w_arm + x.wheel_rate_rad_s[i] * w;
    const Vector3d v_pivot = x.v_WB_W + x.w_WB_W.cross(x.arm_pivot_W[i] - x.X_WB.translation());
    // Arm: principal (along d, and isotropic across); wheel: axle w, isotropic across.
    const Eigen::Matrix3d I_arm =
        s.arm_inertia_kgm2.y() * E - (s.arm_inertia_kgm2.y() - s.arm_inertia_kgm2.x()) * d * d.transpose();
    const Eigen::Matrix3d I_wheel =
        s.wheel_inertia_kgm2.x() * E + (s.wheel_inertia_kgm2.z() - s.wheel_inertia_kgm2.x()) * w * w.transpose();
    bodies.push_back({s.arm_mass_kg, arm_com, v_pivot + w_arm.cross(arm_com - x.arm_pivot_W[i]), w_arm, I_arm});
    bodies.push_back({s.wheel_mass_kg, x.wheel_centre_W[i],
                      v_pivot + w_arm.cross(x.wheel_centre_W[i] - x.arm_pivot_W[i]), w_wheel, I_wheel});
  }
  Momentum out;
  double mass = 0.0;
  for (const Body& b : bodies) {
    mass += b.m;
    out.com += b.m * b.r;
  }
  out.com /= mass;
  for (const Body& b : bodies) {
    out.P += b.m * b.v;
    out.P_scale += b.m * b.v.norm();
    const Vector3d spin = b.I * b.w, orbit = b.m * (b.r - out.com).cross(b.v);
    out.L += spin + orbit;
    out.L_scale += spin.norm() + orbit.norm();
  }
  return out;
}

struct MomentumErrors {
  double P_first, L_first;     // after the first step, relative to the scale
  double P_end, L_end;         // after 0.1 s
  double com_drift_m, base_moved_m;
};

MomentumErrors internal_torque_run(double dt) {
  const physics::MultibodySpec& spec = default_assets().multibody;
  physics::StepSpec step;
  step.dt_s = dt;
  step.gravity_W = Vector3d::Zero();
  physics::InitialState init;
  init.X_WB = pose(0.3, Vector3d(0, 1, 1), Vector3d(0.0, 0.5, 0.0));
  init.beta_rad = {0.8, 0.9, 1.0};
  physics::PhysicsWorld world(spec, empty_wall(), step, init);
  const physics::RobotState x0 = world.read_state();
  const Vector3d com0 = momentum(spec, x0).com;
  MomentumErrors e{};
  const int n = static_cast<int>(std::lround(0.1 / dt));
  for (int k = 0; k < n; ++k) {
    world.add_wheel_torque(0, 0.02);
    world.add_wheel_torque(2, -0.01);
    world.add_arm_torque(1, 0.01);
    world.step();
    const physics::RobotState x = world.read_state();
    const Momentum m = momentum(spec, x);
    if (k == 0) {
      e.P_first = m.P.norm() / m.P_scale;
      e.L_first = m.L.norm() / m.L_scale;
    }
    if (k == n - 1) {
      e.P_end = m.P.norm() / m.P_scale;
      e.L_end = m.L.norm() / m.L_scale;
    }
    e.com_drift_m = std::max(e.com_drift_m, (m.com - com0).norm());
    e.base_moved_m = std::max(e.base_moved_m, (x.X_WB.translation() - x0.X_WB.translation()).norm());
  }
  EXPECT_TRUE(world.state_is_finite());
  return e;
}

TEST(PhysicsTorque, InternalTorquesConserveTheMomentumOfAFreeRobot) {
  const MomentumErrors coarse = internal_torque_run(1e-3), fine = internal_torque_run(5e-4);
  std::printf("[figures] free robot, internal torques, 0.1 s: dt 1 ms: |P|/scale %.2e (first step %.2e), "
              "|L|/scale %.2e (%.2e), CoM drift %.2e m, base moved %.2e m; dt 0.5 ms: %.2e, %.2e, %.2e m\n",
              coarse.P_end, coarse.P_first, coarse.L_end, coarse.L_first, coarse.com_drift_m, coarse.base_moved_m,
              fine.P_end, fine.L_end, fine.com_drift_m);
  EXPECT_GT(coarse.base_moved_m, 1e-3);  // the base really recoiled
  EXPECT_LT(coarse.P_first, 1e-4);
  EXPECT_LT(coarse.L_first, 1e-4);
  EXPECT_LT(coarse.P_end, 5e-3);
  EXPECT_LT(coarse.L_end, 5e-3);
  EXPECT_LT(coarse.com_drift_m, 1e-5);
  // First-order convergence: the residual is the integrator's, not the model's.
  for (const auto& [c, f] : {std::pair{coarse.P_end, fine.P_end}, std::pair{coarse.L_end, fine.L_end},
                             std::pair{coarse.com_drift_m, fine.com_drift_m}}) {
    EXPECT_GT(c / f, 1.7);
    EXPECT_LT(c / f, 2.4);
  }
}

// An external force on the base of the free robot: the centre of mass accelerates at F / m_total
// whatever the links do, m_total = 0.40 + 3 (0.05 + 0.03) = 0.64 kg. Semi-implicit Euler:
// com_n = com_0 + (F / m) dt^2 n (n + 1) / 2.
TEST(PhysicsTorque, BaseForceAcceleratesTheCentreOfMassAtFOverM) {
  const physics::MultibodySpec& spec = default_assets().multibody;
  const double m = spec.base_mass_kg + 3.0 * (spec.arm_mass_kg + spec.wheel_mass_kg);
  EXPECT_NEAR(m, 0.64, 1e-12);
  physics::StepSpec step;
  step.gravity_W = Vector3d::Zero();
  physics::InitialState init;
  init.X_WB = pose(1.1, Vector3d(1, 0.5, 0), Vector3d(0.0, 0.0, 0.0));
  init.beta_rad = {0.8, 0.8, 0.8};
  physics::PhysicsWorld world(spec, empty_wall(), step, init);
  const Vector3d com0 = centre_of_mass_W(spec, world.read_state());
  const Vector3d F(0.5, -1.2, 0.8);
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    world.add_base_force_W(F);
    world.step();
  }
  const Vector3d moved = centre_of_mass_W(spec, world.read_state()) - com0;
  const Vector3d expected = F / m * (step.dt_s * step.dt_s * n * (n + 1) / 2.0);
  std::printf("[figures] base force: CoM moved %.6e m, expected %.6e m\n", moved.norm(), expected.norm());
  EXPECT_LT((moved - expected).norm(), 1e-3 * expected.norm());
}

// ------------------------------------------------------------------------------------------------
// (d) Stepping.
TEST(PhysicsStep, EachCallRunsExactlyOneStep) {
  physics::StepSpec step;
  step.dt_s = 0.002;
  physics::InitialState init;
  init.beta_rad = {0.7, 0.7, 0.7};
  physics::PhysicsWorld world(default_assets().multibody, empty_wall(), step, init);
  EXPECT_EQ(world.steps_taken(), 0);
  EXPECT_DOUBLE_EQ(world.dt_s(), 0.002);
  for (int k = 1; k <= 37; ++k) {
    world.step();
    EXPECT_EQ(world.steps_taken(), k);
    EXPECT_TRUE(world.state_is_finite());
  }
  // 37 steps of 2 ms, not 37 steps of Bullet's default 1/60 s, and not 37 x 2 ms in sub-steps:
  // v = -9.81 x 0.074 m/s.
  EXPECT_NEAR(world.read_state().v_WB_W.y(), -9.81 * 37 * 0.002, 1e-12);
}

// Bullet runs no step for a time step it considers zero; step() must say so rather than count it.
TEST(PhysicsStep, ThrowsWhenBulletRunsNoStep) {
  physics::StepSpec step;
  step.dt_s = 0.0;
  physics::InitialState init;
  init.beta_rad = {0.7, 0.7, 0.7};
  physics::PhysicsWorld world(default_assets().multibody, empty_wall(), step, init);
  EXPECT_THROW(world.step(), std::logic_error);
  EXPECT_EQ(world.steps_taken(), 0);
}

// ------------------------------------------------------------------------------------------------
// (e) Press force of the upper wheel in the default 14 in pipe, meshed wall (the earlier default
// contact, stated: mesh, Bullet's solver, rigid Coulomb; the facet figures below are the mesh's), base clamped at the settled
// stance, springs (and the arm damping) applied each tick as the run loop does (sim/actuate.cpp), the same constant
// wheel torque tau on all three wheels (the wheels stick: |tau| / r_w is well below mu N).
//
// Static moment balance of the upper arm + wheel about its pivot (arm 0, mu = 0, plane x-y, the
// wall at the top, normal -y; moments counted positive toward larger beta, i.e. about -z):
//   spring               +M_s(beta)                                   (eq. 1's F t cos theta)
//   wall normal force N  -N a cos(beta)                               (contact above the centre)
//   arm and wheel weight -g cos(beta) (m_arm c + m_w a)
//   wall friction F_x    +F_x (a sin(beta) + r_w),  F_x = tau / r_w   (the wheel is not spinning)
// (the wheel torque is internal to arm + wheel; forces along z have no moment about z), so
//   N = M_s / (a cos beta) - g (m_arm c / a + m_w) + tau (a sin beta + r_w) / (r_w a cos beta).
// At beta = 46.56 deg: M_s / (a cos beta) = 4.71 N, the weights 0.653 N, and the friction term
// 38.0 N per N m of tau. Eq. 4 as the paper prints it (robot::normal_force_N) adds the arm's
// weight instead, F_N = M_s / (a cos beta) + m_arm g, and has no friction term: 5.20 N.
// The mesh top is a vertex ridge: the wheel rests on a facet whose normal is pi/64 off the
// vertical, so the reported normal force is about N / cos(pi/64) = 1.0012 N, and
// the wheel centre sits at R - r_w / cos(pi/64) from the axis (R = 177.8 mm, the vertex radius),
// 0.151 mm above the stance's facet-inscribed wheel circle: the arm rises by 0.15 deg.
struct PressResult {
  double beta_rad = 0.0, normal_N = 0.0, friction_N = 0.0, max_wheel_rate_rad_s = 0.0, centre_from_axis_m = 0.0;
  Vector3d force_W = Vector3d::Zero();
};

PressResult press_upper_wheel(double tau) {
  const sim::Assets& a = mesh_coulomb_assets();
  physics::MultibodySpec spec = a.multibody;
  spec.fixed_base = true;
  physics::PhysicsWorld world(spec, a.wall, sim::step_spec(a), sim::initial_state(a));
  const double damping = a.scenario.robot.arm_damping_Nm_s_per_rad;
  PressResult out;
  const int ticks = 1000, averaged = 200;
  for (int k = 0; k < ticks; ++k) {
    const physics::RobotState x = world.read_state();
    for (int i = 0; i < 3; ++i) {
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, x.beta_rad[i]) - damping * x.beta_rate_rad_s[i]);
      world.add_wheel_torque(i, tau);
    }
    world.step();
    if (k >= ticks - averaged) {
      const auto c = world.read_wheel_contacts();
      const physics::RobotState y = world.read_state();
      out.beta_rad += y.beta_rad[0] / averaged;
      out.normal_N += c[0].normal_force_N / averaged;
      out.friction_N += c[0].friction_force_N / averaged;
      out.force_W += c[0].force_W / averaged;
      const Vector3d p = a.route.frame_at(a.route.nearest_s(y.wheel_centre_W[0])).inverse() * y.wheel_centre_W[0];
      out.centre_from_axis_m += std::hypot(p.y(), p.z()) / averaged;
      out.max_wheel_rate_rad_s = std::max(out.max_wheel_rate_rad_s, std::abs(y.wheel_rate_rad_s[0]));
    }
  }
  EXPECT_TRUE(world.state_is_finite());
  return out;
}

double static_press_N(double beta, double tau) {
  const physics::MultibodySpec& s = mesh_coulomb_assets().multibody;
  const double g = 9.81;
  const double lever = s.arm_length_m * std::cos(beta);
  return robot::spring_moment_Nm(mesh_coulomb_assets().spring, beta) / lever -
         g * (s.arm_mass_kg * s.arm_com_from_pivot_m / s.arm_length_m + s.wheel_mass_kg) +
         tau * (s.arm_length_m * std::sin(beta) + s.wheel_radius_m) / (s.wheel_radius_m * lever);
}

TEST(PhysicsPress, UpperWheelNormalForceMatchesTheArmsMomentBalance) {
  const sim::Assets& a = mesh_coulomb_assets();
  // The settled stance of the default robot (worked by hand in tests/unit/sim): 46.408 deg.
  ASSERT_NEAR(a.stance.beta_rad[0], 0.809973247139277, 1e-9);
  ASSERT_NEAR(a.route.frame_at(0.0).linear()(0, 0), 1.0, 1e-15);  // horizontal pipe: the arm plane is vertical
  const double r_w = a.multibody.wheel_radius_m;
  const double ridge_centre_m = 0.5 * a.scenario.pipe.inner_diameter_m - r_w / std::cos(kPi / 64);
  for (const double tau : {0.0, 0.03, -0.03}) {
    SCOPED_TRACE(testing::Message() << "tau = " << tau);
    const PressResult r = press_upper_wheel(tau);
    const double expected = static_press_N(r.beta_rad, tau);
    const double eq4 = robot::normal_force_N(a.spring, r.beta_rad, a.multibody.arm_mass_kg * 9.81);
    std::printf("[figures] tau %+.3f N m: upper beta %.4f deg (stance %.4f), N %.4f N, moment balance %.4f N "
                "(%+.2f%%), eq. 4 %.4f N (%+.2f%%), wall force on wheel (%.4f, %.4f, %.4f) N, |friction| %.4f N, "
                "tau/r_w %.4f N, max |wheel rate| %.1e rad/s, centre from axis %.4f mm (ridge %.4f)\n",
                tau, r.beta_rad * 180 / kPi, a.stance.beta_rad[0] * 180 / kPi, r.normal_N, expected,
                100 * (r.normal_N / expected - 1), eq4, 100 * (r.normal_N / eq4 - 1), r.force_W.x(), r.force_W.y(),
                r.force_W.z(), r.friction_N, tau / r_w, r.max_wheel_rate_rad_s, r.centre_from_axis_m * 1e3,
                ridge_centre_m * 1e3);
    // The vertical component of the wall's force is the N of the balance; the reported normal
    // force is along the facet normal (1/cos(pi/64) larger) and differs from it also by the
    // friction's small vertical part, which the facet's tilt gives it.
    EXPECT_NEAR(-r.force_W.y(), expected, 0.005 * expected);
    EXPECT_NEAR(r.normal_N, expected, 0.02 * expected);
    // The axial friction holds the wheel torque (tau = F_x r_w); the wheel does not slip.
    EXPECT_NEAR(r.force_W.x(), tau / r_w, 0.01 + 0.02 * std::abs(tau) / r_w);
    EXPECT_LT(r.max_wheel_rate_rad_s, 1e-2);
    // Contact geometry: the wheel rests on the ridge's facets.
    EXPECT_NEAR(r.centre_from_axis_m, ridge_centre_m, 2e-5);
  }
}

}  // namespace
}  // namespace inpipe

namespace inpipe {
namespace {

// The diagnostic contact list (contact_probe) against the summary the run uses: with the base
// clamped in the default pipe, the loaded points of each wheel sum to read_wheel_contacts' normal
// force, lie on the wall (within the facets' chord sag of the circle, and 0.1 mm outside it for
// Bullet's contact point on the mesh), face the axis (within two facets' tilt), and name a wall
// chunk and one of its triangles. The joint-limit impulses: none while every arm presses on the
// wall (the clamp carries the weight), a positive one on the arm folded onto its stop by a motor.
TEST(PhysicsContacts, ContactPointsAddUpToTheWheelContacts) {
  const sim::Assets& a = default_assets();
  physics::MultibodySpec spec = a.multibody;
  spec.fixed_base = true;
  physics::PhysicsWorld world(spec, a.wall, sim::step_spec(a), sim::initial_state(a));
  const double damping = a.scenario.robot.arm_damping_Nm_s_per_rad;
  for (int k = 0; k < 300; ++k) {
    const physics::RobotState x = world.read_state();
    for (int i = 0; i < 3; ++i)
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, x.beta_rad[i]) - damping * x.beta_rate_rad_s[i]);
    world.step();
  }
  const auto summary = world.read_wheel_contacts();
  const auto points = world.read_contact_points();
  const double R = 0.5 * a.scenario.pipe.inner_diameter_m;
  const double sag = R * (1 - std::cos(kPi / a.scenario.pipe.segments_around));
  std::array<double, 3> sum{};
  for (const physics::ContactPoint& c : points) {
    ASSERT_GE(c.collider, -1);
    ASSERT_LE(c.collider, 2);
    EXPECT_GE(c.chunk, 0);
    EXPECT_GE(c.triangle, 0);
    const Eigen::Isometry3d X = a.route.frame_at(a.route.nearest_s(c.point_on_wall_W));
    const Vector3d p = X.inverse() * c.point_on_wall_W;
    const double r = std::hypot(p.y(), p.z());
    EXPECT_LE(r, R + 1e-4);
    EXPECT_GE(r, R - sag - 1e-9);
    const Vector3d inward = -(X.linear() * Vector3d(0.0, p.y(), p.z())).normalized();
    EXPECT_GT(c.normal_W.dot(inward), std::cos(2 * kPi / a.scenario.pipe.segments_around));
    if (c.collider >= 0 && c.normal_impulse_Ns > 0.0) sum[c.collider] += c.normal_impulse_Ns / world.dt_s();
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(summary[i].normal_force_N, 1.0) << i;
    EXPECT_NEAR(sum[i], summary[i].normal_force_N, 1e-9 * summary[i].normal_force_N) << i;
  }
  for (const double l : world.read_arm_limit_impulses()) EXPECT_EQ(l, 0.0);
  // Fold arm 1 onto its stop with 1 N m (beyond the spring's 0.27 N m at most).
  for (int k = 0; k < 300; ++k) {
    const physics::RobotState x = world.read_state();
    for (int i = 0; i < 3; ++i)
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, x.beta_rad[i]) - damping * x.beta_rate_rad_s[i] -
                                  (i == 0 ? 1.0 : 0.0));
    world.step();
  }
  EXPECT_NEAR(world.read_state().beta_rad[0], a.multibody.beta_min_rad, 1e-3);
  const auto limits = world.read_arm_limit_impulses();
  // The stop holds the net folding moment: 1 N m less the spring's moment at the stop, per step.
  const double net_Nm = 1.0 - robot::spring_moment_Nm(a.spring, a.multibody.beta_min_rad);
  EXPECT_NEAR(std::abs(limits[0]) / world.dt_s(), net_Nm, 0.1 * net_Nm) << limits[0];
  EXPECT_EQ(limits[1], 0.0);
  EXPECT_EQ(limits[2], 0.0);
}

}  // namespace
}  // namespace inpipe
