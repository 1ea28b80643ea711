#include "inpipe/sim/assets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/robot/mass_properties.hpp"
#include "inpipe/sim/analytic_wall.hpp"

namespace inpipe::sim {

namespace {


// The scenario's network: its own, or one straight pipe from the `pipe` section (checked with the
// straight pipe's own rules, so that its messages name pipe.* keys).
network::NetworkSpec network_spec(const config::Scenario& s) {
  if (s.network) return *s.network;
  network::StraightPipeSpec p;
  p.inner_diameter_m = s.pipe.inner_diameter_m;
  p.length_m = s.pipe.length_m;
  p.inclination_rad = s.pipe.inclination_rad;
  p.segments_around = s.pipe.segments_around;
  p.ring_spacing_m = s.pipe.ring_spacing_m;
  network::validate(p, s.source_file, "pipe");
  network::NetworkSpec n;
  n.name = "straight";
  n.inner_diameter_m = p.inner_diameter_m;
  n.inclination_rad = p.inclination_rad;
  network::SegmentSpec seg;
  seg.kind = network::SegmentKind::straight;
  seg.id = "pipe";
  seg.length_m = p.length_m;
  n.segments.push_back(seg);
  return n;
}

// Where errors in the network are reported: its own file, or the scenario's network.inline.
std::pair<std::string, std::string> network_where(const config::Scenario& s) {
  if (!s.network) return {s.source_file, "pipe"};
  if (s.network_file.empty()) return {s.source_file, "network.inline"};
  return {s.network_file, ""};
}

// The straight route piece that holds [s0, s1] whole, or an InputError at `key`.
void require_on_straight(const network::Route& route, double s0, double s1, const std::string& file,
                         const std::string& key, const std::string& what) {
  if (!(s0 >= 0.0 && s1 <= route.length_m()))
    throw InputError(file, key, what + " spans s = [" + std::to_string(s0) + ", " + std::to_string(s1) +
                                    "] m, outside the route [0, " + std::to_string(route.length_m()) + "] m");
  const network::RoutePiece& a = route.segment_at(s0);
  const network::RoutePiece& b = route.segment_at(s1);
  if (&a != &b || a.kind != network::SegmentKind::straight)
    throw InputError(file, key, what + " spans s = [" + std::to_string(s0) + ", " + std::to_string(s1) +
                                    "] m, which is not inside one straight segment of the route (it is " +
                                    "placed in the straight's frame); move it onto a straight");
}


StanceGeometry stance_geometry(const robot::RobotParams& r, const robot::ArmModule& m,
                               double pipe_radius_m) {
  StanceGeometry g;
  g.pipe_radius_m = pipe_radius_m;
  g.pivot_radius_m = m.pivot_radius_m;
  g.pivot_axial_offset_m = r.pivot_axial_offset_m;
  g.arm_length_m = r.arm_length_m;
  g.wheel_radius_m = r.wheel_radius_m;
  robot::SpringGeometry sg{r.spring_stiffness_N_per_m, r.spring_t_m, r.spring_a_m};
  // The paper's theta range [theta_min, theta_max] maps to beta (theta grows as the arm folds).
  g.beta_max_rad = robot::beta_from_theta_rad(sg, r.theta_min_rad);
  g.beta_min_rad = robot::beta_from_theta_rad(sg, r.theta_max_rad);
  return g;
}

// Picks the named module, or with "auto" the module whose settled upper arm is nearest the middle
// of its range. Refuses a pipe no module spans.
robot::ArmModule choose_module(const config::Scenario& s, double pipe_radius_m) {
  const robot::RobotParams& r = s.robot;
  const std::string key = "robot.arm_module";
  if (s.arm_module != "auto") {
    for (const auto& m : r.arm_modules) {
      if (m.name != s.arm_module) continue;
      const Stance st = v_stance(stance_geometry(r, m, pipe_radius_m));
      if (!st.feasible)
        throw InputError(s.source_file, key,
                         "arm module '" + m.name + "' cannot span this pipe (inner diameter " +
                             std::to_string(2.0 * pipe_radius_m) + " m at the facets): " + st.reason);
      return m;
    }
    std::string names;
    for (const auto& m : r.arm_modules) names += (names.empty() ? "" : ", ") + m.name;
    throw InputError(s.source_file, key, "unknown arm module '" + s.arm_module +
                                             "'; allowed: auto, " + names);
  }
  const robot::ArmModule* best = nullptr;
  double best_score = std::numeric_limits<double>::infinity();
  std::ostringstream reasons;
  for (const auto& m : r.arm_modules) {
    const StanceGeometry g = stance_geometry(r, m, pipe_radius_m);
    const Stance st = v_stance(g);
    if (!st.feasible) {
      reasons << "\n  module " << m.name << ": " << st.reason;
      continue;
    }
    const double score = std::abs(st.beta_rad[0] - 0.5 * (g.beta_min_rad + g.beta_max_rad));
    if (score < best_score) {
      best_score = score;
      best = &m;
    }
  }
  if (!best)
    throw InputError(s.source_file, s.network ? "network" : "pipe.inner_diameter_m",
                     "no arm module of robot '" + r.name + "' spans a pipe of inner diameter " +
                         std::to_string(2.0 * pipe_radius_m) + " m at the facets (the start of the route):" +
                         reasons.str());
  return *best;
}

// The network, compiled, and the route through it; the goal and the start must fit on the route.
Assets routed(const config::Scenario& s) {
  const network::NetworkSpec spec = network_spec(s);
  const auto [net_file, net_key] = network_where(s);
  network::validate(spec, net_file, net_key);
  auto net = std::make_shared<const network::CompiledNetwork>(spec);
  network::validate(*net, s.route, s.source_file, "route");
  Assets a(s, net, net->route(s.route));
  a.dt_s = 1.0 / s.sim.tick_hz;
  const network::Route& route = a.route;
  // (config checks a straight pipe's length itself, naming pipe.length_m.)
  const double end_m = s.start.axial_position_m + s.goal.distance_m;
  if (s.network && !(end_m <= route.length_m() - config::kRobotRoom_m))
    throw InputError(s.source_file, "goal.distance_m",
                     "start.axial_position_m + goal.distance_m (" + std::to_string(end_m) +
                         " m) must be <= the route's length - 0.3 m (" + std::to_string(route.length_m() - config::kRobotRoom_m) +
                         " m), leaving room for the robot");
  // The start pose is the straight-pipe V stance: the robot (0.3 m either side of its centre) must
  // start on one straight.
  require_on_straight(route, s.start.axial_position_m - config::kRobotRoom_m, s.start.axial_position_m + config::kRobotRoom_m,
                      s.source_file, "start.axial_position_m", "the robot's start (its centre +- 0.3 m)");
  return a;
}

// The discrete obstacles where the scenario puts them; their meshes join the wall as chunks.
void place_obstacles(const config::Scenario& s, Assets& a, physics::WallSpec& wall) {
  const network::Route& route = a.route;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const config::ObstaclePlacement& p = s.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    require_on_straight(route, p.at_s_m, p.at_s_m + p.spec.length_m, s.source_file, key + ".at_s_m",
                        "the " + obstacles::to_string(p.spec.kind));
    const double Rp = route.radius_at(p.at_s_m);
    // Problems with the obstacle itself are in its own file when it came from one.
    obstacles::validate(p.spec, Rp, p.file.empty() ? s.source_file : p.file, p.file.empty() ? key : "obstacle");
    PlacedObstacle o;
    o.spec = p.spec;
    o.X_WD = route.frame_at(p.at_s_m);
    o.mesh_W = network::transformed(obstacles::obstacle_mesh(p.spec, Rp, s.pipe.segments_around), o.X_WD);
    wall.chunks.push_back(physics::Mesh{o.mesh_W.vertices_W, o.mesh_W.triangles, physics::Surface::obstacle});
    a.obstacles.push_back(std::move(o));
  }
}

// The sediment deposits where the scenario puts them (octrees loaded or generated); their collision
// surfaces join the wall as chunks.
void place_sediment(const config::Scenario& s, Assets& a, physics::WallSpec& wall) {
  const network::Route& route = a.route;
  for (std::size_t i = 0; i < s.sediment.size(); ++i) {
    const config::SedimentPlacement& p = s.sediment[i];
    const std::string key = "sediment[" + std::to_string(i) + "]";
    const std::string recipe_file = p.recipe_file.empty() ? s.source_file : p.recipe_file;
    const std::string recipe_key = p.recipe_file.empty() ? key + ".inline" : "sediment";
    obstacles::validate(p.recipe, recipe_file, recipe_key);
    require_on_straight(route, p.at_s_m, p.at_s_m + p.recipe.length_m, s.source_file, key + ".at_s_m",
                        "the sediment " + obstacles::to_string(p.recipe.kind));
    const double Rp = route.radius_at(p.at_s_m);
    if (std::abs(2.0 * Rp - p.recipe.pipe_inner_diameter_m) > 1e-9)
      throw InputError(recipe_file, recipe_key + ".pipe_inner_diameter_m",
                       "the deposit is made for a pipe of inner diameter " + std::to_string(p.recipe.pipe_inner_diameter_m) +
                           " m, but " + key + " places it where the route's inner diameter is " +
                           std::to_string(2.0 * Rp) + " m (" + s.source_file + ")");
    // Sediment settles on the floor under gravity: its frame's -y_D must be (near) down. Assumed
    // limit 45 deg: steeper than the angle of repose of wet silt and sand (30-40 deg), a deposit
    // would not stay; in a riser it would hang on a side wall.
    const double incline_deg = std::abs(network::inclination_of(route.frame_at(p.at_s_m))) * 180.0 / M_PI;
    if (incline_deg > 45.0)
      throw InputError(s.source_file, key + ".at_s_m",
                       "sediment settles only in near-level pipe (axis within 45 deg of horizontal); the route at s = " +
                           message_number(p.at_s_m) + " m is inclined " + message_number(incline_deg) + " deg");
    PlacedSediment d;
    d.recipe = p.recipe;
    d.octree = p.octree_file.empty()
                   ? std::shared_ptr<const octomap::OcTree>(obstacles::build_sediment_octree(p.recipe))
                   : obstacles::load_sediment_octree(p.octree_file, p.recipe, recipe_file, "octree");
    d.X_WD = route.frame_at(p.at_s_m);
    const network::TriangleMesh surface = network::transformed(obstacles::sediment_surface_mesh(*d.octree, Rp), d.X_WD);
    d.surface_triangles = surface.triangles.size();
    wall.chunks.push_back(physics::Mesh{surface.vertices_W, surface.triangles, physics::Surface::obstacle});
    a.sediment.push_back(std::move(d));
  }
}

// Wall mesh of the whole network, chunked (Surface::pipe_wall); obstacle meshes and sediment
// surfaces join it as further chunks (Surface::obstacle: rigid Coulomb rows for the direct solver,
// and met by the wheels whichever wall model). With pipe.wall_model: analytic the wheels meet the
// network's analytic wall instead of the pipe-wall chunks, which the hull keeps. Compiled once into
// shared collision geometry.
void build_wall(const config::Scenario& s, Assets& a) {
  network::MeshOptions mesh;
  mesh.segments_around = s.pipe.segments_around;
  mesh.ring_spacing_m = s.pipe.ring_spacing_m;
  mesh.bend_ring_spacing_m = s.pipe.bend_ring_spacing_m;
  mesh.chunk_length_m = s.pipe.chunk_length_m;
  network::validate(mesh, *a.network, s.source_file, "pipe");
  physics::WallSpec wall;
  for (auto& chunk : network::mesh_network(*a.network, mesh))
    wall.chunks.push_back(physics::Mesh{std::move(chunk.vertices_W), std::move(chunk.triangles)});
  place_obstacles(s, a, wall);
  place_sediment(s, a, wall);
  wall.friction = s.pipe.wall_friction;
  if (s.pipe.wall_model == config::WallModel::analytic) wall.analytic = analytic_wall(*a.network);
  a.wall = std::make_shared<const physics::Wall>(wall);
}

// The central processor's mass components: a cylinder and two hemispherical ends (eq. 14), of
// uniform density.
std::vector<robot::MassComponent> hull_components(const config::Scenario& s) {
  const robot::RobotParams& r = s.robot;
  const double cyl_len = r.body_length_m - 2.0 * r.body_radius_m;
  if (cyl_len < 0.0)
    throw InputError(s.robot_file, "body.length", "must be at least twice body.radius");
  const double cyl_vol = M_PI * r.body_radius_m * r.body_radius_m * cyl_len;
  const double hemi_vol = 2.0 / 3.0 * M_PI * std::pow(r.body_radius_m, 3);
  const double rho = r.body_mass_kg / (cyl_vol + 2.0 * hemi_vol);
  std::vector<robot::MassComponent> hull;
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  hull.push_back(robot::make_component(rho * cyl_vol,
                                       robot::solid_cylinder_inertia_kgm2(rho * cyl_vol, r.body_radius_m, cyl_len),
                                       I3, Eigen::Vector3d::Zero()));
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  flip(0, 0) = -1.0;
  flip(1, 1) = -1.0;  // dome pointing along -x (a proper rotation about z by pi)
  hull.push_back(robot::solid_hemisphere_component(rho * hemi_vol, r.body_radius_m, I3,
                                                   Eigen::Vector3d(0.5 * cyl_len, 0, 0)));
  hull.push_back(robot::solid_hemisphere_component(rho * hemi_vol, r.body_radius_m, flip,
                                                   Eigen::Vector3d(-0.5 * cyl_len, 0, 0)));
  return hull;
}

// The multibody: the hull as its base, three arms at mu = 0, 120, 240 deg with their wheels.
physics::MultibodySpec multibody_spec(const config::Scenario& s, const robot::MassProperties& body,
                                      const StanceGeometry& g) {
  const robot::RobotParams& r = s.robot;
  physics::MultibodySpec mb;
  mb.fixed_base = s.start.clamped;
  mb.base_mass_kg = body.mass_kg;
  mb.base_inertia_kgm2 = body.inertia_about_com_kgm2.diagonal();  // symmetric: principal = body axes
  mb.body_radius_m = r.body_radius_m;
  mb.body_length_m = r.body_length_m;
  mb.body_friction = r.body_friction;
  for (int i = 0; i < 3; ++i) {
    mb.arms[i].mu_rad = 2.0 * M_PI / 3.0 * i;
    mb.arms[i].pivot_B = pivot_B(g, i);
  }
  mb.arm_length_m = r.arm_length_m;
  mb.arm_mass_kg = r.arm_mass_kg;
  mb.arm_com_from_pivot_m = r.arm_com_from_pivot_m;
  // Arm as a thin rod along its length (inertia about the CoM); the tiny axial term keeps the
  // tensor positive definite.
  const double rod = r.arm_mass_kg * r.arm_length_m * r.arm_length_m / 12.0;
  mb.arm_inertia_kgm2 = Eigen::Vector3d(1e-3 * rod, rod, rod);
  mb.beta_min_rad = g.beta_min_rad;
  mb.beta_max_rad = g.beta_max_rad;
  mb.wheel_radius_m = r.wheel_radius_m;
  mb.wheel_mass_kg = r.wheel_mass_kg;
  const double disc = r.wheel_mass_kg * r.wheel_radius_m * r.wheel_radius_m;
  mb.wheel_inertia_kgm2 = Eigen::Vector3d(0.25 * disc, 0.25 * disc, 0.5 * disc);  // axle = z
  mb.wheel_friction = r.wheel_friction;
  return mb;
}

robot::GearMotorParams motor_params(const robot::GearMotor& m) {
  robot::GearMotorParams p;
  p.gear_ratio = m.gear_ratio;
  p.gearbox_efficiency = m.gearbox_efficiency;
  p.torque_constant_Nm_per_A = m.torque_constant_Nm_per_A;
  p.no_load_current_A = m.no_load_current_A;
  p.stall_torque_Nm = m.stall_torque_Nm;
  p.no_load_speed_rad_s = m.no_load_speed_rad_s;
  p.max_continuous_torque_Nm = m.max_continuous_torque_Nm;
  return p;
}

// The wheel motors, and the rescue winch: its motor, string geometry and string.
void actuators(const robot::RobotParams& r, Assets& a) {
  a.wheel_motor = motor_params(r.wheel_motor);
  a.winch.motor = motor_params(r.rescue_motor);
  a.winch.geometry.anchor_from_pivot_m = r.anchor_from_pivot_m;
  a.winch.geometry.anchor_dorsal_offset_m = r.anchor_dorsal_offset_m;
  a.winch.geometry.spool_u_m = r.spool_axial_from_pivot_m;
  a.winch.geometry.spool_w_m = r.spool_radial_from_pivot_m;
  a.winch.geometry.spool_radius_m = r.spool_radius_m;
  a.winch.string_stiffness_N_per_m = r.string_stiffness_N_per_m;
  a.winch.string_damping_N_s_per_m = r.string_damping_N_s_per_m;
}

// The drag law fitted through the robot's two points, the flow (its fitted speed unless the
// scenario gives one; the resolved scenario records the speed used), and gravity.
void flow_and_gravity(Assets& a) {
  const config::Scenario& s = a.scenario;
  const robot::RobotParams& r = s.robot;
  a.drag = robot::fit_drag_through_two_points(r.drag_speed1_mps, r.drag_force1_N, r.drag_speed2_mps,
                                              r.drag_force2_N);
  const double flow_speed = s.flow.speed_fitted ? a.drag.flow_speed_mps : s.flow.speed_mps;
  a.flow_velocity_mps = s.flow.direction == config::FlowDirection::against ? -flow_speed : flow_speed;
  a.scenario.flow.speed_mps = flow_speed;
  a.gravity_W = Eigen::Vector3d(0.0, -kGravity_mps2, 0.0);
}

}  // namespace

