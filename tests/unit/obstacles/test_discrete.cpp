// Discrete obstacles: analytic heights by hand, mesh vertices on the analytic surface, faces within
// the sag bound, normals toward the free bore (checked against the test's own membership of each
// solid), nodules per seed, and every bad input with its key path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "fixtures.hpp"
#include "inpipe/obstacles/discrete.hpp"

namespace inpipe::obstacles {
namespace {

using testing::kR14_m;
constexpr double R = kR14_m;
constexpr int kAround = 64;

ObstacleSpec step(double span_rad, double angle_rad = 0.0) {
  ObstacleSpec s;
  s.kind = ObstacleKind::step;
  s.height_m = 0.012;
  s.length_m = 0.3;
  s.span_rad = span_rad;
  s.angle_rad = angle_rad;
  return s;
}

ObstacleSpec weld_bead() {
  ObstacleSpec s;
  s.kind = ObstacleKind::weld_bead;
  s.height_m = 0.005;  // 3-6 mm beads are allowed by common standards (docs/background.md, pipes and obstacles)
  s.length_m = 0.012;
  return s;
}

ObstacleSpec debris_block(double angle_rad = 0.3) {
  ObstacleSpec s;
  s.kind = ObstacleKind::debris_block;
  s.height_m = 0.04;
  s.length_m = 0.1;
  s.width_m = 0.08;
  s.angle_rad = angle_rad;
  return s;
}

ObstacleSpec nodules(std::uint64_t seed, int count = 25) {
  ObstacleSpec s;
  s.kind = ObstacleKind::nodules;
  s.height_m = 0.015;
  s.length_m = 0.5;
  s.span_rad = 2.0;
  s.angle_rad = 0.2;
  s.count = count;
  s.seed = seed;
  return s;
}

double rho_of(const Eigen::Vector3d& p) { return std::hypot(p.y(), p.z()); }
double angle_of(const Eigen::Vector3d& p) { return std::atan2(p.z(), -p.y()); }  // wall point R(-cos a, sin a)
double wrap(double a) { return a - 2.0 * M_PI * std::round(a / (2.0 * M_PI)); }

// The test's own membership of each solid (the obstacle only, not the wall), written from the
// spec's words, independently of discrete.cpp.
bool in_solid(const ObstacleSpec& s, const Eigen::Vector3d& p) {
  const double x = p.x(), rho = rho_of(p), a = angle_of(p);
  switch (s.kind) {
    case ObstacleKind::step:
      return x >= 0 && x <= s.length_m && rho >= R - s.height_m &&
             (s.span_rad >= 2 * M_PI || std::abs(wrap(a - s.angle_rad)) <= s.span_rad / 2);
    case ObstacleKind::weld_bead: {
      if (x < 0 || x > s.length_m) return false;
      const double u = (x - s.length_m / 2) / (s.length_m / 2);
      return rho >= R - s.height_m * std::sqrt(1 - u * u);
    }
    case ObstacleKind::debris_block: {
      // Coordinates across the radius at the block's angle: c above the wall point, t across.
      const Eigen::Vector3d w(0, -std::cos(s.angle_rad), std::sin(s.angle_rad)), t(0, std::sin(s.angle_rad), std::cos(s.angle_rad));
      const double c = R - p.dot(w), across = p.dot(t);
      return x >= 0 && x <= s.length_m && c >= -kEmbed_m && c <= s.height_m && std::abs(across) <= s.width_m / 2;
    }
    case ObstacleKind::nodules:
      for (const auto& n : nodule_placements(s)) {
        const Eigen::Vector3d c(n.x_m, -R * std::cos(n.angle_rad), R * std::sin(n.angle_rad));
        if ((p - c).norm() <= s.height_m) return true;
      }
      return false;
  }
  return false;
}

// Every mesh vertex inside the bore lies on the analytic surface (to rounding), except nodule
// vertices covered by another nodule, which lie below it. Returns how many were on it.
int expect_vertices_on_surface(const ObstacleSpec& s) {
  const network::TriangleMesh m = obstacle_mesh(s, R, kAround);
  int on = 0;
  for (const Eigen::Vector3d& v : m.vertices_W) {
    const double rho = rho_of(v);
    if (rho >= R) continue;  // embedded in the wall
    const double h_mesh = R - rho, h = obstacle_height_m(s, R, v.x(), angle_of(v));
    if (s.kind == ObstacleKind::nodules && h > h_mesh + 1e-9) continue;  // inside a neighbour
    EXPECT_NEAR(h_mesh, h, 1e-9) << to_string(s.kind) << " vertex " << v.transpose();
    ++on;
  }
  return on;
}

TEST(Discrete, VerticesOnTheAnalyticSurface) {
  EXPECT_EQ(expect_vertices_on_surface(step(2 * M_PI)), 2 * kAround);
  EXPECT_EQ(expect_vertices_on_surface(step(1.0, 2.5)), 2 * (11 + 1));  // ceil(64 / 2pi) = 11 intervals
  EXPECT_EQ(expect_vertices_on_surface(weld_bead()), kAround * (kBeadProfilePoints - 2));
  EXPECT_EQ(expect_vertices_on_surface(debris_block()), 4);
  EXPECT_EQ(expect_vertices_on_surface(debris_block(-2.9)), 4);
  // The dome's top rings are inside the bore; covered ones are skipped.
  EXPECT_GT(expect_vertices_on_surface(nodules(5)), 25 * 20);
}

TEST(Discrete, StepRingInnerRadiusExact) {
  for (const ObstacleSpec& s : {step(2 * M_PI), step(1.0, 2.5), step(0.01, -1.0)}) {
    const network::TriangleMesh m = obstacle_mesh(s, R, kAround);
    int inner = 0;
    for (const Eigen::Vector3d& v : m.vertices_W) {
      const double rho = rho_of(v);
      if (rho < R) {
        EXPECT_NEAR(rho, R - s.height_m, 1e-15);
        ++inner;
      } else {
        EXPECT_NEAR(rho, R + kEmbed_m, 1e-15);  // where it meets the wall: just outside it
      }
      EXPECT_TRUE(v.x() == 0.0 || v.x() == s.length_m);
    }
    EXPECT_GT(inner, 0);
  }
}

// Normals: a little along the normal from each face's centroid is outside the obstacle; a little
// against it is inside the obstacle or the wall. Faces wholly in the wall are skipped.
void expect_normals_face_the_bore(const ObstacleSpec& s) {
  const network::TriangleMesh m = obstacle_mesh(s, R, kAround);
  const double eps = 2.0 * obstacle_mesh_sag_m(s, R, kAround) + 1e-4;
  int checked = 0;
  for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i) {
    const auto& t = m.triangles[i];
    const Eigen::Vector3d c = (m.vertices_W[t[0]] + m.vertices_W[t[1]] + m.vertices_W[t[2]]) / 3.0;
    const Eigen::Vector3d n = network::triangle_normal(m, i);
    ASSERT_TRUE(n.allFinite()) << "degenerate triangle " << i;
    if (s.kind == ObstacleKind::nodules) {
      // Overlapping domes make "outside" ambiguous: check against the triangle's own ball.
      const auto n_at = nodule_placements(s)[i / (kNoduleAround * (2 * kNoduleRings - 1))];
      const Eigen::Vector3d centre(n_at.x_m, -R * std::cos(n_at.angle_rad), R * std::sin(n_at.angle_rad));
      EXPECT_GT(n.dot((c - centre).normalized()), 0.9);
      ++checked;
      continue;
    }
    if (rho_of(c) >= R) continue;
    const Eigen::Vector3d front = c + eps * n, back = c - eps * n;
    EXPECT_FALSE(in_solid(s, front)) << to_string(s.kind) << " triangle " << i;
    EXPECT_TRUE(in_solid(s, back) || rho_of(back) >= R) << to_string(s.kind) << " triangle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(Discrete, NormalsFaceTheBore) {
  expect_normals_face_the_bore(step(2 * M_PI));
  expect_normals_face_the_bore(step(1.0, 2.5));
  expect_normals_face_the_bore(weld_bead());
  expect_normals_face_the_bore(debris_block());
  expect_normals_face_the_bore(nodules(5));
}

// Faces stay within the documented sag of the analytic surface: random points on faces that are
// part of the surface (not end caps or embedded parts) are on the solid's side of it by at most the
// bound.
TEST(Discrete, FacesWithinTheSagBound) {
  Rng rng(4);
  auto face_points = [&](const network::TriangleMesh& m, const std::function<void(const Eigen::Vector3d&, const Eigen::Vector3d&)>& f) {
    for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i) {
      const auto& t = m.triangles[i];
      for (int n = 0; n < 10; ++n) {
        double u = rng.uniform01(), v = rng.uniform01();
        if (u + v > 1) u = 1 - u, v = 1 - v;
        const Eigen::Vector3d p = m.vertices_W[t[0]] + u * (m.vertices_W[t[1]] - m.vertices_W[t[0]]) +
                                  v * (m.vertices_W[t[2]] - m.vertices_W[t[0]]);
        f(p, network::triangle_normal(m, i));
      }
    }
  };
  {  // step: inner faces lie between the ring and its chords
    const ObstacleSpec s = step(2 * M_PI);
    const double sag = obstacle_mesh_sag_m(s, R, kAround);
    EXPECT_NEAR(sag, (R - 0.012) * (1 - std::cos(M_PI / kAround)), 1e-15);
    face_points(obstacle_mesh(s, R, kAround), [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
      if (std::abs(n.x()) > 0.5) return;  // end annuli
      EXPECT_LE(rho_of(p), R - s.height_m + 1e-12);
      EXPECT_GE(rho_of(p), R - s.height_m - sag - 1e-12);
    });
  }
  {  // weld bead: inside the ellipse of revolution by at most the bound (plus kEmbed_m at the ends)
    const ObstacleSpec s = weld_bead();
    const double sag = obstacle_mesh_sag_m(s, R, kAround);
    const double a = s.length_m / 2, b = s.height_m;
    const double x1 = a * (1 - std::cos(M_PI / (kBeadProfilePoints - 1)));  // first interior profile point
    face_points(obstacle_mesh(s, R, kAround), [&](const Eigen::Vector3d& p, const Eigen::Vector3d&) {
      const double h = R - rho_of(p), u = (p.x() - a) / a;
      if (h <= 0) return;
      const bool end_segment = p.x() < x1 || p.x() > s.length_m - x1;
      const double bound = sag + (end_segment ? kEmbed_m : 0.0);
      // Inside the ellipse grown by the around-sag (ring chords are nearer the axis) ...
      const double grown = R * (1 - std::cos(M_PI / kAround));
      EXPECT_LE(u * u * a * a / ((a + grown) * (a + grown)) + h * h / ((b + grown) * (b + grown)), 1.0 + 1e-9);
      // ... and outside the ellipse shrunk by the bound.
      if (a > bound && b > bound) {
        EXPECT_GE(u * u * a * a / ((a - bound) * (a - bound)) + h * h / ((b - bound) * (b - bound)), 1.0 - 1e-9);
      }
    });
  }
  {  // debris block: the top face is exactly the analytic top
    const ObstacleSpec s = debris_block();
    EXPECT_EQ(obstacle_mesh_sag_m(s, R, kAround), 0.0);
    const Eigen::Vector3d w(0, -std::cos(s.angle_rad), std::sin(s.angle_rad));
    face_points(obstacle_mesh(s, R, kAround), [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
      if (n.dot(-w) < 0.99) return;  // the top only
      EXPECT_NEAR(R - rho_of(p), obstacle_height_m(s, R, p.x(), angle_of(p)), 1e-12);
    });
  }
  {  // nodules: each face within the bound inside its own ball
    const ObstacleSpec s = nodules(8, 3);
    const double sag = obstacle_mesh_sag_m(s, R, kAround);
    EXPECT_LT(sag, 0.1 * s.height_m);
    const auto placements = nodule_placements(s);
    const network::TriangleMesh m = obstacle_mesh(s, R, kAround);
    ASSERT_EQ(m.triangles.size(), 3u * 88u);
    int i = 0;
    face_points(m, [&](const Eigen::Vector3d& p, const Eigen::Vector3d&) {
      const auto& n = placements[(i++ / 10) / 88];
      const double d = (p - Eigen::Vector3d(n.x_m, -R * std::cos(n.angle_rad), R * std::sin(n.angle_rad))).norm();
      EXPECT_LE(d, s.height_m + 1e-12);
      EXPECT_GE(d, s.height_m - sag - 1e-12);
    });
  }
}

TEST(Discrete, HeightsByHand) {
  const ObstacleSpec full = step(2 * M_PI);
  EXPECT_EQ(obstacle_height_m(full, R, 0.1, 1.234), 0.012);
  EXPECT_EQ(obstacle_height_m(full, R, 0.0, -3.0), 0.012);   // closed ends
  EXPECT_EQ(obstacle_height_m(full, R, 0.3, 3.0), 0.012);
  EXPECT_EQ(obstacle_height_m(full, R, -0.001, 0.0), 0.0);
  EXPECT_EQ(obstacle_height_m(full, R, 0.301, 0.0), 0.0);
  const ObstacleSpec part = step(1.0, 3.0);  // centred on the crown, wrapping through +-pi
  EXPECT_EQ(obstacle_height_m(part, R, 0.1, -2.9), 0.012);   // 3.0 - 2pi + ... |wrap| = 0.38 < 0.5
  EXPECT_EQ(obstacle_height_m(part, R, 0.1, 2.45), 0.0);     // 0.55 from the centre
  EXPECT_EQ(obstacle_height_m(part, R, 0.1, 2.55), 0.012);

  const ObstacleSpec bead = weld_bead();
  EXPECT_NEAR(obstacle_height_m(bead, R, 0.006, 0.7), 0.005, 1e-15);
  EXPECT_NEAR(obstacle_height_m(bead, R, 0.003, 0.7), 0.005 * std::sqrt(3.0) / 2.0, 1e-15);  // u = -1/2
  EXPECT_EQ(obstacle_height_m(bead, R, 0.0, 0.7), 0.0);
  EXPECT_EQ(obstacle_height_m(bead, R, 0.013, 0.7), 0.0);

  const ObstacleSpec box = debris_block(0.3);
  EXPECT_NEAR(obstacle_height_m(box, R, 0.05, 0.3), 0.04, 1e-15);
  // 0.1 rad off centre: the top plane is R - h = 0.1378 from the axis along the centre radius, so
  // 0.1378 / cos 0.1 = 0.138490... along this one; across, 0.138490 sin 0.1 = 0.01383 < W/2 = 0.04.
  EXPECT_NEAR(obstacle_height_m(box, R, 0.05, 0.4), R - 0.1378 / std::cos(0.1), 1e-15);
  // Across > W/2 beyond tan d = 0.04 / 0.1378, d = 0.2828 rad.
  EXPECT_GT(obstacle_height_m(box, R, 0.05, 0.3 + 0.28), 0.0);
  EXPECT_EQ(obstacle_height_m(box, R, 0.05, 0.3 + 0.29), 0.0);
  EXPECT_EQ(obstacle_height_m(box, R, 0.11, 0.3), 0.0);

  // A single nodule: on its centre line, h; at distance 0.01 along x, sqrt(h^2 - 0.01^2).
  ObstacleSpec one = nodules(1, 1);
  const auto p = nodule_placements(one).front();
  EXPECT_NEAR(obstacle_height_m(one, R, p.x_m, p.angle_rad), 0.015, 1e-15);
  EXPECT_NEAR(obstacle_height_m(one, R, p.x_m + 0.01, p.angle_rad), std::sqrt(0.015 * 0.015 - 0.01 * 0.01), 1e-15);
  EXPECT_EQ(obstacle_height_m(one, R, p.x_m + 0.016, p.angle_rad), 0.0);
  EXPECT_EQ(obstacle_height_m(one, R, p.x_m, p.angle_rad + M_PI), 0.0);
}

TEST(Discrete, NodulesDeterministicPerSeed) {
  const auto a = nodule_placements(nodules(42)), b = nodule_placements(nodules(42)), c = nodule_placements(nodules(43));
  ASSERT_EQ(a.size(), 25u);
  ASSERT_EQ(c.size(), 25u);
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m);
    EXPECT_EQ(a[i].angle_rad, b[i].angle_rad);
    same += a[i].x_m == c[i].x_m || a[i].angle_rad == c[i].angle_rad;
    // Within the length (whole domes) and the span.
    EXPECT_GE(a[i].x_m, 0.015);
    EXPECT_LE(a[i].x_m, 0.5 - 0.015);
    EXPECT_LE(std::abs(a[i].angle_rad - 0.2), 1.0);
  }
  EXPECT_EQ(same, 0);
  const auto ma = obstacle_mesh(nodules(42), R, kAround), mb = obstacle_mesh(nodules(42), R, kAround);
  EXPECT_EQ(ma.vertices_W, mb.vertices_W);
  EXPECT_EQ(ma.triangles, mb.triangles);
  EXPECT_EQ(ma.triangles.size(), 25u * 88u);
  EXPECT_TRUE(nodule_placements(step(1.0)).empty());
}

