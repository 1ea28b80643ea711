#pragma once
// A route in closed form for the localization tests: straights and circular arcs from a start frame,
// with the network's conventions (network_spec.hpp: world y up; P frame x along the centreline, y
// "up", z = x cross y; a bend turns toward d = cos(turn) y_P + sin(turn) z_P, turn 0 = up, pi/2 =
// right) but none of its code. An arc rotates the frame about x_P cross d by (s - s_begin) / R_b.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "inpipe/control/localization.hpp"

namespace inpipe::control::testing {

inline constexpr double kTurnUp = 0.0, kTurnRight = M_PI / 2.0, kTurnDown = M_PI, kTurnLeft = -M_PI / 2.0;
inline double inches(double in) { return in * 0.0254; }
inline double deg(double d) { return d * M_PI / 180.0; }

class AnalyticRoute : public RouteMap {
 public:
  // The start frame: axis along world x, tilted up by inclination_rad (rotation about world z).
  explicit AnalyticRoute(double inclination_rad = 0.0)
      : R_end_(Eigen::AngleAxisd(inclination_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix()) {}

  AnalyticRoute& straight(double length_m) { return add(false, length_m, 0.0, 0.0, 0.0); }
  // A bend of centreline radius radius_m turning angle_rad toward turn_rad.
  AnalyticRoute& arc(double radius_m, double angle_rad, double turn_rad, const std::string& id = "bend") {
    const double s0 = length_;
    add(true, radius_m * angle_rad, radius_m, angle_rad, turn_rad);
    features_.push_back({RouteFeature::bend, s0, length_, true, id});
    return *this;
  }
  // A feature that does not change direction (a tee taken straight on) over [s_begin_m, s_end_m].
  AnalyticRoute& mark(RouteFeature::Kind kind, double s_begin_m, double s_end_m, const std::string& id) {
    features_.push_back({kind, s_begin_m, s_end_m, false, id});
    std::stable_sort(features_.begin(), features_.end(),
                     [](const RouteFeature& a, const RouteFeature& b) { return a.s_begin_m < b.s_begin_m; });
    return *this;
  }

  double length_m() const override { return length_; }
  const std::vector<RouteFeature>& features() const override { return features_; }
  Eigen::Matrix3d R_WP(double s) const override {
    const Piece& p = piece(s);
    if (!p.arc) return p.R0;
    return p.R0 * Eigen::AngleAxisd(local(p, s) / p.radius_m, axis_P(p)).toRotationMatrix();
  }
  Eigen::Vector3d p_W(double s) const {
    const Piece& p = piece(s);
    const double t = local(p, s);
    if (!p.arc) return p.p0 + p.R0.col(0) * t;
    const double th = t / p.radius_m;
    return p.p0 + p.R0 * (p.radius_m * std::sin(th) * Eigen::Vector3d::UnitX() + p.radius_m * (1.0 - std::cos(th)) * d_P(p));
  }
  double curvature_per_m(double s) const {
    const Piece& p = piece(s);
    return p.arc ? 1.0 / p.radius_m : 0.0;
  }
  // Unit, toward the bend's centre (zero on straights), world.
  Eigen::Vector3d toward_centre_W(double s) const {
    const Piece& p = piece(s);
    return p.arc ? Eigen::Vector3d(R_WP(s) * d_P(p)) : Eigen::Vector3d::Zero();
  }
  // The bend's rotation axis in P (zero on straights): x_P cross d.
  Eigen::Vector3d turn_axis_P(double s) const {
    const Piece& p = piece(s);
    return p.arc ? axis_P(p) : Eigen::Vector3d::Zero();
  }

 private:
  struct Piece {
    bool arc = false;
    double s0 = 0.0, length_m = 0.0, radius_m = 0.0, angle_rad = 0.0, turn_rad = 0.0;
    Eigen::Matrix3d R0;
    Eigen::Vector3d p0;
  };
  static Eigen::Vector3d d_P(const Piece& p) { return Eigen::Vector3d(0.0, std::cos(p.turn_rad), std::sin(p.turn_rad)); }
  static Eigen::Vector3d axis_P(const Piece& p) { return Eigen::Vector3d::UnitX().cross(d_P(p)); }
  static double local(const Piece& p, double s) { return std::clamp(s - p.s0, 0.0, p.length_m); }

  AnalyticRoute& add(bool arc, double length_m, double radius_m, double angle_rad, double turn_rad) {
    Piece p;
    p.arc = arc;
    p.s0 = length_;
    p.length_m = length_m;
    p.radius_m = radius_m;
    p.angle_rad = angle_rad;
    p.turn_rad = turn_rad;
    p.R0 = R_end_;
    p.p0 = p_end_;
    pieces_.push_back(p);
    length_ += length_m;
    p_end_ = p_W(length_);
    R_end_ = R_WP(length_);
    return *this;
  }
  const Piece& piece(double s) const {
    if (pieces_.empty() || s < -1e-9 || s > length_ + 1e-9) throw std::logic_error("AnalyticRoute: s outside the route");
    for (const Piece& p : pieces_)
      if (s < p.s0 + p.length_m) return p;
    return pieces_.back();
  }

  std::vector<Piece> pieces_;
  std::vector<RouteFeature> features_;
  double length_ = 0.0;
  Eigen::Matrix3d R_end_;
  Eigen::Vector3d p_end_ = Eigen::Vector3d::Zero();
};

}  // namespace inpipe::control::testing
