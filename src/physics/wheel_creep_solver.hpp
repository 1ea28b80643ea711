#pragma once
// Internal to the physics module (includes Bullet): Bullet's multibody solver with the lateral
// creep law of physics/wheel_lateral.hpp on the wheel contacts.
//
// How it works. Bullet 3.24's btMultiBodyConstraintSolver builds, for every contact point, one
// normal row and two friction rows along arbitrary orthonormal tangents t1, t2 (btPlaneSpace1 of the
// normal; it overwrites any directions set in a contact callback), and solves the two friction rows
// together against the cone |lambda| <= mu lambda_N (resolveConeFrictionConstraintRows). After the
// base class has set the rows up, and before any iteration, this solver takes every pair of friction
// rows of a wheel link against a static object and
//   1. rotates the pair in the tangent plane to (rolling direction, lateral direction): the rolling
//      direction is axle x normal (the axle is the wheel link's local z, its joint axis, which its
//      spin leaves unchanged). Jacobians, unit-impulse velocity changes, directions and lever arms
//      are linear in the direction, so the rotated rows are exact rows for the new directions; their
//      diagonal and rhs are recomputed from them;
//   2. leaves the rolling row as Bullet's rigid Coulomb row (same formula Bullet uses);
//   3. turns the lateral row into the implicit damper of physics::damper_row with
//      c = C_alpha / max(|v_x|, v_min), split evenly over the wheel's contact points this step.
// The cone still bounds both rows together. The manifold point's lateral directions are set to the
// rotated ones, so the reported friction impulses (m_appliedImpulseLateral1/2) pair with the right
// vectors. Contacts whose normal is within ~11 deg of the axle (a wheel's side against an
// obstacle face) keep Coulomb rows: there is no rolling direction to speak of.
#include <array>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include "inpipe/physics/wheel_lateral.hpp"

namespace inpipe::physics {

class WheelCreepSolver : public btMultiBodyConstraintSolver {
 public:
  explicit WheelCreepSolver(const WheelLateralModel& model) : model_(model) {}
  // The multibody and the link indices of its wheels (whose local z is the axle).
  void attach(btMultiBody* body, const std::vector<int>& wheel_links) {
    body_ = body;
    wheel_links_ = wheel_links;
  }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifoldPtr,
                                        int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& infoGlobal, btIDebugDraw* debugDrawer) override;

 private:
  // Rewrites the wheel contacts' friction rows (steps 1-3 above); called once the base class has
  // set the rows up.
  void apply_creep(const btContactSolverInfo& info);
  // Throws std::logic_error unless the solver settings are the ones the rewrite assumes.
  void check_solver_info(const btContactSolverInfo& info) const;
  // The wheel (0..2) a friction row belongs to, with on_a = the wheel is its body A; -1 for none.
  int wheel_of(const btMultiBodySolverConstraint& c, bool& on_a) const;
  // Whether the row's other body is static (the wall, an obstacle).
  bool other_is_static(const btMultiBodySolverConstraint& c, bool on_a) const;
  // The unit rolling direction (axle x normal) of wheel w's contact; false when the normal is too
  // close to the axle.
  bool rolling_direction(const btMultiBodySolverConstraint& c, int w, btVector3& roll) const;
  // The wheel whose row pair gets the creep law (a wheel against a static object with a rolling
  // direction), with on_a and roll; -1 for a row left as Bullet made it.
  int creep_wheel(const btMultiBodySolverConstraint& c, bool& on_a, btVector3& roll) const;
  // How many contact points of each wheel get the creep law this step.
  std::vector<int> creep_points_per_wheel() const;
  // Rotates a friction row pair by (c, s) in the tangent plane: directions, lever arms, angular
  // components, and the Jacobians and unit-impulse responses at offsets ja, jb (ndof entries).
  void rotate_pair(btMultiBodySolverConstraint& ra, btMultiBodySolverConstraint& rb, double c, double s, int ja,
                   int jb, int ndof);
  // J M^-1 J^T and J v of the multibody row with its Jacobian at offset jac.
  double row_inverse_mass(int jac, int ndof) const;
  double row_velocity(int jac, int ndof) const;

  WheelLateralModel model_;
  btMultiBody* body_ = nullptr;
  std::vector<int> wheel_links_;
};

}  // namespace inpipe::physics
