// The folded outer diameter by the statics and in the simulation (folded.hpp).
#include "inpipe/sim/folded.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/robot/spring.hpp"
#include "inpipe/robot/winch.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe::sim {

namespace {
double reach_at(const StanceGeometry& g, double beta_rad) {
  return g.pivot_radius_m + g.arm_length_m * std::sin(beta_rad) + g.wheel_radius_m;
}
}  // namespace

FoldedStatics folded_statics(const Assets& a, int samples) {
  const StanceGeometry& g = a.stance_geometry;
  FoldedStatics out;
  out.tension_limit_N = a.string_tension_limit_N;
  out.worst_margin = std::numeric_limits<double>::infinity();
  out.fold_beta_rad = g.beta_min_rad;
  out.reaches_fold_stop = true;
  for (int k = 0; k < samples; ++k) {
    // From the raised stop down to the fold stop, the way the string folds the arm.
    const double beta = g.beta_max_rad + (g.beta_min_rad - g.beta_max_rad) * k / (samples - 1);
    const double capacity_Nm = out.tension_limit_N * robot::string_moment_arm_m(a.winch.geometry, beta);
    const double spring_Nm = robot::spring_moment_Nm(a.spring, beta);
    const double margin = spring_Nm > 0.0 ? capacity_Nm / spring_Nm : std::numeric_limits<double>::infinity();
    if (margin < out.worst_margin) {
      out.worst_margin = margin;
      out.worst_margin_beta_rad = beta;
    }
    if (out.reaches_fold_stop && !(margin > 1.0)) {
      out.reaches_fold_stop = false;
      out.fold_beta_rad = beta;
    }
  }
  out.reach_m = reach_at(g, out.fold_beta_rad);
  out.outer_diameter_m = 2.0 * out.reach_m;
  out.raised_outer_diameter_m = 2.0 * reach_at(g, g.beta_max_rad);
  return out;
}

double fold_tension_N(const Assets& a, int samples) {
  const StanceGeometry& g = a.stance_geometry;
  double need_N = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double beta = g.beta_max_rad + (g.beta_min_rad - g.beta_max_rad) * k / (samples - 1);
    const double arm_m = robot::string_moment_arm_m(a.winch.geometry, beta);
    if (arm_m > 0.0) need_N = std::max(need_N, robot::spring_moment_Nm(a.spring, beta) / arm_m);
  }
  return std::min(2.0 * need_N, a.string_tension_limit_N);
}

FoldedMeasurement measure_folded(const config::Scenario& scenario, double hold_s) {
  // The robot's assets in its own pipe: its arm module, multibody, winch, spring and controllers.
  const Assets own = build_assets(scenario);
  // A wide straight pipe (22 in, the largest bore the network allows) with nothing in it.
  config::Scenario wide = scenario;
  wide.network.reset();
  wide.network_file.clear();
  wide.route = {};
  wide.sediment.clear();
  wide.obstacles.clear();
  wide.pipe.inner_diameter_m = 22.0 * 0.0254;
  wide.pipe.length_m = 2.0;
  wide.pipe.inclination_rad = 0.0;
  // The wide pipe's own assets are built with the default robot, whose modules span it; the robot
  // under test replaces every part of them the run reads (below).
  wide.robot = config::default_scenario().robot;
  wide.arm_module = "auto";
  wide.start = config::StartConfig{};
  wide.start.axial_position_m = 0.8;
  wide.start.clamped = true;
  wide.start.settle_s = hold_s;  // never drives
  wide.goal.distance_m = 0.5;
  wide.goal.timeout_s = hold_s;
  wide.monitor.lost_contact_s = 10.0 * hold_s;
  wide.rescue = config::RescueConfig{};
  wide.insertion = config::InsertionConfig{};
  wide.controller.phase_machine = false;
  Assets a = build_assets(wide);
  const double R = a.stance_geometry.pipe_radius_m;
  // The robot of `scenario` in it, its body on the pipe's axis and clamped there.
  a.arm_module = own.arm_module;
  a.stance_geometry = own.stance_geometry;
  a.stance_geometry.pipe_radius_m = R;
  a.stance = own.stance;
  a.stance.sag_m = 0.0;
  a.multibody = own.multibody;
  a.multibody.fixed_base = true;
  a.spring = own.spring;
  a.wheel_motor = own.wheel_motor;
  a.winch = own.winch;
  a.model = own.model;
  a.tuning = own.tuning;
  a.torque_limit_Nm = own.torque_limit_Nm;
  a.rescue = own.rescue;
  a.string_tension_limit_N = own.string_tension_limit_N;
  a.scenario.robot = scenario.robot;
  a.spec = derive_run_spec(a);
  const double raised_reach_m =
      a.stance_geometry.pivot_radius_m + a.stance_geometry.arm_length_m * std::sin(a.stance_geometry.beta_max_rad) +
      a.stance_geometry.wheel_radius_m;
  if (!(raised_reach_m < R))
    throw InputError(scenario.source_file, "robot.arm_module",
                     "measure_folded: arm module '" + own.arm_module.name + "' reaches " +
                         std::to_string(raised_reach_m * 1e3) + " mm on its raised stop, not inside the " +
                         std::to_string(R * 1e3) + " mm radius of the wide pipe");
  // Every string pulled to the fold stop, the wheels unpowered, from tick 0.
  RunHooks hooks;
  const double tension_N = fold_tension_N(a);
  hooks.before_actuation = [tension_N](std::int64_t, RunControls& c) {
    c.winch_tension_N.fill(tension_N);
    c.wheel_torque_Nm.fill(0.0);
  };
  bool touched = false;
  hooks.after_step = [&touched](std::int64_t, const physics::PhysicsWorld& w) {
    for (const physics::WheelContact& c : w.read_wheel_contacts()) touched = touched || c.points > 0;
  };
  const RunResult r = run(a, hooks);
  FoldedMeasurement out;
  out.any_wheel_contact = touched;
  const physics::RobotState& x = r.final_state;
  const Eigen::Vector3d origin = x.X_WB.translation();
  const Eigen::Vector3d axis = x.X_WB.linear().col(0);
  for (int i = 0; i < 3; ++i) {
    out.beta_rad[i] = x.beta_rad[i];
    const Eigen::Vector3d d = x.wheel_centre_W[i] - origin;
    out.reach_m[i] = (d - d.dot(axis) * axis).norm() + a.stance_geometry.wheel_radius_m;
    out.reach_m_max = std::max(out.reach_m_max, out.reach_m[i]);
    if (!r.trajectory.empty()) out.string_tension_N[i] = r.trajectory.back().string_tension_N[i];
  }
  out.outer_diameter_m = 2.0 * out.reach_m_max;
  return out;
}

}  // namespace inpipe::sim
