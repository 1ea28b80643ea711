#include "wheel_creep_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletDynamics/ConstraintSolver/btContactSolverInfo.h>

static_assert(sizeof(btScalar) == sizeof(double),
              "inpipe needs double-precision Bullet (pkg-config bullet-float64)");

namespace inpipe::physics {

namespace {

// A contact normal closer than this to the axle (|axle x n| below it, ~11.5 deg) has no rolling
// direction: the wheel's side face is touching. Such contacts keep Bullet's Coulomb rows.
constexpr double kMinSinAxleNormal = 0.2;

}  // namespace

btScalar WheelCreepSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                        btPersistentManifold** manifoldPtr, int numManifolds,
                                                        btTypedConstraint** constraints, int numConstraints,
                                                        const btContactSolverInfo& infoGlobal,
                                                        btIDebugDraw* debugDrawer) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints, infoGlobal, debugDrawer);
  apply_creep(infoGlobal);
  return r;
}

void WheelCreepSolver::check_solver_info(const btContactSolverInfo& info) const {
  if (!body_) throw std::logic_error("WheelCreepSolver: no multibody attached");
  if (!(info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) || (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION))
    throw std::logic_error("WheelCreepSolver needs two friction directions solved as a cone");
  if (info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING)
    throw std::logic_error("WheelCreepSolver assumes friction rows start from zero impulse");
  if (info.m_sor != 1.0) throw std::logic_error("WheelCreepSolver assumes m_sor = 1");
  if (m_multiBodyFrictionContactConstraints.size() % 2 != 0)
    throw std::logic_error("WheelCreepSolver: friction rows are not in pairs");
}

int WheelCreepSolver::wheel_of(const btMultiBodySolverConstraint& c, bool& on_a) const {
  for (int w = 0; w < static_cast<int>(wheel_links_.size()); ++w) {
    if (c.m_multiBodyA == body_ && c.m_linkA == wheel_links_[w] && !c.m_multiBodyB) {
      on_a = true;
      return w;
    }
    if (c.m_multiBodyB == body_ && c.m_linkB == wheel_links_[w] && !c.m_multiBodyA) {
      on_a = false;
      return w;
    }
  }
  return -1;
}

bool WheelCreepSolver::other_is_static(const btMultiBodySolverConstraint& c, bool on_a) const {
  const int id = on_a ? c.m_solverBodyIdB : c.m_solverBodyIdA;
  return id >= 0 && id < m_tmpSolverBodyPool.size() && m_tmpSolverBodyPool[id].m_originalBody == nullptr;
}

bool WheelCreepSolver::rolling_direction(const btMultiBodySolverConstraint& c, int w, btVector3& roll) const {
  const btManifoldPoint& cp = *static_cast<const btManifoldPoint*>(c.m_originalContactPoint);
  const btVector3 axle = body_->getLink(wheel_links_[w]).m_cachedWorldTransform.getBasis().getColumn(2);
  roll = axle.cross(cp.m_normalWorldOnB);
  if (roll.length() < kMinSinAxleNormal) return false;
  roll.normalize();
  return true;
}

int WheelCreepSolver::creep_wheel(const btMultiBodySolverConstraint& c, bool& on_a, btVector3& roll) const {
  const int w = wheel_of(c, on_a);
  if (w < 0 || !other_is_static(c, on_a) || !rolling_direction(c, w, roll)) return -1;
  return w;
}

std::vector<int> WheelCreepSolver::creep_points_per_wheel() const {
  const auto& rows = m_multiBodyFrictionContactConstraints;
  std::vector<int> points(wheel_links_.size(), 0);
  for (int j = 0; j + 1 < rows.size(); j += 2) {
    if (rows[j].m_frictionIndex != rows[j + 1].m_frictionIndex ||
        rows[j].m_originalContactPoint != rows[j + 1].m_originalContactPoint)
      throw std::logic_error("WheelCreepSolver: friction rows of one contact are not adjacent");
    bool on_a = true;
    btVector3 roll;
    const int w = creep_wheel(rows[j], on_a, roll);
    if (w >= 0) ++points[w];
  }
  return points;
}

