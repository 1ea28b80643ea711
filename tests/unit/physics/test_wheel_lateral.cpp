// The creep law of physics/wheel_lateral.hpp on made-up numbers worked by hand, and the soft
// solver row that carries it into Bullet, iterated as Bullet's Gauss-Seidel row update does
// (btMultiBodyConstraintSolver::resolveSingleConstraintRowGeneric):
//   d_lambda = rhs - lambda cfm - (J dv) jac_diag_inv,   J dv = A lambda.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "inpipe/physics/wheel_lateral.hpp"

namespace inpipe::physics {
namespace {

WheelLateralModel model(double c_alpha, double v_min) {
  WheelLateralModel m;
  m.kind = WheelLateral::creep;
  m.cornering_stiffness_N_per_rad = c_alpha;
  m.min_speed_mps = v_min;
  return m;
}

TEST(CreepLaw, IsTheSlipAngleLawAboveTheMinimumSpeed) {
  const WheelLateralModel m = model(140.0, 0.05);
  // 0.2 m/s travel, 2 mm/s sideways: slip angle 0.01 rad -> 1.4 N against the slip.
  EXPECT_NEAR(creep_force_N(m, 0.2, 0.002), -1.4, 1e-12);
  EXPECT_NEAR(creep_force_N(m, -0.2, -0.002), 1.4, 1e-12);  // backwards: same magnitude, opposes the slip
  EXPECT_NEAR(creep_damping_N_s_per_m(m, 0.2), 700.0, 1e-9);
  EXPECT_NEAR(creep_damping_N_s_per_m(m, 0.3), 466.66666666666669, 1e-9);
  // Below v_min the damping is frozen at C_alpha / v_min = 2800 N s/m.
  EXPECT_NEAR(creep_damping_N_s_per_m(m, 0.0), 2800.0, 1e-9);
  EXPECT_NEAR(creep_damping_N_s_per_m(m, 0.01), 2800.0, 1e-9);
  EXPECT_EQ(creep_force_N(m, 0.2, 0.0), 0.0);
  EXPECT_THROW(creep_damping_N_s_per_m(model(0.0, 0.05), 0.2), std::invalid_argument);
  EXPECT_THROW(creep_damping_N_s_per_m(model(140.0, 0.0), 0.2), std::invalid_argument);
}

TEST(CreepLaw, StaysInsideTheFrictionCircleLeftByTheTraction) {
  const WheelLateralModel m = model(140.0, 0.05);
  // mu N = 5 N, traction 3 N: 4 N left sideways (3-4-5).
  EXPECT_NEAR(creep_force_in_cone_N(m, 0.2, 0.002, 5.0, 3.0), -1.4, 1e-12);  // inside: unchanged
  EXPECT_NEAR(creep_force_in_cone_N(m, 0.2, 0.01, 5.0, 3.0), -4.0, 1e-12);   // 7 N asked, 4 N left
  EXPECT_NEAR(creep_force_in_cone_N(m, 0.2, -0.01, 5.0, -3.0), 4.0, 1e-12);
  EXPECT_EQ(creep_force_in_cone_N(m, 0.2, 0.01, 5.0, 6.0), 0.0);             // traction already sliding
}

// One row, iterated from zero as Bullet does, converges to the implicit damper lambda = -c dt v_new,
// i.e. lambda = -c dt v0 / (1 + c dt A).
TEST(CreepRow, GaussSeidelFixedPointIsTheImplicitDamper) {
  struct Case { double A, v0, c, dt; };
  for (const Case k : {Case{10.0, 0.004, 2800.0, 0.001}, Case{10.0, -0.01, 700.0, 0.001}, Case{0.5, 0.1, 50.0, 0.002}}) {
    const SoftRow r = damper_row(k.A, k.v0, k.c, k.dt);
    double lambda = 0.0;
    for (int it = 0; it < 200; ++it) {
      const double jdv = k.A * lambda;  // velocity change along the row from the impulse so far
      lambda += r.rhs - lambda * r.cfm - jdv * r.jac_diag_inv;
    }
    const double v_new = k.v0 + k.A * lambda;
    EXPECT_NEAR(lambda, -k.c * k.dt * v_new, 1e-15);
    EXPECT_NEAR(lambda, -k.c * k.dt * k.v0 / (1.0 + k.c * k.dt * k.A), 1e-15);
    // A single row converges in one update (its exact solve).
    EXPECT_NEAR(r.rhs, -k.c * k.dt * k.v0 / (1.0 + k.c * k.dt * k.A), 1e-15);
  }
}

// The damper is implicit: even when c dt A is far above the explicit limit of 2, the step removes
// part of the slip and never reverses it (no overshoot).
TEST(CreepRow, IsStableForAnyDamping) {
  for (const double c : {1.0, 1e3, 1e6, 1e9}) {
    const SoftRow r = damper_row(10.0, 0.01, c, 0.001);
    const double v_new = 0.01 + 10.0 * r.rhs;
    EXPECT_GE(v_new, 0.0) << c;
    EXPECT_LE(v_new, 0.01) << c;
  }
}

}  // namespace
}  // namespace inpipe::physics
