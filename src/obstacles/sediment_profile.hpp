#pragma once
// Internal to the obstacles module: the recipe's height field with its seeded dunes drawn once, so
// that the octree builder does not redraw them for every column. sediment_height_m and
// sediment_occupied go through the same code, so all of them agree bit for bit.
#include <vector>

#include "inpipe/obstacles/obstacle_spec.hpp"

namespace inpipe::obstacles::detail {

class SedimentProfile {
 public:
  // recipe must be valid (std::logic_error otherwise); it is copied.
  explicit SedimentProfile(const SedimentRecipe& recipe);
  double radius_m() const { return radius_m_; }
  const SedimentRecipe& recipe() const { return recipe_; }
  // h(x, z) >= 0 (obstacle_spec.hpp, sediment.hpp).
  double height_m(double x_D, double z_D) const;
  // The membership test itself, given h = height_m(x, z).
  bool occupied(double x_D, double y_D, double z_D, double h_m) const;

 private:
  struct Dune {
    double centre_m, height_m, length_m;
  };
  double end_ramp(double x_D) const;  // r(x) in [0, 1]

  SedimentRecipe recipe_;
  double radius_m_;
  std::vector<Dune> dunes_;
};

}  // namespace inpipe::obstacles::detail
