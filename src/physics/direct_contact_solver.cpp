#include "direct_contact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/ConstraintSolver/btContactSolverInfo.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btVector3.h>

static_assert(sizeof(btScalar) == sizeof(double),
              "inpipe needs double-precision Bullet (pkg-config bullet-float64)");

namespace inpipe::physics {

namespace {

Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

// As in WheelCreepSolver: a normal closer than this to the axle (|axle x n| below it, ~11.5 deg)
// has no rolling direction (the wheel's side is touching).
constexpr double kMinSinAxleNormal = 0.2;
// Redundant rows are made determinate by this compliance, relative to W's largest diagonal.
constexpr double kRegularization = 1e-9;
// A previous step's contact warm-starts a new one of the same collider within this distance.
constexpr double kWarmStartRadius_m = 5e-3;
// Two points of one collider whose normals agree within ~0.5 deg are one contact on one plane (two
// coplanar triangles of a facet, or a manifold's cached point beside the fresh one) if the collider
// is a sphere (every contact of a sphere with a plane is the one point under its centre; a cached
// point is a material point that has rolled off it), or else if they lie within 2 mm of each other:
// only the deeper one makes rows. Their normal rows would be equal, a singular pair.
constexpr double kSameNormalCos = 0.99996;
constexpr double kSamePointDistance_m = 2e-3;

// Bullet's restitution (btSequentialImpulseConstraintSolver::restitutionCurve): none below the
// threshold speed, else restitution x the approach speed.
double restitution_velocity(double approach_velocity, double restitution, double threshold) {
  if (std::abs(approach_velocity) < threshold) return 0.0;
  return std::max(0.0, -restitution * approach_velocity);
}

}  // namespace

DirectContactSolver::DirectContactSolver(const WheelLateralModel& lateral, const ContactSolveSettings& settings)
    : lateral_(lateral), solver_(settings) {}

void DirectContactSolver::gather(btPersistentManifold** manifolds, int numManifolds,
                                 btMultiBodyConstraint** constraints, int numConstraints,
                                 const btContactSolverInfo& info) {
  points_.clear();
  stops_.clear();
  limits_.clear();
  // The manifolds in a canonical order, by the world indices of their two objects: the island
  // hands them over in the broadphase's pair order, which depends on the broadphase's history
  // (when static boxes move to its fixed set, how pairs are cleaned up), and the rows' order
  // decides the last bits of the solve.
  manifold_order_.resize(static_cast<std::size_t>(numManifolds));
  for (int k = 0; k < numManifolds; ++k) manifold_order_[static_cast<std::size_t>(k)] = k;
  const auto key = [&](int k) {
    const int i0 = manifolds[k]->getBody0()->getWorldArrayIndex(), i1 = manifolds[k]->getBody1()->getWorldArrayIndex();
    return std::make_pair(std::min(i0, i1), std::max(i0, i1));
  };
  std::stable_sort(manifold_order_.begin(), manifold_order_.end(), [&](int x, int y) { return key(x) < key(y); });
  for (const int k : manifold_order_) {
    btPersistentManifold* manifold = manifolds[k];
    const btMultiBodyLinkCollider* a = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const btMultiBodyLinkCollider* b = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    const bool robot_is_a = a && a->m_multiBody == body_;
    const bool robot_is_b = b && b->m_multiBody == body_;
    if (robot_is_a == robot_is_b)
      throw std::logic_error("DirectContactSolver: a manifold is not between the robot and a static object");
    const btCollisionObject* other = robot_is_a ? manifold->getBody1() : manifold->getBody0();
    if (!other->isStaticOrKinematicObject() || btMultiBodyLinkCollider::upcast(other))
      throw std::logic_error("DirectContactSolver: the robot touches a body that is not static");
    const btMultiBodyLinkCollider* robot = robot_is_a ? a : b;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      btManifoldPoint& cp = manifold->getContactPoint(j);
      if (cp.getDistance() > manifold->getContactProcessingThreshold()) {
        cp.m_appliedImpulse = 0.0;
        cp.m_appliedImpulseLateral1 = 0.0;
        cp.m_appliedImpulseLateral2 = 0.0;
        cp.m_prevRHS = 0.0;
        continue;
      }
      Point pt;
      pt.cp = &cp;
      pt.collider = robot;
      pt.robot_is_a = robot_is_a;
      pt.link = robot->m_link;
      for (std::size_t w = 0; w < wheel_links_.size(); ++w)
        if (pt.link == wheel_links_[w]) pt.wheel = static_cast<int>(w);
      pt.p = eig(robot_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB());
      pt.n = (robot_is_a ? 1.0 : -1.0) * eig(cp.m_normalWorldOnB);
      pt.mu = cp.m_combinedFriction;
      // Bullet's normal-row target (btMultiBodyConstraintSolver::setupMultiBodyContactConstraint).
      const double d = cp.getDistance() + info.m_linearSlop;
      pt.target_n = d > 0.0 ? -d / info.m_timeStep : -info.m_erp2 * d / info.m_timeStep;
      // Surface tag: the creep law applies on the pipe wall only.
      pt.creep = pt.wheel >= 0 && other->getUserIndex() == kSurfacePipeWall;
      points_.push_back(pt);
    }
  }
  merge_duplicates();
  for (int k = 0; k < numConstraints; ++k) {
    btMultiBodyConstraint* c = constraints[k];
    auto* limit = c->getConstraintType() == MULTIBODY_CONSTRAINT_LIMIT
                      ? static_cast<btMultiBodyJointLimitConstraint*>(c) : nullptr;
    if (!limit || limit->getMultiBodyA() != body_)
      throw std::logic_error("DirectContactSolver: only the robot's joint limits are supported");
    // Bullet sizes a limit's storage (its applied impulses among it) when it first makes its rows,
    // which this solver never asks it to do.
    if (std::find(finalized_.begin(), finalized_.end(), limit) == finalized_.end()) {
      limit->finalizeMultiDof();
      finalized_.push_back(limit);
    }
    limits_.push_back(limit);
    const int link = limit->getLinkA();
    const double q = body_->getJointPos(link);
    // Bullet's rule (btMultiBodyJointLimitConstraint::createConstraintRows): a row for a bound the
    // coordinate has reached; the penetration is corrected with erp above the split threshold.
    const double penetration[2] = {q - limit->getLowerBound(), limit->getUpperBound() - q};
    for (int row = 0; row < 2; ++row) {
      if (penetration[row] > 0.0) continue;
      Stop s;
      s.constraint = limit;
      s.row = row;
      s.dof = 6 + body_->getLink(link).m_dofOffset;
      s.sign = row == 0 ? 1.0 : -1.0;
      const bool combined = !info.m_splitImpulse || penetration[row] > info.m_splitImpulsePenetrationThreshold;
      s.target = combined ? -penetration[row] * info.m_erp / info.m_timeStep : 0.0;
      stops_.push_back(s);
    }
  }
}

