// The cross-engine check (docs/export.md, "Cross-engine check"): the robot exported as MJCF, settled
// and driven in MuJoCo 2.2.2 in the straight 14 in pipe, against the same drag, by the same
// stabilizer (control::Stabilizer on the same rigid-body model and gains, noise-free sensing) whose
// torques go through the same wheel-motor limits, gives the wheel normal forces, the settled arm
// angles and the Fig. 6 torques of inpipe's Bullet model within the tolerances below.
//
// Compared, per case of Fig. 6 (stopped and 0.3 m/s on 0 deg, stopped on 90 deg; 0.3 m/s on 90 deg
// loses the robot in both engines, physics-findings section 7, and is reported only), over the last
// 2 s, against inpipe's earlier default contact (meshed wall, Bullet's rigid Coulomb, 30 solver iterations) and the
// creep contact (pipe.wheel_lateral: creep, 300 iterations):
//   - the mean wheel torque: within 1 % of both (it is set by the traction, drag + m g sin(slope),
//     and the wheel radius); each wheel's within 0.01 N m of the creep contact's;
//   - each wheel's normal force: within 2 % of the creep contact's (the rigid-Coulomb contact's lower
//     wheels differ: its static circumferential friction carries part of the weight);
//   - the upper arm's angle: within 0.3 deg of the creep contact's and 0.6 deg of the default's
//     (whose wedge lifts lower arm 2 off its stop by 0.4 deg at 0.3 m/s); the lower arms on their
//     fold stop within 0.1 deg in MuJoCo;
// and at rest in still water, each engine's normal forces against the hand statics of
// tests/integration/test_wheel_creep.cpp evaluated on its own settled pose: MuJoCo and the creep
// contact within 2 %, the rigid-Coulomb contact's lower wheels below 80 % of it.
// The MJCF's stops and contacts are as stiff as MuJoCo allows (solref 2 dt, src/export/mjcf.cpp):
// with MuJoCo's default softness the lower arms sank 1.2 deg past their stop and the upper arm
// settled 4 deg higher.
// Every figure is printed as a [figures] line (ctest -R CrossEngine -V); docs/export.md lists them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "inpipe/analysis/fig6.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/control/stabilizer.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/export/export.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

