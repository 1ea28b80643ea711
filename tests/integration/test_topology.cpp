// Topologies beyond the paper's (robot::Topology, sim/passive_drive.hpp): the multibody a topology
// builds against its geometry and against eq. (4) at rest, the controller stack's refusal, the
// passive assets' checks, and the passive drive's outcomes over the roll grid that
// docs/design-study.md ("Topologies") reports.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/passive_drive.hpp"

namespace inpipe {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;

config::Scenario with_robot(const std::string& scenario, const std::string& robot) {
  config::Scenario sc = config::load_scenario_file(kSource + "/" + scenario);
  sc.robot = config::load_robot_file(kSource + "/" + robot);
  return sc;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Topology, ControllerStackRefusesAnyButThePapers) {
  const config::Scenario sc = with_robot("benches/scenarios/default.yaml", "robots/designed/two_ring_3x2.yaml");
  const std::string e = error_of([&] { sim::build_assets(sc); });
  EXPECT_NE(e.find("robot.topology"), std::string::npos) << e;
  EXPECT_NE(e.find("runs only the paper's topology"), std::string::npos) << e;
  EXPECT_NE(e.find("topology_drive"), std::string::npos) << e;
}

TEST(Topology, PassiveAssetsRefuseARingBeyondTheHull) {
  config::Scenario sc = with_robot("benches/scenarios/default.yaml", "robots/designed/two_ring_3x2.yaml");
  // Ring 1's pivots at +0.28 m on a 0.69 m hull: ring 2 can be at most 0.28 + 0.345 m behind.
  sc.robot.topology.ring_spacing_m = 0.63;
  const std::string e = error_of([&] { sim::build_passive_assets(sc); });
  EXPECT_NE(e.find("robot.topology.ring_spacing"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 0.625 m"), std::string::npos) << e;
  sc.robot.topology.ring_spacing_m = 0.62;
  EXPECT_NO_THROW(sim::build_passive_assets(sc));
}

// The resolved file writes the topology block back, and reading it gives the same topology.
TEST(Topology, ResolvedFileKeepsTheTopology) {
  const config::Scenario sc = with_robot("benches/scenarios/default.yaml", "robots/designed/two_ring_3x2.yaml");
  const std::string text = config::write_resolved_yaml(sc);
  const config::Scenario back = config::load_scenario_text(text, "resolved.yaml", kSource + "/robots");
  EXPECT_EQ(back.robot.topology.arms_per_ring, 3);
  EXPECT_EQ(back.robot.topology.rings, 2);
  EXPECT_DOUBLE_EQ(back.robot.topology.ring_spacing_m, 0.45);
  EXPECT_NEAR(back.robot.topology.ring_roll_offset_rad, M_PI / 3.0, 1e-15);
  // The paper's robot writes no block.
  const config::Scenario paper = config::load_scenario_file(kSource + "/benches/scenarios/default.yaml");
  EXPECT_EQ(config::write_resolved_yaml(paper).find("topology"), std::string::npos);
}

// With the base held on the axis and no gravity, every arm rests where its wheel touches the wall:
// pivot radius + a sin(beta) = R - r_wheel. Each wheel's normal force is then eq. (4) with W_arm = 0
// (the spring's moment over the lever a cos(beta); a free wheel carries no axial friction at rest;
// the test allows 1e-3 relative; docs/design-study.md, "Topologies", has the measured agreement),
// and each wheel centre lies at its ring's roll and axial place.
void expect_rest_forces(const std::string& robot_file, int arms_per_ring, int rings, double roll_offset_deg,
                        double spacing_m) {
  SCOPED_TRACE(robot_file);
  const sim::Assets a = sim::build_passive_assets(with_robot("benches/scenarios/default.yaml", robot_file));
  physics::MultibodySpec mb = a.multibody;
  mb.fixed_base = true;
  physics::StepSpec step = a.spec.step;
  step.gravity_W.setZero();
  const sim::StanceGeometry& g = a.stance_geometry;
  const double rc = g.pipe_radius_m - g.wheel_radius_m;
  const double beta0 = std::asin((rc - g.pivot_radius_m) / g.arm_length_m);
  ASSERT_GT(beta0, g.beta_min_rad);
  ASSERT_LT(beta0, g.beta_max_rad);
  physics::InitialState init;
  init.X_WB = a.route.frame_at(a.spec.start.s_m);
  init.beta_rad = {beta0, beta0, beta0};
  const int n = arms_per_ring * rings;
  init.more_beta_rad.assign(n - 3, beta0);
  physics::PhysicsWorld world(mb, a.wall, step, init);
  ASSERT_EQ(world.arm_count(), n);
  for (int tick = 0; tick < 500; ++tick) {
    const physics::ArmStates s = world.read_arm_states();
    for (int i = 0; i < n; ++i)
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, s.beta_rad[i]) -
                                  a.spec.actuation.arm_damping_Nm_s_per_rad * s.beta_rate_rad_s[i]);
    world.step();
  }
  const physics::ArmStates s = world.read_arm_states();
  const std::vector<physics::WheelContact> c = world.read_all_wheel_contacts();
  ASSERT_EQ(static_cast<int>(c.size()), n);
  const double expected_N = robot::normal_force_N(a.spring, beta0, 0.0);
  const Eigen::Isometry3d X_PW = a.route.frame_at(a.spec.start.s_m).inverse();
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("arm " + std::to_string(i + 1));
    EXPECT_NEAR(s.beta_rad[i], beta0, 2e-3);
    EXPECT_NEAR(c[i].normal_force_N, expected_N, 1e-3 * expected_N);
    const Eigen::Vector3d w = X_PW * s.wheel_centre_W[i];
    EXPECT_NEAR(std::hypot(w.y(), w.z()), rc, 1e-3);
    const int ring = i / arms_per_ring, k = i % arms_per_ring;
    const double mu = 2.0 * M_PI / arms_per_ring * k + (ring == 1 ? roll_offset_deg * M_PI / 180.0 : 0.0);
    EXPECT_NEAR(std::remainder(std::atan2(w.z(), w.y()) - mu, 2.0 * M_PI), 0.0, 1e-6);
    const double x_expected = g.pivot_axial_offset_m - (ring == 1 ? spacing_m : 0.0) - g.arm_length_m * std::cos(beta0);
    EXPECT_NEAR(w.x(), x_expected, 1e-4);
  }
}

