// The URDF through `inpipe export urdf` as a user runs it, checked by urdfdom's check_urdf
// (liburdfdom-tools; skipped when it is missing): both robot files alone and with a scenario. The
// header comment names what URDF cannot hold; bad command lines exit 2.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kRepo = INPIPE_SOURCE_DIR;
const std::string kCli = INPIPE_CLI_BINARY;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Result sh(const fs::path& dir, const std::string& cmd) {
  const int st = std::system(("cd '" + dir.string() + "' && " + cmd + " >out.txt 2>err.txt").c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, read(dir / "out.txt"), read(dir / "err.txt")};
}

bool have_check_urdf() { return std::system("command -v check_urdf >/dev/null 2>&1") == 0; }

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("inpipe_urdf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(ExportCli, CheckUrdfAcceptsBothRobotsAloneAndInAScene) {
  if (!have_check_urdf()) GTEST_SKIP() << "check_urdf is not installed (Debian liburdfdom-tools; scripts/install-deps.sh)";
  struct Case {
    std::string robot, scenario, file;
    int links;
  };
  for (const Case& c : {Case{"robots/smartcrawler.yaml", "", "smartcrawler.urdf", 7},
                        Case{"robots/smartcrawler_9in.yaml", "", "smartcrawler_9in.urdf", 7},
                        Case{"robots/smartcrawler.yaml", "benches/scenarios/obstacles_weld_beads.yaml", "smartcrawler.urdf", 9},
                        Case{"robots/smartcrawler_9in.yaml", "benches/scenarios/straight_9in.yaml", "smartcrawler_9in.urdf", 9}}) {
    fs::remove_all(dir_ / "out");
    const std::string cmd = "'" + kCli + "' export urdf '" + kRepo + "/" + c.robot + "'" +
                            (c.scenario.empty() ? "" : " '" + kRepo + "/" + c.scenario + "'") + " --out out";
    Result r = sh(dir_, cmd);
    ASSERT_EQ(r.code, 0) << cmd << "\n" << r.err;
    const fs::path urdf = dir_ / "out" / c.file;
    ASSERT_TRUE(fs::exists(urdf)) << r.out;
    r = sh(dir_, "check_urdf '" + urdf.string() + "'");
    EXPECT_EQ(r.code, 0) << c.robot << " " << c.scenario << "\n" << r.out << r.err;
    // check_urdf prints the tree; every link of the file is in it.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("robot name is: (\\S+)"))) << r.out;
    EXPECT_EQ(m[1].str() + ".urdf", c.file);
    int links = 0;
    for (const char* l : {"base_link", "arm1", "arm2", "arm3", "wheel1", "wheel2", "wheel3", "world", "pipe"})
      if (r.out.find(l) != std::string::npos) ++links;
    EXPECT_EQ(links, c.links) << r.out;
    const std::string text = read(urdf);
    EXPECT_NE(text.find("NOT IN THIS FILE"), std::string::npos);
    EXPECT_NE(text.find("spring"), std::string::npos);
    EXPECT_NE(text.find("strings"), std::string::npos);
    if (!c.scenario.empty()) {
      // Every mesh the file references exists beside it.
      std::size_t refs = 0;
      const std::regex file_re("filename=\"([^\"]+)\"");
      for (std::sregex_iterator it(text.begin(), text.end(), file_re), end; it != end; ++it, ++refs)
        EXPECT_TRUE(fs::exists(dir_ / "out" / (*it)[1].str())) << (*it)[1].str();
      EXPECT_GT(refs, 0u);
    }
  }
}

TEST_F(ExportCli, BadCommandLinesExitTwo) {
  const std::string robot = " '" + kRepo + "/robots/smartcrawler.yaml'";
  for (const std::string& args : std::vector<std::string>{"export step" + robot + " --out o", "export urdf" + robot, "export urdf --out o",
                                 "export mjcf" + robot + " --pipe-in 40 --out o", "export mjcf no_such.yaml --out o",
                                 "export mjcf" + robot + " --wrong --out o"}) {
    const Result r = sh(dir_, "'" + kCli + "' " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("inpipe: error:"), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << args << ": a failed export left its directory";
  }
}

}  // namespace
