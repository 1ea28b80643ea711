#include "inpipe/network/network_mesh.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"

namespace inpipe::network {
namespace {

// Around a tee's opening: plain run wall kept between the intersection curve and the left-out
// rectangle's sides, in branch radii. Validation keeps half a branch radius between the opening
// and the run's ends (network.cpp), so a quarter fits with a ring to spare.
constexpr double kOpeningMargin_radii = 0.25;
// The tee's curve and the run's column lines (see NetworkMesher::tee): a line whose two crossings
// with the opening are closer than kGraze_m counts as not crossed; a generator sample closer than
// kSampleOffCrossing_columns column widths to a crossing, and a row vertex closer than
// kRowOffCrossing_rows rows to a crossing on its line, are left out, so that no triangle is a sliver.
constexpr double kGraze_m = 1e-3;
constexpr double kSampleOffCrossing_columns = 0.15;
constexpr double kRowOffCrossing_rows = 0.2;
// ... and a generator sample where the curve bulges out of the opening by less than this many chord
// sags of the run's ring.
constexpr double kMinBulge_sags = 5.0;

// Numbers in messages.
std::string num(double value) { return message_number(value); }

// The first problem with options, as (field, message).
std::optional<std::pair<std::string, std::string>> first_problem(const MeshOptions& o, const CompiledNetwork& net) {
  const double d_min = net.min_inner_diameter_m();
  if (!(o.segments_around >= 16 && o.segments_around <= 1024)) {
    return std::make_pair("segments_around",
                          "segments around must be in [16, 1024], got " + std::to_string(o.segments_around));
  }
  if (!(o.ring_spacing_m > 0.0 && o.ring_spacing_m <= 2.0 * d_min)) {
    return std::make_pair("ring_spacing_m", "ring spacing must be in (0, 2 x the smallest inner diameter] = (0, " +
                                                num(2.0 * d_min) + "] m, got " + num(o.ring_spacing_m) + " m");
  }
  if (!(o.bend_ring_spacing_m > 0.0 && o.bend_ring_spacing_m <= 0.5 * d_min)) {
    return std::make_pair("bend_ring_spacing_m",
                          "bend ring spacing must be in (0, smallest inner diameter / 2] = (0, " + num(0.5 * d_min) +
                              "] m, got " + num(o.bend_ring_spacing_m) + " m");
  }
  if (!(o.chunk_length_m > 0.0 && o.chunk_length_m <= kMaxLength_m)) {
    return std::make_pair("chunk_length_m", "chunk length must be in (0, 1000] m, got " + num(o.chunk_length_m) + " m");
  }
  return std::nullopt;
}

// cos and sin of 2 pi j / N, computed once so every ring uses the same values.
struct Trig {
  explicit Trig(int n) : N(n), c(n), s(n) {
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * M_PI * j / n;
      c[j] = std::cos(phi);
      s[j] = std::sin(phi);
    }
  }
  int N;
  std::vector<double> c, s;
};

using Ring = std::vector<Eigen::Vector3d>;

// The only formula for a ring's vertices: joins and chunk boundaries are bitwise shared because
// both sides call it with the same stored frame and radius (or copy its result).
Ring ring_vertices(const Eigen::Isometry3d& X, double r, const Trig& trig) {
  Ring ring(trig.N);
  const Eigen::Vector3d o = X.translation();
  const Eigen::Vector3d y = X.linear().col(1), z = X.linear().col(2);
  for (int j = 0; j < trig.N; ++j) ring[j] = o + r * (trig.c[j] * y + trig.s[j] * z);
  return ring;
}

// Equal intervals of at most `spacing` over `length` (at least one). The small subtraction keeps
// a length that is a whole number of spacings from getting an extra interval through rounding.
int intervals(double length, double spacing) {
  const double n = std::max(1.0, std::ceil(length / spacing - 1e-9));
  check(n < INT_MAX / 4, "mesh_network: too many rings");
  return static_cast<int>(n);
}

// t of ring k of n between t0 and t1: exactly t1 at k = n, so a leg's last ring is its stored end.
double ring_t(double t0, double t1, int k, int n) {
  return k == n ? t1 : t0 + (t1 - t0) * (static_cast<double>(k) / n);
}

struct TubeRing {
  double s_m;  // along the chain, for chunking
  Ring v;
};

int wrap(int j, int n) { return ((j % n) + n) % n; }

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// ---- the tee ----
//
// The run wall in the tee's window keeps the ring/column grid: columns the opening does not reach
// are plain quads; a column the opening cuts is meshed as the polygon(s) of the column strip
// outside the opening, so no triangle spans more than one column and every run triangle lies
// within the grid's own chord sag of the cylinder (why: docs/physics-findings.md section 8, the
// tee mesh artifact). The intersection curve carries the branch's generator points and the points
// where it crosses the run's column lines; the branch stub starts on it.

// A point of the intersection curve as a vertex: its place, its (u along the run, v = R x angle
// from the branch direction) in the unrolled run wall, and its angle psi around the branch and t
// along it.
struct CurvePoint {
  Eigen::Vector3d p;
  Eigen::Vector2d uv;
  double psi = 0.0, t = 0.0;
  int line = INT_MIN;  // the column line it lies on (a crossing), or INT_MIN (a generator sample)
};

// Where a column line of the run wall crosses the opening's boundary: u_low < u_high along the run.
struct Crossing {
  bool crossed = false;
  double u_low = 0.0, u_high = 0.0;
};

// One tee's frames and radii (the run's frame at its start, the branch's at the tee's centre), and
// the maps between the 3-D wall and the unrolled run wall.
struct TeeGeometry {
  TeeGeometry(const CompiledSegment& seg, int segments_around)
      : run(seg.leg),
        br(seg.branch_leg),
        N(segments_around),
        R(run.radius_begin_m),
        r(br.radius_begin_m),
        L(run.length_m),
        Lb(br.length_m),
        o(run.X_W_begin.translation()),
        x(run.X_W_begin.linear().col(0)),
        y(run.X_W_begin.linear().col(1)),
        z(run.X_W_begin.linear().col(2)),
        centre(br.X_W_begin.translation()),
        x_b(br.X_W_begin.linear().col(0)),
        y_b(br.X_W_begin.linear().col(1)),
        z_b(br.X_W_begin.linear().col(2)),
        toward(seg.branch_toward_rad),
        dphi(2.0 * M_PI / N) {}

