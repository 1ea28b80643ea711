#include "network/network_mesh.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "core/text.hpp"

namespace inpipe::network {
namespace {

// Around a tee's opening: plain run wall kept between the intersection curve and the left-out
// rectangle's sides, in branch radii. Validation keeps half a branch radius between the opening
// and the run's ends (network.cpp), so a quarter fits with a ring to spare.
constexpr double kOpeningMargin_radii = 0.25;

// Numbers in messages.
std::string num(double value) { return message_number(value); }

// The first problem with options, as (field, message).
std::optional<std::pair<std::string, std::string>> first_problem(const MeshOptions& o, double d_min) {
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

  // The tee: appends the run's plain start to the tube, flushes it, emits the opening's chunk,
  // restarts the tube with the run's plain end, and returns the branch chain's start ring.
  Ring tee(const CompiledSegment& seg, std::vector<TubeRing>& tube, double s_begin) {
    const int N = trig_.N;
    const CentrelineLeg& run = seg.leg;
    const CentrelineLeg& br = seg.branch_leg;
    const double R = run.radius_begin_m, r = br.radius_begin_m, L = run.length_m, Lb = br.length_m;
    const Eigen::Vector3d o = run.X_W_begin.translation();
    const Eigen::Vector3d x = run.X_W_begin.linear().col(0);
    const Eigen::Vector3d centre = br.X_W_begin.translation();
    const Eigen::Vector3d x_b = br.X_W_begin.linear().col(0), y_b = br.X_W_begin.linear().col(1),
                          z_b = br.X_W_begin.linear().col(2);
    const double toward = seg.branch_toward_rad;
    const Eigen::Vector3d d_b = run.X_W_begin.linear() * Eigen::Vector3d(0.0, std::cos(toward), std::sin(toward));
    const Eigen::Vector3d e_b = x.cross(d_b);  // the run's angle increases from d_b toward e_b

    // The intersection curve: generator j of the branch, centre + t x_b + r e_j, meets the run
    // cylinder |perp(.)| = R where |t a + b|^2 = R^2, a = perp(x_b), b = r perp(e_j): the positive
    // root (the other is on the far wall), in the form that avoids cancellation.
    auto perp = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v - v.dot(x) * x; };
    Ring curve(N);
    std::vector<double> t_gen(N);
    std::vector<Eigen::Vector2d> curve_uv(N);  // unrolled: (t along the run, R * angle from d_b)
    const Eigen::Vector3d a = perp(x_b);
    const double A = a.squaredNorm();
    double u_min = INFINITY, u_max = -INFINITY, al_min = INFINITY, al_max = -INFINITY;
    for (int j = 0; j < N; ++j) {
      const Eigen::Vector3d e = trig_.c[j] * y_b + trig_.s[j] * z_b;
      const Eigen::Vector3d b = r * perp(e);
      const double B = a.dot(b), C = b.squaredNorm() - R * R;  // C < 0: r < R
      const double sq = std::sqrt(B * B - A * C);
      const double t = B >= 0.0 ? -C / (B + sq) : (sq - B) / A;
      t_gen[j] = t;
      curve[j] = centre + t * x_b + r * e;
      const Eigen::Vector3d w = curve[j] - centre;
      const double alpha = std::atan2(w.dot(e_b), w.dot(d_b));
      curve_uv[j] = Eigen::Vector2d(x.dot(curve[j] - o), R * alpha);
      u_min = std::min(u_min, curve_uv[j].x());
      u_max = std::max(u_max, curve_uv[j].x());
      al_min = std::min(al_min, alpha);
      al_max = std::max(al_max, alpha);
    }

    // The window along the run and the rectangle of columns around the opening.
    const double margin = kOpeningMargin_radii * r;
    const double t_a = u_min - margin, t_b = u_max + margin;
    check(t_a > 0.0 && t_b < L, "mesh_network: tee opening does not fit in its run");
    const double dphi = 2.0 * M_PI / N;
    const int j_lo = static_cast<int>(std::floor((toward + al_min - margin / R) / dphi));
    const int j_hi = static_cast<int>(std::ceil((toward + al_max + margin / R) / dphi));
    check(j_hi - j_lo >= 2 && j_hi - j_lo <= N - 2, "mesh_network: tee opening too wide for the ring");

    // Plain run up to the window, then the tube so far becomes chunks.
    append_leg(tube, run, 0.0, t_a, opt_.ring_spacing_m, s_begin);
    // Window rows: bend_ring_spacing_m, or closer, down to about the columns' arc spacing (square
    // cells) but not below half the margin: the rectangle's edges along s then stay short next to
    // the annulus's thinnest part, so its triangles face the axis closely.
    const double row_spacing = std::min(opt_.bend_ring_spacing_m, std::max(R * dphi, 0.5 * margin));
    const int n2 = intervals(t_b - t_a, row_spacing);
    std::vector<Ring> rows{tube.back().v};
    std::vector<double> row_t{t_a};
    for (int k = 1; k <= n2; ++k) {
      const double t = ring_t(t_a, t_b, k, n2);
      rows.push_back(ring_vertices(run.frame_at(t), R, trig_));
      row_t.push_back(t);
    }
    flush(tube);

    // Vertices: window rows (row-major), then the stub's rings (ring 0 = the curve).
    TriangleMesh mesh;
    for (const Ring& row : rows) mesh.vertices_W.insert(mesh.vertices_W.end(), row.begin(), row.end());
    const int stub0 = static_cast<int>(mesh.vertices_W.size());
    const double t_min = *std::min_element(t_gen.begin(), t_gen.end());
    const int K = intervals(Lb - t_min, opt_.bend_ring_spacing_m);
    const Ring branch_end = ring_vertices(br.X_W_end, r, trig_);
    for (int k = 0; k <= K; ++k) {
      if (k == 0) {
        mesh.vertices_W.insert(mesh.vertices_W.end(), curve.begin(), curve.end());
      } else if (k == K) {
        mesh.vertices_W.insert(mesh.vertices_W.end(), branch_end.begin(), branch_end.end());
      } else {
        for (int j = 0; j < N; ++j) {
          const double t = ring_t(t_gen[j], Lb, k, K);
          mesh.vertices_W.push_back(centre + t * x_b + r * (trig_.c[j] * y_b + trig_.s[j] * z_b));
        }
      }
    }

    // Run wall in the window, outside the rectangle's columns [j_lo, j_hi].
    for (int k = 0; k < n2; ++k) add_grid_row(mesh, k * N, (k + 1) * N, j_hi, j_lo + N);
    // The stub.
    for (int k = 0; k < K; ++k) add_grid_row(mesh, stub0 + k * N, stub0 + (k + 1) * N, 0, N);

    // The annulus. Outer loop: the rectangle's boundary, counter-clockwise in (u, v) (which is
    // inward-facing on the wall, like the grid's quads): along column j_lo, up ring n2, back along
    // column j_hi, down ring 0.
    std::vector<int> outer;
    std::vector<Eigen::Vector2d> outer_uv;
    auto add_outer = [&](int k, int jj) {
      outer.push_back(k * N + wrap(jj, N));
      outer_uv.emplace_back(row_t[k], R * (dphi * jj - toward));
    };
    for (int k = 0; k < n2; ++k) add_outer(k, j_lo);
    for (int jj = j_lo; jj < j_hi; ++jj) add_outer(n2, jj);
    for (int k = n2; k > 0; --k) add_outer(k, j_hi);
    for (int jj = j_hi; jj > j_lo; --jj) add_outer(0, jj);
    // Inner loop: the curve, turned counter-clockwise in (u, v) too.
    std::vector<int> inner(N);
    for (int j = 0; j < N; ++j) inner[j] = stub0 + j;
    std::vector<Eigen::Vector2d> inner_uv = curve_uv;
    double area2 = 0.0;
    for (int j = 0; j < N; ++j) area2 += cross2(inner_uv[j], inner_uv[(j + 1) % N]);
    if (area2 < 0.0) {
      std::reverse(inner.begin(), inner.end());
      std::reverse(inner_uv.begin(), inner_uv.end());
    }
    // Both loops are star-shaped about where the branch axis pierces the run wall.
    const Eigen::Vector2d pierce(L / 2.0 + R * std::cos(seg.branch_angle_rad) / std::sin(seg.branch_angle_rad), 0.0);
    zip(mesh, outer, outer_uv, inner, inner_uv, pierce);

    // Drop the window's vertices inside the rectangle, which no triangle uses.
    compact(mesh);
    out_.push_back(std::move(mesh));

    // The tube restarts with the window's last row and the run's plain end.
    tube.assign(1, TubeRing{s_begin + t_b, rows.back()});
    append_leg(tube, run, t_b, L, opt_.ring_spacing_m, s_begin);
    return branch_end;
  }

