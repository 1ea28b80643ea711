#pragma once
// The only module that includes Bullet. One PhysicsWorld is one run's Bullet world: the pipe wall
// (static triangle meshes with internal-edge information) and the robot as a btMultiBody.
// It is not shared between threads. Double-precision Bullet (bullet-float64) is required.
//
// The multibody: base = central processor; links 0..N-1 = arms on revolute joints at the pivots O_i;
// links N..2N-1 = wheels on revolute joints at the arm tips (wheel N+i on arm i). N = 3 for the
// paper's robot (links 0..2 arms, 3..5 wheels); MultibodySpec::more_arms adds arms beyond those
// three (designed topologies: a fourth arm, a second ring), which only read_arm_states and
// read_all_wheel_contacts report in full.
// Arm joint coordinate = beta (the paper's angle between the arm and the robot's axis, Fig. 2):
// beta = 0 is the arm lying along -x (trailing), increasing beta raises the wheel toward the wall.
// Wheel joint coordinate: positive rate rolls the robot forward (+x) when the wheel touches the wall.
//
// Phased use, once per tick: add_* (actuate) -> step() (exactly one Bullet step) -> read_* (observe).
// Bullet clears applied forces and torques after every step; callers re-apply them every tick.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inpipe/physics/analytic_wall.hpp"
#include "inpipe/physics/contact_problem.hpp"
#include "inpipe/physics/wheel_lateral.hpp"

namespace inpipe::physics {

// What a wall chunk is, for the direct contact solver's choice of friction law (StepSpec::contact):
// a wheel rolling on the pipe wall gets the rolling-tyre law of StepSpec::wheel_lateral; on an
// obstacle (a discrete obstacle's or a sediment deposit's surface) it gets rigid Coulomb rows.
// Bullet's solvers (ContactSolverKind::bullet) do not read it.
enum class Surface { pipe_wall, obstacle };

struct Mesh {
  std::vector<Eigen::Vector3d> vertices_W;
  std::vector<std::array<int, 3>> triangles;  // wound so the normal faces into the pipe
  Surface surface = Surface::pipe_wall;
};

struct WallSpec {
  std::vector<Mesh> chunks;
  double friction = 1.0;
  // Opt-in: the pipe wall as the network describes it (sim/analytic_wall.hpp). With pieces, the
  // wheels collide with it instead of the chunks whose surface is Surface::pipe_wall; the hull
  // collides with neither (physics/world.cpp says why), those chunks stay for ray_cast only, and
  // every chunk of Surface::obstacle stays for the wheels and the hull. Its
  // contacts are reported (read_contact_points) with chunk = chunks.size() and triangle = the piece.
  AnalyticWallSpec analytic;
};

// The pipe wall's collision geometry: one BVH triangle mesh per chunk with its internal-edge
// information. Built once per set of assets (the BVH and edge tables are the expensive part of a
// world's construction) and shared, read-only, by every PhysicsWorld built from it, on any thread.
class Wall {
 public:
  explicit Wall(const WallSpec& spec);
  ~Wall();
  Wall(const Wall&) = delete;
  Wall& operator=(const Wall&) = delete;
  double friction() const { return friction_; }
  std::size_t triangle_count() const { return triangles_; }
  bool has_analytic() const;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  double friction_ = 1.0;
  std::size_t triangles_ = 0;
};

struct ArmSpec {
  double mu_rad = 0.0;               // angle of the arm's plane about the body x axis (eq. 20)
  Eigen::Vector3d pivot_B = Eigen::Vector3d::Zero();  // O_i relative to the base centre of mass
};

struct MultibodySpec {
  bool fixed_base = false;           // the base is held fixed (a clamp); links still move
  double base_mass_kg = 0.0;
  Eigen::Vector3d base_inertia_kgm2 = Eigen::Vector3d::Zero();  // principal, body axes
  double body_radius_m = 0.0;        // capsule collider along body x
  double body_length_m = 0.0;        // overall length (tip to tip)
  double body_friction = 0.0;
  std::array<ArmSpec, 3> arms;
  std::vector<ArmSpec> more_arms;    // arms 4, 5, ... (designed topologies); empty for the paper's
  double arm_length_m = 0.0;         // pivot to wheel axle
  double arm_mass_kg = 0.0;
  double arm_com_from_pivot_m = 0.0;
  Eigen::Vector3d arm_inertia_kgm2 = Eigen::Vector3d::Zero();   // principal, arm frame (along, radial, axis)
  double beta_min_rad = 0.0;         // fold stop
  double beta_max_rad = 0.0;         // raised stop
  double wheel_radius_m = 0.0;       // sphere collider (docs/background.md, Bullet: smooth on meshes)
  double wheel_mass_kg = 0.0;
  Eigen::Vector3d wheel_inertia_kgm2 = Eigen::Vector3d::Zero(); // principal, wheel frame (.., .., axle)
  double wheel_friction = 0.0;
};

// Which solver resolves the contacts and joint stops of a step.
//  bullet: Bullet's sequential impulses, StepSpec::solver_iterations sweeps from zero (today's path;
//          with WheelLateral::creep the lateral rows of WheelCreepSolver).
//  direct: the robot's rows in one dense problem per step, assembled from the joint-space mass
//          matrix and solved to settings.tolerance_Ns (physics/direct_contact_solver.hpp,
//          contact_problem.hpp); solver_iterations is not used.
enum class ContactSolverKind { bullet, direct };

struct ContactSolveSpec {
  ContactSolverKind kind = ContactSolverKind::bullet;
  ContactSolveSettings settings;  // direct only
};

// What the direct solve did (all zero, converged, with ContactSolverKind::bullet).
struct ContactSolveStats {
  // The last step.
  int contact_rows = 0;   // three per contact point
  int stop_rows = 0;      // joint stops reached
  int iterations = 0;     // Newton iterations
  int gauss_seidel_sweeps = 0;
  double residual_Ns = 0.0;
  bool converged = true;
  // Since the world was built. A step whose residual or impulses are not finite counts in
  // steps_non_finite (and steps_not_converged), not in max_residual_Ns; state_is_finite() is then
  // false, which the run's monitor reports as a physics fault.
  std::int64_t steps = 0, steps_not_converged = 0, steps_non_finite = 0, total_iterations = 0, total_rows = 0;
  int max_iterations = 0;  // Newton iterations of the step that took most
  int max_rows = 0;        // contact and stop rows of the largest step
  double max_residual_Ns = 0.0;
};

struct StepSpec {
  double dt_s = 0.001;
  int solver_iterations = 30;
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, -9.81, 0.0);
  WheelLateralModel wheel_lateral;   // coulomb (Bullet's rigid friction cone) unless creep is chosen
  ContactSolveSpec contact;          // bullet unless direct is chosen
};

