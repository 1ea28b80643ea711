// The analytic pipe wall (physics/analytic_wall.hpp, built from the network by
// sim/analytic_wall.hpp) against two things that are not it:
//   - hand geometry: a sphere in a straight, a cone and a bend, placed at a known distance from the
//     wall, gets that separation, the radial (or cone-normal) direction and the foot point; a
//     sphere beside a reducer's ridge ring touches the ring's edge;
//   - the meshed wall of the same network (network::mesh_network, the testbed's wall today) by brute
//     force: for sphere centres near every kind of wall (straight, bend, narrowing and widening
//     reducer with their ridge rings, a tee's run wall, its opening's edge and its branch's wall),
//     the deepest analytic contact and the mesh's nearest point (over every triangle) agree:
//     separation within the mesh's sag (the facets' chord sag around, R (1 - cos(pi / N)), plus
//     along a bend the rings' chord sag), normal within the facets' angles, point within the
//     facet's half width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <map>
#include <string>

#include "inpipe/network/mesh.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/network/network_mesh.hpp"
#include "inpipe/physics/analytic_wall.hpp"
#include "inpipe/sim/analytic_wall.hpp"

namespace inpipe {
namespace {

using Eigen::Vector3d;
constexpr double kIn = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr double kRho = 0.052;  // the default wheel

network::SegmentSpec straight(double L) {
  network::SegmentSpec s;
  s.kind = network::SegmentKind::straight;
  s.length_m = L;
  return s;
}
network::SegmentSpec bend(double deg, double Rb, double toward) {
  network::SegmentSpec s;
  s.kind = network::SegmentKind::bend;
  s.bend_angle_rad = deg * kDeg;
  s.bend_radius_m = Rb;
  s.turn_toward_rad = toward;
  return s;
}
network::SegmentSpec reducer(double L, double d) {
  network::SegmentSpec s;
  s.kind = network::SegmentKind::reducer;
  s.length_m = L;
  s.to_inner_diameter_m = d;
  return s;
}
network::SegmentSpec tee(double run, double branch_d, double angle_deg, double toward, double branch_L,
                         std::vector<network::SegmentSpec> branch) {
  network::SegmentSpec s;
  s.kind = network::SegmentKind::tee;
  s.id = "tee" + std::to_string(static_cast<int>(angle_deg));
  s.length_m = run;
  s.branch_inner_diameter_m = branch_d;
  s.branch_angle_rad = angle_deg * kDeg;
  s.branch_toward_rad = toward;
  s.branch_length_m = branch_L;
  s.branch = std::move(branch);
  return s;
}

// 14 in: straight, 90 deg 1.5D bend to the right, straight, a narrowing 14 -> 12 in reducer,
// straight, a widening one back, straight, a 90 deg 12 in tee to the left, straight, a 45 deg
// 12 in tee upward, straight. Segment (and piece) indices, depth first: 0 straight, 1 bend, 2,
// 3 reducer, 4, 5 reducer, 6, 7 tee, 8 its branch's straight, 9, 10 tee, 11 its branch's, 12.
network::CompiledNetwork test_network() {
  network::NetworkSpec n;
  n.name = "analytic";
  n.inner_diameter_m = 14 * kIn;
  n.segments = {straight(1.0), bend(90, 1.5 * 14 * kIn, M_PI / 2), straight(0.6), reducer(0.4, 12 * kIn),
                straight(0.6), reducer(0.3, 14 * kIn), straight(0.6),
                tee(0.8, 12 * kIn, 90, -M_PI / 2, 0.5, {straight(0.6)}), straight(0.8),
                tee(1.1, 12 * kIn, 45, 0.0, 0.6, {straight(0.6)}), straight(0.8)};
  network::validate(n, "test", "network");
  return network::CompiledNetwork(n);
}

// The closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5).
Vector3d closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct MeshNearest {
  Vector3d point = Vector3d::Zero();
  double distance = 1e9;
};

MeshNearest mesh_nearest(const std::vector<network::TriangleMesh>& chunks, const Vector3d& p) {
  MeshNearest best;
  for (const network::TriangleMesh& m : chunks)
    for (const auto& t : m.triangles) {
      const Vector3d& a = m.vertices_W[t[0]];
      if ((a - p).squaredNorm() > 0.35 * 0.35) continue;  // far triangles (every facet is < 0.26 m across)
      const Vector3d q = closest_on_triangle(p, a, m.vertices_W[t[1]], m.vertices_W[t[2]]);
      const double d = (q - p).norm();
      if (d < best.distance) best = {q, d};
    }
  return best;
}

// --- hand geometry ---

TEST(AnalyticWall, SphereInAStraightAConeAndABend) {
  const network::CompiledNetwork net = test_network();
  const physics::AnalyticWall wall(sim::analytic_wall(net));
  ASSERT_EQ(wall.pieces().size(), 13u);
  std::vector<physics::WallContact> out;
  const double R = 7 * kIn;
  // Straight (piece 0): centre 0.5 m along, 2 mm short of touching, toward -z_P at 30 deg from y_P.
  {
    const Eigen::Isometry3d X = net.segments()[0].leg.frame_at(0.5);
    const Vector3d e = X.linear() * Vector3d(0, std::cos(30 * kDeg), -std::sin(30 * kDeg));
    const Vector3d c = X.translation() + (R - kRho - 0.002) * e;
    wall.sphere_contacts(c, kRho, 0.01, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].piece, 0);
    EXPECT_NEAR(out[0].separation_m, 0.002, 1e-14);
    EXPECT_LT((out[0].normal_W + e).norm(), 1e-14);
    EXPECT_LT((out[0].point_W - (X.translation() + R * e)).norm(), 1e-14);
  }
  // Narrowing cone (piece 3, 0.4 m from 7 in to 6 in radius): at its middle the wall is at
  // 6.5 in and tilted by atan(1 in / 0.4 m) toward the axis; a sphere 1 mm into it.
  {
    const network::CentrelineLeg& leg = net.segments()[3].leg;
    const double slope = std::atan2(leg.radius_begin_m - leg.radius_end_m, leg.length_m);
    const Eigen::Isometry3d X = leg.frame_at(0.2);
    const Vector3d y = X.linear().col(1), x = X.linear().col(0);
    const Vector3d q = X.translation() + 6.5 * kIn * y;
    const Vector3d n = -std::cos(slope) * y - std::sin(slope) * x;  // into the bore, tilted back
    const Vector3d c = q + (kRho - 0.001) * n;
    wall.sphere_contacts(c, kRho, 0.01, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].piece, 3);
    EXPECT_NEAR(out[0].separation_m, -0.001, 1e-14);
    EXPECT_LT((out[0].normal_W - n).norm(), 1e-14);
    EXPECT_LT((out[0].point_W - q).norm(), 1e-14);
  }
  // Bend (piece 1): at 30 deg into it, on the outside of the turn (away from the bend's centre),
  // touching.
  {
    const network::CentrelineLeg& leg = net.segments()[1].leg;
    const Eigen::Isometry3d X = leg.frame_at(leg.bend_radius_m * 30 * kDeg);
    const Vector3d out_dir = -(X.linear() * leg.toward_centre_P);
    const Vector3d c = X.translation() + (R - kRho) * out_dir;
    wall.sphere_contacts(c, kRho, 0.01, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].piece, 1);
    EXPECT_NEAR(out[0].separation_m, 0.0, 1e-14);
    EXPECT_LT((out[0].normal_W + out_dir).norm(), 1e-13);
  }
  // The ridge at the narrowing cone's end (the start of piece 4, radius 6 in): a centre 2 mm before
  // that ring at 6 in - rho from the axis touches the ring's edge (its foot on the cone, tilted by
  // the cone's 3.6 deg, would lie 1.3 mm beyond the cone's end): separation hypot(2 mm, rho) - rho,
  // normal from the edge to the centre.
  {
    const network::CentrelineLeg& leg = net.segments()[4].leg;
    const Eigen::Isometry3d& X = leg.X_W_begin;
    const Vector3d x = X.linear().col(0), z = X.linear().col(2);
    const Vector3d edge = X.translation() + 6 * kIn * z;
    const Vector3d c = X.translation() - 0.002 * x + (6 * kIn - kRho) * z;
    wall.sphere_contacts(c, kRho, 0.01, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].piece, 4);
    EXPECT_NEAR(out[0].separation_m, std::hypot(0.002, kRho) - kRho, 1e-14);
    EXPECT_LT((out[0].point_W - edge).norm(), 1e-14);
    EXPECT_LT((out[0].normal_W - (c - edge).normalized()).norm(), 1e-14);
  }
  // The ridges: only the small straight after the narrowing cone (piece 4) and the widening cone
  // (piece 5) start with an edge into the bore.
  for (std::size_t i = 0; i < wall.pieces().size(); ++i)
    EXPECT_EQ(wall.pieces()[i].ridge_at_begin, i == 4 || i == 5) << "piece " << i;
}

