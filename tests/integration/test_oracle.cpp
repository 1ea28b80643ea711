// The paper's rigid-body model (eq. 6-23) as an independent oracle for the Bullet robot: the same
// stabilizer, the same small initial deviation, at standstill; the two closed-loop responses are
// compared sample by sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inpipe/config/load.hpp"
#include "inpipe/control/rigid_body_model.hpp"
#include "inpipe/control/stabilizer.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

struct Response {
  std::vector<double> t_s, pitch_deg, yaw_deg;
};

Response bullet_response(double pitch0_deg, double yaw0_deg, double duration_s) {
  config::Scenario sc = config::default_scenario();
  sc.start.pitch_rad = deg2rad(pitch0_deg);
  sc.start.yaw_rad = deg2rad(yaw0_deg);
  sc.start.settle_s = duration_s + 1.0;  // stays at zero speed reference throughout
  sc.goal.timeout_s = duration_s;
  sc.sim.record_every_ticks = 1;
  sc.sensors = {};  // noise-free, as the model
  const sim::Assets a = sim::build_assets(sc);
  const sim::RunResult r = sim::run(a);
  Response out;
  for (const auto& s : r.trajectory) {
    out.t_s.push_back(s.t_s);
    out.pitch_deg.push_back(rad2deg(s.pitch_rad));
    out.yaw_deg.push_back(rad2deg(s.yaw_rad));
  }
  return out;
}

Response model_response(double pitch0_deg, double yaw0_deg, double duration_s) {
  config::Scenario sc = config::default_scenario();
  const sim::Assets a = sim::build_assets(sc);
  const double dt = a.dt_s;
  control::Stabilizer stab(a.model, dt, sc.goal.speed_mps, a.torque_limit_Nm, a.tuning);
  stab.track_speed_reference(0.0);
  control::RigidBodyState x = control::trim_state(0.0);
  x(4) = deg2rad(pitch0_deg);
  x(5) = deg2rad(yaw0_deg);
  Response out;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  for (int k = 0; k < steps; ++k) {
    out.t_s.push_back(k * dt);
    out.pitch_deg.push_back(rad2deg(x(4)));
    out.yaw_deg.push_back(rad2deg(x(5)));
    control::StabilizerObservation obs;
    obs.pitch_rad = x(4);
    obs.yaw_rad = x(5);
    obs.pitch_rate_rad_s = x(10);
    obs.yaw_rate_rad_s = x(11);
    obs.forward_speed_mps = x(6);
    x = control::simulate(a.model, x, stab.torques(obs), dt, 1);
  }
  return out;
}

// Time at which |angle| first falls below `fraction` of its initial value.
double settle_time(const std::vector<double>& t, const std::vector<double>& angle, double fraction) {
  const double limit = std::abs(angle.front()) * fraction;
  for (std::size_t k = 0; k < angle.size(); ++k)
    if (std::abs(angle[k]) < limit) return t[k];
  return INFINITY;
}

TEST(Oracle, SmallDeviationResponseMatchesThePapersModel) {
  for (const auto& [p0, y0] : {std::pair{3.0, 0.0}, std::pair{0.0, 3.0}}) {
    const double duration = 1.0;
    const Response b = bullet_response(p0, y0, duration);
    const Response m = model_response(p0, y0, duration);
    const auto& bb = p0 != 0.0 ? b.pitch_deg : b.yaw_deg;
    const auto& mm = p0 != 0.0 ? m.pitch_deg : m.yaw_deg;
    const double tb = settle_time(b.t_s, bb, 0.5), tm = settle_time(m.t_s, mm, 0.5);
    double rms = 0.0;
    const std::size_t n = std::min(bb.size(), mm.size());
    for (std::size_t k = 0; k < n; ++k) rms += (bb[k] - mm[k]) * (bb[k] - mm[k]);
    rms = std::sqrt(rms / n);
    std::printf("[figures] initial %s 3 deg: half-decay Bullet %.3f s, model %.3f s; RMS difference %.3f deg over %.1f s\n",
                p0 != 0.0 ? "pitch" : "yaw", tb, tm, rms, duration);
    // Measured: 0.074 vs 0.071 s (pitch), 0.077 vs 0.071 s (yaw); RMS 0.04 / 0.15 deg. The bounds
    // leave room for the arms' and wheels' dynamics the rigid-body model leaves out.
    EXPECT_NEAR(tb, tm, 0.25 * tm);
    EXPECT_LT(rms, 0.3);
  }
}

}  // namespace
}  // namespace inpipe
