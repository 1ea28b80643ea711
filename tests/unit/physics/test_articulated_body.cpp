// The direct contact solver's joint-space mass matrix and point Jacobians
// (src/physics/articulated_body.hpp, module-private) against Bullet's own Featherstone code on the
// same multibody: M^-1 e_k must be btMultiBody::calcAccelerationDeltasMultiDof's response to the
// unit generalized impulse e_k, and a point row must be fillContactJacobianMultiDof's, for a tree
// like the robot's (base, three arms, a wheel on each) in an arbitrary pose with arbitrary joint
// angles, masses and inertias, floating and clamped.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <random>

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include "articulated_body.hpp"

namespace inpipe::physics {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

struct Tree {
  std::unique_ptr<btMultiBody> body;
};

// Base + arms 0..2 on revolute joints + wheels 3..5 on the arm tips, as physics/world.cpp builds the
// robot, with random dimensions, inertias, pose and joint angles.
std::unique_ptr<btMultiBody> random_tree(std::mt19937_64& rng, bool fixed_base) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 1.5);
  const btVector3 base_inertia(0.002 * pos(rng), 0.004 * pos(rng), 0.005 * pos(rng));
  auto mb = std::make_unique<btMultiBody>(6, 0.5 * pos(rng), base_inertia, fixed_base, false);
  for (int i = 0; i < 3; ++i) {
    const btQuaternion parent_to_arm(btVector3(1, 0, 0), -2.0 * M_PI / 3.0 * i + 0.1 * u(rng));
    const btVector3 pivot(0.05 + 0.01 * u(rng), 0.08 * std::cos(2.0 * M_PI / 3.0 * i), 0.08 * std::sin(2.0 * M_PI / 3.0 * i));
    mb->setupRevolute(i, 0.05 * pos(rng), btVector3(1e-6 * pos(rng), 3e-5 * pos(rng), 3e-5 * pos(rng)), -1,
                      parent_to_arm, btVector3(0, 0, -1), pivot, btVector3(-0.06 * pos(rng), 0.005 * u(rng), 0), true);
    mb->setupRevolute(3 + i, 0.03 * pos(rng), btVector3(2e-5 * pos(rng), 2e-5 * pos(rng), 4e-5 * pos(rng)), i,
                      btQuaternion(btVector3(0, 0, 1), 0.3 * u(rng)), btVector3(0, 0, 1),
                      btVector3(-0.022 * pos(rng), 0, 0), btVector3(0, 0, 0), true);
  }
  mb->finalizeMultiDof();
  mb->setBasePos(btVector3(u(rng), u(rng), u(rng)));
  mb->setWorldToBaseRot(btQuaternion(btVector3(u(rng), u(rng), u(rng)).normalized(), 3.0 * u(rng)));
  for (int i = 0; i < 6; ++i) {
    mb->setJointPos(i, 1.5 * u(rng));
    mb->setJointVel(i, u(rng));
  }
  if (!fixed_base) {
    mb->setBaseVel(btVector3(u(rng), u(rng), u(rng)));
    mb->setBaseOmega(btVector3(u(rng), u(rng), u(rng)));
  }
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> v;
  mb->forwardKinematics(q, v);
  // Bullet's impulse response reads the articulated inertias its forward dynamics cached; dt = 0
  // leaves the velocities alone.
  btAlignedObjectArray<btScalar> sr;
  btAlignedObjectArray<btVector3> sv;
  btAlignedObjectArray<btMatrix3x3> sm;
  mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, sr, sv, sm, false, false, false);
  return mb;
}

TEST(ArticulatedBody, InverseMassMatrixIsBulletsImpulseResponse) {
  std::mt19937_64 rng(42);
  for (const bool fixed : {false, true}) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto mb = random_tree(rng, fixed);
      ArticulatedBody art;
      art.read(*mb);
      const int n = art.dofs();
      ASSERT_EQ(n, 12);
      const Eigen::MatrixXd& M = art.mass_matrix();
      EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
      const Eigen::LLT<Eigen::MatrixXd> llt(M);
      ASSERT_EQ(llt.info(), Eigen::Success);
      btAlignedObjectArray<btScalar> sr;
      btAlignedObjectArray<btVector3> sv;
      for (int k = fixed ? 6 : 0; k < n; ++k) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[k] = 1.0;
        Eigen::VectorXd bullet(n);
        mb->calcAccelerationDeltasMultiDof(e.data(), bullet.data(), sr, sv);
        Eigen::VectorXd mine = llt.solve(e);
        if (fixed) mine.head<6>().setZero();
        EXPECT_LT((mine - bullet).cwiseAbs().maxCoeff(), 1e-9 * bullet.cwiseAbs().maxCoeff())
            << (fixed ? "clamped" : "floating") << " trial " << trial << " column " << k << "\nmine   " << mine.transpose()
            << "\nbullet " << bullet.transpose();
      }
    }
  }
}

TEST(ArticulatedBody, PointRowsAreBulletsContactJacobians) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const auto mb = random_tree(rng, false);
    ArticulatedBody art;
    art.read(*mb);
    btAlignedObjectArray<btScalar> sr;
    btAlignedObjectArray<btVector3> sv;
    btAlignedObjectArray<btMatrix3x3> sm;
    for (int link = -1; link < 6; ++link) {
      const Eigen::Vector3d p = art.com_W(link) + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      Eigen::VectorXd mine(12), bullet(12);
      art.point_row(link, p, d, mine.data());
      mb->fillContactJacobianMultiDof(link, bt(p), bt(d), bullet.data(), sr, sv, sm);
      EXPECT_LT((mine - bullet).cwiseAbs().maxCoeff(), 1e-12) << "link " << link << "\nmine   " << mine.transpose()
                                                              << "\nbullet " << bullet.transpose();
    }
    // The centre-of-mass velocity of each link at the multibody's velocity: the same rows.
    const Eigen::Map<const Eigen::VectorXd> qd(mb->getVelocityVector(), 12);
    for (int link = -1; link < 6; ++link) {
      Eigen::Vector3d v_rows;
      for (int a = 0; a < 3; ++a) {
        Eigen::VectorXd row(12);
        art.point_row(link, art.com_W(link), Eigen::Vector3d::Unit(a), row.data());
        v_rows[a] = row.dot(qd);
      }
      EXPECT_LT((art.com_velocity(link, qd.data()) - v_rows).norm(), 1e-13);
    }
  }
}

}  // namespace
}  // namespace inpipe::physics
