// Full-loop runs of the Bullet robot with the LQR stabilizer (issue: the robot in a pipe).
// The criteria are the paper's experiments (stabilizing angles within +-2 deg while tracking
// 0.1-0.3 m/s) and the issue's: speed error under 5%, all three wheels in contact > 99% of ticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

struct DriveCase {
  double diameter_in;
  double speed_mps;
  double incline_deg;
};

std::string name_of(const testing::TestParamInfo<DriveCase>& info) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "D%.0fin_v%.0fcm_s_incline%.0fdeg", info.param.diameter_in,
                info.param.speed_mps * 100, info.param.incline_deg);
  return buf;
}

// The earlier default contact, stated: the meshed wall, Bullet's solver with 30 iterations and the
// rigid-Coulomb lateral law (the default is the analytic wall, the direct solve and the creep law).
void state_rigid_coulomb(config::Scenario& sc) {
  sc.pipe.wall_model = config::WallModel::mesh;
  sc.pipe.wheel_lateral = physics::WheelLateralModel{physics::WheelLateral::coulomb};
  sc.sim.contact_solver = config::ContactSolver::bullet;
  sc.sim.solver_iterations = 30;
}

sim::RunResult drive(const DriveCase& c, double wheel_friction, bool rigid_coulomb = false) {
  config::Scenario sc = config::default_scenario();
  if (rigid_coulomb) state_rigid_coulomb(sc);
  sc.robot.wheel_friction = wheel_friction;
  sc.pipe.inner_diameter_m = c.diameter_in * 0.0254;
  sc.pipe.inclination_rad = deg2rad(c.incline_deg);
  sc.goal.speed_mps = c.speed_mps;
  sc.goal.timeout_s = sc.start.settle_s + sc.goal.distance_m / c.speed_mps + 10.0;
  const sim::Assets assets = sim::build_assets(sc);
  const sim::RunResult r = sim::run(assets);
  std::printf("[figures] D=%.0f in v=%.2f m/s incline=%.0f deg wheel friction %.2f: %s, speed %.5f m/s "
              "(error %.3f%%), max |pitch| %.3f deg, max |yaw| %.3f deg, contact %.4f/%.4f/%.4f, module %s\n",
              c.diameter_in, c.speed_mps, c.incline_deg, wheel_friction, sim::to_string(r.outcome).c_str(),
              r.mean_speed_mps, 100 * r.speed_error_fraction, r.max_abs_pitch_deg, r.max_abs_yaw_deg,
              r.contact_fraction[0], r.contact_fraction[1], r.contact_fraction[2], r.arm_module.c_str());
  return r;
}

