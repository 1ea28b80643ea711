// The Monte Carlo kind on a tiny study (3 short trials, 4 parameters): the columns are the
// documented ones in their order; a row's drawn values and seed are config::mc_draw's and
// mc_trial_seed's, its outcome that of running the trial's scenario directly; one thread, two
// threads and two merged shards write the same trials.csv, report.md and scenario files (into the
// same path: report.md's replay commands name it); the row of a trial that threw.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/stats/sensitivity.hpp"
#include "inpipe/stats/subset.hpp"
#include "inpipe/study/artefact.hpp"
#include "inpipe/study/mc_design.hpp"
#include "inpipe/study/monte_carlo.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe;
using namespace inpipe::study;

const char* const kTinyStudy = R"(name: tiny_mc
seed: 11
trials: 3
base_scenario:
  inline:
    name: tiny_base
    pipe: {inner_diameter_in: 14, length_m: 2}
    goal: {distance_m: 0.25, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 6}
    start: {axial_position_m: 0.5, settle_s: 0.5}
    obstacles:
      - {kind: weld_bead, at_s_m: 1.2, height_mm: 2, length_mm: 10}
parameters:
  - {field: robot.wheel_friction, distribution: uniform, low: 0.5, high: 0.7, source: assumed, note: test}
  - {field: flow.speed_mps, distribution: normal, mean: 0.4, stddev: 0.1, low: 0.2, high: 0.6, source: assumed, note: test}
  - {field: obstacle.height_mm, distribution: uniform, low: 1, high: 3, source: assumed, note: test}
  - {field: pipe.inner_diameter_in, distribution: choice, values: [12, 14], source: assumed, note: test}
)";

RunOptions options(const fs::path& out, int threads, Shard shard = {}) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = shard;
  return o;
}

// Runs `st` on 1 thread (into dir/one), on 2 threads and as two shards merged (into dir/r): the
// rows, trials.csv and report.md are the same each time. Returns the 1-thread run's summary.
RunSummary expect_same_files_on_threads_and_shards(const config::McStudy& st, const fs::path& dir) {
  const fs::path r = dir / "r";
  const RunSummary one = run_monte_carlo(st, 0, options(r, 1));
  fs::rename(r, dir / "one");
  const RunSummary two = run_monte_carlo(st, 0, options(r, 2));
  EXPECT_EQ(one.rows, two.rows);
  for (const char* f : {"trials.csv", "report.md"}) EXPECT_EQ(read_text(r / f), read_text(dir / "one" / f)) << f;
  fs::rename(r, dir / "two");
  run_monte_carlo(st, 0, options(dir / "s0", 2, Shard{0, 2}));
  run_monte_carlo(st, 0, options(dir / "s1", 1, Shard{1, 2}));
  EXPECT_EQ(merge_monte_carlo({dir / "s0", dir / "s1"}, r), one.rows);
  for (const char* f : {"trials.csv", "report.md"}) EXPECT_EQ(read_text(r / f), read_text(dir / "one" / f)) << f;
  return one;
}

