#include "inpipe/network/network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/network/straight_pipe.hpp"
#include "legs.hpp"

namespace inpipe::network {

using namespace detail;

namespace {

// --- limits (each says why) ---

// The whole network is meshed and kept in memory: 10 km of 64-around, 0.25 m rings is about
// 2.6 million vertices, which is where a single simulation stops being sensible.
constexpr double kMaxNetworkLength_m = 10.0 * kMaxLength_m;
// Branch angles of tees and laterals on water mains; below 45 deg the opening becomes a long
// sliver along the run that no fitting has.
constexpr double kMinBranchAngle_rad = M_PI / 4.0;
constexpr double kMaxBranchAngle_rad = M_PI / 2.0;
// An equal tee's intersection curve touches itself (the two cylinders are tangent at the run's
// sides), which the column-strip mesher cannot always triangulate; up to 0.97 every mesh property
// test holds, beyond it facets turn off the axis (docs/physics-findings.md section 8, the mesher's
// branch-to-run limit). 0.97 admits the near-equal tees whose branch the robot's arm modules fit
// (docs/physics-findings.md section 8); an equal tee is modelled as 0.97.
constexpr double kMaxBranchToRunDiameter = 0.97;
// Beyond where the branch's end ring just clears the run's wall, this much more stub (in branch
// radii) so that the stub's shortest generator is not a sliver.
constexpr double kBranchStubMargin_radii = 0.1;
// Between the opening and each end of the tee's run, at least this much plain wall (in branch
// radii): the mesh puts a ring there, so the opening never reaches the neighbouring segments.
constexpr double kRunEndMargin_radii = 0.5;
// A reducer steeper than this is a step, not a cone: the wheels could not roll over it, and the
// testbed models steps as obstacles.
constexpr double kMaxReducerHalfAngle_rad = M_PI / 4.0;
// Joins: relative tolerance on diameters and absolute on inclinations (the brief's "beyond
// rounding" of values a utility map states to many digits).
constexpr double kJoinDiameterRelTol = 1e-9;
constexpr double kJoinInclinationTol_rad = 1e-9;

// Numbers in messages.
std::string num(double value) { return message_number(value); }
std::string deg(double rad) { return num(rad * 180.0 / M_PI) + " deg"; }
std::string metres_and_inches(double m) { return num(m) + " m = " + num(m / kInch_m) + " in"; }

}  // namespace

// Shared with crossing.cpp (legs.hpp).
namespace detail {

const char* kind_name(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::straight:
      return "straight";
    case SegmentKind::bend:
      return "bend";
    case SegmentKind::reducer:
      return "reducer";
    case SegmentKind::tee:
      return "tee";
  }
  return "?";
}

// (0, cos a, sin a): the direction at angle a from y_P toward z_P, in P coordinates.
Eigen::Vector3d across_P(double angle_rad) { return Eigen::Vector3d(0.0, std::cos(angle_rad), std::sin(angle_rad)); }

// R_WP0 = Ry(heading) Rz(inclination), as network_spec.hpp says. With heading 0 the first factor is
// exactly the identity, so the result is bitwise CompiledStraightPipe's rotation.
Eigen::Isometry3d start_frame(const NetworkSpec& spec) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(spec.heading_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(spec.inclination_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = spec.origin_W;
  return X;
}

// --- legs ---

CentrelineLeg make_line(const Eigen::Isometry3d& X_begin, double length_m, double r_begin, double r_end) {
  CentrelineLeg leg;
  leg.is_arc = false;
  leg.X_W_begin = X_begin;
  leg.length_m = length_m;
  leg.radius_begin_m = r_begin;
  leg.radius_end_m = r_end;
  leg.X_W_end = X_begin;
  leg.X_W_end.translation() = X_begin.translation() + length_m * X_begin.linear().col(0);
  return leg;
}

// Frame at angle phi along an arc that starts at X_begin and turns toward d (P coordinates).
Eigen::Isometry3d arc_frame(const Eigen::Isometry3d& X_begin, double bend_radius_m, const Eigen::Vector3d& toward_P,
                            double phi) {
  const Eigen::Matrix3d& R0 = X_begin.linear();
  const Eigen::Vector3d x0 = R0.col(0);
  const Eigen::Vector3d d0 = R0 * toward_P;
  const Eigen::Vector3d axis_W = R0 * Eigen::Vector3d::UnitX().cross(toward_P);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(phi, axis_W).toRotationMatrix() * R0;
  X.translation() = X_begin.translation() + bend_radius_m * (std::sin(phi) * x0 + (1.0 - std::cos(phi)) * d0);
  return X;
}

CentrelineLeg make_arc(const Eigen::Isometry3d& X_begin, double bend_radius_m, double angle_rad, double turn_toward_rad,
                       double radius_m) {
  CentrelineLeg leg;
  leg.is_arc = true;
  leg.X_W_begin = X_begin;
  leg.length_m = bend_radius_m * angle_rad;
  leg.radius_begin_m = radius_m;
  leg.radius_end_m = radius_m;
  leg.bend_radius_m = bend_radius_m;
  leg.angle_rad = angle_rad;
  leg.toward_centre_P = across_P(turn_toward_rad);
  leg.X_W_end = arc_frame(X_begin, bend_radius_m, leg.toward_centre_P, angle_rad);
  return leg;
}

// The branch frame at the tee's centre: the run frame there, rotated about x_P cross d_b by the
// branch angle (network_spec.hpp).
Eigen::Isometry3d branch_frame(const Eigen::Isometry3d& X_centre, double branch_angle_rad, double toward_rad) {
  const Eigen::Vector3d axis_W = X_centre.linear() * Eigen::Vector3d::UnitX().cross(across_P(toward_rad));
  Eigen::Isometry3d X = X_centre;
  X.linear() = Eigen::AngleAxisd(branch_angle_rad, axis_W).toRotationMatrix() * X_centre.linear();
  return X;
}

SegmentGeometry segment_geometry(const SegmentSpec& seg, const Eigen::Isometry3d& X_begin, double r_begin) {
  SegmentGeometry g;
  switch (seg.kind) {
    case SegmentKind::straight:
      g.leg = make_line(X_begin, seg.length_m, r_begin, r_begin);
      break;
    case SegmentKind::reducer:
      g.leg = make_line(X_begin, seg.length_m, r_begin, seg.to_inner_diameter_m / 2.0);
      break;
    case SegmentKind::bend:
      g.leg = make_arc(X_begin, seg.bend_radius_m, seg.bend_angle_rad, seg.turn_toward_rad, r_begin);
      break;
    case SegmentKind::tee: {
      g.leg = make_line(X_begin, seg.length_m, r_begin, r_begin);
      Eigen::Isometry3d X_centre = X_begin;
      X_centre.translation() = X_begin.translation() + (seg.length_m / 2.0) * X_begin.linear().col(0);
      const double r_b = seg.branch_inner_diameter_m / 2.0;
      g.branch_leg =
          make_line(branch_frame(X_centre, seg.branch_angle_rad, seg.branch_toward_rad), seg.branch_length_m, r_b, r_b);
      break;
    }
  }
  return g;
}

}  // namespace detail

namespace {

// --- checks ---

class Checker {
 public:
  Checker(const std::string& file, const std::string& key_prefix) : file_(file), prefix_(key_prefix) {}

