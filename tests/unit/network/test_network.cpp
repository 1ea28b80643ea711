// Network checks and route queries against hand-computed geometry.
#include <gtest/gtest.h>

#include "segments.hpp"

#include <cmath>
#include <functional>

#include "inpipe/core/error.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/network/straight_pipe.hpp"

namespace inpipe::network {
namespace {

using testing::bend;
using testing::reducer;
using testing::straight;

constexpr double kIn = 0.0254;
constexpr double kD14 = 14 * kIn;  // 0.3556 m
constexpr double kR14 = kD14 / 2;  // 0.1778 m
constexpr double kDeg = M_PI / 180.0;
constexpr double kTol = 1e-12;

void expect_vec(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol = kTol) {
  EXPECT_NEAR(got.x(), want.x(), tol) << got.transpose() << " vs " << want.transpose();
  EXPECT_NEAR(got.y(), want.y(), tol) << got.transpose() << " vs " << want.transpose();
  EXPECT_NEAR(got.z(), want.z(), tol) << got.transpose() << " vs " << want.transpose();
}

SegmentSpec tee(const std::string& id, double run_m, double branch_d_m, double angle_deg, double toward_rad,
                double branch_m, std::vector<SegmentSpec> branch = {}) {
  SegmentSpec s;
  s.kind = SegmentKind::tee;
  s.id = id;
  s.length_m = run_m;
  s.branch_inner_diameter_m = branch_d_m;
  s.branch_angle_rad = angle_deg * kDeg;
  s.branch_toward_rad = toward_rad;
  s.branch_length_m = branch_m;
  s.branch = std::move(branch);
  return s;
}
NetworkSpec network(std::vector<SegmentSpec> segments, double d = kD14,
                    Eigen::Vector3d origin = Eigen::Vector3d::Zero()) {
  NetworkSpec n;
  n.name = "test";
  n.inner_diameter_m = d;
  n.origin_W = origin;
  n.segments = std::move(segments);
  return n;
}

// --- a 90 deg bend of radius 1.5 D turning left, after a 2 m straight from (1, 2, 3) ---
// Left = -z_P (z_P is to the right): d = -z_W. The frame turns about x_P x d = x_W x (-z_W) = +y_W.
// Bend start (3, 2, 3); centre (3, 2, 3 - Rb); Rb = 1.5 x 0.3556 = 0.5334.

class LeftBend : public ::testing::Test {
 protected:
  static constexpr double Rb = 1.5 * kD14;
  NetworkSpec spec_ =
      network({straight(2.0), bend(90, Rb, -M_PI / 2), straight(1.0), reducer(0.4, 12 * kIn), straight(1.0)}, kD14,
              Eigen::Vector3d(1, 2, 3));
  CompiledNetwork net_{(validate(spec_, "t", "network"), spec_)};
  Route route_ = net_.route({});
  double bend_s0 = 2.0, bend_s1 = 2.0 + Rb * M_PI / 2;
};

TEST_F(LeftBend, LengthAndMidBendFrame) {
  EXPECT_NEAR(route_.length_m(), 2.0 + Rb * M_PI / 2 + 1.0 + 0.4 + 1.0, kTol);
  const double s = 2.0 + Rb * M_PI / 4;  // mid-bend, 45 deg turned
  const Eigen::Isometry3d X = route_.frame_at(s);
  const double c = std::sqrt(0.5);
  // start + Rb (sin 45 x0 + (1 - cos 45) d) = (3 + Rb c, 2, 3 - Rb (1 - c))
  expect_vec(X.translation(), {3 + Rb * c, 2, 3 - Rb * (1 - c)});
  expect_vec(X.linear().col(0), {c, 0, -c});  // heading half way from +x to -z
  expect_vec(X.linear().col(1), {0, 1, 0});   // y_P stays up: the turn is about world y
  expect_vec(X.linear().col(2), {c, 0, c});   // x_P x y_P
  EXPECT_NEAR(route_.radius_at(s), kR14, 1e-15);
  const Curvature k = route_.curvature_at(s);
  EXPECT_NEAR(k.curvature_per_m, 1 / Rb, 1e-12);
  expect_vec(k.toward_centre_P, {0, 0, -1});
  // Toward the centre in W is x_P... as P coordinates (0, 0, -1) -> -z_P = (-c, 0, -c): from the
  // mid-bend point that reaches the centre after Rb.
  expect_vec(X * (Rb * k.toward_centre_P), {3, 2, 3 - Rb});
  EXPECT_EQ(route_.curvature_at(1.0).curvature_per_m, 0.0);
}

TEST_F(LeftBend, EndFrameAxesAsByHand) {
  const Eigen::Isometry3d X = route_.frame_at(bend_s1);
  expect_vec(X.translation(), {3 + Rb, 2, 3 - Rb});
  expect_vec(X.linear().col(0), {0, 0, -1}, 1e-15);
  expect_vec(X.linear().col(1), {0, 1, 0}, 1e-15);
  expect_vec(X.linear().col(2), {1, 0, 0}, 1e-15);
  // The next straight starts from the bend's stored end frame, bit for bit.
  const auto& segs = net_.segments();
  EXPECT_TRUE(segs[2].leg.X_W_begin.matrix() == segs[1].leg.X_W_end.matrix());
  EXPECT_TRUE(segs[1].leg.X_W_begin.matrix() == segs[0].leg.X_W_end.matrix());
  // 1 m later along -z.
  expect_vec(route_.frame_at(bend_s1 + 1.0).translation(), {3 + Rb, 2, 3 - Rb - 1});
}

TEST(Bend, TurningUpFromHorizontalEndsVertical) {
  // turn 0 = toward y_P = up. 90 deg: x_P -> +y_W, y_P -> -x_W, z_P stays +z_W; the next segment
  // may state it expects 90 deg inclination.
  const double Rb = 3 * kD14;
  SegmentSpec riser = straight(1.0);
  riser.expect_inclination_rad = M_PI / 2;
  const NetworkSpec spec = network({bend(90, Rb, 0.0), riser});
  ASSERT_NO_THROW(validate(spec, "t", "network"));
  const Route route = CompiledNetwork(spec).route({});
  const Eigen::Isometry3d X = route.frame_at(Rb * M_PI / 2);
  expect_vec(X.translation(), {Rb, Rb, 0});
  expect_vec(X.linear().col(0), {0, 1, 0}, 1e-15);
  expect_vec(X.linear().col(1), {-1, 0, 0}, 1e-15);
  expect_vec(X.linear().col(2), {0, 0, 1}, 1e-15);
  expect_vec(route.frame_at(Rb * M_PI / 2 + 1.0).translation(), {Rb, Rb + 1, 0});
}

TEST_F(LeftBend, ReducerRadiusAtQuarterLength) {
  const double s0 = bend_s1 + 1.0;
  EXPECT_NEAR(route_.radius_at(s0), kR14, 1e-15);
  // 0.1778 + (0.1524 - 0.1778) / 4 = 0.17145
  EXPECT_NEAR(route_.radius_at(s0 + 0.1), 0.17145, 1e-15);
  EXPECT_NEAR(route_.radius_at(s0 + 0.4), 0.1524, 1e-15);
  EXPECT_NEAR(route_.radius_at(route_.length_m()), 0.1524, 1e-15);
}

TEST_F(LeftBend, NearestSOnBendAndStraightWithAndWithoutHint) {
  // On the straight: (1 + 1.3, 2.05, 3.02) is 1.3 m along.
  const Eigen::Vector3d on_straight(2.3, 2.05, 3.02);
  EXPECT_NEAR(route_.nearest_s(on_straight), 1.3, kTol);
  EXPECT_NEAR(route_.nearest_s(on_straight, 1.0, 0.5), 1.3, kTol);
  // A window that stops short of 1.3 returns its nearest end.
  EXPECT_NEAR(route_.nearest_s(on_straight, 0.5, 0.3), 0.8, kTol);
  // In the bend, 0.8 Rb from the centre toward the centreline point at 30 deg:
  // centre + 0.8 Rb (-cos 30 d + sin 30 x0), d = -z: centre + 0.8 Rb (0.5, 0, cos 30).
  const Eigen::Vector3d centre(3, 2, 3 - Rb);
  const Eigen::Vector3d p = centre + 0.8 * Rb * Eigen::Vector3d(0.5, 0.0, std::cos(30 * kDeg));
  const double s30 = 2.0 + Rb * M_PI / 6;
  EXPECT_NEAR(route_.nearest_s(p), s30, 1e-12);
  EXPECT_NEAR(route_.nearest_s(p, s30 + 0.2, 0.3), s30, 1e-12);
  // Also off the bend's plane (1 cm up) and outside it (1.1 Rb).
  const Eigen::Vector3d q =
      centre + 1.1 * Rb * Eigen::Vector3d(0.5, 0.0, std::cos(30 * kDeg)) + Eigen::Vector3d(0, 0.01, 0);
  EXPECT_NEAR(route_.nearest_s(q), s30, 1e-12);
}

TEST(Route, HintedNearestSStaysInItsWindowOnAUTurn) {
  // 3 m along +x, a 180 deg bend of radius 1 m turning left (-z), 3 m back along -x at z = -2.
  const NetworkSpec spec = network({straight(3.0), bend(180, 1.0, -M_PI / 2), straight(3.0)});
  validate(spec, "t", "network");
  const Route route = CompiledNetwork(spec).route({});
  // (1.5, 0, -0.9): 0.9 m from the first leg (s = 1.5), 1.1 m from the return leg
  // (s = 3 + pi + 1.5).
  const Eigen::Vector3d p(1.5, 0.0, -0.9);
  EXPECT_NEAR(route.nearest_s(p), 1.5, kTol);
  EXPECT_NEAR(route.nearest_s(p, 1.2, 1.0), 1.5, kTol);
  EXPECT_NEAR(route.nearest_s(p, 3 + M_PI + 1.5, 1.0), 3 + M_PI + 1.5, kTol);
  expect_vec(route.frame_at(3 + M_PI + 1.5).translation(), {1.5, 0, -2});
  expect_vec(route.frame_at(3 + M_PI).linear().col(0), {-1, 0, 0}, 1e-15);
  // The bend's far point, s = 3 + pi/2, is at (4, 0, -1).
  expect_vec(route.frame_at(3 + M_PI / 2).translation(), {4, 0, -1});
  EXPECT_NEAR(route.nearest_s(Eigen::Vector3d(4.2, 0.1, -1.0)), 3 + M_PI / 2, 1e-12);
}

TEST_F(LeftBend, NextJunctionFromSeveralS) {
  const double red0 = bend_s1 + 1.0, red1 = red0 + 0.4;
  auto j = route_.next_junction(0.0);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->kind, SegmentKind::bend);
  EXPECT_EQ(j->id, "bend1");
  EXPECT_NEAR(j->s_begin_m, bend_s0, kTol);
  EXPECT_NEAR(j->s_end_m, bend_s1, kTol);
  EXPECT_NEAR(j->angle_rad, M_PI / 2, 1e-15);
  EXPECT_NEAR(j->bend_radius_m, Rb, 1e-15);
  expect_vec(j->turn_toward_P, {0, 0, -1}, 1e-15);  // left
  EXPECT_FALSE(j->choice);
  // Inside the bend it is still the bend.
  j = route_.next_junction(2.3);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->kind, SegmentKind::bend);
  // At the bend's end it is behind: the reducer comes next.
  j = route_.next_junction(route_.pieces()[1].s_end_m);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->kind, SegmentKind::reducer);
  EXPECT_EQ(j->id, "reducer3");
  EXPECT_NEAR(j->s_begin_m, red0, kTol);
  EXPECT_NEAR(j->s_end_m, red1, kTol);
  EXPECT_EQ(j->angle_rad, 0.0);
  EXPECT_EQ(j->turn_toward_P, Eigen::Vector3d::Zero());
  EXPECT_NEAR(j->radius_begin_m, kR14, 1e-15);
  EXPECT_NEAR(j->radius_end_m, 0.1524, 1e-15);
  EXPECT_FALSE(route_.next_junction(red1 + 0.01));
  EXPECT_FALSE(route_.next_junction(route_.length_m()));
  EXPECT_TRUE(route_.next_junction(-5.0));  // before the start: the first junction
}