  const CentrelineLeg& run;
  const CentrelineLeg& br;
  int N;
  double R, r, L, Lb;
  Eigen::Vector3d o, x, y, z;
  Eigen::Vector3d centre, x_b, y_b, z_b;
  double toward, dphi;

  // v without its component along the run's / the branch's axis.
  Eigen::Vector3d perp(const Eigen::Vector3d& v) const { return v - v.dot(x) * x; }
  Eigen::Vector3d perp_b(const Eigen::Vector3d& v) const { return v - v.dot(x_b) * x_b; }

  // (u, v) of a run-wall point.
  Eigen::Vector2d unrolled(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d w = p - o;
    const double angle = std::atan2(w.dot(z), w.dot(y));  // absolute, from y_P toward z_P
    double rel = angle - toward;
    rel = std::remainder(rel, 2.0 * M_PI);  // in [-pi, pi]: the opening is near 0
    return Eigen::Vector2d(x.dot(w), R * rel);
  }

  // (psi, t) of a branch-wall point.
  std::pair<double, double> on_branch(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d w = perp_b(p - centre);
    double psi = std::atan2(w.dot(z_b), w.dot(y_b));
    if (psi < 0.0) psi += 2.0 * M_PI;
    return std::make_pair(psi, x_b.dot(p - centre));
  }

  // v of column line jj (angle dphi jj, unwrapped about the branch direction).
  double line_v(int jj) const { return R * (dphi * jj - toward); }

  // The fractional column of an unrolled point.
  double column(const Eigen::Vector2d& uv) const { return (uv.y() / R + toward) / dphi; }
  // Which strip (between lines jj and jj + 1) a point lies in.
  int strip_of(const CurvePoint& c) const { return static_cast<int>(std::floor(column(c.uv))); }

