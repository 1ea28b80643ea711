// The passive drive (sim/passive_drive.hpp) of a robot of any topology through a scenario's network,
// at a list of start rolls: no phase machine, no rescue, no sensors; speed loops or the re-derived
// stabilizer on true attitude. One line per roll.
//   topology_drive [--earlier] [--gains KP KI | --stabilized] SCENARIO.yaml ROBOT.yaml [ROLL_DEG ... | --seeds N]
// Rolls: the listed ones (default -60 to 60 every 15 deg), or with --seeds N one roll per seed
// 1..N, uniform over the ring's period (360 deg / arms_per_ring, centred on 0) from the seed's
// initial-state stream; the last line then counts the passes with their Wilson 95 % interval.
// --earlier: the earlier contact path (meshed wall, Coulomb wheel friction, Bullet's solver at 30
// iterations) instead of the scenario's, as physics-findings' earlier-path rows use it.
// --gains KP KI: the wheels' speed loop (N m s/rad, N m/rad) instead of PassiveDriveTuning's.
// --stabilized: the stabilizer re-derived for the topology's wheels instead of the speed loops
// (PassiveDriveTuning::stabilized, control/wheel_layout.hpp).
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
#include "inpipe/core/rng.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/passive_drive.hpp"
#include "inpipe/stats/rates.hpp"

namespace {

constexpr const char* kUsage =
    "usage: topology_drive [--earlier] [--gains KP KI | --stabilized] SCENARIO.yaml ROBOT.yaml [ROLL_DEG ... | "
    "--seeds N]\n";

// A positive finite number from the command line, or exit 2 naming what it is.
bool positive_number(const char* text, const char* what, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(out > 0.0 && out < 1e6)) {
    std::fprintf(stderr, "topology_drive: %s must be a positive number, got '%s'\n", what, text);
    return false;
  }
  return true;
}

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
  inpipe::sim::PassiveDriveTuning tuning;
  if (argc > 1 && std::string(argv[1]) == "--gains") {
    if (argc < 4 || !positive_number(argv[2], "--gains KP", tuning.speed_gain_Nm_s_per_rad) ||
        !positive_number(argv[3], "--gains KI", tuning.integral_gain_Nm_per_rad))
      return 2;
    argc -= 3;
    argv += 3;
  } else if (argc > 1 && std::string(argv[1]) == "--stabilized") {
    tuning.stabilized = true;
    --argc;
    ++argv;
  }
  if (argc < 3) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  std::vector<double> rolls_deg;
  int seeds = 0;
  if (argc == 5 && std::string(argv[3]) == "--seeds") {
    char* end = nullptr;
    const long n = std::strtol(argv[4], &end, 10);
    if (end == argv[4] || *end != '\0' || n < 1 || n > 100000) {
      std::fprintf(stderr, "topology_drive: --seeds must be an integer in [1, 100000], got '%s'\n", argv[4]);
      return 2;
    }
    seeds = static_cast<int>(n);
    argc = 3;
  }
  for (int i = 3; i < argc; ++i) {
    char* end = nullptr;
    const double v = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !(v >= -180.0 && v <= 180.0)) {
      std::fprintf(stderr, "topology_drive: a roll must be a number of degrees in [-180, 180], got '%s'\n", argv[i]);
      return 2;
    }
    rolls_deg.push_back(v);
  }
  if (rolls_deg.empty() && seeds == 0)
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
  for (int seed = 1; seed <= seeds; ++seed) {
    inpipe::Rng rng(inpipe::derive_seed(static_cast<std::uint64_t>(seed),
                                        static_cast<std::uint64_t>(inpipe::RngStream::initial_state)));
    rolls_deg.push_back((rng.uniform01() - 0.5) * 360.0 / t.arms_per_ring);
  }
  std::printf("robot | arms per ring x rings | seed | roll (deg) | outcome | s end (m) | driven (m) | largest pitch or yaw "
              "while driving (deg) | fewest wheels on the wall | arm angles at the end (deg; * off the wall) | detail\n");
  int passed = 0;
  for (std::size_t k = 0; k < rolls_deg.size(); ++k) {
    const double roll = rolls_deg[k];
    const inpipe::sim::PassiveDriveResult r = inpipe::sim::passive_drive(a, roll * M_PI / 180.0, tuning);
    passed += r.outcome == inpipe::sim::Outcome::passed ? 1 : 0;
    std::string arms;
    for (std::size_t i = 0; i < r.final_beta_rad.size(); ++i)
      arms += inpipe::format(i == 0 ? "%.1f%s" : " %.1f%s", r.final_beta_rad[i] * 180.0 / M_PI, r.final_on_wall[i] ? "" : "*");
    const std::string seed = seeds > 0 ? std::to_string(k + 1) : "-";
    std::printf("%s | %d x %d | %s | %s | %s | %.3f | %.3f | %.2f | %d of %d | %s | %s\n", sc.robot.name.c_str(),
                t.arms_per_ring, t.rings, seed.c_str(), inpipe::format("%.2f", roll).c_str(),
                inpipe::sim::to_string(r.outcome).c_str(), r.s_end_m, r.distance_m, r.max_tilt_deg,
                r.min_wheels_on_wall, r.arms, arms.c_str(), r.detail.c_str());
    std::fflush(stdout);
  }
  if (seeds > 0) {
    const inpipe::stats::RateInterval w = inpipe::stats::wilson_interval(passed, seeds);
    std::printf("passed %d of %d (Wilson 95 %% %.2f-%.2f)\n", passed, seeds, w.low, w.high);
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
