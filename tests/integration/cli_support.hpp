#pragma once
// Shared by the tests that run the real `inpipe` binary (test_cli, test_network_cli): file
// helpers, shell quoting and the result of one run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace inpipe_test {

namespace fs = std::filesystem;

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// Single-quotes an argument for /bin/sh.
inline std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliResult {
  int exit_code = -1;  // -1: did not exit normally (signal)
  std::string out, err;
  std::string command;
};

inline std::ostream& operator<<(std::ostream& o, const CliResult& r) {
  return o << "command: " << r.command << "\nexit code: " << r.exit_code << "\nstdout:\n"
           << r.out << "\nstderr:\n" << r.err;
}

}  // namespace inpipe_test