void expect_passed_stabilized(const sim::RunResult& r) {
  EXPECT_EQ(r.outcome, sim::Outcome::passed) << r.outcome_detail;
  EXPECT_GE(r.distance_m, 3.0);
  EXPECT_LT(r.speed_error_fraction, 0.05);
  EXPECT_LE(r.max_abs_pitch_deg, 2.0);
  EXPECT_LE(r.max_abs_yaw_deg, 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_GT(r.contact_fraction[i], 0.99) << "wheel " << i + 1;
}

// The robot file's wheel friction (0.6, assumed). A function, not a global: the embedded default
// is itself a static of another translation unit.
double file_friction() { return config::default_scenario().robot.wheel_friction; }

class Drive : public testing::TestWithParam<DriveCase> {};

TEST_P(Drive, PassesThreeMetresStabilized) { expect_passed_stabilized(drive(GetParam(), file_friction())); }

INSTANTIATE_TEST_SUITE_P(
    AtTheRobotFilesFriction, Drive,
    testing::Values(DriveCase{14, 0.1, 0}, DriveCase{14, 0.2, 0}, DriveCase{14, 0.3, 0}, DriveCase{14, 0.1, 30},
                    DriveCase{22, 0.1, 0}, DriveCase{22, 0.2, 0}, DriveCase{22, 0.3, 0}, DriveCase{22, 0.1, 30}),
    name_of);

// The whole matrix of the issue (both pipes, 0.1-0.3 m/s, 0 and 30 deg) with a wheel friction of
// 0.7 instead of the robot file's assumed 0.6: the stabilizer and speed tracking meet the
// criteria everywhere once the wheels can carry the traction.
class DriveWithMoreFriction : public testing::TestWithParam<DriveCase> {};

TEST_P(DriveWithMoreFriction, PassesThreeMetresStabilized) { expect_passed_stabilized(drive(GetParam(), 0.7)); }

INSTANTIATE_TEST_SUITE_P(
    WheelFriction0p7, DriveWithMoreFriction,
    testing::Values(DriveCase{14, 0.1, 0}, DriveCase{14, 0.2, 0}, DriveCase{14, 0.3, 0}, DriveCase{14, 0.1, 30},
                    DriveCase{14, 0.2, 30}, DriveCase{14, 0.3, 30}, DriveCase{22, 0.1, 0}, DriveCase{22, 0.2, 0},
                    DriveCase{22, 0.3, 0}, DriveCase{22, 0.1, 30}, DriveCase{22, 0.2, 30}, DriveCase{22, 0.3, 30}),
    name_of);

// Climbing 30 deg at 0.2 or 0.3 m/s against the fitted 0.43 m/s flow needs 13.1-17.6 N of drag
// plus 3.1 N of weight in traction. With the paper's springs and the assumed wheel friction 0.6 a
// lower wheel reaches its sliding limit, spins up, and the stabilizer loses the attitude. The lower
// wheels sit on their fold stops (the V stance), where Bullet's rigid contacts load them with a
// circumferential friction that the statically indeterminate stance leaves undetermined, so the
// limit found here is conservative (docs/physics-findings.md). These cases pin the finding.
class TractionLimited : public testing::TestWithParam<DriveCase> {};

TEST_P(TractionLimited, WheelSlipsAtTheAssumedFriction) {
  const DriveCase c = GetParam();
  const sim::RunResult r = drive(c, file_friction(), true);
  EXPECT_NE(r.outcome, sim::Outcome::passed);
  // The failure starts with a wheel slipping (rim speed 0.1 m/s above the body's) while the
  // attitude is still held (both angles under 2 deg).
  const double r_w = config::default_scenario().robot.wheel_radius_m;
  double slip_at_s = -1.0, tilt_at_s = -1.0;
  for (const auto& s : r.trajectory) {
    if (s.phase != "drive") continue;  // the settle phase's first ticks spin the free wheels
    for (int i = 0; i < 3; ++i)
      if (slip_at_s < 0.0 && s.wheel_rate_rad_s[i] * r_w - s.speed_mps > 0.1) slip_at_s = s.t_s;
    if (tilt_at_s < 0.0 && std::max(std::abs(s.pitch_rad), std::abs(s.yaw_rad)) > deg2rad(2.0)) tilt_at_s = s.t_s;
  }
  std::printf("[figures]   first wheel slip at %.2f s, attitude beyond 2 deg at %.2f s, speed reference then %.3f m/s\n",
              slip_at_s, tilt_at_s,
              std::min(c.speed_mps, config::default_scenario().goal.acceleration_mps2 *
                                        (slip_at_s - config::default_scenario().start.settle_s)));
  EXPECT_GT(slip_at_s, 0.0);
  EXPECT_GT(tilt_at_s, 0.0);
  EXPECT_LE(slip_at_s, tilt_at_s);
}

INSTANTIATE_TEST_SUITE_P(ThirtyDegreesFast, TractionLimited,
                         testing::Values(DriveCase{14, 0.2, 30}, DriveCase{14, 0.3, 30}, DriveCase{22, 0.2, 30},
                                         DriveCase{22, 0.3, 30}),
                         name_of);

// The same four climbs at the default contact (analytic wall, direct solve, creep lateral law):
// without the V stance's indeterminate circumferential friction the lower wheels' traction is not
// used up sideways, and the robot climbs where rigid Coulomb slipped (issue 16; the criteria are the
// Drive cases').
class ClimbsAtTheDefaultContact : public testing::TestWithParam<DriveCase> {};

TEST_P(ClimbsAtTheDefaultContact, PassesThreeMetresStabilized) {
  expect_passed_stabilized(drive(GetParam(), file_friction()));
}

INSTANTIATE_TEST_SUITE_P(ThirtyDegreesFast, ClimbsAtTheDefaultContact,
                         testing::Values(DriveCase{14, 0.2, 30}, DriveCase{14, 0.3, 30}, DriveCase{22, 0.2, 30},
                                         DriveCase{22, 0.3, 30}),
                         name_of);

// 9 in. The paper's robot (robots/smartcrawler.yaml) cannot span it: its smallest module (12 in,
// pivot 55 mm) folded onto the stop still reaches 55 + 82 sin(27.7 deg) + 52 = 145.1 mm from the
// axis (hand-computed from the file's values), beyond the 114.3 mm wall. The 9 in variant
// (robots/smartcrawler_9in.yaml) drives the clean pipe at 0.1 m/s against the fitted flow and is
// traction-limited at 0.2 m/s: a wheel slips before the attitude goes.
TEST(NineInch, ThePapersRobotIsRefusedWithItsReach) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.inner_diameter_m = 9 * 0.0254;
  try {
    sim::build_assets(sc);
    ADD_FAILURE() << "a 9 in pipe was accepted";
  } catch (const InputError& e) {
    const std::string m = e.detail();
    EXPECT_NE(m.find("no arm module of robot 'smartcrawler' spans"), std::string::npos) << m;
    // The 12 in module's reach, to the 0.1 mm the message prints.
    const double a = 0.082, t = 0.013, theta_max = deg2rad(66.0);
    const double beta_min = std::acos(-(t / a) * std::cos(theta_max)) - theta_max;
    char reach[32];
    std::snprintf(reach, sizeof reach, "%.1f", (0.055 + a * std::sin(beta_min) + 0.052) * 1e3);
    EXPECT_STREQ(reach, "145.1");
    EXPECT_NE(m.find("module 12in: the pipe is too small: folded onto their stop, the arms still reach 145.1"),
              std::string::npos) << m;
  }
}

