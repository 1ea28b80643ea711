#include "inpipe/physics/analytic_wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inpipe::physics {

namespace {

constexpr int kLipSamples = 64;
constexpr double kLipTolerance_rad = 1e-9;
constexpr double kTwoPi = 6.283185307179586476925;

// A unit vector along v, or `fallback` when v is zero (a centre exactly on an axis).
Eigen::Vector3d unit_or(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : fallback;
}

}  // namespace

struct AnalyticWall::Compiled {
  Eigen::Vector3d o, x, y, z;  // the start frame (origin, axes)
  Eigen::Vector3d centre;      // bounding sphere
  double reach = 0.0;
  // torus
  Eigen::Vector3d bend_centre, d0;
  // tee
  Eigen::Vector3d tee_centre, b, e1, e2;
  std::array<Eigen::Vector3d, kLipSamples> lip{};
  Eigen::Vector3d lip_centre;
  double lip_reach = 0.0;

  // The opening's curve at the branch generator angle psi: the generator O + v b + r e(psi) where
  // it meets the run's cylinder, v the positive root of
  //   |b_perp|^2 v^2 + 2 r (b_perp . e_perp) v + r^2 |e_perp|^2 - R^2 = 0   (perp: normal to x).
  Eigen::Vector3d lip_point(const WallPiece& p, double psi) const {
    const Eigen::Vector3d e = std::cos(psi) * e1 + std::sin(psi) * e2;
    const Eigen::Vector3d bp = b - b.dot(x) * x, ep = e - e.dot(x) * x;
    const double r = p.branch_radius_m, R = p.radius_begin_m;
    const double A = bp.squaredNorm(), B = r * bp.dot(ep), C = r * r * ep.squaredNorm() - R * R;
    const double v = (-B + std::sqrt(std::max(0.0, B * B - A * C))) / A;
    return tee_centre + v * b + r * e;
  }
};

AnalyticWall::~AnalyticWall() = default;

AnalyticWall::AnalyticWall(AnalyticWallSpec spec) : spec_(std::move(spec)) {
  compiled_.resize(spec_.pieces.size());
  bounds_.setEmpty();
  for (std::size_t i = 0; i < spec_.pieces.size(); ++i) {
    const WallPiece& p = spec_.pieces[i];
    Compiled& c = compiled_[i];
    const auto bad = [&](const std::string& what) {
      throw std::invalid_argument("AnalyticWall: piece " + std::to_string(i) + ": " + what);
    };
    if (!(p.length_m > 0.0) || !(p.radius_begin_m > 0.0) || !(p.radius_end_m > 0.0)) bad("non-positive length or radius");
    c.o = p.X_W_begin.translation();
    c.x = p.X_W_begin.linear().col(0);
    c.y = p.X_W_begin.linear().col(1);
    c.z = p.X_W_begin.linear().col(2);
    const double Rmax = std::max(p.radius_begin_m, p.radius_end_m);
    switch (p.kind) {
      case WallPiece::Kind::cylinder:
      case WallPiece::Kind::cone:
        c.centre = c.o + 0.5 * p.length_m * c.x;
        c.reach = std::hypot(0.5 * p.length_m, Rmax);
        break;
      case WallPiece::Kind::torus: {
        if (std::abs(p.toward_centre_P.norm() - 1.0) > 1e-9 || std::abs(p.toward_centre_P.x()) > 1e-9)
          bad("toward_centre_P must be a unit vector in P's y-z plane");
        if (!(p.bend_radius_m > p.radius_begin_m) || !(p.angle_rad > 0.0) || p.angle_rad > M_PI)
          bad("bend radius must exceed the pipe radius, angle in (0, pi]");
        c.d0 = p.X_W_begin.linear() * p.toward_centre_P;
        c.bend_centre = c.o + p.bend_radius_m * c.d0;
        c.centre = c.bend_centre;
        c.reach = p.bend_radius_m + Rmax;
        break;
      }
      case WallPiece::Kind::tee: {
        if (!(p.branch_radius_m > 0.0) || p.branch_radius_m > p.radius_begin_m || !(p.branch_length_m > 0.0))
          bad("branch radius in (0, run radius], branch length > 0");
        c.tee_centre = p.X_W_branch.translation();
        c.b = p.X_W_branch.linear().col(0);
        c.e1 = p.X_W_branch.linear().col(1);
        c.e2 = p.X_W_branch.linear().col(2);
        if (c.b.cross(c.x).norm() < 0.5) bad("branch axis within 30 deg of the run's");
        c.centre = c.tee_centre;
        c.reach = std::max(std::hypot(0.5 * p.length_m, p.radius_begin_m), std::hypot(p.branch_length_m, p.branch_radius_m));
        c.lip_centre = Eigen::Vector3d::Zero();
        for (int j = 0; j < kLipSamples; ++j) {
          c.lip[j] = c.lip_point(p, kTwoPi * j / kLipSamples);
          c.lip_centre += c.lip[j] / kLipSamples;
        }
        // The curve between samples bulges by far less than the samples' spacing (r 2 pi / 64).
        c.lip_reach = 0.0;
        for (const Eigen::Vector3d& q : c.lip) c.lip_reach = std::max(c.lip_reach, (q - c.lip_centre).norm());
        c.lip_reach += kTwoPi * p.branch_radius_m / kLipSamples;
        break;
      }
    }
    bounds_.extend(c.centre - Eigen::Vector3d::Constant(c.reach));
    bounds_.extend(c.centre + Eigen::Vector3d::Constant(c.reach));
  }
}