  // Column line jj meets the opening where the run wall's generator o + u x + R e(phi) lies on the
  // branch cylinder: a quadratic in u, convex, so a line crosses the opening's boundary twice or
  // not at all.
  Crossing crossing(int jj) const {
    Crossing c;
    const double phi = dphi * jj;
    const Eigen::Vector3d e = std::cos(phi) * y + std::sin(phi) * z;
    // Only the wall on the branch's side: the infinite branch cylinder also cuts the far wall.
    if (std::abs(std::remainder(phi - toward, 2.0 * M_PI)) >= 0.5 * M_PI) return c;
    const Eigen::Vector3d w0 = perp_b(o + R * e - centre), d = perp_b(x);
    const double qa = d.squaredNorm(), qb = w0.dot(d), qc = w0.squaredNorm() - r * r;
    const double disc = qb * qb - qa * qc;
    if (!(disc > 0.0)) return c;
    const double sq = std::sqrt(disc);
    const double u1 = (-qb - sq) / qa, u2 = (-qb + sq) / qa;
    // Lines that only graze the opening (roots closer than kGraze_m) count as not crossed; the
    // polyline then cuts that tip by less than the graze.
    if (u2 - u1 < kGraze_m) return c;
    c.crossed = true;
    c.u_low = u1;
    c.u_high = u2;
    return c;
  }
};

// The branch's generator j, centre + t x_b + r e_j, meets the run cylinder |perp(.)| = R where
// |t a + b|^2 = R^2, a = perp(x_b), b = r perp(e_j): the positive root (the other is on the far
// wall), in the form that avoids cancellation. One sample per generator, psi = dphi j.
std::vector<CurvePoint> generator_samples(const TeeGeometry& g, const Trig& trig) {
  std::vector<CurvePoint> samples(g.N);
  const Eigen::Vector3d a = g.perp(g.x_b);
  const double A = a.squaredNorm();
  for (int j = 0; j < g.N; ++j) {
    const Eigen::Vector3d e = trig.c[j] * g.y_b + trig.s[j] * g.z_b;
    const Eigen::Vector3d b = g.r * g.perp(e);
    const double B = a.dot(b), C = b.squaredNorm() - g.R * g.R;  // C < 0: r < R
    const double sq = std::sqrt(B * B - A * C);
    const double t = B >= 0.0 ? -C / (B + sq) : (sq - B) / A;
    samples[j].p = g.centre + t * g.x_b + g.r * e;
    samples[j].uv = g.unrolled(samples[j].p);
    samples[j].psi = g.dphi * j;
    samples[j].t = t;
  }
  return samples;
}

// The column lines the opening crosses: a contiguous range [ja, jb] around the branch direction.
struct CrossedLines {
  int ja = 0, jb = 0;
  std::vector<Crossing> lines;  // line jj at jj - ja
  const Crossing& at(int jj) const { return lines[jj - ja]; }
};

CrossedLines crossed_lines(const TeeGeometry& g) {
  CrossedLines cl;
  const int j_mid = static_cast<int>(std::lround(g.toward / g.dphi));
  int ja = j_mid;  // j_mid itself may fall just outside a narrow opening
  if (!g.crossing(ja).crossed) ja = g.crossing(j_mid + 1).crossed ? j_mid + 1 : j_mid - 1;
  // The opening spans 2 asin(r / R) of the run's wall; with diameters in [9, 22] in that is at
  // least 48 deg, more than two of the coarsest ring's 16 columns.
  check(g.crossing(ja).crossed, "mesh_network: tee opening crosses no column line");
  int jb = ja;
  while (g.crossing(ja - 1).crossed) --ja;
  while (g.crossing(jb + 1).crossed) ++jb;
  check(jb - ja + 3 <= g.N, "mesh_network: tee opening too wide for the ring");
  cl.ja = ja;
  cl.jb = jb;
  cl.lines.resize(jb - ja + 1);
  for (int jj = ja; jj <= jb; ++jj) cl.lines[jj - ja] = g.crossing(jj);
  return cl;
}

// The opening's extent along the run, [u_min, u_max], from its generator samples and crossings.
std::pair<double, double> opening_extent(const std::vector<CurvePoint>& samples, const CrossedLines& cl) {
  double u_min = INFINITY, u_max = -INFINITY;
  for (const CurvePoint& c : samples) {
    u_min = std::min(u_min, c.uv.x());
    u_max = std::max(u_max, c.uv.x());
  }
  for (const Crossing& c : cl.lines) {
    u_min = std::min(u_min, c.u_low);
    u_max = std::max(u_max, c.u_high);
  }
  return {u_min, u_max};
}

// A sample that bulges out of the opening (a locally concave stretch of the curve, which 45 deg
// branches have) by less than a few chord sags would be the tip of a sliver whose normal points
// far off the axis: left out, the polyline there is that much straighter.
void drop_shallow_bulges(std::vector<CurvePoint>& curve, const TeeGeometry& g) {
  double loop2 = 0.0;
  for (size_t i = 0; i < curve.size(); ++i) loop2 += cross2(curve[i].uv, curve[(i + 1) % curve.size()].uv);
  const double hole_sign = loop2 > 0.0 ? 1.0 : -1.0;  // the loop's turning sense in (u, v)
  const double min_bulge = kMinBulge_sags * chord_sag_m(g.R, g.N);
  bool dropped = true;
  while (dropped) {
    dropped = false;
    const int n = static_cast<int>(curve.size());
    for (int i = 0; i < n; ++i) {
      if (curve[i].line != INT_MIN) continue;
      const Eigen::Vector2d &p = curve[wrap(i - 1, n)].uv, &q = curve[i].uv, &w = curve[wrap(i + 1, n)].uv;
      const double turn = hole_sign * cross2(q - p, w - q);  // < 0: q bulges out of the opening
      const double height = std::abs(cross2(w - p, q - p)) / (w - p).norm();
      if (turn < 0.0 && height < min_bulge) {
        curve.erase(curve.begin() + i);
        dropped = true;
        break;
      }
    }
  }
}

// The curve's vertices, ordered by psi: the crossings, and the generator samples not too close to
// a crossing (they would make slivers) nor on a shallow bulge.
std::vector<CurvePoint> intersection_curve(const TeeGeometry& g, const CrossedLines& cl,
                                           const std::vector<CurvePoint>& samples) {
  std::vector<CurvePoint> curve;
  for (int jj = cl.ja; jj <= cl.jb; ++jj) {
    const Crossing& c = cl.at(jj);
    const double phi = g.dphi * jj;
    const Eigen::Vector3d e = std::cos(phi) * g.y + std::sin(phi) * g.z;
    for (const double u : {c.u_low, c.u_high}) {
      CurvePoint cp;
      cp.p = g.o + u * g.x + g.R * e;
      cp.uv = Eigen::Vector2d(u, g.line_v(jj));
      std::tie(cp.psi, cp.t) = g.on_branch(cp.p);
      cp.line = jj;
      curve.push_back(cp);
    }
  }
  const double keep_off_crossing_m = kSampleOffCrossing_columns * g.R * g.dphi;
  const size_t n_crossings = curve.size();
  for (const CurvePoint& c : samples) {
    const double k = g.column(c.uv);
    // Samples beyond the crossed range exist only where a line grazes the opening: dropped.
    bool keep = k > cl.ja - 1 && k < cl.jb + 1;
    for (size_t i = 0; i < n_crossings && keep; ++i) keep = (curve[i].uv - c.uv).norm() >= keep_off_crossing_m;
    if (keep) curve.push_back(c);
  }
  std::sort(curve.begin(), curve.end(), [](const CurvePoint& p, const CurvePoint& q) { return p.psi < q.psi; });
  drop_shallow_bulges(curve, g);
  return curve;
}

// The tee's window along the run, [t_a, t_b], and its rows (rings), n2 intervals apart.
struct TeeWindow {
  double t_a = 0.0, t_b = 0.0;
  double row_spacing_m = 0.0;
  int n2 = 0;
  std::vector<Ring> rows;
  std::vector<double> row_t;
};

// A polygon vertex: its index in the mesh and its unrolled coordinates.
struct Node {
  int vertex;
  Eigen::Vector2d uv;
};

// The column strips the opening cuts, [ja - 1, jb], as polygons counter-clockwise in (u, v)
// (inward-facing, like the grid's quads) over the window's row vertices (row-major from index 0)
// and the curve's vertices (from curve0).
class CutStrips {
 public:
  CutStrips(const TeeGeometry& g, const TeeWindow& w, const CrossedLines& cl, const std::vector<CurvePoint>& curve,
            int curve0)
      : g_(g),
        w_(w),
        cl_(cl),
        curve_(curve),
        curve0_(curve0),
        M_(static_cast<int>(curve.size())),
        keep_off_crossing_(kRowOffCrossing_rows * w.row_spacing_m) {}

