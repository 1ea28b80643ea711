#pragma once
// report.md of a Monte Carlo directory, made from its metadata and rows alone, so that a merge
// writes the one an unsharded run writes (private to the study module).
#include <filesystem>
#include <string>

#include "inpipe/config/mc_study.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe::study {

// Draws plots into out/plots when gnuplot is on PATH. Nothing in it depends on how the rows were
// made (threads, shards merged, resumes, wall time: run-info.json has those).
// study: the study the rows are of, for its design (sobol, morris: the sensitivity section); null
// for a plain Monte Carlo study (the rows alone make the report).
std::string mc_report(const ShardMeta& meta, const Rows& rows, const std::filesystem::path& out,
                      const config::McStudy* study);

}  // namespace inpipe::study
