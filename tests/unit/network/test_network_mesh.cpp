// The network mesh: hand-counted small cases and brute-force properties (orientation, no
// degenerate triangles, no cracks, the tee's opening), never compared with the code's own output.
#include <gtest/gtest.h>

#include "segments.hpp"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "inpipe/core/error.hpp"
#include "inpipe/network/network_mesh.hpp"

namespace inpipe::network {
namespace {

using testing::bend;
using testing::reducer;
using testing::straight;

constexpr double kIn = 0.0254;
constexpr double kDeg = M_PI / 180.0;

SegmentSpec tee(double run_m, double branch_d_m, double angle_deg, double toward_rad, double branch_m,
                std::vector<SegmentSpec> branch = {}) {
  SegmentSpec s;
  s.kind = SegmentKind::tee;
  s.id = "t";
  s.length_m = run_m;
  s.branch_inner_diameter_m = branch_d_m;
  s.branch_angle_rad = angle_deg * kDeg;
  s.branch_toward_rad = toward_rad;
  s.branch_length_m = branch_m;
  s.branch = std::move(branch);
  return s;
}

double area(const TriangleMesh& m, const std::array<int, 3>& t) {
  return 0.5 * (m.vertices_W[t[1]] - m.vertices_W[t[0]]).cross(m.vertices_W[t[2]] - m.vertices_W[t[0]]).norm();
}

// Distance from p to the infinite line through o along unit u, and the position along it.
std::pair<double, double> to_line(const Eigen::Vector3d& p, const Eigen::Vector3d& o, const Eigen::Vector3d& u) {
  const double along = u.dot(p - o);
  return {(p - o - along * u).norm(), along};
}

// Moller-Trumbore: the ray parameter in [0, t_max] where o + t dir meets the triangle, if any.
std::optional<double> hit(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_max, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-18) return std::nullopt;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = dir.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(q) / det;
  if (t < 0.0 || t > t_max) return std::nullopt;
  return t;
}

std::optional<double> first_hit(const std::vector<TriangleMesh>& meshes, const Eigen::Vector3d& o,
                                const Eigen::Vector3d& dir, double t_max) {
  std::optional<double> best;
  for (const auto& m : meshes) {
    for (const auto& t : m.triangles) {
      const auto h = hit(o, dir, t_max, m.vertices_W[t[0]], m.vertices_W[t[1]], m.vertices_W[t[2]]);
      if (h && (!best || *h < *best)) best = h;
    }
  }
  return best;
}

// All chunks merged by exact vertex position.
struct Merged {
  std::vector<Eigen::Vector3d> pos;
  std::vector<std::array<int, 3>> tris;
};
Merged merge(const std::vector<TriangleMesh>& meshes) {
  Merged out;
  std::map<std::tuple<double, double, double>, int> id_of;
  for (const auto& m : meshes) {
    std::vector<int> g(m.vertices_W.size());
    for (size_t i = 0; i < m.vertices_W.size(); ++i) {
      const auto& v = m.vertices_W[i];
      const auto [it, inserted] = id_of.emplace(std::make_tuple(v.x(), v.y(), v.z()), int(out.pos.size()));
      if (inserted) out.pos.push_back(v);
      g[i] = it->second;
    }
    for (const auto& t : m.triangles) out.tris.push_back({g[t[0]], g[t[1]], g[t[2]]});
  }
  return out;
}

// --- a hand-counted case: 1 m straight + 90 deg bend, 16 around ---

TEST(NetworkMesh, StraightThenBendCountsAndARingVertexByHand) {
  NetworkSpec spec;
  spec.inner_diameter_m = 14 * kIn;  // R = 0.1778
  const double Rb = 1.5 * 14 * kIn;  // 0.5334
  spec.segments = {straight(1.0), bend(90, Rb, -M_PI / 2)};
  validate(spec, "t", "network");
  const CompiledNetwork net(spec);
  MeshOptions o;
  o.segments_around = 16;
  o.ring_spacing_m = 0.25;       // 1 m: 4 intervals
  o.bend_ring_spacing_m = 0.05;  // arc 0.5334 pi / 2 = 0.83786 m: ceil(16.76) = 17 intervals
  o.chunk_length_m = 100.0;      // one chunk
  validate(o, net, "t", "mesh");
  const auto meshes = mesh_network(net, o);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].vertices_W.size(), 22u * 16u);  // 1 + 4 + 17 rings
  EXPECT_EQ(meshes[0].triangles.size(), 21u * 32u);
  // Rings 0-4 are the straight's; ring 4 + k is the bend's ring k. Ring 4 + 10 is at phi = (10/17)(pi/2) into the bend;
  // its centre is (1 + Rb sin phi, 0, -Rb (1 - cos phi)) and y_P is still world y: vertex 0 is R above it, vertex 4 (90
  // deg toward z_P) is R along z_P = (sin phi, 0, cos phi).
  const double phi = 10.0 / 17.0 * M_PI / 2;
  const Eigen::Vector3d c(1 + Rb * std::sin(phi), 0, -Rb * (1 - std::cos(phi)));
  const Eigen::Vector3d v0 = meshes[0].vertices_W[14 * 16 + 0], v4 = meshes[0].vertices_W[14 * 16 + 4];
  EXPECT_NEAR((v0 - (c + Eigen::Vector3d(0, 0.1778, 0))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v4 - (c + 0.1778 * Eigen::Vector3d(std::sin(phi), 0, std::cos(phi)))).norm(), 0.0, 1e-12);
}

