#pragma once
// The route as the fused localizer reads it (control::RouteMap over network::Route): the frame's
// rotation at s, and the junctions as features. Bends and tees taken into their branch change the
// route's direction; reducers and tees taken straight on do not (they have no attitude signature).
#include <vector>

#include "inpipe/control/localization.hpp"
#include "inpipe/network/network.hpp"

namespace inpipe::sim {

class RouteMapAdapter final : public control::RouteMap {
 public:
  // Keeps a reference: the route must outlive the adapter (the assets' route outlives a run).
  explicit RouteMapAdapter(const network::Route& route);
  double length_m() const override { return route_.length_m(); }
  Eigen::Matrix3d R_WP(double s_m) const override;
  const std::vector<control::RouteFeature>& features() const override { return features_; }

 private:
  const network::Route& route_;
  std::vector<control::RouteFeature> features_;
};

}  // namespace inpipe::sim
