// Pipe networks, routes, discrete obstacles and sediment deposits as a user gives them to the real
// `inpipe` binary. Contract (src/cli/main.cpp, core/error.hpp): bad input exits 2 with
// "inpipe: error: FILE: KEY.PATH: message" on stderr, where FILE is the file that holds the bad
// entry (a network file, a sediment recipe, the scenario), KEY.PATH the entry's path in it, and the
// message says what is allowed and what was given.
//
// Every test writes its own fixtures (scenario, network, recipe, octree) into its own temporary
// directory and runs the binary there. Nearly all cases fail while loading, before any simulation.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const std::string kBinary = INPIPE_CLI_BINARY;
const std::string kRepo = INPIPE_SOURCE_DIR;
const std::string kRobot = kRepo + "/robots/smartcrawler.yaml";

using namespace inpipe_test;

// A tee network: a copy of pipes/tee_14x12in.yaml whose 12 in branch has a second, 12x10 in tee
// (`side_tee`) on it. Route {tee: run} passes `tee` only; {tee: branch} reaches `side_tee` too.
const char* kTeeNetwork = R"(name: tee_14x12in_copy
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 12
    branch_segments:
      - {kind: straight, length_m: 2.5}
      - kind: tee
        id: side_tee
        run_length_m: 0.8
        branch_length_m: 0.5
        branch_angle_deg: 90
        branch: right
        branch_inner_diameter_in: 10
        branch_segments:
          - {kind: straight, length_m: 1}
      - {kind: straight, length_m: 1}
  - {kind: straight, length_m: 2.5}
)";

// A 14 in mound recipe body (the map under `sediment:`).
std::string mound_recipe(double resolution_mm, double height_mm, const std::string& extra = "") {
  std::ostringstream o;
  o << "sediment:\n  kind: mound\n  pipe_inner_diameter_in: 14\n  resolution_mm: " << resolution_mm
    << "\n  length_m: 0.3\n  height_mm: " << height_mm << "\n  width_mm: 200\n" << extra;
  return o.str();
}

class NetworkCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("inpipe_netcli");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept on failure, for a look at the files
  }

  // Runs `inpipe ARGS...` in this test's directory, stdout and stderr to files.
  CliResult run(const std::vector<std::string>& args) {
    const int n = ++calls_;
    const fs::path out = dir_ / ("call" + std::to_string(n) + ".stdout");
    const fs::path err = dir_ / ("call" + std::to_string(n) + ".stderr");
    CliResult r;
    r.command = sh_quote(kBinary);
    for (const auto& a : args) r.command += " " + sh_quote(a);
    const std::string shell = "cd " + sh_quote(dir_.string()) + " && " + r.command + " >" + sh_quote(out.string()) +
                              " 2>" + sh_quote(err.string()) + " </dev/null";
    const int status = std::system(shell.c_str());
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  // Writes `text` to `name` in this test's directory; returns its absolute path.
  std::string write(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return (dir_ / name).string();
  }

  // A scenario in this test's directory: the repository's robot (absolute path), a 0.2 m goal and
  // a 0.2 s settle from s = 0.5 m, then `body` (network, route, sediment, obstacles, ...).
  std::string scenario(const std::string& body, const std::string& name = "scenario.yaml") {
    return write(name, "name: network_cli\nrobot: {file: " + kRobot +
                           "}\ngoal: {distance_m: 0.2, speed_mps: 0.2, timeout_s: 10}\n"
                           "start: {axial_position_m: 0.5, settle_s: 0.2}\n" +
                           body);
  }

  // Bad input given to `inpipe run SCENARIO --out DIR --quiet`: exit 2, nothing on stdout, no
  // output directory, and stderr starts with "inpipe: error: FILE: KEY" (`key` is the entry's path
  // as the file spells it, e.g. "obstacles[0].height_mm: ", or a prefix of it) and contains each of
  // `says` (what is allowed, the offending value; values may be stated in SI, then followed by the
  // value as the file gives it: "got 0.18 m (given as 180 mm)") and none of `never`.
  void expect_bad_run(const std::string& scenario_file, const std::string& file, const std::string& key,
                      const std::vector<std::string>& says, const std::vector<std::string>& never = {}) {
    const fs::path out_dir = dir_ / "out_of_a_bad_run";
    const CliResult r = run({"run", scenario_file, "--out", out_dir.string(), "--quiet"});
    expect_bad(r, file, key, says, never);
    EXPECT_FALSE(fs::exists(out_dir)) << "a bad run wrote " << out_dir;
  }

  void expect_bad(const CliResult& r, const std::string& file, const std::string& key,
                  const std::vector<std::string>& says, const std::vector<std::string>& never = {}) {
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    const std::string names = "inpipe: error: " + file + ": " + key;
    EXPECT_EQ(r.err.rfind(names, 0), 0u) << "stderr should start with: " << names << "\n" << r;
    EXPECT_EQ(r.err.find(": : "), std::string::npos) << "no empty key-path field\n" << r;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line on stderr\n" << r;
    for (const auto& s : says) EXPECT_NE(r.err.find(s), std::string::npos) << "stderr should say: " << s << "\n" << r;
    for (const auto& s : never) EXPECT_EQ(r.err.find(s), std::string::npos) << "stderr should not say: " << s << "\n" << r;
  }

  // Writes recipe `name` (with `octree: OCTREE`) and builds its octree with `inpipe sediment build`.
  std::string build_recipe(const std::string& name, const std::string& recipe, const std::string& octree) {
    const std::string path = write(name, recipe + "octree: " + octree + "\n");
    const CliResult r = run({"sediment", "build", path});
    EXPECT_EQ(r.exit_code, 0) << r;
    EXPECT_TRUE(fs::is_regular_file(dir_ / octree)) << r;
    EXPECT_EQ(r.err, "") << "nothing on stderr (OctoMap's own writer prints \" done.\")\n" << r;
    return path;
  }

  // A scenario placing recipe file `recipe` at s = 2 m of pipes/straight_14in.yaml.
  std::string scenario_with_recipe(const std::string& recipe) {
    return scenario("network: {file: " + kRepo + "/pipes/straight_14in.yaml}\nsediment:\n  - {file: " + recipe +
                    ", at_s_m: 2}\n");
  }

  fs::path dir_;
  int calls_ = 0;
};

