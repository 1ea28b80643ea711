// The statics of a design against hand computations (the paper robot's numbers worked here from
// eq. 1-4 without the library) and against sim's V stance solver.
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/config/load.hpp"
#include "inpipe/design/statics.hpp"
#include "inpipe/sim/stance.hpp"

namespace {

using namespace inpipe;

const robot::RobotParams& paper() {
  static const robot::RobotParams r = config::load_robot_file(std::string(INPIPE_SOURCE_DIR) + "/robots/smartcrawler.yaml");
  return r;
}

// beta for a theta by bisection of tan(theta) = (t + a cos beta) / (a sin beta) (spring.hpp's
// definition), independent of robot::beta_from_theta_rad's closed form.
double beta_by_bisection(double t, double a, double theta) {
  double lo = 1e-9, hi = M_PI / 2;  // theta falls as beta grows
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (std::atan2(t + a * std::cos(mid), a * std::sin(mid)) > theta) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(DesignStatics, FoldedReachOfThePaperRobotByHand) {
  const double beta_min = beta_by_bisection(0.013, 0.082, 66.0 * M_PI / 180.0);
  EXPECT_NEAR(beta_min * 180.0 / M_PI, 27.7, 0.05);  // spring.hpp's header: beta in about [27.7, 78.6] deg
  const double hand = 0.080 + 0.082 * std::sin(beta_min) + 0.052;
  EXPECT_NEAR(design::folded_reach_m(paper(), "14in"), hand, 1e-9);
  EXPECT_NEAR(hand * 1000.0, 170.1, 0.05);  // the figure physics-findings section 8 quotes
}

TEST(DesignStatics, VStanceSpanByHandAndAgainstSimsStanceSolver) {
  // By hand (statics.hpp's closed form, worked with the numbers): c_f = 0.080 + 0.082 sin(27.7 deg),
  // c_max = 0.080 + 0.082 sin(beta at theta 20 deg), x = ((c_max + c_f/2)^2 + 0.75 c_f^2) / (2 (c_max + c_f/2)).
  const double cf = 0.080 + 0.082 * std::sin(beta_by_bisection(0.013, 0.082, 66.0 * M_PI / 180.0));
  const double cmax = 0.080 + 0.082 * std::sin(beta_by_bisection(0.013, 0.082, 20.0 * M_PI / 180.0));
  const double q = cmax + 0.5 * cf;
  const double x = (q * q + 0.75 * cf * cf) / (2 * q);
  const design::BoreSpan span = design::v_stance_span(paper(), "14in");
  EXPECT_NEAR(span.min_diameter_m, 2 * (cf + 0.052), 1e-9);
  EXPECT_NEAR(span.max_diameter_m, 2 * (x + 0.052), 1e-9);
  // physics-findings section 8 quotes 13.40-14.61 in (two decimals, from its own scan).
  EXPECT_NEAR(span.min_diameter_m / 0.0254, 13.40, 0.01);
  EXPECT_NEAR(span.max_diameter_m / 0.0254, 14.61, 0.01);
  // sim's V stance exists just inside the span and not just outside it.
  const auto geometry = [&](double d) {
    sim::StanceGeometry g;
    g.pipe_radius_m = 0.5 * d;
    g.pivot_radius_m = 0.080;
    g.pivot_axial_offset_m = paper().pivot_axial_offset_m;
    g.arm_length_m = paper().arm_length_m;
    g.wheel_radius_m = paper().wheel_radius_m;
    g.beta_min_rad = design::beta_min_rad(paper());
    g.beta_max_rad = design::beta_max_rad(paper());
    return g;
  };
  EXPECT_FALSE(sim::v_stance(geometry(span.min_diameter_m - 0.0004)).feasible);
  EXPECT_TRUE(sim::v_stance(geometry(span.min_diameter_m + 0.0004)).feasible);
  EXPECT_TRUE(sim::v_stance(geometry(span.max_diameter_m - 0.0004)).feasible);
  EXPECT_FALSE(sim::v_stance(geometry(span.max_diameter_m + 0.0004)).feasible);
  // The upper arm's angle in the 14 in pipe is sim's.
  const sim::Stance st = sim::v_stance(geometry(14 * 0.0254));
  EXPECT_NEAR(design::v_stance_upper_beta_rad(paper(), "14in", 14 * 0.0254), st.beta_rad[0], 1e-6);
}

TEST(DesignStatics, SteadyWheelTorqueAtRestIsFig6s) {
  // Standing in the fitted flow the drag is the paper's 6.3 N; a third on each 52 mm wheel.
  EXPECT_NEAR(design::steady_wheel_torque_Nm(paper(), 0.0), 6.3 * 0.052 / 3.0, 1e-9);
  // Moving at 0.3 m/s: the paper's 18 N.
  EXPECT_NEAR(design::steady_wheel_torque_Nm(paper(), 0.3), 18.0 * 0.052 / 3.0, 1e-9);
}

TEST(DesignStatics, LargestSpringMomentByHand) {
  // eq. 1-3 sampled by hand over theta in [20, 66] deg: M = k (L - L0) t cos(theta).
  const double k = 3000, t = 0.013, a = 0.082, l0 = std::sqrt(a * a - t * t);
  double best = 0;
  for (int i = 0; i <= 4600; ++i) {
    const double theta = (20.0 + i * 0.01) * M_PI / 180.0;
    const double beta = beta_by_bisection(t, a, theta);
    const double l = std::sqrt(t * t + a * a + 2 * a * t * std::cos(beta));
    best = std::max(best, k * (l - l0) * t * std::cos(theta));
  }
  EXPECT_NEAR(design::max_spring_moment_Nm(paper()), best, 2e-6);
  EXPECT_NEAR(best * 1000.0, 267.9, 0.05);  // docs/paper-vs-testbed.md row 6
  // The rescue actuator's output (8.58 N mm x 270 x 0.59) is above it.
  EXPECT_GT(paper().rescue_motor.stall_torque_Nm, best);
}

TEST(DesignStatics, TotalMass) { EXPECT_NEAR(design::total_mass_kg(paper()), 0.40 + 3 * (0.05 + 0.03), 1e-12); }

TEST(DesignStatics, UnknownModuleThrows) {
  EXPECT_THROW(design::folded_reach_m(paper(), "15in"), std::invalid_argument);
}

}  // namespace
