#pragma once
// Segment specs by kind, for the network tests (test_network, test_network_mesh).
#include <cmath>

#include "inpipe/network/network_spec.hpp"

namespace inpipe::network::testing {

inline SegmentSpec straight(double length_m) {
  SegmentSpec s;
  s.kind = SegmentKind::straight;
  s.length_m = length_m;
  return s;
}
inline SegmentSpec bend(double angle_deg, double radius_m, double toward_rad) {
  SegmentSpec s;
  s.kind = SegmentKind::bend;
  s.bend_angle_rad = angle_deg * M_PI / 180.0;
  s.bend_radius_m = radius_m;
  s.turn_toward_rad = toward_rad;
  return s;
}
inline SegmentSpec reducer(double length_m, double to_diameter_m) {
  SegmentSpec s;
  s.kind = SegmentKind::reducer;
  s.length_m = length_m;
  s.to_inner_diameter_m = to_diameter_m;
  return s;
}

}  // namespace inpipe::network::testing