ArmMass arm_mass(const robot::RobotParams& r, const physics::MultibodySpec& mb, const physics::ArmSpec& arm,
                 double beta_rad) {
  const Eigen::Vector3d u(0.0, std::cos(arm.mu_rad), std::sin(arm.mu_rad));
  const Eigen::Vector3d along(-std::cos(beta_rad), 0.0, 0.0);
  const Eigen::Vector3d dir = along + std::sin(beta_rad) * u;  // unit arm direction
  Eigen::Matrix3d R_arm;  // principal axes: along the arm, radial-ish, tangential
  R_arm.col(0) = dir;
  R_arm.col(2) = Eigen::Vector3d::UnitX().cross(u);
  R_arm.col(1) = R_arm.col(2).cross(R_arm.col(0));
  ArmMass m;
  m.arm = robot::make_component(r.arm_mass_kg, mb.arm_inertia_kgm2.asDiagonal().toDenseMatrix(), R_arm,
                                arm.pivot_B + r.arm_com_from_pivot_m * dir);
  m.wheel_centre_B = arm.pivot_B + r.arm_length_m * dir;
  Eigen::Matrix3d R_wheel;
  R_wheel.col(2) = Eigen::Vector3d::UnitX().cross(u);
  R_wheel.col(0) = Eigen::Vector3d::UnitX();
  R_wheel.col(1) = R_wheel.col(2).cross(R_wheel.col(0));
  m.wheel = robot::make_component(r.wheel_mass_kg, mb.wheel_inertia_kgm2.asDiagonal().toDenseMatrix(), R_wheel,
                                  m.wheel_centre_B);
  return m;
}

