#include "inpipe/obstacles/discrete.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/core/rng.hpp"

namespace inpipe::obstacles {

namespace {

// Stream id for nodule positions (derive_seed): unrelated to the dunes' stream for the same seed.
constexpr std::uint64_t kNoduleStream = 0x70DE;
// Slack on closed boundaries so that points computed on a boundary (cos/sin round trips) count.
constexpr double kBoundarySlack = 1e-9;
constexpr double kTwoPi = 2.0 * M_PI;

// Numbers in messages.
std::string num(double value) { return message_number(value); }

struct Problem {
  const char* field;
  std::string what_is_allowed;
};

bool full_ring(const ObstacleSpec& s) {
  return s.kind == ObstacleKind::weld_bead || s.span_rad >= kTwoPi - kBoundarySlack;
}

// Chord of the pipe at height h above the wall (the width of the bore there), m.
double chord_at_height_m(double R, double h) { return 2.0 * std::sqrt(std::max(0.0, R * R - (R - h) * (R - h))); }

std::optional<Problem> first_problem(const ObstacleSpec& s, double R) {
  if (s.kind != ObstacleKind::step && s.kind != ObstacleKind::weld_bead && s.kind != ObstacleKind::debris_block &&
      s.kind != ObstacleKind::nodules) {
    return Problem{"kind", "obstacle kind must be step, weld_bead, debris_block or nodules"};
  }
  if (!(s.height_m > 0.0 && s.height_m < R)) {
    return Problem{"height_m", "obstacle height must be in (0, R) = (0, " + num(R) +
                                   ") m (taller than the pipe's inner radius does not fit in the bore), got " +
                                   num(s.height_m) + " m"};
  }
  if (!(s.length_m > 0.0 && s.length_m <= kMaxObstacleLength_m)) {
    return Problem{"length_m", "obstacle length must be in (0, 20] m, got " + num(s.length_m) + " m"};
  }
  if (!std::isfinite(s.angle_rad)) {
    return Problem{"angle_rad", "angle around the wall must be a finite number (0 = floor), got " + num(s.angle_rad)};
  }
  if (s.kind == ObstacleKind::step || s.kind == ObstacleKind::nodules) {
    if (!(s.span_rad > 0.0 && s.span_rad <= kTwoPi)) {
      return Problem{"span_rad", "angular span must be in (0, 2 pi] rad = (0, 360] deg, got " +
                                     num(s.span_rad * 180.0 / M_PI) + " deg"};
    }
  }
  if (s.kind == ObstacleKind::debris_block) {
    const double chord = chord_at_height_m(R, s.height_m);
    if (!(s.width_m > 0.0 && s.width_m <= chord)) {
      return Problem{"width_m", "debris block width must be in (0, " + num(chord) +
                                    "] m, the pipe's chord at the block's top (height " + num(s.height_m) +
                                    " m); a wider block would stick out of the pipe; got " + num(s.width_m) + " m"};
    }
  }
  if (s.kind == ObstacleKind::nodules) {
    if (!(s.count >= 1 && s.count <= kMaxNodules)) {
      return Problem{"count", "nodule count must be in [1, 500], got " + std::to_string(s.count)};
    }
    if (!(s.length_m >= 2.0 * s.height_m)) {
      return Problem{"length_m", "nodules need length >= 2 x height = " + num(2.0 * s.height_m) +
                                     " m (each dome lies within the length), got " + num(s.length_m) + " m"};
    }
  }
  return std::nullopt;
}

void check_valid(const ObstacleSpec& s, double R, const char* what) {
  check(R > 0.0 && std::isfinite(R), what);
  check(!first_problem(s, R).has_value(), what);
}

// Angle wrapped to [-pi, pi].
double wrap(double a) { return a - kTwoPi * std::round(a / kTwoPi); }

// Unit vector from the axis toward the wall point at angle a, and the direction of increasing a.
Eigen::Vector3d outward(double a) { return Eigen::Vector3d(0.0, -std::cos(a), std::sin(a)); }
Eigen::Vector3d along_angle(double a) { return Eigen::Vector3d(0.0, std::sin(a), std::cos(a)); }
Eigen::Vector3d at(double x, double rho, double a) { return Eigen::Vector3d(x, 0.0, 0.0) + rho * outward(a); }

int add_vertex(network::TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices_W.push_back(p);
  return static_cast<int>(m.vertices_W.size()) - 1;
}

// Triangulates a grid of vertex indices g[u][v]: triangles (a, b, c) and (b, d, c) for
// a = (u, v), b = (u+1, v), c = (u, v+1), d = (u+1, v+1), whose normals are along dP/du x dP/dv.
// Triangles with a repeated vertex (a pole) are left out.
void add_grid(network::TriangleMesh& m, const std::vector<std::vector<int>>& g) {
  for (std::size_t u = 0; u + 1 < g.size(); ++u) {
    for (std::size_t v = 0; v + 1 < g[u].size(); ++v) {
      const int a = g[u][v], b = g[u + 1][v], c = g[u][v + 1], d = g[u + 1][v + 1];
      if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});
      if (b != d && d != c && b != c) m.triangles.push_back({b, d, c});
    }
  }
}