void DirectContactSolver::merge_duplicates() {
  std::vector<bool> drop(points_.size(), false);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    for (std::size_t j = 0; j < points_.size(); ++j) {
      if (i == j || drop[j] || points_[i].collider != points_[j].collider) continue;
      if (points_[i].n.dot(points_[j].n) < kSameNormalCos) continue;
      const bool sphere = points_[i].collider->getCollisionShape()->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
      if (!sphere && (points_[i].p - points_[j].p).norm() > kSamePointDistance_m) continue;
      // The deeper point stays (the earlier one on a tie).
      const double di = points_[i].cp->getDistance(), dj = points_[j].cp->getDistance();
      if (di > dj || (di == dj && i > j)) {
        drop[i] = true;
        break;
      }
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (drop[i]) {
      btManifoldPoint& cp = *points_[i].cp;
      cp.m_appliedImpulse = cp.m_appliedImpulseLateral1 = cp.m_appliedImpulseLateral2 = cp.m_prevRHS = 0.0;
      continue;
    }
    points_[kept++] = points_[i];
  }
  points_.resize(kept);
}

void DirectContactSolver::choose_directions(const btContactSolverInfo& info) {
  std::fill(creep_points_.begin(), creep_points_.end(), 0);
  for (Point& pt : points_) {
    bool rolling = false;
    if (pt.wheel >= 0) {
      const Eigen::Vector3d roll = art_.axis_W(pt.link).cross(pt.n);
      if (roll.norm() >= kMinSinAxleNormal) {
        pt.t1 = roll.normalized();
        pt.t2 = pt.n.cross(pt.t1);
        rolling = true;
      }
    }
    if (!rolling) {
      btVector3 t1, t2;
      btPlaneSpace1(bt(pt.n), t1, t2);
      pt.t1 = eig(t1).normalized();
      pt.t2 = eig(t2).normalized();
    }
    // The creep law needs a rolling direction and the pipe wall.
    pt.creep = pt.creep && rolling && lateral_.kind == WheelLateral::creep;
    if (pt.creep) ++creep_points_[pt.wheel];
  }
  // Creep compliance of each lateral row: 1 / (c dt), the wheel's damping c shared by its points.
  compliance_.setZero(3 * static_cast<int>(points_.size()) + static_cast<int>(stops_.size()));
  const double* qd = body_->getVelocityVector();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Point& pt = points_[k];
    const double cfm_friction = info.m_frictionCFM / info.m_timeStep;
    compliance_[3 * k] = info.m_globalCfm / info.m_timeStep;
    compliance_[3 * k + 1] = cfm_friction;
    compliance_[3 * k + 2] = cfm_friction;
    if (!pt.creep) continue;
    const double travel_mps = art_.com_velocity(pt.link, qd).dot(pt.t1);
    const double damping = creep_damping_N_s_per_m(lateral_, travel_mps) / creep_points_[pt.wheel];
    compliance_[3 * k + 2] += 1.0 / (damping * info.m_timeStep);
  }
  for (std::size_t s = 0; s < stops_.size(); ++s)
    compliance_[3 * points_.size() + s] = info.m_globalCfm / info.m_timeStep;
}