  // The polygon(s) of strip jj (between lines jj and jj + 1): below and above the opening when
  // both lines are crossed, else one polygon around the opening's tip.
  std::vector<std::vector<Node>> polygons(int jj) const {
    const double inf = INFINITY;
    const bool left = jj >= cl_.ja, right = jj + 1 <= cl_.jb;  // line jj / line jj + 1 crossed
    if (left && right) {
      const Crossing &c_l = cl_.at(jj), &c_r = cl_.at(jj + 1);
      const int l_lo = find_crossing(jj, true), l_hi = find_crossing(jj, false);
      const int r_lo = find_crossing(jj + 1, true), r_hi = find_crossing(jj + 1, false);
      std::vector<Node> lower = line_rows(jj, -inf, c_l.u_low);
      lower.push_back(curve_node(l_lo));
      append(lower, arc(l_lo, r_lo, jj));
      lower.push_back(curve_node(r_lo));
      append(lower, reversed(line_rows(jj + 1, -inf, c_r.u_low)));
      std::vector<Node> upper{curve_node(l_hi)};
      append(upper, line_rows(jj, c_l.u_high, inf));
      append(upper, reversed(line_rows(jj + 1, c_r.u_high, inf)));
      upper.push_back(curve_node(r_hi));
      append(upper, arc(r_hi, l_hi, jj));
      return {lower, upper};
    }
    if (left) {
      const Crossing& c_l = cl_.at(jj);
      const int l_lo = find_crossing(jj, true), l_hi = find_crossing(jj, false);
      std::vector<Node> p = line_rows(jj, -inf, c_l.u_low);
      p.push_back(curve_node(l_lo));
      append(p, arc(l_lo, l_hi, jj));
      p.push_back(curve_node(l_hi));
      append(p, line_rows(jj, c_l.u_high, inf));
      append(p, reversed(line_rows(jj + 1, -inf, inf)));
      return {p};
    }
    check(right, "mesh_network: tee strip without a crossed line");
    const Crossing& c_r = cl_.at(jj + 1);
    const int r_lo = find_crossing(jj + 1, true), r_hi = find_crossing(jj + 1, false);
    std::vector<Node> p = line_rows(jj, -inf, inf);
    append(p, reversed(line_rows(jj + 1, c_r.u_high, inf)));
    p.push_back(curve_node(r_hi));
    append(p, arc(r_hi, r_lo, jj));
    p.push_back(curve_node(r_lo));
    append(p, reversed(line_rows(jj + 1, -inf, c_r.u_low)));
    return {p};
  }

 private:
  Node row_node(int k, int jj) const {
    return Node{k * g_.N + wrap(jj, g_.N), Eigen::Vector2d(w_.row_t[k], g_.line_v(jj))};
  }
  Node curve_node(int i) const { return Node{curve0_ + i, curve_[i].uv}; }

  // Row vertices of line jj with u in (lo, hi), in increasing u; rows 0 and n2 always (the opening
  // is a margin away from them), the others unless within keep_off_crossing of a crossing.
  std::vector<Node> line_rows(int jj, double lo, double hi) const {
    std::vector<Node> out;
    const bool cut = jj >= cl_.ja && jj <= cl_.jb;
    for (int k = 0; k <= w_.n2; ++k) {
      const double u = w_.row_t[k];
      if (!(u > lo && u < hi)) continue;
      if (cut && k > 0 && k < w_.n2) {
        const Crossing& c = cl_.at(jj);
        if (std::abs(u - c.u_low) < keep_off_crossing_ || std::abs(u - c.u_high) < keep_off_crossing_) continue;
      }
      out.push_back(row_node(k, jj));
    }
    return out;
  }

  // The curve vertex of line jj's lower or upper crossing.
  int find_crossing(int jj, bool low) const {
    for (int i = 0; i < M_; ++i)
      if (curve_[i].line == jj && (curve_[i].uv.x() == (low ? cl_.at(jj).u_low : cl_.at(jj).u_high))) return i;
    check(false, "mesh_network: tee crossing vertex missing");
    return -1;
  }

  // The curve's vertices strictly between crossings from and to along the loop (either way round),
  // taking the way whose vertices are all samples inside strip jj.
  std::vector<Node> arc(int from, int to, int jj) const {
    for (const int dir : {1, -1}) {
      std::vector<Node> out;
      bool ok = true;
      for (int i = wrap(from + dir, M_); i != to; i = wrap(i + dir, M_)) {
        if (curve_[i].line != INT_MIN || g_.strip_of(curve_[i]) != jj) {
          ok = false;
          break;
        }
        out.push_back(curve_node(i));
      }
      if (ok) return out;
    }
    check(false, "mesh_network: tee curve leaves its column strip");
    return std::vector<Node>{};
  }

  static void append(std::vector<Node>& poly, const std::vector<Node>& part) {
    poly.insert(poly.end(), part.begin(), part.end());
  }
  static std::vector<Node> reversed(std::vector<Node> v) {
    std::reverse(v.begin(), v.end());
    return v;
  }

