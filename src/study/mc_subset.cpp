#include "mc_subset.hpp"

#include <cmath>
#include <sstream>

#include "files.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/stats/subset.hpp"
#include "inpipe/study/columns.hpp"
#include "inpipe/study/mc_design.hpp"
#include "inpipe/study/monte_carlo.hpp"
#include "run_info.hpp"

namespace inpipe::study {
namespace {

// Stream of the points' simulation seeds under the study seed. Assumed: any constant apart from
// the trial indices derive_seed(seed, i) of plain Monte Carlo uses (which are small).
constexpr std::uint64_t kSubsetSeedStream = 0x5B5E7'0001;

// One batch as a trial list: point j runs the study's base scenario with the design's parameters
// at the point's values (the others at their medians) and the subset's one simulation seed.
class BatchTrials : public TrialList {
 public:
  BatchTrials(const config::McStudy& study, const McTrials& columns_of, std::size_t batch,
              const std::vector<stats::SubsetPoint>& points)
      : study_(study), mc_(columns_of), points_(points) {
    id_ = columns_of.identity();
    id_.format = "inpipe-monte-carlo-subset-batch 1";
    id_.name = study.name + "_batch_" + std::to_string(batch);
    id_.trials = points.size();
    id_.extra = {{"batch", std::to_string(batch)}};
    std::string all = study.hash + "\n";
    for (const stats::SubsetPoint& p : points) {
      all += format("%d %d %d", p.level, p.chain, p.step);
      for (double x : p.x) all += " " + format("%.17g", x);
      all += "\n";
    }
    id_.hash = fnv1a64_hex(all);
  }
  const StudyIdentity& identity() const override { return id_; }
  std::string scenario_file(std::size_t i) const override { return mc_scenario_file(i); }
  std::vector<double> values(std::size_t i) const {
    std::vector<double> v = median_values(study_);
    for (std::size_t j = 0; j < study_.design.parameters.size(); ++j) v.at(study_.design.parameters[j]) = points_.at(i).x.at(j);
    return v;
  }
  // One simulation seed for every point: the margin must be a function of the parameters for the
  // Markov chains (docs/statistics.md section 7), so the estimate is conditional on that one noise
  // realisation.
  std::uint64_t seed(std::size_t) const { return derive_seed(study_.seed, kSubsetSeedStream); }
  config::Scenario scenario(std::size_t i) const override {
    config::Scenario sc = config::mc_trial_scenario(study_, i, values(i));
    sc.sim.seed = seed(i);
    return sc;
  }
  std::string row(std::size_t i, const config::Scenario& sc, const TrialRun& run) const override {
    return mc_.row_with(i, sc, run, values(i));
  }
  bool records_run_errors() const override { return true; }
  bool checks_artefacts(std::size_t) const override { return study_.artefact_check; }