// ---- Good path -------------------------------------------------------------------------------------

TEST_F(NetworkCli, InlineNetworkObstacleAndSedimentRun) {
  const std::string s = scenario(R"(network:
  inline:
    name: small
    inner_diameter_in: 14
    segments:
      - {kind: straight, length_m: 2.5}
      - {kind: bend, id: bend, angle_deg: 45, radius_D: 3, turn: left}
      - {kind: straight, length_m: 2, expect_inner_diameter_in: 14, expect_inclination_deg: 0}
obstacles:
  - {kind: weld_bead, at_s_m: 1.5, height_mm: 5, length_mm: 10}
sediment:
  - inline: {kind: mound, pipe_inner_diameter_in: 14, resolution_mm: 10, length_m: 0.3, height_mm: 30, width_mm: 200}
    at_s_m: 2
)");
  const fs::path out = dir_ / "out";
  const CliResult r = run({"run", s, "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "") << r;
  nlohmann::json j = nlohmann::json::parse(read_text(out / "summary.json"), nullptr, false);
  ASSERT_TRUE(j.is_object()) << read_text(out / "summary.json");
  EXPECT_TRUE(j.value("outcome", nlohmann::json()).is_string()) << j;
  EXPECT_GT(j.value("sim_time_s", 0.0), 0.0) << j;
}

TEST_F(NetworkCli, SedimentCheckAcceptsAFreshlyBuiltOctree) {
  const std::string recipe = build_recipe("mound.yaml", mound_recipe(5, 15), "mound.bt");
  const CliResult r = run({"sediment", "check", recipe});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("matches its recipe"), std::string::npos) << r;
  EXPECT_EQ(r.err, "") << r;
}

// ---- 1. A bend tighter than the pipe ---------------------------------------------------------------

TEST_F(NetworkCli, BendRadiusBelowTheInnerRadiusNamesTheNetworkFile) {
  const std::string net = write("tight_bend.yaml", R"(name: tight_bend
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_m: 0.15, turn: left}
  - {kind: straight, length_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[1].radius_m: ", {"greater than the pipe's inner radius 0.1778 m", "got 0.15 m"});
}

// A network whose last leg crosses its first straight (a square loop of 1.5 D bends): refused with
// both segments, where they meet and the clearance they need; nothing runs.
TEST_F(NetworkCli, SelfIntersectingNetworkNamesBothSegmentsAndTheClearance) {
  const std::string net = write("loop.yaml", R"(name: loop
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2}
  - {kind: bend, angle_deg: 90, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 1}
  - {kind: bend, angle_deg: 90, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 1}
  - {kind: bend, angle_deg: 90, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 3}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[6]: ",
                 {"the pipes cross: segments[6] (straight6) and segments[0] (straight0) come within 0 m",
                  "at (0.4666, 0, 0) m on the first and (0.4666, 0, 0) m on the second",
                  "need 0.40005 m between the centrelines there"});
}

// The same bend given in inner diameters: the error names radius_D, the key the file gives (network::
// validate names it bend_radius_m, the NetworkSpec's field).
TEST_F(NetworkCli, BendRadiusInDiametersBelowTheInnerRadiusNamesRadiusD) {
  const std::string net = write("tight_bend_D.yaml", R"(name: tight_bend_D
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 0.4, turn: left}
  - {kind: straight, length_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  // 0.4 x 14 in = 0.14224 m; the message states it in m.
  expect_bad_run(s, net, "segments[1].radius_D: ",
                 {"greater than the pipe's inner radius 0.1778 m", "got 0.14224 m (given as 0.4 D)"});
}

// A bend in a tee's branch chain: the path runs through branch_segments, as the file spells it
// (network::validate's own path is segments[1].branch[1].bend_radius_m).
TEST_F(NetworkCli, BendInABranchChainNamesBranchSegmentsAndRadiusD) {
  const std::string net = write("branch_bend.yaml", R"(name: branch_bend
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 10
    branch_segments:
      - {kind: straight, length_m: 1}
      - {kind: bend, angle_deg: 90, radius_D: 0.4, turn: up}
  - {kind: straight, length_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\nroute: {tee: run}\n");
  // 0.4 x 10 in = 0.1016 m against the branch's inner radius 0.127 m.
  expect_bad_run(s, net, "segments[1].branch_segments[1].radius_D: ",
                 {"greater than the pipe's inner radius 0.127 m", "got 0.1016 m (given as 0.4 D)"});
}

// ---- 1b. Tees that do not fit -----------------------------------------------------------------------

// A 14 in branch on a 14 in run: larger than a tee's branch may be. The file gives the diameter in
// inches and the error names branch_inner_diameter_in (network::validate: ..._m).
TEST_F(NetworkCli, TeeBranchDiameterInInchesTooLargeNamesTheInchKey) {
  const std::string net = write("equal_tee.yaml", R"(name: equal_tee
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: tee, id: tee, run_length_m: 1.2, branch_length_m: 0.8, branch_angle_deg: 90, branch: left,
     branch_inner_diameter_in: 14}
  - {kind: straight, length_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\nroute: {tee: run}\n");
  expect_bad_run(s, net, "segments[1].branch_inner_diameter_in: ",
                 {"tee branch inner diameter must be at most", "got 0.3556 m = 14 in"}, {"given as"});
}

// The same in a second tee inside the first tee's branch chain, given inline in the scenario.
TEST_F(NetworkCli, NestedTeeBranchDiameterInInchesTooLargeNamesTheInlineKey) {
  std::string net = kTeeNetwork;
  const std::string from = "branch: right\n        branch_inner_diameter_in: 10";
  net.replace(net.find(from), from.size(), "branch: right\n        branch_inner_diameter_in: 12");
  std::string inlined;  // kTeeNetwork indented under network.inline
  std::istringstream lines(net);
  for (std::string line; std::getline(lines, line);) inlined += "    " + line + "\n";
  const std::string s = scenario("network:\n  inline:\n" + inlined + "route: {tee: branch, side_tee: run}\n");
  expect_bad_run(s, s, "network.inline.segments[1].branch_segments[1].branch_inner_diameter_in: ",
                 {"tee branch inner diameter must be at most", "got 0.3048 m = 12 in"});
}

TEST_F(NetworkCli, TeeBranchAngleInDegreesOutOfRangeNamesTheDegreeKey) {
  std::string net = kTeeNetwork;
  net.replace(net.find("branch_angle_deg: 90"), 20, "branch_angle_deg: 30");
  const std::string s = scenario("network: {file: " + write("tee_30.yaml", net) + "}\nroute: {tee: run}\n");
  expect_bad_run(s, (dir_ / "tee_30.yaml").string(), "segments[1].branch_angle_deg: ",
                 {"tee branch angle must be in [45, 90] deg", "got 30 deg"});
}

// A tee's run length is run_length_m in the file (network::validate: the segment's length_m).
TEST_F(NetworkCli, TeeRunTooShortNamesRunLength) {
  std::string net = kTeeNetwork;
  net.replace(net.find("run_length_m: 0.8"), 17, "run_length_m: 0.2");
  const std::string s = scenario("network: {file: " + write("short_run.yaml", net) + "}\nroute: {tee: run}\n");
  expect_bad_run(s, (dir_ / "short_run.yaml").string(), "segments[1].run_length_m: ",
                 {"tee run length must be at least", "got 0.2 m"});
}

TEST_F(NetworkCli, ReducerToADiameterInInchesOutOfRangeNamesTheInchKey) {
  const std::string net = write("reducer_8in.yaml", R"(name: reducer_8in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: reducer, length_m: 0.3, to_inner_diameter_in: 8}
  - {kind: straight, length_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[1].to_inner_diameter_in: ",
                 {"reducer end inner diameter must be in [9, 22] in", "8 in"});
}

// ---- 2. Segments that do not join ------------------------------------------------------------------

TEST_F(NetworkCli, ExpectedInnerDiameterThatTheChainDoesNotArriveWith) {
  const std::string net = write("no_join_diameter.yaml", R"(name: no_join_diameter
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5, expect_inner_diameter_in: 12}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[1].expect_inner_diameter_in: ",
                 {"segments do not join", "14 in", "expects 0.3048 m = 12 in", "reducer"}, {"given as"});
}

TEST_F(NetworkCli, ExpectedInclinationThatTheChainDoesNotArriveWith) {
  const std::string net = write("no_join_inclination.yaml", R"(name: no_join_inclination
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: 30}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[1].expect_inclination_deg: ",
                 {"segments do not join", "inclination 0 deg", "expects 30 deg"});
}

// ---- 3. An obstacle outside the pipe ---------------------------------------------------------------

TEST_F(NetworkCli, ObstacleBeyondTheRoutesEnd) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 7, height_mm: 5, length_mm: 10}\n");
  expect_bad_run(s, s, "obstacles[0].at_s_m: ", {"weld_bead", "s = [7.0", "outside the route [0, 6.0"});
}

TEST_F(NetworkCli, DebrisBlockWiderThanTheBore) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: debris_block, at_s_m: 2, height_mm: 40, length_mm: 80, "
                                 "width_mm: 300, angle_deg: 0}\n");
  expect_bad_run(s, s, "obstacles[0].width_mm: ", {"debris block width must be in (0, 0.22", "got 0.3 m (given as 300 mm)"});
}