TEST_F(LeftBend, SegmentAtJoinsBelongToThePieceThatStarts) {
  EXPECT_EQ(route_.segment_at(0.0).id, "straight0");
  EXPECT_EQ(route_.segment_at(1.999).id, "straight0");
  EXPECT_EQ(route_.segment_at(route_.pieces()[1].s_begin_m).id, "bend1");
  EXPECT_EQ(route_.segment_at(route_.length_m()).id, "straight4");
  EXPECT_THROW(route_.frame_at(-1e-9), std::logic_error);
  EXPECT_THROW(route_.frame_at(route_.length_m() + 1e-9), std::logic_error);
}

// --- start frames ---

TEST(StartFrame, HeadingAndInclination) {
  // Ry(90 deg) Rz(30 deg): Rz gives x = (c30, s30, 0), y = (-s30, c30, 0), z = (0, 0, 1);
  // Ry(90) maps (a, b, c) to (c, b, -a).
  NetworkSpec spec = network({straight(2.0)});
  spec.heading_rad = 90 * kDeg;
  spec.inclination_rad = 30 * kDeg;
  spec.origin_W = Eigen::Vector3d(1, 0, 0);
  validate(spec, "t", "network");
  const Route route = CompiledNetwork(spec).route({});
  const Eigen::Isometry3d X = route.frame_at(2.0);
  const double c30 = std::cos(30 * kDeg);
  expect_vec(X.linear().col(0), {0, 0.5, -c30}, 1e-15);
  expect_vec(X.linear().col(1), {0, c30, 0.5}, 1e-15);
  expect_vec(X.linear().col(2), {1, 0, 0}, 1e-15);
  expect_vec(X.translation(), {1, 1, -2 * c30});
  EXPECT_NEAR(inclination_of(X), 30 * kDeg, 1e-15);
}

