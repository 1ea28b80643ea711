// Quadratic drag through the paper's two (inferred) points: 6.3 N at rest, 18 N at 0.3 m/s.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "inpipe/robot/drag.hpp"

namespace inpipe::robot {
namespace {

TEST(Drag, FitThroughThePapersPoints) {
  const QuadraticDrag d = fit_drag_through_two_points(0.0, 6.3, 0.3, 18.0);
  // By hand: r = sqrt(18 / 6.3) = sqrt(2.857143) = 1.690309
  //          v_flow = (0.3 - r * 0) / (r - 1) = 0.3 / 0.690309 = 0.434588 m/s
  //          c = 6.3 / v_flow^2 = 6.3 / 0.188867 = 33.3568 N s^2/m^2
  //          check: 33.3568 x (0.434588 + 0.3)^2 = 33.3568 x 0.539620 = 18.000 N
  std::printf("drag fit: v_flow %.6f m/s  c %.4f N s^2/m^2\n", d.flow_speed_mps, d.coeff_N_s2_per_m2);
  EXPECT_NEAR(d.flow_speed_mps, 0.434588, 1e-6);
  EXPECT_NEAR(d.coeff_N_s2_per_m2, 33.3568, 1e-4);
  EXPECT_NEAR(drag_against_flow_N(d, 0.0), 6.3, 1e-12);
  EXPECT_NEAR(drag_against_flow_N(d, 0.3), 18.0, 1e-12);
}

TEST(Drag, FitReproducesArbitraryPoints) {
  const double pts[][4] = {{0.1, 2.0, 0.5, 9.0}, {0.5, 9.0, 0.1, 2.0}, {-0.2, 0.5, 1.0, 40.0}};
  for (const auto& p : pts) {
    const QuadraticDrag d = fit_drag_through_two_points(p[0], p[1], p[2], p[3]);
    EXPECT_NEAR(drag_against_flow_N(d, p[0]), p[1], 1e-12 * p[1]);
    EXPECT_NEAR(drag_against_flow_N(d, p[2]), p[3], 1e-12 * p[3]);
  }
}

TEST(Drag, SignedLawOpposesRelativeMotion) {
  const double c = 33.3568;
  EXPECT_NEAR(drag_force_N(c, 0.5), -c * 0.25, 1e-12);   // moving forward through water: pushed back
  EXPECT_NEAR(drag_force_N(c, -0.5), c * 0.25, 1e-12);   // water overtaking: pushed forward
  EXPECT_EQ(drag_force_N(c, 0.0), 0.0);
  // Robot at rest in the fitted flow: v_rel = -v_flow, pushed downstream (negative) by 6.3 N.
  const QuadraticDrag d = fit_drag_through_two_points(0.0, 6.3, 0.3, 18.0);
  EXPECT_NEAR(drag_force_N(d.coeff_N_s2_per_m2, -d.flow_speed_mps), 6.3, 1e-12);
}

TEST(Drag, ImpossibleDataThrows) {
  EXPECT_THROW(fit_drag_through_two_points(0.0, 6.3, 0.0, 18.0), std::invalid_argument);   // same speed
  EXPECT_THROW(fit_drag_through_two_points(0.0, 6.3, 0.3, 6.3), std::invalid_argument);    // same force
  EXPECT_THROW(fit_drag_through_two_points(0.0, -1.0, 0.3, 18.0), std::invalid_argument);  // negative force
  EXPECT_THROW(fit_drag_through_two_points(0.0, 0.0, 0.3, 18.0), std::invalid_argument);   // zero force
  EXPECT_THROW(fit_drag_through_two_points(0.0, 18.0, 0.3, 6.3), std::invalid_argument);   // faster, less drag
  EXPECT_THROW(fit_drag_through_two_points(0.0, NAN, 0.3, 6.3), std::invalid_argument);
}

}  // namespace
}  // namespace inpipe::robot
