#pragma once
// Internal to the physics module (includes Bullet): the analytic wall (physics/analytic_wall.hpp)
// as a Bullet collision shape of its own type, and the sphere-wall collision algorithm a world's
// dispatcher runs for it (registered per world with registerCollisionCreateFunc, both orders of
// the pair; nothing global).
//
// AnalyticWallShape: a static concave shape (CUSTOM_CONCAVE_SHAPE_TYPE) whose box is the wall's;
// it has no triangles (processAllTriangles reports none, so ray tests and convex shapes other
// than spheres do not see it: world.cpp lets only the wheels collide with it).
// AnalyticWallSphereAlgorithm: each call replaces the manifold's points by the wall's contacts
// with the sphere (AnalyticWall::sphere_contacts) that lie within the manifold's contact-breaking
// threshold; the manifold point's index on the wall side is the piece's index. A fresh manifold
// every step: no cached point of a rolled-off material point, no duplicate rows.
#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionShapes/btConcaveShape.h>

#include "inpipe/physics/analytic_wall.hpp"

class btCollisionDispatcher;
class btPersistentManifold;

namespace inpipe::physics {

class AnalyticWallShape : public btConcaveShape {
 public:
  explicit AnalyticWallShape(const AnalyticWall& wall);
  const AnalyticWall& wall() const { return wall_; }

  void getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const override;
  void processAllTriangles(btTriangleCallback*, const btVector3&, const btVector3&) const override {}
  void setLocalScaling(const btVector3&) override {}
  const btVector3& getLocalScaling() const override { return scaling_; }
  void calculateLocalInertia(btScalar, btVector3& inertia) const override { inertia.setValue(0, 0, 0); }
  const char* getName() const override { return "AnalyticWall"; }

 private:
  const AnalyticWall& wall_;
  btVector3 scaling_{1, 1, 1};
};

class AnalyticWallSphereAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  AnalyticWallSphereAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                              const btCollisionObjectWrapper* body1);
  ~AnalyticWallSphereAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& dispatchInfo, btManifoldResult* resultOut) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&, btManifoldResult*) override {
    return 1.0;
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  btPersistentManifold* manifold_ = nullptr;
  std::vector<WallContact> contacts_;
};

// Registers the algorithm for (sphere, analytic wall) and (analytic wall, sphere) on dispatcher;
// create_func must outlive the dispatcher's use of it.
void register_analytic_wall(btCollisionDispatcher& dispatcher, AnalyticWallSphereAlgorithm::CreateFunc& create_func);

}  // namespace inpipe::physics
