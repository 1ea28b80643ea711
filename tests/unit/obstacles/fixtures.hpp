#pragma once
// Recipes shared by the obstacles tests. 14 in pipe: D = 0.3556 m, R = 0.1778 m.
#include <string>

#include "inpipe/obstacles/obstacle_spec.hpp"

namespace inpipe::obstacles::testing {

constexpr double kD14_m = 14 * 0.0254;
constexpr double kR14_m = kD14_m / 2.0;

// The brief's reference deposit: a 30 mm mound, 0.4 m long, 0.2 m wide, at 5 mm.
inline SedimentRecipe mound_30mm() {
  SedimentRecipe r;
  r.kind = SedimentKind::mound;
  r.pipe_inner_diameter_m = kD14_m;
  r.resolution_m = 0.005;
  r.length_m = 0.4;
  r.height_m = 0.03;
  r.width_m = 0.2;
  return r;
}

inline SedimentRecipe bed(double height_m, double ramp_m) {
  SedimentRecipe r;
  r.kind = SedimentKind::bed;
  r.pipe_inner_diameter_m = kD14_m;
  r.resolution_m = 0.005;
  r.length_m = 0.4;
  r.height_m = height_m;
  r.ramp_m = ramp_m;
  return r;
}

inline SedimentRecipe dunes(std::uint64_t seed) {
  SedimentRecipe r;
  r.kind = SedimentKind::dunes;
  r.pipe_inner_diameter_m = kD14_m;
  r.resolution_m = 0.005;
  r.length_m = 0.6;
  r.height_m = 0.025;
  r.base_m = 0.01;
  r.ramp_m = 0.05;
  r.count = 4;
  r.seed = seed;
  return r;
}

inline std::string scratch_path(const std::string& name) { return std::string(INPIPE_TEST_SCRATCH_DIR) + "/" + name; }

}  // namespace inpipe::obstacles::testing
