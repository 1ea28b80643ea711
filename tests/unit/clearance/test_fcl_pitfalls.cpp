// FCL 0.7 / OctoMap 1.9.7 behaviours the clearance module works around, pinned so that a library
// upgrade that changes them shows up here. Each test names the pitfall number of clearance.hpp.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cstdio>

#include "builders.hpp"
#include "inpipe/clearance/clearance.hpp"

// Pitfall 7: FCL's pkg-config -std=c++11 must not win over C++17 (this TU includes FCL and links
// PkgConfig::FCL, whose -std flag src/clearance/CMakeLists.txt strips).
static_assert(__cplusplus >= 201703L, "compiled below C++17: FCL's -std=c++11 won");

namespace inpipe::clearance {
namespace {

fcl::Transform3d at(const Eigen::Vector3d& t) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = t;
  return X;
}

bool collides(const fcl::CollisionGeometryd* a, const fcl::Transform3d& Xa,
              const fcl::CollisionGeometryd* b, const fcl::Transform3d& Xb) {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  fcl::collide(a, Xa, b, Xb, req, res);
  return res.isCollision();
}

// One occupied 10 mm voxel with centre (0.005, 0.005, 0.005).
std::shared_ptr<octomap::OcTree> one_voxel() {
  auto t = std::make_shared<octomap::OcTree>(0.01);
  t->updateNode(octomap::point3d(0.005f, 0.005f, 0.005f), true);
  t->updateInnerOccupancy();
  return t;
}

TEST(FclPitfalls, P6_BoxTakesFullSideLengths) {
  const fcl::OcTreed tree(one_voxel());
  // Voxel [0, 0.01]^3. Centred at x = 0.105, a box of side 0.2 spans [0.005, 0.205] (hits) and one
  // of side 0.18 spans [0.015, 0.195] (misses). Read as half-lengths, both would hit.
  const fcl::Boxd side_020(0.2, 0.001, 0.001), side_018(0.18, 0.001, 0.001);
  EXPECT_TRUE(collides(&tree, fcl::Transform3d::Identity(), &side_020, at({0.105, 0.005, 0.005})));
  EXPECT_FALSE(collides(&tree, fcl::Transform3d::Identity(), &side_018, at({0.105, 0.005, 0.005})));
}

TEST(FclPitfalls, P2_LazyOctreeWithoutInnerUpdateIsInvisibleAndTheSceneRefusesIt) {
  auto lazy = std::make_shared<octomap::OcTree>(0.01);
  lazy->updateNode(octomap::point3d(0.005f, 0.005f, 0.005f), true, /*lazy_eval=*/true);
  const fcl::Boxd box(0.05, 0.05, 0.05);
  {
    const fcl::OcTreed tree(lazy);
    EXPECT_FALSE(collides(&tree, fcl::Transform3d::Identity(), &box, fcl::Transform3d::Identity()))
        << "FCL saw through a stale inner node: this pitfall may be fixed upstream";
  }
  ClearanceSceneInputs in;
  in.deposits.push_back({lazy, Eigen::Isometry3d::Identity()});
  EXPECT_THROW(ClearanceScene{in}, std::invalid_argument);
  lazy->updateInnerOccupancy();
  {
    const fcl::OcTreed tree(lazy);
    EXPECT_TRUE(collides(&tree, fcl::Transform3d::Identity(), &box, fcl::Transform3d::Identity()));
  }
  EXPECT_NO_THROW(ClearanceScene{in});
}

TEST(FclPitfalls, P1_DistanceResultIsOrderedOctreeFirstAndOverlapGivesMinusOne) {
  // Why the module uses collide() only. (Signed distance against an octree asserts; not run here.)
  auto t = one_voxel();
  const fcl::OcTreed tree(t);
  const fcl::Boxd box(0.01, 0.01, 0.01);
  fcl::DistanceRequestd req;
  req.enable_nearest_points = true;
  {
    fcl::DistanceResultd res;
    fcl::distance(&box, at({0.1, 0.005, 0.005}), &tree, fcl::Transform3d::Identity(), req, res);
    EXPECT_EQ(res.o1, &tree) << "box passed first, yet o1 is the octree";
    EXPECT_EQ(res.o2, &box);
    EXPECT_NEAR(res.min_distance, 0.085, 1e-6);  // voxel [0, 0.01] to box [0.095, 0.105]
    // nearest_points[0] belongs to the octree (x = 0.01), not to the box passed first (x = 0.095).
    EXPECT_NEAR(res.nearest_points[0].x(), 0.01, 1e-6);
    EXPECT_NEAR(res.nearest_points[1].x(), 0.095, 1e-6);
  }
  {
    fcl::DistanceResultd res;
    fcl::distance(&box, at({0.007, 0.005, 0.005}), &tree, fcl::Transform3d::Identity(), req, res);
    EXPECT_EQ(res.min_distance, -1.0) << "overlap: no penetration depth, just -1";
    EXPECT_EQ(res.nearest_points[0], Eigen::Vector3d::Zero());
  }
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const network::TriangleMesh& m) {
  auto b = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> pts(m.vertices_W.begin(), m.vertices_W.end());
  std::vector<fcl::Triangle> tris;
  for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
  b->beginModel();
  b->addSubModel(pts, tris);
  b->endModel();
  return b;
}

TEST(FclPitfalls, P3_ShapeMeshArgumentOrderSwapsTheContactObjects) {
  const auto mesh = bvh(testing::box_mesh({0, 0, 0}, {0.1, 0.1, 0.1}));
  const fcl::Boxd probe(0.02, 0.02, 0.02);
  const auto Xp = at({0.1, 0.05, 0.05});  // straddles the x = 0.1 face
  fcl::CollisionRequestd req;
  fcl::CollisionResultd a, b;
  fcl::collide(&probe, Xp, mesh.get(), fcl::Transform3d::Identity(), req, a);
  fcl::collide(mesh.get(), fcl::Transform3d::Identity(), &probe, Xp, req, b);
  ASSERT_TRUE(a.isCollision());
  ASSERT_TRUE(b.isCollision());
  EXPECT_EQ(a.getContact(0).o1, mesh.get()) << "shape passed first, but o1 is the mesh";
  EXPECT_EQ(b.getContact(0).o1, mesh.get());
}

TEST(FclPitfalls, P4_MeshIsASurfaceBoxInsideIsNotInCollision) {
  const auto block = bvh(testing::box_mesh({0, 0, 0}, {0.1, 0.1, 0.1}));
  const fcl::Boxd small(0.02, 0.02, 0.02);
  EXPECT_FALSE(collides(block.get(), fcl::Transform3d::Identity(), &small, at({0.05, 0.05, 0.05})));
  // A box from inside up through the top face does collide: the module's boxes always reach
  // max_height, above any obstacle it measures.
  const fcl::Boxd tall(0.02, 0.2, 0.02);
  EXPECT_TRUE(collides(block.get(), fcl::Transform3d::Identity(), &tall, at({0.05, 0.1, 0.05})));
  // The pipe wall is a tube: a box inside the bore does not collide with it.
  network::StraightPipeSpec spec;
  spec.inner_diameter_m = 2.0 * testing::kR14_m;
  spec.length_m = 1.0;
  const auto chunks = network::mesh_straight_pipe(network::CompiledStraightPipe(spec), 2.0);
  const auto wall = bvh(chunks.at(0));
  const fcl::Boxd in_bore(0.5, 0.1, 0.1);
  EXPECT_FALSE(collides(wall.get(), fcl::Transform3d::Identity(), &in_bore, at({0.5, 0.0, 0.0})));
}

TEST(FclPitfalls, TouchingFacesCountAsCollisionBoxVsVoxel) {
  // The module's cells are closed intervals: a box whose face lies exactly on a voxel face
  // collides (boxBox2 separates only for a strictly positive gap). The oracle uses the same
  // convention; the oracle tests keep their probes off such coincidences anyway.
  const fcl::OcTreed tree(one_voxel());  // voxel [0, 0.01]^3
  const fcl::Boxd box(0.01, 0.01, 0.01);
  EXPECT_TRUE(collides(&tree, fcl::Transform3d::Identity(), &box, at({0.015, 0.005, 0.005})));
  EXPECT_FALSE(collides(&tree, fcl::Transform3d::Identity(), &box, at({0.01501, 0.005, 0.005})));
}

TEST(FclPitfalls, ExactTouchInARotatedFrameMayGoEitherWayButMicronMarginsAreReliable) {
  // With the octree posed by a rotation, "face exactly on face" is decided by rounding error; it
  // was the cause of one-cell disagreements with the oracle when a probe's cell boundary landed
  // exactly on a voxel face (fixed in the tests by keeping probes off the grid). Pin that a
  // margin of 1 um either way is decided correctly, and only print the exact-touch outcome.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(1.25, 0.4, -0.3));
  X.rotate(Eigen::AngleAxisd(0.1745329, Eigen::Vector3d::UnitZ()));
  const fcl::OcTreed tree(one_voxel());  // voxel [0, 0.01]^3 in its frame
  const fcl::Boxd box(0.01, 0.01, 0.01);
  auto box_at_x = [&](double x) {
    fcl::Transform3d T = X;
    T.translation() = X * Eigen::Vector3d(x, 0.005, 0.005);
    return T;
  };
  EXPECT_TRUE(collides(&tree, X, &box, box_at_x(0.015 - 1e-6)));
  EXPECT_FALSE(collides(&tree, X, &box, box_at_x(0.015 + 1e-6)));
  std::printf("exact touch in the rotated frame reports %s\n",
              collides(&tree, X, &box, box_at_x(0.015)) ? "collision" : "no collision");
}

TEST(FclPitfalls, OctreeCollisionIgnoresFreeAndUnknownVoxels) {
  // The module relies on FCL's occupancy rule being OctoMap's: a voxel updated as free (log-odds
  // below 0) is not an obstacle.
  auto t = std::make_shared<octomap::OcTree>(0.01);
  t->updateNode(octomap::point3d(0.005f, 0.005f, 0.005f), false);
  t->updateNode(octomap::point3d(0.105f, 0.005f, 0.005f), true);
  t->updateInnerOccupancy();
  const fcl::OcTreed tree(t);
  const fcl::Boxd box(0.008, 0.008, 0.008);
  EXPECT_FALSE(collides(&tree, fcl::Transform3d::Identity(), &box, at({0.005, 0.005, 0.005})));
  EXPECT_TRUE(collides(&tree, fcl::Transform3d::Identity(), &box, at({0.105, 0.005, 0.005})));
}

}  // namespace
}  // namespace inpipe::clearance
