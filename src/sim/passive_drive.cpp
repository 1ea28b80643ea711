// The passive drive (passive_drive.hpp): any topology, with speed loops or the re-derived stabilizer.
#include "inpipe/sim/passive_drive.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include "inpipe/control/wheel_layout.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/mass_properties.hpp"
#include "inpipe/robot/spring.hpp"
#include "phases.hpp"

namespace inpipe::sim {

namespace {

// Ring r's arm k: its roll mu about the body axis and its pivot in the body frame.
physics::ArmSpec ring_arm(const robot::RobotParams& r, const StanceGeometry& g, int ring, int k) {
  const robot::Topology& t = r.topology;
  physics::ArmSpec arm;
  arm.mu_rad = 2.0 * M_PI / t.arms_per_ring * k + (ring == 1 ? t.ring_roll_offset_rad : 0.0);
  const double x = g.pivot_axial_offset_m - (ring == 1 ? t.ring_spacing_m : 0.0);
  arm.pivot_B = Eigen::Vector3d(x, g.pivot_radius_m * std::cos(arm.mu_rad), g.pivot_radius_m * std::sin(arm.mu_rad));
  return arm;
}

// The stabilizer's design model of the topology (PassiveDriveTuning::stabilized) on the centred pose
// with every arm at beta0: the hull and each arm's parts (assets.hpp's arm_mass), for every arm.
control::WheelLayoutModel layout_model(const Assets& a, double beta0_rad) {
  const robot::RobotParams& r = a.scenario.robot;
  const physics::MultibodySpec& mb = a.multibody;
  std::vector<physics::ArmSpec> arms(mb.arms.begin(), mb.arms.end());
  arms.insert(arms.end(), mb.more_arms.begin(), mb.more_arms.end());
  std::vector<robot::MassComponent> parts{robot::make_component(
      mb.base_mass_kg, mb.base_inertia_kgm2.asDiagonal().toDenseMatrix(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero())};
  std::vector<Eigen::Vector3d> wheel_centres;
  for (const physics::ArmSpec& arm : arms) {
    const ArmMass m = arm_mass(r, mb, arm, beta0_rad);
    parts.push_back(m.arm);
    parts.push_back(m.wheel);
    wheel_centres.push_back(m.wheel_centre_B);
  }
  const robot::MassProperties whole = robot::combine(parts);
  control::WheelLayoutModel m;
  m.body = a.model;  // gravity, drag and flow as the paper's model at the start
  m.body.mass_kg = whole.mass_kg;
  m.body.inertia_G_kgm2 = whole.inertia_about_com_kgm2;
  m.body.wheel_radius_m = r.wheel_radius_m;
  m.body.contact_radius_m = a.stance_geometry.pipe_radius_m;
  const double press_N = robot::normal_force_N(a.spring, beta0_rad, 0.0);
  for (std::size_t i = 0; i < arms.size(); ++i)
    m.wheels.push_back({arms[i].mu_rad, wheel_centres[i].x() - whole.com_B.x(), press_N});
  return m;
}

// Fewer wheels on the wall than this, for longer than monitor.lost_contact: lost_contact.
constexpr int kMinWheelsOnWall = 3;

}  // namespace

Assets build_passive_assets(const config::Scenario& scenario) {
  // The full stack's assets of the same robot with the paper's ring (the wall, route, flow, spring,
  // motors and monitor limits are the same for every topology), then the topology's arms.
  config::Scenario paper_ring = scenario;
  paper_ring.robot.topology = robot::Topology{};
  Assets a = build_assets(paper_ring);
  a.scenario.robot.topology = scenario.robot.topology;
  const robot::RobotParams& r = a.scenario.robot;
  const robot::Topology& t = r.topology;
  physics::MultibodySpec& mb = a.multibody;
  mb.more_arms.clear();
  int index = 0;
  for (int ring = 0; ring < t.rings; ++ring)
    for (int k = 0; k < t.arms_per_ring; ++k, ++index) {
      const physics::ArmSpec arm = ring_arm(r, a.stance_geometry, ring, k);
      if (index < 3)
        mb.arms[index] = arm;
      else
        mb.more_arms.push_back(arm);
    }
  const double half_length_m = 0.5 * r.body_length_m;
  const double rear_pivot_m = a.stance_geometry.pivot_axial_offset_m - (t.rings == 2 ? t.ring_spacing_m : 0.0);
  if (rear_pivot_m < -half_length_m)
    throw InputError(scenario.source_file, "robot.topology.ring_spacing",
                     "ring 2's pivots at x = " + message_number(rear_pivot_m) + " m lie beyond the hull's rear end (-" +
                         message_number(half_length_m) + " m): with arm.pivot_axial_offset " +
                         message_number(a.stance_geometry.pivot_axial_offset_m) +
                         " m the spacing can be at most " +
                         message_number(a.stance_geometry.pivot_axial_offset_m + half_length_m) +
                         " m, or body.length must grow");
  if (a.spec.start.s_m - half_length_m < 0.0)
    throw InputError(scenario.source_file, "start.axial_position_m",
                     "the hull's rear end would start " + message_number(half_length_m - a.spec.start.s_m) +
                         " m before the network's start: start at least " + message_number(half_length_m) + " m in");
  return a;
}

namespace {

// Every wheel on the wall with the body centred: pivot radius + a sin(beta) = R - r_wheel, within
// the stops.
double wall_touching_beta_rad(const StanceGeometry& g) {
  const double reach = (g.pipe_radius_m - g.wheel_radius_m - g.pivot_radius_m) / g.arm_length_m;
  return std::clamp(std::asin(std::clamp(reach, -1.0, 1.0)), g.beta_min_rad, g.beta_max_rad);
}

// The body on the axis at the start, rolled by roll_rad, every one of its n arms at beta0.
physics::InitialState centred_start(const Assets& a, double roll_rad, int n, double beta0_rad) {
  physics::InitialState init;
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();
  X_PB.linear() = Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  init.X_WB = a.route.frame_at(a.spec.start.s_m) * X_PB;
  init.beta_rad = {beta0_rad, beta0_rad, beta0_rad};
  init.more_beta_rad.assign(n - 3, beta0_rad);
  return init;
}

}  // namespace

PassiveDriveResult passive_drive(const Assets& a, double roll_rad, const PassiveDriveTuning& tuning) {
  const physics::MultibodySpec& mb = a.multibody;
  const int n = 3 + static_cast<int>(mb.more_arms.size());
  const double beta0 = wall_touching_beta_rad(a.stance_geometry);
  physics::PhysicsWorld world(mb, a.wall, a.spec.step, centred_start(a, roll_rad, n, beta0));

  const RunClock& clock = a.spec.clock;
  const RunMonitor& mon = a.spec.monitor;
  const double dt = a.dt_s;
  PassiveDriveResult res;
  res.arms = n;
  res.min_wheels_on_wall = n;
  std::vector<double> angle_error_rad(n, 0.0);
  std::optional<control::LayoutStabilizer> stabilizer;
  Eigen::VectorXd stabilizer_torques = Eigen::VectorXd::Zero(n);
  if (tuning.stabilized) {
    stabilizer.emplace(layout_model(a, beta0), a.spec.clock.control_period_s, a.spec.plan.speed_mps, a.torque_limit_Nm,
                       a.tuning);
    stabilizer->track_speed_reference(0.0);
  }
  double s_hint = a.spec.start.s_m, s_drive_start = 0.0, v_ref = 0.0;
  std::int64_t few_wheels_ticks = 0;
  std::deque<std::pair<std::int64_t, double>> progress;  // (tick, s) every kProgressEvery_ticks
  const auto finish = [&](Outcome o, std::string detail, std::int64_t tick, double s_m) {
    res.outcome = o;
    res.detail = std::move(detail) + format(" at t = %.3f s, s = %.3f m", static_cast<double>(tick) * dt, s_m);
    res.s_end_m = s_m;
    res.sim_time_s = static_cast<double>(tick + 1) * dt;
    res.final_beta_rad = world.read_arm_states().beta_rad;
    for (const physics::WheelContact& c : world.read_all_wheel_contacts()) res.final_on_wall.push_back(c.in_contact());
    return res;
  };
  // The state after a tick's step is the next tick's: read once per tick, after the step.
  const auto sensed = [&](const physics::RobotState& x) {
    return sense_at(a, x, a.route.nearest_s(x.X_WB.translation(), s_hint, kSearchWindow_m));
  };
  Sensed truth = sensed(world.read_state());
  physics::ArmStates arms = world.read_arm_states();
  for (std::int64_t tick = 0;; ++tick) {
    s_hint = truth.s_m;
    const bool driving = tick >= clock.settle_ticks;
    if (tick == clock.settle_ticks) s_drive_start = truth.s_m;
    if (driving) v_ref = std::min(a.spec.plan.speed_mps, v_ref + a.spec.plan.acceleration_mps2 * dt);
    const double w_ref = v_ref / mb.wheel_radius_m;
    if (stabilizer && tick % clock.control_every_ticks == 0) {
      stabilizer->track_speed_reference(v_ref);
      control::StabilizerObservation obs;
      obs.pitch_rad = truth.euler.pitch_rad;
      obs.yaw_rad = truth.euler.yaw_rad;
      obs.pitch_rate_rad_s = truth.euler_rates(1);
      obs.yaw_rate_rad_s = truth.euler_rates(2);
      obs.forward_speed_mps = truth.speed_mps;
      stabilizer_torques = stabilizer->torques(obs);
    }
    for (int i = 0; i < n; ++i) {
      const double beta = arms.beta_rad[i];
      world.add_arm_torque(i, robot::spring_moment_Nm(a.spring, beta) -
                                  a.spec.actuation.arm_damping_Nm_s_per_rad * arms.beta_rate_rad_s[i]);
      if (stabilizer) {
        world.add_wheel_torque(i, robot::apply_limits_Nm(a.wheel_motor, stabilizer_torques(i), arms.wheel_rate_rad_s[i]));
        continue;
      }
      const double e = w_ref - arms.wheel_rate_rad_s[i];
      const double wanted = tuning.speed_gain_Nm_s_per_rad * e + tuning.integral_gain_Nm_per_rad * angle_error_rad[i];
      const double applied = robot::apply_limits_Nm(a.wheel_motor, wanted, arms.wheel_rate_rad_s[i]);
      if (applied == wanted) angle_error_rad[i] += e * dt;  // anti-windup: no integration while limited
      world.add_wheel_torque(i, applied);
    }
    const double drag_N = robot::drag_force_N(a.drag.coeff_N_s2_per_m2, truth.speed_mps - a.flow_velocity_mps);
    world.add_base_force_W(drag_N * truth.X_WP.linear().col(0));
    world.step();

    // The monitors, on the state after the step.
    const physics::RobotState after = world.read_state();
    const Sensed now = sensed(after);
    if (!world.state_is_finite()) return finish(Outcome::physics_fault, "non-finite state", tick, now.s_m);
    if (after.v_WB_W.norm() > mon.max_speed_mps)
      return finish(Outcome::physics_fault, format("body speed %.3f m/s beyond monitor.max_speed", after.v_WB_W.norm()),
                    tick, now.s_m);
    const double pitch_deg = rad2deg(now.euler.pitch_rad), yaw_deg = rad2deg(now.euler.yaw_rad);
    if (driving) res.max_tilt_deg = std::max({res.max_tilt_deg, std::abs(pitch_deg), std::abs(yaw_deg)});
    if (std::abs(pitch_deg) > mon.unstable_angle_deg || std::abs(yaw_deg) > mon.unstable_angle_deg)
      return finish(Outcome::unstable,
                    format("pitch %.2f deg, yaw %.2f deg: beyond monitor.unstable_angle %s deg", pitch_deg, yaw_deg,
                           message_number(mon.unstable_angle_deg).c_str()),
                    tick, now.s_m);
    int on_wall = 0;
    for (const physics::WheelContact& c : world.read_all_wheel_contacts()) on_wall += c.in_contact() ? 1 : 0;
    if (driving) res.min_wheels_on_wall = std::min(res.min_wheels_on_wall, on_wall);
    few_wheels_ticks = on_wall < kMinWheelsOnWall ? few_wheels_ticks + 1 : 0;
    if (few_wheels_ticks > mon.lost_contact_ticks)
      return finish(Outcome::lost_contact,
                    format("%d of %d wheels on the wall for %.3f s, longer than monitor.lost_contact", on_wall, n,
                           static_cast<double>(few_wheels_ticks) * dt),
                    tick, now.s_m);
    if (driving) res.distance_m = now.s_m - s_drive_start;
    if (driving && res.distance_m >= a.spec.plan.goal_distance_m)
      return finish(Outcome::passed, format("%.3f m driven", res.distance_m), tick, now.s_m);
    if (tick + 1 >= clock.timeout_ticks)
      return finish(Outcome::timeout, format("goal.timeout reached with %.3f m driven", res.distance_m), tick, now.s_m);
    if (driving && (tick - clock.settle_ticks) % kProgressEvery_ticks == 0) {
      progress.emplace_back(tick, now.s_m);
      while (progress.size() > 1 && progress[1].first <= tick - mon.stuck_window_ticks) progress.pop_front();
      if (progress.front().first <= tick - mon.stuck_window_ticks &&
          now.s_m - progress.front().second < mon.stuck_min_progress_m)
        return finish(Outcome::stuck,
                      format("progress %.3f m in %.3f s, less than monitor.stuck_min_progress",
                             now.s_m - progress.front().second,
                             static_cast<double>(tick - progress.front().first) * dt),
                      tick, now.s_m);
    }
    truth = now;
    arms = world.read_arm_states();
  }
}

}  // namespace inpipe::sim
