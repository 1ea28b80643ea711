#include "inpipe/view/view.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "inpipe/config/load.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/euler.hpp"
#include "inpipe/network/network_mesh.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::view {

namespace embedded {
extern const std::string kThreeJs;
extern const std::string kPage;
}  // namespace embedded

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p, const char* what) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw InputError(p.string(), "", std::string("no ") + what + " here: a run directory written by `inpipe run --out DIR` holds trajectory.csv, resolved.yaml and summary.json");
  std::ifstream f(p, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  if (!f && !f.eof()) throw InputError(p.string(), "", "cannot read the file");
  return o.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') { out.push_back(cur); cur.clear(); }
    else if (c != '\r') cur += c;
  }
  out.push_back(cur);
  return out;
}

// trajectory.csv as columns: every column numeric except `phase`.
nlohmann::json read_trajectory(const fs::path& path) {
  const std::string text = read_file(path, "trajectory.csv");
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw InputError(path.string(), "line 1", "empty file: expected the header of trajectory.csv");
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index[header[i]] = i;
  for (const char* need : {"t_s", "phase", "s_m", "speed_mps", "roll_deg", "pitch_deg", "yaw_deg", "offset_y_mm",
                           "offset_z_mm", "beta1_deg", "beta2_deg", "beta3_deg"})
    if (!index.count(need))
      throw InputError(path.string(), "line 1", std::string("the header has no column '") + need + "' (is this an inpipe trajectory.csv?)");
  std::vector<nlohmann::json> cols(header.size(), nlohmann::json::array());
  int lineno = 1;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw InputError(path.string(), "line " + std::to_string(lineno),
                       "expected " + std::to_string(header.size()) + " comma-separated fields, got " + std::to_string(f.size()));
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (header[i] == "phase") { cols[i].push_back(f[i]); continue; }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || end != f[i].c_str() + f[i].size() || !std::isfinite(v))
        throw InputError(path.string(), "line " + std::to_string(lineno),
                         "column '" + header[i] + "': expected a finite number, got '" + f[i] + "'");
      cols[i].push_back(v);
    }
    ++rows;
  }
  if (rows == 0) throw InputError(path.string(), "", "no samples: the file has a header but no rows");
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < header.size(); ++i) out[header[i]] = std::move(cols[i]);
  return out;
}

