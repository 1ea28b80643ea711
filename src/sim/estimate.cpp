// estimate: what the controllers measure and where they believe the robot is.
#include <cmath>

#include "inpipe/control/arm_contacts.hpp"
#include "phases.hpp"

namespace inpipe::sim {

namespace {

// The encoders' readings this control tick (noise and quantization; slip is whatever Bullet's
// wheels do), drawn in every mode from their own stream: the slip detector reads them, and odometry.
void read_encoders(const Assets& a, RunState& st) {
  control::EncoderModelState truth;
  truth.true_angle_rad = st.x.wheel_angle_rad;
  st.slip.encoder_rad = control::encoder_readings(a.spec.sensing.encoder, truth, st.encoder_noise);
}

// Odometry from the encoders; the believed state is the truth measured against the route's frame at
// the estimate.
void odometry_estimate(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  control::OdometryInput oin;
  oin.t_s = static_cast<double>(st.tick) * a.dt_s;
  oin.encoder_angle_rad = st.slip.encoder_rad;
  oin.pitch_rate_rad_s = st.truth.euler_rates.y();
  oin.yaw_rate_rad_s = st.truth.euler_rates.z();
  oin.off_wall[0] = st.rescue_out.balance_two_wheels;  // the rescue's last step: wheel 1 lifted
  const control::OdometryStep os = control::odometry_step(sn.odometry_params, st.odometry, oin);
  st.odometry = os.state;
  st.believed = sense_at(a, st.x, os.output.s_est_m);
  st.s_estimate_m = os.output.s_est_m;
}

// The slip detector (every mode): encoders, the IMU, the sign of last tick's wheel torques, and each
// wheel's contact from the arm encoders (control/arm_contacts.hpp).
void watch_slip(const Assets& a, RunState& st) {
  SlipWatch& w = st.slip;
  control::SlipInput in;
  in.t_s = static_cast<double>(st.tick) * a.dt_s;
  in.encoder_angle_rad = w.encoder_rad;
  in.w_B_rad_s = w.imu.w_B_rad_s;
  in.f_B_mps2 = w.imu.f_B_mps2;
  in.R_WB = w.imu.R_WB;
  in.wheel_torque_Nm = st.wheel_torque_Nm;  // actuate has not run yet this tick: the last tick's
  in.off_wall[0] = st.rescue_out.balance_two_wheels;
  w.contact_yz_m = control::arm_contacts(a.rescue.arm, st.x.beta_rad).from_centreline;
  in.contact_yz_m = w.contact_yz_m;
  const control::SlipStep step = control::slip_step(a.spec.sensing.slip, w.state, in);
  w.state = step.state;
  w.out = step.output;
}

// The fused localizer (control/localization.hpp) from the known start: the wheels the slip detector
// trusts this step, its IMU speed while none is, the gyro, the attitude and the contacts; the route
// map over the assets' route (the map update stays off, LocalizationParams::map_update).
void fused_estimate(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  FusedWatch& f = st.fused;
  if (!f.map) {
    f.map.emplace(a.route);
    f.state = control::initial_localization(sn.localization, a.spec.start.s_m, 0.0);
  }
  const SlipWatch& w = st.slip;
  control::LocalizationInput in;
  in.t_s = static_cast<double>(st.tick) * a.dt_s;
  in.encoder_angle_rad = w.encoder_rad;
  in.w_B_rad_s = w.imu.w_B_rad_s;
  in.R_WB = w.imu.R_WB;
  in.wheel_trusted = w.out.trusted;
  in.body_speed_mps = w.out.body_speed_mps;
  in.contact_yz_m = w.contact_yz_m;
  const control::LocalizationStep step = control::localization_step(sn.localization, f.state, in, *f.map);
  f.state = step.state;
  f.out = step.output;
  st.believed = sense_at(a, st.x, f.out.s_est_m);
  st.s_estimate_m = f.out.s_est_m;
}

// The localization error s_est - s of this control tick: the largest, and at each junction's exit.
void tally_s_error(const Assets& a, RunState& st) {
  LocalizationTally& t = st.s_error;
  RunResult& res = st.result;
  const double err = st.believed.s_m - st.truth.s_m;
  const double t_s = static_cast<double>(st.tick) * a.dt_s;
  if (std::abs(err) > t.max_abs_error_m) {
    t.max_abs_error_m = std::abs(err);
    res.max_abs_s_error_m = std::abs(err);
    res.max_s_error_m = err;
    res.max_s_error_t_s = t_s;
    res.max_s_error_s_m = st.truth.s_m;
  }
  const std::vector<network::Junction>& js = a.route.junctions();
  while (t.next_exit < js.size() && st.truth.s_m >= js[t.next_exit].s_end_m) {
    res.junction_exit_s_errors.push_back({js[t.next_exit].id, js[t.next_exit].s_end_m, t_s, err});
    ++t.next_exit;
  }
}

// The events the detector raised this step, with where the robot was and believed it was.
void keep_slip_events(const RunState& st, RunResult& res) {
  for (const control::SlipEvent& e : st.slip.out.events) {
    SlipRecord r;
    r.kind = e.kind;
    r.wheel = e.wheel;
    r.t_start_s = e.t_start_s;
    r.t_detected_s = e.t_detected_s;
    r.s_m = st.truth.s_m;
    r.s_est_m = st.believed.s_m;
    r.wheel_speed_mps = st.slip.out.wheel_speed_mps;
    r.body_speed_mps = st.slip.out.body_speed_mps;
    r.true_speed_mps = st.truth.speed_mps;
    res.slip_events.push_back(r);
  }
}

}  // namespace

void estimate(const Assets& a, RunState& st) {
  const RunSensing& sn = a.spec.sensing;
  st.believed = st.truth;
  read_encoders(a, st);
  watch_slip(a, st);
  if (sn.odometry) odometry_estimate(a, st);
  if (sn.fused) fused_estimate(a, st);
  keep_slip_events(st, st.result);
  tally_s_error(a, st);
  // The IMU's and the speed sensor's white noise, drawn in this order from one stream.
  control::StabilizerObservation& obs = st.obs;
  obs.pitch_rad = st.believed.euler.pitch_rad + st.imu_noise.normal(0.0, sn.imu_angle_noise_rad);
  obs.yaw_rad = st.believed.euler.yaw_rad + st.imu_noise.normal(0.0, sn.imu_angle_noise_rad);
  obs.pitch_rate_rad_s = st.believed.euler_rates.y() + st.imu_noise.normal(0.0, sn.imu_rate_noise_rad_s);
  obs.yaw_rate_rad_s = st.believed.euler_rates.z() + st.imu_noise.normal(0.0, sn.imu_rate_noise_rad_s);
  obs.forward_speed_mps = st.believed.speed_mps + st.imu_noise.normal(0.0, sn.speed_noise_mps);
}

}  // namespace inpipe::sim