 private:
  const config::McStudy& study_;
  const McTrials& mc_;
  const std::vector<stats::SubsetPoint>& points_;
  StudyIdentity id_;
};

// g of a row: failure at g <= 0; a trial that threw (outcome error) counts as failed (g = 0).
double margin_g(const config::McStudy& study, const Table& t, std::size_t r) {
  if (t.rows[r][t.col("outcome")] == "error") return 0.0;
  const double v = std::strtod(t.rows[r][t.col(study.design.margin)].c_str(), nullptr);
  bool above = true;
  for (const config::McMargin& m : config::mc_margins())
    if (study.design.margin == m.name) above = m.failure_above;
  // A margin with no value (nan: a smallest normal force without a drive sample) counts as failed.
  if (!std::isfinite(v)) return 0.0;
  return above ? study.design.threshold - v : v - study.design.threshold;
}

}  // namespace

RunSummary run_mc_subset(const config::McStudy& study, const RunOptions& opt) {
  if (opt.shard.count > 1)
    throw InputError("<command line>", "--shard",
                     "design.method subset runs its levels one after another and cannot be sharded; leave --shard out");
  const config::McDesign& d = study.design;
  stats::SubsetOptions so;
  so.samples_per_level = d.samples_per_level;
  so.p0 = d.p0;
  so.max_levels = d.max_levels;
  so.seed = study.seed;
  stats::SubsetSimulation ss(design_parameters(study), so);
  const McTrials columns_of(study, 1);
  make_directory(opt.out);
  const DirLock lock(opt.out, DirLock::Mode::exclusive, "--out", "monte_carlo");
  RunSummary all;
  all.threads = opt.threads;
  std::ostringstream csv;
  csv << "batch,level,chain,step," << columns_of.identity().columns << ",g\n";
  for (std::size_t b = 0; !ss.done(); ++b) {
    const std::vector<stats::SubsetPoint> points = ss.batch();
    const BatchTrials list(study, columns_of, b, points);
    RunOptions bo = opt;
    bo.out = opt.out / "batches" / format("%04zu", b);
    bo.lock = nullptr;
    make_directory(bo.out);
    const RunSummary s = run_shard(list, bo);
    all.ran += s.ran;
    all.resumed += s.resumed;
    all.wall_s += s.wall_s;
    const Table t = make_table(list.identity().columns, s.rows);
    std::vector<double> g;
    std::size_t r = 0;
    for (const auto& [i, row] : s.rows) {
      g.push_back(margin_g(study, t, r));
      csv << b << "," << points[i].level << "," << points[i].chain << "," << points[i].step << "," << row << ","
          << format("%.6g", g.back()) << "\n";
      ++r;
    }
    ss.submit(g);
  }
  const stats::SubsetResult res = ss.result();
  write_file(opt.out / "subset.csv", csv.str());
  std::ostringstream md;
  md << "# Subset simulation: " << study.name << "\n\n"
     << "Study `" << study.source_file << "` (hash " << study.hash << "). The rare failure: " << d.margin
     << " crossing " << format("%g", d.threshold)
     << " (g <= 0; a trial that threw counts as failed). Subset simulation (Au & Beck 2001; "
        "src/stats/include/inpipe/stats/subset.hpp) over ";
  for (std::size_t j = 0; j < d.parameters.size(); ++j)
    md << (j ? ", " : "") << study.parameters[d.parameters[j]].name;
  md << " (the others at their medians), " << d.samples_per_level << " samples per level, p0 = " << format("%g", d.p0)
     << ", at most " << d.max_levels << " levels. Every point runs with one simulation seed (the margin must be a "
        "function of the parameters for the Markov chains), so the estimate is conditional on that sensor-noise "
        "realisation. Every evaluated point is a row of `subset.csv`; batch b's runs are in `batches/NNNN`.\n\n"
     << "**P(failure) = " << format("%.3g", res.probability) << "**, 95 % interval [" << format("%.3g", res.low) << ", "
     << format("%.3g", res.high) << "] (lognormal with the conservative c.o.v. " << format("%.3g", res.cov_upper)
     << "; the uncorrelated-levels c.o.v. is " << format("%.3g", res.cov) << "), from " << res.evaluations
     << " runs" << (res.reached_max_levels ? "; stopped by the level cap (the last level held fewer than p0 N failures)"
                                           : "")
     << ".\n\n| level | threshold b of g | conditional P | chain correlation gamma | c.o.v. |\n|---|---|---|---|---|\n";
  for (std::size_t l = 0; l < res.levels.size(); ++l)
    md << "| " << l << " | " << format("%.4g", res.levels[l].threshold) << " | " << format("%.3g", res.levels[l].probability)
       << " | " << format("%.3g", res.levels[l].gamma) << " | " << format("%.3g", res.levels[l].cov) << " |\n";
  write_file(opt.out / "report.md", md.str());
  write_run_info(opt.out, RunInfo{"monte_carlo", "0/1", &all, {}, static_cast<std::size_t>(res.evaluations)});
  return all;
}

}  // namespace inpipe::study
