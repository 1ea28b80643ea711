#include "inpipe/sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <optional>

#include "inpipe/control/odometry.hpp"
#include "inpipe/control/phase_machine.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/two_wheel.hpp"
#include "inpipe/sim/wall_gaps.hpp"

namespace inpipe::sim {

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::passed: return "passed";
    case Outcome::stuck: return "stuck";
    case Outcome::lost_contact: return "lost_contact";
    case Outcome::unstable: return "unstable";
    case Outcome::timeout: return "timeout";
    case Outcome::physics_fault: return "physics_fault";
  }
  return "unknown";
}

// The initial pose: the settled V stance, then the scenario's initial deviation about the body
// centre; each arm rests where its wheel meets the wall; a wheel that would sink into the wall even
// when folded pushes the body toward the axis until it does not.
physics::InitialState initial_state(const Assets& a) {
  const config::StartConfig& st = a.scenario.start;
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
      throw InputError(a.scenario.source_file, "start",
                       "the initial deviation cannot be placed in this pipe: wheel " +
                           std::to_string(i + 1) + " meets the wall even with its arm folded");
  // The hull (a capsule along body x) must start inside the pipe too. The distance from the axis
  // is convex along the capsule's segment, so its ends bound it.
  const double half_segment = 0.5 * a.multibody.body_length_m - a.multibody.body_radius_m;
  for (const double end : {-half_segment, half_segment}) {
    const Eigen::Vector3d p = X_PB * Eigen::Vector3d(end, 0.0, 0.0);
    const double reach = std::hypot(p.y(), p.z()) + a.multibody.body_radius_m;
    if (reach > g.pipe_radius_m)
      throw InputError(a.scenario.source_file, "start",
                       "the initial pose puts the robot's hull " + std::to_string((reach - g.pipe_radius_m) * 1e3) +
                           " mm inside the pipe wall; reduce start.pitch/yaw or use a larger pipe");
  }
  physics::InitialState init;
  init.X_WB = a.route.frame_at(st.axial_position_m) * X_PB;
  for (int i = 0; i < 3; ++i) init.beta_rad[i] = arms[i].beta_rad;
  return init;
}

physics::StepSpec step_spec(const Assets& a) {
  physics::StepSpec step;
  step.dt_s = a.dt_s;
  step.solver_iterations = a.scenario.sim.solver_iterations;
  step.gravity_W = a.gravity_W;
  step.wheel_lateral = a.scenario.pipe.wheel_lateral;
  return step;
}

namespace {

struct Sensed {
  double s_m, speed_mps;
  Euler123 euler;
  Eigen::Vector3d euler_rates;
  Eigen::Vector3d offset_P;
  Eigen::Isometry3d X_WP;  // route frame at s_m
};

// Assumed: the lifted wheel's speed loop (rescue.two_wheel_balance) has a 50 ms time constant, faster
// than the stabilizer's 0.065 s half-decay time (docs/physics-findings.md section 5).
constexpr double kLiftedWheelSpin_s = 0.05;

// Ground truth relative to the route, near the previous arc length (the body moves far less than
// the search window in one tick; the window keeps the cost independent of the route's length).
constexpr double kSearchWindow_m = 1.0;

// The state relative to the route's frame at arc length s_m (the truth, or an estimate).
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

Sensed sense(const Assets& a, const physics::RobotState& x, double s_hint_m) {
  return sense_at(a, x, a.route.nearest_s(x.X_WB.translation(), s_hint_m, kSearchWindow_m));
}

// The clearance query of wheel i: the track line from the wheel's wall point (radially outward
// from the wheel centre in the route's cross-section through it) along the route's axis there.
clearance::TrackProbe wheel_probe(const Assets& a, const physics::RobotState& x, int i, double s_hint_m) {
  const Eigen::Vector3d c_W = x.wheel_centre_W[i];
  const double s_w = a.route.nearest_s(c_W, s_hint_m, kSearchWindow_m);
  const Eigen::Isometry3d X_WP = a.route.frame_at(s_w);
  const Eigen::Vector3d c_P = X_WP.inverse() * c_W;
  Eigen::Vector3d radial_P(0.0, c_P.y(), c_P.z());
  radial_P.normalize();
  const double R = a.route.radius_at(s_w);
  clearance::TrackProbe p;
  p.contact_W = X_WP * (R * radial_P);
  p.ahead_W = X_WP.linear().col(0).normalized();
  p.inward_W = -(X_WP.linear() * radial_P).normalized();
  p.horizon_m = a.scenario.rescue.horizon_m;
  p.track_half_width_m = a.scenario.rescue.track_half_width_m;
  p.max_height_m = R;  // anything taller is outside the bore
  p.want_height_at_first = false;  // the rescue machine reads the distance and the tallest height only
  return p;
}

// The route's next junction as the phase machine sees it (control/phase_machine.hpp). A tee taken
// into its branch ends, for the machine, at the tee's centre (where the route leaves the run).
control::JunctionAhead junction_ahead(const network::Route& route, double s_m) {
  control::JunctionAhead j;
  const std::optional<network::Junction> n = route.next_junction(s_m);
  if (!n) return j;
  j.s_begin_m = n->s_begin_m;
  j.s_end_m = n->s_end_m;
  j.angle_rad = n->angle_rad;
  j.bend_radius_m = n->bend_radius_m;
  j.bore_after_m = n->radius_end_m;
  const Eigen::Vector2d toward(n->turn_toward_P.y(), n->turn_toward_P.z());
  if (toward.norm() > 0.5) j.turn_toward_yz = toward.normalized();
  switch (n->kind) {
    case network::SegmentKind::bend: j.kind = control::JunctionAhead::bend; break;
    case network::SegmentKind::reducer: j.kind = control::JunctionAhead::reducer; break;
    case network::SegmentKind::tee:
      if (n->choice && *n->choice == network::TeeChoice::branch) {
        j.kind = control::JunctionAhead::tee_branch;
        for (const network::RoutePiece& p : route.pieces())
          if (p.segment == n->segment && p.part == network::RoutePart::run_to_centre) j.s_end_m = p.s_end_m;
      } else {
        j.kind = control::JunctionAhead::tee_run;
      }
      break;
    case network::SegmentKind::straight: break;
  }
  return j;
}

}  // namespace