// Angles of the vertices around: a full ring has n distinct angles (the first repeated at the end
// by the callers' grids), a partial span n + 1 from one edge to the other.
std::vector<double> ring_angles(const ObstacleSpec& s, int segments_around, bool full) {
  std::vector<double> a;
  if (full) {
    for (int j = 0; j < segments_around; ++j) a.push_back(s.angle_rad + kTwoPi * j / segments_around);
  } else {
    const int n = std::max(1, static_cast<int>(std::ceil(segments_around * s.span_rad / kTwoPi - 1e-9)));
    for (int j = 0; j <= n; ++j) a.push_back(s.angle_rad - s.span_rad / 2.0 + s.span_rad * j / n);
  }
  return a;
}

// Index grid over angle (u) x something (v); a full ring repeats its first angle at the end.
std::vector<std::vector<int>> around(const std::vector<std::vector<int>>& per_angle, bool full) {
  std::vector<std::vector<int>> g = per_angle;
  if (full) g.push_back(per_angle.front());
  return g;
}

std::vector<std::vector<int>> transpose(const std::vector<std::vector<int>>& g) {
  std::vector<std::vector<int>> t(g.front().size(), std::vector<int>(g.size()));
  for (std::size_t u = 0; u < g.size(); ++u) {
    for (std::size_t v = 0; v < g[u].size(); ++v) t[v][u] = g[u][v];
  }
  return t;
}

void mesh_step(network::TriangleMesh& m, const ObstacleSpec& s, double R, int N) {
  const bool full = full_ring(s);
  const std::vector<double> angles = ring_angles(s, N, full);
  const double r_in = R - s.height_m, r_out = R + kEmbed_m;
  // v[j] = {inner x=0, inner x=L, outer x=0, outer x=L}
  std::vector<std::array<int, 4>> v;
  for (double a : angles) {
    v.push_back({add_vertex(m, at(0.0, r_in, a)), add_vertex(m, at(s.length_m, r_in, a)),
                 add_vertex(m, at(0.0, r_out, a)), add_vertex(m, at(s.length_m, r_out, a))});
  }
  std::vector<std::vector<int>> inner, end_L, end_0;
  for (const auto& q : v) {
    inner.push_back({q[0], q[1]});  // u = angle, v = x: normal toward the axis
    end_L.push_back({q[1], q[3]});  // u = angle, v = radius: normal +x
    end_0.push_back({q[0], q[2]});  // transposed below: u = radius, v = angle: normal -x
  }
  add_grid(m, around(inner, full));
  add_grid(m, around(end_L, full));
  add_grid(m, transpose(around(end_0, full)));
  if (!full) {
    const auto& first = v.front();
    const auto& last = v.back();
    add_grid(m, {{first[0], first[2]}, {first[1], first[3]}});  // u = x, v = radius: normal -along_angle
    add_grid(m, {{last[0], last[1]}, {last[2], last[3]}});      // u = radius, v = x: normal +along_angle
  }
}

void mesh_weld_bead(network::TriangleMesh& m, const ObstacleSpec& s, double R, int N) {
  const std::vector<double> angles = ring_angles(s, N, true);
  std::vector<std::vector<int>> g;  // u = angle, v = profile point (x increasing): normal into the bore
  for (double a : angles) {
    std::vector<int> column;
    for (int k = 0; k < kBeadProfilePoints; ++k) {
      const double theta = M_PI * k / (kBeadProfilePoints - 1);
      const double x = s.length_m / 2.0 * (1.0 - std::cos(theta));
      const bool end = k == 0 || k == kBeadProfilePoints - 1;
      const double rho = end ? R + kEmbed_m : R - s.height_m * std::sin(theta);
      column.push_back(add_vertex(m, at(end ? (k == 0 ? 0.0 : s.length_m) : x, rho, a)));
    }
    g.push_back(column);
  }
  add_grid(m, around(g, true));
}

