// STL files read back as written; the MuJoCo wall boxes' inner faces are the wall mesh's facets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "inpipe/config/load.hpp"
#include "inpipe/export/mesh_files.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::exporter {
namespace {

namespace fs = std::filesystem;

TEST(Stl, RoundTripKeepsEveryTriangleAndItsWinding) {
  network::TriangleMesh m;
  m.vertices_W = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.5, 2.0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const fs::path f = fs::path(::testing::TempDir()) / ("inpipe_stl_" + std::to_string(::getpid()) + ".stl");
  write_binary_stl(m, f, "solid-looking header");
  EXPECT_EQ(fs::file_size(f), 84u + 50u * 2u);
  std::ifstream in(f, std::ios::binary);
  std::string head(5, ' ');
  in.read(head.data(), 5);
  EXPECT_NE(head, "solid") << "a binary STL must not start like an ASCII one";
  const network::TriangleMesh r = read_binary_stl(f);
  ASSERT_EQ(r.triangles.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t)
    for (int v = 0; v < 3; ++v)
      EXPECT_LT((r.vertices_W[r.triangles[t][v]] - m.vertices_W[m.triangles[t][v]]).norm(), 1e-7);
  fs::remove(f);
  std::ofstream(f, std::ios::binary) << std::string(90, 'x');
  EXPECT_THROW(read_binary_stl(f), InputError);
  fs::remove(f);
}

TEST(WallBoxes, InnerFacesAreTheMeshFacets) {
  const sim::Assets a = sim::build_assets(config::default_scenario());
  const int N = a.scenario.pipe.segments_around;
  const std::vector<WallBox> boxes = straight_wall_boxes(a, 0.01);
  ASSERT_EQ(boxes.size(), static_cast<std::size_t>(N));  // one straight segment
  const network::CentrelineLeg& leg = a.network->segments().at(0).leg;
  const double R = leg.radius_begin_m;
  for (int j = 0; j < N; ++j) {
    const WallBox& b = boxes[j];
    // Inner face: centre minus half the thickness along the box's z.
    const Eigen::Vector3d z = b.X_W.linear().col(2);
    const Eigen::Vector3d face = b.X_W.translation() - b.half_extents_m.z() * z;
    // The facet's two vertices (ring at s = 0, angles 2 pi j/N and 2 pi (j+1)/N) lie in that plane.
    for (int k : {j, j + 1}) {
      const double ang = 2.0 * M_PI * k / N;
      const Eigen::Vector3d v = leg.X_W_begin * Eigen::Vector3d(0.0, R * std::cos(ang), R * std::sin(ang));
      EXPECT_NEAR((v - face).dot(z), 0.0, 1e-12) << "facet " << j;
      // ... and within the box's width.
      EXPECT_LE(std::abs((v - face).dot(b.X_W.linear().col(1))), b.half_extents_m.y() + 1e-12);
    }
    EXPECT_NEAR(b.half_extents_m.x(), 0.5 * a.scenario.pipe.length_m, 1e-12);
  }
}

TEST(SceneMeshes, WallObstaclesAndSedimentAreTheSimulations) {
  const std::string repo = INPIPE_SOURCE_DIR;
  const config::Scenario sc = config::load_scenario_file(repo + "/benches/scenarios/obstacles_weld_beads.yaml");
  const sim::Assets a = sim::build_assets(sc);
  const std::vector<SceneMesh> meshes = scene_meshes(a);
  std::size_t wall = 0, obstacles = 0;
  for (const SceneMesh& m : meshes) {
    if (m.kind == "wall") wall += m.mesh_W.triangles.size();
    if (m.kind == "obstacle") ++obstacles;
  }
  EXPECT_EQ(obstacles, a.obstacles.size());
  EXPECT_EQ(a.wall->triangle_count(), wall + [&] {
    std::size_t n = 0;
    for (const auto& o : a.obstacles) n += o.mesh_W.triangles.size();
    for (const auto& s : a.sediment) n += s.surface_triangles;
    return n;
  }()) << "the exported wall is not the simulation's";
}

}  // namespace
}  // namespace inpipe::exporter