TEST(StartFrame, InclineAndRiserEqualCompiledStraightPipe) {
  for (double incl_deg : {0.0, 30.0, 90.0}) {
    NetworkSpec spec = network({straight(4.0)});
    spec.inclination_rad = incl_deg * kDeg;
    spec.origin_W = Eigen::Vector3d(0.5, -1, 2);
    validate(spec, "t", "network");
    const Route route = CompiledNetwork(spec).route({});
    StraightPipeSpec ps;
    ps.inner_diameter_m = kD14;
    ps.length_m = 4.0;
    ps.inclination_rad = incl_deg * kDeg;
    ps.origin_W = spec.origin_W;
    const CompiledStraightPipe pipe(ps);
    for (double s : {0.0, 1.3, 4.0}) {
      const Eigen::Isometry3d a = route.frame_at(s), b = pipe.frame_at(s);
      EXPECT_TRUE(a.linear() == b.linear()) << incl_deg << " deg, s " << s;  // bit for bit
      expect_vec(a.translation(), b.translation(), 1e-15);
      EXPECT_EQ(route.radius_at(s), pipe.radius_at(s));
    }
  }
}

// --- tees ---
// 1 m straight, a tee with a 1.2 m run and a 10 in branch at 90 deg toward up, 0.5 m long, whose
// chain is a 1 m straight; after the tee a 0.5 m straight. Tee centre at (1.6, 0, 0).

