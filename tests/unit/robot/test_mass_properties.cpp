// Composite inertia, paper eq. (14)-(15), checked against brute-force point-mass sums.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "inpipe/robot/mass_properties.hpp"

namespace inpipe::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Point-mass accumulator: mass, first moment, and sum m p p^T in body axes.
struct Cloud {
  // Plain scalars (not Eigen temporaries) so that the sums stay fast in Debug builds.
  double m = 0.0, f[3] = {0, 0, 0}, s[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  void add(double dm, const Eigen::Vector3d& p) {
    m += dm;
    for (int i = 0; i < 3; ++i) {
      f[i] += dm * p[i];
      for (int j = 0; j < 3; ++j) s[i][j] += dm * p[i] * p[j];
    }
  }
  Eigen::Vector3d com() const { return Eigen::Vector3d(f[0], f[1], f[2]) / m; }
  // Sum of dm (|r|^2 1 - r r^T) with r = p - com, from the second moment.
  Eigen::Matrix3d inertia_about_com() const {
    const Eigen::Vector3d c = com();
    Eigen::Matrix3d S;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) S(i, j) = s[i][j];
    S -= m * c * c.transpose();
    return S.trace() * Eigen::Matrix3d::Identity() - S;
  }
};

// Uniform solid box of full sides l (principal axes), midpoints of an n^3 grid.
void sample_box(Cloud& cl, double mass, const Eigen::Vector3d& l, const Eigen::Matrix3d& R, const Eigen::Vector3d& c,
                int n) {
  const double dm = mass / (double(n) * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d q(((i + 0.5) / n - 0.5) * l.x(), ((j + 0.5) / n - 0.5) * l.y(), ((k + 0.5) / n - 0.5) * l.z());
        cl.add(dm, c + R * q);
      }
}

// Uniform solid cylinder, axis x, on a (r, phi, x) grid with volume weights r dr dphi dx.
void sample_cylinder(Cloud& cl, double mass, double radius, double length, const Eigen::Matrix3d& R,
                     const Eigen::Vector3d& c, int nr, int nphi, int nx) {
  const double V = kPi * radius * radius * length;
  const double dr = radius / nr, dphi = 2 * kPi / nphi, dx = length / nx;
  for (int i = 0; i < nr; ++i) {
    const double r = (i + 0.5) * dr;
    const double dm = mass * r * dr * dphi * dx / V;
    for (int j = 0; j < nphi; ++j) {
      const double phi = (j + 0.5) * dphi;
      for (int k = 0; k < nx; ++k) {
        const Eigen::Vector3d q((k + 0.5) * dx - 0.5 * length, r * std::cos(phi), r * std::sin(phi));
        cl.add(dm, c + R * q);
      }
    }
  }
}

double rel_err(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).norm() / b.norm(); }