void mesh_debris_block(network::TriangleMesh& m, const ObstacleSpec& s, double R) {
  const Eigen::Vector3d w = outward(s.angle_rad), t = along_angle(s.angle_rad);
  // (x, t, w) is right-handed: x cross t = w, t cross w = x, w cross x = t.
  int v[2][2][2];  // [x: 0, L][t: -W/2, +W/2][c: top, base]
  for (int ix = 0; ix < 2; ++ix) {
    for (int it = 0; it < 2; ++it) {
      for (int ic = 0; ic < 2; ++ic) {
        const double c = ic == 0 ? s.height_m : -kEmbed_m;  // height above the wall point at angle_rad
        const Eigen::Vector3d p = Eigen::Vector3d(ix == 0 ? 0.0 : s.length_m, 0.0, 0.0) + (R - c) * w +
                                  (it == 0 ? -0.5 : 0.5) * s.width_m * t;
        v[ix][it][ic] = add_vertex(m, p);
      }
    }
  }
  // Each face as a 2 x 2 grid whose dP/du x dP/dv is its outward normal.
  add_grid(m, {{v[0][0][0], v[1][0][0]}, {v[0][1][0], v[1][1][0]}});  // top:  u = t, v = x: -w
  add_grid(m, {{v[0][0][1], v[0][1][1]}, {v[1][0][1], v[1][1][1]}});  // base: u = x, v = t: +w
  add_grid(m, {{v[0][0][0], v[0][1][0]}, {v[0][0][1], v[0][1][1]}});  // x=0:  u = w, v = t: -x
  add_grid(m, {{v[1][0][0], v[1][0][1]}, {v[1][1][0], v[1][1][1]}});  // x=L:  u = t, v = w: +x
  add_grid(m, {{v[0][0][0], v[0][0][1]}, {v[1][0][0], v[1][0][1]}});  // t-:   u = x, v = w: -t
  add_grid(m, {{v[0][1][0], v[1][1][0]}, {v[0][1][1], v[1][1][1]}});  // t+:   u = w, v = x: +t
}

// Polar angle of a dome's lowest ring, from its pole: a little past the equator, so the ring is
// kEmbed_m (at most half the radius, for tiny nodules) below the wall's tangent plane.
double dome_polar_max(double r) { return M_PI / 2.0 + std::asin(std::min(kEmbed_m, r / 2.0) / r); }

void mesh_nodules(network::TriangleMesh& m, const ObstacleSpec& s, double R) {
  const double r = s.height_m;
  const double theta_max = dome_polar_max(r);
  for (const NodulePlacement& n : nodule_placements(s)) {
    const Eigen::Vector3d centre = at(n.x_m, R, n.angle_rad);
    const Eigen::Vector3d e_n = -outward(n.angle_rad), e_x = Eigen::Vector3d::UnitX(), e_t = along_angle(n.angle_rad);
    const int pole = add_vertex(m, centre + r * e_n);
    std::vector<std::vector<int>> g;  // u = around, v = polar angle: normal out of the ball
    for (int q = 0; q < kNoduleAround; ++q) {
      const double phi = kTwoPi * q / kNoduleAround;
      std::vector<int> meridian{pole};
      for (int ring = 1; ring <= kNoduleRings; ++ring) {
        const double theta = theta_max * ring / kNoduleRings;
        meridian.push_back(add_vertex(m, centre + r * (std::cos(theta) * e_n + std::sin(theta) * (std::cos(phi) * e_x +
                                                                                                   std::sin(phi) * e_t))));
      }
      g.push_back(meridian);
    }
    add_grid(m, around(g, true));
  }
}

}  // namespace

void validate(const ObstacleSpec& spec, double pipe_inner_radius_m, const std::string& file,
              const std::string& key_prefix) {
  check(pipe_inner_radius_m > 0.0 && std::isfinite(pipe_inner_radius_m), "validate(ObstacleSpec): radius must be > 0");
  if (const auto problem = first_problem(spec, pipe_inner_radius_m)) {
    const std::string key = key_prefix.empty() ? problem->field : key_prefix + "." + problem->field;
    throw InputError(file, key, problem->what_is_allowed);
  }
}

std::vector<NodulePlacement> nodule_placements(const ObstacleSpec& s) {
  std::vector<NodulePlacement> out;
  if (s.kind != ObstacleKind::nodules) return out;
  check(s.count >= 1 && s.count <= kMaxNodules && s.length_m >= 2.0 * s.height_m, "nodule_placements: invalid spec");
  Rng rng(derive_seed(s.seed, kNoduleStream));
  const double r = s.height_m;
  for (int i = 0; i < s.count; ++i) {
    const double u_x = rng.uniform01(), u_a = rng.uniform01();  // draw order fixed: x, then angle
    out.push_back({r + (s.length_m - 2.0 * r) * u_x, s.angle_rad + s.span_rad * (u_a - 0.5)});
  }
  return out;
}

