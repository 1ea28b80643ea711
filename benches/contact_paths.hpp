#pragma once
// The two contact paths the benches compare (issue 16), each stated in full so that a bench means
// the same whichever path is the scenarios' default:
//   today: the meshed wall, Bullet's sequential impulses at 30 iterations, rigid Coulomb friction;
//   new:   the analytic wall, the direct (converged) solve, the creep lateral law.
#include <string>

#include "inpipe/config/scenario.hpp"

namespace inpipe::bench {

inline void state_today_path(config::Scenario& sc) {
  sc.pipe.wall_model = config::WallModel::mesh;
  sc.sim.contact_solver = config::ContactSolver::bullet;
  sc.sim.solver_iterations = 30;
  sc.pipe.wheel_lateral.kind = physics::WheelLateral::coulomb;
}

inline void state_new_path(config::Scenario& sc) {
  sc.pipe.wall_model = config::WallModel::analytic;
  sc.sim.contact_solver = config::ContactSolver::direct;
  sc.pipe.wheel_lateral.kind = physics::WheelLateral::creep;
}

inline const char* kTodayPath = "wall_model mesh, contact_solver bullet, solver_iterations 30, wheel_lateral coulomb";
inline const char* kNewPath = "wall_model analytic, contact_solver direct, wheel_lateral creep";

}  // namespace inpipe::bench
