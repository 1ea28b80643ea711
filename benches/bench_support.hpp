#pragma once
// Small helpers shared by the study executables (obstacle_sweep, monte_carlo): CSV fields and the
// path of the inpipe binary that replays a trial.
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace inpipe::bench {

// A CSV field: quoted when it holds a comma, quote or line break ("" doubles a quote).
inline std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The fields of one CSV line written by csv() (quoted fields, doubled quotes).
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(cur);
  return f;
}

// The inpipe binary beside this build's benches/ directory, relative to the working directory
// (build/inpipe for the usual build); "inpipe" when it is not there.
inline std::string inpipe_binary() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "inpipe";
  const fs::path cand = exe.parent_path().parent_path() / "inpipe";
  if (!fs::exists(cand, ec)) return "inpipe";
  const fs::path rel = fs::relative(cand, fs::current_path(ec), ec);
  return ec || rel.empty() ? cand.string() : rel.string();
}

}  // namespace inpipe::bench
