#include "inpipe/study/margins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inpipe::study {

TrialMargins trial_margins(const sim::RunResult& run, const config::Scenario& sc) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  TrialMargins m;
  m.min_wheel_normal_N = nan;
  m.min_clearance_ahead_m = nan;
  m.max_traction_use = nan;
  const double mu = sc.robot.wheel_friction * sc.pipe.wall_friction;
  for (const sim::Sample& smp : run.trajectory) {
    if (smp.phase != "settle") {
      double friction = 0.0, normal = 0.0;
      for (int w = 0; w < 3; ++w) {
        const double f = smp.normal_force_N[w];
        if (std::isnan(m.min_wheel_normal_N) || f < m.min_wheel_normal_N) m.min_wheel_normal_N = f;
        if (f > 0.0) {
          normal += f;
          friction += std::fabs(smp.friction_force_N[w]);
        }
      }
      if (normal > 0.0 && mu > 0.0) {
        const double use = friction / (mu * normal);
        if (std::isnan(m.max_traction_use) || use > m.max_traction_use) m.max_traction_use = use;
      }
    }
    for (double d : smp.clearance_distance_m)
      if (std::isfinite(d) && (std::isnan(m.min_clearance_ahead_m) || d < m.min_clearance_ahead_m))
        m.min_clearance_ahead_m = d;
  }
  m.max_tilt_deg = std::max(run.max_abs_pitch_deg_all, run.max_abs_yaw_deg_all);
  m.max_friction_use = *std::max_element(run.max_friction_use.begin(), run.max_friction_use.end());
  m.short_of_goal_m = std::max(0.0, sc.goal.distance_m - run.distance_m);
  return m;
}

RunEnd run_end(const sim::RunResult& run) {
  if (run.trajectory.empty()) return {0.0, "settle"};
  return {run.trajectory.back().s_m, run.trajectory.back().phase};
}

std::string failure_place(double s_m, const std::string& phase, const config::Scenario& sc,
                          const network::Route* route) {
  if (phase == "settle") return "settle";
  if (route)
    for (const network::Junction& j : route->junctions())
      if (j.kind == network::SegmentKind::bend && s_m >= j.s_begin_m && s_m <= j.s_end_m) return "bend";
  if (sc.obstacles.empty()) return "no_obstacle";
  bool before_all = true;
  for (const config::ObstaclePlacement& o : sc.obstacles) {
    const double lo = o.at_s_m - kObstacleReach_m, hi = o.at_s_m + o.spec.length_m + kObstacleReach_m;
    if (s_m >= lo && s_m <= hi) return "at_obstacle";
    if (s_m > hi) before_all = false;
  }
  return before_all ? "before_obstacle" : "after_obstacle";
}

}  // namespace inpipe::study
