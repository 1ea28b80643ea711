// The robot description export writes from: against sim's stance geometry (wheel centres), the
// paper's spring (eq. 3: the anchors' distance is L(beta)) and the composite mass properties
// (eq. 13-15 through robot::combine, and the hand total 0.40 + 3 x (0.05 + 0.03) kg).
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/config/load.hpp"
#include "inpipe/export/description.hpp"
#include "inpipe/export/export.hpp"
#include "inpipe/robot/mass_properties.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::exporter {
namespace {

const std::string kRepo = INPIPE_SOURCE_DIR;

TEST(Description, WheelCentresAreTheStanceGeometrys) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const RobotDescription d = describe_robot(a);
  for (int i = 0; i < 3; ++i)
    for (double beta : {d.beta_min_rad, d.arms[i].beta_stance_rad, d.beta_max_rad}) {
      const Eigen::Vector3d wc = d.arms[i].pivot_B + d.arm_length_m * arm_direction_B(d.arms[i], beta);
      EXPECT_LT((wc - sim::wheel_centre_B(a.stance_geometry, i, beta)).norm(), 1e-12) << "arm " << i + 1;
      // Turning the beta = 0 arm by beta about the hinge axis gives the arm at beta (the joint's sense).
      const Eigen::Vector3d turned = Eigen::AngleAxisd(beta, d.arms[i].hinge_axis_B) * arm_direction_B(d.arms[i], 0.0);
      EXPECT_LT((turned - arm_direction_B(d.arms[i], beta)).norm(), 1e-12);
    }
}

TEST(Description, SpringAnchorsAreEq3sLength) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const RobotDescription d = describe_robot(a);
  EXPECT_NEAR(d.spring_rest_length_m, std::sqrt(0.082 * 0.082 - 0.013 * 0.013), 1e-12);  // sqrt(a^2 - t^2)
  for (int i = 0; i < 3; ++i)
    for (double deg : {27.7, 45.0, 60.0, 78.6}) {
      const double beta = deg * M_PI / 180.0;
      const Eigen::Vector3d B = d.arms[i].pivot_B + d.arm_length_m * arm_direction_B(d.arms[i], beta);
      EXPECT_NEAR((B - d.arms[i].spring_anchor_base_B).norm(), robot::spring_length_m(a.spring, beta), 1e-12);
    }
}

TEST(Description, BodiesAddUpToTheRigidBodyModelsMassProperties) {
  for (const char* robot : {"robots/smartcrawler.yaml", "robots/smartcrawler_9in.yaml"}) {
    const sim::Assets a = sim::build_assets(export_scenario(kRepo + "/" + robot, std::nullopt, std::nullopt));
    const RobotDescription d = describe_robot(a);
    std::vector<robot::MassComponent> parts;
    const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
    parts.push_back(robot::make_component(d.hull.mass_kg, d.hull.inertia_kgm2, I3, d.hull.com));
    for (int i = 0; i < 3; ++i) {
      const double beta = d.arms[i].beta_stance_rad;
      const Inertial arm = arm_inertial(d, i, beta), wheel = wheel_inertial(d, i);
      parts.push_back(robot::make_component(arm.mass_kg, arm.inertia_kgm2, I3, d.arms[i].pivot_B + arm.com));
      parts.push_back(robot::make_component(wheel.mass_kg, wheel.inertia_kgm2, I3,
                                            d.arms[i].pivot_B + d.arm_length_m * arm_direction_B(d.arms[i], beta)));
    }
    const robot::MassProperties whole = robot::combine(parts);
    EXPECT_NEAR(whole.mass_kg, 0.40 + 3 * (0.05 + 0.03), 1e-12) << robot;
    EXPECT_LT((whole.inertia_about_com_kgm2 - a.model.inertia_G_kgm2).norm(), 1e-12 * a.model.inertia_G_kgm2.norm()) << robot;
  }
}

TEST(ExportScenario, PicksAPipeTheRobotSpans) {
  const config::Scenario def = export_scenario(kRepo + "/robots/smartcrawler.yaml", std::nullopt, std::nullopt);
  EXPECT_NEAR(def.pipe.inner_diameter_m, 14 * 0.0254, 1e-12);
  const config::Scenario small = export_scenario(kRepo + "/robots/smartcrawler_9in.yaml", std::nullopt, std::nullopt);
  EXPECT_NEAR(small.pipe.inner_diameter_m, 9 * 0.0254, 1e-12);
  EXPECT_EQ(sim::build_assets(small).arm_module.name, "9in");
  EXPECT_THROW(export_scenario(kRepo + "/robots/smartcrawler.yaml", std::nullopt, 30.0), InputError);
  EXPECT_THROW(export_scenario(kRepo + "/robots/smartcrawler.yaml", kRepo + "/benches/scenarios/default.yaml", 14.0),
               InputError);
}

}  // namespace
}  // namespace inpipe::exporter
