#pragma once
// One run: build a Bullet world from shared assets, then the fixed-step loop
//   sense -> estimate and decide (every control_every_ticks) -> actuate (every tick)
//   -> one physics step -> record (a sample every record_every_ticks) -> monitors.
// Time is an integer tick; t = tick * dt. The loop reads the scenario only through assets.spec
// (run_spec.hpp). Same assets and seed give the same result bit for bit.
#include <cstdint>
#include <functional>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "inpipe/control/slip_detector.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

enum class Outcome { passed, stuck, lost_contact, unstable, timeout, physics_fault };
std::string to_string(Outcome o);

// One recorded sample of the trajectory (every record_every_ticks).
struct Sample {
  std::int64_t tick = 0;
  double t_s = 0.0;
  double s_m = 0.0;                 // body centre's arc length along the pipe
  double s_est_m = 0.0;             // ... as the controllers believe it (sensors.localization)
  double speed_mps = 0.0;           // along the pipe axis
  double speed_ref_mps = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  // Euler 1-2-3 of R_PB, true values
  double pitch_rate_rad_s = 0.0, yaw_rate_rad_s = 0.0;
  double offset_y_m = 0.0, offset_z_m = 0.0;              // body centre off the pipe axis
  std::array<double, 3> beta_rad{}, wheel_rate_rad_s{}, wheel_torque_Nm{}, wheel_current_A{};
  std::array<double, 3> normal_force_N{}, friction_force_N{}, string_tension_N{};
  Eigen::Vector3d wheel_force_P_N = Eigen::Vector3d::Zero();  // sum of the wall's forces on the wheels, pipe frame
  std::array<int, 3> contact{};
  double drag_N = 0.0;
  int hull_contact = 0;
  std::string phase;
  // Self-rescue (control/rescue_machine.hpp) at this tick: the state in force, the activations so
  // far, the trigger of the activation in force (none when idle), the winch targets (NaN = string
  // released) and, in predictive mode, each wheel's clearance answer in use (distance to the
  // obstacle's leading edge, NaN when nothing is reported; height from the wall).
  control::RescueStateKind rescue_state = control::RescueStateKind::idle;
  int rescue_activations = 0;
  control::RescueTrigger rescue_trigger = control::RescueTrigger::none;
  int rescue_balancing = 0;  // 1: wheel 1 lifted, the two-wheel balancer drives (rescue.two_wheel_balance)
  std::array<double, 3> rescue_target_beta_rad{};
  std::array<double, 3> clearance_distance_m{}, clearance_height_m{};
  // The slip detector (control/slip_detector.hpp; every mode) at this tick's last control step:
  // bit i-1 set when wheel i is slipping, and 1 while a stall is in force.
  int slipping_wheels = 0;
  int stall = 0;
};

// A slip or stall the detector raised (control::SlipEvent), with where the robot was.
struct SlipRecord {
  control::SlipKind kind = control::SlipKind::spin;
  int wheel = -1;               // 0-based for a spin; -1 for a stall
  double t_start_s = 0.0;       // the excess first passed the gate
  double t_detected_s = 0.0;    // the event was raised
  double s_m = 0.0;             // true arc length at detection
  double s_est_m = 0.0;         // ... as the controllers believed it
  std::array<double, 3> wheel_speed_mps{};  // the detector's rim speeds at detection
  double body_speed_mps = 0.0;  // its body speed (IMU anchored to the wheels) at detection
  double true_speed_mps = 0.0;  // the body's true speed along the route at detection
};