  void network(const NetworkSpec& spec) {
    const double d = spec.inner_diameter_m;
    diameter("inner_diameter_m", d, "inner diameter at the network's start");
    if (!spec.origin_W.allFinite()) fail("origin_W", "origin must be a finite point, m");
    if (!std::isfinite(spec.heading_rad))
      fail("heading_rad", "heading must be a finite angle, got " + num(spec.heading_rad));
    if (!(spec.inclination_rad >= -M_PI / 2.0 && spec.inclination_rad <= M_PI / 2.0)) {
      fail("inclination_rad", "inclination must be in [-90, 90] deg (0 = horizontal, 90 = vertical riser), got " +
                                  deg(spec.inclination_rad));
    }
    if (spec.segments.empty()) fail("segments", "a network needs at least one segment, got none");
    double total_m = 0.0;
    chain(spec.segments, "segments", start_frame(spec), d / 2.0, 0.0, total_m);
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(file_, prefix_.empty() ? key : prefix_ + "." + key, message);
  }

  void diameter(const std::string& key, double d, const std::string& what) const {
    if (!(d >= kMinInnerDiameter_m && d <= kMaxInnerDiameter_m)) {
      fail(key, what + " must be in [9, 22] in = [0.2286, 0.5588] m, got " + metres_and_inches(d));
    }
  }

  void positive_length(const std::string& key, double length_m, const std::string& what) const {
    if (!(length_m > 0.0 && length_m <= kMaxLength_m)) {
      fail(key, what + " must be in (0, 1000] m, got " + num(length_m) + " m");
    }
  }