namespace {

// The paper's rigid-body model at the settled stance: whole-robot mass and inertia (eq. 14),
// contact ring, normal forces (eq. 4 for the upper arm, eq. 5 for the lower ones). The model is the
// paper's for a straight pipe; it is built for the start, with the inclination of the route's axis
// there.
control::RigidBodyModelParams rigid_body_model(const Assets& a, const std::vector<robot::MassComponent>& hull) {
  const robot::RobotParams& r = a.scenario.robot;
  const physics::MultibodySpec& mb = a.multibody;
  const Eigen::Vector3d axis0_W = a.route.frame_at(a.scenario.start.axial_position_m).linear().col(0);
  const double alpha = std::asin(std::clamp(axis0_W.y(), -1.0, 1.0));
  std::vector<robot::MassComponent> parts = hull;
  double contact_radius_sum = 0.0, contact_x_sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const ArmMass m = arm_mass(r, mb, mb.arms[i], a.stance.beta_rad[i]);
    parts.push_back(m.arm);
    parts.push_back(m.wheel);
    const Eigen::Vector3d& wc = m.wheel_centre_B;
    contact_radius_sum += std::hypot(wc.y(), wc.z()) + r.wheel_radius_m;
    contact_x_sum += wc.x();
  }
  const robot::MassProperties whole = robot::combine(parts);
  control::RigidBodyModelParams m;
  m.mass_kg = whole.mass_kg;
  m.inertia_G_kgm2 = whole.inertia_about_com_kgm2;
  m.wheel_radius_m = r.wheel_radius_m;
  m.contact_radius_m = contact_radius_sum / 3.0;
  m.contact_axial_offset_m = contact_x_sum / 3.0 - whole.com_B.x();
  const double radial_load_N = whole.mass_kg * kGravity_mps2 * std::cos(alpha);
  const double upper = robot::normal_force_N(a.spring, a.stance.beta_rad[0],
                                             r.arm_mass_kg * kGravity_mps2 * std::cos(alpha));
  m.normal_force_N = {upper, upper + radial_load_N, upper + radial_load_N};
  m.gravity_P_mps2 = Eigen::Vector3d(-kGravity_mps2 * std::sin(alpha), -kGravity_mps2 * std::cos(alpha), 0.0);
  m.drag_coeff_N_s2_per_m2 = a.drag.coeff_N_s2_per_m2;
  m.flow_velocity_mps = a.flow_velocity_mps;
  return m;
}

