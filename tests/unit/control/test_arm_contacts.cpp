// arm_contacts: the contacts from the arm angles and the circle through them, against a pipe wall
// placed by hand (a circle of known centre and radius) and the reach each arm needs to touch it.
#include <cmath>

#include <gtest/gtest.h>

#include "inpipe/control/arm_contacts.hpp"

namespace inpipe::control {
namespace {

// The arm angle whose wheel touches a wall of radius R centred at c (from the body axis) along the
// arm's direction u: |r u - c| = R gives r = u.c + sqrt((u.c)^2 - |c|^2 + R^2), and
// r = pivot + L sin(beta) + r_w.
double beta_touching(const ArmReachModel& m, int wheel, const Eigen::Vector2d& c, double R) {
  const double mu = 2.0 * M_PI / 3.0 * wheel;
  const Eigen::Vector2d u(std::cos(mu), std::sin(mu));
  const double uc = u.dot(c);
  const double r = uc + std::sqrt(uc * uc - c.squaredNorm() + R * R);
  return std::asin((r - m.pivot_radius_m - m.wheel_radius_m) / m.arm_length_m);
}

TEST(ArmContacts, CentredBodyEqualArms) {
  const ArmReachModel m;
  const double beta = 46.4 * M_PI / 180.0;
  const ArmContacts c = arm_contacts(m, {beta, beta, beta});
  const double reach = m.pivot_radius_m + m.arm_length_m * std::sin(beta) + m.wheel_radius_m;
  EXPECT_NEAR(c.centreline.norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.wall_radius_m, reach, 1e-12);
  EXPECT_NEAR(c.from_centreline[1].x(), reach * std::cos(2.0 * M_PI / 3.0), 1e-12);
  EXPECT_NEAR(c.from_centreline[1].y(), reach * std::sin(2.0 * M_PI / 3.0), 1e-12);
}

// The V stance: the body sags below the pipe's axis (12 mm) and a little sideways (2 mm) in a 14 in
// pipe (radius 0.1778 m); the arms' angles then differ, and the circle through the contacts finds
// the wall and the offset again.
TEST(ArmContacts, SaggingBodyFindsTheCentreline) {
  const ArmReachModel m;
  const double R = 0.1778;
  // The pipe's centre seen from the body axis: the body sags toward -y (arm 1 up, toward +y).
  const Eigen::Vector2d c(0.012, -0.002);
  std::array<double, 3> beta{};
  for (int i = 0; i < 3; ++i) beta[i] = beta_touching(m, i, c, R);
  EXPECT_GT(std::abs(beta[0] - beta[1]), 1e-3);  // not the symmetric case
  const ArmContacts a = arm_contacts(m, beta);
  EXPECT_NEAR(a.centreline.x(), c.x(), 1e-12);
  EXPECT_NEAR(a.centreline.y(), c.y(), 1e-12);
  EXPECT_NEAR(a.wall_radius_m, R, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.from_centreline[i].norm(), R, 1e-12) << i;
}

}  // namespace
}  // namespace inpipe::control