  const TeeGeometry& g_;
  const TeeWindow& w_;
  const CrossedLines& cl_;
  const std::vector<CurvePoint>& curve_;
  int curve0_;
  int M_;
  double keep_off_crossing_;
};

// ---- triangulating a cut strip's polygon ----

double area2(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& w) {
  return cross2(q - p, w - p);
}

// Which vertex pairs (p, q) of a simple polygon, counter-clockwise in uv, are edges or internal
// diagonals (inside the interior angle at both ends, crossing no edge); n x n, symmetric.
std::vector<char> internal_diagonals(const std::vector<Eigen::Vector2d>& uv, double eps) {
  const int n = static_cast<int>(uv.size());
  // Does segment pq cross or touch segment ab anywhere but at a shared endpoint?
  auto touches = [&](int p, int q, int a, int b) {
    if (a == p || a == q || b == p || b == q) return false;
    const double d1 = area2(uv[p], uv[q], uv[a]), d2 = area2(uv[p], uv[q], uv[b]);
    const double d3 = area2(uv[a], uv[b], uv[p]), d4 = area2(uv[a], uv[b], uv[q]);
    if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
      return true;
    auto on = [&](int s, int e, int v, double d) {
      if (std::abs(d) > eps) return false;
      const Eigen::Vector2d se = uv[e] - uv[s], sv = uv[v] - uv[s];
      const double t = sv.dot(se) / se.squaredNorm();
      return t >= 0.0 && t <= 1.0;
    };
    return on(p, q, a, d1) || on(p, q, b, d2) || on(a, b, p, d3) || on(a, b, q, d4);
  };
  // Inside the polygon's interior angle at p.
  auto in_cone = [&](int p, int q) {
    const Eigen::Vector2d &prev = uv[(p + n - 1) % n], &at = uv[p], &next = uv[(p + 1) % n], &to = uv[q];
    if (area2(prev, at, next) > 0.0)  // convex vertex
      return area2(at, next, to) > eps && area2(at, to, prev) > eps;
    return !(area2(at, to, next) >= -eps && area2(at, prev, to) >= -eps);
  };
  std::vector<char> diagonal(size_t(n) * n, 0);
  for (int p = 0; p < n; ++p) {
    for (int q = p + 1; q < n; ++q) {
      bool ok;
      if (q == p + 1 || (p == 0 && q == n - 1)) {
        ok = true;  // an edge
      } else {
        ok = in_cone(p, q) && in_cone(q, p);
        for (int e = 0; e < n && ok; ++e) ok = !touches(p, q, e, (e + 1) % n);
      }
      diagonal[size_t(p) * n + q] = diagonal[size_t(q) * n + p] = ok;
    }
  }
  return diagonal;
}

// How good triangle (p, q, w) of the polygon is: first how well its 3-D normal faces the run's
// axis (in steps of 1e-3), then its smallest angle in uv; -inf for a degenerate one.
double triangle_score(const TriangleMesh& mesh, const std::vector<int>& idx, const std::vector<Eigen::Vector2d>& uv,
                      int p, int q, int w, double eps, const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis) {
  const double a2 = area2(uv[p], uv[q], uv[w]);
  if (!(a2 > eps)) return -static_cast<double>(INFINITY);
  const Eigen::Vector3d &P = mesh.vertices_W[idx[p]], &Q = mesh.vertices_W[idx[q]], &W = mesh.vertices_W[idx[w]];
  const Eigen::Vector3d centroid = (P + Q + W) / 3.0;
  const Eigen::Vector3d off = centroid - axis_point - (centroid - axis_point).dot(axis) * axis;
  const double facing = -(Q - P).cross(W - P).normalized().dot(off.normalized());
  double angle = INFINITY;
  const int v[3] = {p, q, w};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e1 = (uv[v[(k + 1) % 3]] - uv[v[k]]).normalized(),
                          e2 = (uv[v[(k + 2) % 3]] - uv[v[k]]).normalized();
    angle = std::min(angle, std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)));
  }
  return std::floor(facing * 1e3) + 0.5 * angle;  // angle / 2 < 1: facing decides first (double)
}

// Triangulates a simple polygon of run-wall vertices, counter-clockwise in the unrolled
// coordinates uv: of all triangulations by internal diagonals (dynamic programming over the
// polygon's vertex ranges), the one whose worst triangle is best by triangle_score (a sliver in uv
// is a steep facet on the wall). The triangles' areas must add up to the polygon's (checked).
void triangulate_polygon(TriangleMesh& mesh, const std::vector<int>& idx, const std::vector<Eigen::Vector2d>& uv,
                         const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis) {
  const int n = static_cast<int>(uv.size());
  double polygon2 = 0.0;
  for (int k = 0; k < n; ++k) polygon2 += cross2(uv[k], uv[(k + 1) % n]);
  check(n >= 3 && polygon2 > 0.0, "mesh_network: tee strip polygon is not counter-clockwise");
  double scale2 = 0.0;
  for (int k = 0; k < n; ++k) scale2 = std::max(scale2, (uv[(k + 1) % n] - uv[k]).squaredNorm());
  const double eps = 1e-12 * scale2;
  const std::vector<char> diagonal = internal_diagonals(uv, eps);
  // best[p][q] (q > p): the best worst-triangle score of triangulating vertices p..q (with the
  // chord pq), and the apex chosen.
  std::vector<double> best(size_t(n) * n, -INFINITY);
  std::vector<int> apex(size_t(n) * n, -1);
  for (int p = 0; p + 1 < n; ++p) best[size_t(p) * n + p + 1] = INFINITY;
  for (int len = 2; len < n; ++len) {
    for (int p = 0; p + len < n; ++p) {
      const int q = p + len;
      if (!diagonal[size_t(p) * n + q]) continue;
      for (int k = p + 1; k < q; ++k) {
        if (!diagonal[size_t(p) * n + k] || !diagonal[size_t(k) * n + q]) continue;
        const double v = std::min({best[size_t(p) * n + k], best[size_t(k) * n + q],
                                   triangle_score(mesh, idx, uv, p, k, q, eps, axis_point, axis)});
        if (v > best[size_t(p) * n + q]) {
          best[size_t(p) * n + q] = v;
          apex[size_t(p) * n + q] = k;
        }
      }
    }
  }
  check(std::isfinite(best[size_t(0) * n + n - 1]), "mesh_network: tee strip polygon has no triangulation");
  double sum2 = 0.0;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [p, q] = todo.back();
    todo.pop_back();
    if (q - p < 2) continue;
    const int k = apex[size_t(p) * n + q];
    mesh.triangles.push_back({idx[p], idx[k], idx[q]});
    sum2 += area2(uv[p], uv[k], uv[q]);
    todo.push_back({p, k});
    todo.push_back({k, q});
  }
  check(std::abs(sum2 - polygon2) <= 1e-9 * polygon2, "mesh_network: tee strip triangles overlap");
}

