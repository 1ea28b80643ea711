// Balancing on two wheels over seeds (docs/physics-findings.md section 9, "Balancing on two
// wheels"): the run of tests/integration/test_rescue_loop.cpp's TwoWheelBalanceLoop tests
// (tests/integration/two_wheel_balance_run.hpp) at the defaults, for each case and seed.
//   flow:  0.05 m/s against a flow of 0.05-0.3 m/s, the 3 s timed lift; and a 15 / 20 mm crown step
//          against 0.2 m/s of flow, the stabilizer alone and the balanced lift from s = 1.0 to 1.4 m.
//   speed: still water at 0.02 / 0.05 / 0.1 m/s, a 5 s timed lift.
//   crown: still water, 0.05 m/s, crown steps of 10-20 mm, the stabilizer alone and the balanced lift
//          (and the stabilizer alone at 0.1 m/s on 8 and 12 mm).
// Prints one line per case and seed: outcome, end time and distance, wheel 1's lift-off after the
// pull and longest time off the wall, the settled tilt range against the model's trim, heading and
// roll, mean and peak speed, wheel 1's gap to the round wall (settled mean, minimum), the settled
// ticks wheel 1 touched (the wall or a step), the landing after the release, the hand-back to the
// stabilizer, the body's sag below the axis (2 s before the pull, settled), the lower arms' angle and
// wheels' normal and friction force and balancer torque (settled means) and the run's outcome detail. "Settled": from 1 s after the balancer engaged to the
// release.
//   balance_sweep SCENARIO_DIR [SEEDS] [--earlier[=PIECES]] [PART...]
// SCENARIO_DIR: the repository's benches/scenarios; PARTs: flow speed crown, default all. --earlier:
// the earlier path's pieces, for the comparison: wall (the meshed wall), lateral (rigid Coulomb
// sideways), solver (Bullet's solver at 30 iterations), odometry; comma-separated, default all four.
// The robot file's wheel motor stays today's.
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "../../tests/integration/two_wheel_balance_run.hpp"
#include "guarded_main.hpp"

namespace {

namespace br = inpipe::balance_run;

struct Case {
  std::string name;
  bool balance;
  br::Drive drive;
  br::Lift lift;
};

std::string crown_step_mm(double h_mm) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "{kind: step, at_s_m: 1.2, height_mm: %g, length_mm: 80, angle_deg: 180, span_deg: 75}",
                h_mm);
  return buf;
}

// A crown step at s = 1.2 m: the stabilizer alone (no lift) or the balanced lift over s = [1.0, 1.4) m.
Case step_case(const char* label, double h_mm, double speed_mps, double flow_mps, bool balance) {
  Case c;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, %g mm crown step, %s", label, h_mm, balance ? "balanced lift" : "stabilizer alone");
  c.name = buf;
  c.balance = balance;
  c.drive.speed_mps = speed_mps;
  c.drive.flow_mps = flow_mps;  // NaN: still water
  c.drive.distance_m = 1.2;
  c.drive.obstacle = crown_step_mm(h_mm);
  c.lift.from_s_m = balance ? 1.0 : 99.0;
  c.lift.to_s_m = balance ? 1.4 : 99.0;
  return c;
}

Case timed_case(const char* name, double speed_mps, double flow_mps, double hold_s) {
  Case c;
  c.name = name;
  c.balance = true;
  c.drive.speed_mps = speed_mps;
  c.drive.flow_mps = flow_mps;
  c.lift.hold_s = hold_s;
  return c;
}

}  // namespace

