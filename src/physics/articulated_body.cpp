#include "articulated_body.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <BulletDynamics/Featherstone/btMultiBody.h>

static_assert(sizeof(btScalar) == sizeof(double),
              "inpipe needs double-precision Bullet (pkg-config bullet-float64)");

namespace inpipe::physics {

namespace {

Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}

}  // namespace

void ArticulatedBody::read(const btMultiBody& mb) {
  const int links = mb.getNumLinks();
  const int bodies = links + 1;
  ndof_ = mb.getNumDofs() + 6;
  fixed_base_ = mb.hasFixedBase();
  parent_.assign(bodies, -1);
  dof_.assign(bodies, -1);
  mass_.resize(bodies);
  com_.resize(bodies);
  axis_.assign(bodies, Eigen::Vector3d::Zero());
  pivot_.assign(bodies, Eigen::Vector3d::Zero());
  inertia_.resize(bodies);

  const Eigen::Matrix3d R_WB = eig(btMatrix3x3(mb.getWorldToBaseRot().inverse()));
  mass_[0] = mb.getBaseMass();
  com_[0] = eig(mb.getBasePos());
  inertia_[0] = R_WB * eig(mb.getBaseInertia()).asDiagonal() * R_WB.transpose();
  for (int i = 0; i < links; ++i) {
    const btMultibodyLink& l = mb.getLink(i);
    if (l.m_jointType != btMultibodyLink::eRevolute || l.m_dofCount != 1)
      throw std::logic_error("ArticulatedBody: only revolute joints are supported");
    const int k = i + 1;
    const Eigen::Matrix3d R = eig(l.m_cachedWorldTransform.getBasis());
    parent_[k] = l.m_parent + 1;
    dof_[k] = 6 + l.m_dofOffset;
    mass_[k] = l.m_mass;
    com_[k] = eig(l.m_cachedWorldTransform.getOrigin());
    axis_[k] = R * eig(l.m_axes[0].m_topVec);
    pivot_[k] = com_[k] - R * eig(l.m_dVector);
    inertia_[k] = R * eig(l.m_inertiaLocal).asDiagonal() * R.transpose();
  }
  assemble_mass_matrix();
}

void ArticulatedBody::assemble_mass_matrix() {
  // Body k moves with the base's six coordinates (floating base) and its ancestors' joints: its
  // Jacobian has at most 6 + depth nonzero columns, each a pair (v, w) of 3-vectors. Summed pair
  // by pair into the upper triangle, M(p, q) += m_k v_p . v_q + w_p . (I_k w_q), then mirrored.
  const int bodies = static_cast<int>(mass_.size());
  M_.setZero(ndof_, ndof_);
  constexpr int kMaxColumns = 6 + 16;
  // A base velocity column (v = e_a, w = 0) needs no dot products: v_p . v_q is the a-th component
  // of v_q and w_p . (I w_q) vanishes. The shortcut is exact: 1 x and the zero products add only
  // signed zeros, and M's entries (accumulated from +0) cannot tell them apart.
  std::array<int, kMaxColumns> index{}, linear{};  // linear: the axis a of a v_base column, else -1
  std::array<Eigen::Vector3d, kMaxColumns> v, w, Iw;
  for (int k = 0; k < bodies; ++k) {
    int n = 0;
    if (!fixed_base_) {
      const Eigen::Vector3d r = com_[k] - com_[0];
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
        index[n] = a, linear[n] = -1, w[n] = e, v[n] = e.cross(r), ++n;    // omega_base
        index[n] = 3 + a, linear[n] = a, w[n].setZero(), v[n] = e, ++n;    // v_base
      }
    }
    for (int j = k; j > 0; j = parent_[j]) {
      if (n == kMaxColumns) throw std::logic_error("ArticulatedBody: chain too deep");
      index[n] = dof_[j], linear[n] = -1, w[n] = axis_[j], v[n] = axis_[j].cross(com_[k] - pivot_[j]), ++n;
    }
    for (int p = 0; p < n; ++p)
      if (linear[p] < 0) Iw[p] = inertia_[k] * w[p];
    const double m = mass_[k];
    for (int p = 0; p < n; ++p)
      for (int q = p; q < n; ++q) {
        double& entry = M_(std::min(index[p], index[q]), std::max(index[p], index[q]));
        if (linear[p] >= 0 && linear[q] >= 0) {
          if (linear[p] == linear[q]) entry += m;
        } else if (linear[p] >= 0) {
          entry += m * v[q][linear[p]];
        } else if (linear[q] >= 0) {
          entry += m * v[p][linear[q]];
        } else {
          entry += m * v[p].dot(v[q]) + w[p].dot(Iw[q]);
        }
      }
  }
  for (int i = 0; i < ndof_; ++i)
    for (int j = 0; j < i; ++j) M_(i, j) = M_(j, i);
  if (fixed_base_) M_.topLeftCorner<6, 6>().setIdentity();
}

void ArticulatedBody::point_row(int link, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* row) const {
  for (int i = 0; i < ndof_; ++i) row[i] = 0.0;
  if (!fixed_base_) {
    const Eigen::Vector3d w = (p - com_[0]).cross(d);
    for (int i = 0; i < 3; ++i) {
      row[i] = w[i];
      row[3 + i] = d[i];
    }
  }
  for (int j = link + 1; j > 0; j = parent_[j]) row[dof_[j]] = axis_[j].cross(p - pivot_[j]).dot(d);
}

Eigen::Vector3d ArticulatedBody::com_velocity(int link, const double* qd) const {
  const int k = link + 1;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (!fixed_base_)
    v = Eigen::Vector3d(qd[3], qd[4], qd[5]) + Eigen::Vector3d(qd[0], qd[1], qd[2]).cross(com_[k] - com_[0]);
  for (int j = k; j > 0; j = parent_[j]) v += axis_[j].cross(com_[k] - pivot_[j]) * qd[dof_[j]];
  return v;
}

}  // namespace inpipe::physics