TEST(NetworkMesh, ChunksFollowTheChunkLength) {
  NetworkSpec spec;
  spec.inner_diameter_m = 14 * kIn;
  spec.segments = {straight(30.0), bend(90, 3 * 14 * kIn, M_PI / 2), straight(30.0)};
  validate(spec, "t", "network");
  const CompiledNetwork net(spec);
  MeshOptions o;  // 64 around, 0.25 / 0.05 m, 1 m chunks
  const auto meshes = mesh_network(net, o);
  // 60 m + 1.68 m of bend in about 1 m chunks.
  EXPECT_GE(meshes.size(), 60u);
  EXPECT_LE(meshes.size(), 63u);
  for (const auto& m : meshes) {
    Eigen::AlignedBox3d box;
    for (const auto& v : m.vertices_W) box.extend(v);
    EXPECT_LT(box.diagonal().norm(), 1.5 + 2 * 0.1778 * 1.5);  // about one chunk long, plus the pipe
  }
}

TEST(NetworkMesh, BadOptions) {
  NetworkSpec spec;
  spec.inner_diameter_m = 14 * kIn;
  spec.segments = {straight(2.0), reducer(0.3, 10 * kIn)};
  validate(spec, "t", "network");
  const CompiledNetwork net(spec);
  MeshOptions o;
  o.bend_ring_spacing_m = 0.2;  // > 10 in / 2 = 0.127
  try {
    validate(o, net, "s.yaml", "mesh");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "mesh.bend_ring_spacing_m");
    EXPECT_NE(e.detail().find("(0, 0.127] m, got 0.2 m"), std::string::npos) << e.detail();
  }
  EXPECT_THROW(mesh_network(net, o), std::logic_error);
}

// --- properties over networks with every kind of segment ---

struct MeshCase {
  std::string name;
  NetworkSpec spec;
  MeshOptions options;
  int open_ends;
};
void PrintTo(const MeshCase& c, std::ostream* os) { *os << c.name; }