// Drops the vertices no triangle uses, renumbering the triangles.
void compact(TriangleMesh& mesh) {
  std::vector<int> new_index(mesh.vertices_W.size(), -1);
  for (const auto& t : mesh.triangles) {
    for (int v : t) new_index[v] = 0;
  }
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(mesh.vertices_W.size());
  for (size_t v = 0; v < mesh.vertices_W.size(); ++v) {
    if (new_index[v] < 0) continue;
    new_index[v] = static_cast<int>(kept.size());
    kept.push_back(mesh.vertices_W[v]);
  }
  for (auto& t : mesh.triangles) {
    for (int& v : t) v = new_index[v];
  }
  mesh.vertices_W = std::move(kept);
}

class NetworkMesher {
 public:
  NetworkMesher(const CompiledNetwork& net, const MeshOptions& o) : net_(net), opt_(o), trig_(o.segments_around) {}

  std::vector<TriangleMesh> run() {
    const auto& chains = net_.chains();
    std::vector<std::optional<Ring>> start(chains.size());
    start[0] = ring_vertices(chains[0].X_W_begin, chains[0].radius_begin_m, trig_);
    // Branch chains come after their parent chain, so their start ring is known when reached.
    for (size_t c = 0; c < chains.size(); ++c) {
      check(start[c].has_value(), "mesh_network: chain start ring missing");
      mesh_chain(chains[c], *start[c], start);
    }
    return std::move(out_);
  }

 private:
  void append_leg(std::vector<TubeRing>& tube, const CentrelineLeg& leg, double t0, double t1, double spacing,
                  double s_leg_begin) {
    const int n = intervals(t1 - t0, spacing);
    for (int k = 1; k <= n; ++k) {
      const double t = ring_t(t0, t1, k, n);
      tube.push_back(TubeRing{s_leg_begin + t, ring_vertices(leg.frame_at(t), leg.radius_at(t), trig_)});
    }
  }

  void mesh_chain(const Chain& chain, const Ring& first, std::vector<std::optional<Ring>>& start) {
    std::vector<TubeRing> tube{TubeRing{0.0, first}};
    double s = 0.0;
    for (int index : chain.segments) {
      const CompiledSegment& seg = net_.segments()[index];
      const CentrelineLeg& leg = seg.leg;
      switch (seg.kind) {
        case SegmentKind::straight:
          append_leg(tube, leg, 0.0, leg.length_m, opt_.ring_spacing_m, s);
          break;
        case SegmentKind::bend:
        case SegmentKind::reducer:
          append_leg(tube, leg, 0.0, leg.length_m, opt_.bend_ring_spacing_m, s);
          break;
        case SegmentKind::tee: {
          const Ring branch_start = tee(seg, tube, s);
          start[seg.branch_chain] = branch_start;
          break;
        }
      }
      s += leg.length_m;
    }
    flush(tube);
  }

  // Splits rings [0, M] of a tube into chunks at ring boundaries, about chunk_length_m each.
  void flush(const std::vector<TubeRing>& tube) {
    const int M = static_cast<int>(tube.size()) - 1;
    if (M < 1) return;
    const double s0 = tube.front().s_m, total = tube.back().s_m - s0;
    const int n_chunks = static_cast<int>(std::clamp(std::round(total / opt_.chunk_length_m), 1.0, double(M)));
    int begin = 0;
    for (int c = 1; c <= n_chunks; ++c) {
      int end = M;
      if (c < n_chunks) {
        const double target = s0 + total * (static_cast<double>(c) / n_chunks);
        end = static_cast<int>(
            std::lower_bound(tube.begin(), tube.end(), target, [](const TubeRing& r, double v) { return r.s_m < v; }) -
            tube.begin());
        end = std::clamp(end, begin + 1, M);
        if (end == M) continue;  // leave the rest to the last chunk
      }
      if (end <= begin) continue;
      emit_tube(tube, begin, end);
      begin = end;
    }
  }

  void emit_tube(const std::vector<TubeRing>& tube, int begin, int end) {
    const int N = trig_.N;
    TriangleMesh mesh;
    mesh.vertices_W.reserve(size_t(end - begin + 1) * N);
    for (int k = begin; k <= end; ++k)
      mesh.vertices_W.insert(mesh.vertices_W.end(), tube[k].v.begin(), tube[k].v.end());
    mesh.triangles.reserve(size_t(end - begin) * N * 2);
    for (int k = 0; k < end - begin; ++k) add_grid_row(mesh, k * N, (k + 1) * N, 0, N);
    out_.push_back(std::move(mesh));
  }