NetworkSpec tee_network() {
  return network({straight(1.0), tee("t1", 1.2, 10 * kIn, 90, 0.0, 0.5, {straight(1.0)}), straight(0.5)});
}

TEST(TeeRoute, BranchRouteFrameAsByHand) {
  const NetworkSpec spec = tee_network();
  validate(spec, "t", "network");
  const CompiledNetwork net(spec);
  RouteSpec rs;
  rs.choices["t1"] = TeeChoice::branch;
  validate(net, rs, "t", "route");
  const Route route = net.route(rs);
  EXPECT_NEAR(route.length_m(), 1.0 + 0.6 + 0.5 + 1.0, kTol);
  // Up to the centre: the run frame.
  const Eigen::Isometry3d before = route.frame_at(1.59);
  expect_vec(before.translation(), {1.59, 0, 0});
  expect_vec(before.linear().col(0), {1, 0, 0}, 0);
  EXPECT_NEAR(route.radius_at(1.59), kR14, 1e-15);
  // From the centre: the branch frame, the run frame turned 90 deg about z: x = +y, y = -x.
  const Eigen::Isometry3d at = route.frame_at(1.6);
  expect_vec(at.translation(), {1.6, 0, 0});
  expect_vec(at.linear().col(0), {0, 1, 0}, 1e-15);
  expect_vec(at.linear().col(1), {-1, 0, 0}, 1e-15);
  expect_vec(at.linear().col(2), {0, 0, 1}, 1e-15);
  EXPECT_NEAR(route.radius_at(1.6), 0.127, 1e-15);
  // Into the branch chain: 0.5 m of branch leg, then 0.5 m of its straight.
  expect_vec(route.frame_at(2.6).translation(), {1.6, 1.0, 0});
  expect_vec(route.frame_at(route.length_m()).translation(), {1.6, 1.5, 0});
  EXPECT_EQ(route.segment_at(1.7).part, RoutePart::branch_leg);
  EXPECT_EQ(route.segment_at(2.6).id, "t1/straight0");
  // The branch chain starts from the tee's stored branch end frame, bit for bit.
  const CompiledSegment& t1 = net.segments()[net.find("t1")];
  EXPECT_TRUE(net.chains()[t1.branch_chain].X_W_begin.matrix() == t1.branch_leg.X_W_end.matrix());
  EXPECT_TRUE(net.segments()[net.find("t1/straight0")].leg.X_W_begin.matrix() == t1.branch_leg.X_W_end.matrix());

  const auto j = route.next_junction(0.0);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->kind, SegmentKind::tee);
  EXPECT_EQ(j->id, "t1");
  EXPECT_EQ(j->choice, TeeChoice::branch);
  EXPECT_NEAR(j->s_begin_m, 1.0, kTol);
  EXPECT_NEAR(j->s_end_m, 2.1, kTol);
  EXPECT_NEAR(j->angle_rad, M_PI / 2, 1e-15);
  expect_vec(j->turn_toward_P, {0, 1, 0}, 1e-15);
  EXPECT_NEAR(j->radius_begin_m, kR14, 1e-15);
  EXPECT_NEAR(j->radius_end_m, 0.127, 1e-15);
  // nearest_s in the branch: (1.62, 1.2, 0.01) -> 0.6 m above the centre: s = 1.6 + 1.2.
  EXPECT_NEAR(route.nearest_s(Eigen::Vector3d(1.62, 1.2, 0.01)), 2.8, kTol);
}

