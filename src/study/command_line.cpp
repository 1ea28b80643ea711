#include "inpipe/study/command_line.hpp"

#include <cstdlib>

#include "inpipe/core/error.hpp"

namespace inpipe::study {

long parse_integer(const std::string& option, const std::string& value, long lo, long hi) {
  char* end = nullptr;
  const long t = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || t < lo || t > hi)
    throw InputError("<command line>", option,
                     "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got \"" + value + "\"");
  return t;
}

Shard parse_shard(const std::string& option, const std::string& value) {
  const std::size_t slash = value.find('/');
  if (slash == std::string::npos)
    throw InputError("<command line>", option, "must be i/N with 0 <= i < N, got \"" + value + "\"");
  Shard s;
  s.count = static_cast<int>(parse_integer(option, value.substr(slash + 1), 1, 100000));
  s.index = static_cast<int>(parse_integer(option, value.substr(0, slash), 0, s.count - 1));
  return s;
}

int parse_threads(const std::string& option, const std::string& value) {
  return static_cast<int>(parse_integer(option, value, 1, 256));
}

}  // namespace inpipe::study