void DirectContactSolver::assemble(const btContactSolverInfo& info) {
  const int n = art_.dofs();
  const int np = static_cast<int>(points_.size());
  const int m = 3 * np + static_cast<int>(stops_.size());
  J_.setZero(m, n);
  rows_.b.resize(m);
  rows_.unilateral.clear();
  rows_.contacts.clear();
  const double* qd = body_->getVelocityVector();
  const Eigen::Map<const Eigen::VectorXd> v(qd, n);
  for (int k = 0; k < np; ++k) {
    const Point& pt = points_[k];
    art_.point_row(pt.link, pt.p, pt.n, J_.row(3 * k).data());
    art_.point_row(pt.link, pt.p, pt.t1, J_.row(3 * k + 1).data());
    art_.point_row(pt.link, pt.p, pt.t2, J_.row(3 * k + 2).data());
    rows_.contacts.push_back({3 * k, 3 * k + 1, pt.mu});
  }
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    const int row = 3 * np + static_cast<int>(s);
    J_(row, stops_[s].dof) = stops_[s].sign;
    rows_.unilateral.push_back(row);
  }
  // Velocities before the impulses and the targets.
  u_.resize(m);
  for (int r = 0; r < m; ++r) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += J_(r, i) * v[i];
    u_[r] = sum;
  }
  const Eigen::VectorXd& u = u_;
  for (int k = 0; k < np; ++k) {
    const Point& pt = points_[k];
    const double restitution =
        restitution_velocity(u[3 * k], pt.cp->m_combinedRestitution, info.m_restitutionVelocityThreshold);
    rows_.b[3 * k] = u[3 * k] - (pt.target_n + restitution);
    rows_.b[3 * k + 1] = u[3 * k + 1];
    rows_.b[3 * k + 2] = u[3 * k + 2];
  }
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    const int row = 3 * np + static_cast<int>(s);
    rows_.b[row] = u[row] - stops_[s].target;
  }
  // W = J M^-1 J^T + C + eps I, from the Cholesky factor M = L L^T: Y = L^-1 J^T, W = Y^T Y.
  // Plain loops: the matrices are too small for Eigen's blocked kernels to pay for their set-up.
  cholesky(art_.mass_matrix());
  // Y = L^-1 J^T by forward substitution, two columns per pass over L (each sum over k in order).
  Y_.resize(n, m);
  int r = 0;
  for (; r + 1 < m; r += 2) {
    double* y0 = Y_.col(r).data();
    double* y1 = Y_.col(r + 1).data();
    for (int i = 0; i < n; ++i) {
      const double* l = L_.row(i).data();
      double sum0 = J_(r, i), sum1 = J_(r + 1, i);
      for (int k = 0; k < i; ++k) {
        sum0 -= l[k] * y0[k];
        sum1 -= l[k] * y1[k];
      }
      y0[i] = sum0 / l[i];
      y1[i] = sum1 / l[i];
    }
  }
  if (r < m) {
    double* y = Y_.col(r).data();
    for (int i = 0; i < n; ++i) {
      double sum = J_(r, i);
      for (int k = 0; k < i; ++k) sum -= L_(i, k) * y[k];
      y[i] = sum / L_(i, i);
    }
  }
  // Two entries of a row of W per pass over Y's column r (each sum still over i in order).
  rows_.W.resize(m, m);
  for (int r = 0; r < m; ++r) {
    const double* a = Y_.col(r).data();
    int c = r;
    for (; c + 1 < m; c += 2) {
      const double* b0 = Y_.col(c).data();
      const double* b1 = Y_.col(c + 1).data();
      double sum0 = 0.0, sum1 = 0.0;
      for (int i = 0; i < n; ++i) {
        sum0 += a[i] * b0[i];
        sum1 += a[i] * b1[i];
      }
      rows_.W(r, c) = rows_.W(c, r) = sum0;
      rows_.W(r, c + 1) = rows_.W(c + 1, r) = sum1;
    }
    if (c < m) {
      const double* b = Y_.col(c).data();
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += a[i] * b[i];
      rows_.W(r, c) = rows_.W(c, r) = sum;
    }
  }
  rows_.W.diagonal() += compliance_;
  const double eps = m > 0 ? kRegularization * rows_.W.diagonal().maxCoeff() : 0.0;
  rows_.W.diagonal().array() += eps;
}