// JSON safe inside <script>: no "</" can close the element.
std::string script_safe(std::string s) {
  for (std::size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

void replace_once(std::string& s, const std::string& marker, const std::string& with) {
  const std::size_t p = s.find(marker);
  if (p == std::string::npos) throw std::logic_error("viewer template lacks " + marker);
  s.replace(p, marker.size(), with);
}

std::string file_url(const std::string& path, double t_s) {
  const std::string abs = fs::absolute(path).lexically_normal().string();
  std::string url = "file://";
  static const char* hex = "0123456789ABCDEF";
  for (unsigned char c : abs) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') url += static_cast<char>(c);
    else { url += '%'; url += hex[c >> 4]; url += hex[c & 15]; }
  }
  // Fixed notation: "%g" writes 1e+09, and the page's URLSearchParams reads '+' as a space.
  char q[64];
  std::snprintf(q, sizeof q, "?t=%.6f", t_s);
  return url + q;
}

// Runs chromium with args, stdout to out_file (or /dev/null), a fresh profile, a time limit.
int run_chromium(std::vector<std::string> args, const std::string& out_file) {
  const std::string exe = find_chromium();
  if (exe.empty())
    throw InputError("<command line>", "--png",
                     "needs Chromium, which is not installed: install the Debian package 'chromium' "
                     "(scripts/install-deps.sh does)");
  std::string profile = (fs::temp_directory_path() / "inpipe-chromium-XXXXXX").string();
  if (!::mkdtemp(profile.data())) throw std::runtime_error("cannot create a temporary Chromium profile directory");
  std::vector<std::string> argv = {exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                   "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                   "--disable-sync", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                                   "--hide-scrollbars", "--user-data-dir=" + profile};
  argv.insert(argv.end(), args.begin(), args.end());
  std::cout.flush();  // the child must not inherit (and print again) our buffered output
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    ::setpgid(0, 0);
    const char* out = out_file.empty() ? "/dev/null" : out_file.c_str();
    if (!std::freopen(out, "w", stdout)) ::_exit(126);
    if (!std::freopen("/dev/null", "w", stderr)) ::_exit(126);
    ::execv(exe.c_str(), cargv.data());
    ::_exit(127);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);  // the process group of the Chromium we started
      ::waitpid(pid, &status, 0);
      std::error_code ec;
      fs::remove_all(profile, ec);
      throw std::runtime_error("Chromium did not finish within 60 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::error_code ec;
  fs::remove_all(profile, ec);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}


// ---- Compact arrays for the page: little-endian Float32 / Uint16 / Uint32, base64.
std::string base64(const std::vector<unsigned char>& b) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((b.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < b.size(); i += 3) {
    const unsigned v = b[i] << 16 | (i + 1 < b.size() ? b[i + 1] << 8 : 0) | (i + 2 < b.size() ? b[i + 2] : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < b.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < b.size() ? k[v & 63] : '=';
  }
  return out;
}

void put_u32(std::vector<unsigned char>& b, std::uint32_t u) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<unsigned char>(u >> (8 * k)));
}

std::string float32_b64(const std::vector<double>& v) {
  std::vector<unsigned char> b;
  b.reserve(4 * v.size());
  for (double d : v) {
    const float f = static_cast<float>(d);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put_u32(b, u);
  }
  return base64(b);
}

// A triangle mesh as {"n": triangles, "v": Float32 xyz, "i": indices, "i16": Uint16 (else Uint32)}.
nlohmann::ordered_json packed_mesh(const network::TriangleMesh& m) {
  std::vector<double> v;
  v.reserve(3 * m.vertices_W.size());
  for (const Eigen::Vector3d& p : m.vertices_W) v.insert(v.end(), {p.x(), p.y(), p.z()});
  const bool i16 = m.vertices_W.size() <= 65535;
  std::vector<unsigned char> b;
  b.reserve(m.triangles.size() * 3 * (i16 ? 2 : 4));
  for (const auto& t : m.triangles)
    for (int k : t) {
      const auto u = static_cast<std::uint32_t>(k);
      if (i16) {
        b.push_back(static_cast<unsigned char>(u));
        b.push_back(static_cast<unsigned char>(u >> 8));
      } else {
        put_u32(b, u);
      }
    }
  nlohmann::ordered_json j;
  j["n"] = m.triangles.size();
  j["v"] = float32_b64(v);
  j["i"] = base64(b);
  j["i16"] = i16;
  return j;
}


// Rows kept in the page: at most this many (every k-th row, and the last), so that a long run
// (100 m at 0.1 m/s is 100 000 records at 100 Hz) still gives a page of a few MB. The plots draw
// at most 1000 points a series anyway.
constexpr std::size_t kMaxPageSamples = 6000;

// Keeps every stride-th row of every column, and the last row.
void decimate(nlohmann::json& cols, std::size_t stride) {
  if (stride <= 1) return;
  for (auto it = cols.begin(); it != cols.end(); ++it) {
    nlohmann::json& c = it.value();
    nlohmann::json kept = nlohmann::json::array();
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n; i += stride) kept.push_back(c[i]);
    if ((n - 1) % stride != 0) kept.push_back(c[n - 1]);
    c = std::move(kept);
  }
}

