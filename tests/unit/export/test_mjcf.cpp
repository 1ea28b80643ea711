// The MJCF as MuJoCo 2.2.2 reads it (skipped without libmujoco-dev): it loads for both robot files
// and with a scene; MuJoCo's own forward pass gives the spring moment of eq. 3 at every arm angle
// (the tendon spring), the string's joint torque of robot/winch.hpp (the pull-only tendon motor),
// the robot's total mass and composite inertia (eq. 13-15, as sim's rigid-body model has them), and
// wheels that touch the exported wall boxes at the run's start.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "inpipe/config/load.hpp"
#include "inpipe/export/description.hpp"
#include "inpipe/export/export.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/assets.hpp"

#ifdef INPIPE_TEST_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace inpipe::exporter {
namespace {

namespace fs = std::filesystem;
const std::string kRepo = INPIPE_SOURCE_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("inpipe_mjcf_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Mjcf, TheFileSaysWhatItLeavesOut) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const fs::path dir = fresh_dir("text");
  const Exported e = write_export(Format::mjcf, a, false, dir, "default");
  const std::string xml = read(e.model_file);
  EXPECT_EQ(e.model_file.filename(), "smartcrawler.xml");
  for (const char* s : {"<tendon>", "stiffness=\"3000\"", "springlength=", "ref=", "drag_coeff_N_s2_per_m2",
                        "speed-torque line is not", "Drag is not a MuJoCo law"})
    EXPECT_NE(xml.find(s), std::string::npos) << s;
  fs::remove_all(dir);
}

#ifdef INPIPE_TEST_HAVE_MUJOCO

struct Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Model(const fs::path& file) {
    char err[1000] = "";
    m = mj_loadXML(file.c_str(), nullptr, err, sizeof err);
    if (m) d = mj_makeData(m);
    error = err;
  }
  ~Model() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  std::string error;
  int id(mjtObj type, const std::string& name) const { return mj_name2id(m, type, name.c_str()); }
};

TEST(Mjcf, MujocoLoadsBothRobotsAndTheirMassIsTheRobots) {
  for (const char* robot : {"robots/smartcrawler.yaml", "robots/smartcrawler_9in.yaml"}) {
    const sim::Assets a = sim::build_assets(export_scenario(kRepo + "/" + robot, std::nullopt, std::nullopt));
    const fs::path dir = fresh_dir("load");
    const Exported e = write_export(Format::mjcf, a, false, dir, robot);
    Model M(e.model_file);
    ASSERT_NE(M.m, nullptr) << robot << ": " << M.error;
    EXPECT_EQ(M.m->nbody, 8) << "world, hull, 3 arms, 3 wheels";
    EXPECT_EQ(M.m->njnt, 7) << "free joint and six hinges";
    EXPECT_EQ(M.m->nu, 6) << "three wheel motors, three string motors";
    EXPECT_EQ(M.m->ntendon, 6);
    mj_forward(M.m, M.d);
    EXPECT_NEAR(M.m->body_subtreemass[M.id(mjOBJ_BODY, "hull")], 0.64, 1e-9) << robot;
    // Composite inertia about the robot's CoM in hull axes (the hull at the world origin, axes of
    // W), from MuJoCo's body frames, against eq. 14 as sim's rigid-body model computes it.
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double mass = 0;
    for (int b = 1; b < M.m->nbody; ++b) {
      com += M.m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(M.d->xipos + 3 * b);
      mass += M.m->body_mass[b];
    }
    com /= mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (int b = 1; b < M.m->nbody; ++b) {
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R(M.d->ximat + 9 * b);
      const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(M.d->xipos + 3 * b) - com;
      const Eigen::Vector3d principal(M.m->body_inertia[3 * b], M.m->body_inertia[3 * b + 1], M.m->body_inertia[3 * b + 2]);
      I += R * principal.asDiagonal() * R.transpose() + M.m->body_mass[b] * (r.dot(r) * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    EXPECT_LT((I - a.model.inertia_G_kgm2).norm(), 1e-9 * a.model.inertia_G_kgm2.norm())
        << robot << "\nMuJoCo:\n" << I << "\nmodel:\n" << a.model.inertia_G_kgm2;
    fs::remove_all(dir);
  }
}

// At rest, MuJoCo's passive force on each arm joint is the tendon spring's moment, which must be
// eq. 3's spring_moment_Nm at any beta; a string tension T gives winch_joint_torque_Nm(T, beta).
TEST(Mjcf, TendonSpringIsEq3AndTheStringMotorIsTheWinchs) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const fs::path dir = fresh_dir("spring");
  const Exported e = write_export(Format::mjcf, a, false, dir, "default");
  Model M(e.model_file);
  ASSERT_NE(M.m, nullptr) << M.error;
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    const int j = M.id(mjOBJ_JOINT, "arm" + n);
    ASSERT_GE(j, 0);
    const int q = M.m->jnt_qposadr[j], v = M.m->jnt_dofadr[j];
    for (double deg : {28.0, 40.0, 53.0, 66.0, 78.0}) {
      const double beta = deg * M_PI / 180.0;
      mj_resetData(M.m, M.d);
      M.d->qpos[q] = beta;
      const double T = 30.0;
      M.d->ctrl[M.id(mjOBJ_ACTUATOR, "string" + n)] = T;
      mj_forward(M.m, M.d);
      EXPECT_NEAR(M.d->qfrc_passive[v], robot::spring_moment_Nm(a.spring, beta), 1e-9) << "arm " << n << " at " << deg;
      EXPECT_NEAR(M.d->qfrc_actuator[v], robot::winch_joint_torque_Nm(a.winch.geometry, T, beta), 1e-9)
          << "arm " << n << " at " << deg;
    }
  }
  fs::remove_all(dir);
}

