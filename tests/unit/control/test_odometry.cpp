// Odometry on made-up encoder readings: exact rolling, the bend's rate term, one slipping wheel, and
// the noise statistics of the telescoping sum.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "inpipe/control/odometry.hpp"
#include "inpipe/core/rng.hpp"

namespace inpipe::control {
namespace {

OdometryInput readings(double t_s, double th0, double th1, double th2) {
  OdometryInput in;
  in.t_s = t_s;
  in.encoder_angle_rad = {th0, th1, th2};
  return in;
}

TEST(Odometry, FirstStepLatchesAndTimeMustIncrease) {
  const OdometryParams p;
  OdometryState st;
  st.s_m = 1.5;  // the caller's starting arc length
  const OdometryStep a = odometry_step(p, st, readings(0.0, 10.0, 20.0, 30.0));
  EXPECT_DOUBLE_EQ(a.output.s_est_m, 1.5);
  EXPECT_DOUBLE_EQ(a.output.v_est_mps, 0.0);
  EXPECT_THROW(odometry_step(p, a.state, readings(0.0, 10.0, 20.0, 30.0)), std::logic_error);
}

TEST(Odometry, StraightRollingGivesRadiusTimesAngle) {
  // All wheels turn 0.05 rad per 10 ms for 100 steps: theta = 5 rad, s = 0.052 * 5 = 0.26 m,
  // v = 0.052 * 0.05 / 0.01 = 0.26 m/s, whatever the rule.
  for (OdometryCombine rule : {OdometryCombine::mean, OdometryCombine::median, OdometryCombine::reject_outlier}) {
    OdometryParams p;
    p.combine = rule;
    OdometryState st;
    st = odometry_step(p, st, readings(0.0, 0.0, 0.0, 0.0)).state;
    OdometryOutput out;
    for (int k = 1; k <= 100; ++k) {
      const double th = 0.05 * k;
      const OdometryStep step = odometry_step(p, st, readings(0.01 * k, th, th, th));
      st = step.state;
      out = step.output;
    }
    EXPECT_NEAR(out.s_est_m, 0.26, 1e-12);
    EXPECT_NEAR(out.v_est_mps, 0.26, 1e-9);
    EXPECT_TRUE(out.used[0] || out.used[1] || out.used[2]);
    EXPECT_EQ(st.rejected_steps[0] + st.rejected_steps[1] + st.rejected_steps[2], 0);
  }
}

TEST(Odometry, BendRateTermIsRemovedPerWheelAndCancelsInTheMean) {
  // Bend turning up: omega_z = v / R_b = 0.2 / 0.5 = 0.4 rad/s, dt = 0.01, ds = 0.002 m, r_c = 0.17.
  // Rim travel r_w dtheta_i = ds - r_c omega_z cos(mu_i) dt:
  //   wheel 1 (mu 0):    0.002 - 0.17 * 0.4 * 0.01       = 0.00132 m (inner wheel)
  //   wheels 2, 3 (cos = -1/2): 0.002 + 0.00034          = 0.00234 m
  const double rw = 0.052;
  OdometryParams p;
  OdometryState st = odometry_step(p, OdometryState{}, readings(0.0, 0.0, 0.0, 0.0)).state;
  OdometryInput in = readings(0.01, 0.00132 / rw, 0.00234 / rw, 0.00234 / rw);
  in.yaw_rate_rad_s = 0.4;
  const OdometryStep step = odometry_step(p, st, in);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(step.output.wheel_travel_m[i], 0.002, 1e-15);
    EXPECT_TRUE(step.output.used[i]);
  }
  EXPECT_NEAR(step.output.s_est_m, 0.002, 1e-15);