TEST(McKind, RowsAreTheDrawsAndDirectRunsAndMergeToTheSameFiles) {
  const fs::path dir = fresh_dir();
  const config::McStudy st = config::load_mc_study_text(kTinyStudy, "tiny_mc.yaml", dir.string());
  const McTrials list(st, 0);
  EXPECT_EQ(list.identity().trials, 3u);
  EXPECT_EQ(list.identity().columns,
            "trial,seed,robot.wheel_friction,flow.speed_mps,obstacle.height_mm,pipe.inner_diameter_in,outcome,"
            "distance_m,sim_time_s,max_abs_pitch_deg,max_abs_yaw_deg,max_abs_pitch_deg_all,max_abs_yaw_deg_all,"
            "rescue_activations,min_wheel_normal_N,max_tilt_deg,max_friction_use,max_traction_use,min_clearance_ahead_m,"
            "short_of_goal_m,end_s_m,end_phase,end_place,half_step_outcome,converged_solver_outcome,artefact_check,"
            "outcome_detail,scenario");

  const fs::path r = dir / "r";
  const RunSummary one = run_monte_carlo(st, 0, options(r, 1));
  fs::rename(r, dir / "one");
  const RunSummary two = run_monte_carlo(st, 0, options(r, 2));
  EXPECT_EQ(one.rows, two.rows);
  for (const char* f : {"trials.csv", "report.md"}) EXPECT_EQ(read_text(r / f), read_text(dir / "one" / f)) << f;
  EXPECT_NE(read_text(r / "run-info.json"), read_text(dir / "one" / "run-info.json"));  // threads
  fs::rename(r, dir / "two");
  ASSERT_EQ(two.rows.size(), 3u);
  for (const auto& [i, row] : two.rows) {
    const std::vector<std::string> f = csv_fields(row);
    ASSERT_EQ(f.size(), 28u) << row;
    EXPECT_EQ(f[0], std::to_string(i));
    EXPECT_EQ(f[1], std::to_string(config::mc_trial_seed(st, i)));
    const std::vector<double> v = config::mc_draw(st, i);
    for (std::size_t p = 0; p < v.size(); ++p) EXPECT_EQ(f[2 + p], format("%.6g", v[p])) << p;
    const sim::RunResult direct = sim::run(sim::build_assets(config::mc_trial_scenario(st, i, v)));
    EXPECT_EQ(f[6], sim::to_string(direct.outcome));
    EXPECT_EQ(f[7], format("%.4f", direct.distance_m));
    EXPECT_EQ(f[27], mc_scenario_file(i));
    // The margins from the direct run (margins.hpp): tilt, distance short of the goal.
    EXPECT_EQ(f[15], format("%.4g", std::max(direct.max_abs_pitch_deg_all, direct.max_abs_yaw_deg_all)));
    EXPECT_EQ(f[19], format("%.4g", std::max(0.0, 0.25 - direct.distance_m)));
    // A passed trial is not rerun; a failure is, and its verdict follows its reruns.
    if (f[6] == "passed") EXPECT_EQ(f[23] + f[24] + f[25], "---");
    else EXPECT_EQ(f[25], artefact_verdict(f[6], {{"half_step", f[23]}, {"converged_solver", f[24]}}));
  }

  run_monte_carlo(st, 0, options(dir / "s0", 1, Shard{0, 2}));
  run_monte_carlo(st, 0, options(dir / "s1", 1, Shard{1, 2}));
  EXPECT_EQ(csv_records(read_text(dir / "s1/trials.csv")).size(), 2u);  // the header and trial 1
  const Rows merged = merge_monte_carlo({dir / "s0", dir / "s1"}, r);
  EXPECT_EQ(merged, two.rows);
  for (const char* f : {"trials.csv", "report.md", "rows.csv"}) EXPECT_EQ(read_text(r / f), read_text(dir / "one" / f)) << f;
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(read_text(r / mc_scenario_file(i)), read_text(dir / "two" / mc_scenario_file(i)));
  EXPECT_NE(read_text(r / "report.md").find("## Outcome rates"), std::string::npos);
  EXPECT_TRUE(fs::exists(r / kMetaName));  // Monte Carlo keeps its store
  if (!HasFailure()) fs::remove_all(dir);
}

// A trial whose run threw: outcome `error`, every figure 0, the message on one line.
TEST(McKind, TheRowOfATrialThatThrew) {
  const fs::path dir = fresh_dir();
  const config::McStudy st = config::load_mc_study_text(kTinyStudy, "tiny_mc.yaml", dir.string());
  const McTrials list(st, 0);
  const std::vector<double> v = config::mc_draw(st, 2);
  TrialRun run;
  run.error = "exception: boom\nat line 2";
  std::string expected = "2," + std::to_string(config::mc_trial_seed(st, 2));
  for (double x : v) expected += "," + format("%.6g", x);
  expected += ",error,0,0,0,0,0,0,0,0,0,0,0,0,0,0,-,-,-,-,-,exception: boom at line 2,trials/000002.yaml";
  EXPECT_EQ(list.row(2, list.scenario(2), run), expected);
  fs::remove_all(dir);
}

}  // namespace