TEST(Topology, EveryWheelPressesAsEq4AtRest) {
  expect_rest_forces("robots/smartcrawler.yaml", 3, 1, 0.0, 0.0);
  expect_rest_forces("robots/designed/four_arm_ring.yaml", 4, 1, 0.0, 0.0);
  expect_rest_forces("robots/designed/two_ring_3x2.yaml", 3, 2, 60.0, 0.45);
  expect_rest_forces("robots/designed/two_ring_4x2.yaml", 4, 2, 45.0, 0.45);
}

// The passive drive's outcomes at rolls -60 to 60 deg every 15 deg: a regression gate on the figures
// of docs/design-study.md ("Topologies"), exact, as the design gates are.
std::string outcomes(const std::string& scenario, const std::string& robot, bool stabilized = false) {
  const sim::Assets a = sim::build_passive_assets(with_robot(scenario, robot));
  sim::PassiveDriveTuning tuning;
  tuning.stabilized = stabilized;
  std::string out;
  for (int roll = -60; roll <= 60; roll += 15) {
    const sim::PassiveDriveResult r = sim::passive_drive(a, roll * M_PI / 180.0, tuning);
    out += (out.empty() ? "" : " ") + sim::to_string(r.outcome);
  }
  return out;
}

TEST(Topology, SecondRingCrossesTheNearEqualTeeWhereOneRingIsLost) {
  const std::string tee = "benches/remeasure/section8/near_equal_run_14in.yaml";
  EXPECT_EQ(outcomes(tee, "robots/smartcrawler.yaml"),
            "unstable unstable unstable unstable unstable unstable unstable unstable unstable");
  EXPECT_EQ(outcomes(tee, "robots/designed/two_ring_3x2.yaml"),
            "passed passed passed passed stuck stuck stuck passed passed");
}

// The same with the stabilizer re-derived for each topology's wheels (control/wheel_layout.hpp) in
// place of the speed loops (docs/design-study.md, "Topologies", the gates' list).
TEST(Topology, ReDerivedStabilizerCarriesTwoRingsOfFourAcrossTheNearEqualTee) {
  const std::string tee = "benches/remeasure/section8/near_equal_run_14in.yaml";
  EXPECT_EQ(outcomes(tee, "robots/smartcrawler.yaml", true),
            "unstable unstable passed unstable unstable unstable unstable unstable unstable");
  EXPECT_EQ(outcomes(tee, "robots/designed/two_ring_4x2.yaml", true),
            "passed passed passed passed passed passed passed passed passed");
}

// The straight pipe at the default speed loop, where the paper's ring without its stabilizer depends
// on the loop's gains (docs/design-study.md, "Topologies").
TEST(Topology, StraightPipeAtTheDefaultSpeedLoop) {
  const std::string straight = "benches/scenarios/default.yaml";
  EXPECT_EQ(outcomes(straight, "robots/smartcrawler.yaml"),
            "passed unstable unstable passed passed passed unstable unstable passed");
  EXPECT_EQ(outcomes(straight, "robots/designed/two_ring_3x2.yaml"),
            "passed passed passed passed passed passed passed passed passed");
}

}  // namespace
}  // namespace inpipe
