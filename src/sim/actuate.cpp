// actuate: everything applied to the Bullet world this tick, every tick (Bullet clears forces and
// joint torques after each step): springs, damping, strings, wheel motors, drag.
#include <cmath>

#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/spring.hpp"
#include "phases.hpp"

namespace inpipe::sim {

namespace {

// The winch's command for arm i: a tension (a hook's), an arm angle, or the string paid out when the
// target is released (NaN) after the winch held it.
void command_winch(RunState& st, int i) {
  const RunControls& c = st.controls;
  robot::RescueWinch& w = st.winches[i];
  if (!std::isnan(c.winch_tension_N[i])) {
    w.command_tension_N(c.winch_tension_N[i]);
    st.winch_engaged[i] = true;
  } else if (std::isnan(c.winch_target_beta_rad[i])) {
    if (st.winch_engaged[i]) w.command_free_length_m(st.payout_length_m);
    st.winch_engaged[i] = false;
  } else {
    w.command_arm_angle_rad(c.winch_target_beta_rad[i]);
    st.winch_engaged[i] = true;
  }
}

}  // namespace

void actuate(const Assets& a, RunState& st) {
  const double dt = a.dt_s;
  const physics::RobotState& x = st.x;
  for (int i = 0; i < 3; ++i) {
    const double beta = x.beta_rad[i], beta_rate = x.beta_rate_rad_s[i];
    command_winch(st, i);
    st.string_tension_N[i] = st.winches[i].step(dt, beta, beta_rate);
    st.applied.arm_torque_Nm[i] = robot::spring_moment_Nm(a.spring, beta) -
                                  a.spec.actuation.arm_damping_Nm_s_per_rad * beta_rate +
                                  st.winches[i].joint_torque_Nm(st.string_tension_N[i], beta);
    st.world.add_arm_torque(i, st.applied.arm_torque_Nm[i]);
    // A hook's wheel torque replaces the controllers' (NaN: theirs); either goes through the motor's
    // speed-torque limits.
    const double commanded_Nm = std::isnan(st.controls.wheel_torque_Nm[i]) ? st.tau_cmd[i] : st.controls.wheel_torque_Nm[i];
    st.wheel_torque_Nm[i] = robot::apply_limits_Nm(a.wheel_motor, commanded_Nm, x.wheel_rate_rad_s[i]);
    st.wheel_current_A[i] = robot::winding_current_A(a.wheel_motor, st.wheel_torque_Nm[i], x.wheel_rate_rad_s[i]);
    st.world.add_wheel_torque(i, st.wheel_torque_Nm[i]);
    st.applied.wheel_torque_Nm[i] = st.wheel_torque_Nm[i];
  }
  // Drag of the water relative to the robot, along the route's axis at the true arc length.
  const double v_rel = st.truth.speed_mps - a.flow_velocity_mps;
  st.drag_N = robot::drag_force_N(a.drag.coeff_N_s2_per_m2, v_rel);
  st.applied.base_force_W_N = st.drag_N * st.truth.X_WP.linear().col(0);
  // An insertion rod's push or a tether's pull on the folded robot (insertion.hpp), along the axis.
  if (st.insertion.push_force_N != 0.0)
    st.applied.base_force_W_N += st.insertion.push_force_N * st.truth.X_WP.linear().col(0);
  st.world.add_base_force_W(st.applied.base_force_W_N);
}

}  // namespace inpipe::sim
