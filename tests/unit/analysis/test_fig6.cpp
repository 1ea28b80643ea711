// The paper's four Fig. 6 cases (Sec. IV-C) from the simulation, with the robot file's parameters
// (wheel radius 52 mm and mass 0.64 kg inferred from Fig. 6, wheel friction 0.6 assumed) in the
// default 14 in pipe against the fitted flow. The issue asks for the simulated torques within 15 %
// of the paper's. That holds for all four. At the default contact (analytic wall, direct solve,
// creep) the robot also tracks the fourth case (0.3 m/s up a vertical pipe). With the earlier
// rigid-Coulomb contact (stated in Fig6RigidCoulomb) it does not survive it: it tracks 0.3 m/s for
// about 0.3 s, then a lower wheel loses its grip and the attitude is lost; the tests pin both.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "inpipe/analysis/fig6.hpp"
#include "inpipe/config/load.hpp"

namespace inpipe::analysis {
namespace {

// The four runs once for all tests (the 2 x 2 grid is the paper's four cases).
class Fig6 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TorqueOptions options;
    options.grid_points = 2;
    report_ = new TorqueReport(compute_torques(config::default_scenario(), options));
    for (const TorqueCase& c : report_->cases)
      std::printf("[figures] %.1f m/s %2.0f deg: sim %.4f (%.4f %.4f %.4f) model %.4f paper %.2f N m; friction "
                  "needed %.3f (eq. 4 press: %.3f) of %.2f; %s %s\n",
                  c.speed_mps, c.slope_deg, c.sim_torque_Nm, c.sim_torque_per_wheel_Nm[0],
                  c.sim_torque_per_wheel_Nm[1], c.sim_torque_per_wheel_Nm[2], c.model_torque_Nm, *c.paper_torque_Nm,
                  c.friction_needed, c.friction_needed_model, c.friction_assumed, c.outcome.c_str(),
                  c.outcome_detail.c_str());
  }
  static void TearDownTestSuite() { delete report_; }
  static const TorqueCase& paper_case(double speed_mps, double slope_deg) {
    for (const TorqueCase& c : report_->cases)
      if (c.speed_mps == speed_mps && c.slope_deg == slope_deg) return c;
    throw std::logic_error("no such case");
  }
  static TorqueReport* report_;
};
TorqueReport* Fig6::report_ = nullptr;

void expect_within_15_percent_of_the_paper(const TorqueCase& c) {
  ASSERT_TRUE(c.paper_torque_Nm.has_value());
  EXPECT_NEAR(c.sim_torque_Nm, *c.paper_torque_Nm, 0.15 * *c.paper_torque_Nm);
  // The model's trim and the simulation agree much more closely than either with the paper.
  EXPECT_NEAR(c.sim_torque_Nm, c.model_torque_Nm, 0.02 * c.model_torque_Nm);
}

TEST_F(Fig6, TheGridIsThePapersFourCases) {
  ASSERT_EQ(report_->cases.size(), 4u);
  ASSERT_EQ(report_->grid.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(report_->cases[i].speed_mps, kPaperTorques[i].speed_mps);
    EXPECT_EQ(report_->cases[i].slope_deg, kPaperTorques[i].slope_deg);
    EXPECT_EQ(*report_->cases[i].paper_torque_Nm, kPaperTorques[i].torque_Nm);
  }
  // The drag of the fitted flow is the paper's two points (Sec. IV-C: 6.3 N stopped, 18 N at 0.3 m/s).
  EXPECT_NEAR(paper_case(0.0, 0.0).drag_N, 6.3, 1e-9);
  EXPECT_NEAR(paper_case(0.3, 0.0).drag_N, 18.0, 1e-9);
}

