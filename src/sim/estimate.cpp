// estimate: what the controllers measure and where they believe the robot is.
#include "phases.hpp"

namespace inpipe::sim {

namespace {

// Odometry from the encoders (readings with noise and quantization; slip is whatever Bullet's
// wheels do); the believed state is the truth measured against the route's frame at the estimate.
void odometry_estimate(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  control::EncoderModelState truth;
  truth.true_angle_rad = st.x.wheel_angle_rad;
  control::OdometryInput oin;
  oin.t_s = static_cast<double>(st.tick) * a.dt_s;
  oin.encoder_angle_rad = control::encoder_readings(sn.encoder, truth, st.encoder_noise);
  oin.pitch_rate_rad_s = st.truth.euler_rates.y();
  oin.yaw_rate_rad_s = st.truth.euler_rates.z();
  oin.off_wall[0] = st.rescue_out.balance_two_wheels;  // the rescue's last step: wheel 1 lifted
  const control::OdometryStep os = control::odometry_step(sn.odometry_params, st.odometry, oin);
  st.odometry = os.state;
  st.believed = sense_at(a, st.x, os.output.s_est_m);
  st.s_estimate_m = os.output.s_est_m;
}

}  // namespace

void estimate(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  st.believed = st.truth;
  if (sn.odometry) odometry_estimate(a, st);
  // The IMU's and the speed sensor's white noise, drawn in this order from one stream.
  control::StabilizerObservation& obs = st.obs;
  obs.pitch_rad = st.believed.euler.pitch_rad + st.imu_noise.normal(0.0, sn.imu_angle_noise_rad);
  obs.yaw_rad = st.believed.euler.yaw_rad + st.imu_noise.normal(0.0, sn.imu_angle_noise_rad);
  obs.pitch_rate_rad_s = st.believed.euler_rates.y() + st.imu_noise.normal(0.0, sn.imu_rate_noise_rad_s);
  obs.yaw_rate_rad_s = st.believed.euler_rates.z() + st.imu_noise.normal(0.0, sn.imu_rate_noise_rad_s);
  obs.forward_speed_mps = st.believed.speed_mps + st.imu_noise.normal(0.0, sn.speed_noise_mps);
}

}  // namespace inpipe::sim