  // Every number of a segment must be finite, whatever its kind uses.
  void all_finite(const SegmentSpec& seg, const std::string& at) const {
    const std::pair<const char*, double> fields[] = {
        {"length_m", seg.length_m},
        {"bend_angle_rad", seg.bend_angle_rad},
        {"bend_radius_m", seg.bend_radius_m},
        {"turn_toward_rad", seg.turn_toward_rad},
        {"to_inner_diameter_m", seg.to_inner_diameter_m},
        {"branch_angle_rad", seg.branch_angle_rad},
        {"branch_toward_rad", seg.branch_toward_rad},
        {"branch_inner_diameter_m", seg.branch_inner_diameter_m},
        {"branch_length_m", seg.branch_length_m},
        {"expect_inner_diameter_m", seg.expect_inner_diameter_m.value_or(0.0)},
        {"expect_inclination_rad", seg.expect_inclination_rad.value_or(0.0)},
    };
    for (const auto& [name, value] : fields) {
      if (!std::isfinite(value))
        fail(at + "." + name, std::string(name) + " must be a finite number, got " + num(value));
    }
  }

  // The segments of one chain, starting with frame X and inner radius r; chain_m is the length of
  // the chain before the first of them (a branch chain starts with its tee's branch leg).
  void chain(const std::vector<SegmentSpec>& segs, const std::string& path, Eigen::Isometry3d X, double r,
             double chain_m, double& total_m) {
    for (size_t i = 0; i < segs.size(); ++i) {
      const SegmentSpec& seg = segs[i];
      const std::string at = path + "[" + std::to_string(i) + "]";
      all_finite(seg, at);
      id(seg, at, path, i);
      joins(seg, at, X, r);
      own_fields(seg, at, r);

      const SegmentGeometry g = segment_geometry(seg, X, r);
      chain_m += g.leg.length_m;
      total_m += g.leg.length_m;
      if (!(chain_m <= kMaxLength_m)) {
        fail(at,
             "each chain of the network (from its start, or from a tee's centre) must be at most 1000 m "
             "long; it reaches " +
                 num(chain_m) + " m here");
      }
      if (!(total_m <= kMaxNetworkLength_m)) {
        fail(at, "the whole network (all chains) must be at most 10000 m long; it reaches " + num(total_m) + " m here");
      }
      if (seg.kind == SegmentKind::tee) {
        total_m += g.branch_leg.length_m;
        chain(seg.branch, at + ".branch", g.branch_leg.X_W_end, g.branch_leg.radius_end_m, g.branch_leg.length_m,
              total_m);
      }
      X = g.leg.X_W_end;
      r = g.leg.radius_end_m;
    }
  }

  void id(const SegmentSpec& seg, const std::string& at, const std::string& path, size_t i) {
    // Unnamed segments get the compiler's name, which must not collide with a given one either.
    const std::string name = seg.id.empty() ? default_id(seg.kind, path, i) : seg.id;
    const auto [it, inserted] = ids_.emplace(name, at);
    if (!inserted) {
      fail(at + ".id", "ids must be unique in the network; \"" + name + "\"" +
                           (seg.id.empty() ? " (the name given to this unnamed segment)" : "") +
                           " is already used by " + (prefix_.empty() ? "" : prefix_ + ".") + it->second);
    }
    if (seg.kind == SegmentKind::tee) tee_id_of_path_[at] = name;
  }

  // "<kind><index>" in the main chain, "<tee id>/<kind><index>" in a branch chain (as the
  // compiler names them).
  std::string default_id(SegmentKind kind, const std::string& path, size_t i) const {
    const std::string base = std::string(kind_name(kind)) + std::to_string(i);
    if (path == "segments") return base;
    const std::string tee_path = path.substr(0, path.size() - std::string(".branch").size());
    return tee_id_of_path_.at(tee_path) + "/" + base;
  }

  // expect_*: the chain must arrive here with what the segment expects.
  void joins(const SegmentSpec& seg, const std::string& at, const Eigen::Isometry3d& X, double r) const {
    const double d_arrive = 2.0 * r;
    if (seg.expect_inner_diameter_m &&
        !(std::abs(*seg.expect_inner_diameter_m - d_arrive) <= kJoinDiameterRelTol * d_arrive)) {
      fail(at + ".expect_inner_diameter_m", "segments do not join: the chain arrives here with inner diameter " +
                                                metres_and_inches(d_arrive) + " but this segment expects " +
                                                metres_and_inches(*seg.expect_inner_diameter_m) +
                                                " (a reducer must come between them)");
    }
    const double incl_arrive = inclination_of(X);
    if (seg.expect_inclination_rad &&
        !(std::abs(*seg.expect_inclination_rad - incl_arrive) <= kJoinInclinationTol_rad)) {
      fail(at + ".expect_inclination_rad", "segments do not join: the chain arrives here at inclination " +
                                               deg(incl_arrive) + " (" + num(incl_arrive) +
                                               " rad) but this segment expects " + deg(*seg.expect_inclination_rad) +
                                               " (" + num(*seg.expect_inclination_rad) + " rad)");
    }
  }