// --- against the meshed wall ---

struct Sample {
  std::string kind;
  Vector3d centre;
  // For the opening's edge: the edge point and the separation the sample was built with.
  Vector3d edge = Vector3d::Zero();
  double gap = 0.0;
};

// Sphere centres near every kind of wall of test_network(): 40 of each, 1 mm into the wall to
// 1 mm clear of it.
std::vector<Sample> samples_near_every_wall(const network::CompiledNetwork& net) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Sample> samples;
  const auto ring = [&](int segment, double t, double phi, double gap) {
    const network::CentrelineLeg& leg = net.segments()[segment].leg;
    const Eigen::Isometry3d X = leg.frame_at(t);
    return Vector3d(X.translation() + (leg.radius_at(t) - kRho - gap) * (X.linear() * Vector3d(0, std::cos(phi), std::sin(phi))));
  };
  for (int k = 0; k < 40; ++k) {
    const double phi = 2 * M_PI * u01(rng), gap = -0.001 + 0.002 * u01(rng);
    samples.push_back({"straight", ring(0, 0.2 + 0.6 * u01(rng), phi, gap)});
    const network::CentrelineLeg& b = net.segments()[1].leg;
    samples.push_back({"bend", ring(1, b.length_m * (0.1 + 0.8 * u01(rng)), phi, gap)});
    samples.push_back({"cone", ring(3, 0.4 * (0.25 + 0.5 * u01(rng)), phi, gap)});
    // Across the narrowing cone's end ring and the widening cone's start (ridges): centres 10 mm
    // either side of the ring, at the ring's radius less the wheel.
    for (const int seg : {4, 5}) {
      const network::CentrelineLeg& leg = net.segments()[seg].leg;
      const Eigen::Isometry3d& X = leg.X_W_begin;
      const Vector3d e = X.linear() * Vector3d(0, std::cos(phi), std::sin(phi));
      samples.push_back({"ridge", Vector3d(X.translation() + (-0.01 + 0.02 * u01(rng)) * X.linear().col(0) +
                                           (leg.radius_begin_m - kRho - gap) * e)});
    }
    // A tee's run wall away from the opening (the far half), the branch's wall, the opening's edge.
    for (const int t : {7, 10}) {
      const network::CompiledSegment& s = net.segments()[t];
      samples.push_back({"tee run", ring(t, s.leg.length_m * (0.1 + 0.8 * u01(rng)),
                                         s.branch_toward_rad + M_PI * (0.6 + 0.8 * u01(rng)), gap)});
      const Eigen::Isometry3d Xb = s.branch_leg.frame_at(s.branch_leg.length_m * (0.7 + 0.25 * u01(rng)));
      samples.push_back({"tee branch", Vector3d(Xb.translation() + (s.branch_leg.radius_begin_m - kRho - gap) *
                                                                        (Xb.linear() * Vector3d(0, std::cos(phi), std::sin(phi))))});
      // Toward the opening's edge: from a point of the branch's generators on the run's wall,
      // inward along the bisector of the two walls' normals.
      const Eigen::Isometry3d X0 = s.branch_leg.X_W_begin;
      const double r = s.branch_leg.radius_begin_m, R = s.leg.radius_begin_m;
      const Vector3d e = X0.linear() * Vector3d(0, std::cos(phi), std::sin(phi)), bx = X0.linear().col(0);
      const Vector3d run_x = s.leg.X_W_begin.linear().col(0);
      // The generator's point on the run's cylinder (largest v with the point at radius R).
      double v_lo = 0.0, v_hi = R + 1.0;
      for (int it = 0; it < 200; ++it) {
        const double v = 0.5 * (v_lo + v_hi);
        const Vector3d q = X0.translation() + v * bx + r * e;
        const Vector3d w = q - s.leg.X_W_begin.translation();
        ((w - w.dot(run_x) * run_x).norm() < R ? v_lo : v_hi) = v;
      }
      const Vector3d lip = X0.translation() + v_lo * bx + r * e;
      const Vector3d w = lip - s.leg.X_W_begin.translation();
      const Vector3d run_n = -(w - w.dot(run_x) * run_x).normalized();
      const Vector3d bisector = (run_n - e).normalized();
      samples.push_back({"tee edge", Vector3d(lip + (kRho + gap) * bisector), lip, gap});
    }
  }
  return samples;
}