// ---- 4. An obstacle taller than the bore allows ----------------------------------------------------

TEST_F(NetworkCli, WeldBeadAsTallAsTheInnerRadius) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 2, height_mm: 180, length_mm: 10}\n");
  expect_bad_run(s, s, "obstacles[0].height_mm: ", {"(0, R) = (0, 0.1778) m", "got 0.18 m (given as 180 mm)"});
}

// A step given height_mm: 500 in a 14 in pipe: the error names height_mm, the key the file gives
// (obstacles::validate names it height_m); the message states the value in m.
TEST_F(NetworkCli, ObstacleHeightInMillimetresTallerThanTheBoreNamesHeightMm) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 1.5, height_mm: 5, length_mm: 10}\n"
                                 "  - {kind: step, at_s_m: 2, height_mm: 500, length_mm: 100, angle_deg: 0, span_deg: 90}\n");
  expect_bad_run(s, s, "obstacles[1].height_mm: ",
                 {"obstacle height must be in (0, R) = (0, 0.1778) m", "got 0.5 m (given as 500 mm)"});
}

// Given in SI, the key stays height_m.
TEST_F(NetworkCli, ObstacleHeightInMetresTallerThanTheBoreNamesHeightM) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 2, height_m: 0.5, length_m: 0.01}\n");
  expect_bad_run(s, s, "obstacles[0].height_m: ", {"(0, R) = (0, 0.1778) m", "got 0.5 m"}, {"given as"});
}

