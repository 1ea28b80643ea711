// The fused localizer's route map over a network route (src/sim/route_map.hpp, private to sim):
// every junction becomes a feature at the same s, bends and tees taken into their branch change the
// direction, tees taken straight on do not, and the frame's rotation is the route's own.
#include <gtest/gtest.h>

#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/sim/assets.hpp"
#include "route_map.hpp"

namespace inpipe::sim {
namespace {

const std::string kScenarios = std::string(INPIPE_SOURCE_DIR) + "/benches/scenarios/";

void expect_features_follow_the_route(const Assets& a, const std::vector<control::RouteFeature::Kind>& kinds,
                                      const std::vector<bool>& turns) {
  const RouteMapAdapter map(a.route);
  const std::vector<network::Junction>& js = a.route.junctions();
  ASSERT_EQ(map.features().size(), js.size());
  ASSERT_EQ(js.size(), kinds.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    const control::RouteFeature& f = map.features()[i];
    EXPECT_EQ(f.id, js[i].id);
    EXPECT_EQ(f.s_begin_m, js[i].s_begin_m);
    EXPECT_EQ(f.s_end_m, js[i].s_end_m);
    EXPECT_EQ(f.kind, kinds[i]) << f.id;
    EXPECT_EQ(f.changes_direction, turns[i]) << f.id;
  }
  EXPECT_EQ(map.length_m(), a.route.length_m());
  for (double s = 0.0; s <= a.route.length_m(); s += 0.25)
    EXPECT_TRUE(map.R_WP(s).isApprox(a.route.frame_at(s).linear(), 1e-15)) << s;
  // Outside the route: the end frames (the filter's window may reach past either end).
  EXPECT_TRUE(map.R_WP(-1.0).isApprox(a.route.frame_at(0.0).linear(), 1e-15));
  EXPECT_TRUE(map.R_WP(a.route.length_m() + 1.0).isApprox(a.route.frame_at(a.route.length_m()).linear(), 1e-15));
}

TEST(RouteMap, TeeRunThenBend) {
  const Assets a = build_assets(config::load_scenario_file(kScenarios + "tee_run_then_bend_14in.yaml"));
  using K = control::RouteFeature;
  expect_features_follow_the_route(a, {K::tee_run, K::bend}, {false, true});
}

TEST(RouteMap, TeeTakenIntoItsBranch) {
  const Assets a = build_assets(config::load_scenario_file(kScenarios + "tee_branch_14x12in.yaml"));
  expect_features_follow_the_route(a, {control::RouteFeature::tee_branch}, {true});
}

TEST(RouteMap, Reducer) {
  const Assets a = build_assets(config::load_scenario_file(kScenarios + "reducer_14to12in.yaml"));
  expect_features_follow_the_route(a, {control::RouteFeature::reducer}, {false});
}

}  // namespace
}  // namespace inpipe::sim
