// decide: the speed plan, the self-rescue, the speed reference and the wheel torques, on the
// controllers' measurements (estimate), once per control step.
#include <algorithm>
#include <cmath>
#include <optional>

#include "phases.hpp"

namespace inpipe::sim {

namespace {

// Assumed: the lifted wheel's speed loop (rescue.two_wheel_balance) has a 50 ms time constant,
// faster than the stabilizer's half-decay time (docs/physics-findings.md section 5).
constexpr double kLiftedWheelSpin_s = 0.05;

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

// The plan's speed: the ramp from the drive's start to the goal speed, or the phase machine's
// (controller.phase_machine), which also names the phase and may stop before a junction.
void plan_speed(const Assets& a, RunState& st) {
  const RunPlan& plan = a.spec.plan;
  st.planned_mps = std::min(
      plan.speed_mps, plan.acceleration_mps2 * static_cast<double>(st.tick - st.drive_start_tick + 1) * a.dt_s);
  if (!plan.phase_machine || !st.driving) return;
  control::PhaseInput pin;
  pin.t_s = static_cast<double>(st.tick) * a.dt_s;
  pin.s_est_m = st.believed.s_m;
  pin.v_est_mps = st.obs.forward_speed_mps;
  pin.junction = junction_ahead(a.route, st.believed.s_m);
  pin.rescue_active = st.rescue_out.active;  // the rescue machine's last step
  pin.pitch_rad = st.obs.pitch_rad;
  pin.yaw_rad = st.obs.yaw_rad;
  pin.roll_rad = st.believed.euler.roll_rad;
  // No goal stop: the run ends when the monitor sees the goal distance driven.
  const control::PhaseStep ps = control::phase_step(plan.phase, st.phase_state, pin);
  st.phase_state = ps.state;
  st.planned_mps = ps.output.speed_reference_mps;
  st.phase_label = control::to_string(ps.output.phase);
  st.phase_blocked = ps.output.phase == control::Phase::blocked;
}

// The stabilizer's speed reference: the plan, or the rescue's override. After an override it returns
// to the plan at the goal's acceleration, the limit the start ramp uses, and follows an override at
// that rate too.
void track_speed_reference(const Assets& a, RunState& st) {
  if (!st.driving) return;
  control::Stabilizer& stab = st.stabilizer;
  const double step_mps = a.spec.plan.speed_step_mps;
  const auto toward = [&](double target) {
    const double v = stab.speed_reference_mps();
    return v + std::clamp(target - v, -step_mps, step_mps);
  };
  // The rescue's override, else the insertion sequence's (a stop before folding).
  const std::optional<double>& override_mps =
      st.rescue_out.speed_override_mps ? st.rescue_out.speed_override_mps : st.insertion.speed_override_mps;
  if (override_mps) {
    stab.track_speed_reference(toward(*override_mps));
    st.off_plan = true;
  } else if (st.off_plan) {
    const double v = toward(st.planned_mps);
    stab.track_speed_reference(v);
    if (v == st.planned_mps) st.off_plan = false;
  } else if (a.spec.plan.phase_machine || stab.speed_reference_mps() < a.spec.plan.speed_mps) {
    stab.track_speed_reference(st.planned_mps);
  }
}

// The wheel torques: the stabilizer's, or the two-wheel balancer's while the rescue holds wheel 1
// off the wall.
void command_wheel_torques(const Assets& a, RunState& st) {
  const control::RescueOutput& out = st.rescue_out;
  const control::StabilizerObservation& obs = st.obs;
  if (out.balance_two_wheels && st.balancer) {
    if (out.balance_started) st.balancer->engage(obs.yaw_rad);
    st.balancer->track_speed_reference(st.stabilizer.speed_reference_mps());
    control::TwoWheelObservation two;
    two.tilt_rad = obs.yaw_rad;
    two.tilt_rate_rad_s = obs.yaw_rate_rad_s;
    two.heading_rad = obs.pitch_rad;
    two.heading_rate_rad_s = obs.pitch_rate_rad_s;
    two.forward_speed_mps = obs.forward_speed_mps;
    st.tau_cmd = st.balancer->torques(two);
  } else {
    // The stabilizer was out of the loop while the robot balanced: its integrals start afresh.
    if (out.balance_ended) st.stabilizer.reset_integral();
    st.tau_cmd = st.stabilizer.torques(obs);
  }
  // While wheel 1 is lifted its motor keeps the rim at the robot's speed (a speed loop with time
  // constant kLiftedWheelSpin_s on the wheel's own inertia): the stabilizer's torque spins the
  // unloaded wheel up before the lift is detected, and a spinning wheel would kick the robot when
  // it lands. (Holding it from the start of the retraction takes wheel 1's torque from the
  // stabilizer while wheel 1 still carries the robot: reactive lifts at a stall then tip.)
  if (out.balance_two_wheels)
    st.tau_cmd[0] = a.multibody.wheel_inertia_kgm2.z() / kLiftedWheelSpin_s *
                    (obs.forward_speed_mps / a.multibody.wheel_radius_m - st.x.wheel_rate_rad_s[0]);
}

}  // namespace

void decide(const Assets& a, RunState& st) {
  plan_speed(a, st);
  if (a.spec.rescue.on && st.driving) self_rescue(a, st);
  insertion_step(a, st);
  track_speed_reference(a, st);
  command_wheel_torques(a, st);
}

}  // namespace inpipe::sim