  // Quads between ring offsets a0 (behind) and c0 (ahead) for columns [j0, j1) (j1 - j0 <= N,
  // indices taken mod N); the same winding as mesh_straight_pipe: the normal points to the axis.
  void add_grid_row(TriangleMesh& mesh, int a0, int c0, int j0, int j1) const {
    const int N = trig_.N;
    for (int jj = j0; jj < j1; ++jj) {
      const int j = wrap(jj, N), jn = wrap(jj + 1, N);
      const int a = a0 + j, b = a0 + jn, c = c0 + j, d = c0 + jn;
      mesh.triangles.push_back({a, c, b});
      mesh.triangles.push_back({b, c, d});
    }
  }

  // The tee: appends the run's plain start to the tube, flushes it, emits the opening's chunk (the
  // run wall in the window and the branch stub), restarts the tube with the run's plain end, and
  // returns the branch chain's start ring.
  Ring tee(const CompiledSegment& seg, std::vector<TubeRing>& tube, double s_begin) {
    const TeeGeometry g(seg, trig_.N);
    const std::vector<CurvePoint> samples = generator_samples(g, trig_);
    const CrossedLines cl = crossed_lines(g);
    const TeeWindow w = open_window(g, samples, cl, tube, s_begin);
    flush(tube);
    const std::vector<CurvePoint> curve = intersection_curve(g, cl, samples);

    TriangleMesh mesh;
    const TeeVertices v = add_tee_vertices(mesh, g, w, curve, samples);
    mesh_window(mesh, g, w, cl, curve, v.curve0);
    mesh_stub(mesh, g, curve, v);
    // Drop the window's vertices inside the opening, which no triangle uses.
    compact(mesh);
    out_.push_back(std::move(mesh));

    // The tube restarts with the window's last row and the run's plain end.
    tube.assign(1, TubeRing{s_begin + w.t_b, w.rows.back()});
    append_leg(tube, g.run, w.t_b, g.L, opt_.ring_spacing_m, s_begin);
    return v.branch_end;
  }

  // The window along the run (the opening's extent plus the margin each side); appends the plain
  // run up to it to the tube, whose last ring becomes the window's first row.
  TeeWindow open_window(const TeeGeometry& g, const std::vector<CurvePoint>& samples, const CrossedLines& cl,
                        std::vector<TubeRing>& tube, double s_begin) {
    TeeWindow w;
    const auto [u_min, u_max] = opening_extent(samples, cl);
    const double margin = kOpeningMargin_radii * g.r;
    w.t_a = u_min - margin;
    w.t_b = u_max + margin;
    check(w.t_a > 0.0 && w.t_b < g.L, "mesh_network: tee opening does not fit in its run");
    append_leg(tube, g.run, 0.0, w.t_a, opt_.ring_spacing_m, s_begin);
    // Window rows: bend_ring_spacing_m, or closer, down to about the columns' arc spacing (square
    // cells) but not below half the margin.
    w.row_spacing_m = std::min(opt_.bend_ring_spacing_m, std::max(g.R * g.dphi, 0.5 * margin));
    w.n2 = intervals(w.t_b - w.t_a, w.row_spacing_m);
    w.rows.push_back(tube.back().v);
    w.row_t.push_back(w.t_a);
    for (int k = 1; k <= w.n2; ++k) {
      const double t = ring_t(w.t_a, w.t_b, k, w.n2);
      w.rows.push_back(ring_vertices(g.run.frame_at(t), g.R, trig_));
      w.row_t.push_back(t);
    }
    return w;
  }

  // Where the tee chunk's vertex groups start, the stub's ring count K, and the branch's end ring.
  struct TeeVertices {
    int curve0 = 0, ring1 = 0, stub2 = 0, K = 0;
    Ring branch_end;
  };

  // Vertices: window rows (row-major), the curve, then the stub's rings 1..K. Ring 1 has a vertex
  // on the generator of each curve vertex (so the first row of the stub is quads along the
  // generators); rings 2..K are the branch's N generators; both run from the curve to the end ring.
  TeeVertices add_tee_vertices(TriangleMesh& mesh, const TeeGeometry& g, const TeeWindow& w,
                               const std::vector<CurvePoint>& curve, const std::vector<CurvePoint>& samples) const {
    const int N = trig_.N;
    TeeVertices v;
    for (const Ring& row : w.rows) mesh.vertices_W.insert(mesh.vertices_W.end(), row.begin(), row.end());
    v.curve0 = static_cast<int>(mesh.vertices_W.size());
    for (const CurvePoint& c : curve) mesh.vertices_W.push_back(c.p);
    const double t_min =
        std::min_element(samples.begin(), samples.end(), [](const CurvePoint& a, const CurvePoint& b) {
          return a.t < b.t;
        })->t;
    v.K = std::max(2, intervals(g.Lb - t_min, opt_.bend_ring_spacing_m));
    v.ring1 = static_cast<int>(mesh.vertices_W.size());
    for (const CurvePoint& c : curve) {
      const Eigen::Vector3d e = std::cos(c.psi) * g.y_b + std::sin(c.psi) * g.z_b;
      mesh.vertices_W.push_back(g.centre + ring_t(c.t, g.Lb, 1, v.K) * g.x_b + g.r * e);
    }
    v.stub2 = static_cast<int>(mesh.vertices_W.size());
    v.branch_end = ring_vertices(g.br.X_W_end, g.r, trig_);
    for (int k = 2; k <= v.K; ++k) {
      if (k == v.K) {
        mesh.vertices_W.insert(mesh.vertices_W.end(), v.branch_end.begin(), v.branch_end.end());
      } else {
        for (int j = 0; j < N; ++j) {
          const double t = ring_t(samples[j].t, g.Lb, k, v.K);
          mesh.vertices_W.push_back(g.centre + t * g.x_b + g.r * (trig_.c[j] * g.y_b + trig_.s[j] * g.z_b));
        }
      }
    }
    return v;
  }