MeshCase all_kinds(int n_around) {
  MeshCase c;
  c.name = "all_kinds_" + std::to_string(n_around);
  c.spec.inner_diameter_m = 14 * kIn;
  c.spec.origin_W = Eigen::Vector3d(2, 1, -3);
  c.spec.heading_rad = 20 * kDeg;
  c.spec.inclination_rad = 5 * kDeg;
  // 12 in run with a 10 in branch at 60 deg to the right, whose chain turns up.
  c.spec.segments = {straight(1.0),
                     bend(90, 1.5 * 14 * kIn, -M_PI / 2),
                     straight(0.6),
                     reducer(0.3, 12 * kIn),
                     bend(45, 3 * 12 * kIn, M_PI / 4),
                     tee(1.0, 10 * kIn, 60, M_PI / 2, 0.4, {straight(0.5), bend(90, 1.5 * 10 * kIn, 0.0)}),
                     straight(0.7)};
  c.options.segments_around = n_around;
  c.options.chunk_length_m = 0.5;
  c.open_ends = 3;
  return c;
}

// A tee after a 0.8 m straight from the origin along +x, then a 0.6 m straight; the branch chain
// is a 0.3 m straight or empty.
MeshCase tee_case(const std::string& name, double run_d_in, double branch_d_in, double angle_deg, double toward_rad,
                  int n_around, bool empty_branch) {
  MeshCase c;
  c.name = name;
  c.spec.inner_diameter_m = run_d_in * kIn;
  const double R = run_d_in * kIn / 2, r = branch_d_in * kIn / 2, beta = angle_deg * kDeg;
  const double run = 2 * ((R * std::cos(beta) + r) / std::sin(beta) + 0.6 * r);
  const double branch = (R + r * std::cos(beta)) / std::sin(beta) + 0.3;
  c.spec.segments = {straight(0.8),
                     tee(run, branch_d_in * kIn, angle_deg, toward_rad, branch,
                         empty_branch ? std::vector<SegmentSpec>{} : std::vector<SegmentSpec>{straight(0.3)}),
                     straight(0.6)};
  c.options.segments_around = n_around;
  c.open_ends = 3;
  return c;
}

// Window rows half a branch diameter apart next to a 256-vertex curve: long outer edges close to a
// finely sampled, curving inner loop (where zipping by polar angle alone inverts triangles).
MeshCase coarse_window_tee() {
  MeshCase c = tee_case("tee_90_coarse_window_n256", 14, 12.5, 90, 1.0, 256, false);
  c.options.bend_ring_spacing_m = 0.5 * 12.5 * kIn;
  return c;
}

std::vector<MeshCase> cases() {
  return {all_kinds(64),
          all_kinds(16),
          tee_case("tee_90_up_14_10_n64", 14, 10, 90, 0.0, 64, false),
          tee_case("tee_90_up_14_10_n16", 14, 10, 90, 0.0, 16, true),
          tee_case("tee_45_ratio089_n64", 14, 12.5, 45, -2.0, 64, false),
          tee_case("tee_45_ratio089_n16", 14, 12.5, 45, -2.0, 16, true),
          tee_case("tee_60_right_22_9_n64", 22, 9, 60, M_PI / 2, 64, false),
          tee_case("tee_75_down_9in_n32", 11, 9, 75, M_PI, 32, false),
          coarse_window_tee(),
          // Near-equal tees at the validation limit (branch 0.97 of the run's bore; network.cpp
          // kMaxBranchToRunDiameter) and the 13.5 in branch of pipes/tee_14x13p5in.yaml.
          tee_case("tee_90_left_14x13p5_n64", 14, 13.5, 90, -M_PI / 2, 64, false),
          tee_case("tee_90_up_ratio097_n16", 14, 0.97 * 14, 90, 0.0, 16, true),
          tee_case("tee_45_ratio097_22in_n16", 22, 0.97 * 22, 45, 0.7, 16, false),
          tee_case("tee_60_ratio097_10in_n32", 10, 0.97 * 10, 60, -2.0, 32, false),
          tee_case("tee_75_ratio097_18in_n64", 18, 0.97 * 18, 75, M_PI / 2, 64, false)};
}