TEST(TeeRoute, RunRouteGoesStraightOn) {
  const NetworkSpec spec = tee_network();
  const CompiledNetwork net(spec);
  RouteSpec rs;
  rs.choices["t1"] = TeeChoice::run;
  validate(net, rs, "t", "route");
  const Route route = net.route(rs);
  EXPECT_NEAR(route.length_m(), 2.7, kTol);
  expect_vec(route.frame_at(1.6).linear().col(0), {1, 0, 0}, 0);
  expect_vec(route.frame_at(2.7).translation(), {2.7, 0, 0});
  const auto j = route.next_junction(1.5);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->choice, TeeChoice::run);
  EXPECT_NEAR(j->s_end_m, 2.2, kTol);
  EXPECT_EQ(j->turn_toward_P, Eigen::Vector3d::Zero());
  expect_vec(j->opening_toward_P, {0, 1, 0}, 1e-15);
  EXPECT_FALSE(route.next_junction(2.2));
  // The network's nearest centreline point above the tee's centre is on the branch leg.
  const CentrelinePoint c = net.nearest_on_centreline(Eigen::Vector3d(1.6, 0.3, 0.05));
  EXPECT_TRUE(c.on_branch_leg);
  EXPECT_NEAR(c.t_m, 0.3, kTol);
}

TEST(TeeGeometry, LimitsByHand) {
  // 90 deg: the end ring clears at L = R; the opening reaches r either side.
  EXPECT_NEAR(tee_branch_ring_clear_length_m(0.2, 0.1, M_PI / 2), 0.2, 1e-15);
  EXPECT_NEAR(tee_opening_half_length_m(0.2, 0.1, M_PI / 2), 0.1, 1e-15);
  // 45 deg: (R + r / sqrt 2) * sqrt 2 = sqrt 2 R + r; (R / sqrt 2 + r) sqrt 2 = R + sqrt 2 r.
  EXPECT_NEAR(tee_branch_ring_clear_length_m(0.2, 0.1, M_PI / 4), std::sqrt(2.0) * 0.2 + 0.1, 1e-15);
  EXPECT_NEAR(tee_opening_half_length_m(0.2, 0.1, M_PI / 4), 0.2 + std::sqrt(2.0) * 0.1, 1e-15);
}