  // Without the rates the plain mean is still exact: (0.00132 + 2 * 0.00234) / 3 = 0.002.
  p.combine = OdometryCombine::mean;
  in.yaw_rate_rad_s = 0.0;
  EXPECT_NEAR(odometry_step(p, st, in).output.s_est_m, 0.002, 1e-15);
}

TEST(Odometry, OneSlippingWheelIsRejected) {
  // 100 steps of 10 ms at 0.2 m/s (ds = 0.002 m); wheel 2 spins at slip 1.0 (rim 0.004 m per step).
  // Tolerance = 0.05 * 0.01 + 0.00065 + 0.05 * 0.002 = 0.00125 m < |0.004 - 0.002|: rejected, and
  // s = 100 * 0.002 = 0.2 m exactly. The plain mean is biased: 100 * 0.008 / 3 = 0.26667 m.
  const EncoderModelParams ep;  // no noise, no quantization
  Rng rng(1);
  for (OdometryCombine rule : {OdometryCombine::reject_outlier, OdometryCombine::median, OdometryCombine::mean}) {
    OdometryParams p;
    p.combine = rule;
    EncoderModelState es;
    OdometryState st = odometry_step(p, OdometryState{}, readings(0.0, 0.0, 0.0, 0.0)).state;
    for (int k = 1; k <= 100; ++k) {
      EncoderModelInput ein;
      ein.axis_travel_m = 0.002;
      ein.dt_s = 0.01;
      ein.slip_ratio = {0.0, 1.0, 0.0};
      const EncoderModelStep e = encoder_step(ep, es, ein, rng);
      es = e.state;
      OdometryInput in;
      in.t_s = 0.01 * k;
      in.encoder_angle_rad = e.reading_rad;
      st = odometry_step(p, st, in).state;
    }
    if (rule == OdometryCombine::mean) {
      EXPECT_NEAR(st.s_m, 0.8 / 3.0, 1e-12);
    } else {
      EXPECT_NEAR(st.s_m, 0.2, 1e-12);
    }
    if (rule == OdometryCombine::reject_outlier) {
      EXPECT_EQ(st.rejected_steps[0], 0);
      EXPECT_EQ(st.rejected_steps[1], 100);
      EXPECT_EQ(st.rejected_steps[2], 0);
    }
  }
}

TEST(Odometry, AWheelHeldOffTheWallIsLeftOut) {
  // Wheel 1 lifted (the rescue's balanced lift) spins at 20 rad/s: 0.2 rad per 10 ms step, a rim
  // travel of 0.0104 m against the lower wheels' 0.0005 m. Left out, s is the lower wheels' mean:
  // 100 steps of 0.0005 m = 0.05 m.
  OdometryParams p;
  OdometryState st = odometry_step(p, OdometryState{}, readings(0.0, 0.0, 0.0, 0.0)).state;
  for (int k = 1; k <= 100; ++k) {
    OdometryInput in;
    in.t_s = 0.01 * k;
    in.encoder_angle_rad = {0.2 * k, 0.0005 * k / p.wheel_radius_m, (0.0005 * k + (k % 2) * 1e-5) / p.wheel_radius_m};
    in.off_wall = {true, false, false};
    const OdometryStep os = odometry_step(p, st, in);
    st = os.state;
    ASSERT_EQ(os.output.used, (std::array<bool, 3>{false, true, true}));
  }
  EXPECT_NEAR(st.s_m, 0.05, 1e-12);  // wheel 3's odd-step jitter of 1e-5 m telescopes away
  EXPECT_EQ(st.rejected_steps[0], 0) << "left out, not rejected";
  OdometryInput none;
  none.t_s = 1.01;
  none.off_wall = {true, true, true};
  EXPECT_THROW(odometry_step(p, st, none), std::logic_error);
}

TEST(Odometry, RejectionThresholdIsTheDocumentedTolerance) {
  // Median 0.002 m, dt 0.01 s: tolerance 0.00125 m. A wheel 0.0012 m ahead is kept (mean of three),
  // one 0.0013 m ahead is rejected (mean of the other two).
  const double rw = 0.052;
  const OdometryParams p;
  const OdometryState st = odometry_step(p, OdometryState{}, readings(0.0, 0.0, 0.0, 0.0)).state;
  const OdometryStep kept = odometry_step(p, st, readings(0.01, 0.002 / rw, 0.0032 / rw, 0.002 / rw));
  EXPECT_TRUE(kept.output.used[1]);
  EXPECT_NEAR(kept.output.s_est_m, 0.0072 / 3.0, 1e-15);
  const OdometryStep rejected = odometry_step(p, st, readings(0.01, 0.002 / rw, 0.0033 / rw, 0.002 / rw));
  EXPECT_FALSE(rejected.output.used[1]);
  EXPECT_NEAR(rejected.output.s_est_m, 0.002, 1e-15);
}

TEST(Odometry, CommonSlipIsInvisible) {
  // All three wheels spin 20% faster than they roll: every rule reports 1.2 x the true travel. This
  // is what odometry cannot see (header).
  const EncoderModelParams ep;
  Rng rng(2);
  const OdometryParams p;
  EncoderModelState es;
  OdometryState st = odometry_step(p, OdometryState{}, readings(0.0, 0.0, 0.0, 0.0)).state;
  for (int k = 1; k <= 50; ++k) {
    EncoderModelInput ein;
    ein.axis_travel_m = 0.002;
    ein.dt_s = 0.01;
    ein.slip_ratio = {0.2, 0.2, 0.2};
    const EncoderModelStep e = encoder_step(ep, es, ein, rng);
    es = e.state;
    OdometryInput in;
    in.t_s = 0.01 * k;
    in.encoder_angle_rad = e.reading_rad;
    st = odometry_step(p, st, in).state;
  }
  EXPECT_NEAR(st.s_m, 1.2 * 0.1, 1e-12);
}

TEST(Odometry, QuantizationFloorsToACount) {
  // 1000 counts per rev: one count = 2 pi / 1000 = 0.00628319 rad. A true angle of 0.01 rad reads
  // one count; -0.001 rad reads -1 count (floor).
  EncoderModelParams ep;
  ep.counts_per_rev = 1000;
  Rng rng(3);
  EncoderModelState es;
  es.true_angle_rad = {0.01, -0.001, 0.0};
  const std::array<double, 3> r = encoder_readings(ep, es, rng);
  EXPECT_NEAR(r[0], 2.0 * M_PI / 1000.0, 1e-15);
  EXPECT_NEAR(r[1], -2.0 * M_PI / 1000.0, 1e-15);
  EXPECT_EQ(r[2], 0.0);
}

TEST(Odometry, DeterministicGivenTheRng) {
  EncoderModelParams ep;
  ep.noise_stddev_rad = 0.01;
  EncoderModelInput ein;
  ein.axis_travel_m = 0.002;
  ein.dt_s = 0.01;
  Rng a(derive_seed(42, static_cast<std::uint64_t>(RngStream::encoder_noise)));
  Rng b(derive_seed(42, static_cast<std::uint64_t>(RngStream::encoder_noise)));
  Rng c(derive_seed(43, static_cast<std::uint64_t>(RngStream::encoder_noise)));
  const EncoderModelStep ea = encoder_step(ep, EncoderModelState{}, ein, a);
  const EncoderModelStep eb = encoder_step(ep, EncoderModelState{}, ein, b);
  const EncoderModelStep ec = encoder_step(ep, EncoderModelState{}, ein, c);
  EXPECT_EQ(ea.reading_rad, eb.reading_rad);
  EXPECT_NE(ea.reading_rad, ec.reading_rad);
}

// Error of s after n steps of true travel 0.002 m per step, over `runs` independent runs.
struct ErrorStats {
  double mean_m = 0.0, var_m2 = 0.0;
};
ErrorStats error_statistics(const OdometryParams& p, double noise_rad, int steps, int runs, std::uint64_t seed) {
  EncoderModelParams ep;
  ep.noise_stddev_rad = noise_rad;
  Rng rng(seed);
  double sum = 0.0, sum2 = 0.0;
  for (int r = 0; r < runs; ++r) {
    EncoderModelState es;
    OdometryInput in;
    in.t_s = 0.0;
    in.encoder_angle_rad = encoder_readings(ep, es, rng);
    OdometryState st = odometry_step(p, OdometryState{}, in).state;
    for (int k = 1; k <= steps; ++k) {
      EncoderModelInput ein;
      ein.axis_travel_m = 0.002;
      ein.dt_s = 0.01;
      const EncoderModelStep e = encoder_step(ep, es, ein, rng);
      es = e.state;
      in.t_s = 0.01 * k;
      in.encoder_angle_rad = e.reading_rad;
      st = odometry_step(p, st, in).state;
    }
    const double err = st.s_m - 0.002 * steps;
    sum += err;
    sum2 += err * err;
  }
  ErrorStats s;
  s.mean_m = sum / runs;
  s.var_m2 = (sum2 - runs * s.mean_m * s.mean_m) / (runs - 1);
  return s;
}

TEST(Odometry, NoiseDoesNotAccumulateWithTheMean) {
  // Independent N(0, sigma) on every reading: s - s_true = r_w / 3 * sum_i (n_i,last - n_i,first),
  // variance (r_w / 3)^2 * 3 * 2 sigma^2 = (2/3) r_w^2 sigma^2 = 1.80267e-7 m^2 for sigma = 0.01 rad,
  // after 5 steps as after 200. 4000 runs: the sample variance's relative standard error is
  // sqrt(2 / 3999) = 2.2%; 8% is 3.6 of them. The mean's standard error is 4.25e-4 / sqrt(4000) = 6.7e-6.
  OdometryParams p;
  p.combine = OdometryCombine::mean;
  const double expected_var = 2.0 / 3.0 * 0.052 * 0.052 * 1e-4;
  for (int steps : {5, 200}) {
    const ErrorStats s = error_statistics(p, 0.01, steps, 4000, 7 + steps);
    EXPECT_NEAR(s.var_m2 / expected_var, 1.0, 0.08) << steps << " steps";
    EXPECT_LT(std::abs(s.mean_m), 4.0 * 6.7e-6) << steps << " steps";
  }
}

TEST(Odometry, SmallNoisePassesTheOutlierRuleUntouched) {
  // sigma = 0.002 rad: per-step rim noise sqrt(2) * 0.002 * 0.052 = 1.5e-4 m, far inside the
  // 1.25 mm tolerance, so no wheel is ever rejected and the variance is (2/3) r_w^2 sigma^2 =
  // 7.2107e-9 m^2 as for the mean.
  const OdometryParams p;  // reject_outlier
  const double expected_var = 2.0 / 3.0 * 0.052 * 0.052 * 4e-6;
  const ErrorStats s = error_statistics(p, 0.002, 100, 4000, 11);
  EXPECT_NEAR(s.var_m2 / expected_var, 1.0, 0.08);
}

}  // namespace
}  // namespace inpipe::control
