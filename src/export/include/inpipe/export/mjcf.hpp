#pragma once
// The robot as MJCF (MuJoCo 2.2.2's XML), and optionally the scene it runs in.
//
// What the file holds and how (docs/export.md says why):
//   - bodies: the hull (free joint), three arms on hinges whose coordinate is beta (joint ref = the
//     stance's beta, so qpos0 is the stance), three wheels on hinges; every body's <inertial> is
//     the one Bullet gets (sim::Assets' multibody), inertiafromgeom off;
//   - the arm stops as joint ranges [beta_min, beta_max]; the explicit arm damping as joint damping;
//   - the spring (eq. 3) exactly, as the linear extension spring it is: a spatial tendon from the
//     hull anchor A to the arm anchor B with stiffness k and springlength sqrt(a^2 - t^2). Between
//     the stops it is always stretched, so MuJoCo's two-sided tendon spring acts as eq. 3;
//   - the strings: spatial tendons from the spool exit S to the anchor P with a pull-only motor
//     (gear -1, ctrl = tension in [0, stall torque / spool radius]); the winch's spool and the
//     string's stretch are not modelled;
//   - the wheel motors: torque motors limited to +-stall torque (the speed-torque line is lost);
//   - colliders as Bullet has them: a capsule hull and sphere wheels (the arms do not collide),
//     friction as Bullet combines it (wheel x wall, hull x wall) carried by the robot's geoms
//     (priority 1), condim 3;
//   - the fitted drag law and the flow as <custom> numerics (MuJoCo has no such law: a user
//     applies F = -c |v_rel| v_rel along the pipe axis to the hull, v_rel = v - flow velocity).
// With a scene: the wall, obstacle and sediment meshes (binary STL, mesh_files.hpp) as visual
// geoms (group 1, no contacts: MuJoCo collides a mesh as its convex hull), and the straight
// legs' wall as collision boxes (group 3); bends, reducers, tees, obstacles and sediment have no
// collision geometry in the file. The robot starts at the run's initial pose.
#include <string>
#include <vector>

#include "inpipe/export/description.hpp"
#include "inpipe/export/mesh_files.hpp"

namespace inpipe::exporter {

// A mesh file the model references (path relative to the model file).
struct MeshRef {
  std::string name, kind, file;
};

struct MjcfScene {
  std::vector<MeshRef> meshes;
  std::vector<WallBox> boxes;
};

// The MJCF text; `source` is named in its header comment. scene == nullptr: the robot alone, its
// hull at the world origin with the axes of W, arms at the stance.
std::string mjcf_text(const RobotDescription& d, const std::string& source, const MjcfScene* scene);

}  // namespace inpipe::exporter