TEST(AnalyticWall, AgreesWithTheMeshedWallWithinItsSag) {
  const network::CompiledNetwork net = test_network();
  const physics::AnalyticWall wall(sim::analytic_wall(net));
  network::MeshOptions mo;  // the scenario defaults: 64 around, 0.25 m rings, 0.05 m in bends
  const std::vector<network::TriangleMesh> mesh = network::mesh_network(net, mo);
  const int N = mo.segments_around;
  const std::vector<Sample> samples = samples_near_every_wall(net);
  struct Worst {
    double sep = 0, angle = 0, point = 0;
    int n = 0;
  };
  std::map<std::string, Worst> worst;
  std::vector<physics::WallContact> out;
  const double R14 = 7 * kIn;
  const double sag_around = network::chord_sag_m(R14, N);
  const network::CentrelineLeg& bend_leg = net.segments()[1].leg;
  const double ring_angle = mo.bend_ring_spacing_m / bend_leg.bend_radius_m;
  // The rings' chord sag on the outer equator of the bend (the larger of the two sides).
  const double sag_along = (bend_leg.bend_radius_m + R14) * (1.0 - std::cos(0.5 * ring_angle));
  double worst_edge = 0.0;
  for (const Sample& s : samples) {
    wall.sphere_contacts(s.centre, kRho, 0.01, out);
    ASSERT_FALSE(out.empty()) << s.kind << " at " << s.centre.transpose();
    const physics::WallContact& deepest =
        *std::min_element(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.separation_m < b.separation_m; });
    const MeshNearest m = mesh_nearest(mesh, s.centre);
    const double sep_mesh = m.distance - kRho;
    const Vector3d n_mesh = (s.centre - m.point) / m.distance;
    const double d_sep = sep_mesh - deepest.separation_m;
    const double d_angle = std::acos(std::clamp(n_mesh.dot(deepest.normal_W), -1.0, 1.0));
    const double d_point = (m.point - deepest.point_W).norm();
    Worst& w = worst[s.kind];
    w.sep = std::max(w.sep, std::abs(d_sep));
    w.angle = std::max(w.angle, d_angle);
    w.point = std::max(w.point, d_point);
    ++w.n;
    SCOPED_TRACE(testing::Message() << s.kind << " at " << s.centre.transpose());
    if (s.kind == "bend") {
      // Between rings the facets are chords along the bend too: inside the torus on the outside of
      // the turn, outside it on the inside of the turn (a saddle), by the rings' chord sag.
      EXPECT_LE(std::abs(d_sep), sag_around + sag_along + 1e-9);
      EXPECT_LE(d_angle, M_PI / N + 0.5 * ring_angle + 1e-9);
      EXPECT_LE(d_point, (R14 + kRho) * (std::sin(M_PI / N) + std::sin(0.5 * ring_angle)) + 1e-9);
    } else if (s.kind == "tee edge") {
      // The sample was built on the edge: the contact is that point (found by bisection along the
      // branch's generator, not by the piece's quadratic and search), at the built separation.
      EXPECT_LT((deepest.point_W - s.edge).norm(), 1e-6);
      EXPECT_NEAR(deepest.separation_m, s.gap, 1e-6);
      worst_edge = std::max({worst_edge, (deepest.point_W - s.edge).norm(), std::abs(deepest.separation_m - s.gap)});
      // The mesh's opening is a polygon through points of the curve, its corners trimmed where
      // they would make slivers (network_mesh.hpp); at the edge the facets' normals differ by up
      // to two facet angles. Loose: within 1 mm and 4 pi / N.
      EXPECT_LE(std::abs(d_sep), 1e-3);
      EXPECT_LE(d_angle, 4 * M_PI / N);
    } else {
      // Straights, cones (and their rings), a tee's run and branch walls: the facets are chords
      // around (inside the wall by up to the chord sag) and exact along; the mesh is never
      // farther than the wall.
      EXPECT_LE(d_sep, 1e-9);
      EXPECT_LE(-d_sep, sag_around + 1e-9);
      EXPECT_LE(d_angle, M_PI / N + 1e-9);
      // Half a facet's width at the wall, seen from the sphere's centre: (R + rho) sin(pi / N).
      EXPECT_LE(d_point, (R14 + kRho) * std::sin(M_PI / N) + sag_around + 1e-9);
    }
  }
  std::printf("[figures] analytic vs meshed wall (64 around; chord sag %.3f mm around, %.3f mm along the bend):\n",
              sag_around * 1e3, sag_along * 1e3);
  for (const auto& [kind, w] : worst)
    std::printf("[figures]   %-10s %3d spheres: separation within %.3f mm, normal within %.2f deg, point within %.2f mm\n",
                kind.c_str(), w.n, w.sep * 1e3, w.angle / kDeg, w.point * 1e3);
  std::printf("[figures]   the opening's edge against its construction: within %.2e m\n", worst_edge);
}

TEST(AnalyticWall, RejectsMalformedPieces) {
  physics::AnalyticWallSpec spec;
  physics::WallPiece p;
  p.kind = physics::WallPiece::Kind::torus;
  p.length_m = 1.0;
  p.radius_begin_m = p.radius_end_m = 0.1;
  p.bend_radius_m = 0.5;
  p.angle_rad = 1.0;
  p.toward_centre_P = Vector3d(0, 2, 0);
  spec.pieces.push_back(p);
  EXPECT_THROW(physics::AnalyticWall{spec}, std::invalid_argument);
  spec.pieces[0].toward_centre_P = Vector3d(0, 1, 0);
  EXPECT_NO_THROW(physics::AnalyticWall{spec});
  spec.pieces[0].length_m = 0.0;
  EXPECT_THROW(physics::AnalyticWall{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace inpipe