  void own_fields(const SegmentSpec& seg, const std::string& at, double r) const {
    if (seg.kind != SegmentKind::tee && !seg.branch.empty()) {
      fail(at + ".branch", std::string("only tees have a branch; this segment is a ") + kind_name(seg.kind));
    }
    switch (seg.kind) {
      case SegmentKind::straight:
        positive_length(at + ".length_m", seg.length_m, "straight length");
        break;
      case SegmentKind::reducer: {
        positive_length(at + ".length_m", seg.length_m, "reducer length");
        diameter(at + ".to_inner_diameter_m", seg.to_inner_diameter_m, "reducer end inner diameter");
        const double half_angle = std::atan2(std::abs(seg.to_inner_diameter_m / 2.0 - r), seg.length_m);
        if (!(half_angle <= kMaxReducerHalfAngle_rad)) {
          fail(at + ".length_m",
               "a reducer's cone half-angle must be at most 45 deg (a steeper change is a step); "
               "from radius " +
                   num(r) + " m to " + num(seg.to_inner_diameter_m / 2.0) + " m needs length >= " +
                   num(std::abs(seg.to_inner_diameter_m / 2.0 - r)) + " m, got " + num(seg.length_m) + " m");
        }
        break;
      }
      case SegmentKind::bend: {
        if (!(seg.bend_angle_rad > 0.0 && seg.bend_angle_rad <= M_PI)) {
          fail(at + ".bend_angle_rad", "bend angle must be in (0, 180] deg, got " + deg(seg.bend_angle_rad));
        }
        // At radius = R the inner wall pinches to a line (zero-area triangles); below it folds over.
        if (!(seg.bend_radius_m > r)) {
          fail(at + ".bend_radius_m",
               "bend centreline radius must be greater than the pipe's inner radius " + num(r) +
                   " m (a smaller one folds the inner wall over itself; 1.5 D = " + num(3.0 * r) +
                   " m is a common long-radius elbow), got " + num(seg.bend_radius_m) + " m");
        }
        if (!(seg.bend_radius_m * seg.bend_angle_rad <= kMaxLength_m)) {
          fail(at + ".bend_radius_m", "a bend's centreline must be at most 1000 m long, got " +
                                          num(seg.bend_radius_m * seg.bend_angle_rad) + " m");
        }
        break;
      }
      case SegmentKind::tee:
        tee(seg, at, r);
        break;
    }
  }

  void tee(const SegmentSpec& seg, const std::string& at, double R) const {
    positive_length(at + ".length_m", seg.length_m, "tee run length");
    const double beta = seg.branch_angle_rad;
    // The 1e-12 rad lets 45 and 90 deg through after a degree-to-radian conversion's rounding.
    if (!(beta >= kMinBranchAngle_rad - 1e-12 && beta <= kMaxBranchAngle_rad + 1e-12)) {
      fail(at + ".branch_angle_rad", "tee branch angle must be in [45, 90] deg, got " + deg(beta));
    }
    const double d_b = seg.branch_inner_diameter_m;
    diameter(at + ".branch_inner_diameter_m", d_b, "tee branch inner diameter");
    if (!(d_b <= kMaxBranchToRunDiameter * 2.0 * R)) {
      fail(at + ".branch_inner_diameter_m",
           "tee branch inner diameter must be at most " + num(kMaxBranchToRunDiameter) + " x the run's (" +
               metres_and_inches(kMaxBranchToRunDiameter * 2.0 * R) +
               " here): an equal tee's cylinders meet in a degenerate, self-tangent curve (model it as " +
               num(kMaxBranchToRunDiameter) + "); got " +
               metres_and_inches(d_b));
    }
    const double r = d_b / 2.0;
    const double min_branch = tee_branch_ring_clear_length_m(R, r, beta) + kBranchStubMargin_radii * r;
    if (!(seg.branch_length_m >= min_branch && seg.branch_length_m <= kMaxLength_m)) {
      fail(at + ".branch_length_m", "tee branch length (from the run's axis to the branch's end ring) must be in [" +
                                        num(min_branch) +
                                        ", 1000] m so that the end ring lies fully outside the run's wall, got " +
                                        num(seg.branch_length_m) + " m");
    }
    const double min_run = 2.0 * (tee_opening_half_length_m(R, r, beta) + kRunEndMargin_radii * r);
    if (!(seg.length_m >= min_run)) {
      fail(at + ".length_m", "tee run length must be at least " + num(min_run) +
                                 " m to contain the branch opening with some wall at both ends, got " +
                                 num(seg.length_m) + " m");
    }
  }

