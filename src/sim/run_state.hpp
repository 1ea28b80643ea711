#pragma once
// RunState: everything that changes during one run (the mjData half of the mjModel / mjData split),
// grouped by the phase that writes it. The phases (phases.hpp) are free functions over
// (const Assets&, RunState&); the monitors (monitors.hpp) only read it. One per run, never shared.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "inpipe/control/odometry.hpp"
#include "inpipe/control/phase_machine.hpp"
#include "inpipe/control/rescue_machine.hpp"
#include "inpipe/control/slip_detector.hpp"
#include "inpipe/control/stabilizer.hpp"
#include "inpipe/control/two_wheel_balance.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/run.hpp"
#include "insertion.hpp"
#include "route_map.hpp"

namespace inpipe::sim {

// The robot relative to the route's frame at arc length s_m (the truth, or where the controllers
// believe the robot is).
struct Sensed {
  double s_m = 0.0;                  // body centre's arc length
  double speed_mps = 0.0;            // along the route's axis at s_m
  Euler123 euler;                    // R_PB, Euler 1-2-3 [rad]
  Eigen::Vector3d euler_rates = Eigen::Vector3d::Zero();  // d/dt of (roll, pitch, yaw) [rad/s]
  Eigen::Vector3d offset_P = Eigen::Vector3d::Zero();     // body centre in the route's frame [m]
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity(); // the route's frame at s_m
};

// The predictive rescue's look-ahead between queries: the last answers per wheel and where they
// were taken; between queries their distances are dead-reckoned by the distance driven since.
struct LookAhead {
  double query_s_m = 0.0;                                  // true arc length of the last query
  std::int64_t next_query_tick = 0, last_query_tick = -1;  // -1: no query yet
  std::array<clearance::TrackClearance, 3> last_look{};    // each wheel's last answer (next hint)
  std::array<control::WheelClearance, 3> last_gap{};       // each wheel's last wall gap (the map's)
  Eigen::Vector2d body_offset_P = Eigen::Vector2d::Zero(); // body axis off the pipe's (wall_gaps.hpp) [m]
  std::array<control::WheelClearance, 3> now{};            // the answer in use this control step
};

// The stuck monitor's window takes a point every this many ticks after the drive began (a fixed
// tick count, not a scenario key).
constexpr std::int64_t kProgressEvery_ticks = 100;

// Sums and extremes behind RunResult's statistics; "steady" ticks are those after the start-up
// transient while driving.
struct RunTally {
  std::array<std::int64_t, 3> no_contact_run{};  // ticks each wheel has been out of contact
  std::array<std::int64_t, 3> contact_ticks{};   // ticks each wheel was in contact
  std::int64_t steady_ticks = 0;
  double speed_sum_mps = 0.0;
  std::array<double, 3> torque_sum_Nm{}, current_sum_A{}, friction_use_sum{};
  std::deque<std::pair<std::int64_t, double>> progress;  // (tick, true s [m]), kProgressEvery_ticks apart
};

// The IMU as the slip detector and the localizer read it, on control ticks (sense.cpp): body rates,
// specific force and attitude, each with its noise.
struct ImuReading {
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();  // gyro, body frame
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();   // accelerometer: R_BW (a_W - g_W), body frame
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();   // attitude, body to world
};

// The IMU's own noise stream (body rates, attitude, accelerometer), apart from the stabilizer's
// observation stream so that adding it changed no earlier run's draws. Not in core's RngStream list
// (another module's file); a stream id well clear of that list's small ones.
constexpr std::uint64_t kImuBodyStream = 101;

// What the slip detector needs between control ticks, and what it said.
struct SlipWatch {
  bool started = false;            // the IMU has read once (its first reading seeded the noise, latched the velocity)
  Rng noise{0};
  Eigen::Vector3d v_prev_W = Eigen::Vector3d::Zero();  // body velocity at the last control tick
  ImuReading imu;                  // this control tick's reading
  std::array<double, 3> encoder_rad{};  // this control tick's encoder readings (odometry reads the same)
  std::array<Eigen::Vector2d, 3> contact_yz_m{};  // each wheel's contact from the arm encoders
  control::SlipState state;
  control::SlipOutput out;         // the last step's
};

// sensors.localization: fused (control/localization.hpp): the route map over the assets' route and the
// filter's state, made at the first control tick.
struct FusedWatch {
  std::optional<RouteMapAdapter> map;
  control::LocalizationState state;
  control::LocalizationOutput out;
};

// How far the controllers' s has been from the truth (control ticks): the largest |s_est - s| and
// where, and the error as the truth leaves each junction of the route.
struct LocalizationTally {
  double max_abs_error_m = 0.0;
  double max_error_m = 0.0;   // signed, s_est - s, at the largest
  double max_error_t_s = 0.0, max_error_s_m = 0.0;
  std::size_t next_exit = 0;  // the first junction of the route (in order) the truth has not left yet
};

struct RunState {
  // The run at tick 0: the Bullet world at the initial pose, the controllers designed, the strings
  // just slack, the result's header filled (start.cpp). Throws InputError for an impossible start.
  explicit RunState(const Assets& a);

