#include "inpipe/robot/mass_properties.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>  // determinant()

namespace inpipe::robot {
namespace {

void require_mass(double m, const char* fn) {
  if (!(std::isfinite(m) && m >= 0.0)) throw std::invalid_argument(std::string(fn) + ": mass_kg must be finite and >= 0");
}
void require_length(double x, const char* fn) {
  if (!(std::isfinite(x) && x > 0.0)) throw std::invalid_argument(std::string(fn) + ": dimensions must be finite and > 0");
}
Eigen::Matrix3d diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

}  // namespace

Eigen::Matrix3d solid_cylinder_inertia_kgm2(double m, double r, double L) {
  require_mass(m, "solid_cylinder_inertia_kgm2");
  require_length(r, "solid_cylinder_inertia_kgm2");
  require_length(L, "solid_cylinder_inertia_kgm2");
  const double t = m * (3.0 * r * r + L * L) / 12.0;
  return diag(0.5 * m * r * r, t, t);
}

Eigen::Matrix3d solid_box_inertia_kgm2(double m, double lx, double ly, double lz) {
  require_mass(m, "solid_box_inertia_kgm2");
  require_length(lx, "solid_box_inertia_kgm2");
  require_length(ly, "solid_box_inertia_kgm2");
  require_length(lz, "solid_box_inertia_kgm2");
  return diag(m * (ly * ly + lz * lz) / 12.0, m * (lx * lx + lz * lz) / 12.0, m * (lx * lx + ly * ly) / 12.0);
}

Eigen::Matrix3d solid_sphere_inertia_kgm2(double m, double r) {
  require_mass(m, "solid_sphere_inertia_kgm2");
  require_length(r, "solid_sphere_inertia_kgm2");
  const double i = 0.4 * m * r * r;
  return diag(i, i, i);
}

Eigen::Matrix3d solid_hemisphere_inertia_kgm2(double m, double r) {
  require_mass(m, "solid_hemisphere_inertia_kgm2");
  require_length(r, "solid_hemisphere_inertia_kgm2");
  const double t = (83.0 / 320.0) * m * r * r;
  return diag(0.4 * m * r * r, t, t);
}

double hemisphere_com_offset_m(double r) {
  require_length(r, "hemisphere_com_offset_m");
  return 3.0 * r / 8.0;
}

Eigen::Matrix3d thin_rod_inertia_kgm2(double m, double L) {
  require_mass(m, "thin_rod_inertia_kgm2");
  require_length(L, "thin_rod_inertia_kgm2");
  const double t = m * L * L / 12.0;
  return diag(0.0, t, t);
}

MassComponent make_component(double m, const Eigen::Matrix3d& I, const Eigen::Matrix3d& R, const Eigen::Vector3d& com) {
  MassComponent c;
  c.mass_kg = m;
  c.inertia_about_own_com_kgm2 = I;
  c.R = R;
  c.com_B = com;
  return c;
}

MassComponent solid_hemisphere_component(double m, double r, const Eigen::Matrix3d& R,
                                         const Eigen::Vector3d& flat_face_centre_B) {
  return make_component(m, solid_hemisphere_inertia_kgm2(m, r), R,
                        flat_face_centre_B + hemisphere_com_offset_m(r) * R.col(0));
}

MassProperties combine(const std::vector<MassComponent>& components) {
  if (components.empty()) throw std::invalid_argument("combine: no components");
  MassProperties out;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const MassComponent& c : components) {
    require_mass(c.mass_kg, "combine");
    if (!c.inertia_about_own_com_kgm2.allFinite() || !c.R.allFinite() || !c.com_B.allFinite())
      throw std::invalid_argument("combine: non-finite inertia, R or com_B");
    if ((c.R.transpose() * c.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 || c.R.determinant() < 0.0)
      throw std::invalid_argument("combine: R must be a proper rotation matrix");
    out.mass_kg += c.mass_kg;
    first_moment += c.mass_kg * c.com_B;
  }
  if (!(out.mass_kg > 0.0)) throw std::invalid_argument("combine: total mass must be > 0");
  out.com_B = first_moment / out.mass_kg;
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  for (const MassComponent& c : components) {
    const Eigen::Vector3d d = c.com_B - out.com_B;
    out.inertia_about_com_kgm2 += c.R * c.inertia_about_own_com_kgm2 * c.R.transpose() +
                                  c.mass_kg * (d.squaredNorm() * I3 - d * d.transpose());
  }
  // Symmetrize away rounding.
  out.inertia_about_com_kgm2 = 0.5 * (out.inertia_about_com_kgm2 + out.inertia_about_com_kgm2.transpose()).eval();
  return out;
}

}  // namespace inpipe::robot
