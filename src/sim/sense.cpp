// sense: the robot's true state relative to the route.
#include <Eigen/Geometry>
#include <algorithm>

#include "phases.hpp"

namespace inpipe::sim {

namespace {

// A small rotation of white noise, std sigma about each axis.
Eigen::Matrix3d noise_rotation(Rng& rng, double sigma_rad) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v(k) = rng.normal(0.0, sigma_rad);
  const double angle = v.norm();
  return angle > 0.0 ? Eigen::AngleAxisd(angle, v / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

// The IMU on a control tick: the gyro's body rates, the accelerometer's specific force (the body
// velocity's change over the control period, less gravity, in the body frame) and the attitude, each
// with its noise (drawn in that order from the IMU's own stream). The first control tick has no
// earlier velocity: its acceleration is taken as zero (the robot starts at rest).
void read_imu(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  SlipWatch& w = st.slip;
  if (!w.started) {
    w.noise = Rng(derive_seed(a.spec.seed, kImuBodyStream));
    w.v_prev_W = st.x.v_WB_W;
    w.started = true;
  }
  const Eigen::Matrix3d R_WB = st.x.X_WB.linear();
  const Eigen::Vector3d a_W = (st.x.v_WB_W - w.v_prev_W) / a.spec.clock.control_period_s;
  w.v_prev_W = st.x.v_WB_W;
  ImuReading& r = w.imu;
  r.w_B_rad_s = R_WB.transpose() * st.x.w_WB_W;
  for (int k = 0; k < 3; ++k) r.w_B_rad_s(k) += w.noise.normal(0.0, sn.imu_rate_noise_rad_s);
  r.R_WB = R_WB * noise_rotation(w.noise, sn.imu_angle_noise_rad);
  r.f_B_mps2 = R_WB.transpose() * (a_W - a.gravity_W);
  for (int k = 0; k < 3; ++k)
    r.f_B_mps2(k) += sn.accelerometer_bias_mps2 + w.noise.normal(0.0, sn.accelerometer_noise_mps2);
}

}  // namespace

Sensed sense_at(const Assets& a, const physics::RobotState& x, double s_m) {
  Sensed out;
  const Eigen::Vector3d p = x.X_WB.translation();
  out.s_m = std::clamp(s_m, 0.0, a.route.length_m());
  const Eigen::Isometry3d X_WP = a.route.frame_at(out.s_m);
  out.X_WP = X_WP;
  out.offset_P = X_WP.inverse() * p;
  const Eigen::Matrix3d R_PB = X_WP.linear().transpose() * x.X_WB.linear();
  out.euler = euler123_from_rotation(R_PB);
  const Eigen::Vector3d w_B = x.X_WB.linear().transpose() * x.w_WB_W;
  out.euler_rates = euler123_rate_matrix(out.euler).inverse() * w_B;
  out.speed_mps = x.v_WB_W.dot(X_WP.linear().col(0));
  return out;
}

// Ground truth relative to the route, near the previous arc length.
void sense(const Assets& a, RunState& st) {
  st.x = st.world.read_state();
  st.truth = sense_at(a, st.x, a.route.nearest_s(st.x.X_WB.translation(), st.s_hint_m, kSearchWindow_m));
  st.s_hint_m = st.truth.s_m;
  // Settle at zero speed, then drive; the distance driven counts from the true arc length here.
  // An insertion (insertion.hpp) holds the drive back until the robot has settled in the main.
  if (!st.driving && st.tick >= a.spec.clock.settle_ticks && st.insertion.may_drive) {
    st.driving = true;
    st.s_drive_start_m = st.truth.s_m;
    st.drive_start_tick = st.tick;
  }
  if (st.tick % a.spec.clock.control_every_ticks == 0) read_imu(a, st);
}

}  // namespace inpipe::sim
