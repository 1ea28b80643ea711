// design_study --quick as a user runs it, on benches/studies/design_tiny.yaml: designs.csv and
// report.md the same bytes on 1 and 2 threads and as two merged shards; a resumed run replays the
// stored rows (nothing runs again); the reported robot files load; bad input exits 2 naming the key.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;

const std::string kTool = INPIPE_DESIGN_STUDY;
const std::string kStudy = std::string(INPIPE_SOURCE_DIR) + "/benches/studies/design_tiny.yaml";

fs::path scratch() {
  static const fs::path d = fs::temp_directory_path() / ("inpipe_design_study_" + std::to_string(::getpid()));
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the tool; returns its exit code, its stdout and stderr in `out`.
int run(const std::string& args, std::string* out = nullptr) {
  const fs::path log = scratch() / "log.txt";
  fs::create_directories(scratch());
  const int status = std::system((kTool + " " + args + " > " + log.string() + " 2>&1").c_str());
  if (out) *out = slurp(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One test (one process: ctest runs each test in its own), as each step needs the first run.
TEST(DesignStudyQuick, ThreadsShardsResumeAndRobotFiles) {
  fs::remove_all(scratch());
  std::string log;
  ASSERT_EQ(run(kStudy + " --quick --threads 1 --out " + (scratch() / "one").string(), &log), 0) << log;

  ASSERT_EQ(run(kStudy + " --quick --threads 2 --out " + (scratch() / "two").string(), &log), 0) << log;
  const std::string csv = slurp(scratch() / "one" / "designs.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv, slurp(scratch() / "two" / "designs.csv"));
  EXPECT_EQ(slurp(scratch() / "one" / "report.md"), slurp(scratch() / "two" / "report.md"));
  // Every design is a row: the base design, 2 Sobol points and the NLopt stage's new designs.
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\n0,base,3,0.6,yes,"), std::string::npos) << csv;

  // Two shards of stage 1, merged: the study finishes in the merged directory.
  for (int k = 0; k < 2; ++k)
    ASSERT_EQ(run(kStudy + " --quick --shard " + std::to_string(k) + "/2 --out " + (scratch() / ("s" + std::to_string(k))).string(), &log), 0) << log;
  EXPECT_FALSE(fs::exists(scratch() / "s0" / "designs.csv"));  // a shard writes its stage-1 rows only
  ASSERT_EQ(run("merge " + kStudy + " " + (scratch() / "s0").string() + " " + (scratch() / "s1").string() +
                    " --quick --out " + (scratch() / "merged").string(), &log), 0) << log;
  EXPECT_EQ(slurp(scratch() / "one" / "designs.csv"), slurp(scratch() / "merged" / "designs.csv"));
  EXPECT_EQ(slurp(scratch() / "one" / "report.md"), slurp(scratch() / "merged" / "report.md"));

  // A resume replays the stored rows: nothing runs again.
  const std::string before = slurp(scratch() / "one" / "designs.csv");
  ASSERT_EQ(run(kStudy + " --quick --resume --out " + (scratch() / "one").string(), &log), 0) << log;
  EXPECT_NE(log.find(" 0 trials run"), std::string::npos) << log;
  EXPECT_EQ(before, slurp(scratch() / "one" / "designs.csv"));
  // Without --resume an existing study directory is refused.
  EXPECT_EQ(run(kStudy + " --quick --out " + (scratch() / "one").string(), &log), 2);
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;

  // The reported designs' robot files.
  int files = 0;
  for (const auto& e : fs::directory_iterator(scratch() / "one" / "robots")) {
    const std::string text = slurp(e.path());
    EXPECT_NE(text.find("source: designed"), std::string::npos);
    EXPECT_NE(text.find("design study design_tiny"), std::string::npos);
    ++files;
  }
  EXPECT_GE(files, 1);
  fs::remove_all(scratch() / "one");
  fs::remove_all(scratch() / "two");
  fs::remove_all(scratch() / "merged");
  fs::remove_all(scratch() / "s0");
  fs::remove_all(scratch() / "s1");
}

TEST(DesignStudyBadInput, ExitsTwoNamingTheKey) {
  const fs::path dir = scratch() / "bad";
  fs::create_directories(dir);
  // The bad study goes into the scratch folder, its relative paths made absolute (never into
  // benches/studies, which other tests and the fuzz replay list while they run).
  const fs::path bad = dir / "bad.yaml";
  std::string text = slurp(kStudy);
  const std::string root = INPIPE_SOURCE_DIR;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"base_robot: ../../robots/", "base_robot: " + root + "/robots/"},
                                 {"sweep: design_sweep_", "sweep: " + root + "/benches/studies/design_sweep_"}}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  text += "designs:\n  - {wheel.friction: 0.95}\n";
  {
    std::ofstream o(bad);
    o << text;
  }
  std::string log;
  EXPECT_EQ(run(bad.string() + " --quick --out " + (dir / "x").string(), &log), 2);
  EXPECT_NE(log.find("designs[0].wheel.friction"), std::string::npos) << log;
  fs::remove(bad);
  EXPECT_EQ(run(kStudy + " --shard 2/2 --out " + (dir / "y").string(), &log), 2);
  EXPECT_NE(log.find("--shard"), std::string::npos) << log;
  fs::remove_all(dir);
}

}  // namespace
