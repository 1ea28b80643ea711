// The stabilizer on its own design model and in closed loop with the nonlinear rigid-body model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inpipe/control/stabilizer.hpp"
#include "inpipe/core/euler.hpp"
#include "test_params.hpp"

namespace inpipe::control {
namespace {

using test::realistic_params;
using test::state_with_angles;

constexpr double kControlDt_s = 0.01;  // assumed 100 Hz control loop
constexpr double kPlantDt_s = 1e-3;    // RK4 step of the plant, 10 per control period
constexpr double kTorqueLimit_Nm = 0.5;  // assumed motor limit for these tests

StabilizerObservation observe(const RigidBodyState& x) {
  return {x(4), x(5), x(10), x(11), x(6)};
}

struct ClosedLoopRun {
  bool diverged = false;            // pitch beyond 80 deg (the Euler chart ends at 90) or non-finite
  double settle_time_s = -1.0;      // last time |pitch| or |yaw| was >= 0.5 deg
  RigidBodyState final_state;
  double max_speed_error_last_s_mps = 0.0;  // over the last second
};

ClosedLoopRun run_closed_loop(Stabilizer& stab, const RigidBodyModelParams& p, RigidBodyState x,
                              double duration_s) {
  ClosedLoopRun run;
  const int periods = static_cast<int>(std::lround(duration_s / kControlDt_s));
  const int substeps = static_cast<int>(std::lround(kControlDt_s / kPlantDt_s));
  for (int k = 0; k < periods; ++k) {
    const double t_s = k * kControlDt_s;
    if (std::max(std::abs(x(4)), std::abs(x(5))) >= deg2rad(0.5)) run.settle_time_s = t_s;
    if (t_s >= duration_s - 1.0) {
      run.max_speed_error_last_s_mps =
          std::max(run.max_speed_error_last_s_mps, std::abs(x(6) - stab.speed_reference_mps()));
    }
    const Eigen::Vector3d tau = stab.torques(observe(x));
    x = simulate(p, x, tau, kPlantDt_s, substeps);
    if (!x.allFinite() || std::abs(x(4)) > deg2rad(80.0)) {
      run.diverged = true;
      break;
    }
  }
  run.final_state = x;
  return run;
}

bool recovered(const ClosedLoopRun& run, double speed_ref_mps) {
  return !run.diverged && run.settle_time_s < 5.0 && std::abs(run.final_state(4)) < deg2rad(0.5) &&
         std::abs(run.final_state(5)) < deg2rad(0.5) &&
         run.max_speed_error_last_s_mps < 0.01 * speed_ref_mps;
}

TEST(Stabilizer, DesignIsStableAndHoldsTrimAtZeroError) {
  const RigidBodyModelParams p = realistic_params();
  Stabilizer stab(p, kControlDt_s, 0.2, kTorqueLimit_Nm);
  EXPECT_LT(stab.design().residual, 1e-9);
  EXPECT_TRUE(stab.gains().allFinite());
  // Trim of 0.2 m/s: (33.36 * 0.6346^2) * 0.052 / 3 = 0.23286 N m per wheel.
  EXPECT_NEAR(stab.trim_torques_Nm()(0), 33.36 * 0.6346 * 0.6346 * 0.052 / 3.0, 1e-12);
  const Eigen::Vector3d tau = stab.torques({0.0, 0.0, 0.0, 0.0, 0.2});
  EXPECT_LT((tau - stab.trim_torques_Nm()).norm(), 1e-15);
  EXPECT_EQ(stab.speed_error_integral_m(), 0.0);
  // Pitch is held by wheels 2 and 3 only (sin mu_1 = 0): a positive pitch error must push wheel 2
  // (mu = 120 deg, positive pitch moment) down and wheel 3 up, and leave wheel 1 at trim.
  const Eigen::Vector3d dtau = stab.torques({deg2rad(1.0), 0.0, 0.0, 0.0, 0.2}) - stab.trim_torques_Nm();
  EXPECT_LT(dtau(1), 0.0);
  EXPECT_GT(dtau(2), 0.0);
  EXPECT_NEAR(dtau(0), 0.0, 1e-9);
  std::printf("[ stabilizer ] DARE doubling steps %d, relative residual %.2e\n", stab.design().iterations,
              stab.design().residual);
  std::printf("[ stabilizer ] K (rows: wheels; cols: pitch, yaw, pitch_rate, yaw_rate, dv, int dv)\n");
  for (int i = 0; i < 3; ++i) {
    std::printf("[ stabilizer ]   % .4e % .4e % .4e % .4e % .4e % .4e\n", stab.gains()(i, 0),
                stab.gains()(i, 1), stab.gains()(i, 2), stab.gains()(i, 3), stab.gains()(i, 4), stab.gains()(i, 5));
  }
}

TEST(Stabilizer, AntiWindupStopsIntegratingWhileSaturated) {
  Stabilizer stab(realistic_params(), kControlDt_s, 0.2, kTorqueLimit_Nm);
  // Small speed error: unsaturated, the integral advances by dt * error.
  Eigen::Vector3d tau = stab.torques({0.0, 0.0, 0.0, 0.0, 0.19});
  EXPECT_LT(tau.cwiseAbs().maxCoeff(), kTorqueLimit_Nm);
  EXPECT_NEAR(stab.speed_error_integral_m(), kControlDt_s * -0.01, 1e-15);
  // A 30 deg pitch saturates a wheel: the integral is left alone, torques are clamped.
  tau = stab.torques({deg2rad(30.0), 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(tau.cwiseAbs().maxCoeff(), kTorqueLimit_Nm, 1e-15);
  EXPECT_NEAR(stab.speed_error_integral_m(), kControlDt_s * -0.01, 1e-15);
}

TEST(Stabilizer, SpeedReferenceChangeReTrimsAndRedesigns) {
  const RigidBodyModelParams p = realistic_params();
  Stabilizer stab(p, kControlDt_s, 0.2, kTorqueLimit_Nm);
  const auto K_02 = stab.gains();
  stab.set_speed_reference(0.4);
  EXPECT_EQ(stab.speed_reference_mps(), 0.4);
  EXPECT_LT((stab.trim_torques_Nm() - trim_wheel_torques(p, 0.4)).norm(), 1e-15);
  // Drag damping grows with speed (A(v,v) = -2 c (v - v_flow) / m), so the speed gains change.
  EXPECT_GT(std::abs(stab.gains()(0, 4) - K_02(0, 4)), 1e-6 * std::abs(K_02(0, 4)));
  EXPECT_NEAR(stab.plant().A(4, 4), -2.0 * 33.36 * (0.4 + 0.4346) / 0.64, 1e-6);
}

TEST(Stabilizer, ClosedLoopRecoversFromTenDegreesAndTracksSpeed) {
  const RigidBodyModelParams p = realistic_params();
  struct Case { const char* name; double pitch_deg, yaw_deg, speed0_mps; };
  const Case cases[] = {{"pitch 10 deg", 10.0, 0.0, 0.2}, {"yaw 10 deg", 0.0, 10.0, 0.2},
                        {"pitch and yaw 10 deg, from rest", 10.0, 10.0, 0.0}};
  for (const Case& c : cases) {
    Stabilizer stab(p, kControlDt_s, 0.2, kTorqueLimit_Nm);
    const ClosedLoopRun run = run_closed_loop(
        stab, p, state_with_angles(c.speed0_mps, 0.0, deg2rad(c.pitch_deg), deg2rad(c.yaw_deg)), 6.0);
    ASSERT_FALSE(run.diverged) << c.name;
    EXPECT_LT(run.settle_time_s, 5.0) << c.name;
    EXPECT_LT(std::abs(run.final_state(4)), deg2rad(0.5)) << c.name;
    EXPECT_LT(std::abs(run.final_state(5)), deg2rad(0.5)) << c.name;
    EXPECT_LT(run.max_speed_error_last_s_mps, 0.01 * 0.2) << c.name;
    std::printf("[ stabilizer ] %s: settled (|angle| < 0.5 deg) after %.2f s, last-second |v - 0.2| <= %.1e m/s\n",
                c.name, run.settle_time_s, run.max_speed_error_last_s_mps);
  }
}

TEST(Stabilizer, IntegralActionRemovesModelMismatch) {
  // Designed on the nominal model, run on a plant with 20 % more drag and uneven normal forces: the
  // trim thrust is wrong, and only the speed-error integral can close the gap. (There is no integral
  // on the angles: an unmodelled constant moment, e.g. from contacts off G, leaves a steady tilt.)
  const RigidBodyModelParams design = realistic_params();
  RigidBodyModelParams plant = design;
  plant.drag_coeff_N_s2_per_m2 *= 1.2;
  plant.normal_force_N = {5.5, 11.0, 11.6};
  Stabilizer stab(design, kControlDt_s, 0.2, kTorqueLimit_Nm);
  const ClosedLoopRun run =
      run_closed_loop(stab, plant, state_with_angles(0.2, 0.0, deg2rad(10.0), deg2rad(10.0)), 8.0);
  ASSERT_FALSE(run.diverged);
  EXPECT_LT(run.settle_time_s, 5.0);
  EXPECT_LT(run.max_speed_error_last_s_mps, 0.01 * 0.2);
  // Without the integral the speed would sit where the nominal trim thrust meets the larger drag:
  // 1.2 c (v - v_flow)^2 = c (0.2 - v_flow)^2, v = 0.6346 / sqrt(1.2) - 0.4346 = 0.1447 m/s (plus what
  // the proportional speed gain recovers); the integral must hold a nonzero correction.
  EXPECT_GT(std::abs(stab.speed_error_integral_m()), 1e-4);
  std::printf("[ stabilizer ] mismatched plant: settled after %.2f s, last-second |v - 0.2| <= %.1e m/s\n",
              run.settle_time_s, run.max_speed_error_last_s_mps);
}

TEST(Stabilizer, LargestRecoveredInitialDeviation) {
  // Scan 5..45 deg of initial pitch, yaw, and both at once, at v = v_ref = 0.2 m/s; "recovered" means
  // |angles| < 0.5 deg within 5 s and speed within 1 % over the last second of 6 s. This is the free
  // body of the model: the pipe wall that would stop a large tilt is not modelled.
  const RigidBodyModelParams p = realistic_params();
  const char* names[] = {"pitch", "yaw", "pitch+yaw"};
  double worst_largest_deg = 1e9;
  for (int mode = 0; mode < 3; ++mode) {
    double largest_deg = 0.0;
    for (int d = 5; d <= 45; d += 5) {
      const double a = deg2rad(d);
      Stabilizer stab(p, kControlDt_s, 0.2, kTorqueLimit_Nm);
      const ClosedLoopRun run = run_closed_loop(
          stab, p, state_with_angles(0.2, 0.0, mode != 1 ? a : 0.0, mode != 0 ? a : 0.0), 6.0);
      if (!recovered(run, 0.2)) break;
      largest_deg = d;
    }
    std::printf("[ stabilizer ] largest recovered initial %s deviation (5 deg steps up to 45): %.0f deg\n",
                names[mode], largest_deg);
    worst_largest_deg = std::min(worst_largest_deg, largest_deg);
  }
  EXPECT_GE(worst_largest_deg, 10.0);
}

}  // namespace
}  // namespace inpipe::control