// The stabilizer's Bryson tolerances and its hard torque limit (the wheel motor's stall torque).
void stabilizer_tuning(const config::Scenario& s, Assets& a) {
  a.tuning.max_angle_rad = s.controller.max_angle_rad;
  a.tuning.max_rate_rad_s = s.controller.max_rate_rad_s;
  a.tuning.max_speed_error_mps = s.controller.max_speed_error_mps;
  a.tuning.max_speed_error_integral_m = s.controller.max_speed_error_integral_m;
  a.tuning.max_torque_Nm = s.controller.max_torque_Nm;
  a.torque_limit_Nm = s.robot.wheel_motor.stall_torque_Nm;
}

// Self-rescue. Every parameter is the machine's default except the mode and the reach model, which
// is this robot's geometry (the defaults are the 14 in module's same numbers); the string tension
// the winch holds; the clearance scene of the deposits and obstacles in the world frame.
void self_rescue_assets(const config::Scenario& s, Assets& a) {
  const robot::RobotParams& r = s.robot;
  a.rescue.mode = s.rescue.mode;
  a.rescue.arm.pivot_radius_m = a.arm_module.pivot_radius_m;
  a.rescue.arm.arm_length_m = r.arm_length_m;
  a.rescue.arm.wheel_radius_m = r.wheel_radius_m;
  a.rescue.arm.beta_min_rad = a.stance_geometry.beta_min_rad;
  a.rescue.arm.beta_max_rad = a.stance_geometry.beta_max_rad;
  a.rescue.two_wheel_balance = s.rescue.two_wheel_balance;
  // The reactive current trigger: the winding current at the gearhead's continuous torque rating,
  // driving at standstill (the speed has dropped when the rule applies), i.e.
  // I = tau_cont / (N eta k_t) + I0. Above it the motor works beyond what it may hold for long,
  // which a strike on an obstacle does and normal driving should not (Fig. 6's largest torque is
  // 2/3 of the rating in the robot file); the figures are in docs/controllers.md section 5.
  a.rescue.current_threshold_A = robot::winding_current_A(a.wheel_motor, a.wheel_motor.max_continuous_torque_Nm, 0.0);
  control::validate(a.rescue);
  // The largest tension the winch holds: the rescue motor's output stall torque on the spool.
  a.string_tension_limit_N = a.winch.motor.stall_torque_Nm / a.winch.geometry.spool_radius_m;
  clearance::ClearanceSceneInputs scene;
  for (const PlacedSediment& d : a.sediment) scene.deposits.push_back({d.octree, d.X_WD});
  for (const PlacedObstacle& o : a.obstacles) scene.obstacle_meshes_W.push_back(o.mesh_W);
  a.clearance = std::make_shared<const clearance::ClearanceScene>(scene);
}

