// The localizer on analytic routes and made-up sensors (synthetic_drive.hpp): the grid update
// against a product of Gaussians, the straight drive against the encoder noise's telescoping bound,
// the uncertainty against the filter's closed-form growth, 90 deg bends turning up/down/left/right
// at 1.5D and 3D in 14 and 18 in, a riser, a stall, a spinning wheel, a tee run (no signature) and
// the closed loop in which the attitude follows the estimate (no information).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "analytic_route.hpp"
#include "inpipe/control/localization.hpp"
#include "synthetic_drive.hpp"

namespace inpipe::control {
namespace {

using testing::AnalyticRoute;
using testing::deg;
using testing::DriveResult;
using testing::DriveSample;
using testing::DriveSpec;
using testing::inches;

TEST(Localization, ValidateRejectsBadParameters) {
  LocalizationParams p;
  EXPECT_NO_THROW(validate(p));
  p.grid_points = 2;
  EXPECT_THROW(validate(p), std::logic_error);
  p = LocalizationParams{};
  p.attitude_deviation_sigma_rad = 0.0;
  EXPECT_THROW(validate(p), std::logic_error);
  p = LocalizationParams{};
  p.odometry_walk_m2_per_m = -1.0;
  EXPECT_THROW(validate(p), std::logic_error);
}

// On a circular arc the angle between the tangents at s and s_u is |s - s_u| / R_b, so with the
// body axis along t(s_u) the likelihood is Gaussian in s with sigma_L = sigma_dev R_b, and the
// posterior of a Gaussian prior is the product: mean (s0 / P + s_u / L) / (1 / P + 1 / L),
// variance 1 / (1 / P + 1 / L).
TEST(Localization, AttitudePosteriorOnAnArcIsTheProductOfTwoGaussians) {
  const double Rb = 0.5;
  AnalyticRoute route;
  route.arc(Rb, deg(170.0), testing::kTurnLeft);  // 1.48 m of arc
  LocalizationParams p = testing::with_map_update();
  p.grid_points = 801;  // the analytic comparison wants a fine grid
  const double sL = p.attitude_deviation_sigma_rad * Rb;
  for (const double s_u : {0.55, 0.70, 0.80}) {
    const double s0 = 0.7, sig0 = 0.06;
    const Eigen::Vector3d u = route.R_WP(s_u).col(0);
    bool unexplained = true;
    const auto post = attitude_posterior(p, route, s0, sig0 * sig0, u, &unexplained);
    ASSERT_TRUE(post.has_value());
    EXPECT_FALSE(unexplained);
    const double P = sig0 * sig0, L = sL * sL;
    EXPECT_NEAR(post->mean_m, (s0 / P + s_u / L) / (1.0 / P + 1.0 / L), 2e-4) << s_u;
    EXPECT_NEAR(std::sqrt(post->var_m2), std::sqrt(1.0 / (1.0 / P + 1.0 / L)), 2e-4) << s_u;
  }
}

TEST(Localization, AttitudePosteriorIsEmptyOnAStraightAndGatedWhenUpset) {
  AnalyticRoute route;
  route.straight(2.0).arc(0.5, deg(90.0), testing::kTurnUp).straight(2.0);
  const LocalizationParams p;
  bool unexplained = true;
  // The window [0.6, 1.4] lies on the first straight: one tangent, no information.
  EXPECT_FALSE(attitude_posterior(p, route, 1.0, 0.1 * 0.1, route.R_WP(1.0).col(0), &unexplained).has_value());
  EXPECT_FALSE(unexplained);
  // In the bend, an axis 20 deg off every tangent of the window is rejected by the gate.
  const Eigen::Vector3d off =
      Eigen::AngleAxisd(deg(20.0), Eigen::Vector3d::UnitX()).toRotationMatrix() * route.R_WP(2.3).col(1);
  EXPECT_FALSE(attitude_posterior(p, route, 2.3, 0.02 * 0.02, off, &unexplained).has_value());
  EXPECT_TRUE(unexplained);
}

// Without slip and without map information the estimate is odometry's telescoping mean of the three
// wheels: its error after any distance is r_w / 3 sum_i (e_i,end - e_i,start), each reading's error
// the noise plus the floor to a count (variance sigma_n^2 + q^2 / 12), so its standard deviation is
// r_w sqrt(2 (sigma_n^2 + q^2 / 12) / 3) = 0.107 mm for 0.1 deg of noise and 1000 counts.
TEST(Localization, StraightDriveErrorIsBoundedAsTheEncoderNoisePredicts) {
  AnalyticRoute route;
  route.straight(6.0);
  const double q = 2.0 * M_PI / 1000.0, sn = deg(0.1), rw = 0.052;
  const double sigma_pred = rw * std::sqrt(2.0 * (sn * sn + q * q / 12.0) / 3.0);
  double worst = 0.0, sum_sq = 0.0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    DriveSpec d;
    d.cruise_mps = 0.2;
    d.s_end_m = 5.5;
    d.seed = seed;
    const DriveResult r = testing::drive(route, d);
    const DriveSample& last = r.samples.back();
    const double err = last.s_est_m - last.s_m;
    worst = std::max(worst, std::abs(err));
    sum_sq += err * err;
    EXPECT_TRUE(r.corrections.empty());
    EXPECT_TRUE(r.slip_events.empty());
    EXPECT_GT(last.sigma_m, 10.0 * std::abs(err));  // the filter's sigma covers far more (slip)
  }
  EXPECT_LT(worst, 4.0 * sigma_pred);
  // And the spread is the predicted one, not a smaller one (the test would pass on a filter that
  // ignored the encoders only by accident): RMS within a factor of two of sigma_pred.
  const double rms = std::sqrt(sum_sq / seeds);
  EXPECT_GT(rms, 0.5 * sigma_pred);
  EXPECT_LT(rms, 2.0 * sigma_pred);
}

// With k = 0 and its variance sigma_k0^2 + q_k d, the prediction's covariance over a distance d
// driven forward obeys dP_ks/dd = -P_kk, dP_ss/dd = -2 P_ks + q_s (the ds^2 P_kk term is of order
// ds), so P_ss(d) = sigma_0^2 + q_s d + sigma_k0^2 d^2 + q_k d^3 / 3.
TEST(Localization, UncertaintyGrowsOnAStraightAsTheModelSays) {
  AnalyticRoute route;
  route.straight(6.0);
  DriveSpec d;
  d.cruise_mps = 0.2;
  d.s_end_m = 5.5;
  const DriveResult r = testing::drive(route, d);
  // Non-decreasing every 0.1 s while driving (a step back of a count would shrink it a little: moving
  // back undoes part of the scale's contribution).
  double prev = 0.0;
  for (double t = d.settle_s + 0.1; t < r.samples.back().t_s; t += 0.1) {
    ASSERT_GE(r.at_t(t).sigma_m, prev) << t;
    prev = r.at_t(t).sigma_m;
  }
  const LocalizationParams& p = d.loc;
  const double dist = r.samples.back().s_est_m - d.s0_m;
  const double var = d.sigma_s0_m * d.sigma_s0_m + p.odometry_walk_m2_per_m * dist +
                     p.slip_fraction_sigma0 * p.slip_fraction_sigma0 * dist * dist +
                     p.slip_fraction_walk_per_m * dist * dist * dist / 3.0;
  EXPECT_NEAR(r.samples.back().sigma_m, std::sqrt(var), 0.01 * std::sqrt(var));
}

// ---- 90 deg bends in every plane ------------------------------------------------------------------

struct BendCase {
  const char* name;
  double diameter_in, radius_D, turn_rad;
};

class BendLocalization : public ::testing::TestWithParam<BendCase> {};

// 2.5 m straight, the bend, 2.5 m straight; 0.1 m/s on straights, 0.05 m/s from 5 cm before the bend
// to its exit. Every wheel slips 3 % (odometry runs ahead), the body deviates from the tangent by
// 2 deg (pitch and yaw, periods 3 and 4.1 s) and lags 1 deg behind the turn inside the bend.
// Bound: a measurement pins s to the deviation times R_b, so the error is bounded by the largest
// deviation, (2 + 1) deg x R_b, plus 5 mm. Without the map (same filter, map_update off) the error
// at the exit is the slip's 3 % of the distance, beyond that bound.
TEST_P(BendLocalization, ErrorAtEntryAndExitIsWithinTheDeviationTimesTheRadius) {
  const BendCase& c = GetParam();
  const double D = inches(c.diameter_in), Rb = c.radius_D * D, arc = Rb * M_PI / 2.0;
  AnalyticRoute route;
  route.straight(2.5).arc(Rb, M_PI / 2.0, c.turn_rad).straight(2.5);
  const double s_in = 2.5, s_out = 2.5 + arc;
  DriveSpec d;
  d.s_end_m = s_out + 0.3;
  d.slip_ratio = {0.03, 0.03, 0.03};
  d.deviation_rad = deg(2.0);
  d.lag_rad = deg(1.0);
  d.contact_radius_m = D / 2.0 - 0.008;
  d.loc.contact_radius_m = d.slip.contact_radius_m = d.contact_radius_m;
  const DriveResult r = testing::drive(route, d);
  const double bound = deg(3.0) * Rb + 0.005;

  const DriveSample& before = r.at_s(s_in - 0.35);  // before the window reaches the bend
  const DriveSample& entry = r.at_s(s_in + 0.1);
  const DriveSample& exit = r.at_s(s_out + 0.05);
  EXPECT_LT(std::abs(entry.s_est_m - entry.s_m), bound) << "entry";
  EXPECT_LT(std::abs(exit.s_est_m - exit.s_m), bound) << "exit";
  EXPECT_GT(std::abs(exit.s_nomap_m - exit.s_m), bound) << "without the map the slip alone exceeds the bound";
  EXPECT_GT(before.s_est_m - before.s_m, 0.03 * (s_in - 0.35 - d.s0_m) * 0.8) << "odometry ran ahead before the bend";
  // The uncertainty shrank in the bend.
  EXPECT_LT(exit.sigma_m, before.sigma_m);
  // s was corrected at the entry (back: the estimate reached the bend before the robot did), and
  // the corrections name the bend.
  double entry_shift = 0.0;
  for (const MapCorrection& m : r.corrections) {
    EXPECT_EQ(m.feature, 0);
    if (m.s_before_m > s_in - 0.3 && m.s_before_m < s_in + 0.2) entry_shift += m.s_after_m - m.s_before_m;
  }
  EXPECT_LT(entry_shift, -0.02);
  std::printf("[figures] %s: error before %+.1f mm, entry %+.1f mm, exit %+.1f mm (without the map %+.1f mm), bound %.1f mm, "
              "sigma before %.1f exit %.1f mm, k %.4f\n",
              c.name, 1e3 * (before.s_est_m - before.s_m), 1e3 * (entry.s_est_m - entry.s_m), 1e3 * (exit.s_est_m - exit.s_m),
              1e3 * (exit.s_nomap_m - exit.s_m), 1e3 * bound, 1e3 * before.sigma_m, 1e3 * exit.sigma_m, r.final_state.x(1));
}

INSTANTIATE_TEST_SUITE_P(
    EveryPlane, BendLocalization,
    ::testing::Values(BendCase{"up_1p5D_14in", 14, 1.5, testing::kTurnUp}, BendCase{"down_1p5D_14in", 14, 1.5, testing::kTurnDown},
                      BendCase{"left_1p5D_14in", 14, 1.5, testing::kTurnLeft}, BendCase{"right_1p5D_14in", 14, 1.5, testing::kTurnRight},
                      BendCase{"up_3D_14in", 14, 3, testing::kTurnUp}, BendCase{"down_3D_14in", 14, 3, testing::kTurnDown},
                      BendCase{"left_3D_14in", 14, 3, testing::kTurnLeft}, BendCase{"right_3D_14in", 14, 3, testing::kTurnRight},
                      BendCase{"up_1p5D_18in", 18, 1.5, testing::kTurnUp}, BendCase{"down_1p5D_18in", 18, 1.5, testing::kTurnDown},
                      BendCase{"left_1p5D_18in", 18, 1.5, testing::kTurnLeft}, BendCase{"right_1p5D_18in", 18, 1.5, testing::kTurnRight},
                      BendCase{"up_3D_18in", 18, 3, testing::kTurnUp}, BendCase{"down_3D_18in", 18, 3, testing::kTurnDown},
                      BendCase{"left_3D_18in", 18, 3, testing::kTurnLeft}, BendCase{"right_3D_18in", 18, 3, testing::kTurnRight}),
    [](const ::testing::TestParamInfo<BendCase>& i) { return std::string(i.param.name); });

// pipes/riser_bend_14in.yaml's geometry: 2.5 m level, a 90 deg 3D bend up, a 3 m riser. At the
// riser's foot the error is within the bend bound; up the riser there is no information again, so
// sigma grows, and the error stays within 3 sigma.
TEST(Localization, RiserEnteredThroughABendIsFoundAndThenDeadReckoned) {
  const double D = inches(14), Rb = 3.0 * D, arc = Rb * M_PI / 2.0;
  AnalyticRoute route(0.0);
  route.straight(2.5).arc(Rb, M_PI / 2.0, testing::kTurnUp).straight(3.0);
  const double s_out = 2.5 + arc;
  DriveSpec d;
  d.s_end_m = s_out + 1.5;
  d.slip_ratio = {0.03, 0.03, 0.03};
  d.deviation_rad = deg(2.0);
  d.lag_rad = deg(1.0);
  const DriveResult r = testing::drive(route, d);
  const DriveSample& foot = r.at_s(s_out + 0.05);
  const DriveSample& up = r.samples.back();
  EXPECT_LT(std::abs(foot.s_est_m - foot.s_m), deg(3.0) * Rb + 0.005);
  EXPECT_GT(up.sigma_m, foot.sigma_m);
  EXPECT_LT(std::abs(up.s_est_m - up.s_m), 3.0 * up.sigma_m);
  // The slip fraction was learnt in the bend: k near the 3 % the wheels slip.
  EXPECT_NEAR(r.final_state.x(1), 0.03, 0.015);
}

// The V stance: the body sags below the pipe's axis, so seen from the centreline the upper contact
// is at 0 deg and the lower ones at +-125.5 deg (not 120), at the bore radius R. Through a bend turning
// down (toward d = -y_P) each contact moves along body x at the centreline's speed less
// theta_dot (p_i . d), so the three wheels' mean (plain odometry) runs behind by
// (pi/2) mean_i(p_i . d) = (pi/2) (R/3)(2 cos 54.5 deg - 1) over the 90 deg, whatever the rate term
// with an evenly spread r_c does (its mean is zero). With the contacts given the localizer's
// travel is the centreline's; without them its wheels disagree by more than the creep gate and the
// error is of the same size.
TEST(Localization, VStanceContactsMustBeGivenForBendsTurningUpOrDown) {
  const double R = inches(14) / 2.0, Rb = 1.5 * inches(14), arc = Rb * M_PI / 2.0;
  AnalyticRoute route;
  route.straight(2.5).arc(Rb, M_PI / 2.0, testing::kTurnDown).straight(2.5);
  const double phi = deg(125.5);
  const std::array<Eigen::Vector2d, 3> contacts{Eigen::Vector2d(R, 0.0), Eigen::Vector2d(R * std::cos(phi), R * std::sin(phi)),
                                                Eigen::Vector2d(R * std::cos(phi), -R * std::sin(phi))};
  const double expected_m = -M_PI / 2.0 * (R / 3.0) * (2.0 * std::cos(M_PI - phi) - 1.0);  // -15.0 mm
  for (const bool give : {false, true}) {
    DriveSpec d;
    d.loc = LocalizationParams{};  // odometry and slip only
    d.s_end_m = 2.5 + arc + 0.3;
    d.contacts = contacts;
    d.give_contacts = give;
    const DriveResult r = testing::drive(route, d);
    const DriveSample& in = r.at_s(2.5), &out = r.at_s(2.5 + arc + 0.05);
    const double bend_error = (out.s_est_m - out.s_m) - (in.s_est_m - in.s_m);
    const double odometry_error = (out.s_odometry_m - out.s_m) - (in.s_odometry_m - in.s_m);
    EXPECT_NEAR(odometry_error, expected_m, 0.1 * std::abs(expected_m));
    if (give) {
      EXPECT_NEAR(bend_error, 0.0, 0.001);
    } else {
      EXPECT_GT(std::abs(bend_error), 0.5 * std::abs(expected_m));
    }
  }
}

// ---- Slip ------------------------------------------------------------------------------------------

// Issue 15's weld bead: the body stops at t = 6 s and the wheels spin up to 23 rad/s for 6 s.
// Plain odometry climbs by the wheels' 1.2 m/s; the localizer leaves the slipping wheels out within
// the detector's latency and carries s on the IMU's speed (accelerometer bias 0.01 m/s^2, learnt
// while driving).
TEST(Localization, StallIsCarriedByTheImuWhileOdometryRunsAway) {
  AnalyticRoute route;
  route.straight(6.0);
  DriveSpec d;
  d.cruise_mps = 0.2;
  d.s_end_m = 5.9;
  d.t_max_s = 12.0;
  d.stall_t_s = 6.0;
  d.accel_bias_mps2 = 0.01;
  const DriveResult r = testing::drive(route, d);
  const DriveSample& last = r.samples.back();
  EXPECT_GT(last.s_odometry_m - last.s_m, 5.0);  // 6 s at ~1.2 m/s of rim speed
  EXPECT_LT(std::abs(last.s_est_m - last.s_m), 0.03);
  EXPECT_TRUE(last.imu_only);
  EXPECT_GT(last.sigma_m, r.at_t(d.stall_t_s).sigma_m);  // and it says it knows less
}

TEST(Localization, OneSpinningWheelIsLeftOut) {
  // Wheel 2 turns twice as far as it rolls from t = 5 to 8 s (0.2 m/s of excess at 0.2 m/s).
  AnalyticRoute route;
  route.straight(6.0);
  DriveSpec d;
  d.cruise_mps = 0.2;
  d.s_end_m = 5.0;
  d.slip_at = [](double t) { return std::array<double, 3>{0.0, t > 5.0 && t < 8.0 ? 1.0 : 0.0, 0.0}; };
  const DriveResult r = testing::drive(route, d);
  const DriveSample& last = r.samples.back();
  EXPECT_GT(last.s_odometry_m - last.s_m, 0.1);  // the mean of three takes a third of the spin
  EXPECT_LT(std::abs(last.s_est_m - last.s_m), 0.005);
  ASSERT_FALSE(r.slip_events.empty());
  EXPECT_EQ(r.slip_events.front().wheel, 1);
  EXPECT_LT(r.slip_events.front().t_detected_s - 5.0, 0.5);
}

// ---- What it cannot observe --------------------------------------------------------------------------

TEST(Localization, TeeRunHasNoSignatureAndTheUncertaintyKeepsGrowing) {
  AnalyticRoute route;
  route.straight(6.0).mark(RouteFeature::tee_run, 2.5, 3.3, "tee");
  DriveSpec d;
  d.s_end_m = 4.0;
  d.slip_ratio = {0.03, 0.03, 0.03};
  d.deviation_rad = deg(2.0);
  const DriveResult r = testing::drive(route, d);
  EXPECT_TRUE(r.corrections.empty());
  EXPECT_GT(r.samples.back().sigma_m, r.at_s(3.3).sigma_m);
  EXPECT_NEAR(r.samples.back().s_est_m - r.samples.back().s_m, r.samples.back().s_nomap_m - r.samples.back().s_m, 1e-12);
}

// Closed loop: the body's attitude is the route frame at the localizer's own estimate (a controller
// holding it there, nothing in the pipe resisting). The attitude then says only where the estimate
// is, so the map update cannot tell an estimate that runs ahead from one that lags: at the bend's
// entry it holds the estimate back in both cases (while the estimate is on the straight its own
// straight attitude rules out the bend), which happens to help the first and makes the second worse
// than odometry alone.
TEST(Localization, AttitudeThatFollowsTheEstimateCarriesNoInformation) {
  const double D = inches(14), Rb = 1.5 * D, arc = Rb * M_PI / 2.0;
  AnalyticRoute route;
  route.straight(2.5).arc(Rb, M_PI / 2.0, testing::kTurnLeft).straight(2.5);
  for (const double slip : {0.03, -0.03}) {
    DriveSpec d;
    d.s_end_m = 2.5 + arc + 0.3;
    d.slip_ratio = {slip, slip, slip};
    d.closed_loop = true;
    const DriveResult r = testing::drive(route, d);
    double entry_shift = 0.0;
    for (const MapCorrection& m : r.corrections)
      if (m.s_before_m > 2.5 - 0.3 && m.s_before_m < 2.5 + 0.2) entry_shift += m.s_after_m - m.s_before_m;
    EXPECT_LT(entry_shift, -0.01) << slip;
    const DriveSample& exit = r.at_s(2.5 + arc + 0.05);
    const double err = exit.s_est_m - exit.s_m, err_nomap = exit.s_nomap_m - exit.s_m;
    if (slip < 0.0) {
      EXPECT_LT(err_nomap, 0.0);
      EXPECT_LT(err, err_nomap - 0.01) << "held back further behind than odometry alone";
    }
    std::printf("[figures] closed loop, slip %+.0f %%: entry shift %+.1f mm, exit error %+.1f mm (without the map %+.1f mm)\n",
                100 * slip, 1e3 * entry_shift, 1e3 * err, 1e3 * err_nomap);
  }
}

TEST(Localization, DefaultsLeaveTheMapUpdateOff) {
  // The default is the closed-loop-safe one: the same bend drive as above gives no correction.
  const double Rb = 1.5 * inches(14);
  AnalyticRoute route;
  route.straight(2.5).arc(Rb, M_PI / 2.0, testing::kTurnUp).straight(2.5);
  DriveSpec d;
  d.loc = LocalizationParams{};
  d.s_end_m = 2.5 + Rb * M_PI / 2.0 + 0.3;
  d.slip_ratio = {0.03, 0.03, 0.03};
  const DriveResult r = testing::drive(route, d);
  EXPECT_TRUE(r.corrections.empty());
  EXPECT_EQ(r.samples.back().s_est_m, r.samples.back().s_nomap_m);
}

TEST(Localization, SameInputsGiveTheSameEstimateBitForBit) {
  const double D = inches(18), Rb = 1.5 * D;
  AnalyticRoute route;
  route.straight(2.5).arc(Rb, M_PI / 2.0, testing::kTurnDown).straight(2.5);
  DriveSpec d;
  d.s_end_m = 4.5;
  d.slip_ratio = {0.02, 0.03, 0.01};
  d.deviation_rad = deg(2.0);
  const DriveResult a = testing::drive(route, d), b = testing::drive(route, d);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].s_est_m, b.samples[i].s_est_m);
    ASSERT_EQ(a.samples[i].sigma_m, b.samples[i].sigma_m);
  }
}

}  // namespace
}  // namespace inpipe::control