// The opening along one line of the run's wall against a brute-force scan: points u x + R e(phi)
// (x the run's axis, e(phi) = cos(phi) d + sin(phi) (x cross d), d the branch's direction) stepped
// every 10 um along the axis, each tested directly against the branch cylinder (distance from the
// axis cos(a) x + sin(a) d below r, on the branch's side of the run's axis).
TEST(TeeGeometry, OpeningOnARunLineAgreesWithABruteForceScan) {
  const Eigen::Vector3d x(1, 0, 0), d(0, 1, 0), side(0, 0, 1);
  int crossed = 0, missed = 0;
  for (const double ratio : {0.5, 0.857, 0.964, 0.97}) {
    for (const double angle_deg : {45.0, 60.0, 90.0}) {
      for (double phi_deg = -180.0; phi_deg < 180.0; phi_deg += 7.5) {
        const double R = 0.1778, r = ratio * R, a = angle_deg * M_PI / 180.0, phi = phi_deg * M_PI / 180.0;
        const Eigen::Vector3d b = std::cos(a) * x + std::sin(a) * d;
        const Eigen::Vector3d e = std::cos(phi) * d + std::sin(phi) * side;
        const double step = 1e-5;
        double lo = INFINITY, hi = -INFINITY;
        for (double u = -4 * R; u <= 4 * R; u += step) {
          const Eigen::Vector3d q = u * x + R * e;
          const double along = q.dot(b);
          if (along > 0.0 && (q - along * b).norm() < r) {
            lo = std::min(lo, u);
            hi = std::max(hi, u);
          }
        }
        SCOPED_TRACE(::testing::Message() << "ratio " << ratio << ", " << angle_deg << " deg, phi " << phi_deg);
        const std::optional<AxialInterval> got = tee_opening_on_run_line(R, r, a, phi);
        if (!std::isfinite(lo)) {
          // Missed, or touched at a point (a tangent line: R |sin phi| = r to rounding).
          EXPECT_TRUE(!got.has_value() || got->end_m - got->begin_m < 2 * step);
          ++missed;
          continue;
        }
        ++crossed;
        ASSERT_TRUE(got.has_value());
        EXPECT_NEAR(got->begin_m, lo, step);
        EXPECT_NEAR(got->end_m, hi, step);
      }
    }
  }
  EXPECT_GT(crossed, 20);
  EXPECT_GT(missed, 20);
  // The crown line of the branch (phi = 0) reaches as far as tee_opening_half_length_m says.
  const std::optional<AxialInterval> top = tee_opening_on_run_line(0.2, 0.1, M_PI / 4, 0.0);
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->end_m, tee_opening_half_length_m(0.2, 0.1, M_PI / 4), 1e-15);
}

// --- bad input: key path and message ---

void expect_input_error(const NetworkSpec& spec, const std::string& key, const std::vector<std::string>& parts) {
  try {
    validate(spec, "pipes/main.yaml", "network");
    FAIL() << "no throw for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "pipes/main.yaml");
    EXPECT_EQ(e.key_path(), key) << e.what();
    for (const auto& part : parts) EXPECT_NE(e.detail().find(part), std::string::npos) << part << " in: " << e.detail();
  }
}

TEST(NetworkValidate, BendRadiusSmallerThanPipeRadius) {
  expect_input_error(network({straight(1), bend(90, 0.15, 0)}), "network.segments[1].bend_radius_m",
                     {"greater than the pipe's inner radius 0.1778 m", "got 0.15 m"});
  // Equal is refused too (the inner wall pinches to a line).
  expect_input_error(network({bend(90, kR14, 0)}), "network.segments[0].bend_radius_m", {"got 0.1778 m"});
  // After a reducer the bend is checked against the new radius: 0.16 > 0.1524 is fine.
  EXPECT_NO_THROW(validate(network({reducer(0.3, 12 * kIn), bend(90, 0.16, 0)}), "f", "network"));
}