void DirectContactSolver::cholesky(const Eigen::MatrixXd& M) {
  const int n = static_cast<int>(M.rows());
  L_.setZero(n, n);
  for (int j = 0; j < n; ++j) {
    double d = M(j, j);
    for (int k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
    if (!(d > 0.0)) throw std::logic_error("DirectContactSolver: mass matrix not positive definite");
    L_(j, j) = std::sqrt(d);
    // Two rows per pass over row j of L (each sum over k in order).
    const double* lj = L_.row(j).data();
    int i = j + 1;
    for (; i + 1 < n; i += 2) {
      const double* li0 = L_.row(i).data();
      const double* li1 = L_.row(i + 1).data();
      double sum0 = M(i, j), sum1 = M(i + 1, j);
      for (int k = 0; k < j; ++k) {
        sum0 -= li0[k] * lj[k];
        sum1 -= li1[k] * lj[k];
      }
      L_(i, j) = sum0 / lj[j];
      L_(i + 1, j) = sum1 / lj[j];
    }
    if (i < n) {
      double sum = M(i, j);
      for (int k = 0; k < j; ++k) sum -= L_(i, k) * lj[k];
      L_(i, j) = sum / lj[j];
    }
  }
}

// dv = M^-1 J^T lambda = L^-T (Y lambda).
void DirectContactSolver::velocity_change() {
  const int n = static_cast<int>(Y_.rows()), m = static_cast<int>(Y_.cols());
  dv_.setZero(n);
  for (int r = 0; r < m; ++r) {
    const double l = lambda_[r];
    if (l == 0.0) continue;
    const double* y = Y_.col(r).data();
    for (int i = 0; i < n; ++i) dv_[i] += y[i] * l;
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = dv_[i];
    for (int k = i + 1; k < n; ++k) sum -= L_(k, i) * dv_[k];
    dv_[i] = sum / L_(i, i);
  }
}

void DirectContactSolver::warm_start() {
  const int np = static_cast<int>(points_.size());
  lambda_.setZero(3 * np + static_cast<int>(stops_.size()));
  for (int k = 0; k < np; ++k) {
    const Point& pt = points_[k];
    const Cached* best = nullptr;
    double best_d = kWarmStartRadius_m;
    for (const Cached& c : cache_) {
      if (c.collider != pt.collider) continue;
      const double d = (c.p - pt.p).norm();
      if (d < best_d) {
        best_d = d;
        best = &c;
      }
    }
    if (!best) continue;
    lambda_[3 * k] = std::max(0.0, best->impulse.dot(pt.n));
    lambda_[3 * k + 1] = best->impulse.dot(pt.t1);
    lambda_[3 * k + 2] = best->impulse.dot(pt.t2);
  }
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    for (std::size_t j = 0; j < stop_cache_keys_.size(); ++j)
      if (stop_cache_keys_[j] == stops_[s].constraint) lambda_[3 * np + s] = stop_cache_[j][stops_[s].row];
  }
}

void DirectContactSolver::write_back() {
  const int np = static_cast<int>(points_.size());
  cache_.clear();
  for (int k = 0; k < np; ++k) {
    const Point& pt = points_[k];
    btManifoldPoint& cp = *pt.cp;
    const double ln = lambda_[3 * k], l1 = lambda_[3 * k + 1], l2 = lambda_[3 * k + 2];
    // Bullet's convention: +impulse along the directions on body A, minus on body B.
    const double sign = pt.robot_is_a ? 1.0 : -1.0;
    cp.m_appliedImpulse = ln;
    cp.m_lateralFrictionDir1 = bt(sign * pt.t1);
    cp.m_lateralFrictionDir2 = bt(sign * pt.t2);
    cp.m_appliedImpulseLateral1 = l1;
    cp.m_appliedImpulseLateral2 = l2;
    cp.m_prevRHS = 0.0;
    cache_.push_back({pt.collider, pt.p, ln * pt.n + l1 * pt.t1 + l2 * pt.t2});
  }
  stop_cache_keys_ = limits_;
  stop_cache_.assign(limits_.size(), {0.0, 0.0});
  for (btMultiBodyJointLimitConstraint* l : limits_)
    for (int row = 0; row < l->getNumRows(); ++row) l->internalSetAppliedImpulse(row, 0.0);
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    const double l = lambda_[3 * np + s];
    stops_[s].constraint->internalSetAppliedImpulse(stops_[s].row, l);
    for (std::size_t j = 0; j < limits_.size(); ++j)
      if (limits_[j] == stops_[s].constraint) stop_cache_[j][stops_[s].row] = l;
  }
}

