#pragma once
// Private to the design module: designs.csv, report.md, plots/ and the reported designs' robot files.
#include <string>
#include <vector>

#include "evaluate.hpp"
#include "inpipe/design/design_study.hpp"

namespace inpipe::design {

void write_outputs(const config::DesignStudy& st, const DesignStudyOptions& opt, const std::vector<Case>& cases,
                   const std::vector<DesignRecord>& designs, const std::string& local_result, std::size_t ran,
                   std::size_t resumed, const std::string& least_change_md = "");

}  // namespace inpipe::design
