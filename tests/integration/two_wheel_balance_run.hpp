// The two-wheel balancing run of docs/physics-findings.md section 9 ("Balancing on two wheels"),
// shared by tests/integration/test_rescue_loop.cpp (TwoWheelBalanceLoop.*, RescueCompliance.*) and
// benches/remeasure/balance_sweep.cpp: the drive scenario (the default 14 in straight, the
// stabilizer at a set speed, an optional flow and obstacle) and the run hook that folds arm 1 (the
// upper arm) onto its fold stop and, from the tick wheel 1 leaves the wall, drives wheels 2 and 3
// with the two-wheel balancer (control/two_wheel_balance.hpp; designed on
// sim::two_wheel_balance_params at that arm angle, the scenario's IMU noise on its inputs) and
// wheel 1 with 0 N m. After the hold the string is released; 0.1 s after wheel 1 is back on the wall
// the stabilizer takes over again. Header-only: the test and the bench each compile it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/control/two_wheel_balance.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "inpipe/sim/two_wheel.hpp"

namespace inpipe {
namespace balance_run {

constexpr double kTensionOn_s = 5.0;  // 4 s after the drive starts: at s = 0.69 m, speed settled
constexpr double kHold_s = 3.0;       // the timed lift's default hold

struct Drive {
  double speed_mps = 0.05;
  bool still_water = false;        // flow speed 0 instead of the drag fit's
  double flow_mps = std::nan("");  // else this flow speed (against the robot), when set
  std::string obstacle;            // an inline obstacles entry, or none
  double distance_m = 1.0;
};

// scenario_dir: the repository's benches/scenarios (the robot and pipe files are relative to it).
inline config::Scenario drive_scenario(const Drive& d, const std::string& scenario_dir) {
  std::ostringstream y;
  y << "name: rescue_compliance\n"
       "robot: {file: ../../robots/smartcrawler.yaml, arm_module: auto}\n"
       "network: {file: ../../pipes/straight_14in.yaml}\n";
  if (!d.obstacle.empty()) y << "obstacles:\n  - " << d.obstacle << "\n";
  if (d.still_water) y << "flow: {speed_mps: 0}\n";
  else if (!std::isnan(d.flow_mps)) y << "flow: {speed_mps: " << d.flow_mps << "}\n";
  y << "goal: {distance_m: " << d.distance_m << ", speed_mps: " << d.speed_mps
    << ", acceleration_mps2: 0.2, timeout_s: 40}\n"
       "start: {axial_position_m: 0.5, settle_s: 1}\n"
       "sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}\n";
  config::Scenario sc = config::load_scenario_text(y.str(), "rescue_compliance.yaml", scenario_dir);
  sc.rescue.mode = config::RescueMode::off;
  return sc;
}

// The lift: from kTensionOn_s for hold_s, or (from_s_m set) while the body's arc length is in
// [from_s_m, to_s_m).
struct Lift {
  double from_s_m = std::nan(""), to_s_m = std::nan("");
  double hold_s = kHold_s;
  double lost_contact_s = 10.0;  // the monitor's limit on wheel 1 off the wall (off on purpose)
  double handback_after_contact_s = 0.1;  // the stabilizer takes over this long after wheel 1 is back
};

struct BalanceRun {
  struct {
    sim::Assets assets;
    sim::RunResult result;
  } loop;
  double t_off_s = std::nan("");      // wheel 1 left the wall
  double longest_off_s = 0.0;         // longest stretch with wheel 1 off the wall
  double t_handback_s = std::nan("");
  double tilt_min_rad = 1e9, tilt_max_rad = -1e9, heading_max_rad = 0.0;  // settled: 1 s after engaging .. release
  double speed_sum_mps = 0.0;
  int settled_ticks = 0;
  double trim_tilt_rad = 0.0;
  // Diagnostics (the bench prints them; no test asserts on them).
  double roll_max_rad = 0.0;           // settled, |Euler roll|
  double gap_sum_m = 0.0;              // settled: wheel 1's radial gap to the round wall, summed
  double gap_min_m = 1e9;              // settled
  double speed_max_mps = -1e9;         // while engaged (the catch after lift-off)
  double t_release_s = std::nan("");   // the string released (last holding tick + 1)
  double t_land_s = std::nan("");      // wheel 1's first touch after the release
  int touch_ticks = 0;                 // settled ticks with wheel 1 touching (the wall or a step)
  double sag_before_sum_m = 0.0;       // the body centre's distance below the pipe axis, 2 s before the pull
  int before_ticks = 0;
  double sag_sum_m = 0.0;              // ... settled
  double lower_beta_sum_rad = 0.0;     // settled, arms 2 and 3 averaged
  double lower_normal_sum_N = 0.0, lower_friction_sum_N = 0.0;  // settled, per lower wheel
  double lower_torque_sum_Nm = 0.0;    // settled, |balancer torque| per lower wheel
};

// adjust, when set, edits the scenario before the assets are built (the bench's earlier contact).
inline BalanceRun run_balancing(bool balance, const std::string& scenario_dir, std::uint64_t seed = 1,
                                Drive d = Drive{}, Lift lift = Lift{},
                                const std::function<void(config::Scenario&)>& adjust = {}) {
  if (std::isnan(d.flow_mps)) d.still_water = true;
  config::Scenario sc = drive_scenario(d, scenario_dir);
  sc.monitor.lost_contact_s = lift.lost_contact_s;
  sc.sim.seed = seed;
  if (adjust) adjust(sc);
  BalanceRun br{{sim::build_assets(sc), {}}};
  const sim::Assets& a = br.loop.assets;
  const double dt = a.dt_s;
  const double beta_up = a.multibody.beta_min_rad;
  control::TwoWheelBalancer balancer(sim::two_wheel_balance_params(a, beta_up), dt, d.speed_mps, a.torque_limit_Nm);
  br.trim_tilt_rad = balancer.trim().tilt_rad;
  Rng noise(derive_seed(seed, 100));
  physics::RobotState x;
  bool have = false, contact1 = true, engaged = false, was_holding = false;
  double t_engaged = std::nan(""), contact_since = 0.0, off_since = 0.0;
  std::array<physics::WheelContact, 3> contacts{};
  // The body centre's distance below the pipe axis (along gravity).
  auto sag_m = [&a](const physics::RobotState& s) {
    const Eigen::Vector3d p = s.X_WB.translation();
    const Eigen::Isometry3d X_WP = a.route.frame_at(a.route.nearest_s(p));
    return (p - X_WP.translation()).dot(a.gravity_W.normalized());
  };
  sim::RunHooks hooks;
  hooks.after_step = [&](std::int64_t tick, const physics::PhysicsWorld& w) {
    x = w.read_state();
    have = true;
    const double t = static_cast<double>(tick + 1) * dt;
    contacts = w.read_wheel_contacts();
    const bool c = contacts[0].in_contact();
    if (t >= kTensionOn_s - 2.0 && t < kTensionOn_s) br.sag_before_sum_m += sag_m(x), ++br.before_ticks;
    if (!c && contact1) off_since = t;
    if (c && !contact1) contact_since = t;
    if (!c) br.longest_off_s = std::max(br.longest_off_s, t - off_since);
    if (!c && std::isnan(br.t_off_s) && t > kTensionOn_s) br.t_off_s = t;
    if (c && !std::isnan(br.t_release_s) && std::isnan(br.t_land_s)) br.t_land_s = t;
    contact1 = c;
  };
  hooks.before_actuation = [&](std::int64_t tick, sim::RunControls& c) {
    const double t = static_cast<double>(tick) * dt;
    bool holding = t >= kTensionOn_s && t < kTensionOn_s + lift.hold_s;
    if (!std::isnan(lift.from_s_m)) {
      const double s_m = have ? a.route.nearest_s(x.X_WB.translation()) : 0.0;
      holding = lift.from_s_m <= s_m && s_m < lift.to_s_m;
    }
    if (was_holding && !holding && std::isnan(br.t_release_s)) br.t_release_s = t;
    was_holding = holding;
    c.winch_target_beta_rad[0] = holding ? beta_up : std::numeric_limits<double>::quiet_NaN();
    if (balance && holding && !contact1 && !engaged && std::isnan(t_engaged)) {
      engaged = true;
      t_engaged = t;
    }
    if (engaged && !holding && contact1 && t - contact_since >= lift.handback_after_contact_s) {
      engaged = false;
      br.t_handback_s = t;
    }
    c.wheel_torque_Nm.fill(std::numeric_limits<double>::quiet_NaN());
    if (!engaged || !have) return;
    const Eigen::Isometry3d X_WP = a.route.frame_at(a.route.nearest_s(x.X_WB.translation()));
    const Euler123 e = euler123_from_rotation(X_WP.linear().transpose() * x.X_WB.linear());
    const Eigen::Vector3d rates = euler123_rate_matrix(e).inverse() * (x.X_WB.linear().transpose() * x.w_WB_W);
    const double v = x.v_WB_W.dot(X_WP.linear().col(0));
    control::TwoWheelObservation o;
    o.tilt_rad = e.yaw_rad + noise.normal(0.0, a.scenario.sensors.imu_angle_noise_rad);
    o.tilt_rate_rad_s = rates.z() + noise.normal(0.0, a.scenario.sensors.imu_rate_noise_rad_s);
    o.heading_rad = e.pitch_rad + noise.normal(0.0, a.scenario.sensors.imu_angle_noise_rad);
    o.heading_rate_rad_s = rates.y() + noise.normal(0.0, a.scenario.sensors.imu_rate_noise_rad_s);
    o.forward_speed_mps = v + noise.normal(0.0, a.scenario.sensors.speed_noise_mps);
    const Eigen::Vector3d tau = balancer.torques(o);
    c.wheel_torque_Nm = {tau(0), tau(1), tau(2)};
    br.speed_max_mps = std::max(br.speed_max_mps, v);
    // Wheel 1's gap: the round wall's radius less the wheel centre's distance from the pipe axis
    // and the wheel radius (a step or the wall's facets are not in it).
    const Eigen::Vector3d off_axis = X_WP.linear().transpose() * (x.wheel_centre_W[0] - X_WP.translation());
    const double gap_m = a.stance_geometry.pipe_radius_m - std::hypot(off_axis.y(), off_axis.z()) -
                         a.stance_geometry.wheel_radius_m;
    if (holding && t >= t_engaged + 1.0) {
      br.gap_min_m = std::min(br.gap_min_m, gap_m);
      if (contact1) ++br.touch_ticks;
      br.tilt_min_rad = std::min(br.tilt_min_rad, e.yaw_rad);
      br.tilt_max_rad = std::max(br.tilt_max_rad, e.yaw_rad);
      br.heading_max_rad = std::max(br.heading_max_rad, std::abs(e.pitch_rad));
      br.roll_max_rad = std::max(br.roll_max_rad, std::abs(e.roll_rad));
      br.speed_sum_mps += v;
      br.gap_sum_m += gap_m;
      br.sag_sum_m += sag_m(x);
      br.lower_beta_sum_rad += 0.5 * (x.beta_rad[1] + x.beta_rad[2]);
      br.lower_normal_sum_N += 0.5 * (contacts[1].normal_force_N + contacts[2].normal_force_N);
      br.lower_friction_sum_N += 0.5 * (contacts[1].friction_force_N + contacts[2].friction_force_N);
      br.lower_torque_sum_Nm += 0.5 * (std::abs(tau(1)) + std::abs(tau(2)));
      ++br.settled_ticks;
    }
  };
  br.loop.result = sim::run(a, hooks);
  return br;
}

}  // namespace balance_run
}  // namespace inpipe
