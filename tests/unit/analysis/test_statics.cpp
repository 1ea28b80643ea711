// The statics report (analysis::compute_statics) for the robot file: its curve against eq. (3)-(4)
// worked by hand, the eq. (5) interval against an independent bisection, the rescue motor's
// capacity, and the JSON schema. Reference numbers are hand arithmetic (shown), not code output.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "inpipe/analysis/statics.hpp"
#include "inpipe/config/load.hpp"

namespace inpipe::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

robot::RobotParams file_robot() { return config::default_scenario().robot; }

// Robot file: k = 3 N/mm, t = 13 mm, a = 82 mm, theta range 20-66 deg; masses body 0.40 kg, arm
// 0.05 kg, wheel 0.03 kg. W_arm = 0.05 x 9.81 = 0.4905 N; W_total = (0.40 + 3 x 0.08) x 9.81 = 6.2784 N.
// L_rest = sqrt(82^2 - 13^2) = sqrt(6555) = 80.962954 mm.
// beta from theta: cos(beta + theta) = -(t/a) cos theta, beta + theta in (90, 180) deg.
//
// theta = 20: (13/82) cos 20 = 0.15853659 x 0.93969262 = 0.14897566; beta + theta = 98.567569
//   beta = 78.567569; cos = 0.19821217, sin = 0.98015914
//   t + a cos = 29.253398, a sin = 80.373049, L^2 = 855.7613 + 6459.8270 = 7315.5883, L = 85.531213
//   F = 3 x (85.531213 - 80.962954) = 3 x 4.568258 = 13.704774 N
//   M = F t cos theta = 13.704774 x 13 x 0.93969262 = 167.4176 N mm
//   F_N = M / (a cos beta = 16.253398) + W_arm = 10.300467 + 0.4905 = 10.790967 N
// theta = 40: (13/82) cos 40 = 0.15853659 x 0.76604444 = 0.12144607; beta + theta = 96.975567
//   beta = 56.975567; cos = 0.54499663, sin = 0.83843824
//   t + a cos = 57.689724, a sin = 68.751935, L^2 = 3328.1043 + 4726.8286 = 8054.9328, L = 89.749278
//   F = 3 x 8.786323 = 26.358969 N;  M = 26.358969 x 13 x 0.76604444 = 262.4978 N mm
//   F_N = 262.4978 / 44.689724 + 0.4905 = 5.873785 + 0.4905 = 6.364285 N
// theta = 66: (13/82) cos 66 = 0.15853659 x 0.40673664 = 0.06448264; beta + theta = 93.697148
//   beta = 27.697148; cos = 0.88541676, sin = 0.46479798
//   t + a cos = 85.604174, a sin = 38.113434, L^2 = 7328.0746 + 1452.6339 = 8780.7085, L = 93.705435
//   F = 3 x 12.742480 = 38.227441 N;  M = 38.227441 x 13 x 0.40673664 = 202.1305 N mm
//   F_N = 202.1305 / 72.604174 + 0.4905 = 2.784007 + 0.4905 = 3.274507 N
struct HandPoint {
  double theta_deg, beta_deg, F_N, M_Nmm, FN_N;
};
const HandPoint kHand[] = {
    {20.0, 78.567569, 13.704774, 167.4176, 10.790967},
    {40.0, 56.975567, 26.358969, 262.4978, 6.364285},
    {66.0, 27.697148, 38.227441, 202.1305, 3.274507},
};

TEST(Statics, CurveSpansTheArmRangeInDegreeSteps) {
  const StaticsReport r = compute_statics(file_robot());
  ASSERT_EQ(r.curve.size(), 47u);  // 20, 21, ..., 66
  for (std::size_t i = 0; i < r.curve.size(); ++i) EXPECT_DOUBLE_EQ(r.curve[i].theta_deg, 20.0 + i);
  EXPECT_NEAR(r.arm_weight_N, 0.4905, 1e-12);
  EXPECT_NEAR(r.total_weight_N, 6.2784, 1e-12);
}

