#pragma once
// A scenario: everything one run needs, resolved to concrete values (Drake-style).
// Loaded strictly from YAML by config/load.hpp; written back out resolved by config/write.hpp,
// and that resolved file alone replays the run bit for bit.
// Units are in the names; angles are stored in radians even when the file says degrees.
// Each member's file key, units, range, meaning and the provenance of its default are the
// schema's rows (src/config/scenario_schema.cpp), listed in docs/scenario-reference.md.
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "inpipe/core/error.hpp"

#include "inpipe/control/rescue_mode.hpp"
#include "inpipe/network/network_spec.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"
#include "inpipe/physics/wheel_lateral.hpp"
#include "inpipe/robot/params.hpp"

namespace inpipe::config {

enum class FlowDirection { against, with };  // relative to the robot's direction of travel
// pipe.wall_model: what the wheels collide with. mesh: the chunked triangle mesh of the wall;
// analytic (the default): the wall as the network describes it (sim/analytic_wall.hpp: cylinder,
// torus, cone, a tee's run with its opening and branch). The hull, obstacles and sediment stay meshes.
enum class WallModel { mesh, analytic };
// sim.contact_solver: what resolves a step's contacts and joint stops. bullet: Bullet's sequential
// impulses, sim.solver_iterations sweeps; direct (the default): one dense problem per step solved to
// its tolerance (physics/world.hpp, ContactSolverKind::direct; docs/physics-findings.md section 3.2).
enum class ContactSolver { bullet, direct };
using RescueMode = control::RescueMode;  // control/rescue_mode.hpp

// The `pipe` section: how the wall is meshed and its friction, for any network; and, when the
// scenario names no network, the one straight pipe it runs in (the first three fields).
struct PipeConfig {
  double inner_diameter_m = 0.3556;   // 14 in nominal (assumed default: the group's 14-inch PVC tests)
  double length_m = 4.0;
  double inclination_rad = 0.0;       // 0 horizontal .. pi/2 vertical riser, climbing in travel direction
  int segments_around = 64;
  double ring_spacing_m = 0.25;       // a straight tube is exact along its axis; longer triangles
                                      // mean fewer collision tests per tick (docs/performance.md)
  double bend_ring_spacing_m = 0.05;  // bends and reducers, along the centreline (assumed: a 90 deg 1.5D
                                      // bend of a 14 in pipe, 0.838 m of centreline, then has 17 ring
                                      // intervals, 5.3 deg apart)
  double chunk_length_m = 1.0;        // mesh chunking (cost per tick independent of length)
  double wall_friction = 1.0;         // Bullet coefficient; contact friction = wheel_friction * this
  // The wheel-wall contact's sideways (axle-direction) law, physics/wheel_lateral.hpp: coulomb
  // (Bullet's rigid friction cone) or creep (the default: rigid Coulomb along the rolling direction,
  // a slip-angle creep force F_lat = -C_alpha v_lat / max(|v_x|, v_min) sideways; a rolling tyre
  // holds no static lateral force, docs/physics-findings.md sections 3.1-3.2). The two creep
  // parameters are only read, and only written, with creep; their defaults are assumed (see there).
  physics::WheelLateralModel wheel_lateral{physics::WheelLateral::creep};
  WallModel wall_model = WallModel::analytic;
};

struct FlowConfig {
  bool speed_fitted = true;           // true: use the drag fit's flow speed (resolved file says so)
  double speed_mps = 0.0;             // resolved value (filled from the fit when speed_fitted)
  FlowDirection direction = FlowDirection::against;
};

struct GoalConfig {
  double distance_m = 3.0;            // distance to drive after the settle phase
  double speed_mps = 0.2;             // velocity reference
  double acceleration_mps2 = 0.2;     // the reference ramps from 0 to speed_mps at this rate
  double timeout_s = 40.0;            // sim time limit, settle phase included
};

struct StartConfig {
  double axial_position_m = 0.5;      // along the pipe, of the body centre
  double settle_s = 1.0;              // stabilize at zero speed before driving
  double roll_rad = 0.0;
  double pitch_rad = 0.0;             // initial deviation (paper's phi)
  double yaw_rad = 0.0;               // initial deviation (paper's psi)
  bool clamped = false;               // base held fixed for the whole run, as on an insertion rig
                                      // or test stand: arms, wheels and strings still move
};

struct SimConfig {
  int tick_hz = 1000;
  int control_every_ticks = 1;
  int record_every_ticks = 10;
  std::uint64_t seed = 1;
  ContactSolver contact_solver = ContactSolver::direct;
  int solver_iterations = 30;  // Bullet's solver only (not read with ContactSolver::direct);
                               // kCreepSolverIterations when the lateral law is creep and the file
                               // gives none
};
// Inferred (docs/physics-findings.md section 3.1): with the creep wheel contact the V stance's
// wedge mode converges slowly per Gauss-Seidel iteration; at 30 the rest state is not converged,
// at 300 it is. A scenario file that chooses Bullet's solver with the creep law without giving the
// solver's iterations gets this many; one that gives a number gets it.
constexpr int kCreepSolverIterations = 300;

enum class Localization { ground_truth, odometry, fused };

// The defaults are realistic sensors (issue 15 item 5; assumed, the classes are in the schema's
// rows, src/config/scenario_schema.cpp): a file that wants ideal sensors states zeros.
struct SensorConfig {
  double imu_angle_noise_rad = 0.05 * M_PI / 180.0;  // white noise std per control sample
  double imu_rate_noise_rad_s = 0.2 * M_PI / 180.0;
  double speed_noise_mps = 0.002;
  // Where the controllers think the robot is along the route: the true arc length, or wheel
  // odometry (control/odometry.hpp) from the known start. With odometry, the route frame the
  // attitude is measured against, the phase machine's junctions and the rescue's s all come from
  // the estimate; the monitor always uses the truth. Wheel slip is Bullet's own. fused: the
  // localizer of control/localization.hpp (odometry over the wheels the slip detector trusts, each
  // wheel's contact from the arm encoders, the IMU's speed while no wheel is; the map update off).
  Localization localization = Localization::fused;
  double encoder_noise_rad = 0.1 * M_PI / 180.0;  // white noise std per encoder reading
  int encoder_counts_per_rev = 1000;              // quantization; 0 = none
  // The accelerometer (specific force, body frame; read by the slip detector and the fused
  // localizer): white noise std per control sample on each axis, and a constant bias on each axis.
  double accelerometer_noise_mps2 = 0.05;
  double accelerometer_bias_mps2 = 0.02;
};

struct ControllerConfig {
  // Bryson's-rule tolerances for the LQR weights (assumed; see docs).
  double max_angle_rad = 2.0 * M_PI / 180.0;
  double max_rate_rad_s = 20.0 * M_PI / 180.0;
  double max_speed_error_mps = 0.01;
  double max_speed_error_integral_m = 0.01;
  double max_torque_Nm = 0.3;
  // The multi-phase motion controller (control/phase_machine.hpp): stop stabilized before each bend,
  // reducer and tee of the route, cross it at the turn speed, cruise again. Off: the plain ramp to
  // goal.speed_mps (the foundation's drive, kept as the default so its results stay comparable).
  bool phase_machine = false;
};

struct MonitorConfig {
  double unstable_angle_rad = 30.0 * M_PI / 180.0;  // |pitch| or |yaw| beyond -> unstable
  double stuck_window_s = 5.0;           // less progress than stuck_min_progress_m in this window
  double stuck_min_progress_m = 0.02;
  double lost_contact_s = 0.5;           // any wheel out of contact this long -> lost_contact
  double transient_s = 2.0;              // after drive start; max angles are measured after it
  double max_speed_mps = 5.0;            // beyond -> physics_fault (explosion)
};

// A sediment deposit placed along the route: its recipe (from an obstacles/*.yaml file with its
// stored octree, or inline, generated in memory) and where its frame D starts.
struct SedimentPlacement {
  std::string recipe_file;            // "" when the recipe was given inline
  std::string octree_file;            // the stored .bt next to the recipe ("" when inline)
  obstacles::SedimentRecipe recipe;
  double at_s_m = 0.0;                // route arc length of D's origin (deposits lie on the floor)
};

struct ObstaclePlacement {
  std::string file;                   // the obstacles/*.yaml it came from ("" when given inline)
  obstacles::ObstacleSpec spec;
  double at_s_m = 0.0;                // route arc length where the obstacle starts
};

// The self-rescue (control/rescue_machine.hpp). Only the mode and the clearance query's study
// knobs are scenario keys; every other rescue parameter is the machine's documented default.
struct RescueConfig {
  RescueMode mode = RescueMode::off;
  int clearance_every_ticks = 10;         // predictive: a look-ahead per wheel every this many ticks,
  double clearance_min_travel_m = 0.001;  // once the robot has moved this far since the last one,
  int clearance_max_every_ticks = 100;    // or after this many ticks whatever the travel
  double horizon_m = 0.5;                 // how far ahead of each wheel the query looks
  double track_half_width_m = 0.015;      // half the width searched across each wheel's track
  // Lift the upper wheel and balance on the lower two for an obstacle on the crown
  // (control::RescueParams::two_wheel_balance; control/two_wheel_balance.hpp). A run refuses the
  // lift (and runs the paper's machine) when the balancer's trim lean at the pass speed lies beyond
  // the monitor's unstable angle (sim/start.cpp).
  bool two_wheel_balance = false;
  // The reactive machine also activates on a stall seen by the slip detector (every wheel on the
  // wall slipping, the body not moving; control/slip_detector.hpp): RescueTrigger::slip.
  bool slip_trigger = false;
};

// --- Insertion and extraction through a launch fitting (issue 18 item 4; sim/insertion.hpp) ---
// insert: the robot starts with every string pulled (every arm on its fold stop) in the launch
// fitting at the route's start, is pushed along the route, has its strings paid out at release_at_m,
// settles and then drives goal.distance_m. extract: the robot drives in the main, stops at the
// believed stop_at_m, folds every arm and is pulled along the route into the fitting; it passes once
// the body centre is goal.distance_m beyond its start with the withdrawal under way.
enum class InsertionMode { off, insert, extract };
// Which strings the sequence pulls: every arm's (the paper's "self-control over its outer diameter"),
// or the lower arms' only, the upper wheel staying on the wall under its spring.
enum class InsertionFold { every_arm, lower_arms };
struct InsertionConfig {
  InsertionMode mode = InsertionMode::off;
  InsertionFold fold = InsertionFold::every_arm;
  double push_force_N = 12.0;     // the external push (insert) or pull (extract) along the route, folded
  double release_at_m = 0.0;      // insert: true body-centre arc length where the strings are paid out
  double stop_at_m = 0.0;         // extract: believed arc length where the robot stops and folds
  double settle_s = 1.0;          // insert: zero-speed hold once every wheel is back on the wall
  double step_timeout_s = 20.0;   // each step of the sequence must end within this
};

// How the loaded files spell the keys that checks after loading name. Those checks run on the
// loaded SI values (network::validate, obstacles::validate, the straight pipe's and the asset
// builder's own) and name a value by its canonical key: the SI spelling (obstacles[0].height_m,
// segments[1].branch_inner_diameter_m) and, in a network, the NetworkSpec's field names
// (bend_radius_m, a tee's length_m, branch[i]). The loader records, per file, each canonical key
// (or key prefix) that the file spells otherwise, so that such an error can name the key as the
// file gives it (obstacles[0].height_mm, segments[1].radius_D, segments[1].branch_segments[0]).
// Plain data, filled by one load: no state shared between scenarios or threads.
class KeySpellings {
 public:
  // In `file`, the key path `canonical`, and any key path under it (canonical.x, canonical[i]),
  // is spelled `given`.
  void add(const std::string& file, const std::string& canonical, const std::string& given);
  // `key_path` of `file` as the file spells it: each prefix of it that ends a key or an index,
  // from the shortest, is replaced by its recorded spelling; unrecorded paths are unchanged.
  std::string as_given(const std::string& file, const std::string& key_path) const;
  // In `file`, the quantity at key path `given` (as the file spells it) is written `text` in a unit
  // other than SI ("180 mm", "12 in", "1.5 D"): checks after loading state its SI value.
  void add_value(const std::string& file, const std::string& given, const std::string& text);
  // `e` with its key path as its file spells it; the same file and message, followed by
  // " (given as TEXT)" when the key names a quantity recorded by add_value and the message does not
  // already quote TEXT.
  InputError as_given(const InputError& e) const;