#ifdef INPIPE_TEST_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace inpipe {
namespace {

namespace fs = std::filesystem;

// What one engine did over the last hold_s of a case.
struct Measured {
  std::array<double, 3> torque_Nm{}, normal_N{}, beta_deg{};
  double mean_torque_Nm = 0.0, mean_speed_mps = 0.0;
  bool finished = false;  // ran to the end without losing the robot (|pitch|, |yaw| < 30 deg)
  double lost_at_s = -1.0;  // when it was lost (sim time), if it was
  // The settled pose at the end, for the statics oracle.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector3d, 3> wheel_centre_W;
  std::array<double, 3> beta_end_rad{};
};

constexpr double kHold_s = 2.0;

// The base scenario: the default (14 in straight, fitted flow against), noise-free sensing.
// The inpipe side compares the contact the MuJoCo export models (docs/export.md: the straight
// wall's facets as boxes): the meshed wall, stated, on Bullet's solver -- rigid Coulomb at 30
// iterations (the earlier default) and, through creep(), the creep law at 300. The default
// (analytic wall, direct solve) is not this comparison's subject.
config::Scenario base_scenario() {
  config::Scenario sc = config::default_scenario();
  sc.pipe.wall_model = config::WallModel::mesh;
  sc.pipe.wheel_lateral = physics::WheelLateralModel{physics::WheelLateral::coulomb};
  sc.sim.contact_solver = config::ContactSolver::bullet;
  sc.sim.solver_iterations = 30;
  sc.sensors.imu_angle_noise_rad = 0.0;
  sc.sensors.imu_rate_noise_rad_s = 0.0;
  sc.sensors.speed_noise_mps = 0.0;
  sc.sensors.encoder_noise_rad = 0.0;
  return sc;
}

config::Scenario creep(config::Scenario sc) {
  sc.pipe.wheel_lateral.kind = physics::WheelLateral::creep;
  sc.sim.solver_iterations = 300;  // config::kCreepSolverIterations: converged (physics-findings s.3.1)
  return sc;
}

Measured run_inpipe(const config::Scenario& sc) {
  const sim::Assets a = sim::build_assets(sc);
  const sim::RunResult r = sim::run(a);
  Measured m;
  m.finished = r.outcome == sim::Outcome::timeout;  // the Fig. 6 cases end at their timeout
  if (!m.finished) m.lost_at_s = r.sim_time_s;
  int n = 0;
  for (const sim::Sample& s : r.trajectory) {
    if (s.t_s < r.sim_time_s - kHold_s) continue;
    ++n;
    for (int i = 0; i < 3; ++i) {
      m.torque_Nm[i] += s.wheel_torque_Nm[i];
      m.normal_N[i] += s.normal_force_N[i];
      m.beta_deg[i] += rad2deg(s.beta_rad[i]);
    }
    m.mean_speed_mps += s.speed_mps;
  }
  for (int i = 0; i < 3; ++i) {
    m.torque_Nm[i] /= n, m.normal_N[i] /= n, m.beta_deg[i] /= n;
    m.mean_torque_Nm += m.torque_Nm[i] / 3.0;
  }
  m.mean_speed_mps /= n;
  m.X_WB = r.final_state.X_WB;
  m.wheel_centre_W = r.final_state.wheel_centre_W;
  m.beta_end_rad = r.final_state.beta_rad;
  return m;
}

// The hand statics of a robot at rest in still water in a horizontal pipe (test_wheel_creep.cpp):
// the upper arm's moment balance gives the upper wheel's press, the cross-section force balance
// with the weight (wall forces along the normals of the facets under the wheels, no lateral
// friction) the lower two. From the engine's own settled pose and mean upper-wheel torque.
std::array<double, 3> statics_oracle(const sim::Assets& a, const Measured& m) {
  const physics::MultibodySpec& mb = a.multibody;
  const Eigen::Isometry3d X_PW = a.route.frame_at(a.route.nearest_s(m.X_WB.translation())).inverse();
  const double g = a.gravity_W.norm(), beta = m.beta_end_rad[0], lever = mb.arm_length_m * std::cos(beta);
  const int N = a.scenario.pipe.segments_around;
  const double upper_N = robot::spring_moment_Nm(a.spring, beta) / lever -
                         g * (mb.arm_mass_kg * mb.arm_com_from_pivot_m / mb.arm_length_m + mb.wheel_mass_kg) +
                         m.torque_Nm[0] * (mb.arm_length_m * std::sin(beta) + mb.wheel_radius_m) / (mb.wheel_radius_m * lever);
  const double dphi = 2.0 * M_PI / N;
  Eigen::Matrix2d A;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d c = X_PW * m.wheel_centre_W[k + 1];
    double phi = std::atan2(c.z(), c.y());
    if (phi < 0.0) phi += 2.0 * M_PI;
    const double mid = (std::floor(phi / dphi) + 0.5) * dphi;
    A.col(k) = -Eigen::Vector2d(std::cos(mid), std::sin(mid));
  }
  const double mass = mb.base_mass_kg + 3.0 * (mb.arm_mass_kg + mb.wheel_mass_kg);
  const Eigen::Vector3d w = mass * (X_PW.linear() * a.gravity_W);
  const Eigen::Vector2d lower = A.colPivHouseholderQr().solve(-Eigen::Vector2d(w.y() - upper_N, w.z()));
  return {upper_N / std::cos(M_PI / N), lower[0], lower[1]};
}

#ifdef INPIPE_TEST_HAVE_MUJOCO

