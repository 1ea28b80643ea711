#pragma once
// Internal to the physics module (includes Bullet): the robot's contacts and joint stops solved
// to convergence in one small dense problem per step (StepSpec::contact.kind = direct).
//
// Hooked in as WheelCreepSolver is (world.cpp only chooses the solver), but it replaces Bullet's
// whole sequential-impulse pass: solveMultiBodyGroup takes the island's manifolds and multibody
// constraints and
//   1. reads the multibody's kinematics and assembles its joint-space mass matrix M once
//      (physics/articulated_body.hpp; no articulated-body response per row);
//   2. makes the rows Bullet would make, with Bullet's targets: per manifold point within the
//      manifold's processing threshold (less duplicates: of two points of one collider with the
//      same normal, within 0.5 deg -- and, unless the collider is a sphere, within 2 mm -- only the
//      deeper) a normal row (target -d/dt for a gap d > 0, -erp2 d/dt for a
//      penetration, plus restitution) and two friction rows; per joint stop that is reached
//      (Bullet's rule: the coordinate at or past its bound) one row (target -erp p/dt for a
//      penetration p above the split-impulse threshold, else 0). Not carried over: a stop's
//      impulse bound (m_maxAppliedImpulse, 100 N m s per step, never reached here) and rolling or
//      spinning friction (zero on every collider of this world);
//   3. chooses the friction rows' directions: for a wheel against a surface tagged pipe wall (see
//      kSurfacePipeWall) the rolling direction axle x n and the lateral direction n x rolling (a
//      normal within ~11.5 deg of the axle -- a wheel's side -- keeps arbitrary directions); with
//      WheelLateral::creep the lateral row gets the compliance 1 / (c dt) of the creep damper
//      (c = C_alpha / max(|v_x|, v_min), v_x the wheel centre's speed along the rolling direction,
//      split evenly over that wheel's creep rows), i.e. F_lat = -c v_lat inside the friction cone;
//      every other row is rigid Coulomb (the hull, obstacle and sediment surfaces, a wheel's side);
//   4. forms W = J M^-1 J^T + C + eps I (eps = 1e-9 of W's largest diagonal: redundant rows, e.g.
//      two facets under one wheel, become determinate at a negligible compliance) and
//      b = J v* - target, and solves the problem with physics::ContactSolver (contact_problem.hpp:
//      semismooth Newton, the stated tolerance), warm-started from the previous step's impulses
//      (matched by collider and contact position within 5 mm);
//   5. applies dv = M^-1 J^T lambda to the multibody and writes the impulses back where Bullet
//      keeps them (manifold points: normal and lateral impulses with their directions; joint-limit
//      constraints: the impulse per row, zero for a row not made this step).
// Only one multibody, static colliders and btMultiBodyJointLimitConstraints are supported;
// anything else in the island is a std::logic_error.
#include <array>
#include <vector>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <Eigen/Core>

#include "articulated_body.hpp"
#include "inpipe/physics/contact_problem.hpp"
#include "inpipe/physics/wheel_lateral.hpp"
#include "inpipe/physics/world.hpp"

class btManifoldPoint;
class btMultiBodyJointLimitConstraint;
class btCollisionObject;

namespace inpipe::physics {

// btCollisionObject::getUserIndex() of the static objects: which surface a contact is on.
constexpr int kSurfacePipeWall = 1;
constexpr int kSurfaceObstacle = 2;

class DirectContactSolver : public btMultiBodyConstraintSolver {
 public:
  DirectContactSolver(const WheelLateralModel& lateral, const ContactSolveSettings& settings);
  // The multibody and the link indices of its wheels (whose joint axis is the axle).
  void attach(btMultiBody* body, const std::vector<int>& wheel_links) {
    body_ = body;
    wheel_links_ = wheel_links;
    creep_points_.assign(wheel_links.size(), 0);
  }
  const ContactSolveStats& stats() const { return stats_; }

  void solveMultiBodyGroup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                           int numManifolds, btTypedConstraint** constraints, int numConstraints,
                           btMultiBodyConstraint** multiBodyConstraints, int numMultiBodyConstraints,
                           const btContactSolverInfo& info, btIDebugDraw* debugDrawer, btDispatcher* dispatcher) override;

 private:
  struct Point {
    btManifoldPoint* cp = nullptr;
    const btCollisionObject* collider = nullptr;
    bool robot_is_a = true;
    int link = -1;        // robot link (-1: base)
    int wheel = -1;       // 0..2 when the link is a wheel
    bool creep = false;   // lateral row compliant (creep law)
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();  // robot side, n from the surface to the robot
    Eigen::Vector3d t1 = Eigen::Vector3d::Zero(), t2 = Eigen::Vector3d::Zero();
    double target_n = 0.0, mu = 0.0;
  };
  struct Stop {
    btMultiBodyJointLimitConstraint* constraint = nullptr;
    int row = 0;         // 0: lower bound, 1: upper bound
    int dof = 0;         // index in qd
    double sign = 1.0;   // +1: the impulse raises the coordinate
    double target = 0.0;
  };
  struct Cached {
    const btCollisionObject* collider = nullptr;
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), impulse = Eigen::Vector3d::Zero();
  };

  void gather(btPersistentManifold** manifolds, int numManifolds, btMultiBodyConstraint** constraints,
              int numConstraints, const btContactSolverInfo& info);
  void merge_duplicates();
  void choose_directions(const btContactSolverInfo& info);
  void assemble(const btContactSolverInfo& info);
  void cholesky(const Eigen::MatrixXd& M);
  void velocity_change();
  void warm_start();
  void write_back();
  // A non-finite body state, and the step that skips the solve for it (no impulse, counted).
  bool body_state_is_finite() const;
  void skip_non_finite_step();

  WheelLateralModel lateral_;
  ContactSolver solver_;
  btMultiBody* body_ = nullptr;
  std::vector<int> wheel_links_;
  std::vector<int> creep_points_;  // per wheel, this step's creep points (choose_directions)
  ArticulatedBody art_;
  std::vector<int> manifold_order_;
  std::vector<Point> points_;
  std::vector<Stop> stops_;
  std::vector<btMultiBodyJointLimitConstraint*> limits_;  // every stop constraint seen this step
  std::vector<btMultiBodyJointLimitConstraint*> finalized_;  // ... and every one ever seen
  std::vector<Cached> cache_;
  std::vector<std::array<double, 2>> stop_cache_;  // per limits_ entry, per row
  std::vector<btMultiBodyJointLimitConstraint*> stop_cache_keys_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_;  // rows' Jacobians (m x n)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> L_;  // Cholesky factor of M (lower), by rows
  Eigen::MatrixXd Y_;  // L^-1 J^T (n x m)
  Eigen::VectorXd compliance_, lambda_, dv_, u_;
  ContactRows rows_;
  ContactSolveStats stats_;
};

}  // namespace inpipe::physics
