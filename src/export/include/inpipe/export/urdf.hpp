#pragma once
// The robot as URDF (urdfdom 3.0's reading of the format), and optionally the scene.
//
// URDF holds rigid links, joints with limits and damping, inertials and visual/collision shapes.
// It cannot hold, and the file's header comment says so:
//   - the spring (eq. 3): the joint carries no stiffness; apply tau(beta) = k (L - L_rest) t cos(theta)
//     about each arm joint (robot/spring.hpp; docs/export.md lists it against beta);
//   - the strings and their winch (no tendons in URDF);
//   - the wheel motors' speed-torque line (only <limit effort velocity>);
//   - friction coefficients (no core URDF element) and the drag law.
// Links: base_link (frame B), arm<i> (at its pivot, axes of B, geometry at beta = 0 so that the
// joint coordinate is beta), wheel<i> (at the wheel centre). A capsule is not a URDF shape: the
// hull is a cylinder and two spheres. With a scene: a root link `world`, a fixed link `pipe` with
// the wall, obstacle and sediment meshes (STL, visual and collision), and a floating joint
// world -> base_link at the run's initial pose (its arm angles are in the header comment).
#include <string>
#include <vector>

#include "inpipe/export/description.hpp"
#include "inpipe/export/mjcf.hpp"

namespace inpipe::exporter {

std::string urdf_text(const RobotDescription& d, const std::string& source, const std::vector<MeshRef>* scene_meshes);

}  // namespace inpipe::exporter