static int sweep_main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: balance_sweep SCENARIO_DIR [SEEDS] [--earlier[=wall,lateral,solver,odometry]] [PART...]  (PARTs: flow speed crown)\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 4;
  if (seeds < 1) {
    std::fprintf(stderr, "balance_sweep: SEEDS must be a positive integer, got '%s'\n", argv[2]);
    return 2;
  }
  std::vector<std::string> parts;
  std::string earlier;  // the earlier path's pieces to restore, comma-separated, or empty
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--earlier") earlier = "wall,lateral,solver,odometry";
    else if (arg.rfind("--earlier=", 0) == 0) earlier = arg.substr(10) + ",";
    else parts.push_back(arg);
  }
  if (parts.empty()) parts = {"flow", "speed", "crown"};  // the usage's default: every part
  bool wall = false, lateral = false, solver = false, odometry = false;
  for (std::size_t b = 0; b < earlier.size();) {
    const std::size_t e = std::min(earlier.find(',', b), earlier.size());
    const std::string piece = earlier.substr(b, e - b);
    if (piece == "wall") wall = true;
    else if (piece == "lateral") lateral = true;
    else if (piece == "solver") solver = true;
    else if (piece == "odometry") odometry = true;
    else if (!piece.empty()) {
      std::fprintf(stderr, "balance_sweep: unknown --earlier piece '%s' (allowed: wall lateral solver odometry)\n",
                   piece.c_str());
      return 2;
    }
    b = e + 1;
  }
  std::function<void(inpipe::config::Scenario&)> adjust;
  if (wall || lateral || solver || odometry)
    adjust = [=](inpipe::config::Scenario& sc) {
      if (wall) sc.pipe.wall_model = inpipe::config::WallModel::mesh;
      if (lateral) sc.pipe.wheel_lateral.kind = inpipe::physics::WheelLateral::coulomb;
      if (solver) sc.sim.contact_solver = inpipe::config::ContactSolver::bullet, sc.sim.solver_iterations = 30;
      if (odometry) sc.sensors.localization = inpipe::config::Localization::odometry;
    };
  const double still = std::nan("");
  std::vector<Case> cases;
  for (const std::string& p : parts) {
    if (p == "flow") {
      for (const double f : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3}) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "0.05 m/s against %.2f m/s of flow, 3 s lift", f);
        cases.push_back(timed_case(buf, 0.05, f, 3.0));
      }
      // Against 0.25 m/s wheel 1 does not reach the wall again after the release: the same run with
      // the monitor's lost-contact limit (10 s here) beyond the timeout, to see where it ends.
      cases.push_back(timed_case("0.05 m/s against 0.25 m/s of flow, 3 s lift, lost-contact limit 40 s", 0.05, 0.25, 3.0));
      cases.back().lift.lost_contact_s = 40.0;
      for (const double h : {15.0, 20.0})
        for (const bool on : {false, true}) cases.push_back(step_case("0.05 m/s against 0.2 m/s of flow", h, 0.05, 0.2, on));
    } else if (p == "speed") {
      for (const double v : {0.02, 0.05, 0.1}) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "still water, %.2f m/s, 5 s lift", v);
        cases.push_back(timed_case(buf, v, still, 5.0));
      }
      // Handing back to the stabilizer at wheel 1's first touch instead of 0.1 s after it.
      cases.push_back(timed_case("still water, 0.05 m/s, 5 s lift, hand-back at the first touch", 0.05, still, 5.0));
      cases.back().lift.handback_after_contact_s = 0.0;
    } else if (p == "crown") {
      for (const double h : {10.0, 12.0, 15.0, 16.0, 17.0, 20.0})
        for (const bool on : {false, true}) cases.push_back(step_case("still water, 0.05 m/s", h, 0.05, still, on));
      for (const double h : {8.0, 12.0}) cases.push_back(step_case("still water, 0.1 m/s", h, 0.1, still, false));
    } else {
      std::fprintf(stderr, "balance_sweep: unknown part '%s' (allowed: flow speed crown)\n", p.c_str());
      return 2;
    }
  }
  const double r2d = 180.0 / M_PI;
  std::printf("case | seed | outcome | t end (s) | distance (m) | wheel 1 off after the pull (s) | longest off (s) | "
              "settled tilt min..max (deg) | model trim (deg) | heading max (deg) | roll max (deg) | mean speed (m/s) | "
              "peak speed (m/s) | gap mean, min (mm) | settled ticks touching | land after release (s) | hand-back (s) | body below the axis before -> settled (mm) | "
              "lower arms' beta (deg) | lower wheel normal, friction (N) | lower wheel |torque| (N m) | detail\n");
  for (const Case& c : cases) {
    for (int seed = 1; seed <= seeds; ++seed) {
      const br::BalanceRun r = br::run_balancing(c.balance, dir, static_cast<std::uint64_t>(seed), c.drive, c.lift, adjust);
      const inpipe::sim::RunResult& res = r.loop.result;
      const bool settled = r.settled_ticks > 0;
      const double nan = std::nan("");
      std::printf("%s | %d | %s | %.2f | %.3f | %.2f | %.2f | %.1f..%.1f | %.2f | %.3f | %.2f | %.4f | %.3f | %.1f, %.1f | %d | "
                  "%.2f | %.2f | %.1f -> %.1f | %.1f | %.1f, %.1f | %.3f | %s\n",
                  c.name.c_str(), seed, inpipe::sim::to_string(res.outcome).c_str(), res.sim_time_s, res.distance_m,
                  r.t_off_s - br::kTensionOn_s, r.longest_off_s, settled ? r.tilt_min_rad * r2d : nan,
                  settled ? r.tilt_max_rad * r2d : nan, r.trim_tilt_rad * r2d, settled ? r.heading_max_rad * r2d : nan,
                  settled ? r.roll_max_rad * r2d : nan, settled ? r.speed_sum_mps / r.settled_ticks : nan,
                  r.speed_max_mps > -1e8 ? r.speed_max_mps : nan, settled ? r.gap_sum_m / r.settled_ticks * 1e3 : nan,
                  r.gap_min_m < 1e8 ? r.gap_min_m * 1e3 : nan, r.touch_ticks, r.t_land_s - r.t_release_s,
                  r.t_handback_s, r.sag_before_sum_m / r.before_ticks * 1e3,
                  settled ? r.sag_sum_m / r.settled_ticks * 1e3 : nan, settled ? r.lower_beta_sum_rad / r.settled_ticks * r2d : nan,
                  settled ? r.lower_normal_sum_N / r.settled_ticks : nan, settled ? r.lower_friction_sum_N / r.settled_ticks : nan,
                  settled ? r.lower_torque_sum_Nm / r.settled_ticks : nan, res.outcome_detail.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  return inpipe::remeasure::guarded_main("balance_sweep", [&] { return sweep_main(argc, argv); });
}