void expect_error(ObstacleSpec s, const std::function<void(ObstacleSpec&)>& edit, const std::string& key,
                  const std::vector<std::string>& parts) {
  edit(s);
  try {
    validate(s, R, "scenario.yaml", "obstacles[1]");
    ADD_FAILURE() << "accepted; expected an error at " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_EQ(e.key_path(), key);
    for (const auto& part : parts) EXPECT_NE(e.detail().find(part), std::string::npos) << "'" << part << "' not in: " << e.detail();
  }
}

TEST(Discrete, GoodSpecsPass) {
  for (const ObstacleSpec& s : {step(2 * M_PI), step(0.5), weld_bead(), debris_block(), nodules(1)}) {
    EXPECT_NO_THROW(validate(s, R, "f", "obstacles[0]")) << to_string(s.kind);
  }
}

TEST(Discrete, EveryBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ObstacleSpec& s : {step(2 * M_PI), weld_bead(), debris_block(), nodules(1)}) {
    expect_error(s, [](auto& o) { o.height_m = 0.0; }, "obstacles[1].height_m", {"(0, R) = (0, 0.1778) m", "got 0 m"});
    expect_error(s, [](auto& o) { o.height_m = 0.2; }, "obstacles[1].height_m", {"got 0.2 m"});
    expect_error(s, [&](auto& o) { o.height_m = nan; }, "obstacles[1].height_m", {"(0, R)"});
    expect_error(s, [](auto& o) { o.length_m = 0.0; }, "obstacles[1].length_m", {"(0, 20] m", "got 0 m"});
    expect_error(s, [](auto& o) { o.length_m = 25.0; }, "obstacles[1].length_m", {"got 25 m"});
    expect_error(s, [&](auto& o) { o.angle_rad = nan; }, "obstacles[1].angle_rad", {"finite"});
  }
  for (const ObstacleSpec& s : {step(1.0), nodules(1)}) {
    expect_error(s, [](auto& o) { o.span_rad = 0.0; }, "obstacles[1].span_rad", {"(0, 360] deg", "got 0 deg"});
    expect_error(s, [](auto& o) { o.span_rad = 7.0; }, "obstacles[1].span_rad", {"got 401.07"});
    expect_error(s, [&](auto& o) { o.span_rad = nan; }, "obstacles[1].span_rad", {"(0, 360] deg"});
  }
  // Debris: the chord at the top of a 40 mm block is 2 sqrt(0.1778^2 - 0.1378^2) = 0.22472 m.
  expect_error(debris_block(), [](auto& o) { o.width_m = 0.23; }, "obstacles[1].width_m",
               {"(0, 0.224", "stick out of the pipe", "got 0.23 m"});
  expect_error(debris_block(), [](auto& o) { o.width_m = 0.0; }, "obstacles[1].width_m", {"got 0 m"});
  expect_error(debris_block(), [&](auto& o) { o.width_m = nan; }, "obstacles[1].width_m", {"(0, 0.224"});
  EXPECT_NO_THROW(validate([] { auto o = debris_block(); o.width_m = 0.2247; return o; }(), R, "f", "k"));
  // A block as tall as the radius would be outside the pipe.
  expect_error(debris_block(), [](auto& o) { o.height_m = R; }, "obstacles[1].height_m", {"0.1778"});
  expect_error(nodules(1), [](auto& o) { o.count = 0; }, "obstacles[1].count", {"[1, 500]", "got 0"});
  expect_error(nodules(1), [](auto& o) { o.count = 501; }, "obstacles[1].count", {"got 501"});
  expect_error(nodules(1), [](auto& o) { o.length_m = 0.02; }, "obstacles[1].length_m", {"2 x height = 0.03 m", "got 0.02 m"});
  // Invalid specs reaching the geometry are our bug.
  ObstacleSpec bad = step(1.0);
  bad.height_m = 1.0;
  EXPECT_THROW(obstacle_mesh(bad, R, kAround), std::logic_error);
  EXPECT_THROW(obstacle_height_m(bad, R, 0.0, 0.0), std::logic_error);
  EXPECT_THROW(obstacle_mesh(step(1.0), R, 8), std::logic_error);
}

}  // namespace
}  // namespace inpipe::obstacles