// The case in MuJoCo: the exported model with its scene, the run's clock (settle at a zero speed
// reference, then the ramp to the goal speed), the stabilizer fed from MuJoCo's state exactly as
// sim's sense phase computes it, its torques through the motor's speed-torque limits, the fitted
// drag on the hull along the pipe axis.
Measured run_mujoco(const config::Scenario& sc, const fs::path& dir) {
  const sim::Assets a = sim::build_assets(sc);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const exporter::Exported e = exporter::write_export(exporter::Format::mjcf, a, true, dir, sc.name);
  char err[1000] = "";
  mjModel* m = mj_loadXML(e.model_file.c_str(), nullptr, err, sizeof err);
  EXPECT_NE(m, nullptr) << err;
  Measured out;
  if (!m) return out;
  mjData* d = mj_makeData(m);
  const int hull = mj_name2id(m, mjOBJ_BODY, "hull");
  std::array<int, 3> arm_q{}, wheel_v{}, wheel_u{}, wheel_g{};
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    arm_q[i] = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, ("arm" + n).c_str())];
    wheel_v[i] = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, ("wheel" + n).c_str())];
    wheel_u[i] = mj_name2id(m, mjOBJ_ACTUATOR, ("wheel" + n).c_str());
    wheel_g[i] = mj_name2id(m, mjOBJ_GEOM, ("wheel" + n).c_str());
  }
  const sim::RunSpec& spec = a.spec;
  control::Stabilizer stab(a.model, spec.clock.control_period_s, spec.plan.speed_mps, a.torque_limit_Nm, a.tuning);
  stab.track_speed_reference(0.0);
  const std::int64_t ticks = spec.clock.timeout_ticks;
  const std::int64_t hold_from = ticks - static_cast<std::int64_t>(std::llround(kHold_s / a.dt_s));
  int n = 0;
  out.finished = true;
  for (std::int64_t tick = 0; tick < ticks; ++tick) {
    // Sense (truth, as sim's sense phase: Euler 1-2-3 of R_PB and its rates, CoM speed along x_P).
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * hull);
    const Eigen::Vector3d p_WB(d->xpos[3 * hull], d->xpos[3 * hull + 1], d->xpos[3 * hull + 2]);
    const Eigen::Isometry3d X_WP = a.route.frame_at(a.route.nearest_s(p_WB));
    mjtNum vel_local[6], vel_world[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, hull, vel_local, 1);
    mj_objectVelocity(m, d, mjOBJ_BODY, hull, vel_world, 0);
    const Eigen::Matrix3d R_PB = X_WP.linear().transpose() * R_WB;
    const Euler123 eu = euler123_from_rotation(R_PB);
    const Eigen::Vector3d rates = euler123_rate_matrix(eu).inverse() * Eigen::Vector3d(vel_local[0], vel_local[1], vel_local[2]);
    const double speed = Eigen::Vector3d(vel_world[3], vel_world[4], vel_world[5]).dot(X_WP.linear().col(0));
    if (std::abs(eu.pitch_rad) > deg2rad(30.0) || std::abs(eu.yaw_rad) > deg2rad(30.0)) {
      out.finished = false;
      out.lost_at_s = static_cast<double>(tick) * a.dt_s;
      break;
    }
    // Decide (sim's plan: a ramp at the goal's acceleration once the settle phase is over).
    if (tick >= spec.clock.settle_ticks && stab.speed_reference_mps() < spec.plan.speed_mps)
      stab.track_speed_reference(std::min(spec.plan.speed_mps, spec.plan.acceleration_mps2 *
                                                                   static_cast<double>(tick - spec.clock.settle_ticks + 1) * a.dt_s));
    control::StabilizerObservation obs;
    obs.pitch_rad = eu.pitch_rad;
    obs.yaw_rad = eu.yaw_rad;
    obs.pitch_rate_rad_s = rates.y();
    obs.yaw_rate_rad_s = rates.z();
    obs.forward_speed_mps = speed;
    const Eigen::Vector3d tau = stab.torques(obs);
    // Actuate: motor limits at the wheel's rate; drag on the hull along the axis.
    std::array<double, 3> applied{};
    for (int i = 0; i < 3; ++i) {
      applied[i] = robot::apply_limits_Nm(a.wheel_motor, tau[i], d->qvel[wheel_v[i]]);
      d->ctrl[wheel_u[i]] = applied[i];
    }
    const double drag = robot::drag_force_N(a.drag.coeff_N_s2_per_m2, speed - a.flow_velocity_mps);
    for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * hull + k] = drag * X_WP.linear()(k, 0);
    mj_step(m, d);
    if (tick < hold_from) continue;
    // Record: torques, normal forces (every contact of the wheel's geom), arm angles, speed.
    ++n;
    std::array<double, 3> normal{};
    for (int c = 0; c < d->ncon; ++c)
      for (int i = 0; i < 3; ++i)
        if (d->contact[c].geom1 == wheel_g[i] || d->contact[c].geom2 == wheel_g[i]) {
          mjtNum f[6];
          mj_contactForce(m, d, c, f);
          normal[i] += f[0];
        }
    for (int i = 0; i < 3; ++i) {
      out.torque_Nm[i] += applied[i];
      out.normal_N[i] += normal[i];
      out.beta_deg[i] += rad2deg(d->qpos[arm_q[i]]);
    }
    out.mean_speed_mps += speed;
  }
  if (n > 0) {
    for (int i = 0; i < 3; ++i) {
      out.torque_Nm[i] /= n, out.normal_N[i] /= n, out.beta_deg[i] /= n;
      out.mean_torque_Nm += out.torque_Nm[i] / 3.0;
    }
    out.mean_speed_mps /= n;
  }
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_end(d->xmat + 9 * hull);
  out.X_WB.linear() = R_end;
  out.X_WB.translation() = Eigen::Vector3d(d->xpos[3 * hull], d->xpos[3 * hull + 1], d->xpos[3 * hull + 2]);
  for (int i = 0; i < 3; ++i) {
    out.wheel_centre_W[i] = Eigen::Vector3d(d->geom_xpos[3 * wheel_g[i]], d->geom_xpos[3 * wheel_g[i] + 1],
                                            d->geom_xpos[3 * wheel_g[i] + 2]);
    out.beta_end_rad[i] = d->qpos[arm_q[i]];
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  fs::remove_all(dir);
  return out;
}

