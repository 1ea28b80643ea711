// The simulated IMU of the sense phase (src/sim/sense.cpp) on a hand-set run state: at rest the
// accelerometer reads -g in the body frame (specific force), after a step it reads the velocity's
// change over the control period less g, plus its bias; the gyro reads the body rates in the body
// frame. The IMU's noise is set to zero here, so the readings are exact.
#include <gtest/gtest.h>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "phases.hpp"

namespace inpipe::sim {
namespace {

TEST(Imu, SpecificForceAndBodyRatesFromTheBodysMotion) {
  config::Scenario sc = config::default_scenario();
  sc.sensors.imu_angle_noise_rad = 0.0;
  sc.sensors.imu_rate_noise_rad_s = 0.0;
  sc.sensors.accelerometer_noise_mps2 = 0.0;
  sc.sensors.accelerometer_bias_mps2 = 0.02;
  const Assets a = build_assets(sc);
  const Eigen::Vector3d bias = Eigen::Vector3d::Constant(0.02);
  ASSERT_EQ(a.spec.clock.control_every_ticks, 1);
  RunState st(a);
  sense(a, st);
  const physics::RobotState x0 = st.world.read_state();
  const Eigen::Matrix3d R0 = x0.X_WB.linear();
  // The first control tick has no earlier velocity: zero acceleration, f = R_BW (0 - g).
  EXPECT_TRUE(st.slip.imu.f_B_mps2.isApprox(R0.transpose() * -a.gravity_W + bias, 1e-12)) << st.slip.imu.f_B_mps2.transpose() << " / " << (R0.transpose() * -a.gravity_W).transpose() << " v0 " << x0.v_WB_W.transpose();
  EXPECT_NEAR((st.slip.imu.f_B_mps2 - bias).norm(), 9.81, 1e-9);
  EXPECT_TRUE(st.slip.imu.R_WB.isApprox(R0, 1e-15));
  // Push the base and step once: a_W = (v1 - v0) / dt.
  st.world.add_base_force_W(Eigen::Vector3d(3.0, 0.0, 1.0));
  st.world.step();
  ++st.tick;
  sense(a, st);
  const physics::RobotState x1 = st.world.read_state();
  const Eigen::Matrix3d R1 = x1.X_WB.linear();
  const Eigen::Vector3d a_W = (x1.v_WB_W - x0.v_WB_W) / a.dt_s;
  EXPECT_GT(a_W.norm(), 0.1) << x1.v_WB_W.transpose();  // the push moved it
  EXPECT_TRUE(st.slip.imu.f_B_mps2.isApprox(R1.transpose() * (a_W - a.gravity_W) + bias, 1e-9));
  EXPECT_LT((st.slip.imu.w_B_rad_s - R1.transpose() * x1.w_WB_W).norm(), 1e-12);
}

}  // namespace
}  // namespace inpipe::sim