TEST(NetworkValidate, SegmentsThatDoNotJoinInDiameter) {
  SegmentSpec s = straight(1);
  s.expect_inner_diameter_m = 12 * kIn;
  expect_input_error(network({straight(1), s}), "network.segments[1].expect_inner_diameter_m",
                     {"do not join", "0.3556 m = 14 in", "0.3048 m = 12 in"});
  // After a 14 -> 12 in reducer it joins; a relative difference of 1e-10 still joins.
  s.expect_inner_diameter_m = 12 * kIn * (1 + 1e-10);
  EXPECT_NO_THROW(validate(network({reducer(0.3, 12 * kIn), s}), "f", "network"));
}

TEST(NetworkValidate, SegmentsThatDoNotJoinInInclination) {
  // After a 90 deg bend up the chain is vertical; a segment expecting horizontal does not join.
  SegmentSpec s = straight(1);
  s.expect_inclination_rad = 0.0;
  expect_input_error(network({bend(90, 0.6, 0), s}), "network.segments[1].expect_inclination_rad",
                     {"do not join", "inclination 90 deg", "expects 0 deg"});
  // In a branch: a 45 deg branch toward up leaves at 45 deg inclination.
  SegmentSpec b = straight(1);
  b.expect_inclination_rad = 30 * kDeg;
  expect_input_error(network({tee("t", 1.5, 10 * kIn, 45, 0.0, 0.6, {b})}),
                     "network.segments[0].branch[0].expect_inclination_rad", {"inclination 45 deg", "expects 30 deg"});
  b.expect_inclination_rad = 45 * kDeg;
  EXPECT_NO_THROW(validate(network({tee("t", 1.5, 10 * kIn, 45, 0.0, 0.6, {b})}), "f", "network"));
}

TEST(NetworkValidate, BranchTooWide) {
  // An equal tee is refused: 14 in > 0.97 x 14 = 13.58 in.
  expect_input_error(network({tee("t", 1.5, 14 * kIn, 90, 0.0, 0.6)}), "network.segments[0].branch_inner_diameter_m",
                     {"0.97 x the run's", "degenerate", "model it as 0.97", "0.3556 m = 14 in"});
  expect_input_error(network({tee("t", 1.5, 13.6 * kIn, 90, 0.0, 0.6)}), "network.segments[0].branch_inner_diameter_m",
                     {"0.97 x the run's", "13.6 in"});
  // 13.58 in = 0.97 x 14 in is allowed (and 12.5 in, as before).
  EXPECT_NO_THROW(validate(network({tee("t", 1.5, 0.97 * 14 * kIn, 90, 0.0, 0.6)}), "f", "network"));
  EXPECT_NO_THROW(validate(network({tee("t", 1.5, 12.5 * kIn, 90, 0.0, 0.6)}), "f", "network"));
}

TEST(NetworkValidate, DiameterOutOfRangeAnywhere) {
  expect_input_error(network({straight(1)}, 8 * kIn), "network.inner_diameter_m", {"[9, 22] in", "8 in"});
  expect_input_error(network({straight(1), reducer(0.5, 24 * kIn)}), "network.segments[1].to_inner_diameter_m",
                     {"[9, 22] in", "24 in"});
  expect_input_error(network({tee("t", 1.5, 10 * kIn, 90, 0, 0.6, {straight(1), reducer(0.3, 8.5 * kIn)})}),
                     "network.segments[0].branch[1].to_inner_diameter_m", {"8.5 in"});
}

TEST(NetworkValidate, DuplicateId) {
  SegmentSpec a = straight(1), b = straight(2);
  a.id = "main";
  b.id = "main";
  expect_input_error(network({a, straight(1), b}), "network.segments[2].id",
                     {"unique", "\"main\"", "network.segments[0]"});
  // A given id that equals a compiler-made name collides too.
  SegmentSpec c = straight(1);
  c.id = "straight0";
  expect_input_error(network({straight(1), c}), "network.segments[1].id", {"\"straight0\""});
}

