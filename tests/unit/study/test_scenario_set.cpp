// The scenario-set kind (study/scenario_set.hpp, config/scenario_set.hpp) on a tiny study: two
// short straight-pipe cases x two variants x three seeds. The counts are known by hand: with a 20 s
// timeout both cases drive their 0.25 / 0.2 m and pass; with goal.timeout_s 1 (0.5 s settle, then
// at most 0.5 s of the 0.2 m/s^2 ramp: 0.025 m) neither can reach its goal and both time out. The
// Wilson bounds are computed by hand (3/3: 0.4385-1; 0/3: 0-0.5615; 15/16: 0.7167-0.9889). One
// thread, two threads and two merged shards write the same files; overrides replace a value's
// spelling through the schema; an unknown key, a bad value and sim.seed are InputErrors naming
// the study file and the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/config/scenario_set.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/scenario_set.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe;
using namespace inpipe::study;

std::string case_file(const std::string& name, double distance_m) {
  return "name: " + name + "\nrobot: {file: " + std::string(INPIPE_SOURCE_DIR) +
         "/robots/smartcrawler.yaml}\n"
         "pipe: {inner_diameter_in: 14, length_m: 2}\n"
         "goal: {distance_m: " + std::to_string(distance_m) + ", speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 6}\n"
         "start: {axial_position_m: 0.5, settle_s: 0.5}\n"
         "sensors: {imu_angle_noise_deg: 0.05, encoder_noise_deg: 0.1}\n";
}

const char* const kStudy = R"(kind: scenario_set
name: tiny_set
scenarios: [a.yaml, b.yaml]
seeds: {first: 1, last: 3}
overrides: {sensors.imu_angle_noise_rad: 0.001}
variants:
  timeout:
    long: {goal.timeout_s: 20}
    short: {goal.timeout_s: 1}
)";

fs::path write_cases(const fs::path& dir) {
  write_text(dir / "a.yaml", case_file("a", 0.25));
  write_text(dir / "b.yaml", case_file("b", 0.2));
  write_text(dir / "set.yaml", kStudy);
  return dir / "set.yaml";
}

RunOptions options(const fs::path& out, int threads, Shard shard = {}) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = shard;
  return o;
}

TEST(ScenarioSet, TrialsAreCasesTimesVariantsTimesSeedsWithTheOverridesApplied) {
  const fs::path dir = fresh_dir();
  const config::ScenarioSetStudy st = config::load_scenario_set_file(write_cases(dir).string());
  ASSERT_EQ(st.trials(), 12u);
  ASSERT_EQ(st.variants.size(), 2u);
  EXPECT_EQ(st.variants[0].name, "long");
  EXPECT_EQ(st.variants[1].name, "short");
  // i = (case * 2 + variant) * 3 + k
  const config::ScenarioSetTrial t = config::scenario_set_trial(st, 10);
  EXPECT_EQ(t.case_index, 1u);
  EXPECT_EQ(t.variant_index, 1u);
  EXPECT_EQ(t.seed_index, 1u);
  const config::Scenario s = config::scenario_set_scenario(st, 10);
  EXPECT_EQ(s.sim.seed, 2u);
  EXPECT_EQ(s.goal.timeout_s, 1.0);
  EXPECT_EQ(s.goal.distance_m, 0.2);
  // The case file spells the angle noise in degrees; the override's radians replace it.
  EXPECT_EQ(s.sensors.imu_angle_noise_rad, 0.001);
  EXPECT_EQ(config::scenario_set_scenario(st, 0).goal.timeout_s, 20.0);
  EXPECT_TRUE(config::is_scenario_set_file((dir / "set.yaml").string()));
  EXPECT_FALSE(config::is_scenario_set_file((dir / "a.yaml").string()));
}