struct InitialState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // base pose
  std::array<double, 3> beta_rad{};                      // arm angles
  std::vector<double> more_beta_rad;                     // of MultibodySpec::more_arms, one each
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();      // base velocity
};

struct RobotState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();      // base CoM velocity, world
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();      // base angular velocity, world
  std::array<double, 3> beta_rad{}, beta_rate_rad_s{};
  std::array<double, 3> wheel_angle_rad{}, wheel_rate_rad_s{};
  std::array<Eigen::Vector3d, 3> wheel_centre_W;
  std::array<Eigen::Vector3d, 3> arm_pivot_W;
};

// Every arm and wheel, indexed as the links (0..2 as in RobotState, then MultibodySpec::more_arms).
struct ArmStates {
  std::vector<double> beta_rad, beta_rate_rad_s, wheel_angle_rad, wheel_rate_rad_s;
  std::vector<Eigen::Vector3d> wheel_centre_W, arm_pivot_W;
};

struct WheelContact {
  int points = 0;                    // manifold points carrying a positive normal impulse
  double normal_force_N = 0.0;       // sum of applied normal impulses / dt
  double friction_force_N = 0.0;     // magnitude of the summed lateral impulses / dt
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // total contact force on the wheel, world
  bool in_contact() const { return points > 0 && normal_force_N > 0.0; }
};

struct BodyContact {
  int points = 0;                    // hull against the wall
  double normal_force_N = 0.0;
};

// One manifold point between a robot collider and a wall chunk, for diagnostics (which triangle a
// wheel touches, with what normal and impulse). Points the solver did not push on are included.
struct ContactPoint {
  int collider = 0;                  // 0..N-1: wheel i+1; -1: the hull
  int chunk = -1;                    // index into WallSpec::chunks
  int triangle = -1;                 // triangle index within the chunk
  Eigen::Vector3d point_on_wall_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // unit, from the wall toward the robot
  double distance_m = 0.0;           // signed; negative = penetration
  double normal_impulse_Ns = 0.0;
  double lateral_impulse_Ns = 0.0;   // magnitude of the two friction impulses
};

class PhysicsWorld {
 public:
  PhysicsWorld(const MultibodySpec& robot, std::shared_ptr<const Wall> wall, const StepSpec& step,
               const InitialState& initial);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Arms (and wheels) of the multibody: 3 + MultibodySpec::more_arms.size().
  int arm_count() const;

  // Actuate (valid for the next step only). arm and wheel in 0..arm_count()-1.
  void add_arm_torque(int arm, double torque_Nm);
  void add_wheel_torque(int wheel, double torque_Nm);
  void add_base_force_W(const Eigen::Vector3d& force_N);

  // Exactly one Bullet step of dt; throws std::logic_error if Bullet ran another number of steps.
  void step();

  // Observe.
  RobotState read_state() const;
  // read_state().v_WB_W alone (the monitor's speed check, without the rest of read_state's work).
  Eigen::Vector3d read_base_velocity_W() const;
  std::array<WheelContact, 3> read_wheel_contacts() const;  // wheels 1-3
  // Every arm's state and every wheel's contact (arm_count() entries).
  ArmStates read_arm_states() const;
  std::vector<WheelContact> read_all_wheel_contacts() const;
  BodyContact read_body_contact() const;
  // Every manifold point between the robot and the wall, in manifold order (diagnostics).
  std::vector<ContactPoint> read_contact_points() const;
  // The impulse the joint-limit constraint of each arm applied in the last step (N m s, 0 when the
  // arm is inside its range; diagnostics).
  std::array<double, 3> read_arm_limit_impulses() const;
  // The direct contact solve's figures (StepSpec::contact).
  ContactSolveStats read_contact_solve() const;
  // The base and joint states are finite, and (direct solve) no step's solve was non-finite.
  bool state_is_finite() const;
  // The first point where the segment from_W -> to_W meets any collision geometry in this world
  // (the wall chunks, obstacle and sediment meshes, and the robot's colliders), or nothing.
  // For checking the geometry Bullet actually collides with against its source (tests, tools).
  std::optional<Eigen::Vector3d> ray_cast(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const;
  std::int64_t steps_taken() const { return steps_; }
  double dt_s() const { return step_.dt_s; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  StepSpec step_;
  std::int64_t steps_ = 0;
};

}  // namespace inpipe::physics
