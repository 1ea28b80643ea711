#include "inpipe/sim/run_spec.hpp"

#include <cmath>

#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/folded.hpp"

namespace inpipe::sim {

namespace {

RunClock clock_of(const config::Scenario& sc, double dt_s) {
  const int tick_hz = sc.sim.tick_hz;
  RunClock c;
  c.settle_ticks = std::llround(sc.start.settle_s * tick_hz);
  c.transient_ticks = std::llround(sc.monitor.transient_s * tick_hz);
  c.timeout_ticks = std::llround(sc.goal.timeout_s * tick_hz);
  c.control_every_ticks = sc.sim.control_every_ticks;
  c.record_every_ticks = sc.sim.record_every_ticks;
  c.control_period_s = dt_s * sc.sim.control_every_ticks;
  return c;
}

// The multi-phase controller (controller.phase_machine): its speed plan replaces the ramp. The
// stabilizer measures its attitude against the route's frame at the robot's arc length, so in a
// bend "hold zero" already follows the centreline; the machine's rate feed-forward is not used.
RunPlan plan_of(const Assets& a) {
  const config::Scenario& sc = a.scenario;
  RunPlan p;
  p.goal_distance_m = sc.goal.distance_m;
  p.speed_mps = sc.goal.speed_mps;
  p.acceleration_mps2 = sc.goal.acceleration_mps2;
  p.speed_step_mps = sc.goal.acceleration_mps2 * a.dt_s * sc.sim.control_every_ticks;
  p.phase_machine = sc.controller.phase_machine;
  p.phase.cruise_speed_mps = sc.goal.speed_mps;
  p.phase.acceleration_mps2 = sc.goal.acceleration_mps2;
  // The smallest bore the wheels fit in: every arm on its fold stop, the body centred (the machine
  // stops before a junction into a narrower bore; docs/physics-findings.md section 8 has the
  // modules' folded reach against the catalog's branch bores).
  p.phase.min_bore_radius_m = control::wheel_reach_m(a.rescue.arm, a.rescue.arm.beta_min_rad);
  return p;
}

// Localization from the known start: odometry over this robot's wheel and contact-ring radii.
RunSensing sensing_of(const Assets& a) {
  const config::SensorConfig& s = a.scenario.sensors;
  RunSensing out;
  out.imu_angle_noise_rad = s.imu_angle_noise_rad;
  out.imu_rate_noise_rad_s = s.imu_rate_noise_rad_s;
  out.speed_noise_mps = s.speed_noise_mps;
  out.odometry = s.localization == config::Localization::odometry;
  out.fused = s.localization == config::Localization::fused;
  out.localization.wheel_radius_m = a.scenario.robot.wheel_radius_m;
  out.localization.contact_radius_m = a.model.contact_radius_m;
  out.odometry_params.wheel_radius_m = a.scenario.robot.wheel_radius_m;
  out.odometry_params.contact_radius_m = a.model.contact_radius_m;
  out.encoder.wheel_radius_m = a.scenario.robot.wheel_radius_m;
  out.encoder.contact_radius_m = a.model.contact_radius_m;
  out.encoder.noise_stddev_rad = s.encoder_noise_rad;
  out.encoder.counts_per_rev = s.encoder_counts_per_rev;
  out.accelerometer_noise_mps2 = s.accelerometer_noise_mps2;
  out.accelerometer_bias_mps2 = s.accelerometer_bias_mps2;
  out.slip.wheel_radius_m = a.scenario.robot.wheel_radius_m;
  out.slip.contact_radius_m = a.model.contact_radius_m;
  out.slip.gravity_W = a.gravity_W;
  return out;
}

RunRescue rescue_of(const config::RescueConfig& r) {
  RunRescue out;
  out.on = r.mode != config::RescueMode::off;
  out.predictive = r.mode == config::RescueMode::predictive;
  out.slip_trigger = r.slip_trigger;
  out.clearance_every_ticks = r.clearance_every_ticks;
  out.clearance_min_travel_m = r.clearance_min_travel_m;
  out.clearance_max_every_ticks = r.clearance_max_every_ticks;
  out.horizon_m = r.horizon_m;
  out.track_half_width_m = r.track_half_width_m;
  return out;
}

RunMonitor monitor_of(const config::MonitorConfig& m, int tick_hz) {
  RunMonitor out;
  out.unstable_angle_rad = m.unstable_angle_rad;
  out.unstable_angle_deg = rad2deg(m.unstable_angle_rad);
  out.lost_contact_ticks = std::llround(m.lost_contact_s * tick_hz);
  out.stuck_window_ticks = std::llround(m.stuck_window_s * tick_hz);
  out.stuck_min_progress_m = m.stuck_min_progress_m;
  out.max_speed_mps = m.max_speed_mps;
  return out;
}

RunInsertion insertion_of(const config::Scenario& sc, const Assets& a) {
  RunInsertion out;
  const config::InsertionConfig& c = sc.insertion;
  switch (c.mode) {
    case config::InsertionMode::off: out.mode = RunInsertionMode::off; break;
    case config::InsertionMode::insert: out.mode = RunInsertionMode::insert; break;
    case config::InsertionMode::extract: out.mode = RunInsertionMode::extract; break;
  }
  out.push_force_N = c.push_force_N;
  out.release_at_m = c.release_at_m;
  out.stop_at_m = c.stop_at_m;
  out.settle_ticks = std::llround(c.settle_s * sc.sim.tick_hz);
  out.step_timeout_ticks = std::llround(c.step_timeout_s * sc.sim.tick_hz);
  out.fold_beta_rad = a.stance_geometry.beta_min_rad;
  out.fold_tension_N = fold_tension_N(a);
  out.folds = {c.fold == config::InsertionFold::every_arm, true, true};
  if (out.mode == RunInsertionMode::insert && !(c.release_at_m < a.route.length_m()))
    throw InputError(sc.source_file, "insertion.release_at_m",
                     "must lie on the route (shorter than its " + message_number(a.route.length_m()) + " m)");
  return out;
}

}  // namespace

RunSpec derive_run_spec(const Assets& a) {
  const config::Scenario& sc = a.scenario;
  RunSpec spec;
  spec.source_file = sc.source_file;
  spec.seed = sc.sim.seed;
  spec.step.dt_s = a.dt_s;
  spec.step.solver_iterations = sc.sim.solver_iterations;
  spec.step.gravity_W = a.gravity_W;
  spec.step.wheel_lateral = sc.pipe.wheel_lateral;
  if (sc.sim.contact_solver == config::ContactSolver::direct) spec.step.contact.kind = physics::ContactSolverKind::direct;
  spec.clock = clock_of(sc, a.dt_s);
  spec.start.s_m = sc.start.axial_position_m;
  spec.start.roll_rad = sc.start.roll_rad;
  spec.start.pitch_rad = sc.start.pitch_rad;
  spec.start.yaw_rad = sc.start.yaw_rad;
  spec.plan = plan_of(a);
  spec.sensing = sensing_of(a);
  spec.rescue = rescue_of(sc.rescue);
  spec.actuation.arm_damping_Nm_s_per_rad = sc.robot.arm_damping_Nm_s_per_rad;
  spec.actuation.contact_friction = sc.robot.wheel_friction * sc.pipe.wall_friction;
  spec.monitor = monitor_of(sc.monitor, sc.sim.tick_hz);
  spec.insertion = insertion_of(sc, a);
  return spec;
}

}  // namespace inpipe::sim
