#pragma once
// Shared by the tests that run the real `inpipe` binary (test_cli, test_network_cli): file
// helpers, shell quoting and the result of one run.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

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

// A fresh, empty directory for the running test: TempDir/<prefix>_<suite>_<test>_<pid> (ctest runs
// the cases in parallel processes).
inline fs::path fresh_test_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / (prefix + "_" + std::string(info->test_suite_name()) + "_" +
                                                         info->name() + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a shell command in `dir`, its stdout and stderr captured through files there.
inline CliResult run_shell_in(const fs::path& dir, const std::string& cmd) {
  CliResult r;
  r.command = cmd;
  const std::string full = "cd " + sh_quote(dir.string()) + " && " + cmd + " >out.txt 2>err.txt";
  const int status = std::system(full.c_str());
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(dir / "out.txt");
  r.err = read_text(dir / "err.txt");
  return r;
}

}  // namespace inpipe_test