sim::RunResult nine_inch_run(double speed_mps, bool rigid_coulomb = false) {
  config::Scenario sc = config::load_scenario_file(std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/straight_9in.yaml");
  if (rigid_coulomb) state_rigid_coulomb(sc);
  sc.goal.speed_mps = speed_mps;
  sc.goal.timeout_s = sc.start.settle_s + sc.goal.distance_m / speed_mps + 10.0;
  const sim::RunResult r = sim::run(sim::build_assets(sc));
  std::printf("[figures] 9 in variant at %.2f m/s: %s after %.2f m, max |pitch| %.3f deg, module %s\n", speed_mps,
              sim::to_string(r.outcome).c_str(), r.distance_m, r.max_abs_pitch_deg, r.arm_module.c_str());
  return r;
}

TEST(NineInch, TheVariantDrivesTheCleanPipeAtItsScenarioSpeed) {
  const sim::RunResult r = nine_inch_run(0.1);
  EXPECT_EQ(r.arm_module, "9in");
  expect_passed_stabilized(r);
}

// At the default contact the variant drives the clean pipe at 0.2 m/s as well (issue 16: the
// traction limit below is the rigid-Coulomb contact's).
TEST(NineInch, TheVariantDrivesAt0p2AtTheDefaultContact) {
  const sim::RunResult r = nine_inch_run(0.2);
  EXPECT_EQ(r.arm_module, "9in");
  expect_passed_stabilized(r);
}

// With rigid Coulomb on the meshed wall (stated; the earlier default).
TEST(NineInch, TheVariantIsTractionLimitedAgainstTheFlowAt0p2) {
  const sim::RunResult r = nine_inch_run(0.2, true);
  EXPECT_NE(r.outcome, sim::Outcome::passed);
  const double r_w = 0.030;  // robots/smartcrawler_9in.yaml
  double slip_at_s = -1.0, tilt_at_s = -1.0;
  for (const auto& s : r.trajectory) {
    if (s.phase != "drive") continue;
    for (int i = 0; i < 3; ++i)
      if (slip_at_s < 0.0 && s.wheel_rate_rad_s[i] * r_w - s.speed_mps > 0.1) slip_at_s = s.t_s;
    if (tilt_at_s < 0.0 && std::max(std::abs(s.pitch_rad), std::abs(s.yaw_rad)) > deg2rad(2.0)) tilt_at_s = s.t_s;
  }
  std::printf("[figures]   first wheel slip at %.2f s, attitude beyond 2 deg at %.2f s\n", slip_at_s, tilt_at_s);
  EXPECT_GT(slip_at_s, 0.0);
  EXPECT_GT(tilt_at_s, 0.0);
  EXPECT_LE(slip_at_s, tilt_at_s);
}

}  // namespace
}  // namespace inpipe