fs::path work_dir(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("inpipe_cross_" + name + "_" + std::to_string(::getpid()));
}

void print(const char* what, const Measured& m) {
  std::printf("[figures] %-34s torque %.4f (%.4f %.4f %.4f) N m, normal %.2f %.2f %.2f N, beta %.2f %.2f %.2f deg, "
              "speed %.4f m/s%s\n",
              what, m.mean_torque_Nm, m.torque_Nm[0], m.torque_Nm[1], m.torque_Nm[2], m.normal_N[0], m.normal_N[1],
              m.normal_N[2], m.beta_deg[0], m.beta_deg[1], m.beta_deg[2], m.mean_speed_mps,
              m.finished ? "" : format(" (lost at t = %.2f s)", m.lost_at_s).c_str());
}

TEST(CrossEngine, Fig6TorquesAndSettledArmAnglesAgreeWithMujoco) {
  struct Case {
    double speed_mps, slope_deg;
    bool compare;  // false: reported only (Bullet loses the robot there)
  };
  for (const Case& c : {Case{0.0, 0.0, true}, Case{0.3, 0.0, true}, Case{0.0, 90.0, true}, Case{0.3, 90.0, false}}) {
    const config::Scenario sc = analysis::torque_scenario(base_scenario(), c.speed_mps, c.slope_deg, kHold_s);
    const Measured mj = run_mujoco(sc, work_dir("fig6"));
    const Measured coulomb = run_inpipe(sc);
    const Measured crp = run_inpipe(creep(sc));
    std::printf("[figures] Fig. 6 case %.1f m/s on %.0f deg:\n", c.speed_mps, c.slope_deg);
    print("MuJoCo 2.2.2", mj);
    print("inpipe coulomb (30 it.)", coulomb);
    print("inpipe creep (300 it.)", crp);
    if (!c.compare) {
      EXPECT_FALSE(coulomb.finished);  // the case the Bullet model is known to lose
      continue;
    }
    const std::string what = format("%.1f m/s on %.0f deg", c.speed_mps, c.slope_deg);
    ASSERT_TRUE(mj.finished && coulomb.finished && crp.finished) << what;
    EXPECT_NEAR(mj.mean_speed_mps, c.speed_mps, 0.005) << what;
    for (const Measured* ref : {&coulomb, &crp})
      EXPECT_NEAR(mj.mean_torque_Nm, ref->mean_torque_Nm, 0.01 * ref->mean_torque_Nm) << what;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(mj.torque_Nm[i], crp.torque_Nm[i], 0.01) << what << ", wheel " << i + 1;
      EXPECT_NEAR(mj.normal_N[i], crp.normal_N[i], 0.02 * crp.normal_N[i]) << what << ", wheel " << i + 1;
    }
    EXPECT_NEAR(mj.beta_deg[0], crp.beta_deg[0], 0.3) << what;
    EXPECT_NEAR(mj.beta_deg[0], coulomb.beta_deg[0], 0.6) << what;
    for (int i = 1; i < 3; ++i) EXPECT_NEAR(mj.beta_deg[i], rad2deg(sim::build_assets(sc).multibody.beta_min_rad), 0.1) << what;
  }
}

