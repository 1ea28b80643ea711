// The slip detector in the loop (issue 15, milestone 2, item 2): the weld-bead stall
// (benches/scenarios/weld_bead_stall_16in.yaml, a 20 mm bead the robot cannot climb) is seen as a
// stall within 0.5 s of the wheels starting to spin, the reactive rescue acts on it (trigger slip),
// and the run ends stuck with a detail that names the stall. The reference for "the wheels spin
// while the body stands" is the trajectory's truth (rim speed r_w omega against the true speed),
// not the detector.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace inpipe {
namespace {

const std::string kRepo = INPIPE_SOURCE_DIR;

sim::RunResult run_weld_bead(bool slip_trigger) {
  config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/weld_bead_stall_16in.yaml");
  EXPECT_TRUE(sc.rescue.slip_trigger) << "the scenario file asks for the slip trigger";
  sc.rescue.slip_trigger = slip_trigger;
  return sim::run(sim::build_assets(sc));
}

// The first recorded time at which every wheel's rim runs 0.1 m/s (the testbed's slip margin,
// docs/physics-findings.md section 3) faster than the body moves: the truth's start of the stall.
double truth_spin_start_s(const sim::RunResult& r, double wheel_radius_m) {
  for (const sim::Sample& s : r.trajectory) {
    bool all = s.phase != "settle";
    for (int i = 0; i < 3; ++i) all = all && s.wheel_rate_rad_s[i] * wheel_radius_m - s.speed_mps > 0.1;
    if (all) return s.t_s;
  }
  return NAN;
}

TEST(SlipLoop, WeldBeadStallIsSeenActedOnAndNamed) {
  const sim::RunResult r = run_weld_bead(true);
  ASSERT_EQ(r.outcome, sim::Outcome::stuck) << r.outcome_detail;
  const config::Scenario sc = config::load_scenario_file(kRepo + "/benches/scenarios/weld_bead_stall_16in.yaml");
  const double t_spin = truth_spin_start_s(r, sc.robot.wheel_radius_m);
  ASSERT_TRUE(std::isfinite(t_spin)) << "the wheels never spun: the scenario no longer stalls";
  const sim::SlipRecord* stall = nullptr;
  for (const sim::SlipRecord& e : r.slip_events)
    if (e.kind == control::SlipKind::stall) {
      stall = &e;
      break;
    }
  ASSERT_NE(stall, nullptr) << "no stall reported";
  // Seen within 0.5 s of its start, and of the truth's (records are 10 ms apart).
  EXPECT_LE(stall->t_detected_s - stall->t_start_s, 0.5);
  EXPECT_GE(stall->t_detected_s, t_spin - 0.3);
  EXPECT_LE(stall->t_detected_s, t_spin + 0.5);
  // At the bead (s = 2 m less about half the body, the front wheels' reach), standing.
  EXPECT_NEAR(stall->s_m, 2.0, 0.1);
  EXPECT_LT(std::abs(stall->true_speed_mps), 0.02);
  // The reactive rescue acts on it: its first activation is a slip trigger right after the detection
  // (detect_confirm_s, 0.03 s, plus a control period).
  ASSERT_FALSE(r.rescue_events.empty());
  EXPECT_EQ(r.rescue_events.front().trigger, control::RescueTrigger::slip);
  EXPECT_GE(r.rescue_events.front().t_s, stall->t_detected_s);
  EXPECT_LE(r.rescue_events.front().t_s, stall->t_detected_s + 0.05);
  // The detail names the stall: its start, detection, s and speeds.
  char named[120];
  std::snprintf(named, sizeof named, "stalled: every wheel on the wall slipping from t = %.3f s, seen at t = %.3f s, s = %.3f m",
                stall->t_start_s, stall->t_detected_s, stall->s_m);
  EXPECT_NE(r.outcome_detail.find(named), std::string::npos) << r.outcome_detail;
  EXPECT_NE(r.outcome_detail.find("wheel speeds "), std::string::npos) << r.outcome_detail;
}

// Without the slip trigger the same stall is still reported, but nothing in the paper's reactive
// machine sees it (issue 15's finding): no activation, stuck by the progress window.
TEST(SlipLoop, WithoutTheSlipTriggerTheRescueNeverActs) {
  const sim::RunResult r = run_weld_bead(false);
  EXPECT_EQ(r.outcome, sim::Outcome::stuck) << r.outcome_detail;
  EXPECT_TRUE(r.rescue_events.empty());
  EXPECT_EQ(r.outcome_detail.rfind("progress ", 0), 0u) << r.outcome_detail;
  EXPECT_NE(r.outcome_detail.find("stalled: every wheel on the wall slipping"), std::string::npos) << r.outcome_detail;
}

}  // namespace
}  // namespace inpipe
