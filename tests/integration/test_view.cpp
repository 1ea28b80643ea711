// `inpipe view` as a user runs it: a short run written with `inpipe run --out DIR --view`, then
// `inpipe view DIR --png shot.png --at 0.5 --status`, which renders the page in headless Chromium.
// The page reports its own state into <div id="status"> (read back through --dump-dom): no
// JavaScript error, meshes drawn, and the colours in the 3-D view; the screenshot is decoded
// (libpng, when the build found it) and must not be a blank canvas.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifdef INPIPE_TEST_HAVE_PNG
#include <png.h>
#endif

namespace {

namespace fs = std::filesystem;

const std::string kBinary = INPIPE_CLI_BINARY;
const std::string kRepo = INPIPE_SOURCE_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int exit_code = -1;
  std::string out, err, command;
};

// Runs the binary in dir; env_prefix like "PATH=/x " goes before it.
Result run_cli(const fs::path& dir, const std::string& args, const std::string& env_prefix = "") {
  Result r;
  r.command = "cd " + sh_quote(dir.string()) + " && " + env_prefix + sh_quote(kBinary) + " " + args + " >out.txt 2>err.txt";
  const int status = std::system(r.command.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(dir / "out.txt");
  r.err = read_text(dir / "err.txt");
  return r;
}

bool have_chromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':'))
    for (const char* name : {"chromium", "chromium-browser"})
      if (!d.empty() && ::access((fs::path(d) / name).c_str(), X_OK) == 0) return true;
  return false;
}

// The page's status line as key=value pairs (from `inpipe view ... --status` output).
std::map<std::string, std::string> page_status(const std::string& out) {
  std::map<std::string, std::string> kv;
  const std::size_t b = out.find("status=");
  if (b == std::string::npos) return kv;
  std::istringstream in(out.substr(b, out.find('\n', b) - b));
  std::string word;
  while (in >> word) {
    const std::size_t eq = word.find('=');
    if (eq != std::string::npos) kv[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return kv;
}

int count_of(const std::map<std::string, std::string>& kv, const std::string& key) {
  const auto it = kv.find(key);
  return it == kv.end() ? -1 : std::stoi(it->second);
}

// The screenshot is a 1280 x 800 PNG whose 3-D view (top-left 780 x 560) is not blank: many
// colours and a spread of brightness.
void expect_rendered_scene(const fs::path& shot) {
  const std::string png = read_text(shot);
  ASSERT_GT(png.size(), 24u) << "no screenshot";
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
#ifdef INPIPE_TEST_HAVE_PNG
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&img, png.data(), png.size())) << img.message;
  img.format = PNG_FORMAT_RGB;
  std::string px(PNG_IMAGE_SIZE(img), '\0');
  ASSERT_TRUE(png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) << img.message;
  EXPECT_EQ(img.width, 1280u);
  EXPECT_EQ(img.height, 800u);
  std::set<int> colours;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (unsigned y = 0; y < std::min(560u, img.height); y += 2)
    for (unsigned x = 0; x < std::min(780u, img.width); x += 2) {
      const unsigned char* p = reinterpret_cast<const unsigned char*>(px.data()) + 3 * (y * img.width + x);
      colours.insert((p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3));
      const double v = (p[0] + p[1] + p[2]) / 3.0;
      sum += v, sum2 += v * v, ++n;
    }
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  EXPECT_GT(colours.size(), 50u) << shot;
  EXPECT_GT(sd, 10.0) << shot << ": mean brightness " << mean;
#else
  EXPECT_GT(png.size(), 30000u) << "the screenshot is suspiciously small for a rendered scene (built without libpng)";
#endif
}

class ViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("inpipe_test_view_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "short.yaml") << "name: view_short\n"
                                       << "robot: {file: " << kRepo << "/robots/smartcrawler.yaml}\n"
                                       << "goal: {distance_m: 0.2}\n"
                                       << "start: {settle_s: 0.2}\n";
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // A run directory at dir_/run (with view.html).
  void make_run(const std::string& scenario = "short.yaml") {
    const Result r = run_cli(dir_, "run " + scenario + " --out run --quiet --view");
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
  }
  fs::path dir_;
};

