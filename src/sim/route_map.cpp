#include "route_map.hpp"

#include <algorithm>

namespace inpipe::sim {

namespace {

control::RouteFeature feature_of(const network::Junction& j) {
  using K = control::RouteFeature;
  control::RouteFeature f;
  f.s_begin_m = j.s_begin_m;
  f.s_end_m = j.s_end_m;
  f.id = j.id;
  switch (j.kind) {
    case network::SegmentKind::bend: f.kind = K::bend; f.changes_direction = true; break;
    case network::SegmentKind::reducer: f.kind = K::reducer; f.changes_direction = false; break;
    case network::SegmentKind::tee: {
      const bool branch = j.choice && *j.choice == network::TeeChoice::branch;
      f.kind = branch ? K::tee_branch : K::tee_run;
      f.changes_direction = branch;
      break;
    }
    case network::SegmentKind::straight: f.kind = K::reducer; f.changes_direction = false; break;  // not a junction
  }
  return f;
}

}  // namespace

RouteMapAdapter::RouteMapAdapter(const network::Route& route) : route_(route) {
  for (const network::Junction& j : route.junctions()) features_.push_back(feature_of(j));
  std::stable_sort(features_.begin(), features_.end(),
                   [](const control::RouteFeature& a, const control::RouteFeature& b) { return a.s_begin_m < b.s_begin_m; });
}

Eigen::Matrix3d RouteMapAdapter::R_WP(double s_m) const {
  return route_.frame_at(std::clamp(s_m, 0.0, route_.length_m())).linear();
}

}  // namespace inpipe::sim