class NetworkMeshProperties : public ::testing::TestWithParam<MeshCase> {
 protected:
  void SetUp() override {
    validate(GetParam().spec, "t", "network");
    net_.emplace(GetParam().spec);
    validate(GetParam().options, *net_, "t", "mesh");
    meshes_ = mesh_network(*net_, GetParam().options);
    N_ = GetParam().options.segments_around;
  }

  // The local centreline point a wall point should face: the network's nearest centreline point,
  // except on a tee, where a point on the run's cylinder faces the run's axis and any other the
  // branch's.
  Eigen::Vector3d facing_point(const std::array<Eigen::Vector3d, 3>& tri) const {
    const Eigen::Vector3d centroid = (tri[0] + tri[1] + tri[2]) / 3.0;
    const CentrelinePoint c = net_->nearest_on_centreline(centroid);
    const CompiledSegment& seg = net_->segments()[c.segment];
    if (seg.kind != SegmentKind::tee) return c.point_W;
    const Eigen::Vector3d o = seg.leg.X_W_begin.translation(), x = seg.leg.X_W_begin.linear().col(0);
    bool on_run = true;
    for (const auto& v : tri) on_run = on_run && std::abs(to_line(v, o, x).first - seg.leg.radius_begin_m) < 1e-9;
    if (on_run) return o + x.dot(centroid - o) * x;
    const auto& b = seg.branch_leg;
    return b.frame_at(b.nearest_t(centroid, 0.0, b.length_m)).translation();
  }

  std::optional<CompiledNetwork> net_;
  std::vector<TriangleMesh> meshes_;
  int N_ = 0;
};

TEST_P(NetworkMeshProperties, EveryNormalPointsTowardTheLocalCentreline) {
  double worst = 2.0;
  for (const auto& m : meshes_) {
    for (int i = 0; i < int(m.triangles.size()); ++i) {
      const auto& t = m.triangles[i];
      const std::array<Eigen::Vector3d, 3> tri{m.vertices_W[t[0]], m.vertices_W[t[1]], m.vertices_W[t[2]]};
      const Eigen::Vector3d centroid = (tri[0] + tri[1] + tri[2]) / 3.0;
      const Eigen::Vector3d toward = (facing_point(tri) - centroid).normalized();
      const double cosine = triangle_normal(m, i).dot(toward);
      worst = std::min(worst, cosine);
    }
  }
  // Grid quads face the axis to within half a segment plus the reducer's cone angle; the tee's
  // cut strips and stub are triangulated for facing (network_mesh.cpp).
  EXPECT_GT(worst, 0.75) << "worst cosine " << worst;
  std::cout << "[figures] " << GetParam().name << ": worst facing cosine " << worst << "\n";
}

TEST_P(NetworkMeshProperties, NoDegenerateTriangles) {
  double smallest = INFINITY;
  for (const auto& m : meshes_) {
    for (const auto& t : m.triangles) {
      EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
      smallest = std::min(smallest, area(m, t));
    }
  }
  // Typical triangles are ~1e-4 m^2; a sliver of 1e-7 m^2 would still be a problem for nothing,
  // but a zero-area one breaks contact normals.
  EXPECT_GT(smallest, 1e-7) << smallest;
}