TEST(ScenarioSet, CountsAreTheHandCheckedOnesOnAnyThreadsAndMergedShards) {
  const fs::path dir = fresh_dir();
  const config::ScenarioSetStudy st = config::load_scenario_set_file(write_cases(dir).string());
  const RunSummary one = run_scenario_set(st, options(dir / "r", 1));
  ASSERT_EQ(one.rows.size(), 12u);
  const ScenarioSetTrials list(st);
  const std::vector<CaseSummary> cases = case_summaries(list.identity().columns, one.rows);
  ASSERT_EQ(cases.size(), 4u);
  const std::vector<std::pair<std::string, std::string>> order{{"a", "long"}, {"a", "short"}, {"b", "long"}, {"b", "short"}};
  for (std::size_t c = 0; c < 4; ++c) {
    SCOPED_TRACE(cases[c].case_name + " " + cases[c].variant);
    EXPECT_EQ(cases[c].case_name, order[c].first);
    EXPECT_EQ(cases[c].variant, order[c].second);
    EXPECT_EQ(cases[c].trials, 3);
    EXPECT_EQ(cases[c].rescue, "off");
    const bool passes = order[c].second == "long";
    EXPECT_EQ(cases[c].passed, passes ? 3 : 0);
    EXPECT_EQ(outcome_counts_text(cases[c]), passes ? "passed 3" : "timeout 3");
    EXPECT_NEAR(cases[c].wilson_low, passes ? 0.4385 : 0.0, 1e-4);
    EXPECT_NEAR(cases[c].wilson_high, passes ? 1.0 : 0.5615, 1e-4);
    if (!passes) {
      EXPECT_EQ(cases[c].seeds.at("timeout"), (std::vector<long>{1, 2, 3}));
    }
    // A straight pipe has no junction.
    EXPECT_LT(cases[c].max_abs_junction_exit_error_m, 0.0);
  }
  const std::string table = read_text(dir / "r" / "cases.csv");
  EXPECT_NE(table.find("\na,short,off,3,0,0.0000,0.5615,0,0,0,0,3,0,0,nan,"), std::string::npos) << table;

  const RunSummary two = run_scenario_set(st, options(dir / "t", 2));
  (void)two;
  fs::create_directories(dir / "s0");
  run_scenario_set(st, options(dir / "s0", 1, Shard{0, 2}));
  run_scenario_set(st, options(dir / "s1", 1, Shard{1, 2}));
  merge_scenario_set({dir / "s0", dir / "s1"}, dir / "m");
  for (const char* f : {"trials.csv", "cases.csv", "report.md", "trials/000007.yaml"}) {
    SCOPED_TRACE(f);
    EXPECT_EQ(read_text(dir / "r" / f), read_text(dir / "t" / f));
    EXPECT_EQ(read_text(dir / "r" / f), read_text(dir / "m" / f));
  }
}

TEST(ScenarioSet, SummaryOfMixedRowsHasTheHandWilsonInterval) {
  // 15 passed and 1 unstable (seed 7) of one case, as trials.csv rows.
  // Two junctions, b1 and b2; seed 7 never leaves b1, seed 4 leaves b2 with -12 mm.
  const std::string header = "trial,case,variant,seed,rescue,outcome,max_abs_s_error_m,max_abs_junction_exit_s_error_m,"
                             "junction_exit_s_errors,outcome_detail";
  Rows rows;
  for (std::size_t k = 0; k < 16; ++k)
    rows[k] = std::to_string(k) + ",bend,fused," + std::to_string(k + 1) + ",off," + (k == 6 ? "unstable" : "passed") +
              "," + (k == 3 ? "0.0400" : "0.0100") + "," + (k == 6 ? "nan" : k == 3 ? "0.0120" : "0.0050") + "," +
              (k == 6 ? "" : k == 3 ? "b1=+0.0030 b2=-0.0120" : "b1=-0.0050 b2=+0.0010") + ",x";
  const std::vector<CaseSummary> c = case_summaries(header, rows);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].passed, 15);
  EXPECT_NEAR(c[0].wilson_low, 0.7167, 1e-4);
  EXPECT_NEAR(c[0].wilson_high, 0.9889, 1e-4);
  EXPECT_EQ(outcome_counts_text(c[0]), "passed 15 · unstable 1");
  EXPECT_EQ(c[0].seeds.at("unstable"), std::vector<long>{7});
  EXPECT_DOUBLE_EQ(c[0].max_abs_s_error_m, 0.04);
  EXPECT_DOUBLE_EQ(c[0].max_abs_junction_exit_error_m, 0.012);
  ASSERT_EQ(c[0].junction_exit_errors_m.size(), 2u);
  EXPECT_EQ(c[0].junction_exit_errors_m[0].first, "b1");
  EXPECT_DOUBLE_EQ(c[0].junction_exit_errors_m[0].second, 0.005);
  EXPECT_DOUBLE_EQ(c[0].junction_exit_errors_m[1].second, 0.012);
  EXPECT_NE(case_table_markdown(c).find(
                "| bend | fused | off | 15/16 | 0.72-0.99 | passed 15 · unstable 1 | unstable: 7 | 12.0 | b1 5.0, b2 12.0 | 40.0 |"),
            std::string::npos)
      << case_table_markdown(c);
}