// The scene in world coordinates (network.hpp: y up): the whole network's wall (every branch,
// meshed coarser than the physics' wall), rings to show the motion, the obstacles and sediment
// surfaces exactly where the simulation put them (sim::build_assets), and per sample the body's
// world pose X_WB = X_WP(s) * [offset] * R_PB(Euler 1-2-3), plus where the camera looks from.
nlohmann::ordered_json scene_data(const sim::Assets& a, const nlohmann::json& cols) {
  const config::Scenario& sc = a.scenario;
  const network::CompiledNetwork& net = *a.network;
  const network::Route& route = a.route;
  nlohmann::ordered_json j;
  j["network"] = sc.network ? net.name() : std::string();
  j["route_length_m"] = route.length_m();

  // Wall: 32 around; straights are exact along their axis, so rings there only as the mesher
  // allows at most (2 D); bends and tees as the simulation's (or coarser).
  network::MeshOptions mo;
  const double D = net.min_inner_diameter_m();
  mo.segments_around = 32;
  mo.ring_spacing_m = 1.9 * D;
  mo.bend_ring_spacing_m = std::min(0.5 * D, std::max(sc.pipe.bend_ring_spacing_m, 0.05));
  mo.chunk_length_m = 1000.0;
  network::validate(mo, net, sc.source_file, "pipe");
  nlohmann::ordered_json wall = nlohmann::ordered_json::array();
  for (const network::TriangleMesh& m : network::mesh_network(net, mo)) wall.push_back(packed_mesh(m));
  j["wall"] = std::move(wall);

  // Rings every ~0.25 m along every leg but tee runs (their opening): origin, y_P, z_P, radius.
  std::vector<double> rings;
  auto add_rings = [&](const network::CentrelineLeg& leg) {
    const int n = std::max(1, static_cast<int>(std::ceil(leg.length_m / 0.25 - 1e-9)));
    for (int k = 0; k <= n; ++k) {
      const double t = leg.length_m * k / n;
      const Eigen::Isometry3d X = leg.frame_at(t);
      const Eigen::Vector3d o = X.translation(), y = X.linear().col(1), z = X.linear().col(2);
      rings.insert(rings.end(), {o.x(), o.y(), o.z(), y.x(), y.y(), y.z(), z.x(), z.y(), z.z(), leg.radius_at(t)});
    }
  };
  for (const network::CompiledSegment& seg : net.segments()) {
    if (seg.kind == network::SegmentKind::tee) add_rings(seg.branch_leg);
    else add_rings(seg.leg);
  }
  j["rings"] = float32_b64(rings);

  nlohmann::ordered_json obs = nlohmann::ordered_json::array();
  for (const sim::PlacedObstacle& o : a.obstacles) {
    nlohmann::ordered_json m = packed_mesh(o.mesh_W);
    m["kind"] = obstacles::to_string(o.spec.kind);
    obs.push_back(std::move(m));
  }
  j["obstacles"] = std::move(obs);
  nlohmann::ordered_json sed = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < a.sediment.size(); ++i) {
    const sim::PlacedSediment& d = a.sediment[i];
    const double R = route.radius_at(sc.sediment.at(i).at_s_m);
    nlohmann::ordered_json m = packed_mesh(network::transformed(obstacles::sediment_surface_mesh(*d.octree, R), d.X_WD));
    m["kind"] = obstacles::to_string(d.recipe.kind);
    sed.push_back(std::move(m));
  }
  j["sediment"] = std::move(sed);

  // Per sample: body position (3), quaternion x y z w (4), the route's direction there (3, a chord
  // over +-0.4 m, so the camera turns smoothly through bends and a tee's kink) and a sideways
  // direction for the camera (3: horizontal, or z_P where the route is vertical).
  const auto& S = cols.at("s_m");
  const std::size_t n = S.size();
  const double L = route.length_m();
  std::vector<double> pose;
  pose.reserve(13 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::clamp(S[i].get<double>(), 0.0, L);
    const Eigen::Isometry3d X_WP = route.frame_at(s);
    const Eigen::Vector3d off(0.0, cols.at("offset_y_mm")[i].get<double>() * 1e-3,
                              cols.at("offset_z_mm")[i].get<double>() * 1e-3);
    const Eigen::Matrix3d R_PB = rotation_from_euler123({deg2rad(cols.at("roll_deg")[i].get<double>()),
                                                         deg2rad(cols.at("pitch_deg")[i].get<double>()),
                                                         deg2rad(cols.at("yaw_deg")[i].get<double>())});
    const Eigen::Vector3d p = X_WP * off;
    const Eigen::Quaterniond q(X_WP.linear() * R_PB);
    Eigen::Vector3d ax = route.frame_at(std::min(L, s + 0.4)).translation() - route.frame_at(std::max(0.0, s - 0.4)).translation();
    ax = ax.norm() > 1e-9 ? ax.normalized() : Eigen::Vector3d(X_WP.linear().col(0));
    Eigen::Vector3d side = ax.cross(Eigen::Vector3d::UnitY());
    side = side.norm() > 0.2 ? side.normalized() : Eigen::Vector3d(X_WP.linear().col(2));
    pose.insert(pose.end(), {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), ax.x(), ax.y(), ax.z(), side.x(), side.y(), side.z()});
  }
  j["pose"] = float32_b64(pose);
  return j;
}

}  // namespace

