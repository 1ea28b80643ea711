// contact_probe: runs a scenario in the full loop and prints, for every tick whose body arc length
// lies in [S_FROM, S_TO], each manifold point between the robot and the wall: collider, wall chunk,
// triangle, where on the wall (arc length of the nearest centreline point, angle around the pipe
// from the floor toward +z_P, distance from the axis), the normal's axial / radial / around
// components in the route frame there, the signed distance and the normal and friction forces
// (impulse / dt); and the arm angles with their joint-limit impulses. A diagnostic, not a test.
//
//   contact_probe SCENARIO.yaml S_FROM S_TO [--every N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

using namespace inpipe;

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", "usage: contact_probe SCENARIO.yaml S_FROM S_TO [--every N]");
    return 0;
  }
  if (argc < 4) {
    std::cerr << "usage: contact_probe SCENARIO.yaml S_FROM S_TO [--every N]\n";
    return 2;
  }
  try {
    const config::Scenario sc = config::load_scenario_file(argv[1]);
    const double s_from = std::atof(argv[2]), s_to = std::atof(argv[3]);
    int every = 1;
    for (int k = 4; k + 1 < argc; ++k)
      if (std::string(argv[k]) == "--every") every = std::max(1, std::atoi(argv[k + 1]));
    const sim::Assets a = sim::build_assets(sc);
    double s_hint = sc.start.axial_position_m;
    const double dt = a.dt_s;
    const double deg = 180.0 / M_PI;
    sim::RunHooks hooks;
    hooks.after_step = [&](std::int64_t tick, const physics::PhysicsWorld& w) {
      const physics::RobotState x = w.read_state();
      const double s = a.route.nearest_s(x.X_WB.translation(), s_hint, 1.0);
      s_hint = s;
      if (s < s_from || s > s_to || tick % every != 0) return;
      const Eigen::Isometry3d X_WP = a.route.frame_at(s);
      const Eigen::Matrix3d R_PB = X_WP.linear().transpose() * x.X_WB.linear();
      const Euler123 e = euler123_from_rotation(R_PB);
      const Eigen::Vector3d o_P = X_WP.inverse() * x.X_WB.translation();
      const auto lim = w.read_arm_limit_impulses();
      std::printf("tick %lld t %.3f s %.4f roll %.2f pitch %.2f yaw %.2f off_y %.1f off_z %.1f mm | beta %.2f %.2f %.2f deg"
                  " | limit %.4f %.4f %.4f N m s | wheel rate %.2f %.2f %.2f\n",
                  static_cast<long long>(tick), (tick + 1) * dt, s, e.roll_rad * deg, e.pitch_rad * deg,
                  e.yaw_rad * deg, o_P.y() * 1e3, o_P.z() * 1e3, x.beta_rad[0] * deg, x.beta_rad[1] * deg,
                  x.beta_rad[2] * deg, lim[0], lim[1], lim[2], x.wheel_rate_rad_s[0], x.wheel_rate_rad_s[1],
                  x.wheel_rate_rad_s[2]);
      for (const physics::ContactPoint& c : w.read_contact_points()) {
        const double sc_m = a.route.nearest_s(c.point_on_wall_W, s, 1.0);
        const Eigen::Isometry3d X = a.route.frame_at(sc_m);
        const Eigen::Vector3d p = X.inverse() * c.point_on_wall_W;
        const Eigen::Vector3d n = X.linear().transpose() * c.normal_W;
        const double r = std::hypot(p.y(), p.z());
        const Eigen::Vector3d radial_out(0.0, p.y() / r, p.z() / r);
        const Eigen::Vector3d around(0.0, -radial_out.z(), radial_out.y());
        // Angle from the floor (-y_P) toward +z_P.
        const double ang = std::atan2(p.z(), -p.y()) * deg;
        std::printf("   %s chunk %d tri %5d at s %.4f ang %7.2f r %.4f | n ax %+.3f in %+.3f around %+.3f | d %+.5f"
                    " | N %8.2f F %7.2f\n",
                    c.collider < 0 ? "hull  " : ("wheel" + std::to_string(c.collider + 1)).c_str(), c.chunk,
                    c.triangle, sc_m, ang, r, n.x(), -n.dot(radial_out), n.dot(around), c.distance_m,
                    c.normal_impulse_Ns / dt, c.lateral_impulse_Ns / dt);
      }
    };
    const sim::RunResult r = sim::run(a, hooks);
    std::printf("outcome %s (%s) after %.3f m\n", sim::to_string(r.outcome).c_str(), r.outcome_detail.c_str(),
                r.distance_m);
  } catch (const InputError& e) {
    std::cerr << "contact_probe: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