RunResult run(const Assets& a, const RunHooks& hooks) {
  const auto wall_start = std::chrono::steady_clock::now();
  const config::Scenario& sc = a.scenario;
  const double dt = a.dt_s;
  const int tick_hz = sc.sim.tick_hz;

  physics::PhysicsWorld world(a.multibody, a.wall, step_spec(a), initial_state(a));

  // Gains designed once at the goal speed; the reference then ramps from 0 (settle) to the goal.
  control::Stabilizer stabilizer(a.model, dt * sc.sim.control_every_ticks, sc.goal.speed_mps,
                                 a.torque_limit_Nm, a.tuning);
  stabilizer.track_speed_reference(0.0);
  std::vector<robot::RescueWinch> winches;
  // Strings start just slack (2 mm) at the initial arm angles; paying out releases them to 2 mm
  // beyond the length at the raised stop, so a released string never holds the arm.
  constexpr double kSlack_m = 0.002;
  const double payout_length_m = robot::string_length_m(a.winch.geometry, a.multibody.beta_max_rad) + kSlack_m;
  {
    const physics::RobotState x0 = world.read_state();
    for (int i = 0; i < 3; ++i)
      winches.emplace_back(a.winch, robot::string_length_m(a.winch.geometry, x0.beta_rad[i]) + kSlack_m);
  }
  Rng noise(derive_seed(sc.sim.seed, static_cast<std::uint64_t>(RngStream::imu_noise)));

  RunResult res;
  res.seed = sc.sim.seed;
  res.arm_module = a.arm_module.name;
  for (int i = 0; i < 3; ++i) res.settled_beta_deg[i] = rad2deg(a.stance.beta_rad[i]);
  res.settled_sag_mm = a.stance.sag_m * 1e3;

  const std::int64_t settle_ticks = std::llround(sc.start.settle_s * tick_hz);
  const std::int64_t transient_ticks = std::llround(sc.monitor.transient_s * tick_hz);
  const std::int64_t timeout_ticks = std::llround(sc.goal.timeout_s * tick_hz);
  const std::int64_t lost_ticks = std::llround(sc.monitor.lost_contact_s * tick_hz);
  const std::int64_t stuck_ticks = std::llround(sc.monitor.stuck_window_s * tick_hz);
  const int control_every = sc.sim.control_every_ticks;
  const int record_every = sc.sim.record_every_ticks;

  Eigen::Vector3d tau_cmd = Eigen::Vector3d::Zero();
  std::array<std::int64_t, 3> no_contact_run{}, contact_ticks{};
  double s_drive_start = 0.0;
  bool driving = false;
  std::deque<std::pair<std::int64_t, double>> progress;  // (tick, s) every 100 ticks while driving
  double speed_sum = 0.0;
  std::int64_t steady_ticks = 0;
  std::array<double, 3> torque_sum{}, current_sum{}, friction_use_sum{};
  const double mu_contact = sc.robot.wheel_friction * sc.pipe.wall_friction;
  RunControls controls;
  controls.winch_target_beta_rad.fill(std::numeric_limits<double>::quiet_NaN());
  controls.winch_tension_N.fill(std::numeric_limits<double>::quiet_NaN());
  controls.wheel_torque_Nm.fill(std::numeric_limits<double>::quiet_NaN());
  std::array<bool, 3> winch_engaged{};
  bool done = false;
  std::int64_t tick = 0;
  double s_hint_m = sc.start.axial_position_m;

  // Self-rescue: the machine runs every control step once the robot drives (the settle phase is the
  // stabilizer's own start-up). Its inputs are the sensed state of the step: the previous tick's
  // wheel currents and string tensions, the arm angles (encoders), the noisy attitude and speed.
  // The arc length is the one the controllers believe (sensors.localization), as for the phase machine.
  const bool rescue_on = sc.rescue.mode != config::RescueMode::off;
  const bool predictive = sc.rescue.mode == config::RescueMode::predictive;
  control::RescueState rescue_state;
  control::RescueOutput rescue_out;
  // rescue.two_wheel_balance: while the machine holds wheel 1 off the wall the lower wheels are
  // driven by the two-wheel balancer, designed at arm 1's lift target (its fold stop) and the pass
  // speed; its reference follows the same ramped reference as the stabilizer's.
  // A lift is refused before the run when the balancer's own trim at the pass speed already lies
  // beyond monitor.unstable_angle: the lean it would have to hold is the monitor's `unstable`, so
  // the lift cannot end in a pass (docs/physics-findings.md section 9: against the fitted 0.43 m/s
  // flow the trim is -54.6 deg, and the robot was lost within 0.34 s of a lift at 0.3 m/s, trim
  // -31.2 deg). The machine then runs as without two_wheel_balance (the paper's machine), and the run
  // ends as that machine ends it (against the fitted flow, stuck at a crown tee's opening). Within
  // the angle a lift can still be lost: the refusal rules out only lifts that cannot end in a pass.
  control::RescueParams rescue_params = a.rescue;
  std::optional<control::TwoWheelBalancer> balancer;
  if (rescue_on && a.rescue.two_wheel_balance) {
    balancer.emplace(two_wheel_balance_params(a, control::lift_angle_rad(a.rescue)), dt * sc.sim.control_every_ticks,
                     a.rescue.pass_speed_mps, a.torque_limit_Nm);
    res.balance_trim_tilt_deg = rad2deg(balancer->trim().tilt_rad);
    if (std::abs(balancer->trim().tilt_rad) > sc.monitor.unstable_angle_rad) {
      res.balanced_lift_refused = true;
      rescue_params.two_wheel_balance = false;
      balancer.reset();
    }
  }
  std::array<double, 3> last_current{}, last_tension{};
  // Predictive: the last clearance answer per wheel and the arc length it was taken at; between
  // queries its distance is dead-reckoned by the distance driven since (clamped at 0: over it).
  double query_s_m = 0.0;
  std::array<clearance::TrackClearance, 3> last_look{};  // each wheel's last answer: the next query's hint
  std::array<control::WheelClearance, 3> last_gap{};      // each wheel's last wall gap (the map's)
  Eigen::Vector2d body_offset_est = Eigen::Vector2d::Zero();  // for the wall gaps (sim/wall_gaps.hpp)
  std::int64_t next_query_tick = 0, last_query_tick = -1;
  std::array<control::WheelClearance, 3> clearance_now{};
  bool rescue_gave_up = false;
  // The speed reference left the plan (a rescue override): it returns to the plan at the goal's
  // acceleration, the same limit the start ramp uses, and follows an override at that rate too.
  bool off_plan = false;
  // Multi-phase motion control (controller.phase_machine): its speed plan replaces the ramp. The
  // stabilizer measures its attitude against the route's frame at the robot's arc length, so in a
  // bend "hold zero" already follows the centreline; the machine's rate feed-forward is not used.
  const bool phases_on = sc.controller.phase_machine;
  control::PhaseParams phase_params;
  phase_params.cruise_speed_mps = sc.goal.speed_mps;
  phase_params.acceleration_mps2 = sc.goal.acceleration_mps2;
  // The smallest bore the wheels fit in: every arm on its fold stop, the body centred (the phase
  // machine stops before a junction into a narrower bore, e.g. a 12 in tee branch for the 14 in
  // module: 170.1 mm of folded reach against 152.4 mm).
  phase_params.min_bore_radius_m = control::wheel_reach_m(a.rescue.arm, a.rescue.arm.beta_min_rad);
  control::PhaseState phase_state;
  std::string phase_label = "drive";
  bool phase_blocked = false;
  // Localization (sensors.localization): odometry from the known start.
  const bool odometry_on = sc.sensors.localization == config::Localization::odometry;
  control::OdometryParams odometry_params;
  odometry_params.wheel_radius_m = sc.robot.wheel_radius_m;
  odometry_params.contact_radius_m = a.model.contact_radius_m;
  control::OdometryState odometry_state;
  odometry_state.s_m = sc.start.axial_position_m;
  control::EncoderModelParams encoder_params;
  encoder_params.wheel_radius_m = sc.robot.wheel_radius_m;
  encoder_params.contact_radius_m = a.model.contact_radius_m;
  encoder_params.noise_stddev_rad = sc.sensors.encoder_noise_rad;
  encoder_params.counts_per_rev = sc.sensors.encoder_counts_per_rev;
  Rng encoder_noise(derive_seed(sc.sim.seed, static_cast<std::uint64_t>(RngStream::encoder_noise)));
  double s_estimate_m = sc.start.axial_position_m;

  for (; !done; ++tick) {
    const physics::RobotState x = world.read_state();
    const Sensed sensed = sense(a, x, s_hint_m);
    s_hint_m = sensed.s_m;

    // Phase: settle at zero speed, then drive at the goal speed.
    if (!driving && tick >= settle_ticks) {
      driving = true;
      s_drive_start = sensed.s_m;
    }
    // Control (every control_every ticks), on noisy measurements.
    if (tick % control_every == 0) {
      // Where the controllers believe the robot is: the truth, or odometry from the encoders
      // (readings with noise and quantization; slip is whatever Bullet's wheels do).
      Sensed believed = sensed;
      if (odometry_on) {
        control::EncoderModelState truth;
        truth.true_angle_rad = x.wheel_angle_rad;
        control::OdometryInput oin;
        oin.t_s = static_cast<double>(tick) * dt;
        oin.encoder_angle_rad = control::encoder_readings(encoder_params, truth, encoder_noise);
        oin.pitch_rate_rad_s = sensed.euler_rates.y();
        oin.yaw_rate_rad_s = sensed.euler_rates.z();
        oin.off_wall[0] = rescue_out.balance_two_wheels;  // the rescue's last step: wheel 1 lifted
        const control::OdometryStep os = control::odometry_step(odometry_params, odometry_state, oin);
        odometry_state = os.state;
        believed = sense_at(a, x, os.output.s_est_m);
        s_estimate_m = os.output.s_est_m;
      }
      control::StabilizerObservation obs;
      obs.pitch_rad = believed.euler.pitch_rad + noise.normal(0.0, sc.sensors.imu_angle_noise_rad);
      obs.yaw_rad = believed.euler.yaw_rad + noise.normal(0.0, sc.sensors.imu_angle_noise_rad);
      obs.pitch_rate_rad_s = believed.euler_rates.y() + noise.normal(0.0, sc.sensors.imu_rate_noise_rad_s);
      obs.yaw_rate_rad_s = believed.euler_rates.z() + noise.normal(0.0, sc.sensors.imu_rate_noise_rad_s);
      obs.forward_speed_mps = believed.speed_mps + noise.normal(0.0, sc.sensors.speed_noise_mps);
      double planned_mps = std::min(
          sc.goal.speed_mps, sc.goal.acceleration_mps2 * static_cast<double>(tick - settle_ticks + 1) * dt);
      if (phases_on && driving) {
        control::PhaseInput pin;
        pin.t_s = static_cast<double>(tick) * dt;
        pin.s_est_m = believed.s_m;
        pin.v_est_mps = obs.forward_speed_mps;
        pin.junction = junction_ahead(a.route, believed.s_m);
        pin.rescue_active = rescue_out.active;  // the rescue machine's last step
        pin.pitch_rad = obs.pitch_rad;
        pin.yaw_rad = obs.yaw_rad;
        pin.roll_rad = believed.euler.roll_rad;
        // No goal stop: the run ends when the monitor sees the goal distance driven.
        const control::PhaseStep ps = control::phase_step(phase_params, phase_state, pin);
        phase_state = ps.state;
        planned_mps = ps.output.speed_reference_mps;
        phase_label = control::to_string(ps.output.phase);
        phase_blocked = ps.output.phase == control::Phase::blocked;
      }

      if (rescue_on && driving) {
        // A query is due every clearance_every_ticks once the robot has moved clearance_min_travel_m
        // since the last one (the scene is static: standing or creeping, the answer barely changes),
        // and at least every clearance_max_every_ticks (the body can tilt without travelling).
        const bool query_due =
            tick >= next_query_tick &&
            (last_query_tick < 0 || std::abs(sensed.s_m - query_s_m) >= sc.rescue.clearance_min_travel_m ||
             tick - last_query_tick >= sc.rescue.clearance_max_every_ticks);
        if (predictive && query_due) {
          for (int i = 0; i < 3; ++i) {
            const clearance::TrackClearance c = clearance::look_ahead(
                *a.clearance, wheel_probe(a, x, i, sensed.s_m), last_look[i], sensed.s_m - query_s_m);
            last_look[i] = c;
          }
          // The body's offset from the pipe's axis is estimated from the arm encoders while every
          // wheel is on the wall (the rescue idle), and held while the rescue moves an arm.
          if (!rescue_out.active && !rescue_out.balance_two_wheels)
            body_offset_est = body_offset_from_arms(a, x.beta_rad, believed.euler.roll_rad);
          last_gap = wall_gaps_ahead(a, believed.s_m, believed.euler.roll_rad, body_offset_est);
          query_s_m = sensed.s_m;
          last_query_tick = tick;
          ++res.clearance_queries;
          next_query_tick = tick + sc.rescue.clearance_every_ticks;
        }
        for (int i = 0; i < 3; ++i) {
          const clearance::TrackClearance& c = last_look[i];
          clearance_now[i].obstacle_ahead = c.obstacle_ahead;
          clearance_now[i].distance_m = c.obstacle_ahead ? std::max(0.0, c.distance_m - (sensed.s_m - query_s_m))
                                                         : std::numeric_limits<double>::infinity();
          clearance_now[i].height_m = c.obstacle_ahead ? c.height_m : 0.0;
          clearance_now[i].wall_gap = false;
          // A wall gap nearer than the nearest obstacle is reported instead (the machine acts on the
          // nearest hazard of a wheel).
          const double gap_m = last_gap[i].distance_m - (sensed.s_m - query_s_m);
          if (last_gap[i].obstacle_ahead && (!c.obstacle_ahead || gap_m < clearance_now[i].distance_m)) {
            clearance_now[i] = last_gap[i];
            clearance_now[i].distance_m = std::max(0.0, gap_m);
          }
        }
        control::RescueInput in;
        in.t_s = static_cast<double>(tick) * dt;
        in.s_est_m = believed.s_m;
        in.v_est_mps = obs.forward_speed_mps;
        in.speed_reference_mps = planned_mps;
        in.pitch_rad = obs.pitch_rad;
        in.yaw_rad = obs.yaw_rad;
        in.pitch_rate_rad_s = obs.pitch_rate_rad_s;
        in.yaw_rate_rad_s = obs.yaw_rate_rad_s;
        in.wheel_current_A = last_current;
        in.arm_angle_rad = x.beta_rad;
        in.string_tension_N = last_tension;
        in.string_tension_limit_N.fill(a.string_tension_limit_N);
        in.clearance = clearance_now;
        const control::RescueStep step = control::rescue_step(rescue_params, rescue_state, in);
        rescue_state = step.state;
        rescue_out = step.output;
        if (rescue_out.event) res.rescue_events.push_back(*rescue_out.event);
        res.rescue_activations = rescue_out.activations;
        if (rescue_out.outcome == control::RescueOutcome::stuck) rescue_gave_up = true;
        for (int i = 0; i < 3; ++i)
          controls.winch_target_beta_rad[i] = rescue_out.arm_target_rad[i] ? *rescue_out.arm_target_rad[i]
                                                                            : std::numeric_limits<double>::quiet_NaN();
      }

      // Speed reference: the plan (the start ramp to the goal speed) or the rescue's override.
      if (driving) {
        const double step_mps = sc.goal.acceleration_mps2 * dt * control_every;
        const auto toward = [&](double target) {
          const double v = stabilizer.speed_reference_mps();
          return v + std::clamp(target - v, -step_mps, step_mps);
        };
        if (rescue_out.speed_override_mps) {
          stabilizer.track_speed_reference(toward(*rescue_out.speed_override_mps));
          off_plan = true;
        } else if (off_plan) {
          const double v = toward(planned_mps);
          stabilizer.track_speed_reference(v);
          if (v == planned_mps) off_plan = false;
        } else if (phases_on || stabilizer.speed_reference_mps() < sc.goal.speed_mps) {
          stabilizer.track_speed_reference(planned_mps);
        }
      }
      if (rescue_out.balance_two_wheels && balancer) {
        if (rescue_out.balance_started) balancer->engage(obs.yaw_rad);
        balancer->track_speed_reference(stabilizer.speed_reference_mps());
        control::TwoWheelObservation two;
        two.tilt_rad = obs.yaw_rad;
        two.tilt_rate_rad_s = obs.yaw_rate_rad_s;
        two.heading_rad = obs.pitch_rad;
        two.heading_rate_rad_s = obs.pitch_rate_rad_s;
        two.forward_speed_mps = obs.forward_speed_mps;
        tau_cmd = balancer->torques(two);
      } else {
        // The stabilizer was out of the loop while the robot balanced: its integrals start afresh.
        if (rescue_out.balance_ended) stabilizer.reset_integral();
        tau_cmd = stabilizer.torques(obs);
      }
      // While wheel 1 is lifted its motor keeps the rim at the robot's speed (a speed loop with time
      // constant kLiftedWheelSpin_s on the wheel's own inertia): the stabilizer's torque spins the
      // unloaded wheel up before the lift is detected, and a spinning wheel would kick the robot when
      // it lands. (Holding it from the start of the retraction takes wheel 1's torque from the
      // stabilizer while wheel 1 still carries the robot: reactive lifts at a stall then tip.)
      if (rescue_out.balance_two_wheels)
        tau_cmd[0] = a.multibody.wheel_inertia_kgm2.z() / kLiftedWheelSpin_s *
                     (obs.forward_speed_mps / sc.robot.wheel_radius_m - x.wheel_rate_rad_s[0]);
    }
    if (hooks.before_actuation) hooks.before_actuation(tick, controls);

    // Actuate, every tick: springs, damping, strings, motors, drag.
    std::array<double, 3> tau_wheel{}, current{}, tension{};
    Actuation applied;
    for (int i = 0; i < 3; ++i) {
      const double beta = x.beta_rad[i], beta_rate = x.beta_rate_rad_s[i];
      const double target = controls.winch_target_beta_rad[i];
      if (!std::isnan(controls.winch_tension_N[i])) {
        winches[i].command_tension_N(controls.winch_tension_N[i]);
        winch_engaged[i] = true;
      } else if (std::isnan(target)) {
        if (winch_engaged[i]) winches[i].command_free_length_m(payout_length_m);
        winch_engaged[i] = false;
      } else {
        winches[i].command_arm_angle_rad(target);
        winch_engaged[i] = true;
      }
      tension[i] = winches[i].step(dt, beta, beta_rate);
      applied.arm_torque_Nm[i] = robot::spring_moment_Nm(a.spring, beta) -
                                 sc.robot.arm_damping_Nm_s_per_rad * beta_rate +
                                 winches[i].joint_torque_Nm(tension[i], beta);
      world.add_arm_torque(i, applied.arm_torque_Nm[i]);
      const double commanded_Nm = std::isnan(controls.wheel_torque_Nm[i]) ? tau_cmd[i] : controls.wheel_torque_Nm[i];
      tau_wheel[i] = robot::apply_limits_Nm(a.wheel_motor, commanded_Nm, x.wheel_rate_rad_s[i]);
      current[i] = robot::winding_current_A(a.wheel_motor, tau_wheel[i], x.wheel_rate_rad_s[i]);
      world.add_wheel_torque(i, tau_wheel[i]);
      applied.wheel_torque_Nm[i] = tau_wheel[i];
    }
    const double v_rel = sensed.speed_mps - a.flow_velocity_mps;
    const double drag = robot::drag_force_N(a.drag.coeff_N_s2_per_m2, v_rel);
    applied.base_force_W_N = drag * sensed.X_WP.linear().col(0);
    world.add_base_force_W(applied.base_force_W_N);
    if (hooks.after_actuation) hooks.after_actuation(tick, applied);
    last_current = current;
    last_tension = tension;

    world.step();
    if (hooks.after_step) hooks.after_step(tick, world);

    // Observe after the step: contacts and health.
    const auto contacts = world.read_wheel_contacts();
    const double t_s = static_cast<double>(tick + 1) * dt;
    for (int i = 0; i < 3; ++i) {
      if (contacts[i].in_contact()) {
        ++contact_ticks[i];
        no_contact_run[i] = 0;
      } else {
        ++no_contact_run[i];
      }
    }
    // A wheel lifted on purpose (the balanced lift of wheel 1) is not a lost contact; the rescue
    // machine's own budget bounds the lift.
    if (rescue_out.balance_two_wheels) no_contact_run[0] = 0;
    const bool steady = driving && tick >= settle_ticks + transient_ticks;
    const double pitch_deg = std::abs(rad2deg(sensed.euler.pitch_rad));
    const double yaw_deg = std::abs(rad2deg(sensed.euler.yaw_rad));
    res.max_abs_pitch_deg_all = std::max(res.max_abs_pitch_deg_all, pitch_deg);
    res.max_abs_yaw_deg_all = std::max(res.max_abs_yaw_deg_all, yaw_deg);
    if (steady) {
      for (int i = 0; i < 3; ++i) {
        if (!contacts[i].in_contact()) continue;
        const double use = contacts[i].friction_force_N / (mu_contact * contacts[i].normal_force_N);
        friction_use_sum[i] += use;
        res.max_friction_use[i] = std::max(res.max_friction_use[i], use);
      }
      res.max_abs_pitch_deg = std::max(res.max_abs_pitch_deg, pitch_deg);
      res.max_abs_yaw_deg = std::max(res.max_abs_yaw_deg, yaw_deg);
      speed_sum += sensed.speed_mps;
      for (int i = 0; i < 3; ++i) {
        torque_sum[i] += tau_wheel[i];
        current_sum[i] += current[i];
      }
      ++steady_ticks;
    }
    for (int i = 0; i < 3; ++i) res.max_wheel_current_A = std::max(res.max_wheel_current_A, std::abs(current[i]));

    if (tick % record_every == 0) {
      Sample smp;
      smp.tick = tick;
      smp.t_s = static_cast<double>(tick) * dt;
      smp.s_m = sensed.s_m;
      smp.s_est_m = odometry_on ? s_estimate_m : sensed.s_m;
      smp.speed_mps = sensed.speed_mps;
      smp.speed_ref_mps = stabilizer.speed_reference_mps();
      smp.roll_rad = sensed.euler.roll_rad;
      smp.pitch_rad = sensed.euler.pitch_rad;
      smp.yaw_rad = sensed.euler.yaw_rad;
      smp.pitch_rate_rad_s = sensed.euler_rates.y();
      smp.yaw_rate_rad_s = sensed.euler_rates.z();
      smp.offset_y_m = sensed.offset_P.y();
      smp.offset_z_m = sensed.offset_P.z();
      for (int i = 0; i < 3; ++i) {
        smp.beta_rad[i] = x.beta_rad[i];
        smp.wheel_rate_rad_s[i] = x.wheel_rate_rad_s[i];
        smp.wheel_torque_Nm[i] = tau_wheel[i];
        smp.wheel_current_A[i] = current[i];
        smp.normal_force_N[i] = contacts[i].normal_force_N;
        smp.friction_force_N[i] = contacts[i].friction_force_N;
        smp.wheel_force_P_N += sensed.X_WP.linear().transpose() * contacts[i].force_W;
        smp.string_tension_N[i] = tension[i];
        smp.contact[i] = contacts[i].in_contact() ? 1 : 0;
      }
      smp.drag_N = drag;
      smp.hull_contact = world.read_body_contact().points > 0 ? 1 : 0;
      smp.phase = driving ? phase_label : "settle";
      smp.rescue_state = rescue_out.state;
      smp.rescue_activations = rescue_out.activations;
      smp.rescue_trigger = rescue_out.active ? rescue_state.trigger : control::RescueTrigger::none;
      smp.rescue_balancing = rescue_out.balance_two_wheels ? 1 : 0;
      for (int i = 0; i < 3; ++i) {
        smp.rescue_target_beta_rad[i] = rescue_out.arm_target_rad[i] ? *rescue_out.arm_target_rad[i]
                                                                     : std::numeric_limits<double>::quiet_NaN();
        smp.clearance_distance_m[i] = clearance_now[i].obstacle_ahead ? clearance_now[i].distance_m
                                                                      : std::numeric_limits<double>::quiet_NaN();
        smp.clearance_height_m[i] = clearance_now[i].obstacle_ahead ? clearance_now[i].height_m : 0.0;
      }
      res.trajectory.push_back(std::move(smp));
    }

    // Monitor: name the outcome.
    const physics::RobotState after = world.read_state();
    if (!world.state_is_finite() || after.v_WB_W.norm() > sc.monitor.max_speed_mps) {
      res.outcome = Outcome::physics_fault;
      res.outcome_detail = world.state_is_finite() ? "body speed beyond monitor.max_speed_mps"
                                                   : "non-finite state";
      done = true;
    } else if (rescue_gave_up) {
      res.outcome = Outcome::stuck;
      const control::RescueEvent* last = res.rescue_events.empty() ? nullptr : &res.rescue_events.back();
      res.outcome_detail = "the self-rescue gave up: " + std::to_string(rescue_state.failed_attempts) +
                           " failed attempts (rescue machine max_retries " + std::to_string(rescue_params.max_retries) +
                           ")" + (last ? " (the last attempt began at s = " + std::to_string(last->s_m) + " m)" : std::string());
      done = true;
    } else if (phase_blocked) {
      const control::JunctionAhead& j = phase_state.junction;
      res.outcome = Outcome::stuck;
      res.outcome_detail = "stopped before the junction at s = " + message_number(j.s_begin_m) +
                           " m: the bore it leads into (radius " + message_number(std::round(j.bore_after_m * 1e4) / 10.0) +
                           " mm) is narrower than the wheels fit in with every arm folded (" +
                           message_number(std::round(phase_params.min_bore_radius_m * 1e4) / 10.0) + " mm, arm module " +
                           a.arm_module.name + ")";
      done = true;
    } else if (pitch_deg > rad2deg(sc.monitor.unstable_angle_rad) ||
               yaw_deg > rad2deg(sc.monitor.unstable_angle_rad)) {
      res.outcome = Outcome::unstable;
      res.outcome_detail = "a stabilizing angle passed monitor.unstable_angle";
      done = true;
    } else if (std::max({no_contact_run[0], no_contact_run[1], no_contact_run[2]}) > lost_ticks) {
      res.outcome = Outcome::lost_contact;
      int w = 0;
      for (int i = 0; i < 3; ++i)
        if (no_contact_run[i] > lost_ticks) w = i + 1;
      res.outcome_detail = "wheel " + std::to_string(w) + " out of contact longer than monitor.lost_contact_s";
      done = true;
    } else if (driving && sensed.s_m - s_drive_start >= sc.goal.distance_m) {
      res.outcome = Outcome::passed;
      done = true;
    } else if (tick + 1 >= timeout_ticks) {
      res.outcome = Outcome::timeout;
      res.outcome_detail = "goal.timeout_s reached";
      done = true;
    }
    // While the rescue is in charge (retract .. backup) its own failure logic decides; the monitor's
    // progress window restarts when it hands back.
    if (rescue_out.active) progress.clear();
    if (!done && driving && (tick - settle_ticks) % 100 == 0) {
      progress.emplace_back(tick, sensed.s_m);
      while (progress.size() > 1 && progress[1].first <= tick - stuck_ticks) progress.pop_front();
      if (progress.front().first <= tick - stuck_ticks &&
          sensed.s_m - progress.front().second < sc.monitor.stuck_min_progress_m) {
        res.outcome = Outcome::stuck;
        res.outcome_detail = "less than monitor.stuck_min_progress_m in monitor.stuck_window_s";
        done = true;
      }
    }
    res.distance_m = driving ? sensed.s_m - s_drive_start : 0.0;
    res.sim_time_s = t_s;
  }
  if (res.balanced_lift_refused && res.outcome != Outcome::passed)
    res.outcome_detail += "; the balanced lift was refused before the run: its trim lean at the pass speed, " +
                          message_number(std::round(res.balance_trim_tilt_deg * 10.0) / 10.0) +
                          " deg, lies beyond monitor.unstable_angle";
  res.ticks = tick;
  res.final_state = world.read_state();
  for (int i = 0; i < 3; ++i) {
    res.contact_fraction[i] = static_cast<double>(contact_ticks[i]) / static_cast<double>(tick);
    if (steady_ticks > 0) {
      res.mean_wheel_torque_Nm[i] = torque_sum[i] / steady_ticks;
      res.mean_wheel_current_A[i] = current_sum[i] / steady_ticks;
      res.mean_friction_use[i] = friction_use_sum[i] / steady_ticks;
    }
  }
  if (steady_ticks > 0) {
    res.mean_speed_mps = speed_sum / steady_ticks;
    res.speed_error_fraction = std::abs(res.mean_speed_mps - sc.goal.speed_mps) / sc.goal.speed_mps;
  }
  res.gains = stabilizer.gains();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return res;
}

}  // namespace inpipe::sim
