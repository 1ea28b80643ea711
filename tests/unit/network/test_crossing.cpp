// Pipes that cross (network::find_crossing, and validate's error) against hand geometry and a
// brute-force oracle: the centreline evaluated here from network_spec.hpp's conventions (not with
// the module's legs), sampled every 10 mm, and the distance of every pair of samples farther apart
// along the centreline than 2.5 radii, where no bend of radius >= 1.5 D can bring the pipe back
// (chord >= 2 Rb sin(s / 2 Rb) > 2.25 r). Two pipes of inner radius r with walls of r/8 need
// 2.25 r between centrelines (network.hpp, assumed_wall_thickness_m).
#include <gtest/gtest.h>

#include "segments.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/network/network.hpp"

namespace inpipe::network {
namespace {

using testing::bend;
using testing::straight;

constexpr double kD14 = 14 * 0.0254;  // 0.3556 m
constexpr double kR14 = kD14 / 2;
constexpr double kNeeded14 = 2.25 * kR14;  // 0.40005 m
constexpr double kLeft = -M_PI / 2;        // turn toward -z_P
constexpr double kRight = M_PI / 2;

NetworkSpec network(std::vector<SegmentSpec> segments, double heading_rad = 0.0) {
  NetworkSpec n;
  n.name = "test";
  n.inner_diameter_m = kD14;
  n.heading_rad = heading_rad;
  n.segments = std::move(segments);
  return n;
}

// The message of the InputError validate throws ("" when none).
std::string validate_error(const NetworkSpec& spec) {
  try {
    validate(spec, "net.yaml", "network");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// --- the oracle: centreline samples of a chain of straights and bends ---

struct Point {
  Eigen::Vector3d p;
  double s;     // along the centreline
  int segment;  // index in the chain
};

// Every `step` m along the chain, from the frame conventions of network_spec.hpp: the start frame
// Ry(heading) (inclination 0 here), a straight moves along x_P, a bend of radius Rb toward
// d = cos(turn) y_P + sin(turn) z_P turns the frame about x_P x d.
std::vector<Point> oracle_samples(const NetworkSpec& spec, double step) {
  Eigen::Matrix3d R = Eigen::AngleAxisd(spec.heading_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Vector3d o = spec.origin_W;
  std::vector<Point> pts;
  double s0 = 0.0;
  for (int k = 0; k < static_cast<int>(spec.segments.size()); ++k) {
    const SegmentSpec& seg = spec.segments[k];
    const Eigen::Vector3d x = R.col(0);
    if (seg.kind == SegmentKind::straight) {
      const int n = static_cast<int>(std::ceil(seg.length_m / step));
      for (int i = 0; i <= n; ++i) pts.push_back({o + x * (seg.length_m * i / n), s0 + seg.length_m * i / n, k});
      o += x * seg.length_m;
      s0 += seg.length_m;
    } else {
      const Eigen::Vector3d d = std::cos(seg.turn_toward_rad) * R.col(1) + std::sin(seg.turn_toward_rad) * R.col(2);
      const double Rb = seg.bend_radius_m, L = Rb * seg.bend_angle_rad;
      const int n = static_cast<int>(std::ceil(L / step));
      for (int i = 0; i <= n; ++i) {
        const double phi = seg.bend_angle_rad * i / n;
        pts.push_back({o + Rb * (std::sin(phi) * x + (1 - std::cos(phi)) * d), s0 + L * i / n, k});
      }
      o += Rb * (std::sin(seg.bend_angle_rad) * x + (1 - std::cos(seg.bend_angle_rad)) * d);
      R = Eigen::AngleAxisd(seg.bend_angle_rad, x.cross(d)).toRotationMatrix() * R;
      s0 += L;
    }
  }
  return pts;
}

// The smallest distance between samples farther than 2.5 r apart along the centreline (optionally
// only between two segments), minus the clearance needed.
struct Brute {
  double margin_m = INFINITY;  // smallest distance - needed
  double distance_m = INFINITY;
};
Brute brute_force(const std::vector<Point>& pts, int seg_a = -1, int seg_b = -1) {
  Brute b;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      if (pts[j].s - pts[i].s < 2.5 * kR14) continue;
      if (seg_a >= 0 && !((pts[i].segment == seg_a && pts[j].segment == seg_b) ||
                          (pts[i].segment == seg_b && pts[j].segment == seg_a)))
        continue;
      const double d = (pts[i].p - pts[j].p).norm();
      if (d < b.distance_m) b.distance_m = d, b.margin_m = d - kNeeded14;
    }
  return b;
}

int segment_of(const std::string& path) { return std::stoi(path.substr(path.find('[') + 1)); }

// --- hand cases ---

// A square loop: 2 m along +x, three left bends of 1.5 D with 1 m between them, then 3 m along +z,
// which crosses the first straight at x = 1 - Rb (Rb = 0.5334 m): distance 0 there.
TEST(Crossing, ALastLegAcrossTheFirstStraightIsRefusedNamingBoth) {
  const double Rb = 1.5 * kD14;
  const NetworkSpec spec = network({straight(2), bend(90, Rb, kLeft), straight(1), bend(90, Rb, kLeft), straight(1),
                                    bend(90, Rb, kLeft), straight(3)});
  const std::optional<Crossing> c = find_crossing(spec);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->path_a, "segments[6]");
  EXPECT_EQ(c->id_a, "straight6");
  EXPECT_EQ(c->path_b, "segments[0]");
  EXPECT_EQ(c->id_b, "straight0");
  EXPECT_NEAR(c->distance_m, 0.0, 1e-9);
  EXPECT_NEAR(c->point_a_W.x(), 1 - Rb, 1e-9);
  EXPECT_NEAR(c->point_a_W.z(), 0.0, 1e-9);
  EXPECT_NEAR(c->point_b_W.x(), 1 - Rb, 1e-9);
  EXPECT_NEAR(c->needed_m, kNeeded14, 1e-12);
  const std::string e = validate_error(spec);
  EXPECT_NE(e.find("net.yaml: network.segments[6]: the pipes cross: network.segments[6] (straight6) and "
                   "network.segments[0] (straight0) come within 0 m of each other"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("at (0.4666, 0, 0) m on the first and (0.4666, 0, 0) m on the second"), std::string::npos) << e;
  EXPECT_NE(e.find("walls of 1/16 of the bore (assumed: 0.022225 and 0.022225 m) need 0.40005 m"), std::string::npos) << e;
  // The oracle agrees.
  EXPECT_LT(brute_force(oracle_samples(spec, 0.01)).margin_m, 0.0);
}

// A U-turn: two straights joined by a 180 deg bend of radius Rb lie 2 Rb apart. They cross when
// 2 Rb < 2.25 r (walls included), and not otherwise, though both bends are valid bores (Rb > r).
TEST(Crossing, AUTurnCrossesWhenItsStraightsAreCloserThanTheirWalls) {
  for (const double k : {1.05, 1.1, 1.12}) {
    const std::optional<Crossing> c = find_crossing(network({straight(1), bend(180, k * kR14, kRight), straight(1)}));
    ASSERT_TRUE(c.has_value()) << k;
    EXPECT_EQ(c->path_a, "segments[2]");
    EXPECT_EQ(c->path_b, "segments[0]");
    EXPECT_NEAR(c->distance_m, 2 * k * kR14, 1e-9) << k;
  }
  for (const double k : {1.13, 1.5, 3.0})
    EXPECT_FALSE(find_crossing(network({straight(1), bend(180, k * kR14, kRight), straight(1)})).has_value()) << k;
}

// A tee's branch that bends back onto the run's continuation is refused, naming the branch's
// segment; the tee's own opening (run and branch leg meeting) is not a crossing. In file order the
// branch comes before the segment after the tee, so that segment is the later one.
TEST(Crossing, ATeeBranchBentBackOverTheRun) {
  SegmentSpec tee;
  tee.kind = SegmentKind::tee;
  tee.id = "t";
  tee.length_m = 1.0;
  tee.branch_inner_diameter_m = 12 * 0.0254;
  tee.branch_angle_rad = M_PI / 2;
  tee.branch_toward_rad = 0.0;  // up
  tee.branch_length_m = 0.4;
  EXPECT_FALSE(find_crossing(network({straight(1), tee, straight(2)})).has_value());
  // Up the branch (to y = 0.4 m above the centre at x = 1.5 m), a bend over toward +x, 0.1 m, a
  // bend down, and 1 m straight down through the run's continuation at x = 2.6 m.
  tee.branch = {bend(90, 0.5, M_PI), straight(0.1), bend(90, 0.5, M_PI), straight(1.0)};
  const std::optional<Crossing> c = find_crossing(network({straight(1), tee, straight(2)}));
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->path_a, "segments[2]");
  EXPECT_EQ(c->path_b, "segments[1].branch[3]");
  EXPECT_EQ(c->id_b, "t/straight3");
  EXPECT_NEAR(c->distance_m, 0.0, 1e-9);
  EXPECT_NEAR(c->point_a_W.x(), 2.6, 1e-9);
  EXPECT_NEAR(c->needed_m, 1.125 * (kR14 + 6 * 0.0254), 1e-12);
  const std::string e = validate_error(network({straight(1), tee, straight(2)}));
  EXPECT_NE(e.find("network.segments[2]: the pipes cross: network.segments[2] (straight2) and "
                   "network.segments[1].branch[3] (t/straight3)"),
            std::string::npos)
      << e;
}

// Random chains of straights and bends (radius 1.5-3 D; half of them in one plane, the others
// turning any way; fixed seed): a crossing is
// found exactly when the oracle finds two stretches closer than 2.25 r, and its distance is the
// oracle's between the two segments it names. Chains within 2 cm of touching are not judged (the
// oracle's 10 mm samples cannot tell), and are counted.
TEST(Crossing, AgreesWithTheBruteForceOracleOnRandomChains) {
  Rng rng(2121);
  int crossing = 0, clear = 0, borderline = 0;
  for (int n = 0; n < 150; ++n) {
    std::vector<SegmentSpec> segs;
    const bool planar = n % 2 == 0;
    const int count = 6 + static_cast<int>(rng.uniform01() * 7);
    for (int k = 0; k < count; ++k) {
      if (k % 2 == 0) {
        segs.push_back(straight(0.2 + 1.0 * rng.uniform01()));
      } else {
        const double toward = planar ? (rng.uniform01() < 0.7 ? kLeft : kRight) : -M_PI + 2 * M_PI * rng.uniform01();
        segs.push_back(bend(45 + 135 * rng.uniform01(), kD14 * (1.5 + 1.5 * rng.uniform01()), toward));
      }
    }
    const NetworkSpec spec = network(segs, 2 * M_PI * rng.uniform01());
    const std::vector<Point> pts = oracle_samples(spec, 0.01);
    const Brute all = brute_force(pts);
    if (std::abs(all.margin_m) < 0.02) {
      ++borderline;
      continue;
    }
    const std::optional<Crossing> c = find_crossing(spec);
    ASSERT_EQ(c.has_value(), all.margin_m < 0) << "chain " << n << ", oracle margin " << all.margin_m;
    if (!c) {
      ++clear;
      continue;
    }
    ++crossing;
    EXPECT_FALSE(c->branch_leg_a || c->branch_leg_b);
    EXPECT_LT(c->distance_m, c->needed_m);
    const Brute pair = brute_force(pts, segment_of(c->path_a), segment_of(c->path_b));
    EXPECT_NEAR(c->distance_m, pair.distance_m, 0.01) << "chain " << n << ": " << c->path_a << " / " << c->path_b;
    // The points are on the centreline (within the oracle's sampling).
    for (const Eigen::Vector3d& p : {c->point_a_W, c->point_b_W}) {
      double nearest = INFINITY;
      for (const Point& q : pts) nearest = std::min(nearest, (q.p - p).norm());
      EXPECT_LT(nearest, 0.006) << "chain " << n;
    }
  }
  std::printf("[figures] random chains: %d crossing, %d clear, %d within 2 cm (not judged)\n", crossing, clear, borderline);
  EXPECT_GT(crossing, 10);
  EXPECT_GT(clear, 10);
}

}  // namespace
}  // namespace inpipe::network
