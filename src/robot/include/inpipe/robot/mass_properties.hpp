#pragma once
// Composite mass properties of the robot: paper Section IV-A, eq. (13)-(15).
//
// Eq. (14) sums each component's inertia rotated into body axes plus a parallel-axis term. The
// paper's eq. (15) prints that term as m (d^2 1 + d d^T); the parallel-axis (Huygens-Steiner)
// theorem has a MINUS sign: m (d.d 1 - d d^T). (With the plus sign a point mass on the x axis would
// get an x-axis moment of inertia 2 m d^2 instead of 0.) combine() uses the minus sign; the unit
// tests check it against a brute-force point-mass sum.
//
// Conventions: R maps principal (component) axes to body axes, v_B = R v_P, so the component's
// inertia in body axes is R I_P R^T (the paper's R_i^T I_Gi R_i with its R the inverse rotation).
// Units: SI (kg, m, kg m^2).
#include <vector>

#include <Eigen/Core>

namespace inpipe::robot {

struct MassComponent {
  double mass_kg = 0.0;
  Eigen::Matrix3d inertia_about_own_com_kgm2 = Eigen::Matrix3d::Zero();  // in its principal axes
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();                       // principal axes -> body axes
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();                       // its CoM in body axes
};

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_com_kgm2 = Eigen::Matrix3d::Zero();  // body axes, about com_B
};

// Principal inertias about the shape's own CoM [kg m^2] (throw std::invalid_argument for
// mass < 0 or non-positive / non-finite dimensions):
// solid cylinder, axis along x: Ixx = m r^2/2, Iyy = Izz = m (3 r^2 + L^2)/12.
Eigen::Matrix3d solid_cylinder_inertia_kgm2(double mass_kg, double radius_m, double length_m);
// solid box with full side lengths along x, y, z: Ixx = m (ly^2 + lz^2)/12, ...
Eigen::Matrix3d solid_box_inertia_kgm2(double mass_kg, double lx_m, double ly_m, double lz_m);
// solid sphere: 2/5 m r^2 about every axis.
Eigen::Matrix3d solid_sphere_inertia_kgm2(double mass_kg, double radius_m);
// solid hemisphere, symmetry axis along x, about ITS OWN CoM (which lies 3r/8 from the flat face):
// Ixx = 2/5 m r^2, Iyy = Izz = (2/5 - 9/64) m r^2 = 83/320 m r^2.
Eigen::Matrix3d solid_hemisphere_inertia_kgm2(double mass_kg, double radius_m);
// Distance of a solid hemisphere's CoM from its flat face: 3r/8 [m].
double hemisphere_com_offset_m(double radius_m);
// thin rod along x: Ixx = 0, Iyy = Izz = m L^2/12.
Eigen::Matrix3d thin_rod_inertia_kgm2(double mass_kg, double length_m);

// A component from its principal inertia, orientation and CoM (just fills the struct).
MassComponent make_component(double mass_kg, const Eigen::Matrix3d& inertia_principal_kgm2,
                             const Eigen::Matrix3d& R_principal_to_body, const Eigen::Vector3d& com_B);
// A solid hemisphere placed by its flat face: the dome points along R * x from flat_face_centre_B,
// and the CoM is put at flat_face_centre_B + (3r/8) R x.
MassComponent solid_hemisphere_component(double mass_kg, double radius_m,
                                         const Eigen::Matrix3d& R_principal_to_body,
                                         const Eigen::Vector3d& flat_face_centre_B);

// Total mass, CoM, and inertia about the total CoM in body axes:
//   I = sum_i [ R_i I_i R_i^T + m_i (d_i.d_i 1 - d_i d_i^T) ],  d_i = com_i - com.
// Throws std::invalid_argument for an empty list, a negative mass, a zero total mass, a
// non-finite entry, or an R that is not a rotation (|R^T R - 1| > 1e-9 or det < 0).
MassProperties combine(const std::vector<MassComponent>& components);

}  // namespace inpipe::robot
