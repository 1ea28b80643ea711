#include "inpipe/sim/physics_drive.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/euler.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/spring.hpp"

namespace inpipe::sim {

namespace {
// As sim/run.cpp: the nearest arc length is searched within 1 m of the last one.
constexpr double kSearchWindow_m = 1.0;
}  // namespace

PhysicsDrive::PhysicsDrive(const Assets& a, double settle_s, double speed_mps)
    : a_(a),
      settle_s_(settle_s),
      speed_mps_(speed_mps),
      stabilizer_(a.model, a.dt_s * a.scenario.sim.control_every_ticks, speed_mps, a.torque_limit_Nm, a.tuning),
      s_hint_m_(a.scenario.start.axial_position_m) {
  stabilizer_.track_speed_reference(0.0);
}

void PhysicsDrive::actuate(std::int64_t tick, physics::PhysicsWorld& world) {
  const config::Scenario& sc = a_.scenario;
  const double dt = a_.dt_s;
  const physics::RobotState x = world.read_state();
  s_hint_m_ = a_.route.nearest_s(x.X_WB.translation(), s_hint_m_, kSearchWindow_m);
  const Eigen::Isometry3d X_WP = a_.route.frame_at(s_hint_m_);
  const double speed_mps = x.v_WB_W.dot(X_WP.linear().col(0));
  if (tick % sc.sim.control_every_ticks == 0) {
    // The attitude as sim::run senses it: Euler 1-2-3 of R_PB and their rates.
    const Eigen::Matrix3d R_PB = X_WP.linear().transpose() * x.X_WB.linear();
    const Euler123 e = euler123_from_rotation(R_PB);
    const Eigen::Vector3d rates = euler123_rate_matrix(e).inverse() * (x.X_WB.linear().transpose() * x.w_WB_W);
    const double t_s = static_cast<double>(tick) * dt;
    if (t_s >= settle_s_) {
      const double step_mps = sc.goal.acceleration_mps2 * dt * sc.sim.control_every_ticks;
      stabilizer_.track_speed_reference(std::min(speed_mps_, stabilizer_.speed_reference_mps() + step_mps));
    }
    control::StabilizerObservation obs;
    obs.pitch_rad = e.pitch_rad;
    obs.yaw_rad = e.yaw_rad;
    obs.pitch_rate_rad_s = rates.y();
    obs.yaw_rate_rad_s = rates.z();
    obs.forward_speed_mps = speed_mps;
    command_Nm_ = stabilizer_.torques(obs);
  }
  for (int i = 0; i < 3; ++i) {
    world.add_arm_torque(i, robot::spring_moment_Nm(a_.spring, x.beta_rad[i]) -
                                sc.robot.arm_damping_Nm_s_per_rad * x.beta_rate_rad_s[i]);
    applied_Nm_[i] = robot::apply_limits_Nm(a_.wheel_motor, command_Nm_[i], x.wheel_rate_rad_s[i]);
    world.add_wheel_torque(i, applied_Nm_[i]);
  }
  const double drag = robot::drag_force_N(a_.drag.coeff_N_s2_per_m2, speed_mps - a_.flow_velocity_mps);
  world.add_base_force_W(drag * X_WP.linear().col(0));
}

}  // namespace inpipe::sim
