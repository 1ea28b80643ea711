// The scenario file's tables: one row per key, with its units, range, where it is stored, and a
// line saying what it is and where its default (the struct's, scenario.hpp) comes from.
#include "scenario_schema.hpp"

#include <algorithm>
#include <cmath>

#include "inpipe/core/text.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"

namespace inpipe::config::detail {
namespace {

using S = Scenario;
using obstacles::ObstacleKind;
using obstacles::ObstacleSpec;
using obstacles::SedimentKind;
using obstacles::SedimentRecipe;

const UnitKeys kNPerRad{{"_N_per_rad", si_unit("N/rad")}};

// The creep law's parameters apply, and are written, only with wheel_lateral: creep.
bool creep(const S& s) { return s.pipe.wheel_lateral.kind == physics::WheelLateral::creep; }
bool straight_pipe(const S& s) { return !s.network; }

std::string physics_lateral_name(physics::WheelLateral k) { return k == physics::WheelLateral::creep ? "creep" : "coulomb"; }
const char* const kWheelLateral = "wheel_lateral";

// The contact's keys are written only when they leave the default (analytic wall, the direct
// solver, the creep lateral law), so that a resolved file of the default path names none of them.
bool analytic_wall(const S& s) { return s.pipe.wall_model == WallModel::analytic; }
bool direct_solver(const S& s) { return s.sim.contact_solver == ContactSolver::direct; }

std::vector<Field<S>> pipe_fields() {
  const auto not_creep = [](const S&) {
    return std::string("is a parameter of the creep wheel contact; it is only allowed with ") + kWheelLateral + ": creep";
  };
  std::vector<Field<S>> fields{
      number_field<S>("inner_diameter", kDiameter, closed(9, 22, kInch), INPIPE_MEMBER(pipe.inner_diameter_m),
                      "Bore of the straight pipe. Default assumed: 14 in nominal, the research group's 14-inch PVC "
                      "tests; 9-22 in are the pipes the robot's arm modules cover")
          .require_in_section()
          .only_if(straight_pipe, "straight pipe only (a network gives its own)"),
      number_field<S>("length", kMeters, open_closed(0, 1000, si_unit("m")), INPIPE_MEMBER(pipe.length_m),
                      "Length of the straight pipe. Default assumed: the default drive with room for the robot "
                      "at both ends")
          .only_if(straight_pipe, "straight pipe only"),
      number_field<S>("inclination", kAngle, closed(0, 90, kDeg), INPIPE_MEMBER(pipe.inclination_rad),
                      "Inclination of the straight pipe's axis, climbing in the travel direction: 0 horizontal "
                      "(the default), 90 deg a vertical riser")
          .only_if(straight_pipe, "straight pipe only"),
      integer_field<S>("segments_around", 16, 1024, INPIPE_MEMBER(pipe.segments_around),
                       "Wall mesh: vertices per ring. Assumed (a simulation choice; what a tick costs: "
                       "docs/performance.md)"),
      number_field<S>("ring_spacing", kMeters, open_closed(0, 1.2, si_unit("m")), INPIPE_MEMBER(pipe.ring_spacing_m),
                      "Wall mesh: ring spacing along straights, which are exact along their axis; longer triangles "
                      "mean fewer collision tests per tick (docs/performance.md). Assumed"),
      number_field<S>("bend_ring_spacing", kMeters, open_closed(0, 0.3, si_unit("m")),
                      INPIPE_MEMBER(pipe.bend_ring_spacing_m),
                      "Wall mesh: ring spacing along bends and reducers, on the centreline. Assumed: fine enough "
                      "that a bend's facets are short beside the wheels"),
      number_field<S>("chunk_length", kMeters, open_closed(0, 100, si_unit("m")), INPIPE_MEMBER(pipe.chunk_length_m),
                      "Wall mesh: the wall is cut into chunks of this length, so that a tick's contact work does "
                      "not grow with the pipe's length (docs/performance.md, Networks). Assumed"),
      number_field<S>("wall_friction", kPlain, open_closed(0, 2, si_unit("")), INPIPE_MEMBER(pipe.wall_friction),
                      "Bullet friction coefficient of the wall; a contact's coefficient is the robot's "
                      "wheel.friction times this. Assumed: 1, so that the robot file's wheel friction is the "
                      "contact's"),
      enum_field<S, WallModel>("wall_model", 2, to_string, INPIPE_MEMBER(pipe.wall_model),
                               "What the wheels collide with: analytic (the default), the wall as the network "
                               "describes it (cylinder, torus, cone, a tee's run with its opening; "
                               "sim/analytic_wall.hpp), with the start stance on the true bore, or mesh, the chunked "
                               "triangle mesh of the wall (the earlier default, kept for comparison and as the "
                               "tests' oracle). The hull, obstacles and sediment stay meshes. Written only when mesh")
          .written_if([](const S& s) { return !analytic_wall(s); }),
      enum_field<S, physics::WheelLateral>(
          kWheelLateral, 2, physics_lateral_name, INPIPE_MEMBER(pipe.wheel_lateral.kind),
          "The wheel-wall contact's sideways law (physics/wheel_lateral.hpp): creep (the default), a slip-angle "
          "creep force sideways, as a rolling tyre has (docs/physics-findings.md sections 3.1-3.2), or coulomb, "
          "Bullet's rigid friction cone (the earlier default, kept for comparison). Written only when coulomb")
          .written_if([](const S& s) { return !creep(s); }),
      number_field<S>("wheel_cornering_stiffness", kNPerRad, positive(si_unit("N/rad")),
                      INPIPE_MEMBER(pipe.wheel_lateral.cornering_stiffness_N_per_rad),
                      "Creep law: cornering stiffness C_alpha per wheel. Assumed, from the brush model of a solid "
                      "rubber tread (physics/wheel_lateral.hpp)")
          .only_if(creep, "creep only", not_creep),
      number_field<S>("wheel_creep_min_speed", kSpeed, positive(si_unit("m/s")),
                      INPIPE_MEMBER(pipe.wheel_lateral.min_speed_mps),
                      "Creep law: the travel speed below which the slip-angle law is frozen. Assumed: relaxation "
                      "length over the stabilizer's half-decay time (physics/wheel_lateral.hpp)")
          .only_if(creep, "creep only", not_creep),
  };
  // A straight-pipe key given with a network is told the keys the section still sets: those
  // without a condition, and the creep law's.
  std::string keys;
  for (const Field<S>& f : fields)
    if (!f.applies && f.key != kWheelLateral) keys += (keys.empty() ? "" : ", ") + f.si_key();
  const std::string why =
      "is given by the network; with a network, pipe: only sets " + keys + " and the " + kWheelLateral + " keys";
  for (Field<S>& f : fields)
    if (f.applies && !f.refusal) f.refusal = [why](const S&) { return why; };
  return fields;
}

std::vector<Field<S>> flow_fields() {
  return {
      number_field<S>("speed", kSpeed, closed(0, 3, si_unit("m/s")), INPIPE_MEMBER(flow.speed_mps),
                      "Flow speed. fitted (the default): the flow speed of the quadratic drag law through the "
                      "robot file's two drag points (robot drag.*, inferred from the paper's Fig. 6 torques); a "
                      "number replaces it")
          .or_word(
              "fitted", [](const S& s) { return s.flow.speed_fitted; },
              [](S& s, bool fitted) {
                s.flow.speed_fitted = fitted;
                if (fitted) s.flow.speed_mps = 0.0;  // filled from the fit when the assets are built
              }),
      enum_field<S, FlowDirection>("direction", 2, to_string, INPIPE_MEMBER(flow.direction),
                                   "The flow against (the default, the drag fit's case) or with the robot's "
                                   "direction of travel"),
  };
}

std::vector<Field<S>> goal_fields() {
  return {
      number_field<S>("distance", kMeters, open_closed(0, 1000, si_unit("m")), INPIPE_MEMBER(goal.distance_m),
                      "Distance to drive after the settle phase; the run passes when the body centre has covered "
                      "it. Default assumed"),
      number_field<S>("speed", kSpeed, open_closed(0, 1.56, si_unit("m/s")), INPIPE_MEMBER(goal.speed_mps),
                      "Velocity reference. Default assumed; at most 1.56 m/s, the research group's stated top "
                      "speed"),
      number_field<S>("acceleration", kAcceleration, open_closed(0, 10, si_unit("m/s^2")),
                      INPIPE_MEMBER(goal.acceleration_mps2),
                      "The reference ramps from 0 to the speed at this rate. Assumed"),
      number_field<S>("timeout", kSeconds, open_closed(0, 1e5, si_unit("s")), INPIPE_MEMBER(goal.timeout_s),
                      "Simulated-time limit, settle phase included; the run then ends timeout. Assumed"),
  };
}

std::vector<Field<S>> start_fields() {
  return {
      number_field<S>("axial_position", kMeters, non_negative(si_unit("m")), INPIPE_MEMBER(start.axial_position_m),
                      "Route arc length of the body centre at the start. Assumed: room for the robot behind it"),
      number_field<S>("settle", kSeconds, non_negative(si_unit("s")), INPIPE_MEMBER(start.settle_s),
                      "Stabilize at zero speed this long before driving. Assumed"),
      number_field<S>("roll", kAngle, closed(-60, 60, kDeg), INPIPE_MEMBER(start.roll_rad),
                      "Initial roll about the pipe axis: where the wheels stand around the wall (roll is not "
                      "actuated). Default 0"),
      number_field<S>("pitch", kAngle, closed(-60, 60, kDeg), INPIPE_MEMBER(start.pitch_rad),
                      "Initial pitch deviation (the paper's phi). Default 0"),
      number_field<S>("yaw", kAngle, closed(-60, 60, kDeg), INPIPE_MEMBER(start.yaw_rad),
                      "Initial yaw deviation (the paper's psi). Default 0"),
      flag_field<S>("clamped", INPIPE_MEMBER(start.clamped),
                    "Hold the base fixed for the whole run, as on an insertion rig or test stand; arms, wheels "
                    "and strings still move. Default false"),
  };
}

std::vector<Field<S>> sim_fields() {
  return {
      integer_field<S>("tick_hz", 100, 20000, INPIPE_MEMBER(sim.tick_hz),
                       "Physics steps per second; a tick is one Bullet step. Assumed"),
      integer_field<S>("control_every_ticks", 1, 1000, INPIPE_MEMBER(sim.control_every_ticks),
                       "The controllers run every this many ticks. Default: every tick"),
      integer_field<S>("record_every_ticks", 1, 100000, INPIPE_MEMBER(sim.record_every_ticks),
                       "A trajectory.csv row every this many ticks. Assumed"),
      seed_field<S>("seed", INPIPE_MEMBER(sim.seed),
                    "Seed of the run's random streams (the sensor noise). inpipe run --seed overrides it"),
      enum_field<S, ContactSolver>("contact_solver", 2, to_string, INPIPE_MEMBER(sim.contact_solver),
                                   "What resolves a step's contacts and joint stops: direct (the default), the "
                                   "robot's rows as one dense problem per step solved to 1e-11 N s "
                                   "(physics/world.hpp; docs/physics-findings.md section 3.2), or bullet, Bullet's "
                                   "sequential impulses over sim.solver_iterations sweeps (the earlier default, kept "
                                   "for comparison). Written only when bullet")
          .written_if([](const S& s) { return !direct_solver(s); }),
      integer_field<S>("solver_iterations", 1, 1000, INPIPE_MEMBER(sim.solver_iterations),
                       "Bullet's constraint-solver iterations per step (contact_solver: bullet). Default "
                       "assumed: 30; with the creep law and no number given, " + std::to_string(kCreepSolverIterations) +
                           " (inferred: the creep V stance's rest state converges only then, "
                           "docs/physics-findings.md section 3.1)")
          .only_if([](const S& s) { return !direct_solver(s); }, "contact_solver: bullet only",
                   [](const S&) {
                     return std::string("is the iteration count of Bullet's solver; with contact_solver: direct "
                                        "each step is solved to its tolerance");
                   })
          .when_absent([](S& s) {
            if (creep(s) && !direct_solver(s)) s.sim.solver_iterations = kCreepSolverIterations;
          }),
  };
}

std::vector<Field<S>> sensors_fields() {
  return {
      number_field<S>("imu_angle_noise", kAngle, non_negative(si_unit("rad")),
                      INPIPE_MEMBER(sensors.imu_angle_noise_rad),
                      "White-noise std of the IMU's attitude angles, per control sample. Default 0.05 deg. "
                      "Assumed: the attitude output of a MEMS IMU with on-board fusion (the class of Bosch's "
                      "BNO055 or TDK InvenSense's ICM-20948 with its motion processor), its sample-to-sample noise, "
                      "not its absolute accuracy; 0 = exact"),
      number_field<S>("imu_rate_noise", kRate, non_negative(si_unit("rad/s")),
                      INPIPE_MEMBER(sensors.imu_rate_noise_rad_s),
                      "White-noise std of the IMU's angular rates. Default 0.2 deg/s. Assumed: a MEMS gyro of the "
                      "same class, about 0.015 deg/s/sqrt(Hz) over a bandwidth of about 150 Hz; 0 = exact"),
      number_field<S>("speed_noise", kSpeed, non_negative(si_unit("m/s")), INPIPE_MEMBER(sensors.speed_noise_mps),
                      "White-noise std of the measured speed the stabilizer reads. Default 0.002 m/s. Assumed: "
                      "about 1 % of the 0.2 m/s cruise, of the order of the encoders' speed over one control "
                      "period; 0 = exact"),
      enum_field<S, Localization>("localization", 3, to_string, INPIPE_MEMBER(sensors.localization),
                                  "Where the controllers think the robot is along the route: fused (the "
                                  "default, control/localization.hpp: odometry over the wheels the slip detector "
                                  "trusts, each wheel's contact from the arm encoders, the IMU's speed while no "
                                  "wheel is; no map update, docs/controllers.md section 7), odometry (wheel "
                                  "odometry from the known start, control/odometry.hpp) or ground_truth (the "
                                  "true arc length: ideal localization). The monitor always uses the truth"),
      number_field<S>("encoder_noise", kAngle, non_negative(si_unit("rad")), INPIPE_MEMBER(sensors.encoder_noise_rad),
                      "White-noise std of each wheel encoder reading. Default 0.1 deg. Assumed: a 1000-count "
                      "incremental encoder (the class of a magnetic encoder such as ams' AS5047 in its ABI mode, "
                      "or a two-channel optical encoder on the motor), its reading noise about a third of a count; "
                      "0 = exact"),
      integer_field<S>("encoder_counts_per_rev", 0, 1000000, INPIPE_MEMBER(sensors.encoder_counts_per_rev),
                       "Encoder quantization, counts per wheel revolution. Default 1000 (the encoder class of "
                       "encoder_noise); 0 = none"),
      number_field<S>("accelerometer_noise", kAcceleration, non_negative(si_unit("m/s^2")),
                      INPIPE_MEMBER(sensors.accelerometer_noise_mps2),
                      "White-noise std of the accelerometer's specific force on each body axis, per control "
                      "sample; the slip detector and the fused localizer read it (control/slip_detector.hpp), not "
                      "the stabilizer. Default 0.05 m/s^2. Assumed for a MEMS IMU of the class above: a 400 "
                      "ug/sqrt(Hz) density over a few hundred Hz; 0 = exact"),
      number_field<S>("accelerometer_bias", kAcceleration, closed(-1, 1, si_unit("m/s^2")),
                      INPIPE_MEMBER(sensors.accelerometer_bias_mps2),
                      "Constant bias added to the accelerometer's reading on each body axis. Default 0.02 m/s^2. "
                      "Assumed for a MEMS IMU of the class above after calibration (2 mg); the slip detector "
                      "learns it while the wheels roll; 0 = none"),
  };
}

std::vector<Field<S>> controller_fields() {
  const std::string bryson = "Bryson's-rule tolerance for the LQR weights (control/lqr.hpp): ";
  return {
      number_field<S>("max_angle", kAngle, positive(si_unit("rad")), INPIPE_MEMBER(controller.max_angle_rad),
                      bryson + "the pitch and yaw deviations. Assumed"),
      number_field<S>("max_rate", kRate, positive(si_unit("rad/s")), INPIPE_MEMBER(controller.max_rate_rad_s),
                      bryson + "the pitch and yaw rates. Assumed"),
      number_field<S>("max_speed_error", kSpeed, positive(si_unit("m/s")),
                      INPIPE_MEMBER(controller.max_speed_error_mps), bryson + "the speed error. Assumed"),
      number_field<S>("max_speed_error_integral", kMeters, positive(si_unit("m")),
                      INPIPE_MEMBER(controller.max_speed_error_integral_m),
                      bryson + "the speed error's integral. Assumed"),
      number_field<S>("max_torque", kTorque, positive(si_unit("N m")), INPIPE_MEMBER(controller.max_torque_Nm),
                      bryson + "the wheel torques. Assumed, of the order of the paper's Fig. 6 torques"),
      flag_field<S>("phase_machine", INPIPE_MEMBER(controller.phase_machine),
                    "The multi-phase motion controller (control/phase_machine.hpp): stop stabilized before each "
                    "bend, reducer and tee of the route, cross it at the turn speed, cruise again. Default false: "
                    "the plain ramp to the goal speed, so that earlier results stay comparable"),
  };
}

std::vector<Field<S>> monitor_fields() {
  return {
      number_field<S>("unstable_angle", kAngle, positive(si_unit("rad")), INPIPE_MEMBER(monitor.unstable_angle_rad),
                      "|pitch| or |yaw| beyond this ends the run unstable. Assumed"),
      number_field<S>("stuck_window", kSeconds, positive(si_unit("s")), INPIPE_MEMBER(monitor.stuck_window_s),
                      "Less progress than the minimum below within this window ends the run stuck. Assumed"),
      number_field<S>("stuck_min_progress", kMeters, positive(si_unit("m")),
                      INPIPE_MEMBER(monitor.stuck_min_progress_m), "The progress the stuck window asks for. Assumed"),
      number_field<S>("lost_contact", kSeconds, positive(si_unit("s")), INPIPE_MEMBER(monitor.lost_contact_s),
                      "Any wheel out of contact this long ends the run lost_contact. Assumed"),
      number_field<S>("transient", kSeconds, positive(si_unit("s")), INPIPE_MEMBER(monitor.transient_s),
                      "After the drive starts, the run's maximum angles are measured only after this. Assumed"),
      number_field<S>("max_speed", kSpeed, positive(si_unit("m/s")), INPIPE_MEMBER(monitor.max_speed_mps),
                      "A body speed beyond this ends the run physics_fault (an explosion). Assumed, well above "
                      "the group's stated top speed of 1.56 m/s"),
  };
}

// The query period's key, which the longest gap between queries is checked against.
const char* const kClearanceEveryTicks = "clearance_every_ticks";

std::vector<Field<S>> rescue_fields() {
  return {
      enum_field<S, RescueMode>("mode", 3, to_string, INPIPE_MEMBER(rescue.mode),
                                "Which self-rescue runs (control/rescue_machine.hpp): off (the default), reactive "
                                "(the paper's machine) or predictive (the same with an FCL look-ahead). Every "
                                "other rescue parameter is the machine's documented default"),
      integer_field<S>(kClearanceEveryTicks, 1, 100000, INPIPE_MEMBER(rescue.clearance_every_ticks),
                       "Predictive mode: a look-ahead per wheel every this many ticks; between queries the last "
                       "answer is dead-reckoned by the distance driven. Assumed: at 1 kHz and 0.2 m/s, 2 mm of "
                       "travel per query, under the query's 5 mm station"),
      number_field<S>("clearance_min_travel", kMillimeters, closed(0, 1, si_unit("m")),
                      INPIPE_MEMBER(rescue.clearance_min_travel_m),
                      "... but only once the robot has moved this far along the route since the last query (or "
                      "after the longest gap below). Assumed: a fifth of the query's 5 mm station, so the schedule "
                      "is unchanged at the 0.2 m/s cruise and sparser while standing or creeping at an obstacle "
                      "(docs/performance.md, the travel-gated schedule)"),
      integer_field<S>("clearance_max_every_ticks", 1, 100000, INPIPE_MEMBER(rescue.clearance_max_every_ticks),
                       "The longest gap between queries whatever the travel, at least the query period. Assumed: "
                       "0.1 s at 1 kHz")
          .then([](const Map& m, const Field<S>& f, bool given, S& s) {
            if (s.rescue.clearance_max_every_ticks < s.rescue.clearance_every_ticks)
              m.at(f.key).fail("must be >= rescue." + std::string(kClearanceEveryTicks) + " (" +
                               std::to_string(s.rescue.clearance_every_ticks) + "); it is " +
                               std::to_string(s.rescue.clearance_max_every_ticks) + (given ? "" : " by default"));
          }),
      number_field<S>("horizon", kMeters, open_closed(0, 10, si_unit("m")), INPIPE_MEMBER(rescue.horizon_m),
                      "How far ahead of each wheel the query looks. Assumed: clearance::TrackProbe's default, "
                      "above the machine's predictive trigger distance (0.03 m + 0.2 m/s x 0.9 rad / 0.4 rad/s = "
                      "0.48 m at most, a full-range fold at 0.2 m/s)"),
      number_field<S>("track_half_width", kMillimeters, open_closed(0, 0.2, si_unit("m")),
                      INPIPE_MEMBER(rescue.track_half_width_m),
                      "Half the width of the column searched across each wheel's track. Assumed: TrackProbe's "
                      "default, half a narrow tyre; the wheel's sphere collider is wider (docs/physics-findings.md "
                      "section 8)"),
      flag_field<S>("two_wheel_balance", INPIPE_MEMBER(rescue.two_wheel_balance),
                    "Lift the upper wheel and balance on the lower two for an obstacle on the crown "
                    "(control/two_wheel_balance.hpp). Default false: the paper's robot has no such controller, and "
                    "without it an upper-arm lift tips the robot (docs/physics-findings.md section 9). A run "
                    "refuses the lift when the balancer's trim lean at the pass speed is beyond the monitor's "
                    "unstable angle"),
      flag_field<S>("slip_trigger", INPIPE_MEMBER(rescue.slip_trigger),
                    "The reactive machine also activates on a stall the slip detector reports (every wheel on the "
                    "wall slipping while the body stands; control/slip_detector.hpp), trigger slip, retracting "
                    "the arms of the slipping wheels by the reactive height. Default false (opt-in in issue 15's "
                    "milestone 2, so that today's runs keep their outcomes)"),
  };
}

// --- insertion (issue 18 item 4): its own block, for an easy merge ---
const UnitKeys kNewtons{{"_N", si_unit("N")}};
bool insertion_on(const S& s) { return s.insertion.mode != InsertionMode::off; }
bool inserting(const S& s) { return s.insertion.mode == InsertionMode::insert; }
bool extracting(const S& s) { return s.insertion.mode == InsertionMode::extract; }

std::vector<Field<S>> insertion_fields() {
  const auto written = [](const S& s) { return insertion_on(s); };
  return {
      enum_field<S, InsertionMode>("mode", 3, to_string, INPIPE_MEMBER(insertion.mode),
                                   "Insertion or extraction through a launch fitting at the route's start "
                                   "(sim/insertion.hpp; docs/design-study.md, Insertion and extraction): off (the "
                                   "default), insert (start folded in the fitting, pushed into the main, strings "
                                   "paid out, settle, drive goal.distance) or extract (drive, stop at stop_at, fold "
                                   "every arm, pulled into the fitting; passes once the body centre is "
                                   "goal.distance beyond the start)")
          .written_if(written),
      enum_field<S, InsertionFold>("fold", 2, to_string, INPIPE_MEMBER(insertion.fold),
                                   "Which strings are pulled: every_arm (the default: the paper's control over the "
                                   "outer diameter, every arm on its fold stop) or lower_arms (the upper string paid "
                                   "out, its wheel on the wall under its spring: the robot rides the fitting in its "
                                   "V stance)")
          .only_if(insertion_on, "insertion.mode insert or extract only", [](const S&) {
            return std::string("is only allowed with insertion.mode insert or extract");
          })
          .written_if(written),
      number_field<S>("push_force", kNewtons, open_closed(0, 200, si_unit("N")), INPIPE_MEMBER(insertion.push_force_N),
                      "The external force along the route on the folded robot's body: an insertion rod's push "
                      "(insert) or a tether's pull (extract). Default assumed: 12 N, about twice the fitted "
                      "flow's drag at rest (6.3 N, paper Sec. IV-C), so that the folded robot moves at about "
                      "0.17 m/s against that flow")
          .only_if(insertion_on, "insertion.mode insert or extract only", [](const S&) {
            return std::string("is only allowed with insertion.mode insert or extract");
          })
          .written_if(written),
      number_field<S>("release_at", kMeters, open_closed(0, 1000, si_unit("m")), INPIPE_MEMBER(insertion.release_at_m),
                      "insert: the true arc length of the body centre at which every string is paid out (the "
                      "operator knows the rod's depth); beyond the fitting, in the main. No default: required "
                      "with mode insert")
          .only_if(inserting, "insertion.mode insert only", [](const S&) {
            return std::string("is only allowed with insertion.mode insert");
          })
          .written_if(inserting)
          .then([](const Map& m, const Field<S>& f, bool given, S& s) {
            if (!inserting(s)) return;
            if (!given) m.where().fail("missing insertion.release_at_m (required with insertion.mode insert)");
            if (!(s.insertion.release_at_m > s.start.axial_position_m))
              m.at(f.key).fail("must lie beyond start.axial_position (" + message_number(s.start.axial_position_m) +
                               " m): the robot is pushed along the route before its strings are paid out");
          }),
      number_field<S>("stop_at", kMeters, open_closed(0, 1000, si_unit("m")), INPIPE_MEMBER(insertion.stop_at_m),
                      "extract: the believed arc length at which the robot stops to fold, before the fitting. "
                      "No default: required with mode extract")
          .only_if(extracting, "insertion.mode extract only", [](const S&) {
            return std::string("is only allowed with insertion.mode extract");
          })
          .written_if(extracting)
          .then([](const Map& m, const Field<S>& f, bool given, S& s) {
            if (!extracting(s)) return;
            if (!given) m.where().fail("missing insertion.stop_at_m (required with insertion.mode extract)");
            if (!(s.insertion.stop_at_m > s.start.axial_position_m &&
                  s.insertion.stop_at_m < s.start.axial_position_m + s.goal.distance_m))
              m.at(f.key).fail("must lie between start.axial_position (" + message_number(s.start.axial_position_m) +
                               " m) and the withdrawn point start + goal.distance (" +
                               message_number(s.start.axial_position_m + s.goal.distance_m) + " m)");
          }),
      number_field<S>("settle", kSeconds, open_closed(0, 60, si_unit("s")), INPIPE_MEMBER(insertion.settle_s),
                      "insert: the zero-speed hold once every wheel is back on the wall, before the drive. "
                      "Default assumed: 1 s, as start.settle")
          .only_if(inserting, "insertion.mode insert only", [](const S&) {
            return std::string("is only allowed with insertion.mode insert");
          })
          .written_if(inserting),
      number_field<S>("step_timeout", kSeconds, open_closed(0, 600, si_unit("s")),
                      INPIPE_MEMBER(insertion.step_timeout_s),
                      "Each step of the sequence (push, release, stop, fold, withdraw) must end within this, or "
                      "the run ends stuck naming the step. Default assumed: 20 s, a 2 m push at 0.1 m/s")
          .only_if(insertion_on, "insertion.mode insert or extract only", [](const S&) {
            return std::string("is only allowed with insertion.mode insert or extract");
          })
          .written_if(written),
  };
}
// --- end insertion ---

std::vector<ScenarioSection> make_sections() {
  const KeyDoc file{kFileKey, "a file, relative to this file's directory"};
  const KeyDoc inline_doc{kInlineKey, "the document itself, inline"};
  std::vector<ScenarioSection> s;
  s.push_back({"name", SectionKind::name,
               "The scenario's name: the output folder's default (out/NAME) and the trial names' stem. Default: "
               "default",
               {},
               {}});
  s.push_back({"robot", SectionKind::robot,
               "Required. The robot: a robot file (robots/*.yaml; every parameter {value, unit, source, note}, "
               "see Robot files below) or the same document inline; exactly one of the two",
               {},
               {{kFileKey, "a robot file, relative to this file's directory"},
                {kInlineKey, "a robot document, inline"},
                {kArmModuleKey, "the arm module by name (the robot's arm.modules) or auto (the default): the "
                               "module whose settled upper arm is nearest the middle of its range"}}});
  s.push_back({"network", SectionKind::network,
               "The pipe network (a pipes/*.yaml file or the same document inline; see Pipe networks below). "
               "Absent: the straight pipe of the pipe section",
               {},
               {{kFileKey, "a network file, relative to this file's directory"},
                {kInlineKey, "a network document, inline"}}});
  s.push_back({"route", SectionKind::route,
               "With a network only: the way at each tee, {TEE_ID: run | branch, ...}; every tee on the route "
               "needs a choice",
               {},
               {}});
  s.push_back({"pipe", SectionKind::fields,
               "How the wall is meshed and its friction, for any network; without a network, also the straight "
               "pipe the robot runs in. Given without a network, it must give the inner diameter",
               pipe_fields(),
               {}});
  s.push_back({"sediment", SectionKind::sediment,
               "Sediment deposits on the pipe floor, a list of placements: a recipe file (obstacles/*.yaml with "
               "its stored octree) or an inline recipe (generated in memory; see Sediment recipes below), and "
               "where it starts",
               {},
               {file, {kInlineKey, "a sediment recipe, inline"}}});
  s.push_back({"obstacles", SectionKind::obstacles,
               "Discrete obstacles on the wall, a list of placements: an obstacle file (obstacles/*.yaml, "
               "{obstacle: {...}}) or the obstacle's own keys (see Discrete obstacles below), and where it starts",
               {},
               {file}});
  s.push_back({"flow", SectionKind::fields, "The water's flow along the pipe", flow_fields(), {}});
  s.push_back({"goal", SectionKind::fields,
               "What the run drives to. Without a network, start position + distance must leave " +
                   exact_number(kRobotRoom_m) + " m of pipe for the robot",
               goal_fields(),
               {}});
  s.push_back({"start", SectionKind::fields, "The robot's initial pose and settling", start_fields(), {}});
  s.push_back({"sim", SectionKind::fields, "The fixed-step loop", sim_fields(), {}});
  s.push_back({"sensors", SectionKind::fields, "Sensor noise and localization", sensors_fields(), {}});
  s.push_back({"controller", SectionKind::fields, "The stabilizer and the motion controller", controller_fields(), {}});
  s.push_back({"monitor", SectionKind::fields, "The rules that end a run with a named outcome", monitor_fields(), {}});
  s.push_back({"rescue", SectionKind::fields, "The self-rescue and its clearance look-ahead", rescue_fields(), {}});
  s.push_back({"insertion", SectionKind::fields, "Insertion and extraction through a launch fitting (issue 18 item 4)",
               insertion_fields(), {}});
  return s;
}

std::string sediment_kind_name(SedimentKind k) { return obstacles::to_string(k); }
std::string obstacle_kind_name(ObstacleKind k) { return obstacles::to_string(k); }

}  // namespace

const char* const kFileKey = "file";
const char* const kInlineKey = "inline";
const char* const kArmModuleKey = "arm_module";

const std::vector<ScenarioSection>& scenario_sections() {
  static const std::vector<ScenarioSection> sections = make_sections();
  return sections;
}

const ScenarioSection& scenario_section(SectionKind kind) {
  for (const ScenarioSection& s : scenario_sections())
    if (s.kind == kind) return s;
  check(false, "scenario_section: every kind has a section");
  return scenario_sections().front();
}

std::vector<std::string> section_keys(const ScenarioSection& s) {
  if (s.kind == SectionKind::fields) return allowed_keys(s.fields, Scenario{});
  std::vector<std::string> keys;
  for (const KeyDoc& k : s.keys) keys.push_back(k.key);
  return keys;
}

const std::vector<Field<ObstacleSpec>>& obstacle_fields() {
  using O = ObstacleSpec;
  using K = ObstacleKind;
  const auto unused = [](const O& o) { return "is not used by a " + obstacles::to_string(o.kind); };
  static const std::vector<Field<O>> fields{
      enum_field<O, K>("kind", 4, obstacle_kind_name, INPIPE_MEMBER(kind),
                       "step: a joint offset, the bore smaller by the height over the length within the span "
                       "around the angle; weld_bead: a full ring of rounded (half-ellipse) profile; debris_block: a "
                       "box on the wall; nodules: count tubercles (half-spheres of the height's radius) placed "
                       "from seed")
          .require(),
      number_field<O>("height", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(height_m),
                      "Height, radially inward from the wall; less than the pipe's inner radius")
          .require(),
      number_field<O>("length", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(length_m), "Axial extent")
          .require(),
      number_field<O>("width", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(width_m),
                      "Width across the pipe")
          .require()
          .only_if([](const O& o) { return o.kind == K::debris_block; }, "debris_block", unused),
      number_field<O>("angle", kAngle, closed(-360, 360, kDeg), INPIPE_MEMBER(angle_rad),
                      "Centre around the wall: 0 the floor (the default), increasing toward the right looking "
                      "along the pipe")
          .only_if([](const O& o) { return o.kind != K::weld_bead; }, "step, debris_block, nodules", unused),
      number_field<O>("span", kAngle, open_closed(0, 360, kDeg), INPIPE_MEMBER(span_rad),
                      "Angular extent around the angle; the default, 360 deg, is a full ring")
          .only_if([](const O& o) { return o.kind == K::step || o.kind == K::nodules; }, "step, nodules", unused),
      integer_field<O>("count", 1, 500, INPIPE_MEMBER(count), "The number of nodules")
          .require("the number of nodules, >= 1")
          .only_if([](const O& o) { return o.kind == K::nodules; }, "nodules", unused),
      seed_field<O>("seed", INPIPE_MEMBER(seed), "The seed the nodules are placed from")
          .require("nodules are placed from it")
          .only_if([](const O& o) { return o.kind == K::nodules; }, "nodules", unused),
  };
  return fields;
}

const std::vector<Field<SedimentRecipe>>& sediment_fields() {
  using R = SedimentRecipe;
  using K = SedimentKind;
  static const std::vector<Field<R>> fields{
      enum_field<R, K>("kind", 3, sediment_kind_name, INPIPE_MEMBER(kind),
                       "mound: a cos^2 hill of the height at mid-length, the width across; bed: a layer of the "
                       "height's depth with ramps at both ends; dunes: a bed of the base depth with count dunes "
                       "up to the height above it, drawn from seed")
          .require(),
      number_field<R>("pipe_inner_diameter", kDiameter, positive(si_unit("m")), INPIPE_MEMBER(pipe_inner_diameter_m),
                      "The bore the deposit is made for (it meets the wall)")
          .require(),
      number_field<R>("resolution", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(resolution_m),
                      "The octree's leaf size, [1, 50] mm (obstacles::validate)")
          .require(),
      number_field<R>("length", kMeters, positive(si_unit("m")), INPIPE_MEMBER(length_m), "Axial extent").require(),
      number_field<R>("height", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(height_m),
                      "mound: peak height; bed: depth; dunes: the dunes' height above the base; less than the "
                      "pipe's inner radius")
          .require(),
      number_field<R>("width", kMillimeters, positive(si_unit("m")), INPIPE_MEMBER(width_m),
                      "The mound's extent across the pipe")
          .require()
          .only_if([](const R& r) { return r.kind == K::mound; }, "mound"),
      number_field<R>("ramp", kMeters, non_negative(si_unit("m")), INPIPE_MEMBER(ramp_m),
                      "Ramp length at each end. Default 0")
          .only_if([](const R& r) { return r.kind != K::mound; }, "bed, dunes"),
      number_field<R>("base", kMillimeters, non_negative(si_unit("m")), INPIPE_MEMBER(base_m),
                      "The depth of the bed under the dunes. Default 0")
          .only_if([](const R& r) { return r.kind == K::dunes; }, "dunes"),
      integer_field<R>("count", 1, 1000, INPIPE_MEMBER(count), "The number of dunes")
          .require("the number of dunes, >= 1")
          .only_if([](const R& r) { return r.kind == K::dunes; }, "dunes"),
      seed_field<R>("seed", INPIPE_MEMBER(seed), "The seed the dunes are drawn from")
          .require("dunes are drawn from it")
          .only_if([](const R& r) { return r.kind == K::dunes; }, "dunes"),
  };
  return fields;
}

namespace {
const char* const kAtS = "at_s";
const char* const kAtSMeaning = "Route arc length where it starts (its frame's origin on the centreline)";
}  // namespace

const std::vector<Field<ObstaclePlacement>>& obstacle_placement_fields() {
  static const std::vector<Field<ObstaclePlacement>> fields{
      number_field<ObstaclePlacement>(kAtS, kMeters, non_negative(si_unit("m")), INPIPE_MEMBER(at_s_m), kAtSMeaning)
          .require()};
  return fields;
}

const std::vector<Field<SedimentPlacement>>& sediment_placement_fields() {
  static const std::vector<Field<SedimentPlacement>> fields{
      number_field<SedimentPlacement>(kAtS, kMeters, non_negative(si_unit("m")), INPIPE_MEMBER(at_s_m), kAtSMeaning)
          .require()};
  return fields;
}

}  // namespace inpipe::config::detail