TEST(MassProperties, TwoComponentBodyMatchesBruteForce) {
  const Eigen::Matrix3d RA =
      (Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  const Eigen::Matrix3d RB =
      (Eigen::AngleAxisd(0.87, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d cA(0.05, 0.02, -0.01), cB(-0.10, 0.03, 0.04);
  const Eigen::Vector3d box_l(0.20, 0.10, 0.06);
  const double mA = 1.0, mB = 0.5, rB = 0.04, LB = 0.15;

  const MassProperties mp = combine({make_component(mA, solid_box_inertia_kgm2(mA, box_l.x(), box_l.y(), box_l.z()), RA, cA),
                                     make_component(mB, solid_cylinder_inertia_kgm2(mB, rB, LB), RB, cB)});
  Cloud cl;
  sample_box(cl, mA, box_l, RA, cA, 70);  // midpoint rule: second moments low by 1/70^2 = 2e-4
  sample_cylinder(cl, mB, rB, LB, RB, cB, 80, 96, 70);

  std::printf("combine: m %.4f kg, com (%.5f %.5f %.5f) m, I diag (%.6e %.6e %.6e) kg m^2; brute rel err %.2e\n",
              mp.mass_kg, mp.com_B.x(), mp.com_B.y(), mp.com_B.z(), mp.inertia_about_com_kgm2(0, 0),
              mp.inertia_about_com_kgm2(1, 1), mp.inertia_about_com_kgm2(2, 2),
              rel_err(mp.inertia_about_com_kgm2, cl.inertia_about_com()));
  EXPECT_NEAR(mp.mass_kg, 1.5, 1e-15);
  EXPECT_NEAR(cl.m, 1.5, 1e-9);
  EXPECT_LT((mp.com_B - cl.com()).norm(), 1e-9);
  EXPECT_LT(rel_err(mp.inertia_about_com_kgm2, cl.inertia_about_com()), 1e-3);
  // The off-diagonal terms matter here (rotated parts, offset CoMs): make sure they are not tiny.
  EXPECT_GT(std::fabs(mp.inertia_about_com_kgm2(0, 2)), 1e-4 * mp.inertia_about_com_kgm2.norm());

  // The paper's eq. (15) as printed, m (d^2 1 + d d^T), does not reproduce the brute force.
  Eigen::Matrix3d paper = Eigen::Matrix3d::Zero();
  const double ms[] = {mA, mB};
  const Eigen::Vector3d cs[] = {cA, cB};
  const Eigen::Matrix3d Is[] = {RA * solid_box_inertia_kgm2(mA, 0.2, 0.1, 0.06) * RA.transpose(),
                                RB * solid_cylinder_inertia_kgm2(mB, rB, LB) * RB.transpose()};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d d = cs[i] - mp.com_B;
    paper += Is[i] + ms[i] * (d.squaredNorm() * Eigen::Matrix3d::Identity() + d * d.transpose());
  }
  EXPECT_GT(rel_err(paper, cl.inertia_about_com()), 0.05);
}

TEST(MassProperties, PaperSignFailsOnADumbbell) {
  // Two 1 kg point masses at x = +-0.1 m. About the x axis through both, the inertia is 0;
  // about y and z it is 2 x 1 x 0.1^2 = 0.02 kg m^2. The paper's m (d^2 1 + d d^T) would give
  // I_xx = 2 x (0.01 + 0.01) = 0.04 kg m^2.
  const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero(), Id = Eigen::Matrix3d::Identity();
  const MassProperties mp = combine({make_component(1.0, Z, Id, {0.1, 0, 0}), make_component(1.0, Z, Id, {-0.1, 0, 0})});
  EXPECT_NEAR(mp.inertia_about_com_kgm2(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(mp.inertia_about_com_kgm2(1, 1), 0.02, 1e-15);
  EXPECT_NEAR(mp.inertia_about_com_kgm2(2, 2), 0.02, 1e-15);
  EXPECT_NEAR(mp.inertia_about_com_kgm2(0, 1), 0.0, 1e-15);
}

TEST(MassProperties, HemisphereMatchesBruteForce) {
  // Uniform solid hemisphere, flat face at the origin, dome along +x; spherical grid with weights
  // r^2 sin(alpha) dr dalpha dphi (alpha from the x axis).
  const double m = 0.3, R = 0.05;
  const int nr = 100, na = 100, np = 64;
  Cloud cl;
  const double V = 2.0 / 3.0 * kPi * R * R * R, dr = R / nr, da = (kPi / 2) / na, dp = 2 * kPi / np;
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < na; ++j) {
      const double r = (i + 0.5) * dr, al = (j + 0.5) * da;
      const double dm = m * r * r * std::sin(al) * dr * da * dp / V;
      for (int k = 0; k < np; ++k) {
        const double ph = (k + 0.5) * dp;
        cl.add(dm, Eigen::Vector3d(r * std::cos(al), r * std::sin(al) * std::cos(ph), r * std::sin(al) * std::sin(ph)));
      }
    }
  const MassComponent h = solid_hemisphere_component(m, R, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  // 3R/8 = 3 x 0.05 / 8 = 0.01875 m
  EXPECT_NEAR(h.com_B.x(), 0.01875, 1e-15);
  EXPECT_NEAR(cl.com().x(), 0.01875, 1e-5);
  EXPECT_LT(rel_err(h.inertia_about_own_com_kgm2, cl.inertia_about_com()), 1e-3);
  // By hand: I_xx = 2/5 x 0.3 x 0.0025 = 3.0e-4; I_yy = 83/320 x 0.3 x 0.0025 = 1.9453125e-4 kg m^2
  EXPECT_NEAR(h.inertia_about_own_com_kgm2(0, 0), 3.0e-4, 1e-18);
  EXPECT_NEAR(h.inertia_about_own_com_kgm2(1, 1), 1.9453125e-4, 1e-18);
}

TEST(MassProperties, TwoHemispheresMakeASphere) {
  const double m = 0.2, R = 0.04;
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // dome along -x
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  const MassProperties mp = combine({solid_hemisphere_component(m, R, Eigen::Matrix3d::Identity(), c),
                                     solid_hemisphere_component(m, R, flip, c)});
  EXPECT_LT((mp.com_B - c).norm(), 1e-15);
  EXPECT_LT((mp.inertia_about_com_kgm2 - solid_sphere_inertia_kgm2(2 * m, R)).norm(), 1e-17);
}

TEST(MassProperties, ShapeFormulasByHand) {
  // cylinder m 2, r 0.1, L 0.3: Ixx = 0.5 x 2 x 0.01 = 0.01; Iyy = 2 (0.03 + 0.09)/12 = 0.02
  const Eigen::Matrix3d c = solid_cylinder_inertia_kgm2(2.0, 0.1, 0.3);
  EXPECT_NEAR(c(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(c(1, 1), 0.02, 1e-15);
  EXPECT_NEAR(c(2, 2), 0.02, 1e-15);
  // box m 12, 1 x 2 x 3: Ixx = (4 + 9) = 13, Iyy = (1 + 9) = 10, Izz = (1 + 4) = 5
  const Eigen::Matrix3d b = solid_box_inertia_kgm2(12.0, 1.0, 2.0, 3.0);
  EXPECT_NEAR(b(0, 0), 13.0, 1e-12);
  EXPECT_NEAR(b(1, 1), 10.0, 1e-12);
  EXPECT_NEAR(b(2, 2), 5.0, 1e-12);
  // rod m 3, L 2: Iyy = 3 x 4 / 12 = 1
  const Eigen::Matrix3d r = thin_rod_inertia_kgm2(3.0, 2.0);
  EXPECT_EQ(r(0, 0), 0.0);
  EXPECT_NEAR(r(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(solid_sphere_inertia_kgm2(5.0, 0.2)(2, 2), 0.08, 1e-15);  // 0.4 x 5 x 0.04
}

TEST(MassProperties, RejectsBadInput) {
  const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero(), Id = Eigen::Matrix3d::Identity();
  EXPECT_THROW(combine({}), std::invalid_argument);
  EXPECT_THROW(combine({make_component(-1.0, Z, Id, Eigen::Vector3d::Zero())}), std::invalid_argument);
  EXPECT_THROW(combine({make_component(0.0, Z, Id, Eigen::Vector3d::Zero())}), std::invalid_argument);
  EXPECT_THROW(combine({make_component(1.0, Z, 2.0 * Id, Eigen::Vector3d::Zero())}), std::invalid_argument);
  EXPECT_THROW(combine({make_component(1.0, Z, -Id, Eigen::Vector3d::Zero())}), std::invalid_argument);
  EXPECT_THROW(solid_box_inertia_kgm2(1.0, 0.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace inpipe::robot