  std::string file_, prefix_;
  std::map<std::string, std::string> ids_;             // id -> path where first used
  std::map<std::string, std::string> tee_id_of_path_;  // "segments[4]" -> its id
};

}  // namespace

double inclination_of(const Eigen::Isometry3d& X_WP) {
  const Eigen::Vector3d x = X_WP.linear().col(0);
  return std::atan2(x.y(), std::hypot(x.x(), x.z()));
}

double tee_branch_ring_clear_length_m(double R, double r, double angle) {
  // The end ring at distance L along the branch axis: its points' squared distance from the run's
  // axis is (L sin a + r cos a cos psi)^2 + r^2 sin^2 psi, concave in cos psi, smallest at psi = pi:
  // (L sin a - r cos a)^2. It clears the run's wall when L sin a - r cos a >= R.
  return (R + r * std::cos(angle)) / std::sin(angle);
}

std::optional<AxialInterval> tee_opening_on_run_line(double R, double r, double angle, double phi) {
  const double c = std::cos(phi), sn = std::sin(phi);
  const double disc = r * r - R * R * sn * sn;
  if (!(c > 0.0) || !(disc > 0.0)) return std::nullopt;
  const double root = std::sqrt(disc), sa = std::sin(angle);
  const double mid = R * c * std::cos(angle);
  return AxialInterval{(mid - root) / sa, (mid + root) / sa};
}

double tee_opening_half_length_m(double R, double r, double angle) {
  // The intersection curve's farthest point along the run, at the branch's generator on the far
  // side (psi = pi): t = (R + r cos a) / sin a, x = t cos a + r sin a.
  return (R * std::cos(angle) + r) / std::sin(angle);
}

void validate(const NetworkSpec& spec, const std::string& file, const std::string& key_prefix) {
  Checker(file, key_prefix).network(spec);
  const std::optional<Crossing> c = find_crossing(spec);
  if (!c) return;
  const std::string prefix = key_prefix.empty() ? "" : key_prefix + ".";
  const auto num = [](double m) { return message_number(std::round(m * 1e6) / 1e6 + 0.0); };  // to 1 um
  const auto part = [&](const std::string& path, const std::string& id, bool branch_leg) {
    return (branch_leg ? "the branch leg of " : "") + prefix + path + " (" + id + ")";
  };
  const auto point = [&](const Eigen::Vector3d& p) {
    return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ") m";
  };
  throw InputError(
      file, prefix + c->path_a,
      "the pipes cross: " + part(c->path_a, c->id_a, c->branch_leg_a) + " and " +
          part(c->path_b, c->id_b, c->branch_leg_b) + " come within " + num(c->distance_m) +
          " m of each other, centreline to centreline, at " + point(c->point_a_W) + " on the first and " +
          point(c->point_b_W) + " on the second (world frame); bores of inner radius " + num(c->radius_a_m) + " and " +
          num(c->radius_b_m) + " m with walls of 1/16 of the bore (assumed: " +
          num(assumed_wall_thickness_m(c->radius_a_m)) + " and " + num(assumed_wall_thickness_m(c->radius_b_m)) +
          " m) need " + num(c->needed_m) + " m between the centrelines there, " + num(c->needed_m - c->distance_m) +
          " m more; re-route one of them");
}

// --- CentrelineLeg ---

Eigen::Isometry3d CentrelineLeg::frame_at(double t) const {
  if (t <= 0.0) return X_W_begin;
  if (t >= length_m) return X_W_end;
  if (is_arc) return arc_frame(X_W_begin, bend_radius_m, toward_centre_P, t / bend_radius_m);
  Eigen::Isometry3d X = X_W_begin;
  X.translation() = X_W_begin.translation() + t * X_W_begin.linear().col(0);
  return X;
}

double CentrelineLeg::radius_at(double t) const {
  if (t <= 0.0) return radius_begin_m;
  if (t >= length_m) return radius_end_m;
  return radius_begin_m + (radius_end_m - radius_begin_m) * (t / length_m);
}

double CentrelineLeg::nearest_t(const Eigen::Vector3d& p_W, double t_lo, double t_hi) const {
  t_lo = std::clamp(t_lo, 0.0, length_m);
  t_hi = std::clamp(t_hi, t_lo, length_m);
  const Eigen::Vector3d& o = X_W_begin.translation();
  const Eigen::Vector3d x0 = X_W_begin.linear().col(0);
  if (!is_arc) return std::clamp(x0.dot(p_W - o), t_lo, t_hi);

  // Arc: the centreline point at angle phi is c + Rb (-cos(phi) d0 + sin(phi) x0); its distance to
  // p is smallest where g(phi) = (p - c) . (-cos(phi) d0 + sin(phi) x0) = rho cos(phi - phi*) is
  // largest. On [phi_lo, phi_hi] (at most pi long) that is phi* if inside, else an end.
  const Eigen::Vector3d d0 = X_W_begin.linear() * toward_centre_P;
  const Eigen::Vector3d q = p_W - (o + bend_radius_m * d0);
  const double a = -q.dot(d0), b = q.dot(x0);
  auto g = [&](double phi) { return a * std::cos(phi) + b * std::sin(phi); };
  const double phi_lo = t_lo / bend_radius_m, phi_hi = t_hi / bend_radius_m;
  double best = phi_lo, best_g = g(phi_lo);
  if (a != 0.0 || b != 0.0) {
    double star = std::atan2(b, a);  // in (-pi, pi]; the arc's angles are in [0, pi]
    if (star < phi_lo) star += 2.0 * M_PI * std::ceil((phi_lo - star) / (2.0 * M_PI));
    if (star <= phi_hi && g(star) > best_g) best = star, best_g = g(star);
  }
  if (g(phi_hi) > best_g) best = phi_hi;
  return std::clamp(best * bend_radius_m, t_lo, t_hi);
}

// --- Chain ---

const Eigen::Isometry3d& Chain::X_W_end(const std::vector<CompiledSegment>& all) const {
  return segments.empty() ? X_W_begin : all.at(segments.back()).leg.X_W_end;
}

double Chain::radius_end_m(const std::vector<CompiledSegment>& all) const {
  return segments.empty() ? radius_begin_m : all.at(segments.back()).leg.radius_end_m;
}

// --- CompiledNetwork ---

namespace {

// Builds the tree depth first, in the order of the file (the same order as the checks).
class Builder {
 public:
  Builder(std::vector<CompiledSegment>& segments, std::vector<Chain>& chains) : segs_(segments), chains_(chains) {}

