// The negotiation gate (ctest label `negotiation`): benches/obstacle_sweep runs
// tests/negotiation/gate.yaml (fixed study seed 2026, 4 seeds per point) and every row of its
// sweep.csv must hold exactly the counts below.
//
// How the counts were measured: `build/benches/obstacle_sweep tests/negotiation/gate.yaml
// --threads 2` on main on 2026-12-14 (36 trials, 21 s); re-measured on 2026-12-17 after the
// predictive look-ahead began starting each query from the previous answer and skipping the
// first-cell height (heights are then another 1 mm bracket of the same truth): the counts are
// unchanged (with the hint alone one predictive 6 mm bead trial ended `timeout`, not `stuck`: the
// bead's bracket straddles the 7 mm prediction threshold), and again with seeds paired across the
// rescue modes (the same noise draws in every mode): unchanged. Before that, the 432-trial default study
// (benches/studies/default.yaml, 8 seeds per point) had shown the same picture with more seeds:
// mound 10 mm 8/8 in every mode, mound 25 mm off 0/8, reactive 0/8, predictive 8/8, weld bead 6 mm
// 0/8 (stuck) in every mode. Re-measured on 2026-12-21 at the new default contact (analytic wall,
// direct solve, creep lateral law; issue 16): the 25 mm mound moved from 0/4 (unstable:4) to 4/4
// with the stabilizer alone and with the reactive rescue, as docs/physics-findings.md §3.2
// predicted (the rigid-Coulomb wedge no longer uses up the lower wheels' traction); every other
// count is unchanged. What they guard:
//  - the stabilizer alone negotiates the 10 mm and 25 mm mounds under the floor wheel, in every mode;
//  - a 6 mm weld bead is lost in every mode (the finding of docs/physics-findings.md §8-§9).
// At the new default the gate has no point where the rescue modes differ (the 25 mm mound was it).
// The sweep's output is deterministic in the seeds, so a changed count means obstacle negotiation
// changed: the change must say why and update these numbers with the new measurement.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Expected {
  const char* obstacle;
  int height_mm;
  const char* rescue;
  int trials, negotiated;
  const char* failures;  // "kind:count ..." of every failed trial ("" when none failed)
};

const Expected kGate[] = {
    {"sediment_mound", 10, "off", 4, 4, ""},
    {"sediment_mound", 10, "reactive", 4, 4, ""},
    {"sediment_mound", 10, "predictive", 4, 4, ""},
    {"sediment_mound", 25, "off", 4, 4, ""},
    {"sediment_mound", 25, "reactive", 4, 4, ""},
    {"sediment_mound", 25, "predictive", 4, 4, ""},
    {"weld_bead", 6, "off", 4, 0, "stuck:4"},
    {"weld_bead", 6, "reactive", 4, 0, "stuck:4"},
    {"weld_bead", 6, "predictive", 4, 0, "stuck:4"},
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  std::string x;
  while (std::getline(in, x, ',')) f.push_back(x);
  return f;
}

TEST(Negotiation, GateCountsAreExactlyAsMeasured) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("inpipe_negotiation_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string("'") + INPIPE_SWEEP_BINARY + "' '" + INPIPE_SOURCE_DIR +
                          "/tests/negotiation/gate.yaml' --threads 2 --out '" + dir.string() + "' >'" +
                          (fs::path(::testing::TempDir()) / "negotiation.log").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;

  std::ifstream in(dir / "sweep.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"obstacle", "height_mm", "rescue", "trials", "negotiated", "stuck", "unstable",
                           "lost_contact", "timeout", "physics_fault"})
    ASSERT_TRUE(col.count(need)) << "sweep.csv has no column " << need;
  std::map<std::tuple<std::string, int, std::string>, std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    const auto f = split(line);
    rows[{f[col["obstacle"]], std::stoi(f[col["height_mm"]]), f[col["rescue"]]}] = f;
  }
  EXPECT_EQ(rows.size(), std::size(kGate));
  for (const Expected& e : kGate) {
    SCOPED_TRACE(std::string(e.obstacle) + " " + std::to_string(e.height_mm) + " mm, rescue " + e.rescue);
    const auto it = rows.find({e.obstacle, e.height_mm, e.rescue});
    ASSERT_NE(it, rows.end());
    const auto& f = it->second;
    EXPECT_EQ(std::stoi(f[col["trials"]]), e.trials);
    EXPECT_EQ(std::stoi(f[col["negotiated"]]), e.negotiated);
    std::istringstream failures(e.failures);
    int failed = 0;
    for (std::string kv; failures >> kv;) {
      const std::size_t colon = kv.find(':');
      ASSERT_NE(colon, std::string::npos) << kv;
      const std::string kind = kv.substr(0, colon);
      ASSERT_TRUE(col.count(kind)) << kind;
      EXPECT_EQ(std::stoi(f[col[kind]]), std::stoi(kv.substr(colon + 1))) << kind;
      failed += std::stoi(kv.substr(colon + 1));
    }
    EXPECT_EQ(failed, e.trials - e.negotiated) << "the listed failures must account for every failed trial";
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
