#pragma once
// printf-style formatting into a std::string, for the analysis reports' tables.
#include <string>

namespace inpipe::analysis {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace inpipe::analysis