// The same bead from an obstacles/*.yaml file: the bad entry is in that file, at obstacle.height_mm.
TEST_F(NetworkCli, WeldBeadFromAFileAsTallAsTheInnerRadiusNamesTheObstacleFile) {
  const std::string bead = write("tall_bead.yaml", "obstacle: {kind: weld_bead, height_mm: 180, length_mm: 10}\n");
  const std::string s = scenario("network: {file: " + kRepo + "/pipes/straight_14in.yaml}\nobstacles:\n  - {file: " +
                                 bead + ", at_s_m: 2}\n");
  expect_bad_run(s, bead, "obstacle.height_mm: ", {"(0, R) = (0, 0.1778) m", "got 0.18 m (given as 180 mm)"});
}

TEST_F(NetworkCli, SedimentRecipeAsTallAsTheInnerRadiusNamesTheRecipe) {
  const std::string recipe = write("tall_mound.yaml", mound_recipe(5, 180) + "octree: tall_mound.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "sediment.height_mm: ",
                 {"deposit height must be in (0, R) = (0, 0.1778) m", "got 0.18 m (given as 180 mm)"});
}

// `inpipe sediment build` checks the recipe before building: the same error, the same key.
TEST_F(NetworkCli, SedimentBuildOfATooTallRecipeNamesHeightMm) {
  const std::string recipe = write("tall_mound.yaml", mound_recipe(5, 500) + "octree: tall_mound.bt\n");
  const CliResult r = run({"sediment", "build", recipe});
  expect_bad(r, recipe, "sediment.height_mm: ",
             {"deposit height must be in (0, R) = (0, 0.1778) m", "got 0.5 m (given as 500 mm)"});
  EXPECT_FALSE(fs::exists(dir_ / "tall_mound.bt"));
}

