#include "inpipe/control/linearize.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "inpipe/core/error.hpp"

namespace inpipe::control {
namespace {

// Indices into RigidBodyState of the reduced states [pitch, yaw, pitch_rate, yaw_rate, v].
constexpr std::array<int, 5> kKept{4, 5, 10, 11, 6};

}  // namespace

LinearModel linearize(const RigidBodyModelParams& p, double speed_mps, const Eigen::Vector3d& tau_trim_Nm) {
  LinearModel lin;
  lin.x_trim = trim_state(speed_mps);
  lin.tau_trim_Nm = tau_trim_Nm;
  const double rel_step = 1e-6;
  for (int j = 0; j < 12; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(lin.x_trim(j)));
    RigidBodyState xp = lin.x_trim, xm = lin.x_trim;
    xp(j) += h;
    xm(j) -= h;
    lin.A.col(j) = (state_derivative(p, xp, tau_trim_Nm) - state_derivative(p, xm, tau_trim_Nm)) / (2.0 * h);
  }
  for (int j = 0; j < 3; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(tau_trim_Nm(j)));
    Eigen::Vector3d tp = tau_trim_Nm, tm = tau_trim_Nm;
    tp(j) += h;
    tm(j) -= h;
    lin.B.col(j) = (state_derivative(p, lin.x_trim, tp) - state_derivative(p, lin.x_trim, tm)) / (2.0 * h);
  }
  return lin;
}

StabilizerPlant reduce(const LinearModel& lin) {
  const ReducedPlant r = reduce(lin.A, lin.B);
  StabilizerPlant plant;
  plant.A = r.A;
  plant.B = r.B;
  return plant;
}

ReducedPlant reduce(const Eigen::Matrix<double, 12, 12>& A, const Eigen::MatrixXd& B) {
  check(B.rows() == 12, "reduce: B must have 12 rows");
  // Dropped states must not drive the kept ones (tolerance: finite-difference rounding).
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
  for (int r : kKept) {
    for (int c = 0; c < 12; ++c) {
      if (std::find(kKept.begin(), kKept.end(), c) != kKept.end()) continue;
      check(std::abs(A(r, c)) <= 1e-6 * scale, "reduce: a dropped state couples into the stabilizer plant");
    }
  }
  ReducedPlant plant;
  plant.A.setZero();
  plant.B = Eigen::MatrixXd::Zero(6, B.cols());
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) plant.A(i, j) = A(kKept[i], kKept[j]);
    plant.B.row(i) = B.row(kKept[i]);
  }
  // d/dt integral(v - v_ref) = v - v_ref.
  plant.A(5, 4) = 1.0;
  return plant;
}

}  // namespace inpipe::control