  physics::PhysicsWorld world;
  std::int64_t tick = 0;

  // sense (every tick): the Bullet state at the start of the tick and the truth relative to the
  // route; the drive begins at clock.settle_ticks.
  physics::RobotState x;
  Sensed truth;
  double s_hint_m = 0.0;        // the last true arc length: the next search starts there
  bool driving = false;
  double s_drive_start_m = 0.0; // true arc length where the drive began
  std::int64_t drive_start_tick = 0;  // the tick it began (clock.settle_ticks unless an insertion delays it)

  // sense (control ticks): the IMU's reading; estimate: the slip detector's step on it.
  SlipWatch slip;

  // estimate (control ticks): where the controllers believe the robot is, and what they measure.
  Rng imu_noise, encoder_noise;
  control::OdometryState odometry;
  double s_estimate_m = 0.0;    // odometry's arc length (the start's until the first estimate)
  Sensed believed;
  FusedWatch fused;
  LocalizationTally s_error;
  control::StabilizerObservation obs;  // attitude, rates and speed with the IMU's noise

  // decide (control ticks): the plan, the self-rescue and the wheel torques.
  control::Stabilizer stabilizer;
  std::optional<control::TwoWheelBalancer> balancer;  // rescue.two_wheel_balance, unless refused
  control::RescueParams rescue_params;  // Assets::rescue, without the lift when it was refused
  double planned_mps = 0.0;     // the plan's speed this control step (ramp or phase machine)
  bool off_plan = false;        // the reference left the plan (a rescue override) and returns to it
  control::PhaseState phase_state;
  std::string phase_label = "drive";
  bool phase_blocked = false;   // the phase machine stopped before a bore the wheels cannot enter
  control::RescueState rescue_state;
  control::RescueOutput rescue_out;  // the machine's last step (read by the next tick's phases)
  bool rescue_gave_up = false;
  LookAhead look;
  Eigen::Vector3d tau_cmd = Eigen::Vector3d::Zero();  // commanded wheel torques [N m]
  RunControls controls;         // winch targets and overrides; RunHooks::before_actuation edits them

  // actuate (every tick): what was applied.
  std::vector<robot::RescueWinch> winches;
  std::array<bool, 3> winch_engaged{};  // the winch held its string last tick
  double payout_length_m = 0.0;         // a released string's free length
  std::array<double, 3> wheel_torque_Nm{}, wheel_current_A{}, string_tension_N{};  // this tick's
  double drag_N = 0.0;
  Actuation applied;

  // decide (control ticks): the insertion or extraction sequence (insertion.hpp); actuate applies
  // its push, sense waits for it before the drive, the monitors read its failure.
  InsertionWatch insertion;

  // record (every tick, after the step): contacts, statistics, the trajectory.
  std::array<physics::WheelContact, 3> contacts{};
  RunTally tally;
  RunResult result;
};

}  // namespace inpipe::sim