TEST_P(NetworkMeshProperties, EveryVertexIsOnTheWall) {
  for (const auto& m : meshes_) {
    for (const auto& p : m.vertices_W) {
      const CentrelinePoint c = net_->nearest_on_centreline(p);
      const CompiledSegment& seg = net_->segments()[c.segment];
      if (seg.kind != SegmentKind::tee) {
        // Rings lie in the normal plane of the centreline, so their centre is the nearest point.
        const double radius = seg.leg.radius_at(c.t_m);
        EXPECT_NEAR(c.distance_m, radius, 1e-12 * radius) << seg.id;
        continue;
      }
      const auto run = to_line(p, seg.leg.X_W_begin.translation(), seg.leg.X_W_begin.linear().col(0));
      const auto br = to_line(p, seg.branch_leg.X_W_begin.translation(), seg.branch_leg.X_W_begin.linear().col(0));
      const bool on_run = std::abs(run.first - seg.leg.radius_begin_m) < 1e-12 * seg.leg.radius_begin_m &&
                          run.second > -1e-12 && run.second < seg.leg.length_m + 1e-12;
      const bool on_branch =
          std::abs(br.first - seg.branch_leg.radius_begin_m) < 1e-12 * seg.branch_leg.radius_begin_m && br.second > 0 &&
          br.second < seg.branch_leg.length_m + 1e-12;
      EXPECT_TRUE(on_run || on_branch) << p.transpose();
    }
  }
}

TEST_P(NetworkMeshProperties, NoCracksOpenOnlyAtTheChainEnds) {
  const Merged m = merge(meshes_);
  std::map<std::pair<int, int>, int> undirected;
  std::set<std::pair<int, int>> directed;
  for (const auto& t : m.tris) {
    for (int e = 0; e < 3; ++e) {
      const int u = t[e], w = t[(e + 1) % 3];
      ASSERT_NE(u, w);
      EXPECT_TRUE(directed.emplace(u, w).second) << "directed edge used twice: winding flips or overlap";
      ++undirected[{std::min(u, w), std::max(u, w)}];
    }
  }
  // The expected open rings: the network's start and each chain's end.
  struct Circle {
    Eigen::Isometry3d X;
    double r;
  };
  std::vector<Circle> ends{{net_->chains()[0].X_W_begin, net_->chains()[0].radius_begin_m}};
  for (const Chain& ch : net_->chains())
    ends.push_back({ch.X_W_end(net_->segments()), ch.radius_end_m(net_->segments())});
  ASSERT_EQ(int(ends.size()), GetParam().open_ends);
  auto circle_of = [&](const Eigen::Vector3d& p) {
    for (size_t i = 0; i < ends.size(); ++i) {
      const Eigen::Vector3d q = ends[i].X.inverse() * p;  // in that ring's frame: x = 0, |(y, z)| = r
      if (std::abs(q.x()) < 1e-12 && std::abs(std::hypot(q.y(), q.z()) - ends[i].r) < 1e-12) return int(i);
    }
    return -1;
  };
  std::vector<int> per_circle(ends.size(), 0);
  int n_boundary = 0;
  for (const auto& [edge, count] : undirected) {
    EXPECT_TRUE(count == 1 || count == 2) << count;
    if (count != 1) continue;
    ++n_boundary;
    const int a = circle_of(m.pos[edge.first]), b = circle_of(m.pos[edge.second]);
    EXPECT_GE(a, 0) << "boundary edge not on an open end: " << m.pos[edge.first].transpose();
    EXPECT_EQ(a, b);
    if (a >= 0 && a == b) ++per_circle[a];
  }
  EXPECT_EQ(n_boundary, N_ * GetParam().open_ends);
  for (int c : per_circle) EXPECT_EQ(c, N_);
  // A sphere with b holes: V - E + F = 2 - b.
  EXPECT_EQ(long(m.pos.size()) - long(undirected.size()) + long(m.tris.size()), 2 - GetParam().open_ends);
}