TEST(Mjcf, WithAScenarioTheWheelsStartOnTheWallBoxes) {
  const config::Scenario sc = config::default_scenario();
  const sim::Assets a = sim::build_assets(sc);
  const fs::path dir = fresh_dir("scene");
  const Exported e = write_export(Format::mjcf, a, true, dir, "default");
  EXPECT_EQ(e.collision_boxes, static_cast<std::size_t>(sc.pipe.segments_around));
  ASSERT_FALSE(e.mesh_files.empty());
  Model M(e.model_file);
  ASSERT_NE(M.m, nullptr) << M.error;
  // MuJoCo reports contacts within the geoms' margin (0 in the file): 2 mm here, so that a wheel
  // that starts just off the wall is seen with its distance.
  for (int g = 0; g < M.m->ngeom; ++g) M.m->geom_margin[g] = 2e-3;
  mj_forward(M.m, M.d);
  // Each wheel's nearest box is within 0.5 mm of touching (the stance puts the wheels on the
  // facets' inscribed circle: up to R (1 - cos(pi/N)) (R cos(pi/N) - r_w) = 0.15 mm off a facet).
  for (int i = 0; i < 3; ++i) {
    const int g = M.id(mjOBJ_GEOM, "wheel" + std::to_string(i + 1));
    double nearest = 1e9;
    for (int c = 0; c < M.d->ncon; ++c)
      if (M.d->contact[c].geom1 == g || M.d->contact[c].geom2 == g) nearest = std::min(nearest, std::abs(M.d->contact[c].dist));
    EXPECT_LT(nearest, 5e-4) << "wheel " << i + 1 << " (" << M.d->ncon << " contacts)";
  }
  fs::remove_all(dir);
}

TEST(Mjcf, SceneWithObstaclesAndSedimentLoads) {
  for (const char* scenario : {"benches/scenarios/obstacles_weld_beads.yaml", "benches/scenarios/straight_sediment_mound.yaml",
                               "benches/scenarios/bend_90_1p5D_14in.yaml"}) {
    const config::Scenario sc = config::load_scenario_file(kRepo + "/" + scenario);
    const sim::Assets a = sim::build_assets(sc);
    const fs::path dir = fresh_dir("obstacles");
    const Exported e = write_export(Format::mjcf, a, true, dir, scenario);
    Model M(e.model_file);
    ASSERT_NE(M.m, nullptr) << scenario << ": " << M.error;
    EXPECT_EQ(M.m->nmesh, static_cast<int>(e.mesh_files.size())) << scenario;
    fs::remove_all(dir);
  }
}

#else
TEST(Mjcf, MujocoCasesSkipped) { GTEST_SKIP() << "libmujoco-dev is not installed (scripts/install-deps.sh installs it)"; }
#endif

}  // namespace
}  // namespace inpipe::exporter