  void chain(const std::vector<SegmentSpec>& specs, const std::string& path, int parent_tee,
             const Eigen::Isometry3d& X_begin, double r_begin) {
    const int chain_index = static_cast<int>(chains_.size());
    chains_.push_back(Chain{parent_tee, {}, X_begin, r_begin});
    const std::string id_prefix = parent_tee < 0 ? "" : segs_[parent_tee].id + "/";
    // Each segment starts from a copy of the previous one's stored end frame and radius (or the
    // chain's start), so joins are bitwise.
    Eigen::Isometry3d X = X_begin;
    double r = r_begin;
    for (size_t i = 0; i < specs.size(); ++i) {
      const SegmentSpec& s = specs[i];
      CompiledSegment c;
      c.kind = s.kind;
      c.id = s.id.empty() ? id_prefix + kind_name(s.kind) + std::to_string(i) : s.id;
      c.spec_path = path + "[" + std::to_string(i) + "]";
      c.chain = chain_index;
      c.index_in_chain = static_cast<int>(i);
      const SegmentGeometry g = segment_geometry(s, X, r);
      c.leg = g.leg;
      if (s.kind == SegmentKind::tee) {
        c.branch_angle_rad = s.branch_angle_rad;
        c.branch_toward_rad = s.branch_toward_rad;
        c.branch_leg = g.branch_leg;
      }
      X = c.leg.X_W_end;
      r = c.leg.radius_end_m;
      const int index = static_cast<int>(segs_.size());
      segs_.push_back(c);
      chains_[chain_index].segments.push_back(index);
      if (s.kind == SegmentKind::tee) {
        segs_[index].branch_chain = static_cast<int>(chains_.size());
        chain(s.branch, c.spec_path + ".branch", index, c.branch_leg.X_W_end, c.branch_leg.radius_end_m);
      }
    }
  }

 private:
  std::vector<CompiledSegment>& segs_;
  std::vector<Chain>& chains_;
};

}  // namespace

CompiledNetwork::CompiledNetwork(const NetworkSpec& spec) : name_(spec.name) {
  try {
    validate(spec, "<compiled network>", "network");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("CompiledNetwork: spec was not validated: ") + e.what());
  }
  Builder(segments_, chains_).chain(spec.segments, "segments", -1, start_frame(spec), spec.inner_diameter_m / 2.0);

  min_inner_diameter_m_ = max_inner_diameter_m_ = spec.inner_diameter_m;
  for (const CompiledSegment& s : segments_) {
    for (double r : {s.leg.radius_end_m, s.kind == SegmentKind::tee ? s.branch_leg.radius_end_m : s.leg.radius_end_m}) {
      min_inner_diameter_m_ = std::min(min_inner_diameter_m_, 2.0 * r);
      max_inner_diameter_m_ = std::max(max_inner_diameter_m_, 2.0 * r);
    }
  }
}