namespace {

// A contact from the wall point q with its normal n into the bore, for the sphere (c, rho).
WallContact make_contact(int piece, const Eigen::Vector3d& q, const Eigen::Vector3d& n, double signed_distance,
                         double rho) {
  WallContact w;
  w.piece = piece;
  w.point_W = q;
  w.normal_W = n;
  w.separation_m = signed_distance - rho;
  return w;
}

// The start ring of a piece (centre o, axis x, radius R) as an edge pointing into the bore: its
// point nearest to c, the normal from it toward c.
void ring_edge_contact(int piece, const Eigen::Vector3d& o, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                       double R, const Eigen::Vector3d& c, double rho, double max_sep, std::vector<WallContact>& out) {
  const Eigen::Vector3d p = c - o;
  const Eigen::Vector3d e = unit_or(p - p.dot(x) * x, y);
  const Eigen::Vector3d q = o + R * e;
  const Eigen::Vector3d v = c - q;
  const double d = v.norm();
  if (d - rho > max_sep || !(d > 0.0)) return;
  out.push_back(make_contact(piece, q, v / d, d, rho));
}

}  // namespace

void AnalyticWall::sphere_contacts(const Eigen::Vector3d& c, double rho, double max_sep,
                                   std::vector<WallContact>& out) const {
  out.clear();
  for (std::size_t i = 0; i < compiled_.size(); ++i) {
    const WallPiece& p = spec_.pieces[i];
    const Compiled& k = compiled_[i];
    if ((c - k.centre).norm() > k.reach + rho + max_sep) continue;
    const int id = static_cast<int>(i);
    switch (p.kind) {
      case WallPiece::Kind::cylinder:
      case WallPiece::Kind::cone: {
        // In the meridian plane of c: the point (u, rho_c) against the generator (0, R0)-(L, R1).
        const Eigen::Vector3d rel = c - k.o;
        const double u = rel.dot(k.x);
        const Eigen::Vector3d radial = rel - u * k.x;
        const double rho_c = radial.norm();
        const Eigen::Vector3d e = unit_or(radial, k.y);
        const Eigen::Vector2d d(p.length_m, p.radius_end_m - p.radius_begin_m);
        const double t = (u * d.x() + (rho_c - p.radius_begin_m) * d.y()) / d.squaredNorm();
        if (t > 0.0 && t < 1.0) {
          const Eigen::Vector2d q2(t * d.x(), p.radius_begin_m + t * d.y());
          const Eigen::Vector2d n2 = Eigen::Vector2d(d.y(), -d.x()) / d.norm();  // into the bore
          const double sd = (Eigen::Vector2d(u, rho_c) - q2).dot(n2);
          if (sd - rho <= max_sep)
            out.push_back(make_contact(id, k.o + q2.x() * k.x + q2.y() * e, n2.x() * k.x + n2.y() * e, sd, rho));
        } else if (t <= 0.0 && p.ridge_at_begin) {
          ring_edge_contact(id, k.o, k.x, k.y, p.radius_begin_m, c, rho, max_sep, out);
        }
        break;
      }
      case WallPiece::Kind::torus: {
        const Eigen::Vector3d rel = c - k.bend_centre;
        const double theta = std::atan2(rel.dot(k.x), -rel.dot(k.d0));
        if (theta >= 0.0 && theta <= p.angle_rad) {
          const Eigen::Vector3d C = k.bend_centre + p.bend_radius_m * (-std::cos(theta) * k.d0 + std::sin(theta) * k.x);
          const Eigen::Vector3d v = c - C;
          const double rho_c = v.norm();
          const Eigen::Vector3d e = unit_or(v, -k.d0);
          const double sd = p.radius_begin_m - rho_c;
          if (sd - rho <= max_sep) out.push_back(make_contact(id, C + p.radius_begin_m * e, -e, sd, rho));
        } else if (theta < 0.0 && p.ridge_at_begin) {
          ring_edge_contact(id, k.o, k.x, k.y, p.radius_begin_m, c, rho, max_sep, out);
        }
        break;
      }
      case WallPiece::Kind::tee:
        tee_contacts(id, p, k, c, rho, max_sep, out);
        break;
    }
  }
}