bool DirectContactSolver::body_state_is_finite() const {
  const int n = 6 + body_->getNumDofs();
  const double* qd = body_->getVelocityVector();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(qd[i])) return false;
  const btVector3& p = body_->getBasePos();
  const btQuaternion& r = body_->getWorldToBaseRot();
  if (!std::isfinite(p.x() + p.y() + p.z()) || !std::isfinite(r.x() + r.y() + r.z() + r.w())) return false;
  for (int i = 0; i < body_->getNumLinks(); ++i)
    if (!std::isfinite(body_->getJointPos(i))) return false;
  return true;
}

void DirectContactSolver::skip_non_finite_step() {
  lambda_.setZero(3 * static_cast<int>(points_.size()) + static_cast<int>(stops_.size()));
  write_back();
  stats_.iterations = stats_.gauss_seidel_sweeps = 0;
  stats_.residual_Ns = std::numeric_limits<double>::quiet_NaN();
  stats_.converged = false;
  ++stats_.steps_not_converged;
  ++stats_.steps_non_finite;
}

void DirectContactSolver::solveMultiBodyGroup(btCollisionObject** /*bodies*/, int /*numBodies*/,
                                              btPersistentManifold** manifolds, int numManifolds,
                                              btTypedConstraint** /*constraints*/, int numConstraints,
                                              btMultiBodyConstraint** multiBodyConstraints,
                                              int numMultiBodyConstraints, const btContactSolverInfo& info,
                                              btIDebugDraw* /*debugDrawer*/, btDispatcher* /*dispatcher*/) {
  if (!body_) throw std::logic_error("DirectContactSolver: no multibody attached");
  if (numConstraints != 0) throw std::logic_error("DirectContactSolver: rigid-body constraints are not supported");
  gather(manifolds, numManifolds, multiBodyConstraints, numMultiBodyConstraints, info);
  ++stats_.steps;
  stats_.contact_rows = 3 * static_cast<int>(points_.size());
  stats_.stop_rows = static_cast<int>(stops_.size());
  stats_.max_rows = std::max(stats_.max_rows, stats_.contact_rows + stats_.stop_rows);
  stats_.total_rows += stats_.contact_rows + stats_.stop_rows;
  if (points_.empty() && stops_.empty()) {
    write_back();
    stats_.iterations = stats_.gauss_seidel_sweeps = 0;
    stats_.residual_Ns = 0.0;
    stats_.converged = true;
    return;
  }
  // A non-finite state (an explosion, a NaN force) has no contact problem to solve: no impulse is
  // applied and the step is counted non-finite, so state_is_finite() is false and the run's monitor
  // reports a physics fault (the factorization and the row scales would otherwise throw).
  if (!body_state_is_finite()) {
    skip_non_finite_step();
    return;
  }
  art_.read(*body_);
  choose_directions(info);
  assemble(info);
  if (!rows_.W.allFinite() || !rows_.b.allFinite()) {
    skip_non_finite_step();
    return;
  }
  warm_start();
  const ContactSolveResult r = solver_.solve(rows_, lambda_);
  stats_.iterations = r.iterations;
  stats_.gauss_seidel_sweeps = r.gauss_seidel_sweeps;
  stats_.residual_Ns = r.residual_Ns;
  stats_.converged = r.converged;
  stats_.total_iterations += r.iterations;
  stats_.max_iterations = std::max(stats_.max_iterations, r.iterations);
  // A non-finite residual (or impulse) is counted apart: std::max would drop a NaN.
  if (std::isfinite(r.residual_Ns) && lambda_.allFinite())
    stats_.max_residual_Ns = std::max(stats_.max_residual_Ns, r.residual_Ns);
  else
    ++stats_.steps_non_finite;
  if (!r.converged) ++stats_.steps_not_converged;
  // The velocity change, applied where Bullet's solver applies its own (processed after the solve).
  velocity_change();
  body_->applyDeltaVeeMultiDof2(dv_.data(), 1.0);
  write_back();
}

}  // namespace inpipe::physics
