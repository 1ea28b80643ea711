// sense: the robot's true state relative to the route.
#include <algorithm>

#include "phases.hpp"

namespace inpipe::sim {

Sensed sense_at(const Assets& a, const physics::RobotState& x, double s_m) {
  Sensed out;
  const Eigen::Vector3d p = x.X_WB.translation();
  out.s_m = std::clamp(s_m, 0.0, a.route.length_m());
  const Eigen::Isometry3d X_WP = a.route.frame_at(out.s_m);
  out.X_WP = X_WP;
  out.offset_P = X_WP.inverse() * p;
  const Eigen::Matrix3d R_PB = X_WP.linear().transpose() * x.X_WB.linear();
  out.euler = euler123_from_rotation(R_PB);
  const Eigen::Vector3d w_B = x.X_WB.linear().transpose() * x.w_WB_W;
  out.euler_rates = euler123_rate_matrix(out.euler).inverse() * w_B;
  out.speed_mps = x.v_WB_W.dot(X_WP.linear().col(0));
  return out;
}

// Ground truth relative to the route, near the previous arc length.
void sense(const Assets& a, RunState& st) {
  st.x = st.world.read_state();
  st.truth = sense_at(a, st.x, a.route.nearest_s(st.x.X_WB.translation(), st.s_hint_m, kSearchWindow_m));
  st.s_hint_m = st.truth.s_m;
  // Settle at zero speed, then drive; the distance driven counts from the true arc length here.
  if (!st.driving && st.tick >= a.spec.clock.settle_ticks) {
    st.driving = true;
    st.s_drive_start_m = st.truth.s_m;
  }
}

}  // namespace inpipe::sim