TEST_P(NetworkMeshProperties, TeeOpeningIsOpenAndItsCurveIsOnBothCylinders) {
  const int t = net_->find("t");
  ASSERT_GE(t, 0);
  const CompiledSegment& tee = net_->segments()[t];
  const double R = tee.leg.radius_begin_m, r = tee.branch_leg.radius_begin_m, L = tee.leg.length_m;
  const Eigen::Vector3d x = tee.leg.X_W_begin.linear().col(0);
  const Eigen::Vector3d centre = tee.leg.X_W_begin.translation() + (L / 2) * x;
  // The branch axis from the spec: cos(beta) x + sin(beta) d_b, d_b = cos(t) y_P + sin(t) z_P.
  const double beta = tee.branch_angle_rad, toward = tee.branch_toward_rad;
  const Eigen::Vector3d y = tee.leg.X_W_begin.linear().col(1), z = tee.leg.X_W_begin.linear().col(2);
  const Eigen::Vector3d d_b = std::cos(toward) * y + std::sin(toward) * z;
  const Eigen::Vector3d x_b = std::cos(beta) * x + std::sin(beta) * d_b;
  const double Lb = tee.branch_leg.length_m;

  // Along the branch axis from the centre to the branch's end ring: nothing in the way.
  EXPECT_FALSE(first_hit(meshes_, centre, x_b, Lb));
  // Along the run's axis both ways, to the run's ends: nothing either.
  EXPECT_FALSE(first_hit(meshes_, centre, x, L / 2));
  EXPECT_FALSE(first_hit(meshes_, centre, -x, L / 2));
  // Across the run, away from the opening (more than asin(r/R) plus a margin from d_b): the wall,
  // at the radius (a chord lies inside the circle by at most the sag).
  const double half_width = std::asin(r / R) + 0.35;
  const double sag = R * (1 - std::cos(M_PI / N_));
  int n_rays = 0;
  for (int k = 0; k < 12; ++k) {
    const double a = toward + M_PI * (k - 6) / 6.0;  // relative angle (k - 6) x 30 deg
    if (std::abs(M_PI * (k - 6) / 6.0) < half_width) continue;
    const Eigen::Vector3d dir = std::cos(a) * y + std::sin(a) * z;
    for (double along : {-0.2 * L, 0.0, 0.2 * L}) {
      const auto h = first_hit(meshes_, centre + along * x, dir, 2 * R);
      ASSERT_TRUE(h) << "ray " << k << " along " << along;
      EXPECT_LE(*h, R + 1e-12);
      EXPECT_GE(*h, R - sag - 1e-12);
      ++n_rays;
    }
  }
  EXPECT_GE(n_rays, 12);

  // The intersection curve: its vertices lie on both cylinders to 1e-12 relative, and it has a
  // vertex on every run column line that crosses the opening (by hand: the column line at angle
  // phi, o + u x + R e(phi), is in the branch cylinder where |perp_b(w0 + u x)| <= r, a quadratic in
  // u; lines that only graze it by less than 1 mm may be left out).
  std::vector<Eigen::Vector3d> curve;
  for (const auto& p : merge(meshes_).pos) {
    const auto run = to_line(p, centre, x);
    const auto br = to_line(p, centre, x_b);
    if (std::abs(run.first - R) < 1e-9 * R && std::abs(br.first - r) < 1e-9 * r && br.second > 0 && br.second < Lb) {
      curve.push_back(p);
      EXPECT_NEAR(run.first, R, 1e-12 * R);
      EXPECT_NEAR(br.first, r, 1e-12 * r);
    }
  }
  EXPECT_GE(int(curve.size()), N_ / 2);
  const Eigen::Vector3d o = tee.leg.X_W_begin.translation();
  auto perp_b = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v - v.dot(x_b) * x_b; };
  int crossed = 0;
  for (int j = 0; j < N_; ++j) {
    const double phi = 2 * M_PI * j / N_;
    if (std::cos(phi - toward) <= 0) continue;  // the far wall
    const Eigen::Vector3d e = std::cos(phi) * y + std::sin(phi) * z;
    const Eigen::Vector3d w0 = perp_b(o + R * e - centre), d = perp_b(x);
    const double qa = d.squaredNorm(), qb = w0.dot(d), qc = w0.squaredNorm() - r * r;
    if (qb * qb - qa * qc <= 0) continue;
    const double half = std::sqrt(qb * qb - qa * qc) / qa;
    if (2 * half < 1e-3) continue;
    ++crossed;
    for (const double u : {(-qb - qa * half) / qa, (-qb + qa * half) / qa}) {
      const Eigen::Vector3d want = o + u * x + R * e;
      double nearest = INFINITY;
      for (const auto& p : curve) nearest = std::min(nearest, (p - want).norm());
      EXPECT_LT(nearest, 1e-12) << "column " << j << " crossing at u " << u;
    }
  }
  EXPECT_GE(crossed, 1);
}

