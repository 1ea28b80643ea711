// Holding an arm with its rescue string across a reducing tee's opening (docs/physics-findings.md
// section 8, "Tees"): benches/scenarios/tee_run_14x12in.yaml started at roll 0 (outside its roll
// window, where a wheel's track crosses the opening), rescue off, and from the body's arc length
// HOLD_FROM_S_M on one string holds its arm: wheel 3's arm at its fold stop, or the upper arm
// (wheel 1) at the angle it has when the hold begins. Also the same run without a hold.
// Prints one line per case and seed: outcome, end time, where it ended and the run's detail.
//   held_arm SCENARIO_DIR [SEEDS]
// (SCENARIO_DIR: the repository's benches/scenarios.)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"
#include "guarded_main.hpp"

namespace {

// The 14 x 12 in tee's opening begins at s = 2.73 m on the run (section 8); the hold starts 0.2 m
// before it, as the earlier path's trial did.
constexpr double kHoldFrom_s_m = 2.53;

enum class Hold { none, wheel3_at_fold_stop, upper_arm_at_its_angle };

const char* name(Hold h) {
  switch (h) {
    case Hold::none: return "no hold";
    case Hold::wheel3_at_fold_stop: return "wheel 3's arm held at its fold stop";
    case Hold::upper_arm_at_its_angle: return "the upper arm held at its angle";
  }
  return "?";
}

int sweep_main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: held_arm SCENARIO_DIR [SEEDS]\n");
    return 2;
  }
  const std::string file = std::string(argv[1]) + "/tee_run_14x12in.yaml";
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 4;
  if (seeds < 1) {
    std::fprintf(stderr, "held_arm: SEEDS must be a positive integer, got '%s'\n", argv[2]);
    return 2;
  }
  std::printf("case | seed | outcome | t end (s) | held arm's angle (deg) | detail\n");
  for (const Hold hold : {Hold::none, Hold::wheel3_at_fold_stop, Hold::upper_arm_at_its_angle}) {
    for (int seed = 1; seed <= seeds; ++seed) {
      inpipe::config::Scenario sc = inpipe::config::load_scenario_file(file);
      sc.start.roll_rad = 0.0;
      sc.sim.seed = static_cast<std::uint64_t>(seed);
      const inpipe::sim::Assets a = inpipe::sim::build_assets(sc);
      const int arm = hold == Hold::wheel3_at_fold_stop ? 2 : 0;
      double s_m = 0.0, beta_now_rad = 0.0;
      double held_beta_rad = std::numeric_limits<double>::quiet_NaN();
      inpipe::sim::RunHooks hooks;
      hooks.after_step = [&](std::int64_t, const inpipe::physics::PhysicsWorld& w) {
        const inpipe::physics::RobotState x = w.read_state();
        s_m = a.route.nearest_s(x.X_WB.translation());
        beta_now_rad = x.beta_rad[static_cast<std::size_t>(arm)];
      };
      hooks.before_actuation = [&](std::int64_t, inpipe::sim::RunControls& c) {
        if (hold == Hold::none || s_m < kHoldFrom_s_m) return;
        if (std::isnan(held_beta_rad))
          held_beta_rad = hold == Hold::wheel3_at_fold_stop ? a.multibody.beta_min_rad : beta_now_rad;
        c.winch_target_beta_rad[static_cast<std::size_t>(arm)] = held_beta_rad;
      };
      const inpipe::sim::RunResult r = inpipe::sim::run(a, hooks);
      std::printf("%s | %d | %s | %.2f | %.1f | %s\n", name(hold), seed, inpipe::sim::to_string(r.outcome).c_str(),
                  r.sim_time_s, held_beta_rad * 180.0 / M_PI, r.outcome_detail.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return inpipe::remeasure::guarded_main("held_arm", [&] { return sweep_main(argc, argv); });
}
