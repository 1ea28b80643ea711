#pragma once
// A stand-in for sim::run at the physics level: what the loop applies each tick with the rescue
// off, noise-free sensors and true localization -- the arm springs and damping, the stabilizer's
// wheel torques (every control period, through the wheel motor's limits) and the drag -- to a
// PhysicsWorld the caller built with physics options of its own (StepSpec::contact, the analytic
// wall), so that contact paths not yet wired into run() can be compared on the same robot and
// controller (tests, benches/bench_contact.cpp). The speed reference stays 0 until settle_s, then
// ramps at the scenario's goal acceleration to speed_mps. Deterministic; no monitor, no recording.
#include <cstdint>

#include <Eigen/Core>

#include "inpipe/control/stabilizer.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

class PhysicsDrive {
 public:
  PhysicsDrive(const Assets& assets, double settle_s, double speed_mps);
  // Actuates tick `tick` on world (before world.step()).
  void actuate(std::int64_t tick, physics::PhysicsWorld& world);
  // The wheel torques applied at the last actuate (N m).
  const Eigen::Vector3d& wheel_torques_Nm() const { return applied_Nm_; }
  double speed_reference_mps() const { return stabilizer_.speed_reference_mps(); }

 private:
  const Assets& a_;
  double settle_s_, speed_mps_;
  control::Stabilizer stabilizer_;
  Eigen::Vector3d command_Nm_ = Eigen::Vector3d::Zero(), applied_Nm_ = Eigen::Vector3d::Zero();
  double s_hint_m_ = 0.0;
};

}  // namespace inpipe::sim