// The regression test of the tee artifact: a rectangle-plus-annulus triangulation had facets over
// up to 36 deg of the run wall, 8.6 mm inside the bore of a 14 x 12 in tee, which the wheels met as
// a ridge. Every triangle with its vertices on the run's cylinder must lie within the grid's own
// chord sag of it, R (1 - cos(pi / N)), sampled over the triangle; every stub triangle on the
// branch's cylinder within the sag of two of the branch's columns (the curve's vertices are the
// generators' and the column crossings' points, so near a crossing two of them can be up to about
// two columns apart).
TEST_P(NetworkMeshProperties, TeeWallFollowsBothCylinders) {
  const int t = net_->find("t");
  ASSERT_GE(t, 0);
  const CompiledSegment& tee = net_->segments()[t];
  const double R = tee.leg.radius_begin_m, r = tee.branch_leg.radius_begin_m;
  const Eigen::Vector3d o = tee.leg.X_W_begin.translation(), x = tee.leg.X_W_begin.linear().col(0);
  const Eigen::Vector3d ob = tee.branch_leg.X_W_begin.translation(), xb = tee.branch_leg.X_W_begin.linear().col(0);
  double worst_run = 0.0, worst_branch = 0.0;
  int n_run = 0, n_branch = 0;
  for (const auto& m : meshes_) {
    for (const auto& tri : m.triangles) {
      std::array<Eigen::Vector3d, 3> p{m.vertices_W[tri[0]], m.vertices_W[tri[1]], m.vertices_W[tri[2]]};
      bool on_run = true, on_branch = true;
      for (const auto& v : p) {
        const auto a = to_line(v, o, x), b = to_line(v, ob, xb);
        on_run = on_run && std::abs(a.first - R) < 1e-9 * R && a.second > -1e-9 && a.second < tee.leg.length_m + 1e-9;
        on_branch = on_branch && std::abs(b.first - r) < 1e-9 * r && b.second > 0;
      }
      if (!on_run && !on_branch) continue;
      double dev_run = 0.0, dev_branch = 0.0;
      for (int i = 0; i <= 10; ++i) {
        for (int j = 0; i + j <= 10; ++j) {
          const Eigen::Vector3d q = p[0] + 0.1 * i * (p[1] - p[0]) + 0.1 * j * (p[2] - p[0]);
          dev_run = std::max(dev_run, R - to_line(q, o, x).first);
          dev_branch = std::max(dev_branch, r - to_line(q, ob, xb).first);
        }
      }
      if (on_run) {
        worst_run = std::max(worst_run, dev_run);
        ++n_run;
      } else {
        worst_branch = std::max(worst_branch, dev_branch);
        ++n_branch;
      }
    }
  }
  EXPECT_GT(n_run, 0);
  EXPECT_GT(n_branch, 0);
  EXPECT_LE(worst_run, R * (1 - std::cos(M_PI / N_)) + 1e-12) << "run facet " << worst_run * 1e3 << " mm inside";
  EXPECT_LE(worst_branch, r * (1 - std::cos(2 * M_PI / N_)) + 1e-12) << "stub facet " << worst_branch * 1e3 << " mm inside";
  std::cout << "[figures] " << GetParam().name << ": run facets within " << worst_run * 1e3 << " mm (sag "
            << R * (1 - std::cos(M_PI / N_)) * 1e3 << "), stub within " << worst_branch * 1e3 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(Networks, NetworkMeshProperties, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace inpipe::network
