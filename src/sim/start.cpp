// How a run starts: the initial pose, the physics step, and the run state at tick 0.
#include <cmath>
#include <limits>

#include "inpipe/core/error.hpp"
#include "inpipe/sim/two_wheel.hpp"
#include "run_state.hpp"

namespace inpipe::sim {

// The initial pose: the settled V stance, then the initial deviation about the body centre; each
// arm rests where its wheel meets the wall; a wheel that would sink into the wall even when folded
// pushes the body toward the axis until it does not.
physics::InitialState initial_state(const Assets& a) {
  const RunStart& st = a.spec.start;
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();
  X_PB.linear() = rotation_from_euler123({st.roll_rad, st.pitch_rad, st.yaw_rad});
  X_PB.translation() = Eigen::Vector3d(0.0, -a.stance.sag_m, 0.0);
  const StanceGeometry& g = a.stance_geometry;
  std::array<ArmSolution, 3> arms{};
  for (int iter = 0; iter < 200; ++iter) {
    bool moved = false;
    for (int i = 0; i < 3; ++i) {
      arms[i] = arm_touching_wall(g, X_PB, i);
      if (arms[i].penetration_m > 0.0) {
        const Eigen::Vector3d c = X_PB * wheel_centre_B(g, i, arms[i].beta_rad);
        const Eigen::Vector3d outward(0.0, c.y(), c.z());
        X_PB.translation() -= (arms[i].penetration_m + 1e-6) * outward.normalized();
        moved = true;
      }
    }
    if (!moved) break;
  }
  for (int i = 0; i < 3; ++i)
    if (arms[i].penetration_m > 0.0)
      throw InputError(a.spec.source_file, "start",
                       "the initial deviation cannot be placed in this pipe: wheel " +
                           std::to_string(i + 1) + " meets the wall even with its arm folded");
  // The hull (a capsule along body x) must start inside the pipe too. The distance from the axis
  // is convex along the capsule's segment, so its ends bound it.
  const double half_segment = 0.5 * a.multibody.body_length_m - a.multibody.body_radius_m;
  for (const double end : {-half_segment, half_segment}) {
    const Eigen::Vector3d p = X_PB * Eigen::Vector3d(end, 0.0, 0.0);
    const double reach = std::hypot(p.y(), p.z()) + a.multibody.body_radius_m;
    if (reach > g.pipe_radius_m)
      throw InputError(a.spec.source_file, "start",
                       "the initial pose puts the robot's hull " + std::to_string((reach - g.pipe_radius_m) * 1e3) +
                           " mm inside the pipe wall; reduce start.pitch/yaw or use a larger pipe");
  }
  physics::InitialState init;
  init.X_WB = a.route.frame_at(st.s_m) * X_PB;
  for (int i = 0; i < 3; ++i) init.beta_rad[i] = arms[i].beta_rad;
  // insertion.mode insert: every string pulled, every arm on its fold stop (the lower arms already
  // are in the V stance; the upper one leaves the wall).
  if (a.spec.insertion.mode == RunInsertionMode::insert)
    for (int i = 0; i < 3; ++i)
      if (a.spec.insertion.folds[i]) init.beta_rad[i] = a.spec.insertion.fold_beta_rad;
  return init;
}

physics::StepSpec step_spec(const Assets& a) { return a.spec.step; }

namespace {

// Strings start just slack (2 mm) at the initial arm angles; paying out releases them to 2 mm
// beyond the length at the raised stop, so a released string never holds the arm.
constexpr double kSlack_m = 0.002;

// rescue.two_wheel_balance: while the machine holds wheel 1 off the wall the lower wheels are driven
// by the two-wheel balancer, designed at arm 1's lift target (its fold stop) and the pass speed;
// its reference follows the same ramped reference as the stabilizer's.
// A lift is refused before the run when the balancer's own trim at the pass speed already lies
// beyond monitor.unstable_angle: the lean it would have to hold is the monitor's `unstable`, so the
// lift cannot end in a pass (docs/physics-findings.md section 9 has the trims against the flows and
// how lifts beyond them were lost). The machine then runs as without two_wheel_balance (the paper's
// machine), and the run ends as that machine ends it. Within the angle a lift can still be lost: the
// refusal rules out only lifts that cannot end in a pass.
void design_balancer(const Assets& a, RunState& st) {
  st.rescue_params = a.rescue;
  if (!a.spec.rescue.on || !a.rescue.two_wheel_balance) return;
  st.balancer.emplace(two_wheel_balance_params(a, control::lift_angle_rad(a.rescue)), a.spec.clock.control_period_s,
                      a.rescue.pass_speed_mps, a.torque_limit_Nm);
  st.result.balance_trim_tilt_deg = rad2deg(st.balancer->trim().tilt_rad);
  if (std::abs(st.balancer->trim().tilt_rad) > a.spec.monitor.unstable_angle_rad) {
    st.result.balanced_lift_refused = true;
    st.rescue_params.two_wheel_balance = false;
    st.balancer.reset();
  }
}

}  // namespace

// Gains designed once at the goal speed; the reference then ramps from 0 (settle) to the goal.
RunState::RunState(const Assets& a)
    : world(a.multibody, a.wall, step_spec(a), initial_state(a)),
      imu_noise(derive_seed(a.spec.seed, static_cast<std::uint64_t>(RngStream::imu_noise))),
      encoder_noise(derive_seed(a.spec.seed, static_cast<std::uint64_t>(RngStream::encoder_noise))),
      stabilizer(a.model, a.spec.clock.control_period_s, a.spec.plan.speed_mps, a.torque_limit_Nm, a.tuning) {
  stabilizer.track_speed_reference(0.0);
  payout_length_m = robot::string_length_m(a.winch.geometry, a.multibody.beta_max_rad) + kSlack_m;
  const physics::RobotState x0 = world.read_state();
  // Inserting, the strings the sequence pulls start taut at the fold stop (they hold the arms from
  // tick 0), the others paid out (the upper one of insertion.fold lower_arms rides the wall).
  const bool inserting = a.spec.insertion.mode == RunInsertionMode::insert;
  for (int i = 0; i < 3; ++i) {
    const double held_m = robot::string_length_m(a.winch.geometry, x0.beta_rad[i]);
    winches.emplace_back(a.winch, !inserting ? held_m + kSlack_m : a.spec.insertion.folds[i] ? held_m : payout_length_m);
  }
  controls.winch_target_beta_rad.fill(std::numeric_limits<double>::quiet_NaN());
  controls.winch_tension_N.fill(std::numeric_limits<double>::quiet_NaN());
  controls.wheel_torque_Nm.fill(std::numeric_limits<double>::quiet_NaN());
  s_hint_m = a.spec.start.s_m;
  drive_start_tick = a.spec.clock.settle_ticks;
  odometry.s_m = a.spec.start.s_m;
  s_estimate_m = a.spec.start.s_m;

  result.seed = a.spec.seed;
  result.arm_module = a.arm_module.name;
  for (int i = 0; i < 3; ++i) result.settled_beta_deg[i] = rad2deg(a.stance.beta_rad[i]);
  result.settled_sag_mm = a.stance.sag_m * 1e3;
  design_balancer(a, *this);
  start_insertion(a, *this);
}

}  // namespace inpipe::sim