double obstacle_height_m(const ObstacleSpec& s, double R, double x, double a) {
  check_valid(s, R, "obstacle_height_m: spec is not valid for this radius");
  const double h = s.height_m, L = s.length_m, e = kBoundarySlack;
  const bool in_length = x >= -e && x <= L + e;
  switch (s.kind) {
    case ObstacleKind::step:
      if (!in_length) return 0.0;
      return (full_ring(s) || std::abs(wrap(a - s.angle_rad)) <= s.span_rad / 2.0 + e) ? h : 0.0;
    case ObstacleKind::weld_bead: {
      if (!in_length) return 0.0;
      const double u = std::clamp(2.0 * x / L - 1.0, -1.0, 1.0);
      return h * std::sqrt(std::max(0.0, 1.0 - u * u));
    }
    case ObstacleKind::debris_block: {
      if (!in_length) return 0.0;
      const double d = wrap(a - s.angle_rad);
      // On the radial line at angle a, a point at distance rho from the axis is R - rho cos d above
      // the block's wall point and rho sin d across; the top plane is at R - h above the axis.
      if (!(std::cos(d) > 0.0)) return 0.0;
      const double rho_top = (R - h) / std::cos(d);
      if (!(std::abs(rho_top * std::sin(d)) <= s.width_m / 2.0 + e)) return 0.0;
      return std::max(0.0, R - rho_top);
    }
    case ObstacleKind::nodules: {
      double best = 0.0;
      for (const NodulePlacement& n : nodule_placements(s)) {
        // |(x, rho w(a)) - (x_n, R w(a_n))|^2 <= h^2  <=>  rho^2 - 2 R cos(d) rho + R^2 + dx^2 - h^2 <= 0.
        const double dx = x - n.x_m, d = a - n.angle_rad;
        const double disc = h * h - dx * dx - R * R * std::sin(d) * std::sin(d);
        // cos d <= 0: the ball's chord lies on the far side of the axis, not on this radial line.
        if (disc < 0.0 || !(std::cos(d) > 0.0)) continue;
        const double rho_min = std::max(0.0, R * std::cos(d) - std::sqrt(disc));
        best = std::max(best, R - rho_min);
      }
      return best;
    }
  }
  check(false, "obstacle_height_m: unknown kind");
  return 0.0;
}

network::TriangleMesh obstacle_mesh(const ObstacleSpec& spec, double R, int segments_around) {
  check_valid(spec, R, "obstacle_mesh: spec is not valid for this radius");
  check(segments_around >= 16 && segments_around <= 1024, "obstacle_mesh: segments_around must be in [16, 1024]");
  network::TriangleMesh m;
  switch (spec.kind) {
    case ObstacleKind::step: mesh_step(m, spec, R, segments_around); break;
    case ObstacleKind::weld_bead: mesh_weld_bead(m, spec, R, segments_around); break;
    case ObstacleKind::debris_block: mesh_debris_block(m, spec, R); break;
    case ObstacleKind::nodules: mesh_nodules(m, spec, R); break;
  }
  return m;
}

double obstacle_mesh_sag_m(const ObstacleSpec& s, double R, int segments_around) {
  check_valid(s, R, "obstacle_mesh_sag_m: spec is not valid for this radius");
  check(segments_around >= 16 && segments_around <= 1024, "obstacle_mesh_sag_m: segments_around must be in [16, 1024]");
  switch (s.kind) {
    case ObstacleKind::step: {
      const std::vector<double> a = ring_angles(s, segments_around, full_ring(s));
      const double da = full_ring(s) ? kTwoPi / segments_around : a[1] - a[0];
      return (R - s.height_m) * (1.0 - std::cos(da / 2.0));
    }
    case ObstacleKind::weld_bead:
      return R * (1.0 - std::cos(M_PI / segments_around)) +
             std::max(s.length_m / 2.0, s.height_m) * (1.0 - std::cos(M_PI / (2.0 * (kBeadProfilePoints - 1))));
    case ObstacleKind::debris_block:
      return 0.0;
    case ObstacleKind::nodules: {
      const double dt = dome_polar_max(s.height_m) / kNoduleRings;
      return s.height_m * (1.0 - std::cos(M_PI / kNoduleAround) * std::cos(dt / 2.0));
    }
  }
  return 0.0;
}

}  // namespace inpipe::obstacles
