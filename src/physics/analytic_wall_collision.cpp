#include "analytic_wall_collision.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

static_assert(sizeof(btScalar) == sizeof(double),
              "inpipe needs double-precision Bullet (pkg-config bullet-float64)");

namespace inpipe::physics {

AnalyticWallShape::AnalyticWallShape(const AnalyticWall& wall) : wall_(wall) { m_shapeType = CUSTOM_CONCAVE_SHAPE_TYPE; }

void AnalyticWallShape::getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const {
  // The wall's object sits at the identity (its pieces are in world coordinates); a box of the
  // transformed corners covers any other placement.
  const Eigen::AlignedBox3d& b = wall_.bounds();
  aabbMin.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  aabbMax.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    const btVector3 w = t * btVector3(c.x(), c.y(), c.z());
    aabbMin.setMin(w);
    aabbMax.setMax(w);
  }
}

AnalyticWallSphereAlgorithm::AnalyticWallSphereAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                                         const btCollisionObjectWrapper* body0,
                                                         const btCollisionObjectWrapper* body1)
    : btActivatingCollisionAlgorithm(ci, body0, body1) {
  manifold_ = m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
}

AnalyticWallSphereAlgorithm::~AnalyticWallSphereAlgorithm() {
  if (manifold_) m_dispatcher->releaseManifold(manifold_);
}

void AnalyticWallSphereAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (manifold_) manifolds.push_back(manifold_);
}

void AnalyticWallSphereAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1,
                                                   const btDispatcherInfo& /*dispatchInfo*/, btManifoldResult* resultOut) {
  if (!manifold_) return;
  const bool sphere_is_0 = body0->getCollisionShape()->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  const btCollisionObjectWrapper* sphere = sphere_is_0 ? body0 : body1;
  const btCollisionObjectWrapper* wall = sphere_is_0 ? body1 : body0;
  const auto* shape = static_cast<const AnalyticWallShape*>(wall->getCollisionShape());
  const double rho = static_cast<const btSphereShape*>(sphere->getCollisionShape())->getRadius();
  // The pieces are in world coordinates; the wall object is at the identity (world.cpp).
  const btVector3 c = wall->getWorldTransform().invXform(sphere->getWorldTransform().getOrigin());

  resultOut->setPersistentManifold(manifold_);
  manifold_->clearManifold();
  shape->wall().sphere_contacts(Eigen::Vector3d(c.x(), c.y(), c.z()), rho, manifold_->getContactBreakingThreshold(),
                                contacts_);
  const btTransform& X = wall->getWorldTransform();
  for (const WallContact& w : contacts_) {
    const btVector3 n = X.getBasis() * btVector3(w.normal_W.x(), w.normal_W.y(), w.normal_W.z());
    const btVector3 q = X * btVector3(w.point_W.x(), w.point_W.y(), w.point_W.z());
    if (sphere_is_0) {
      // The wall is B: its point, the normal on B toward A (into the bore).
      resultOut->setShapeIdentifiersB(-1, w.piece);
      resultOut->addContactPoint(n, q, w.separation_m);
    } else {
      // The sphere is B: the point on the sphere, the normal on B toward A (the wall).
      resultOut->setShapeIdentifiersA(-1, w.piece);
      resultOut->addContactPoint(-n, q + n * w.separation_m, w.separation_m);
    }
  }
}

btCollisionAlgorithm* AnalyticWallSphereAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(AnalyticWallSphereAlgorithm));
  return new (mem) AnalyticWallSphereAlgorithm(ci, body0, body1);
}

void register_analytic_wall(btCollisionDispatcher& dispatcher, AnalyticWallSphereAlgorithm::CreateFunc& create_func) {
  dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, CUSTOM_CONCAVE_SHAPE_TYPE, &create_func);
  dispatcher.registerCollisionCreateFunc(CUSTOM_CONCAVE_SHAPE_TYPE, SPHERE_SHAPE_PROXYTYPE, &create_func);
}

}  // namespace inpipe::physics
