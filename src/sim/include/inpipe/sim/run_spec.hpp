#pragma once
// RunSpec: every number and switch the fixed-step loop needs, in SI and in ticks, derived once from
// the scenario when the assets are built (the loop never reads the scenario itself). It is the
// compiled half of the mjModel / mjData split: const during a run, shared by runs and threads.
#include <array>
#include <cstdint>
#include <string>

#include "inpipe/control/localization.hpp"
#include "inpipe/control/odometry.hpp"
#include "inpipe/control/phase_machine.hpp"
#include "inpipe/control/slip_detector.hpp"
#include "inpipe/physics/world.hpp"

namespace inpipe::sim {

struct Assets;

// The clock. Time is an integer tick of Assets::dt_s; t = tick * dt_s. Durations of the scenario
// are rounded to the nearest tick (llround(duration_s * sim.tick_hz)).
struct RunClock {
  std::int64_t settle_ticks = 0;     // start.settle_s: the drive begins at this tick
  std::int64_t transient_ticks = 0;  // monitor.transient_s: steady statistics from settle + this
  std::int64_t timeout_ticks = 0;    // goal.timeout_s, settle included
  int control_every_ticks = 1;       // sim.control_every_ticks: estimate and decide run on these ticks
  int record_every_ticks = 10;       // sim.record_every_ticks: one trajectory sample every this many
  double control_period_s = 0.0;     // dt_s * control_every_ticks, the controllers' sample time [s]
};

// Where the run starts (config StartConfig): the body centre's arc length and the initial deviation
// of the body from the settled stance, Euler 1-2-3 of R_PB [rad].
struct RunStart {
  double s_m = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

// The drive's plan: the goal and the speed reference's ramp.
struct RunPlan {
  double goal_distance_m = 0.0;     // the run passes once this far is driven (true arc length)
  double speed_mps = 0.0;           // goal.speed_mps: cruise, and the stabilizer's design speed
  double acceleration_mps2 = 0.0;   // goal.acceleration_mps2: the start ramp's slope
  // The largest change of the speed reference per control step when it leaves or rejoins the plan
  // (a rescue override): acceleration_mps2 * dt_s * control_every_ticks [m/s].
  double speed_step_mps = 0.0;
  bool phase_machine = false;       // controller.phase_machine: its plan replaces the ramp
  control::PhaseParams phase;       // the machine's parameters: cruise and acceleration from the
                                    // goal, min_bore_radius_m from the arm module; the rest defaults
};

// What the controllers measure (config SensorConfig), per control sample.
struct RunSensing {
  double imu_angle_noise_rad = 0.0;    // white-noise standard deviations
  double imu_rate_noise_rad_s = 0.0;
  double speed_noise_mps = 0.0;
  bool odometry = false;               // sensors.localization == odometry
  bool fused = false;                  // sensors.localization == fused (neither: the true arc length)
  control::LocalizationParams localization;  // fused: this robot's radii; the rest the documented defaults
  control::OdometryParams odometry_params;  // wheel and contact-ring radius of this robot
  control::EncoderModelParams encoder;      // the same radii, encoder noise and counts per revolution
  // The IMU's body rates and attitude share the noise stds above; the accelerometer has its own.
  double accelerometer_noise_mps2 = 0.0;    // white-noise std per axis per control sample
  double accelerometer_bias_mps2 = 0.0;     // constant, on each body axis
  control::SlipParams slip;                 // the slip detector (every mode): this robot's radii, gravity
};

// The self-rescue's switches and its clearance look-ahead (config RescueConfig); the machine's own
// parameters are Assets::rescue.
struct RunRescue {
  bool on = false;                      // rescue.mode != off
  bool predictive = false;              // rescue.mode == predictive: the look-ahead runs
  bool slip_trigger = false;            // rescue.slip_trigger: a stall activates the reactive machine
  int clearance_every_ticks = 10;       // a query at most this often ...
  double clearance_min_travel_m = 0.0;  // ... once the robot moved this far since the last one ...
  int clearance_max_every_ticks = 100;  // ... or this many ticks passed
  double horizon_m = 0.0;               // how far ahead of each wheel the query (and the wall gaps) look
  double track_half_width_m = 0.0;      // half the column searched across each wheel's track
};

// The actuators' numbers the loop applies every tick.
struct RunActuation {
  double arm_damping_Nm_s_per_rad = 0.0;  // robot.arm_damping: joint damping, applied by the loop
  // Wheel-wall friction coefficient, wheel friction x wall friction (Bullet's combination), for the
  // friction use of RunResult.
  double contact_friction = 0.0;
};

// The monitor's limits (config MonitorConfig), in SI and ticks.
struct RunMonitor {
  double unstable_angle_rad = 0.0;      // |pitch| or |yaw| beyond: unstable
  double unstable_angle_deg = 0.0;      // the same in degrees (the monitor compares degrees)
  std::int64_t lost_contact_ticks = 0;  // a wheel out of contact longer than this: lost_contact
  std::int64_t stuck_window_ticks = 0;  // less progress than stuck_min_progress_m in this window: stuck
  double stuck_min_progress_m = 0.0;
  double max_speed_mps = 0.0;           // body speed beyond: physics_fault
};

// --- Insertion and extraction (config InsertionConfig; sim/insertion.hpp), its own block ---
enum class RunInsertionMode { off, insert, extract };
struct RunInsertion {
  RunInsertionMode mode = RunInsertionMode::off;
  double push_force_N = 0.0;          // along the route's axis at the true s, toward the main (insert)
                                      // or the fitting (extract, i.e. increasing s on its route too)
  double release_at_m = 0.0;          // insert: true body-centre s where the strings are paid out
  double stop_at_m = 0.0;             // extract: believed s where the robot stops and folds
  std::int64_t settle_ticks = 0;      // insert: the zero-speed hold after the release
  std::int64_t step_timeout_ticks = 0;
  double fold_beta_rad = 0.0;         // the fold stop (beta_min): an arm within kFoldTolerance_rad is folded
  double fold_tension_N = 0.0;        // every string pulled with this tension (sim/folded.hpp)
  std::array<bool, 3> folds{};        // the strings the sequence pulls (insertion.fold)
};

struct RunSpec {
  std::string source_file;  // the scenario's file: errors about the start pose name it
  std::uint64_t seed = 0;   // sim.seed: the noise streams derive from it (core/rng.hpp)
  physics::StepSpec step;   // one Bullet step: dt, solver iterations, gravity, wheel lateral law
  RunClock clock;
  RunStart start;
  RunPlan plan;
  RunSensing sensing;
  RunRescue rescue;
  RunActuation actuation;
  RunMonitor monitor;
  RunInsertion insertion;
};

// The spec of assets.scenario for these assets (build_assets calls it). Who changes the run settings
// of built assets' scenario (start, goal, sim.seed, sensors, controller, monitor, the rescue's query
// knobs) calls it again, `a.spec = derive_run_spec(a)`; changes to the pipe, the obstacles or the
// robot need build_assets.
RunSpec derive_run_spec(const Assets& a);

}  // namespace inpipe::sim
