#pragma once
// Command-line values shared by the study executables. Errors are InputErrors of the file
// "<command line>" naming the option and what it allows (exit code 2).
#include <string>

#include "inpipe/study/store.hpp"

namespace inpipe::study {

// An integer in [lo, hi], the whole of `value`.
long parse_integer(const std::string& option, const std::string& value, long lo, long hi);
// "i/N" with 1 <= N <= 100000 and 0 <= i < N.
Shard parse_shard(const std::string& option, const std::string& value);
// --threads' value: an integer in [1, 256].
int parse_threads(const std::string& option, const std::string& value);

}  // namespace inpipe::study