// An inline deposit given height_mm taller than the bore: the scenario's sediment[0].inline.height_mm.
TEST_F(NetworkCli, InlineDepositHeightInMillimetresTooTallNamesHeightMm) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "sediment:\n  - inline: {kind: bed, pipe_inner_diameter_in: 14, resolution_mm: 5, "
                                 "length_m: 1, height_mm: 200, ramp_m: 0.3}\n    at_s_m: 2\n");
  expect_bad_run(s, s, "sediment[0].inline.height_mm: ",
                 {"deposit height must be in (0, R) = (0, 0.1778) m", "got 0.2 m (given as 200 mm)"});
}

// A deposit thinner than two voxels, its resolution given in mm: the second height check, the same key.
TEST_F(NetworkCli, InlineDepositThinnerThanTwoVoxelsNamesHeightMm) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "sediment:\n  - inline: {kind: mound, pipe_inner_diameter_in: 14, resolution_mm: 10, "
                                 "length_m: 0.3, height_mm: 15, width_mm: 200}\n    at_s_m: 2\n");
  expect_bad_run(s, s, "sediment[0].inline.height_mm: ",
                 {"at least 2 x the resolution = 0.02 m", "got 0.015 m (given as 15 mm)"});
}

// ---- 5. Octree files -------------------------------------------------------------------------------

