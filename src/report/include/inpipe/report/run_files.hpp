#pragma once
// What a run leaves in its output directory:
//   summary.json     outcome and metrics (one object; wall_time_s is the only non-deterministic field)
//   trajectory.csv   one row per recorded sample (decimated by sim.record_every_ticks)
//   resolved.yaml    the resolved scenario; `inpipe run resolved.yaml` replays the run bit for bit
#include <string>
#include <vector>

#include "inpipe/sim/run.hpp"

namespace inpipe::report {

std::string summary_json(const sim::Assets& assets, const sim::RunResult& r);
// One row per sample, the columns of trajectory_columns() in order.
std::string trajectory_csv(const sim::RunResult& r);

// A column of trajectory.csv: its name in the header, its unit ("deg", "N m"; "0/1" for a flag,
// "code" for an enum's number, "" for text) and what it holds.
struct TrajectoryColumn {
  std::string name, unit, meaning;
};
std::vector<TrajectoryColumn> trajectory_columns();
// A few lines for a person at a terminal.
std::string human_summary(const sim::Assets& assets, const sim::RunResult& r);

// Writes the three files into dir (created if missing). Throws InputError if dir cannot be written.
void write_run_dir(const std::string& dir, const sim::Assets& assets, const sim::RunResult& r,
                   const std::string& resolved_yaml);

}  // namespace inpipe::report