void WheelCreepSolver::rotate_pair(btMultiBodySolverConstraint& ra, btMultiBodySolverConstraint& rb, double c,
                                   double s, int ja, int jb, int ndof) {
  // a' = c a + s b (rolling), b' = -s a + c b (lateral).
  const auto rotate_vec = [&](btVector3& a, btVector3& b) {
    const btVector3 a0 = a, b0 = b;
    a = c * a0 + s * b0;
    b = -s * a0 + c * b0;
  };
  const auto rotate_arr = [&](btAlignedObjectArray<btScalar>& arr) {
    for (int i = 0; i < ndof; ++i) {
      const btScalar a0 = arr[ja + i], b0 = arr[jb + i];
      arr[ja + i] = c * a0 + s * b0;
      arr[jb + i] = -s * a0 + c * b0;
    }
  };
  rotate_vec(ra.m_contactNormal1, rb.m_contactNormal1);
  rotate_vec(ra.m_contactNormal2, rb.m_contactNormal2);
  rotate_vec(ra.m_relpos1CrossNormal, rb.m_relpos1CrossNormal);
  rotate_vec(ra.m_relpos2CrossNormal, rb.m_relpos2CrossNormal);
  rotate_vec(ra.m_angularComponentA, rb.m_angularComponentA);
  rotate_vec(ra.m_angularComponentB, rb.m_angularComponentB);
  rotate_arr(m_data.m_jacobians);
  rotate_arr(m_data.m_deltaVelocitiesUnitImpulse);
}

double WheelCreepSolver::row_inverse_mass(int jac, int ndof) const {
  double sum = 0.0;
  for (int i = 0; i < ndof; ++i) sum += m_data.m_jacobians[jac + i] * m_data.m_deltaVelocitiesUnitImpulse[jac + i];
  return sum;
}

double WheelCreepSolver::row_velocity(int jac, int ndof) const {
  const btScalar* v = body_->getVelocityVector();
  double sum = 0.0;
  for (int i = 0; i < ndof; ++i) sum += v[i] * m_data.m_jacobians[jac + i];
  return sum;
}

void WheelCreepSolver::apply_creep(const btContactSolverInfo& info) {
  check_solver_info(info);
  // Contact points per wheel that get the creep row this step (the damping is the wheel's, shared
  // by its points).
  const std::vector<int> points = creep_points_per_wheel();
  if (std::all_of(points.begin(), points.end(), [](int n) { return n == 0; })) return;

  // Wheel centre velocities (the wheel link's frame origin is its centre of mass, the axle centre).
  const int links = body_->getNumLinks();
  btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(links + 1);
  vel.resize(links + 1);
  body_->compTreeLinkVelocities(&omega[0], &vel[0]);

  const int ndof = body_->getNumDofs() + 6;
  const double dt = info.m_timeStep;
  const double cfm_raw = info.m_frictionCFM / dt;

  auto& rows = m_multiBodyFrictionContactConstraints;
  for (int j = 0; j + 1 < rows.size(); j += 2) {
    btMultiBodySolverConstraint& ra = rows[j];
    btMultiBodySolverConstraint& rb = rows[j + 1];
    bool on_a = true;
    btVector3 roll;
    const int w = creep_wheel(ra, on_a, roll);
    if (w < 0) continue;
    btManifoldPoint& cp = *static_cast<btManifoldPoint*>(ra.m_originalContactPoint);
    const int link = wheel_links_[w];
    const double c = roll.dot(ra.m_contactNormal1), s = roll.dot(rb.m_contactNormal1);
    const int ja = on_a ? ra.m_jacAindex : ra.m_jacBindex;
    const int jb = on_a ? rb.m_jacAindex : rb.m_jacBindex;
    rotate_pair(ra, rb, c, s, ja, jb, ndof);

    // Rolling row: Bullet's rigid friction row for the new direction.
    {
      const double d = row_inverse_mass(ja, ndof) + cfm_raw;
      ra.m_jacDiagABInv = d > SIMD_EPSILON ? 1.0 / d : 0.0;
      ra.m_rhs = -row_velocity(ja, ndof) * ra.m_jacDiagABInv;
      ra.m_rhsPenetration = 0.0;
      ra.m_cfm = cfm_raw * ra.m_jacDiagABInv;
    }
    // Lateral row: the creep damper.
    {
      const btVector3 vc = body_->localDirToWorld(link, vel[link + 1]);
      const double damping = creep_damping_N_s_per_m(model_, vc.dot(roll)) / points[w];
      const SoftRow soft = damper_row(row_inverse_mass(jb, ndof) + cfm_raw, row_velocity(jb, ndof), damping, dt);
      rb.m_jacDiagABInv = soft.jac_diag_inv;
      rb.m_rhs = soft.rhs;
      rb.m_rhsPenetration = 0.0;
      rb.m_cfm = soft.cfm;
    }
    cp.m_lateralFrictionDir1 = ra.m_contactNormal1;
    cp.m_lateralFrictionDir2 = rb.m_contactNormal1;
  }
}

}  // namespace inpipe::physics