TEST_F(Fig6, StoppedOnTheLevel) {
  const TorqueCase& c = paper_case(0.0, 0.0);
  EXPECT_EQ(c.outcome, "holding") << c.outcome_detail;
  expect_within_15_percent_of_the_paper(c);
  // The model's trim is tau = F_D r_w / 3 = 6.3 x 0.052 / 3 = 0.1092 N m (its normal-force
  // moments only shift torque between the wheels).
  EXPECT_NEAR(c.model_torque_Nm, 0.1092, 1e-4);
  // The upper wheel presses less (V stance) and carries less torque than the lower two.
  EXPECT_LT(c.sim_torque_per_wheel_Nm[0], c.sim_torque_per_wheel_Nm[1]);
  EXPECT_LT(c.sim_torque_per_wheel_Nm[0], c.sim_torque_per_wheel_Nm[2]);
  EXPECT_LT(c.friction_needed, c.friction_assumed);
  EXPECT_NEAR(c.window_to_s - c.window_from_s, report_->hold_s, 1e-9);
}

TEST_F(Fig6, DrivingOnTheLevelAt0p3) {
  const TorqueCase& c = paper_case(0.3, 0.0);
  EXPECT_EQ(c.outcome, "tracking") << c.outcome_detail;
  expect_within_15_percent_of_the_paper(c);
  EXPECT_NEAR(c.model_torque_Nm, 18.0 * 0.052 / 3.0, 1e-4);  // 0.312 N m
  EXPECT_NEAR(c.mean_speed_mps, 0.3, 0.01);
  EXPECT_LT(c.friction_needed, c.friction_assumed);
}

TEST_F(Fig6, StoppedInAVerticalPipeHoldsOnlyBecauseTheTrailingArmsSelfEnergize) {
  const TorqueCase& c = paper_case(0.0, 90.0);
  EXPECT_EQ(c.outcome, "holding") << c.outcome_detail;
  expect_within_15_percent_of_the_paper(c);
  // (6.3 + 0.64 x 9.81) x 0.052 / 3 = 12.5784 x 0.052 / 3 = 0.2180 N m.
  EXPECT_NEAR(c.traction_needed_N, 12.5784, 1e-3);
  EXPECT_NEAR(c.model_torque_Nm, 0.2180, 1e-4);
  // With the paper's statics (eq. 4: three upper-arm presses, no radial weight) the wheels would
  // need more friction than they have; the simulated press is about twice eq. (4)'s.
  EXPECT_GT(c.friction_needed_model, c.friction_assumed);
  EXPECT_LT(c.friction_needed, c.friction_assumed);
  EXPECT_GT(c.wheel_normal_force_N, 1.5 * c.model_normal_force_N);
}

TEST_F(Fig6, DrivingUpAVerticalPipeAt0p3TracksAtTheDefaultContact) {
  const TorqueCase& c = paper_case(0.3, 90.0);
  EXPECT_EQ(c.outcome, "tracking") << c.outcome_detail;
  expect_within_15_percent_of_the_paper(c);
  EXPECT_NEAR(c.model_torque_Nm, 0.4208, 1e-4);  // (18 + 6.2784) x 0.052 / 3
  EXPECT_NEAR(c.mean_speed_mps, 0.3, 0.01);
  // The simulated (self-energized) press carries the 24.3 N that eq. (4)'s could not.
  EXPECT_GT(c.friction_needed_model, 2.0 * c.friction_assumed);
  EXPECT_LT(c.friction_needed, c.friction_assumed);
}

// The fourth case with the earlier default contact, stated (meshed wall, Bullet's solver with 30
// iterations, rigid Coulomb): the finding below is that contact's.
TorqueCase rigid_coulomb_case(double speed_mps, double slope_deg) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.wall_model = config::WallModel::mesh;
  sc.pipe.wheel_lateral = physics::WheelLateralModel{physics::WheelLateral::coulomb};
  sc.sim.contact_solver = config::ContactSolver::bullet;
  sc.sim.solver_iterations = 30;
  TorqueCase c = run_torque_case(sc, speed_mps, slope_deg, TorqueOptions{}.hold_s);
  for (const PaperTorque& p : kPaperTorques)
    if (p.speed_mps == speed_mps && p.slope_deg == slope_deg) c.paper_torque_Nm = p.torque_Nm;
  return c;
}