TEST_F(NetworkCli, MissingOctree) {
  const std::string recipe = write("mound.yaml", mound_recipe(5, 15) + "octree: nowhere.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "octree: ", {(dir_ / "nowhere.bt").string(), "does not exist"});
}

TEST_F(NetworkCli, GarbageOctree) {
  write("garbage.bt", std::string("\x00\xff\x13garbage, not an octree\n\x7f", 27));
  const std::string recipe = write("mound.yaml", mound_recipe(5, 15) + "octree: garbage.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "octree: ",
                 {(dir_ / "garbage.bt").string(), "is not a valid OctoMap binary octree (.bt)"});
}

TEST_F(NetworkCli, TruncatedOctree) {
  build_recipe("built.yaml", mound_recipe(5, 15), "built.bt");
  const std::string bytes = read_text(dir_ / "built.bt");
  ASSERT_GT(bytes.size(), 200u);
  write("truncated.bt", bytes.substr(0, bytes.size() / 2));
  const std::string recipe = write("mound.yaml", mound_recipe(5, 15) + "octree: truncated.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "octree: ",
                 {(dir_ / "truncated.bt").string(), "is not a valid OctoMap binary octree (.bt)"});
}

TEST_F(NetworkCli, OctreeOfAnotherResolution) {
  build_recipe("at_5mm.yaml", mound_recipe(5, 30), "at_5mm.bt");
  const std::string recipe = write("at_10mm.yaml", mound_recipe(10, 30) + "octree: at_5mm.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "octree: ",
                 {(dir_ / "at_5mm.bt").string(), "has resolution 0.005 m, the recipe's is 0.01 m",
                  "regenerate it from the recipe: inpipe sediment build " + recipe},
                 {"build_sediment_octree", "write_sediment_octree"});
}

TEST_F(NetworkCli, OctreeWhoseContentsDifferFromItsRecipe) {
  build_recipe("h15.yaml", mound_recipe(5, 15), "h15.bt");
  const std::string recipe = write("h14.yaml", mound_recipe(5, 14) + "octree: h15.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "octree: ",
                 {(dir_ / "h15.bt").string(), "contents differ from the recipe",
                  "regenerate it from the recipe: inpipe sediment build " + recipe},
                 {"build_sediment_octree", "write_sediment_octree"});
  // The command the message gives mends it.
  ASSERT_EQ(run({"sediment", "build", recipe}).exit_code, 0);
  EXPECT_EQ(run({"sediment", "check", recipe}).exit_code, 0);
}

// ---- 6. Routes -------------------------------------------------------------------------------------

// The entry is named as the scenario's route map spells it: route.side_tee.
TEST_F(NetworkCli, RouteNamingATeeThatTheRouteDoesNotReach) {
  const std::string net = write("tee_copy.yaml", kTeeNetwork);
  const std::string s = scenario("network: {file: " + net + "}\nroute: {tee: run, side_tee: branch}\n");
  expect_bad_run(s, s, "route.side_tee: ", {"must name a tee on the route (\"tee\")", "\"side_tee\"", "does not reach"});
}

// The key is the scenario's route map, where the entry route.side_tee is to be added.
TEST_F(NetworkCli, TeeOnTheRouteWithoutAChoice) {
  const std::string net = write("tee_copy.yaml", kTeeNetwork);
  const std::string s = scenario("network: {file: " + net + "}\nroute: {tee: branch}\n");
  const CliResult r = run({"run", s, "--out", (dir_ / "out").string(), "--quiet"});
  expect_bad(r, s, "route", {"\"side_tee\"", "segments[1].branch[1]", "run or branch"});
  const bool names_route_entry = r.err.rfind("inpipe: error: " + s + ": route: ", 0) == 0 ||
                                 r.err.rfind("inpipe: error: " + s + ": route.side_tee: ", 0) == 0;
  EXPECT_TRUE(names_route_entry) << "the key path should be route or route.side_tee\n" << r;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// ---- 7. Deposits and obstacles that do not fit where they are placed -------------------------------

TEST_F(NetworkCli, DepositFor14InchPipePlacedIn18InchPipe) {
  build_recipe("mound.yaml", mound_recipe(5, 15), "mound.bt");
  const std::string recipe = (dir_ / "mound.yaml").string();
  const std::string s = scenario("network: {file: " + kRepo + "/pipes/straight_18in.yaml}\nsediment:\n  - {file: " +
                                 recipe + ", at_s_m: 2}\n");
  expect_bad_run(s, recipe, "sediment.pipe_inner_diameter_in: ",
                 {"made for a pipe of inner diameter 0.3556", "sediment[0]", "inner diameter is 0.4572", s});
}

TEST_F(NetworkCli, ObstacleAcrossABend) {
  // pipes/bend_90_1p5D_14in.yaml: straight [0, 2.5] m, then the bend; the bead spans [2.45, 2.55] m.
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/bend_90_1p5D_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 2.45, height_mm: 5, length_mm: 100}\n");
  expect_bad_run(s, s, "obstacles[0].at_s_m: ", {"2.45", "2.55", "not inside one straight segment", "straight"});
}

// ---- 8. Unknown keys -------------------------------------------------------------------------------

TEST_F(NetworkCli, UnknownKeyInASegment) {
  const std::string net = write("typo.yaml", R"(name: typo
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: straight, lenght_m: 2.5}
)");
  const std::string s = scenario("network: {file: " + net + "}\n");
  expect_bad_run(s, net, "segments[1].lenght_m: ", {"unknown key", "allowed keys are:", "length_m", "expect_inclination_deg"});
}

TEST_F(NetworkCli, UnknownKeyInAnObstacle) {
  const std::string s = scenario("network: {file: " + kRepo +
                                 "/pipes/straight_14in.yaml}\n"
                                 "obstacles:\n  - {kind: weld_bead, at_s_m: 2, height_mm: 5, length_mm: 10, "
                                 "hieght_mm: 6}\n");
  expect_bad_run(s, s, "obstacles[0].hieght_mm: ", {"unknown key", "allowed keys are:", "height_mm", "at_s_m"});
}

TEST_F(NetworkCli, UnknownKeyInARecipe) {
  const std::string recipe = write("mound.yaml", mound_recipe(5, 15, "  colour: brown\n") + "octree: mound.bt\n");
  expect_bad_run(scenario_with_recipe(recipe), recipe, "sediment.colour: ",
                 {"unknown key", "allowed keys are:", "resolution_mm", "width_mm"});
}

}  // namespace
