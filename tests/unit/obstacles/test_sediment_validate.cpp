// Every rule of validate(SedimentRecipe): the key path and the values in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "inpipe/core/error.hpp"
#include "fixtures.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {
namespace {

void expect_error(SedimentRecipe r, const std::function<void(SedimentRecipe&)>& edit, const std::string& key,
                  const std::vector<std::string>& parts) {
  edit(r);
  try {
    validate(r, "scenario.yaml", "sediment");
    ADD_FAILURE() << "accepted; expected an error at " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_EQ(e.key_path(), key);
    for (const auto& part : parts) EXPECT_NE(e.detail().find(part), std::string::npos) << "'" << part << "' not in: " << e.detail();
  }
}

TEST(SedimentValidate, GoodRecipesPass) {
  EXPECT_NO_THROW(validate(testing::mound_30mm(), "f", "sediment"));
  EXPECT_NO_THROW(validate(testing::bed(0.05, 0.0), "f", "sediment"));
  EXPECT_NO_THROW(validate(testing::dunes(1), "f", "sediment"));
  EXPECT_NO_THROW(validate(testing::dunes(1), "f", ""));
}

TEST(SedimentValidate, EveryRule) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SedimentRecipe m = testing::mound_30mm(), b = testing::bed(0.05, 0.1), d = testing::dunes(1);
  expect_error(m, [](auto& r) { r.pipe_inner_diameter_m = 8 * 0.0254; }, "sediment.pipe_inner_diameter_m", {"[9, 22] in", "8 in"});
  expect_error(m, [](auto& r) { r.pipe_inner_diameter_m = 0.6; }, "sediment.pipe_inner_diameter_m", {"0.6 m"});
  expect_error(m, [&](auto& r) { r.pipe_inner_diameter_m = nan; }, "sediment.pipe_inner_diameter_m", {"nan"});
  expect_error(m, [](auto& r) { r.resolution_m = 0.0005; }, "sediment.resolution_m", {"[1, 50] mm", "0.5 mm"});
  expect_error(m, [](auto& r) { r.resolution_m = 0.06; }, "sediment.resolution_m", {"60 mm"});
  expect_error(m, [&](auto& r) { r.resolution_m = nan; }, "sediment.resolution_m", {"[1, 50] mm"});
  expect_error(m, [](auto& r) { r.length_m = 0.0; }, "sediment.length_m", {"(0, 20] m", "got 0 m"});
  expect_error(m, [](auto& r) { r.length_m = 21.0; }, "sediment.length_m", {"21 m"});
  expect_error(m, [](auto& r) { r.height_m = 0.0; }, "sediment.height_m", {"(0, 0.1778) m", "got 0 m"});
  expect_error(m, [](auto& r) { r.height_m = 0.1778; }, "sediment.height_m", {"no bore", "0.1778 m"});
  expect_error(m, [&](auto& r) { r.height_m = nan; }, "sediment.height_m", {"(0, 0.1778) m"});
  expect_error(m, [](auto& r) { r.height_m = 0.008; }, "sediment.height_m", {"2 x the resolution = 0.01 m", "0.008 m"});
  expect_error(m, [](auto& r) { r.width_m = 0.0; }, "sediment.width_m", {"(0, 1.4224] m", "got 0 m"});
  expect_error(m, [](auto& r) { r.width_m = 1.43; }, "sediment.width_m", {"1.43 m"});
  expect_error(b, [](auto& r) { r.ramp_m = -0.01; }, "sediment.ramp_m", {">= 0", "0.2 m", "-0.01 m"});
  expect_error(b, [](auto& r) { r.ramp_m = 0.2; }, "sediment.ramp_m", {"half", "got 0.2 m"});
  expect_error(d, [](auto& r) { r.base_m = -0.001; }, "sediment.base_m", {">= 0", "-0.001 m"});
  expect_error(d, [&](auto& r) { r.base_m = nan; }, "sediment.base_m", {">= 0"});
  expect_error(d, [](auto& r) { r.base_m = 0.16; }, "sediment.height_m", {"< R = 0.1778 m", "0.16 + 0.025 = 0.185"});
  expect_error(d, [](auto& r) { r.count = 0; }, "sediment.count", {"[1, 30]", "got 0"});  // 0.6 / (4 x 0.005) = 30
  expect_error(d, [](auto& r) { r.count = 31; }, "sediment.count", {"got 31"});
  // 20 m of 0.15 m deep bed at 1 mm: ~0.45 m^3 / 1e-9 m^3 = 4.6e8 voxels.
  expect_error(b, [](auto& r) { r.length_m = 20.0; r.height_m = 0.15; r.resolution_m = 0.001; }, "sediment.resolution_m",
               {"at most 1e7", "coarser"});
}

TEST(SedimentValidate, KindNames) {
  EXPECT_EQ(to_string(SedimentKind::mound), "mound");
  EXPECT_EQ(to_string(SedimentKind::bed), "bed");
  EXPECT_EQ(to_string(SedimentKind::dunes), "dunes");
  EXPECT_EQ(to_string(ObstacleKind::step), "step");
  EXPECT_EQ(to_string(ObstacleKind::weld_bead), "weld_bead");
  EXPECT_EQ(to_string(ObstacleKind::debris_block), "debris_block");
  EXPECT_EQ(to_string(ObstacleKind::nodules), "nodules");
}

TEST(SedimentValidate, InvalidRecipeIsABugInTheBuilders) {
  SedimentRecipe r = testing::mound_30mm();
  r.height_m = -1.0;
  EXPECT_THROW(build_sediment_octree(r), std::logic_error);
  EXPECT_THROW(sediment_height_m(r, 0.1, 0.0), std::logic_error);
}

}  // namespace
}  // namespace inpipe::obstacles