namespace {

// A Morris design over two of the tiny study's parameters (2 trajectories: 6 runs): trial i runs
// point i of stats::MorrisDesign (its values, the others at their medians, and its seed); one and
// two threads and merged shards write the same files, report.md's sensitivity section included.
TEST(McKind, AMorrisDesignRunsItsPointsAndMergesToTheSameFiles) {
  const fs::path dir = fresh_dir();
  const std::string text = std::string(kTinyStudy) +
                           "design: {method: morris, parameters: [flow.speed_mps, robot.wheel_friction], "
                           "trajectories: 2, levels: 4}\nartefact_check: false\n";
  // The merge reads the study file again for its design: the study is loaded from a file.
  write_text(dir / "tiny_morris.yaml", text);
  const config::McStudy st = config::load_mc_study_file((dir / "tiny_morris.yaml").string());
  const McTrials list(st, 0);
  ASSERT_EQ(list.identity().trials, 6u);
  EXPECT_THROW(McTrials(st, 3), InputError);  // a design sets its own count
  const stats::MorrisDesign design({uncertain_parameter(st.parameters[1]), uncertain_parameter(st.parameters[0])}, 2, 4,
                                   st.seed);
  for (std::size_t i = 0; i < 6; ++i) {
    const std::vector<double> x = design.point(i), v = list.values(i);
    EXPECT_EQ(v[1], x[0]);  // flow.speed_mps
    EXPECT_EQ(v[0], x[1]);  // robot.wheel_friction
    EXPECT_EQ(v[2], uncertain_parameter(st.parameters[2]).inverse_cdf(0.5));  // held at the median: 2 mm
    EXPECT_NEAR(v[2], 2.0, 1e-12);
    EXPECT_EQ(list.scenario(i).sim.seed, design.run_seed(i));
  }
  EXPECT_EQ(list.scenario(0).sim.seed, list.scenario(2).sim.seed);  // one trajectory, one seed
  // Into the same path each time (report.md's replay commands name it).
  const RunSummary one = expect_same_files_on_threads_and_shards(st, dir);
  const std::string md = read_text(dir / "one/report.md");
  EXPECT_NE(md.find("## Sensitivity"), std::string::npos);
  EXPECT_NE(md.find("Morris elementary effects"), std::string::npos);
  if (!HasFailure()) fs::remove_all(dir);
}

// A Sobol design after the plain sample (the `sensitivity` key; 2 parameters, 2 replicates of 2
// base rows: 16 points): trials 0-2 are the plain draws (mc_draw, mc_trial_seed), trial 3 + j point
// j of stats::SobolDesign (its values, the others at their medians, its seed); only the plain
// trials get the artefact check; report.md counts the plain sample and carries the indices; one
// and two threads and merged shards write the same files.
TEST(McKind, ASensitivityDesignRunsAfterThePlainSample) {
  const fs::path dir = fresh_dir();
  const std::string text = std::string(kTinyStudy) +
                           "sensitivity: {method: sobol, parameters: [flow.speed_mps, obstacle.height_mm], "
                           "base_samples: 2, replicates: 2}\n";
  write_text(dir / "tiny_sens.yaml", text);
  const config::McStudy st = config::load_mc_study_file((dir / "tiny_sens.yaml").string());
  ASSERT_TRUE(st.sensitivity);
  const McTrials list(st, 0);
  ASSERT_EQ(list.identity().trials, 3u + 16u);
  EXPECT_EQ(list.identity().extra.at(0).second, "monte_carlo+sobol");
  const stats::SobolDesign design({uncertain_parameter(st.parameters[1]), uncertain_parameter(st.parameters[2])}, 2, 2,
                                  st.seed, stats::SobolDesign::Sampling::sobol_sequence);  // the study's default
  ASSERT_EQ(design.size(), 16u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(list.values(i), config::mc_draw(st, i));
    EXPECT_EQ(list.scenario(i).sim.seed, config::mc_trial_seed(st, i));
    EXPECT_TRUE(list.checks_artefacts(i));
  }
  for (std::size_t j = 0; j < 16; ++j) {
    const std::vector<double> x = design.point(j), v = list.values(3 + j);
    EXPECT_EQ(v[1], x[0]);  // flow.speed_mps
    EXPECT_EQ(v[2], x[1]);  // obstacle.height_mm
    EXPECT_EQ(v[0], uncertain_parameter(st.parameters[0]).inverse_cdf(0.5));  // friction at its median, 0.6
    EXPECT_NEAR(v[0], 0.6, 1e-12);
    EXPECT_EQ(list.scenario(3 + j).sim.seed, design.run_seed(j));
    EXPECT_FALSE(list.checks_artefacts(3 + j));
  }
  // --trials moves the design after the plain sample it sets.
  EXPECT_EQ(McTrials(st, 5).identity().trials, 5u + 16u);
  EXPECT_EQ(McTrials(st, 5).values(5), list.values(3));

  const RunSummary one = expect_same_files_on_threads_and_shards(st, dir);
  // A design point's row never carries an artefact verdict.
  for (const auto& [i, row] : one.rows)
    if (i >= 3) EXPECT_EQ(csv_fields(row).at(25), "-") << row;
  const std::string md = read_text(dir / "one/report.md");
  EXPECT_NE(md.find("3 trials of the plain sample and 16 points of its sobol sensitivity design (trials 3-18"),
            std::string::npos) << md;
  // The outcome table counts the 3 plain trials only.
  int plain_passed = 0;
  for (std::size_t i = 0; i < 3; ++i) plain_passed += csv_fields(one.rows.at(i)).at(6) == "passed";
  EXPECT_NE(md.find(format("| passed | %d | ", plain_passed)), std::string::npos) << md;
  EXPECT_NE(md.find("## Sensitivity"), std::string::npos);
  EXPECT_NE(md.find("Sobol first-order (S) and total (ST) indices"), std::string::npos);
  EXPECT_NE(md.find("| obstacle.height_mm | "), std::string::npos);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace

namespace {

// A subset simulation through the runner on the tiny study (4 samples per level, p0 = 0.5, two
// levels at most): its batches are the stats estimator's, each point's g is threshold - its row's
// largest tilt, and one and two threads write the same subset.csv and report.md; a rerun resumes
// every batch (runs nothing). The estimate is the stats module's from the same margins.
TEST(McKind, ASubsetSimulationRunsItsBatchesThroughTheRunner) {
  const fs::path dir = fresh_dir();
  const std::string text = std::string(kTinyStudy) +
                           "design: {method: subset, parameters: [flow.speed_mps], margin: max_tilt_deg, threshold: 0.3, "
                           "samples_per_level: 4, p0: 0.5, max_levels: 2}\nartefact_check: false\n";
  write_text(dir / "tiny_subset.yaml", text);
  const config::McStudy st = config::load_mc_study_file((dir / "tiny_subset.yaml").string());
  const fs::path r = dir / "r";
  const RunSummary one = run_monte_carlo(st, 0, options(r, 1));
  fs::rename(r, dir / "one");
  const RunSummary two = run_monte_carlo(st, 0, options(r, 2));
  for (const char* f : {"subset.csv", "report.md"}) EXPECT_EQ(read_text(r / f), read_text(dir / "one" / f)) << f;
  EXPECT_EQ(one.ran, two.ran);
  EXPECT_EQ(run_monte_carlo(st, 0, options(r, 2)).ran, 0u);  // every batch resumed
  EXPECT_THROW(run_monte_carlo(st, 0, options(dir / "sh", 1, Shard{0, 2})), InputError);
  // Replay the estimator on subset.csv's g, batch by batch: the same points and the same estimate.
  const std::vector<std::string> lines = csv_records(read_text(r / "subset.csv"));
  const std::vector<std::string> head = csv_fields(lines.at(0));
  const auto col = [&](const std::string& n) { return std::size_t(std::find(head.begin(), head.end(), n) - head.begin()); };
  stats::SubsetOptions so;
  so.samples_per_level = 4;
  so.p0 = 0.5;
  so.max_levels = 2;
  so.seed = st.seed;
  stats::SubsetSimulation ss({uncertain_parameter(st.parameters[1])}, so);
  std::size_t line = 1;
  for (int b = 0; !ss.done(); ++b) {
    std::vector<double> g;
    for (const stats::SubsetPoint& p : ss.batch()) {
      ASSERT_LT(line, lines.size());
      const std::vector<std::string> f = csv_fields(lines[line++]);
      EXPECT_EQ(f[col("batch")], std::to_string(b));
      EXPECT_EQ(f[col("flow.speed_mps")], format("%.6g", p.x[0]));
      EXPECT_EQ(f[col("g")], format("%.6g", 0.3 - std::stod(f[col("max_tilt_deg")])));
      g.push_back(std::stod(f[col("g")]));
    }
    ss.submit(g);
  }
  EXPECT_EQ(line, lines.size());
  EXPECT_NE(read_text(r / "report.md").find(format("**P(failure) = %.3g**", ss.result().probability)), std::string::npos);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