// The message of the InputError that loading the study with `variants` gives ("" when none).
std::string load_error(const fs::path& dir, const std::string& variants) {
  write_text(dir / "a.yaml", case_file("a", 0.25));
  try {
    config::load_scenario_set_text("kind: scenario_set\nname: bad\nscenarios: [a.yaml]\nseeds: {first: 1, last: 2}\n" + variants,
                                   "bad.yaml", dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioSet, BadOverridesAreInputErrorsNamingTheKey) {
  const fs::path dir = fresh_dir();
  EXPECT_EQ(load_error(dir, "variants: {loc: {fused: {sensors.localization: fused}}}"), "");
  const std::string unknown = load_error(dir, "variants: {loc: {fused: {sensors.localisation: fused}}}");
  EXPECT_NE(unknown.find("bad.yaml: variants.loc.fused.sensors.localisation:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("localization"), std::string::npos) << unknown;  // what is allowed
  const std::string section = load_error(dir, "overrides: {sensor.localization: fused}");
  EXPECT_NE(section.find("bad.yaml: overrides.sensor.localization:"), std::string::npos) << section;
  const std::string value = load_error(dir, "variants: {loc: {x: {sensors.localization: gps}}}");
  EXPECT_NE(value.find("bad.yaml: variants (x):"), std::string::npos) << value;
  EXPECT_NE(value.find("sensors.localization"), std::string::npos) << value;
  const std::string seed = load_error(dir, "overrides: {sim.seed: 4}");
  EXPECT_NE(seed.find("overrides.sim.seed"), std::string::npos) << seed;
  const std::string twice = load_error(dir, "overrides: {sensors.imu_angle_noise_deg: 0.1, sensors.imu_angle_noise_rad: 0.01}");
  EXPECT_NE(twice.find("already sets"), std::string::npos) << twice;
  const std::string negative = load_error(dir, "overrides: {sensors.speed_noise_mps: -1}");
  EXPECT_NE(negative.find("sensors.speed_noise_mps"), std::string::npos) << negative;
}

}  // namespace

namespace {

// monte_carlo's hook: a scenario-set file is recognised, and an unknown override key is exit 2.
TEST(ScenarioSet, CommandRecognisesTheKindAndExitsTwoOnAnUnknownKey) {
  const fs::path dir = fresh_dir();
  write_text(dir / "a.yaml", case_file("a", 0.25));
  write_text(dir / "bad.yaml", "kind: scenario_set\nname: bad\nscenarios: [a.yaml]\nseeds: {first: 1, last: 1}\n"
                               "overrides: {sensors.localizaton: fused}\n");
  const std::string study = (dir / "bad.yaml").string(), out = (dir / "out").string(), mc = (dir / "a.yaml").string();
  std::vector<std::string> words{"monte_carlo", study, "--out", out};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  EXPECT_TRUE(is_scenario_set_command(static_cast<int>(argv.size()), argv.data()));
  testing::internal::CaptureStderr();
  EXPECT_EQ(scenario_set_command(static_cast<int>(argv.size()), argv.data()), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("overrides.sensors.localizaton"), std::string::npos) << err;
  words[1] = mc;  // a scenario file is not a scenario set: monte_carlo's own loader takes it
  argv.clear();
  for (std::string& w : words) argv.push_back(w.data());
  EXPECT_FALSE(is_scenario_set_command(static_cast<int>(argv.size()), argv.data()));
}

}  // namespace