TEST(Statics, CurveMatchesEq3And4ByHandAtThreeArmAngles) {
  const StaticsReport r = compute_statics(file_robot());
  for (const HandPoint& h : kHand) {
    const StaticsPoint& p = r.curve.at(static_cast<std::size_t>(h.theta_deg - 20.0));
    ASSERT_EQ(p.theta_deg, h.theta_deg);
    EXPECT_NEAR(p.beta_deg, h.beta_deg, 1e-6) << h.theta_deg;
    EXPECT_NEAR(p.spring_force_N, h.F_N, 2e-6) << h.theta_deg;
    EXPECT_NEAR(p.spring_moment_Nmm, h.M_Nmm, 2e-4) << h.theta_deg;
    EXPECT_NEAR(p.normal_force_N, h.FN_N, 2e-6) << h.theta_deg;
  }
  // F_N falls as the arm folds over the whole range (docs/physics-findings.md, section 1).
  for (std::size_t i = 1; i < r.curve.size(); ++i) EXPECT_LT(r.curve[i].normal_force_N, r.curve[i - 1].normal_force_N);
}

// Eq. (4) by the test's own hand: beta by bisection on cos theta = a sin beta / L (increasing in
// beta), then F_N. Independent of robot::beta_from_theta_rad's closed form.
double fn_by_bisection(double k_N_per_mm, double theta_deg) {
  const double t = 13.0, a = 82.0, L0 = std::sqrt(a * a - t * t);  // mm
  const auto L = [&](double b) { return std::hypot(t + a * std::cos(b), a * std::sin(b)); };
  double lo = 0.0, hi = kPi / 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (a * std::sin(mid) / L(mid) < std::cos(rad(theta_deg)) ? lo : hi) = mid;
  }
  const double b = 0.5 * (lo + hi);
  return k_N_per_mm * (L(b) - L0) * t * std::cos(rad(theta_deg)) / (a * std::cos(b)) + 0.4905;
}

TEST(Statics, ContactIntervalAtThreeNPerMmAgainstBisection) {
  // The crossing F_N = W_total = 6.2784 N: the hand values above bracket it (F_N(40) = 6.364 N
  // above, and F_N(41) = 6.23 N below), bisection of the test's own eq. (4) pins it.
  double lo = 40.0, hi = 41.0;
  ASSERT_GT(fn_by_bisection(3.0, lo), 6.2784);
  ASSERT_LT(fn_by_bisection(3.0, hi), 6.2784);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fn_by_bisection(3.0, mid) > 6.2784 ? lo : hi) = mid;
  }
  const StaticsReport r = compute_statics(file_robot());
  EXPECT_NEAR(r.theta_range_hi_deg, lo, 1e-9);
  EXPECT_NEAR(r.theta_range_hi_deg, 40.6555, 1e-4);  // the paper says 66 deg
  // Lower end: where eq. (3)-(4) end, atan(13/82) = 9.0085 deg (arm radial); no contact limit.
  EXPECT_NEAR(r.theta_range_lo_deg, 9.0085, 1e-4);
  // The weight for which the upper end would be the paper's 66 deg: F_N(66) by hand.
  EXPECT_NEAR(r.weight_for_paper_theta_hi_N, 3.274507, 2e-6);
}

TEST(Statics, Fig4SweepGrowsWithStiffnessAndContainsTheFilesStiffness) {
  const StaticsReport r = compute_statics(file_robot());
  ASSERT_EQ(r.stiffness_sweep.size(), 11u);  // 1, 1.5, ..., 6 N/mm
  EXPECT_DOUBLE_EQ(r.stiffness_sweep.front().stiffness_N_per_mm, 1.0);
  EXPECT_DOUBLE_EQ(r.stiffness_sweep.back().stiffness_N_per_mm, 6.0);
  for (std::size_t i = 1; i < r.stiffness_sweep.size(); ++i)
    EXPECT_GT(r.stiffness_sweep[i].theta_max_deg, r.stiffness_sweep[i - 1].theta_max_deg);
  EXPECT_DOUBLE_EQ(r.stiffness_sweep[4].stiffness_N_per_mm, 3.0);
  EXPECT_NEAR(r.stiffness_sweep[4].theta_max_deg, r.theta_range_hi_deg, 1e-12);
  // Each entry against the test's own bisection (F_N just above W_total there, below just beyond).
  for (const SweepPoint& s : r.stiffness_sweep) {
    EXPECT_GT(fn_by_bisection(s.stiffness_N_per_mm, s.theta_max_deg - 1e-6), 6.2784) << s.stiffness_N_per_mm;
    EXPECT_LT(fn_by_bisection(s.stiffness_N_per_mm, s.theta_max_deg + 1e-6), 6.2784) << s.stiffness_N_per_mm;
  }
}

