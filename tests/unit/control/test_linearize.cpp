// The linearized and reduced model against entries derived by hand from the forces.
#include <gtest/gtest.h>

#include <cmath>

#include "inpipe/control/linearize.hpp"
#include "test_params.hpp"

namespace inpipe::control {
namespace {

using test::realistic_params;

TEST(Linearize, ReducedPlantMatchesHandDerivation) {
  // Diagonal inertia, zero axial offset. Near the trim, with F_i = tau_i / r_w:
  //   pitch_ddot = r_c sum(sin mu_i F_i) / I_yy,  yaw_ddot = -r_c sum(cos mu_i F_i) / I_zz,
  //   v_dot = (sum F_i - c (v - v_flow)^2 + x-part of the tilted normal forces) / m, where the normal
  //   forces -F_s u_i tilted by yaw psi give psi * sum(F_s cos mu) = -6.3 psi N along pipe x.
  const RigidBodyModelParams p = realistic_params();
  const double v = 0.2;
  const StabilizerPlant plant = reduce(linearize(p, v, trim_wheel_torques(p, v)));

  const double m = 0.64, rw = 0.052, rc = 0.17, Iyy = 0.0045, Izz = 0.0045, c = 33.36, vf = -0.4346;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  A(4, 1) = -6.3 / m;
  A(4, 4) = -2.0 * c * (v - vf) / m;
  A(5, 4) = 1.0;
  Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();
  for (int i = 0; i < 3; ++i) {
    const double mu = 2.0 * M_PI / 3.0 * i;
    B(2, i) = rc * std::sin(mu) / (rw * Iyy);
    B(3, i) = -rc * std::cos(mu) / (rw * Izz);
    B(4, i) = 1.0 / (m * rw);
  }
  EXPECT_LT((plant.A - A).cwiseAbs().maxCoeff(), 1e-6) << "A =\n" << plant.A;
  EXPECT_LT((plant.B - B).cwiseAbs().maxCoeff(), 1e-6 * B.cwiseAbs().maxCoeff()) << "B =\n" << plant.B;
  // Spot values: B(pitch_rate, wheel 2) = 0.17 * 0.8660 / (0.052 * 0.0045) = 629.164 1/(N m s^2),
  // A(v, v) = -2 * 33.36 * 0.6346 / 0.64 = -66.16 1/s.
  EXPECT_NEAR(plant.B(2, 1), 629.164, 0.001);
  EXPECT_NEAR(plant.A(4, 4), -66.157, 0.001);
}

TEST(Linearize, ReduceRejectsACouplingItWouldDrop) {
  const RigidBodyModelParams p = realistic_params();
  LinearModel lin = linearize(p, 0.2, trim_wheel_torques(p, 0.2));
  EXPECT_NO_THROW(reduce(lin));
  lin.A(10, 3) = 1.0;  // roll driving pitch acceleration
  EXPECT_THROW(reduce(lin), std::logic_error);
}

TEST(Linearize, OffsetAndInclineKeepTheReducedStructure) {
  RigidBodyModelParams p = realistic_params();
  p.contact_axial_offset_m = 0.03;
  p.gravity_P_mps2 = Eigen::Vector3d(-9.81 * std::sin(0.5), -9.81 * std::cos(0.5), 0.0);
  const LinearModel lin = linearize(p, 0.3, trim_wheel_torques(p, 0.3));
  EXPECT_NO_THROW(reduce(lin));
  // Trim is an equilibrium of the axial and angular dynamics.
  const RigidBodyState xd = state_derivative(p, lin.x_trim, lin.tau_trim_Nm);
  EXPECT_NEAR(xd(6), 0.0, 1e-12);
  EXPECT_NEAR(xd.segment<3>(9).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace inpipe::control
