// The settled V stance (sim::v_stance) and the arm-to-wall solution (sim::arm_touching_wall)
// against geometry worked by hand for the default robot (robots/smartcrawler.yaml, 14in arm
// module) in the default 14 in pipe. The reference numbers below are hand arithmetic, not output
// of the code under test.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/stance.hpp"

namespace inpipe::sim {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// ---- Hand computation (mm unless stated) -------------------------------------------------------
// Robot file: arm a = 82, wheel r_w = 52, pivot 55 ahead of the body centre, 14in module pivot
// radius R_p = 80; spring t = 13, a = 82; theta range 20-66 deg.
// Stops (beta from theta: tan theta = (t + a cos beta) / (a sin beta)  <=>
//        cos(beta + theta) = -(t/a) cos theta, beta + theta in (90, 180) deg):
//   fold stop  theta = 66 deg: (13/82) cos 66 = 0.15853659 x 0.40673664 = 0.06448264
//              beta + theta = acos(-0.06448264) = 93.697148 deg -> beta_min = 27.697148 deg
//   raised stop theta = 20 deg: (13/82) cos 20 = 0.15853659 x 0.93969262 = 0.14897564
//              beta + theta = acos(-0.14897564) = 98.567569 deg -> beta_max = 78.567569 deg
// Pipe: 14 in, R = 177.8; the 64-gon mesh's facets lie at R cos(pi/64) = 177.8 x 0.99879546
//   = 177.585832 (the stance uses this facet-inscribed radius, see sim/assets.cpp).
//   rc = R - r_w = 125.585832 (wheel-centre circle).
// Lower arms (mu = 120, 240 deg) on the fold stop: reach a_low = R_p + a sin(beta_min)
//   = 80 + 82 x 0.46479798 = 80 + 38.113434 = 118.113434.
// The body sags by s below the axis; a lower wheel centre at a_low (cos mu, sin mu) - s y, with
// cos mu = -1/2, lies on the wheel-centre circle when
//   (-a_low/2 - s)^2 + 3 a_low^2 / 4 = a_low^2 + a_low s + s^2 = rc^2
//   s = (-a_low + sqrt(4 rc^2 - 3 a_low^2)) / 2
//   4 rc^2 = 4 x 15771.8012 = 63087.2049;  3 a_low^2 = 3 x 13950.7833 = 41852.3499
//   sqrt(21234.8550) = 145.721841  ->  s = (145.721841 - 118.113434) / 2 = 13.804204
// Upper arm (mu = 0) reach: h = rc - R_p + s = 125.585832 - 80 + 13.804204 = 59.390036
//   beta_1 = asin(h / a) = asin(0.72426873) = 46.408049 deg = 0.80997325 rad.
// Against the true circle (R = 177.8, rc = 125.8) the same steps give s = 14.172734 and
//   h = 59.972734, beta_1 = asin(0.73137481) = 47.001773 deg.
// The pipe radii this module spans: too small when a_low > rc, i.e. R < a_low + r_w = 170.113434
// (13.39 in); too large when h > a sin(beta_max) = 82 x 0.98015914 = 80.373049, which (solving
// rc - R_p + s(rc) = 80.373049) is R > 185.556 (14.61 in).
constexpr double kBetaMin = 27.697148 * kPi / 180.0;
constexpr double kBetaMax = 78.567569 * kPi / 180.0;
constexpr double kFacetRadius_m = 0.177585832;
constexpr double kSag_m = 0.013804204;
constexpr double kBetaUpper_rad = 0.80997325;

// The geometry by hand (not from build_assets), on the facet-inscribed radius unless given.
StanceGeometry hand_geometry(double pipe_radius_m = kFacetRadius_m) {
  StanceGeometry g;
  g.pipe_radius_m = pipe_radius_m;
  g.pivot_radius_m = 0.080;
  g.pivot_axial_offset_m = 0.055;
  g.arm_length_m = 0.082;
  g.wheel_radius_m = 0.052;
  g.beta_min_rad = kBetaMin;
  g.beta_max_rad = kBetaMax;
  return g;
}

Vector3d radial(int i) {
  const double mu = 2.0 * kPi / 3.0 * i;
  return Vector3d(0.0, std::cos(mu), std::sin(mu));
}
// Wheel centre in the body frame, by hand: O_i + a (-cos beta, 0, 0) + a sin(beta) u_i.
Vector3d hand_wheel_B(int i, double beta) {
  return Vector3d(0.055, 0.0, 0.0) + 0.080 * radial(i) +
         0.082 * (Vector3d(-std::cos(beta), 0.0, 0.0) + std::sin(beta) * radial(i));
}
double from_axis(const Vector3d& p) { return std::hypot(p.y(), p.z()); }

Eigen::Isometry3d pipe_pose(double roll, double pitch, double yaw, const Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(roll, Vector3d::UnitX()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                Eigen::AngleAxisd(yaw, Vector3d::UnitZ()))
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

// ------------------------------------------------------------------------------------------------
TEST(Stance, DefaultRobotIn14InchPipeMatchesTheHandComputation) {
  const Stance s = v_stance(hand_geometry());
  ASSERT_TRUE(s.feasible) << s.reason;
  EXPECT_NEAR(s.sag_m, kSag_m, 2e-9);
  EXPECT_NEAR(s.beta_rad[0], kBetaUpper_rad, 1e-8);
  EXPECT_NEAR(s.beta_rad[0] * 180.0 / kPi, 46.408049, 1e-6);
  EXPECT_DOUBLE_EQ(s.beta_rad[1], kBetaMin);
  EXPECT_DOUBLE_EQ(s.beta_rad[2], kBetaMin);
  // The defining property, checked directly: with the body centre at (0, -sag, 0), every wheel
  // centre lies on the wheel-centre circle rc = R - r_w.
  const double rc = kFacetRadius_m - 0.052;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(from_axis(Vector3d(0.0, -s.sag_m, 0.0) + hand_wheel_B(i, s.beta_rad[i])), rc, 1e-12)
        << "wheel " << i;
}

TEST(Stance, AgainstTheTrueCircle) {
  const Stance s = v_stance(hand_geometry(0.1778));
  ASSERT_TRUE(s.feasible) << s.reason;
  EXPECT_NEAR(s.sag_m, 0.014172734, 2e-9);
  EXPECT_NEAR(s.beta_rad[0] * 180.0 / kPi, 47.001773, 1e-6);
}

// build_assets derives the same geometry from the robot file: the stops from the spring's theta
// range, the 14in module, and the pipe radius the wheels touch -- the true circle with the default
// analytic wall, the facet-inscribed radius of the 64-gon mesh with pipe.wall_model: mesh.
TEST(Stance, DefaultAssetsUseTheHandGeometry) {
  const Assets a = build_assets(config::default_scenario());
  ASSERT_EQ(a.scenario.pipe.wall_model, config::WallModel::analytic);
  const StanceGeometry& g = a.stance_geometry;
  EXPECT_EQ(a.arm_module.name, "14in");
  EXPECT_NEAR(g.pipe_radius_m, 0.1778, 1e-9);
  EXPECT_NEAR(g.pivot_radius_m, 0.080, 1e-15);
  EXPECT_NEAR(g.pivot_axial_offset_m, 0.055, 1e-15);
  EXPECT_NEAR(g.arm_length_m, 0.082, 1e-15);
  EXPECT_NEAR(g.wheel_radius_m, 0.052, 1e-15);
  EXPECT_NEAR(g.beta_min_rad, kBetaMin, 1e-8);
  EXPECT_NEAR(g.beta_max_rad, kBetaMax, 1e-8);
  ASSERT_TRUE(a.stance.feasible);
  EXPECT_NEAR(a.stance.sag_m, 0.014172734, 2e-9);
  EXPECT_NEAR(a.stance.beta_rad[0] * 180.0 / kPi, 47.001773, 1e-6);
}

TEST(Stance, MeshedWallAssetsUseTheFacetRadius) {
  config::Scenario sc = config::default_scenario();
  sc.pipe.wall_model = config::WallModel::mesh;
  const Assets a = build_assets(sc);
  const StanceGeometry& g = a.stance_geometry;
  EXPECT_EQ(a.arm_module.name, "14in");
  EXPECT_NEAR(g.pipe_radius_m, kFacetRadius_m, 1e-9);
  EXPECT_NEAR(g.pivot_radius_m, 0.080, 1e-15);
  EXPECT_NEAR(g.pivot_axial_offset_m, 0.055, 1e-15);
  EXPECT_NEAR(g.arm_length_m, 0.082, 1e-15);
  EXPECT_NEAR(g.wheel_radius_m, 0.052, 1e-15);
  EXPECT_NEAR(g.beta_min_rad, kBetaMin, 1e-8);
  EXPECT_NEAR(g.beta_max_rad, kBetaMax, 1e-8);
  ASSERT_TRUE(a.stance.feasible);
  EXPECT_NEAR(a.stance.sag_m, kSag_m, 2e-9);
  EXPECT_NEAR(a.stance.beta_rad[0], kBetaUpper_rad, 1e-8);
}

// The module spans R in [170.113, 185.556] mm (hand computation above).
TEST(Stance, RefusesTooSmallAndTooLargePipes) {
  {
    const Stance s = v_stance(hand_geometry(0.165));
    EXPECT_FALSE(s.feasible);
    EXPECT_NE(s.reason.find("too small"), std::string::npos) << s.reason;
  }
  {
    const Stance s = v_stance(hand_geometry(0.170));  // just below 170.113
    EXPECT_FALSE(s.feasible);
    EXPECT_NE(s.reason.find("too small"), std::string::npos) << s.reason;
  }
  {
    const Stance s = v_stance(hand_geometry(0.1702));  // just above: feasible, barely sagging
    EXPECT_TRUE(s.feasible) << s.reason;
    EXPECT_GT(s.sag_m, 0.0);
    EXPECT_LT(s.sag_m, 2e-4);
  }
  {
    const Stance s = v_stance(hand_geometry(0.1855));  // just below 185.556: feasible, near the raised stop
    EXPECT_TRUE(s.feasible) << s.reason;
    EXPECT_GT(s.beta_rad[0], kBetaMax - 0.05);
    EXPECT_LE(s.beta_rad[0], kBetaMax);
  }
  for (const double R : {0.1857, 0.20, 0.25}) {
    const Stance s = v_stance(hand_geometry(R));
    EXPECT_FALSE(s.feasible) << "R = " << R;
    EXPECT_NE(s.reason.find("too large"), std::string::npos) << s.reason;
  }
}

// ------------------------------------------------------------------------------------------------
// arm_touching_wall: for a tilted, off-axis body the returned angle puts the wheel centre on the
// wheel-centre circle (the distance computed here from the hand kinematics).
TEST(StanceArmTouchingWall, TiltedBodyWheelCentreOnTheWheelCircle) {
  const StanceGeometry g = hand_geometry();
  const double rc = g.pipe_radius_m - g.wheel_radius_m;
  // Closer to the axis than the settled sag, so that every arm must rise off its fold stop.
  const Eigen::Isometry3d poses[] = {pipe_pose(0.1, 0.05, -0.08, Vector3d(0.3, -0.004, 0.002)),
                                     pipe_pose(-0.4, -0.03, 0.06, Vector3d(-1.0, 0.001, -0.003)),
                                     pipe_pose(2.0, 0.02, 0.02, Vector3d(0.0, 0.0, 0.0))};
  for (const auto& X_PB : poses) {
    for (int i = 0; i < 3; ++i) {
      SCOPED_TRACE(testing::Message() << "arm " << i);
      const ArmSolution sol = arm_touching_wall(g, X_PB, i);
      EXPECT_TRUE(sol.touching);
      EXPECT_EQ(sol.penetration_m, 0.0);
      EXPECT_GT(sol.beta_rad, g.beta_min_rad);
      EXPECT_LT(sol.beta_rad, g.beta_max_rad);
      const double d = from_axis(X_PB * hand_wheel_B(i, sol.beta_rad));
      EXPECT_NEAR(d, rc, 1e-9);
      // Documented: the side of the bracket just short of the wall (by the module's own kinematics).
      EXPECT_GT(rc - from_axis(X_PB * wheel_centre_B(g, i, sol.beta_rad)), 0.0);
    }
  }
}

// A body pushed 30 mm up: the upper wheel is inside the wall even folded. Identity rotation, by
// hand: the folded wheel centre is at y = 30 + 118.113434 = 148.113434 mm from the axis, so the
// penetration is 148.113434 - 125.585832 = 22.527602 mm.
TEST(StanceArmTouchingWall, ReportsPenetrationWhenTheArmCannotFoldEnough) {
  const StanceGeometry g = hand_geometry();
  const double rc = g.pipe_radius_m - g.wheel_radius_m;
  {
    const ArmSolution sol = arm_touching_wall(g, pipe_pose(0, 0, 0, Vector3d(0.0, 0.030, 0.0)), 0);
    EXPECT_FALSE(sol.touching);
    EXPECT_DOUBLE_EQ(sol.beta_rad, g.beta_min_rad);
    EXPECT_NEAR(sol.penetration_m, 0.022527602, 1e-9);
  }
  {
    const Eigen::Isometry3d X_PB = pipe_pose(0.3, 0.04, -0.05, Vector3d(0.0, 0.025, 0.01));
    const ArmSolution sol = arm_touching_wall(g, X_PB, 0);
    EXPECT_FALSE(sol.touching);
    EXPECT_DOUBLE_EQ(sol.beta_rad, g.beta_min_rad);
    EXPECT_NEAR(sol.penetration_m, from_axis(X_PB * hand_wheel_B(0, g.beta_min_rad)) - rc, 1e-12);
    EXPECT_GT(sol.penetration_m, 0.01);
  }
}

// A body pushed 40 mm down: the upper wheel cannot reach the wall even raised
// (40 mm below: 80 + 80.373 - 40 = 120.373 < 125.586 mm).
TEST(StanceArmTouchingWall, ReportsTheRaisedStopWhenTheWheelCannotReach) {
  const StanceGeometry g = hand_geometry();
  const ArmSolution sol = arm_touching_wall(g, pipe_pose(0, 0, 0, Vector3d(0.0, -0.040, 0.0)), 0);
  EXPECT_FALSE(sol.touching);
  EXPECT_DOUBLE_EQ(sol.beta_rad, g.beta_max_rad);
  EXPECT_EQ(sol.penetration_m, 0.0);
}

// sim::wheel_centre_B and pivot_B against the hand formula.
TEST(Stance, BodyFrameKinematicsMatchTheHandFormula) {
  const StanceGeometry g = hand_geometry();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((pivot_B(g, i) - (Vector3d(0.055, 0, 0) + 0.080 * radial(i))).norm(), 1e-16);
    for (const double beta : {kBetaMin, 0.7, 1.0, kBetaMax})
      EXPECT_LT((wheel_centre_B(g, i, beta) - hand_wheel_B(i, beta)).norm(), 1e-16);
  }
  // Arm 0 at 30 deg: (55 - 82 cos 30, 80 + 82 sin 30, 0) = (-16.0140831, 121, 0) mm.
  EXPECT_LT((wheel_centre_B(g, 0, kPi / 6) - Vector3d(-0.0160140831, 0.121, 0.0)).norm(), 1e-10);
}

}  // namespace
}  // namespace inpipe::sim