struct RunResult {
  Outcome outcome = Outcome::timeout;
  std::string outcome_detail;       // what the monitor saw
  std::int64_t ticks = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double distance_m = 0.0;          // driven since the drive phase began
  std::uint64_t seed = 0;
  double max_abs_pitch_deg = 0.0;   // after the start-up transient
  double max_abs_yaw_deg = 0.0;
  double max_abs_pitch_deg_all = 0.0;  // including the transient
  double max_abs_yaw_deg_all = 0.0;
  double mean_speed_mps = 0.0;      // after the transient, while driving
  double speed_error_fraction = 0.0;  // |mean - ref| / ref
  std::array<double, 3> contact_fraction{};  // share of ticks in contact, per wheel
  std::array<double, 3> mean_wheel_torque_Nm{};  // after the transient, while driving
  std::array<double, 3> mean_wheel_current_A{};
  double max_wheel_current_A = 0.0;
  // Friction use: |friction force| / (mu * normal force) of each wheel in contact, with
  // mu = wheel friction x wall friction (Bullet's combination); 1 means the wheel is at the limit
  // of sliding. Mean and maximum over the steady ticks (after the transient, while driving).
  std::array<double, 3> mean_friction_use{}, max_friction_use{};
  int rescue_activations = 0;
  // rescue.two_wheel_balance: the balancer's trim lean (tilt, Euler 1-2-3 yaw) at the rescue's pass
  // speed in this scenario's flow (NaN when no balancer is designed), and whether the lift was
  // refused because that lean lies beyond monitor.unstable_angle (the machine then runs without it).
  double balance_trim_tilt_deg = std::numeric_limits<double>::quiet_NaN();
  bool balanced_lift_refused = false;
  std::int64_t clearance_queries = 0;  // predictive: look-ahead rounds (one query per wheel each)
  std::vector<control::RescueEvent> rescue_events;  // every activation and retry, in order
  std::vector<SlipRecord> slip_events;              // every slip and stall the detector raised, in order
  // Localization (sensors.localization; all zero with ground_truth): the largest |s_est - s| over the
  // control ticks, its sign (s_est - s), when and at which true s; and the error s_est - s at the
  // control tick the truth left each junction of the route (in route order; those it reached).
  double max_abs_s_error_m = 0.0, max_s_error_m = 0.0, max_s_error_t_s = 0.0, max_s_error_s_m = 0.0;
  struct JunctionExitError {
    std::string id;
    double s_end_m = 0.0;   // where the route leaves the junction
    double t_s = 0.0;       // the control tick the truth passed it
    double s_error_m = 0.0; // s_est - s then
  };
  std::vector<JunctionExitError> junction_exit_s_errors;
  std::vector<Sample> trajectory;
  physics::RobotState final_state;  // the Bullet state after the last tick
  std::string arm_module;
  std::array<double, 3> settled_beta_deg{};
  double settled_sag_mm = 0.0;
  Eigen::Matrix<double, 3, control::Stabilizer::kStates> gains = Eigen::Matrix<double, 3, control::Stabilizer::kStates>::Zero();
  // sim.contact_solver: direct: what the direct contact solve did over the run (rows, iterations,
  // worst residual, steps not converged); empty with Bullet's solver.
  std::optional<physics::ContactSolveStats> contact_solve;
};

// Hooks let a caller command actuators directly (for example the rescue winches on a test stand).
// Called once per tick before actuation, after the rescue machine (when rescue.mode is not off) has
// written its winch targets, so a hook overrides them.
struct RunControls {
  std::array<double, 3> winch_target_beta_rad{};  // NaN = pay out (slack)
  // Tension mode (robot::RescueWinch::command_tension_N); NaN = none. Takes precedence over the
  // angle target.
  std::array<double, 3> winch_tension_N{};
  // Wheel torque command (N m) in place of the stabilizer's; NaN = the stabilizer's. Applied through
  // the wheel motor's speed-torque limits like the stabilizer's command (for a controller run from a
  // hook, e.g. balancing on two wheels).
  std::array<double, 3> wheel_torque_Nm{};
};
// Everything applied to the Bullet world in one tick (for replaying a run in a bare world).
struct Actuation {
  std::array<double, 3> arm_torque_Nm{}, wheel_torque_Nm{};
  Eigen::Vector3d base_force_W_N = Eigen::Vector3d::Zero();
};
struct RunHooks {
  std::function<void(std::int64_t tick, RunControls&)> before_actuation;
  std::function<void(std::int64_t tick, const Actuation&)> after_actuation;
  // After the tick's physics step (read-only access to the world, for diagnostics).
  std::function<void(std::int64_t tick, const physics::PhysicsWorld&)> after_step;
};

// The pose the run starts from (the settled stance plus the initial deviation of assets.spec.start).
// Throws InputError if the deviation cannot be placed in the pipe.
physics::InitialState initial_state(const Assets& assets);
// One physics step as the run makes it (assets.spec.step).
physics::StepSpec step_spec(const Assets& assets);

RunResult run(const Assets& assets, const RunHooks& hooks = {});

}  // namespace inpipe::sim