int CompiledNetwork::find(const std::string& id) const {
  for (size_t i = 0; i < segments_.size(); ++i) {
    if (segments_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

CentrelinePoint CompiledNetwork::nearest_on_centreline(const Eigen::Vector3d& p_W) const {
  CentrelinePoint best;
  best.distance_m = std::numeric_limits<double>::infinity();
  auto consider = [&](int segment, bool branch, const CentrelineLeg& leg) {
    const double t = leg.nearest_t(p_W, 0.0, leg.length_m);
    const Eigen::Vector3d point = leg.frame_at(t).translation();
    const double dist = (p_W - point).norm();
    if (dist < best.distance_m) best = CentrelinePoint{segment, branch, t, point, dist};
  };
  for (size_t i = 0; i < segments_.size(); ++i) {
    consider(static_cast<int>(i), false, segments_[i].leg);
    if (segments_[i].kind == SegmentKind::tee) consider(static_cast<int>(i), true, segments_[i].branch_leg);
  }
  return best;
}

// --- routes ---

namespace {

struct RouteWalkStep {
  int segment;
  std::optional<TeeChoice> choice;  // tees
};

// The segments a route passes, in order; stops at the first tee without a choice (returned as
// missing) so that validate() can report it.
std::vector<RouteWalkStep> walk(const CompiledNetwork& net, const RouteSpec& spec, int* missing_tee) {
  std::vector<RouteWalkStep> steps;
  *missing_tee = -1;
  int chain = 0;
  size_t i = 0;
  const auto& segs = net.segments();
  while (i < net.chains()[chain].segments.size()) {
    const int seg = net.chains()[chain].segments[i];
    if (segs[seg].kind != SegmentKind::tee) {
      steps.push_back({seg, std::nullopt});
      ++i;
      continue;
    }
    const auto it = spec.choices.find(segs[seg].id);
    if (it == spec.choices.end()) {
      *missing_tee = seg;
      return steps;
    }
    steps.push_back({seg, it->second});
    if (it->second == TeeChoice::branch) {
      chain = segs[seg].branch_chain;
      i = 0;
    } else {
      ++i;
    }
  }
  return steps;
}

}  // namespace

void validate(const CompiledNetwork& net, const RouteSpec& spec, const std::string& file,
              const std::string& key_prefix) {
  const std::string prefix = key_prefix.empty() ? "" : key_prefix + ".";
  int missing = -1;
  const std::vector<RouteWalkStep> steps = walk(net, spec, &missing);
  if (missing >= 0) {
    const CompiledSegment& tee = net.segments()[missing];
    // RouteSpec is written as a map {TEE_ID: run|branch}: the missing entry would be key_prefix.ID.
    throw InputError(file, key_prefix,
                     "the route reaches tee \"" + tee.id + "\" (" + tee.spec_path +
                         ") and needs a choice for it: run or branch; none is given");
  }
  std::string on_route;
  for (const RouteWalkStep& step : steps) {
    if (step.choice) on_route += (on_route.empty() ? "\"" : ", \"") + net.segments()[step.segment].id + "\"";
  }
  for (const auto& entry : spec.choices) {
    const std::string& id = entry.first;  // a plain reference: C++17 lambdas cannot capture a structured binding
    const bool found = std::any_of(steps.begin(), steps.end(), [&](const RouteWalkStep& s) {
      return s.choice && net.segments()[s.segment].id == id;
    });
    if (!found) {
      const int seg = net.find(id);
      const std::string what = seg < 0 ? "names no segment of the network"
                               : net.segments()[seg].kind != SegmentKind::tee
                                   ? "names a segment that is not a tee"
                                   : "names a tee that this route does not reach";
      throw InputError(file, prefix + id,
                       "a choice must name a tee on the route (" + (on_route.empty() ? "none" : on_route) + "); \"" +
                           id + "\" " + what);
    }
  }
}

Route CompiledNetwork::route(const RouteSpec& spec) const {
  try {
    validate(*this, spec, "<route>", "route");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("CompiledNetwork::route: route was not validated: ") + e.what());
  }
  int missing = -1;
  std::vector<RoutePiece> pieces;
  std::vector<Junction> junctions;
  double s = 0.0;
  auto add_piece = [&](int seg, RoutePart part, const CentrelineLeg& leg) {
    pieces.push_back(RoutePiece{seg, segments_[seg].kind, segments_[seg].id, part, s, s + leg.length_m, leg});
    s += leg.length_m;
  };
  for (const RouteWalkStep& step : walk(*this, spec, &missing)) {
    const CompiledSegment& c = segments_[step.segment];
    Junction j;
    j.kind = c.kind;
    j.id = c.id;
    j.segment = step.segment;
    j.s_begin_m = s;
    j.radius_begin_m = c.leg.radius_begin_m;
    if (c.kind == SegmentKind::tee && *step.choice == TeeChoice::branch) {
      // The run up to the centre (its end frame is the run frame there), then the branch leg.
      CentrelineLeg half = c.leg;
      half.length_m = c.leg.length_m / 2.0;
      half.X_W_end = c.leg.X_W_begin;
      half.X_W_end.translation() = c.branch_leg.X_W_begin.translation();
      add_piece(step.segment, RoutePart::run_to_centre, half);
      add_piece(step.segment, RoutePart::branch_leg, c.branch_leg);
    } else {
      add_piece(step.segment, RoutePart::whole, c.leg);
    }
    if (c.kind == SegmentKind::straight) continue;
    j.s_end_m = s;
    j.radius_end_m = pieces.back().leg.radius_end_m;
    if (c.kind == SegmentKind::bend) {
      j.angle_rad = c.leg.angle_rad;
      j.turn_toward_P = c.leg.toward_centre_P;
      j.bend_radius_m = c.leg.bend_radius_m;
    } else if (c.kind == SegmentKind::tee) {
      j.angle_rad = c.branch_angle_rad;
      j.opening_toward_P = across_P(c.branch_toward_rad);
      if (*step.choice == TeeChoice::branch) j.turn_toward_P = j.opening_toward_P;
      j.choice = step.choice;
      j.branch_radius_m = c.branch_leg.radius_begin_m;
    }
    junctions.push_back(j);
  }
  return Route(std::move(pieces), std::move(junctions));
}

Route::Route(std::vector<RoutePiece> pieces, std::vector<Junction> junctions)
    : pieces_(std::move(pieces)), junctions_(std::move(junctions)) {
  check(!pieces_.empty(), "Route: no pieces");
  length_m_ = pieces_.back().s_end_m;
}

size_t Route::piece_index(double s) const {
  check(s >= 0.0 && s <= length_m_, "Route: s outside [0, length]");
  // The last piece whose start is <= s: the piece that starts at a join owns it.
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const RoutePiece& p) { return value < p.s_begin_m; });
  return static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - pieces_.begin()) - 1));
}