TEST_F(ViewTest, RunViewWritesOneSelfContainedPage) {
  make_run();
  const std::string html = read_text(dir_ / "run" / "view.html");
  ASSERT_FALSE(html.empty());
  EXPECT_NE(html.find("id=\"run-data\""), std::string::npos);
  EXPECT_NE(html.find("WebGLRenderer"), std::string::npos) << "three.js is not inlined";
  // Nothing to fetch: no external scripts, styles or images.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  // `inpipe view` writes the same page elsewhere with --out.
  const Result r = run_cli(dir_, "view run --out other.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "other.html"), html);
}

TEST_F(ViewTest, ScreenshotShowsTheSceneAndThePageReportsNoError) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  make_run();
  const Result r = run_cli(dir_, "view run --png shot.png --at 0.5 --status");
  ASSERT_EQ(r.exit_code, 0) << r.command << "\nstdout: " << r.out << "\nstderr: " << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("status=(\\w+) meshes=(\\d+) errors=(\\d+) samples=(\\d+) colours=(-?\\d+)")))
      << r.out;
  EXPECT_EQ(m[1].str(), "ok") << r.out;
  EXPECT_GT(std::stoi(m[2].str()), 0) << r.out;
  EXPECT_EQ(std::stoi(m[3].str()), 0) << r.out;
  EXPECT_GT(std::stoi(m[4].str()), 10) << r.out;
  EXPECT_GT(std::stoi(m[5].str()), 20) << "the 3-D view is (nearly) blank: " << r.out;
  const auto kv = page_status(r.out);
  EXPECT_EQ(count_of(kv, "wall_meshes"), 1) << "one straight pipe, one chunk: " << r.out;
  EXPECT_GT(count_of(kv, "wall_triangles"), 100) << r.out;
  EXPECT_EQ(count_of(kv, "obstacle_meshes"), 0) << r.out;
  EXPECT_EQ(count_of(kv, "sediment_meshes"), 0) << r.out;

  const fs::path shot = dir_ / "shot.png";
  expect_rendered_scene(shot);
  // Kept next to the test binary for a person to look at.
  std::error_code ec;
  fs::copy_file(shot, fs::current_path() / "test_view_shot.png", fs::copy_options::overwrite_existing, ec);
}

// A bent network: the wall is the network's (bend included) and the robot is placed by its world
// pose along the route, here on the straight after a 90 deg left bend (1.5D, 14 in: centreline
// radius 0.5334 m, arc 0.8378 m, after 2.5 m), started 1.012 m past the bend's end.
TEST_F(ViewTest, BendNetworkDrawsTheWallAndPlacesTheRobotAlongTheRoute) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  std::ofstream(dir_ / "bend.yaml") << "name: view_bend\n"
                                    << "robot: {file: " << kRepo << "/robots/smartcrawler.yaml}\n"
                                    << "network: {file: " << kRepo << "/pipes/bend_90_1p5D_14in.yaml}\n"
                                    << "goal: {distance_m: 0.2}\n"
                                    << "start: {settle_s: 0.2, axial_position_m: 4.35}\n";
  make_run("bend.yaml");
  const Result r = run_cli(dir_, "view run --png shot.png --at 0.3 --status");
  ASSERT_EQ(r.exit_code, 0) << r.command << "\nstdout: " << r.out << "\nstderr: " << r.err;
  const auto kv = page_status(r.out);
  EXPECT_EQ(kv.count("status") ? kv.at("status") : "", "ok") << r.out;
  EXPECT_EQ(count_of(kv, "errors"), 0) << r.out;
  EXPECT_GE(count_of(kv, "wall_meshes"), 1) << r.out;
  EXPECT_GT(count_of(kv, "wall_triangles"), 1000) << "the bend needs many rings: " << r.out;
  EXPECT_GT(count_of(kv, "colours"), 20) << "the 3-D view is (nearly) blank: " << r.out;
  // World position of the body: x at the bend's centre (2.5 + 0.533 m), z past it to the left
  // (-z: left of +x with y up), about 0.533 + 1.012 m; a page that laid s along x would put it at
  // x = 4.35, z = 0.
  ASSERT_TRUE(kv.count("robot")) << r.out;
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(kv.at("robot").c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << r.out;
  EXPECT_NEAR(x, 2.5 + 0.5334, 0.03) << r.out;
  EXPECT_NEAR(y, 0.0, 0.03) << r.out;
  EXPECT_NEAR(z, -(0.5334 + 1.012), 0.05) << r.out;
  expect_rendered_scene(dir_ / "shot.png");
}