  // Triangulates the annulus between two counter-clockwise loops, both star-shaped about O, by
  // merging them in order of polar angle about O.
  static void zip(TriangleMesh& mesh, const std::vector<int>& outer, const std::vector<Eigen::Vector2d>& outer_uv,
                  const std::vector<int>& inner, const std::vector<Eigen::Vector2d>& inner_uv,
                  const Eigen::Vector2d& O) {
    // Polar angles from the loop's smallest one, unwrapped (strictly increasing, checked), with the
    // first repeated at the end plus 2 pi.
    auto angles = [&](const std::vector<Eigen::Vector2d>& uv, int& first) {
      const int n = static_cast<int>(uv.size());
      std::vector<double> raw(n);
      for (int i = 0; i < n; ++i) raw[i] = std::atan2(uv[i].y() - O.y(), uv[i].x() - O.x());
      first = static_cast<int>(std::min_element(raw.begin(), raw.end()) - raw.begin());
      std::vector<double> th(n + 1);
      for (int i = 0; i <= n; ++i) {
        double v = raw[(first + i) % n];
        if (i > 0) {
          while (v <= th[i - 1]) v += 2.0 * M_PI;
        }
        th[i] = v;
      }
      check(th[n] - th[0] < 2.0 * M_PI + 1e-9 && th[n] - th[0] > 2.0 * M_PI - 1e-9,
            "mesh_network: tee loop is not star-shaped about the branch axis");
      return th;
    };
    int fo = 0, fi = 0;
    const std::vector<double> tho = angles(outer_uv, fo), thi = angles(inner_uv, fi);
    const int no = static_cast<int>(outer.size()), ni = static_cast<int>(inner.size());
    auto O_at = [&](int i) { return (fo + i) % no; };
    auto I_at = [&](int j) { return (fi + j) % ni; };
    // Each step takes the next vertex of one loop: the one next in polar angle, unless that
    // triangle would be inverted (a long outer edge close to a curving inner loop) and the other
    // is not. The triangles' areas must add up to the annulus's: no inversions, no overlaps.
    double area_sum = 0.0;
    auto area2 = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& w) {
      return cross2(q - p, w - p);
    };
    int i = 0, j = 0;
    while (i < no || j < ni) {
      const double a_outer = i < no ? area2(outer_uv[O_at(i)], outer_uv[O_at(i + 1)], inner_uv[I_at(j)]) : -1.0;
      const double a_inner = j < ni ? area2(inner_uv[I_at(j + 1)], inner_uv[I_at(j)], outer_uv[O_at(i)]) : -1.0;
      bool advance_outer = j == ni || (i < no && tho[i + 1] <= thi[j + 1]);
      if (advance_outer && a_outer <= 0.0 && a_inner > 0.0) advance_outer = false;
      if (!advance_outer && a_inner <= 0.0 && a_outer > 0.0) advance_outer = true;
      const double a = advance_outer ? a_outer : a_inner;
      check(a > 0.0, "mesh_network: tee annulus triangle is inverted or degenerate");
      area_sum += a;
      if (advance_outer) {
        mesh.triangles.push_back({outer[O_at(i)], outer[O_at(i + 1)], inner[I_at(j)]});
        ++i;
      } else {
        mesh.triangles.push_back({inner[I_at(j + 1)], inner[I_at(j)], outer[O_at(i)]});
        ++j;
      }
    }
    auto loop_area2 = [](const std::vector<Eigen::Vector2d>& uv) {
      double sum = 0.0;
      for (size_t k = 0; k < uv.size(); ++k) sum += cross2(uv[k], uv[(k + 1) % uv.size()]);
      return sum;
    };
    const double annulus2 = loop_area2(outer_uv) - loop_area2(inner_uv);
    check(std::abs(area_sum - annulus2) <= 1e-9 * annulus2, "mesh_network: tee annulus triangles overlap");
  }

  static void compact(TriangleMesh& mesh) {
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

  const CompiledNetwork& net_;
  const MeshOptions& opt_;
  Trig trig_;
  std::vector<TriangleMesh> out_;
};

}  // namespace

void validate(const MeshOptions& options, const CompiledNetwork& network, const std::string& file,
              const std::string& key_prefix) {
  if (const auto problem = first_problem(options, network.min_inner_diameter_m())) {
    throw InputError(file, key_prefix.empty() ? problem->first : key_prefix + "." + problem->first, problem->second);
  }
}

std::vector<TriangleMesh> mesh_network(const CompiledNetwork& network, const MeshOptions& options) {
  check(!first_problem(options, network.min_inner_diameter_m()).has_value(),
        "mesh_network: mesh options were not validated");
  return NetworkMesher(network, options).run();
}

}  // namespace inpipe::network