std::string build_html(const std::string& run_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw InputError(run_dir, "", "no such run directory (write one with `inpipe run --out DIR`)");
  const fs::path dir(run_dir);
  nlohmann::ordered_json data;
  const fs::path resolved = dir / "resolved.yaml";
  read_file(resolved, "resolved.yaml");  // a clear message when it is missing
  const config::Scenario sc = config::load_scenario_file(resolved.string());
  const sim::Assets a = sim::build_assets(sc);
  data["name"] = sc.name;
  // summary.json is required like the other two files: a folder without it is not a finished run.
  const fs::path summary = dir / "summary.json";
  const std::string summary_text = read_file(summary, "summary.json");
  try {
    const auto s = nlohmann::json::parse(summary_text);
    if (!s.is_object() || !s.contains("outcome") || !s["outcome"].is_string())
      throw InputError(summary.string(), "outcome", "expected a JSON object with a string 'outcome' (as inpipe run writes)");
    data["outcome"] = s["outcome"];
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary.string(), "", std::string("not valid JSON: ") + e.what());
  }
  data["pipe"] = {{"inner_diameter_m", sc.pipe.inner_diameter_m},
                  {"length_m", sc.pipe.length_m},
                  {"inclination_deg", sc.pipe.inclination_rad * 180.0 / M_PI}};
  const auto& g = a.stance_geometry;
  const auto& w = a.winch.geometry;
  data["robot"] = {{"body_radius_m", a.multibody.body_radius_m},
                   {"body_length_m", a.multibody.body_length_m},
                   {"pivot_radius_m", g.pivot_radius_m},
                   {"pivot_axial_offset_m", g.pivot_axial_offset_m},
                   {"arm_length_m", g.arm_length_m},
                   {"wheel_radius_m", g.wheel_radius_m},
                   {"winch", {{"anchor_from_pivot_m", w.anchor_from_pivot_m},
                              {"anchor_dorsal_offset_m", w.anchor_dorsal_offset_m},
                              {"spool_u_m", w.spool_u_m},
                              {"spool_w_m", w.spool_w_m}}}};
  nlohmann::json cols = read_trajectory(dir / "trajectory.csv");
  const std::size_t rows = cols.at("t_s").size();
  const std::size_t stride = (rows + kMaxPageSamples - 1) / kMaxPageSamples;
  decimate(cols, stride);
  data["samples"] = {{"recorded", rows}, {"stride", std::max<std::size_t>(1, stride)}};
  data["scene"] = scene_data(a, cols);
  data["columns"] = std::move(cols);
  std::string page = embedded::kPage;
  replace_once(page, "@RUN_DATA@", script_safe(data.dump()));
  replace_once(page, "/*@THREE_JS@*/", script_safe(embedded::kThreeJs));
  return page;
}

void write_html(const std::string& run_dir, const std::string& out_file) {
  const std::string html = build_html(run_dir);
  std::ofstream f(out_file, std::ios::binary);
  f << html;
  f.close();
  if (!f) throw InputError(out_file, "--out", "cannot write the file");
}

std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path p = fs::path(d.empty() ? "." : d) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return {};
}

void render_png(const std::string& html_file, const std::string& png_file, double t_s) {
  std::error_code ec;
  fs::remove(png_file, ec);
  const std::string png_abs = fs::absolute(png_file).string();
  run_chromium({"--window-size=1280,800", "--screenshot=" + png_abs, file_url(html_file, t_s)}, "");
  if (!fs::is_regular_file(png_abs, ec) || fs::file_size(png_abs, ec) == 0)
    throw std::runtime_error("Chromium wrote no screenshot to " + png_abs);
}

std::string dump_dom(const std::string& html_file, double t_s) {
  const std::string out = (fs::temp_directory_path() / ("inpipe-dom-" + std::to_string(::getpid()) + ".html")).string();
  run_chromium({"--window-size=1280,800", "--dump-dom", file_url(html_file, t_s)}, out);
  std::ifstream f(out, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  std::error_code ec;
  fs::remove(out, ec);
  return o.str();
}

}  // namespace inpipe::view
