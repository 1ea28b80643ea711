// The reactive rescue's current threshold as build_assets derives it from the robot file's wheel
// motor (the winding current at the gearhead's continuous torque rating, sim/assets.cpp), against
// the hand computation I = tau_cont / (N eta k_t) + I0 for the default motor and the earlier one.
#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {
namespace {

const std::string kSource = INPIPE_SOURCE_DIR;

double threshold_with(const std::string& robot_file) {
  config::Scenario sc = config::default_scenario();
  if (!robot_file.empty()) sc.robot = config::load_robot_file(kSource + "/robots/" + robot_file);
  return build_assets(sc).rescue.current_threshold_A;
}

double threshold_of_scenario(const std::string& scenario) {
  return build_assets(config::load_scenario_file(kSource + "/benches/scenarios/" + scenario)).rescue.current_threshold_A;
}

// robots/smartcrawler.yaml: 0.6 N m, N = 29, eta = 0.75, k_t = 0.0117 N m/A, I0 = 0.05 A:
//   0.6 / (29 x 0.75 x 0.0117) + 0.05 = 0.6 / 0.254475 + 0.05 = 2.357795 + 0.05 = 2.407795 A.
TEST(RescueThreshold, TheDefaultMotorsCurrentAtItsContinuousRating) {
  EXPECT_NEAR(threshold_with(""), 2.407795, 1e-6);
  EXPECT_NEAR(threshold_with("smartcrawler.yaml"), 2.407795, 1e-6);  // the file the embedded one is
  // The 9 in variant (in its 9 in pipe) keeps the base file's motor; only its wheel is smaller.
  EXPECT_NEAR(threshold_of_scenario("straight_9in.yaml"), 2.407795, 1e-6);
}

// robots/smartcrawler_inconsistent_motor.yaml: 0.6 N m, N = 100, eta = 0.7, k_t = 0.0136 N m/A, I0 = 0.05 A:
//   0.6 / (100 x 0.7 x 0.0136) + 0.05 = 0.6 / 0.952 + 0.05 = 0.630252 + 0.05 = 0.680252 A, the value
//   control/rescue_machine.hpp was given by hand from that motor.
TEST(RescueThreshold, TheEarlierMotorGivesTheEarlierValue) {
  EXPECT_NEAR(threshold_with("smartcrawler_inconsistent_motor.yaml"), 0.680252, 1e-6);
  EXPECT_NEAR(control::RescueParams{}.current_threshold_A, 0.680, 1e-3);
}

}  // namespace
}  // namespace inpipe::sim