void AnalyticWall::tee_contacts(int id, const WallPiece& p, const Compiled& k, const Eigen::Vector3d& c, double rho,
                                double max_sep, std::vector<WallContact>& out) {
  const double R = p.radius_begin_m, r = p.branch_radius_m;
  const auto in_branch_bore = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector3d w = q - k.tee_centre;
    const double v = w.dot(k.b);
    return v > 0.0 && (w - v * k.b).norm() < r;
  };
  const auto off_run_axis = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector3d w = q - k.o;
    return (w - w.dot(k.x) * k.x).norm();
  };
  double nearest_surface = std::numeric_limits<double>::infinity();
  // The run's wall: the foot of c, with c in the run's bore and the foot outside the opening.
  {
    const Eigen::Vector3d rel = c - k.o;
    const double u = rel.dot(k.x);
    const Eigen::Vector3d radial = rel - u * k.x;
    const double rho_c = radial.norm();
    const Eigen::Vector3d e = unit_or(radial, k.y);
    const Eigen::Vector3d q = k.o + u * k.x + R * e;
    if (u > 0.0 && u < p.length_m && rho_c <= R && !in_branch_bore(q)) {
      nearest_surface = R - rho_c;
      if (R - rho_c - rho <= max_sep) out.push_back(make_contact(id, q, -e, R - rho_c, rho));
    } else if (u <= 0.0 && p.ridge_at_begin) {
      ring_edge_contact(id, k.o, k.x, k.y, R, c, rho, max_sep, out);
    }
  }
  // The branch's wall: the foot of c, with c in the branch's bore and the foot outside the run's.
  {
    const Eigen::Vector3d rel = c - k.tee_centre;
    const double v = rel.dot(k.b);
    const Eigen::Vector3d radial = rel - v * k.b;
    const double rho_c = radial.norm();
    const Eigen::Vector3d e = unit_or(radial, k.e1);
    const Eigen::Vector3d q = k.tee_centre + v * k.b + r * e;
    if (v > 0.0 && v < p.branch_length_m && rho_c <= r && off_run_axis(q) >= R) {
      nearest_surface = std::min(nearest_surface, r - rho_c);
      if (r - rho_c - rho <= max_sep) out.push_back(make_contact(id, q, -e, r - rho_c, rho));
    }
  }
  // The opening's edge: local minima of |lip(psi) - c|, where no surface foot is nearer.
  if ((c - k.lip_centre).norm() > k.lip_reach + rho + max_sep) return;
  std::array<double, kLipSamples> f{};
  for (int j = 0; j < kLipSamples; ++j) f[j] = (k.lip[j] - c).squaredNorm();
  int found = 0;
  for (int j = 0; j < kLipSamples && found < 2; ++j) {
    const double before = f[(j + kLipSamples - 1) % kLipSamples], after = f[(j + 1) % kLipSamples];
    if (!(f[j] <= before && f[j] < after)) continue;
    // Golden-section search on [psi_{j-1}, psi_{j+1}].
    constexpr double kGolden = 0.6180339887498949;
    double a = kTwoPi * (j - 1) / kLipSamples, bnd = kTwoPi * (j + 1) / kLipSamples;
    const auto dist2 = [&](double psi) { return (k.lip_point(p, psi) - c).squaredNorm(); };
    double x1 = bnd - kGolden * (bnd - a), x2 = a + kGolden * (bnd - a);
    double f1 = dist2(x1), f2 = dist2(x2);
    while (bnd - a > kLipTolerance_rad) {
      if (f1 < f2) {
        bnd = x2;
        x2 = x1;
        f2 = f1;
        x1 = bnd - kGolden * (bnd - a);
        f1 = dist2(x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + kGolden * (bnd - a);
        f2 = dist2(x2);
      }
    }
    const Eigen::Vector3d q = k.lip_point(p, 0.5 * (a + bnd));
    const Eigen::Vector3d w = c - q;
    const double d = w.norm();
    ++found;
    if (!(d > 0.0) || d >= nearest_surface || d - rho > max_sep) continue;
    out.push_back(make_contact(id, q, w / d, d, rho));
  }
}

}  // namespace inpipe::physics