// A weld bead and a sediment mound in front of the robot: both meshes are drawn.
TEST_F(ViewTest, ObstacleAndSedimentAreDrawn) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  std::ofstream(dir_ / "obstacles.yaml") << "name: view_obstacles\n"
                                         << "robot: {file: " << kRepo << "/robots/smartcrawler.yaml}\n"
                                         << "network: {file: " << kRepo << "/pipes/straight_14in.yaml}\n"
                                         << "obstacles:\n  - {file: " << kRepo << "/obstacles/weld_bead_5mm.yaml, at_s_m: 0.9}\n"
                                         << "sediment:\n  - {file: " << kRepo << "/obstacles/mound_30mm_14in.yaml, at_s_m: 1.0}\n"
                                         << "goal: {distance_m: 0.2}\n"
                                         << "start: {settle_s: 0.2}\n";
  make_run("obstacles.yaml");
  const Result r = run_cli(dir_, "view run --png shot.png --at 0.5 --status");
  ASSERT_EQ(r.exit_code, 0) << r.command << "\nstdout: " << r.out << "\nstderr: " << r.err;
  const auto kv = page_status(r.out);
  EXPECT_EQ(kv.count("status") ? kv.at("status") : "", "ok") << r.out;
  EXPECT_EQ(count_of(kv, "errors"), 0) << r.out;
  EXPECT_GE(count_of(kv, "wall_meshes"), 1) << r.out;
  EXPECT_GT(count_of(kv, "wall_triangles"), 100) << r.out;
  EXPECT_EQ(count_of(kv, "obstacle_meshes"), 1) << r.out;
  EXPECT_GT(count_of(kv, "obstacle_triangles"), 100) << r.out;
  EXPECT_EQ(count_of(kv, "sediment_meshes"), 1) << r.out;
  EXPECT_GT(count_of(kv, "sediment_triangles"), 100) << r.out;
  EXPECT_GT(count_of(kv, "colours"), 20) << r.out;
  expect_rendered_scene(dir_ / "shot.png");
  std::error_code ec;
  fs::copy_file(dir_ / "shot.png", fs::current_path() / "test_view_obstacles_shot.png", fs::copy_options::overwrite_existing, ec);
}

// A predictive-rescue run at a crown step (the rescue loop test's case): the page marks each
// activation on the timeline, as many as summary.json counts.
TEST_F(ViewTest, RescueActivationsAreMarkedOnTheTimeline) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  std::ofstream(dir_ / "rescue.yaml") << "name: view_rescue\n"
                                      << "robot: {file: " << kRepo << "/robots/smartcrawler.yaml}\n"
                                      << "network: {file: " << kRepo << "/pipes/straight_14in.yaml}\n"
                                      << "obstacles:\n  - {kind: step, at_s_m: 1.2, height_mm: 10, length_mm: 80, angle_deg: 180, span_deg: 75}\n"
                                      << "goal: {distance_m: 1.5, timeout_s: 25}\n"
                                      << "start: {settle_s: 0.2}\n"
                                      << "rescue: {mode: predictive}\n";
  make_run("rescue.yaml");
  std::ifstream summary(dir_ / "run" / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  const std::string js = text.str();
  const auto at = js.find("\"rescue_activations\": ");
  ASSERT_NE(at, std::string::npos) << js;
  const int activations = std::stoi(js.substr(at + 22));
  ASSERT_GE(activations, 1) << "the crown step should trigger the predictive rescue";
  const Result r = run_cli(dir_, "view run --status --at 5");
  ASSERT_EQ(r.exit_code, 0) << r.command << "\nstdout: " << r.out << "\nstderr: " << r.err;
  const auto kv = page_status(r.out);
  EXPECT_EQ(kv.count("status") ? kv.at("status") : "", "ok") << r.out;
  EXPECT_EQ(count_of(kv, "rescue_markers"), activations) << r.out;
}