namespace inpipe::config::detail {

const NetworkSchema& network_schema() {
  using N = network::NetworkSpec;
  using G = network::SegmentSpec;
  static const NetworkSchema n = [] {
    const Range length = open_closed(0, 1000, si_unit("m"));
    NetworkSchema s;
    s.name = {"name", "the network's name (informational)"};
    s.start = {"start", "the start pose: origin_m, heading, inclination (below); default: at the origin, heading +x, "
                        "horizontal"};
    s.segments = {"segments", "the chain of segments from the start, at least one (below)"};
    s.origin = {"origin_m", "the start point [x, y, z] in the world (y up). Default [0, 0, 0]"};
    s.inner_diameter = number_field<N>("inner_diameter", kDiameter, positive(si_unit("m")), INPIPE_MEMBER(inner_diameter_m),
                                       "Inner diameter at the start; 9-22 in (network::validate)")
                           .require();
    s.heading = number_field<N>("heading", kAngle, closed(-360, 360, kDeg), INPIPE_MEMBER(heading_rad),
                                "Start heading, turning about the world's y (up) axis; 0 = +x");
    s.inclination = number_field<N>("inclination", kAngle, closed(-90, 90, kDeg), INPIPE_MEMBER(inclination_rad),
                                    "Start inclination: the axis tilted up toward +y");
    s.kind = {"kind", "straight, bend, reducer or tee (required)"};
    s.kinds = {"straight", "bend", "reducer", "tee"};
    s.id = {"id", "a unique name; routes name tees by it. Default: the compiler names it <kind><index>"};
    s.turn = {"turn", "the direction a bend turns toward, by name: up, down, left or right (or its angle, "
                      "turn_toward); one of the two is required"};
    s.branch = {"branch", "the direction a tee's branch leaves toward, by name: up, down, left or right (or its "
                          "angle, branch_toward); one of the two is required"};
    s.branch_segments = {"branch_segments", "the chain that continues in the branch, a list of segments (may be "
                                            "empty); the run continues with the segments after the tee"};
    s.expect_inner_diameter = quantity_row<G>("expect_inner_diameter", kDiameter, positive(si_unit("m")),
                                              "A check, as a utility map states it: the inner diameter the chain "
                                              "arrives with at this segment's start");
    s.expect_inclination = quantity_row<G>("expect_inclination", kAngle, closed(-90, 90, kDeg),
                                           "A check: the axis's elevation above horizontal at this segment's start");
    s.length = number_field<G>("length", kMeters, length, INPIPE_MEMBER(length_m),
                               "straight: length along the axis; reducer: the cone's axial length")
                   .require();
    s.angle = number_field<G>("angle", kAngle, open_closed(0, 180, kDeg), INPIPE_MEMBER(bend_angle_rad),
                              "The angle the bend turns")
                  .require();
    s.radius = number_field<G>("radius", kMeters, positive(si_unit("m")), INPIPE_MEMBER(bend_radius_m),
                               "Centreline radius, more than the inner radius; give this or radius_D");
    s.radius_D = quantity_row<G>("radius_D", kPlain, positive(si_unit("")),
                                 "Centreline radius in inner diameters (1, 1.5, 3 ...)");
    s.turn_toward = number_field<G>("turn_toward", kAngle, closed(-180, 180, kDeg), INPIPE_MEMBER(turn_toward_rad),
                                    "The direction the bend turns toward, as an angle: 0 up, 90 deg right, looking "
                                    "along the pipe");
    s.to_inner_diameter = number_field<G>("to_inner_diameter", kDiameter, positive(si_unit("m")),
                                          INPIPE_MEMBER(to_inner_diameter_m),
                                          "The inner diameter at the reducer's end (a concentric cone), 9-22 in")
                              .require();
    s.run_length = number_field<G>("run_length", kMeters, length, INPIPE_MEMBER(length_m),
                                   "The run's length; the branch axis meets the run's at its midpoint")
                       .require();
    s.branch_length = number_field<G>("branch_length", kMeters, length, INPIPE_MEMBER(branch_length_m),
                                      "From the run's axis to the branch's end ring")
                          .require();
    s.branch_angle = number_field<G>("branch_angle", kAngle, open_closed(0, 180, kDeg), INPIPE_MEMBER(branch_angle_rad),
                                     "The angle between the run's and the branch's axes, 45-90 deg (network::validate)");
    s.branch_toward = number_field<G>("branch_toward", kAngle, closed(-180, 180, kDeg), INPIPE_MEMBER(branch_toward_rad),
                                      "The direction the branch leaves toward, as an angle (as a bend's)");
    s.branch_inner_diameter = number_field<G>("branch_inner_diameter", kDiameter, positive(si_unit("m")),
                                              INPIPE_MEMBER(branch_inner_diameter_m),
                                              "The branch's inner diameter, at most 0.97 of the run's "
                                              "(network::validate)")
                                  .require();
    // One of two spellings is required: a radius in metres or in diameters, a direction as an
    // angle or by name.
    s.radius.default_doc = "required, or " + s.radius_D.key;
    s.radius_D.default_doc = "required, or " + s.radius.si_key();
    s.turn_toward.default_doc = "required, or " + s.turn.key;
    s.branch_toward.default_doc = "required, or " + s.branch.key;
    return s;
  }();
  return n;
}

std::vector<NetworkEntry<network::NetworkSpec>> NetworkSchema::document_entries() const {
  return {{nullptr, name, {}}, {&inner_diameter, {}, {}}, {nullptr, start, {}}, {nullptr, segments, {}}};
}

std::vector<NetworkEntry<network::NetworkSpec>> NetworkSchema::start_entries() const {
  return {{nullptr, origin, {}}, {&heading, {}, {}}, {&inclination, {}, {}}};
}

std::vector<NetworkEntry<network::SegmentSpec>> NetworkSchema::segment_entries() const {
  using K = network::SegmentKind;
  return {{nullptr, kind, {}},
          {nullptr, id, {}},
          {&expect_inner_diameter, {}, {}},
          {&expect_inclination, {}, {}},
          {&length, {}, {K::straight, K::reducer}},
          {&angle, {}, {K::bend}},
          {&radius, {}, {K::bend}},
          {&radius_D, {}, {K::bend}},
          {nullptr, turn, {K::bend}},
          {&turn_toward, {}, {K::bend}},
          {&to_inner_diameter, {}, {K::reducer}},
          {&run_length, {}, {K::tee}},
          {&branch_length, {}, {K::tee}},
          {&branch_angle, {}, {K::tee}},
          {nullptr, branch, {K::tee}},
          {&branch_toward, {}, {K::tee}},
          {&branch_inner_diameter, {}, {K::tee}},
          {nullptr, branch_segments, {K::tee}}};
}

std::vector<std::string> NetworkSchema::segment_keys(network::SegmentKind k) const {
  std::vector<std::string> keys;
  for (const auto& e : segment_entries())
    if (e.kinds.empty() || std::find(e.kinds.begin(), e.kinds.end(), k) != e.kinds.end())
      for (const std::string& key : e.keys()) keys.push_back(key);
  return keys;
}

}  // namespace inpipe::config::detail