 private:
  std::map<std::pair<std::string, std::string>, std::string> given_;  // (file, canonical) -> given
  std::map<std::pair<std::string, std::string>, std::string> text_;   // (file, given) -> as written
};

// Route length kept free beyond the goal, and on each side of the start, for the robot itself.
// Assumed: 0.3 m, about the robot's length (its 0.24 m processor with the arms trailing behind).
inline constexpr double kRobotRoom_m = 0.3;

struct Scenario {
  std::string name = "default";
  std::string source_file;               // where it was loaded from ("<embedded default>" if none)
  std::string robot_file;                // where the robot came from (informational)
  robot::RobotParams robot;
  std::string arm_module = "auto";       // name of robot.arm_modules entry, or "auto"
  PipeConfig pipe;
  // The pipe network (from pipes/*.yaml or inline). Absent: the straight pipe of `pipe`.
  std::optional<network::NetworkSpec> network;
  std::string network_file;              // where it came from (informational; "" when inline/none)
  network::RouteSpec route;              // tee choices
  std::vector<SedimentPlacement> sediment;
  std::vector<ObstaclePlacement> obstacles;
  FlowConfig flow;
  GoalConfig goal;
  StartConfig start;
  SimConfig sim;
  SensorConfig sensors;
  ControllerConfig controller;
  MonitorConfig monitor;
  RescueConfig rescue;
  InsertionConfig insertion;  // issue 18 item 4: its own block (sim/insertion.hpp)
  // How the scenario's files (itself, its network, obstacle and recipe files) spell the keys that
  // sim::build_assets' checks name canonically. Not part of the run: never written out.
  KeySpellings key_spellings;
};

std::string to_string(FlowDirection d);
std::string to_string(WallModel w);
std::string to_string(ContactSolver c);
std::string to_string(Localization l);
std::string to_string(RescueMode m);
std::string to_string(InsertionMode m);
std::string to_string(InsertionFold f);

}  // namespace inpipe::config