const RoutePiece& Route::segment_at(double s) const { return pieces_[piece_index(s)]; }

double Route::radius_at(double s) const {
  const RoutePiece& p = segment_at(s);
  return p.leg.radius_at(s - p.s_begin_m);
}

Eigen::Isometry3d Route::frame_at(double s) const {
  const RoutePiece& p = segment_at(s);
  return p.leg.frame_at(s - p.s_begin_m);
}

Curvature Route::curvature_at(double s) const {
  const RoutePiece& p = segment_at(s);
  if (!p.leg.is_arc) return Curvature{};
  return Curvature{1.0 / p.leg.bend_radius_m, p.leg.toward_centre_P};
}

namespace {
// Nearest s over pieces [first, last), restricted to [lo, hi]: smallest distance, then smallest s.
double nearest_over(const std::vector<RoutePiece>& pieces, size_t first, size_t last, const Eigen::Vector3d& p_W,
                    double lo, double hi) {
  double best_s = std::clamp(lo, 0.0, pieces.back().s_end_m);
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = first; i < last; ++i) {
    const RoutePiece& piece = pieces[i];
    const double t_lo = std::max(lo, piece.s_begin_m) - piece.s_begin_m;
    const double t_hi = std::min(hi, piece.s_end_m) - piece.s_begin_m;
    if (t_hi < t_lo) continue;
    const double t = piece.leg.nearest_t(p_W, t_lo, t_hi);
    const double d2 = (piece.leg.frame_at(t).translation() - p_W).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best_s = piece.s_begin_m + t;
  }
  return best_s;
}
}  // namespace

double Route::nearest_s(const Eigen::Vector3d& p_W) const {
  return nearest_over(pieces_, 0, pieces_.size(), p_W, 0.0, length_m_);
}

double Route::nearest_s(const Eigen::Vector3d& p_W, double s_hint, double window_m) const {
  check(window_m >= 0.0 && std::isfinite(s_hint), "Route::nearest_s: bad hint or window");
  const double lo = std::clamp(s_hint - window_m, 0.0, length_m_);
  const double hi = std::clamp(s_hint + window_m, 0.0, length_m_);
  // Pieces overlapping [lo, hi]: from the first that ends at or after lo to the last that starts
  // at or before hi (binary searches, so the cost does not depend on the route's length).
  const auto first = std::lower_bound(pieces_.begin(), pieces_.end(), lo,
                                      [](const RoutePiece& p, double value) { return p.s_end_m < value; });
  const auto last =
      std::upper_bound(first, pieces_.end(), hi, [](double value, const RoutePiece& p) { return value < p.s_begin_m; });
  return nearest_over(pieces_, first - pieces_.begin(), last - pieces_.begin(), p_W, lo, hi);
}

std::optional<Junction> Route::next_junction(double s) const {
  const auto it = std::upper_bound(junctions_.begin(), junctions_.end(), s,
                                   [](double value, const Junction& j) { return value < j.s_end_m; });
  if (it == junctions_.end()) return std::nullopt;
  return *it;
}

}  // namespace inpipe::network