TEST(Fig6RigidCoulomb, DrivingUpAVerticalPipeAt0p3LosesAWheelsGrip) {
  const TorqueCase c = rigid_coulomb_case(0.3, 90.0);
  // It reaches 0.3 m/s, tracks it briefly, then a lower wheel slips for good and the attitude goes.
  EXPECT_EQ(c.outcome, "unstable") << c.outcome_detail;
  EXPECT_TRUE(c.reached_reference);
  ASSERT_TRUE(c.grip_lost_s.has_value());
  EXPECT_TRUE(c.grip_lost_wheel == 2 || c.grip_lost_wheel == 3) << c.grip_lost_wheel;
  EXPECT_GT(c.window_to_s - c.window_from_s, 0.1);  // the torque is measured at speed, before the slip
  // While it lasts, the torque is the paper's (and the model's): (18 + 6.2784) x 0.052 / 3 = 0.4208 N m.
  expect_within_15_percent_of_the_paper(c);
  EXPECT_NEAR(c.model_torque_Nm, 0.4208, 1e-4);
  // By eq. (4)'s press the springs could not carry 24.3 N at all (friction 1.7 needed). The
  // simulated press is higher (self-energizing), and on average would suffice; the lower wheels'
  // share does not: their press swings between them and one slips.
  EXPECT_GT(c.friction_needed_model, 2.0 * c.friction_assumed);
  EXPECT_LT(c.friction_needed, c.friction_assumed);
  EXPECT_GT(std::max(c.wheel_friction_use[1], c.wheel_friction_use[2]), 0.75);
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST_F(Fig6, JsonSchema) {
  const nlohmann::json j = nlohmann::json::parse(torques_json(*report_));
  ASSERT_TRUE(j.contains("cases") && j.contains("grid"));
  ASSERT_EQ(j["cases"].size(), 4u);
  ASSERT_EQ(j["grid"].size(), 4u);
  for (const auto* list : {&j["cases"], &j["grid"]})
    for (const auto& c : *list) {
      const std::set<std::string> k = keys(c);
      for (const char* key : {"speed_mps", "slope_deg", "drag_N", "sim_torque_Nm", "model_torque_Nm",
                              "paper_torque_Nm", "friction_needed", "friction_assumed", "outcome",
                              "sim_torque_per_wheel_Nm", "model_torque_per_wheel_Nm"})
        EXPECT_TRUE(k.count(key)) << key;
      EXPECT_EQ(c["sim_torque_per_wheel_Nm"].size(), 3u);
      EXPECT_TRUE(c["outcome"].is_string());
    }
  EXPECT_EQ(j["cases"][1]["paper_torque_Nm"], 0.22);
}

TEST(Fig6Scenario, StoppedHoldsForTheWholeRunAndMovingNeverReachesItsGoal) {
  const config::Scenario base = config::default_scenario();
  const config::Scenario stopped = torque_scenario(base, 0.0, 90.0, 3.0);
  EXPECT_EQ(stopped.start.settle_s, base.monitor.transient_s + 3.0);
  EXPECT_EQ(stopped.goal.timeout_s, stopped.start.settle_s);
  EXPECT_NEAR(stopped.pipe.inclination_rad, M_PI / 2, 1e-12);
  const config::Scenario moving = torque_scenario(base, 0.3, 0.0, 3.0);
  EXPECT_EQ(moving.goal.speed_mps, 0.3);
  const double drive_s = moving.goal.timeout_s - moving.start.settle_s;
  EXPECT_GE(drive_s, 0.3 / moving.goal.acceleration_mps2 + 3.0);
  EXPECT_GT(moving.goal.distance_m, 0.3 * drive_s);
  EXPECT_GT(moving.pipe.length_m, moving.start.axial_position_m + moving.goal.distance_m);
}

}  // namespace
}  // namespace inpipe::analysis
