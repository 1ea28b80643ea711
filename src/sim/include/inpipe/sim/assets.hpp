#pragma once
// Assets: everything derived from a scenario before tick 0, built once, immutable, and shared by
// any number of runs (and threads). A run builds its own Bullet world from them.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/clearance/clearance.hpp"
#include "inpipe/config/scenario.hpp"
#include "inpipe/control/rescue_machine.hpp"
#include "inpipe/control/rigid_body_model.hpp"
#include "inpipe/control/stabilizer.hpp"
#include "inpipe/network/mesh.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/network/network_mesh.hpp"
#include "inpipe/obstacles/discrete.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/robot/drag.hpp"
#include "inpipe/robot/gear_motor.hpp"
#include "inpipe/robot/mass_properties.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/run_spec.hpp"
#include "inpipe/sim/stance.hpp"

namespace inpipe::sim {

// A sediment deposit where the scenario put it: the octree (frame D) and D's pose in the world.
struct PlacedSediment {
  obstacles::SedimentRecipe recipe;
  std::shared_ptr<const octomap::OcTree> octree;  // loaded from its .bt (checked) or generated
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
  std::size_t surface_triangles = 0;              // of its collision surface in the wall
};

// A discrete obstacle where the scenario put it; its mesh in world coordinates.
struct PlacedObstacle {
  obstacles::ObstacleSpec spec;
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
  network::TriangleMesh mesh_W;
};

struct Assets {
  // The members without a default; every other member starts from its initializer below.
  // (A constructor rather than aggregate initialization: a positional {} there once zeroed gravity.)
  Assets(config::Scenario s, std::shared_ptr<const network::CompiledNetwork> n, network::Route r)
      : scenario(std::move(s)), network(std::move(n)), route(std::move(r)) {}

  config::Scenario scenario;  // as resolved (flow.speed_mps filled from the drag fit); the loop reads spec
  std::shared_ptr<const network::CompiledNetwork> network;  // the whole network, every branch
  network::Route route;                                     // the way the robot goes (arc length s)
  std::vector<PlacedSediment> sediment;
  std::vector<PlacedObstacle> obstacles;
  std::shared_ptr<const physics::Wall> wall;  // wall + obstacles + sediment surfaces: BVH + internal
                                              // edges, built once, shared
  robot::ArmModule arm_module;
  StanceGeometry stance_geometry;
  Stance stance;                        // the settled V stance (arm 1 up)
  physics::MultibodySpec multibody;
  robot::SpringGeometry spring;
  robot::GearMotorParams wheel_motor;
  robot::RescueWinchParams winch;
  robot::QuadraticDrag drag;            // fit through the paper's two points
  double flow_velocity_mps = 0.0;       // signed along pipe x (< 0: against a robot driving +x)
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, -9.81, 0.0);
  control::RigidBodyModelParams model;  // the paper's rigid-body model at the settled stance
  control::StabilizerTuning tuning;
  double torque_limit_Nm = 0.0;         // controller's hard limit (motor stall torque)
  // Self-rescue: the machine's parameters (its documented defaults, with the mode of the scenario and
  // the arm's reach model of this robot and arm module), the string tension the rescue winch can
  // hold (stall torque / spool radius), and the clearance scene of the sediment deposits and
  // obstacles in the world frame (built once, immutable, shared by runs and threads).
  control::RescueParams rescue;
  double string_tension_limit_N = 0.0;
  std::shared_ptr<const clearance::ClearanceScene> clearance;
  double dt_s = 0.0;  // one tick [s], 1 / sim.tick_hz
  // Every number and switch of the scenario the loop needs, derived from the members above
  // (derive_run_spec, run_spec.hpp).
  RunSpec spec;
};

// One arm and its wheel as mass components in the body frame (eq. 14's parts), the arm at beta_rad:
// the arm a thin rod along its direction, the wheel a disc on its axle; and the wheel's centre.
struct ArmMass {
  robot::MassComponent arm, wheel;
  Eigen::Vector3d wheel_centre_B = Eigen::Vector3d::Zero();
};
ArmMass arm_mass(const robot::RobotParams& r, const physics::MultibodySpec& mb, const physics::ArmSpec& arm,
                 double beta_rad);

// Throws InputError (file = scenario source, key path named) when the scenario is physically
// impossible for the robot, e.g. a pipe the chosen arm module cannot span, or its pieces do not fit
// (a network that does not join, an obstacle outside the bore, an octree file that is not its
// recipe's). The key path is the one the file holds, as it spells it (scenario.key_spellings):
// obstacles[0].height_mm when the file gave height_mm.
Assets build_assets(const config::Scenario& scenario);

// Standard gravity [m/s^2].
constexpr double kGravity_mps2 = 9.81;

}  // namespace inpipe::sim