  // Run wall in the window: plain quads outside the cut strips [ja - 1, jb], then each cut strip's
  // polygons, triangulated.
  void mesh_window(TriangleMesh& mesh, const TeeGeometry& g, const TeeWindow& w, const CrossedLines& cl,
                   const std::vector<CurvePoint>& curve, int curve0) const {
    const int N = trig_.N;
    for (int k = 0; k < w.n2; ++k) add_grid_row(mesh, k * N, (k + 1) * N, cl.jb + 1, cl.ja - 1 + N);
    const CutStrips strips(g, w, cl, curve, curve0);
    for (int jj = cl.ja - 1; jj <= cl.jb; ++jj) {
      for (const auto& poly : strips.polygons(jj)) {
        std::vector<int> idx;
        std::vector<Eigen::Vector2d> uv;
        for (const Node& n : poly) {
          idx.push_back(n.vertex);
          uv.push_back(n.uv);
        }
        triangulate_polygon(mesh, idx, uv, g.o, g.x);
      }
    }
  }

  // The stub: curve to ring 1 along the generators, ring 1 zipped to ring 2, then plain rings.
  void mesh_stub(TriangleMesh& mesh, const TeeGeometry& g, const std::vector<CurvePoint>& curve,
                 const TeeVertices& v) const {
    const int N = trig_.N, M = static_cast<int>(curve.size());
    for (int i = 0; i < M; ++i) {
      const int a0 = v.curve0 + i, b0 = v.curve0 + (i + 1) % M, c0 = v.ring1 + i, d0 = v.ring1 + (i + 1) % M;
      mesh.triangles.push_back({a0, c0, b0});
      mesh.triangles.push_back({b0, c0, d0});
    }
    zip_stub_band(mesh, g, curve, v);
    for (int k = 0; k + 2 < v.K; ++k) add_grid_row(mesh, v.stub2 + k * N, v.stub2 + (k + 1) * N, 0, N);
  }

  // Ring 1 (M vertices, at the curve's psi) to ring 2 (N generators): each step takes the next
  // vertex of one ring; of the two triangles that keep the band's order in (t, r psi) the one whose
  // normal faces the branch's axis better (ring 1 follows the curve's t, which on a 45 deg branch
  // changes fast with psi: by angle alone it made needles).
  void zip_stub_band(TriangleMesh& mesh, const TeeGeometry& g, const std::vector<CurvePoint>& curve,
                     const TeeVertices& v) const {
    const int N = trig_.N, M = static_cast<int>(curve.size());
    const int ring1 = v.ring1, stub2 = v.stub2;
    int i = 0, k = 0;
    auto psi1 = [&](int ii) { return ii < M ? curve[ii].psi : curve[0].psi + 2.0 * M_PI; };
    auto psi2 = [&](int kk) { return g.dphi * kk; };
    auto tp = [&](int vertex, double psi) {
      return Eigen::Vector2d(g.x_b.dot(mesh.vertices_W[vertex] - g.centre), g.r * psi);
    };
    auto facing = [&](int p, int q, int w) {
      const Eigen::Vector3d &P = mesh.vertices_W[p], &Q = mesh.vertices_W[q], &W = mesh.vertices_W[w];
      const Eigen::Vector3d c = (P + Q + W) / 3.0;
      const Eigen::Vector3d off = g.perp_b(c - g.centre);
      return -(Q - P).cross(W - P).normalized().dot(off.normalized());
    };
    while (i < M || k < N) {
      const int c_i = ring1 + i % M, c_n = ring1 + (i + 1) % M;
      const int r_k = stub2 + k % N, r_n = stub2 + (k + 1) % N;
      bool advance_1 = k == N;
      if (i < M && k < N) {
        const Eigen::Vector2d a = tp(c_i, psi1(i)), b = tp(r_k, psi2(k)), c1 = tp(c_n, psi1(i + 1)),
                              c2 = tp(r_n, psi2(k + 1));
        const bool ok1 = cross2(b - a, c1 - a) > 0.0, ok2 = cross2(b - a, c2 - a) > 0.0;
        if (ok1 && ok2) {
          advance_1 = facing(c_i, r_k, c_n) >= facing(c_i, r_k, r_n);
        } else {
          advance_1 = ok1 || (!ok2 && psi1(i + 1) <= psi2(k + 1));
        }
      }
      if (advance_1) {
        mesh.triangles.push_back({c_i, r_k, c_n});
        ++i;
      } else {
        mesh.triangles.push_back({c_i, r_k, r_n});
        ++k;
      }
    }
  }

  const CompiledNetwork& net_;
  const MeshOptions& opt_;
  Trig trig_;
  std::vector<TriangleMesh> out_;
};

}  // namespace

void validate(const MeshOptions& options, const CompiledNetwork& network, const std::string& file,
              const std::string& key_prefix) {
  if (const auto problem = first_problem(options, network)) {
    throw InputError(file, key_prefix.empty() ? problem->first : key_prefix + "." + problem->first, problem->second);
  }
}

std::vector<TriangleMesh> mesh_network(const CompiledNetwork& network, const MeshOptions& options) {
  check(!first_problem(options, network).has_value(),
        "mesh_network: mesh options were not validated");
  return NetworkMesher(network, options).run();
}

}  // namespace inpipe::network
