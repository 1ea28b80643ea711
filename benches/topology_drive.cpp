// The passive drive (sim/passive_drive.hpp) of a robot of any topology through a scenario's network,
// at a list of start rolls: no stabilizer, no phase machine, no rescue. One line per roll.
//   topology_drive [--earlier] SCENARIO.yaml ROBOT.yaml [ROLL_DEG ...]   (default rolls -60 to 60 every 15 deg)
// --earlier: the earlier contact path (meshed wall, Coulomb wheel friction, Bullet's solver at 30
// iterations) instead of the scenario's, as physics-findings' earlier-path rows use it.
// The scenario gives the network, start, goal, flow, contact and monitor limits; the robot file
// replaces its robot and may carry a topology: block (robots/designed/two_ring_*.yaml).
// docs/design-study.md, "Topologies", has what it measured and the commands.
// Bad input (a file that does not load, a roll that is not a number) exits 2.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/passive_drive.hpp"

namespace {

constexpr const char* kUsage = "usage: topology_drive [--earlier] SCENARIO.yaml ROBOT.yaml [ROLL_DEG ...]\n";

int drive_main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s", kUsage);
    return 0;
  }
  const bool earlier = argc > 1 && std::string(argv[1]) == "--earlier";
  if (earlier) {
    --argc;
    ++argv;
  }
  if (argc < 3) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  std::vector<double> rolls_deg;
  for (int i = 3; i < argc; ++i) {
    char* end = nullptr;
    const double v = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !(v >= -180.0 && v <= 180.0)) {
      std::fprintf(stderr, "topology_drive: a roll must be a number of degrees in [-180, 180], got '%s'\n", argv[i]);
      return 2;
    }
    rolls_deg.push_back(v);
  }
  if (rolls_deg.empty())
    for (int r = -60; r <= 60; r += 15) rolls_deg.push_back(r);
  inpipe::config::Scenario sc = inpipe::config::load_scenario_file(argv[1]);
  sc.robot = inpipe::config::load_robot_file(argv[2]);
  if (earlier) {
    sc.pipe.wall_model = inpipe::config::WallModel::mesh;
    sc.pipe.wheel_lateral = inpipe::physics::WheelLateralModel{inpipe::physics::WheelLateral::coulomb};
    sc.sim.contact_solver = inpipe::config::ContactSolver::bullet;
    sc.sim.solver_iterations = 30;
  }
  const inpipe::sim::Assets a = inpipe::sim::build_passive_assets(sc);
  const inpipe::robot::Topology& t = a.scenario.robot.topology;
  std::printf("robot | arms per ring x rings | roll (deg) | outcome | s end (m) | driven (m) | max |pitch|,|yaw| "
              "while driving (deg) | fewest wheels on the wall | detail\n");
  for (const double roll : rolls_deg) {
    const inpipe::sim::PassiveDriveResult r = inpipe::sim::passive_drive(a, roll * M_PI / 180.0);
    std::printf("%s | %d x %d | %s | %s | %.3f | %.3f | %.2f | %d of %d | %s\n", sc.robot.name.c_str(),
                t.arms_per_ring, t.rings, inpipe::message_number(roll).c_str(),
                inpipe::sim::to_string(r.outcome).c_str(), r.s_end_m, r.distance_m, r.max_tilt_deg,
                r.min_wheels_on_wall, r.arms, r.detail.c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return drive_main(argc, argv);
  } catch (const inpipe::InputError& e) {
    std::fprintf(stderr, "topology_drive: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "topology_drive: internal error: %s\n", e.what());
    return 1;
  }
}