TEST(Statics, SpringMomentRescueMotorAndTheAlternativeReading) {
  const StaticsReport r = compute_statics(file_robot());
  // The maximum over the range (tests/unit/robot/test_spring.cpp: 267.938 N mm at beta 50.60 deg,
  // i.e. theta 45.75 deg) and the bound k (t + a - L_rest) t = 3 x 14.037046 x 13 = 547.44 N mm.
  EXPECT_NEAR(r.max_spring_moment_Nmm, 267.938, 2e-3);
  EXPECT_NEAR(r.max_spring_moment_theta_deg, 45.75, 0.01);
  EXPECT_NEAR(r.spring_moment_bound_Nmm, 547.44, 0.01);
  // Lever a instead of t: the same curve scaled by a / t = 82 / 13: 267.938 x 6.307692 = 1690.07 N mm.
  EXPECT_NEAR(r.alternative_max_moment_Nmm, 1690.07, 0.02);
  EXPECT_NEAR(r.alternative_max_moment_theta_deg, r.max_spring_moment_theta_deg, 1e-9);
  // 8.58 N mm x 270 = 2316.6 N mm (the paper's); x 0.59 (robot file) = 1366.794 N mm.
  EXPECT_NEAR(r.rescue_motor_capacity_Nmm, 2316.6, 1e-9);
  EXPECT_NEAR(r.rescue_motor_capacity_with_efficiency_Nmm, 1366.794, 1e-9);
  EXPECT_NEAR(r.rescue_motor_capacity_Nmm, kPaperStatics.rescue_capacity_Nmm, 1e-9);
}

TEST(Statics, StiffnessOverride) {
  const StaticsReport r6 = compute_statics(file_robot(), 6.0);
  EXPECT_TRUE(r6.stiffness_overridden);
  EXPECT_EQ(r6.stiffness_N_per_mm, 6.0);
  EXPECT_NEAR(r6.theta_range_hi_deg, compute_statics(file_robot()).stiffness_sweep.back().theta_max_deg, 1e-12);
  // Twice the stiffness, twice the spring moment.
  EXPECT_NEAR(r6.max_spring_moment_Nmm, 2.0 * 267.938, 4e-3);
  EXPECT_FALSE(compute_statics(file_robot()).stiffness_overridden);
  EXPECT_THROW(compute_statics(file_robot(), 0.0), std::invalid_argument);
  EXPECT_THROW(compute_statics(file_robot(), -1.0), std::invalid_argument);
  EXPECT_THROW(compute_statics(file_robot(), std::nan("")), std::invalid_argument);
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST(Statics, JsonSchema) {
  const nlohmann::json j = nlohmann::json::parse(statics_json(compute_statics(file_robot())));
  for (const char* key : {"curve", "theta_range_deg", "max_spring_moment_Nmm", "rescue_motor_capacity_Nmm",
                          "stiffness_sweep", "paper", "rescue_motor_capacity_with_efficiency_Nmm",
                          "alternative_reading"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["curve"].is_array());
  ASSERT_EQ(j["curve"].size(), 47u);
  for (const auto& p : j["curve"])
    EXPECT_EQ(keys(p), (std::set<std::string>{"theta_deg", "beta_deg", "spring_force_N", "spring_moment_Nmm",
                                              "normal_force_N"}));
  ASSERT_TRUE(j["theta_range_deg"].is_array());
  EXPECT_EQ(j["theta_range_deg"].size(), 2u);
  for (const auto& s : j["stiffness_sweep"])
    EXPECT_EQ(keys(s), (std::set<std::string>{"stiffness_N_per_mm", "theta_max_deg"}));
  EXPECT_TRUE(j["max_spring_moment_Nmm"].is_number());
  EXPECT_TRUE(j["rescue_motor_capacity_Nmm"].is_number());
  EXPECT_EQ(j["alternative_reading"]["used_by_testbed"], false);
  EXPECT_EQ(j["paper"]["theta_range_deg"], nlohmann::json({20.0, 66.0}));
  EXPECT_EQ(j["paper"]["required_moment_Nmm"], 2200.0);
  EXPECT_EQ(j["paper"]["rescue_motor_capacity_Nmm"], 2316.6);
  EXPECT_EQ(j["paper"]["stiffness_N_per_mm"], 3.0);
}

}  // namespace
}  // namespace inpipe::analysis