TEST(NetworkValidate, OtherBadEntries) {
  SegmentSpec nan_len = straight(std::nan(""));
  expect_input_error(network({nan_len}), "network.segments[0].length_m", {"finite"});
  SegmentSpec nan_turn = bend(90, 0.6, std::nan(""));
  expect_input_error(network({straight(1), nan_turn}), "network.segments[1].turn_toward_rad", {"finite"});
  expect_input_error(network({straight(0)}), "network.segments[0].length_m", {"(0, 1000] m", "got 0 m"});
  expect_input_error(network({bend(190, 0.6, 0)}), "network.segments[0].bend_angle_rad", {"(0, 180] deg", "190 deg"});
  expect_input_error(network({tee("t", 1.5, 10 * kIn, 30, 0, 0.6)}), "network.segments[0].branch_angle_rad",
                     {"[45, 90] deg", "30 deg"});
  // 90 deg, R = 0.1778, r = 0.127: the end ring clears at 0.1778; with the margin 0.1905.
  expect_input_error(network({tee("t", 1.5, 10 * kIn, 90, 0, 0.15)}), "network.segments[0].branch_length_m",
                     {"[0.1905, 1000] m", "got 0.15 m"});
  // 90 deg: the opening reaches r = 0.127 each side; plus half r each end: run >= 0.381.
  expect_input_error(network({tee("t", 0.3, 10 * kIn, 90, 0, 0.6)}), "network.segments[0].length_m",
                     {"at least 0.381 m", "got 0.3 m"});
  expect_input_error(network({straight(600), straight(500)}), "network.segments[1]", {"1000 m", "1100 m"});
  SegmentSpec s = straight(1);
  s.branch = {straight(1)};
  expect_input_error(network({s}), "network.segments[0].branch", {"only tees"});
  expect_input_error(network({}), "network.segments", {"at least one segment"});
  expect_input_error(network({reducer(0.01, 12 * kIn)}), "network.segments[0].length_m", {"45 deg"});
}

TEST(NetworkValidate, UnvalidatedSpecIsABug) {
  EXPECT_THROW(CompiledNetwork(network({bend(90, 0.1, 0)})), std::logic_error);
}

// --- routes: missing and unknown choices ---

void expect_route_error(const CompiledNetwork& net, const RouteSpec& rs, const std::string& key,
                        const std::vector<std::string>& parts) {
  try {
    validate(net, rs, "scenario.yaml", "route");
    FAIL() << "no throw for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), key) << e.what();
    for (const auto& part : parts) EXPECT_NE(e.detail().find(part), std::string::npos) << part << " in: " << e.detail();
  }
  EXPECT_THROW(net.route(rs), std::logic_error);
}

TEST(RouteValidate, MissingAndUnknownChoices) {
  // t1 on the main chain; t2 inside t1's branch.
  const NetworkSpec spec =
      network({straight(1), tee("t1", 1.2, 11 * kIn, 90, 0, 0.5, {straight(1), tee("t2", 1.0, 9 * kIn, 90, 0, 0.5)}),
               straight(1)},
              kD14);
  // 11 in branch of the 14 in run, 9 in sub-branch: 9 <= 0.97 x 11 holds.
  validate(spec, "t", "network");
  const CompiledNetwork net(spec);
  expect_route_error(net, {}, "route", {"\"t1\"", "run or branch"});
  RouteSpec rs;
  rs.choices["t1"] = TeeChoice::branch;
  expect_route_error(net, rs, "route", {"\"t2\"", "segments[1].branch[1]"});
  rs.choices["t2"] = TeeChoice::run;
  EXPECT_NO_THROW(validate(net, rs, "f", "route"));
  rs.choices["nope"] = TeeChoice::run;
  expect_route_error(net, rs, "route.nope", {"names no segment", "\"t1\", \"t2\""});
  // Taking the run at t1 never reaches t2.
  RouteSpec run;
  run.choices["t1"] = TeeChoice::run;
  run.choices["t2"] = TeeChoice::run;
  expect_route_error(net, run, "route.t2", {"does not reach"});
  RouteSpec not_tee;
  not_tee.choices["t1"] = TeeChoice::run;
  not_tee.choices["straight0"] = TeeChoice::run;
  expect_route_error(net, not_tee, "route.straight0", {"not a tee"});
}

}  // namespace
}  // namespace inpipe::network