TEST_F(ViewTest, BadInputExitsTwoNamingTheFile) {
  Result r = run_cli(dir_, "view no_such_dir");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no_such_dir"), std::string::npos) << r.err;

  make_run();
  fs::copy(dir_ / "run", dir_ / "broken");
  std::ofstream(dir_ / "broken" / "trajectory.csv", std::ios::app) << "1,2,3\n";
  r = run_cli(dir_, "view broken");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("trajectory.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fields"), std::string::npos) << r.err;

  fs::copy(dir_ / "run", dir_ / "nan");
  {
    std::string csv = read_text(dir_ / "nan" / "trajectory.csv");
    const auto second_line = csv.find('\n') + 1;
    csv.replace(second_line, csv.find(',', second_line) - second_line, "abc");
    std::ofstream(dir_ / "nan" / "trajectory.csv", std::ios::binary) << csv;
  }
  r = run_cli(dir_, "view nan");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("abc"), std::string::npos) << r.err;

  fs::copy(dir_ / "run", dir_ / "noyaml");
  fs::remove(dir_ / "noyaml" / "resolved.yaml");
  r = run_cli(dir_, "view noyaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("resolved.yaml"), std::string::npos) << r.err;

  fs::copy(dir_ / "run", dir_ / "nosummary");
  fs::remove(dir_ / "nosummary" / "summary.json");
  fs::remove(dir_ / "nosummary" / "view.html");
  r = run_cli(dir_, "view nosummary");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nosummary" / "view.html"));

  r = run_cli(dir_, "view run --at 1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_cli(dir_, "view run --png x.png --at soon");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

// --at beyond the run's end shows the last frame (the page once read 1e+09 from its URL as NaN and
// showed t = 0); within the run, the frame at or before the time asked for.
TEST_F(ViewTest, AtBeyondTheEndShowsTheLastFrame) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  make_run();
  Result r = run_cli(dir_, "view run --status --at 1e9");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  auto kv = page_status(r.out);
  ASSERT_TRUE(kv.count("t") && kv.count("last_t")) << r.out;
  EXPECT_EQ(kv.at("t"), kv.at("last_t")) << r.out;
  EXPECT_GT(std::stod(kv.at("last_t")), 0.3) << r.out;
  r = run_cli(dir_, "view run --status --at 0.3");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  kv = page_status(r.out);
  EXPECT_NEAR(std::stod(kv.at("t")), 0.3, 0.0101) << r.out;  // records every 10 ms
  EXPECT_EQ(kv.at("debug_line_shown"), "0") << "the self-check line must not be on the page: " << r.out;
}

// The strings where they pull and both lower wheels, seen in the screenshot: a predictive rescue at
// a crown step pulls string 1 (arm 1, the upper arm); at the sample where its tension is largest the
// page must report the string and all three wheels seen by the camera (rays to them hit them first),
// wheels 2 and 3 apart on screen (not one behind the other), and the screenshot must hold red
// pixels where the string is and the tyres' dark pixels around both lower wheels.
TEST_F(ViewTest, StringsAndBothLowerWheelsAreDrawn) {
  if (!have_chromium()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium; scripts/install-deps.sh installs it)";
  std::ofstream(dir_ / "rescue.yaml") << "name: view_strings\n"
                                      << "robot: {file: " << kRepo << "/robots/smartcrawler.yaml}\n"
                                      << "network: {file: " << kRepo << "/pipes/straight_14in.yaml}\n"
                                      << "obstacles:\n  - {kind: step, at_s_m: 1.2, height_mm: 10, length_mm: 80, angle_deg: 180, span_deg: 75}\n"
                                      << "goal: {distance_m: 1.5, timeout_s: 25}\n"
                                      << "start: {settle_s: 0.2}\n"
                                      << "rescue: {mode: predictive}\n";
  make_run("rescue.yaml");
  // The sample with the largest string 1 tension.
  std::ifstream csv(dir_ / "run" / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  const auto col = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const std::size_t t_col = col("t_s"), s_col = col("string1_tension_N");
  ASSERT_LT(s_col, header.size());
  double best_t = -1, best = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream l(line);
    for (std::string c; std::getline(l, c, ',');) f.push_back(c);
    if (f.size() != header.size()) continue;
    if (std::stod(f[s_col]) > best) best = std::stod(f[s_col]), best_t = std::stod(f[t_col]);
  }
  ASSERT_GT(best, 0.0) << "the rescue never pulled string 1";
  char at[32];
  std::snprintf(at, sizeof at, "%.3f", best_t);
  const Result r = run_cli(dir_, std::string("view run --png shot.png --at ") + at + " --status");
  ASSERT_EQ(r.exit_code, 0) << r.command << "\nstdout: " << r.out << "\nstderr: " << r.err;
  const auto kv = page_status(r.out);
  EXPECT_EQ(kv.count("status") ? kv.at("status") : "", "ok") << r.out;
  EXPECT_GE(count_of(kv, "strings_pulling"), 1) << r.out;
  EXPECT_EQ(count_of(kv, "strings_visible"), count_of(kv, "strings_pulling")) << r.out;
  EXPECT_EQ(count_of(kv, "wheels_visible"), 3) << r.out;
  std::vector<std::pair<int, int>> wheels, strings;
  const auto points = [](const std::string& text) {
    std::vector<std::pair<int, int>> p;
    std::stringstream in(text);
    for (std::string xy; std::getline(in, xy, ';');) {
      int x = 0, y = 0;
      if (std::sscanf(xy.c_str(), "%d,%d", &x, &y) == 2) p.emplace_back(x, y);
    }
    return p;
  };
  wheels = points(kv.count("wheel_px") ? kv.at("wheel_px") : "");
  strings = points(kv.count("string_px") ? kv.at("string_px") : "");
  ASSERT_EQ(wheels.size(), 3u) << r.out;
  ASSERT_FALSE(strings.empty()) << r.out;
  const int radius_px = count_of(kv, "wheel_radius_px");
  ASSERT_GT(radius_px, 5) << r.out;
  const double apart = std::hypot(wheels[1].first - wheels[2].first, wheels[1].second - wheels[2].second);
  EXPECT_GT(apart, 2.0 * radius_px) << "wheels 2 and 3 overlap on screen: " << r.out;
  std::error_code ec;
  fs::copy_file(dir_ / "shot.png", fs::current_path() / "test_view_strings_shot.png", fs::copy_options::overwrite_existing, ec);
#ifdef INPIPE_TEST_HAVE_PNG
  const std::string png = read_text(dir_ / "shot.png");
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&img, png.data(), png.size())) << img.message;
  img.format = PNG_FORMAT_RGB;
  std::string px(PNG_IMAGE_SIZE(img), '\0');
  ASSERT_TRUE(png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) << img.message;
  const auto count = [&](std::pair<int, int> c, int half, auto&& is) {
    int n = 0;
    for (int y = std::max(0, c.second - half); y <= std::min<int>(img.height - 1, c.second + half); ++y)
      for (int x = std::max(0, c.first - half); x <= std::min<int>(img.width - 1, c.first + half); ++x) {
        const auto* p = reinterpret_cast<const unsigned char*>(px.data()) + 3 * (y * img.width + x);
        if (is(p[0], p[1], p[2])) ++n;
      }
    return n;
  };
  const auto red = [](int R, int G, int B) { return R > 160 && G < 90 && B < 90; };
  const auto tyre = [](int R, int G, int B) { return R < 80 && G < 80 && B < 80 && std::abs(R - B) < 25; };
  for (const auto& s : strings) EXPECT_GT(count(s, 3, red), 0) << "no red string pixel near " << s.first << "," << s.second;
  for (int w : {1, 2})
    EXPECT_GT(count(wheels[w], radius_px, tyre), radius_px) << "wheel " << w + 1 << ": too few tyre pixels around "
                                                            << wheels[w].first << "," << wheels[w].second;
#endif
}

TEST_F(ViewTest, MissingChromiumExitsTwoNamingThePackage) {
  make_run();
  fs::create_directories(dir_ / "emptybin");
  const Result r = run_cli(dir_, "view run --png shot.png", "PATH=" + sh_quote((dir_ / "emptybin").string()) + " ");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("chromium"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "shot.png"));
}

}  // namespace