TEST(CrossEngine, NormalForcesAtRestMatchTheStaticsAndTheCreepContact) {
  config::Scenario sc = analysis::torque_scenario(base_scenario(), 0.0, 0.0, kHold_s);
  sc.flow.speed_fitted = false;
  sc.flow.speed_mps = 0.0;  // still water: the statics oracle's case
  const sim::Assets a = sim::build_assets(sc);
  const Measured mj = run_mujoco(sc, work_dir("rest"));
  const Measured coulomb = run_inpipe(sc);
  const Measured crp = run_inpipe(creep(sc));
  const std::array<double, 3> o_mj = statics_oracle(a, mj), o_coulomb = statics_oracle(a, coulomb), o_creep = statics_oracle(a, crp);
  std::printf("[figures] at rest, still water:\n");
  print("MuJoCo 2.2.2", mj);
  print("inpipe coulomb (30 it.)", coulomb);
  print("inpipe creep (300 it.)", crp);
  std::printf("[figures] statics oracle on each pose: MuJoCo %.2f %.2f %.2f, coulomb %.2f %.2f %.2f, creep %.2f %.2f %.2f N\n",
              o_mj[0], o_mj[1], o_mj[2], o_coulomb[0], o_coulomb[1], o_coulomb[2], o_creep[0], o_creep[1], o_creep[2]);
  ASSERT_TRUE(mj.finished);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mj.normal_N[i], o_mj[i], 0.02 * o_mj[i]) << "wheel " << i + 1 << ": MuJoCo against the statics";
    EXPECT_NEAR(crp.normal_N[i], o_creep[i], 0.02 * o_creep[i]) << "wheel " << i + 1 << ": creep against the statics";
    EXPECT_NEAR(mj.normal_N[i], crp.normal_N[i], 0.02 * crp.normal_N[i]) << "wheel " << i + 1 << ": MuJoCo against creep";
  }
  // Rigid Coulomb's known under-load of the lower wheels (physics-findings s.3.1): MuJoCo
  // does not share it.
  EXPECT_LT(std::min(coulomb.normal_N[1] / o_coulomb[1], coulomb.normal_N[2] / o_coulomb[2]), 0.8);
  EXPECT_NEAR(mj.beta_deg[0], crp.beta_deg[0], 0.3);
}

#else
TEST(CrossEngine, Skipped) { GTEST_SKIP() << "libmujoco-dev is not installed (scripts/install-deps.sh installs it)"; }
#endif

}  // namespace
}  // namespace inpipe