// build_assets, its errors naming keys as the checks name them (canonically, in SI).
Assets assemble(const config::Scenario& s) {
  Assets a = routed(s);
  // On the meshed wall the wheels meet flat facets that lie inside the true circle by up to the
  // chord sag; the stance and the initial pose use the facets' inscribed radius, so that no wheel
  // starts inside the wall (a start-up penetration makes a large first-tick impulse). On the
  // analytic wall they meet the true circle, so the stance and the pose use the true radius (the
  // hull, far from the wall, keeps the mesh).
  const double R_start = a.route.radius_at(s.start.axial_position_m);
  const double R = s.pipe.wall_model == config::WallModel::analytic
                       ? R_start
                       : R_start - network::chord_sag_m(R_start, s.pipe.segments_around);
  build_wall(s, a);
  // Arm module and settled stance.
  a.arm_module = choose_module(s, R);
  a.stance_geometry = stance_geometry(s.robot, a.arm_module, R);
  a.stance = v_stance(a.stance_geometry);
  check(a.stance.feasible, "chosen module has a stance");
  a.spring = {s.robot.spring_stiffness_N_per_m, s.robot.spring_t_m, s.robot.spring_a_m};
  const std::vector<robot::MassComponent> hull = hull_components(s);
  a.multibody = multibody_spec(s, robot::combine(hull), a.stance_geometry);
  actuators(s.robot, a);
  flow_and_gravity(a);
  a.model = rigid_body_model(a, hull);
  stabilizer_tuning(s, a);
  self_rescue_assets(s, a);
  a.spec = derive_run_spec(a);
  return a;
}

}  // namespace

Assets build_assets(const config::Scenario& s) {
  // The controller stack (stabilizer eq. 6-23, V stance, rescue machine) is derived for the paper's
  // ring; another topology runs in the passive drive only (passive_drive.hpp).
  if (!s.robot.topology.is_paper())
    throw InputError(s.source_file, "robot.topology",
                     "arms_per_ring " + std::to_string(s.robot.topology.arms_per_ring) + ", rings " +
                         std::to_string(s.robot.topology.rings) +
                         ": the controller stack runs only the paper's topology (arms_per_ring 3, rings 1): its "
                         "stabilizer (eq. 6-23), V stance and rescue machine are derived for one ring of three arms "
                         "at 120 deg. Other topologies run without them in build/benches/topology_drive "
                         "(docs/design-study.md, \"Topologies\")");
  // The checks here (the network's, the obstacles', the deposits', this file's) name a value by its
  // canonical key; the file may spell it otherwise (height_mm, radius_D, branch_segments[0]).
  try {
    return assemble(s);
  } catch (const InputError& e) {
    throw s.key_spellings.as_given(e);
  }
}

}  // namespace inpipe::sim
