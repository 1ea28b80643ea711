#include "inpipe/export/mjcf.hpp"

#include <cmath>
#include <sstream>

#include "inpipe/core/text.hpp"
#include "xml_text.hpp"

namespace inpipe::exporter {

std::string mjcf_text(const RobotDescription& d, const std::string& source, const MjcfScene* scene) {
  // Bullet's joint stops and wall contacts are rigid; MuJoCo's are soft (solref's time constant,
  // 0.02 s by default, lets a stop or a wheel give by about a degree or a millimetre under this
  // robot's loads). The stiffest MuJoCo advises is twice the time step.
  const double stiff_timeconst_s = 2.0 * d.dt_s;
  std::ostringstream o;
  o << "<mujoco model=\"" << xml_escape(d.name) << "\">\n";
  o << "  <!-- Written by inpipe export from " << xml_comment(source) << " (arm module " << xml_comment(d.arm_module)
    << "). MuJoCo 2.2.2 MJCF; SI units, angles in radians.\n"
    << "       Frames: world y up (gravity -y); hull frame x forward, y toward arm 1. Joint arm<i> is the paper's\n"
    << "       beta (0 = arm folded flat along -x); ref = the settled V stance, so qpos0 is the stance.\n"
    << "       The spring (eq. 3) is tendon spring<i> (stiffness k, springlength = rest length): exact between the stops.\n"
    << "       The string is tendon string<i> with a pull-only motor (ctrl = tension, N); the winch's spool and the\n"
    << "       string's stretch are not modelled. Wheel motors: torque limited to +-stall; their speed-torque line is not.\n"
    << "       Drag is not a MuJoCo law: apply F = -c |v_rel| v_rel along the pipe axis to the hull, with c and the flow\n"
    << "       velocity from the custom numerics below (v_rel = hull speed along the axis - flow velocity).\n"
    << "       Meshes are visual only (MuJoCo collides a mesh as its convex hull); straight pipe legs collide as boxes. -->\n";
  o << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  o << "  <option timestep=\"" << xml_num(d.dt_s) << "\" gravity=\"" << xml_vec(d.gravity_W) << "\"/>\n";
  o << "  <custom>\n"
    << "    <numeric name=\"drag_coeff_N_s2_per_m2\" data=\"" << xml_num(d.drag_coeff_N_s2_per_m2) << "\"/>\n"
    << "    <numeric name=\"flow_velocity_mps\" data=\"" << xml_num(d.flow_velocity_mps) << "\"/>\n"
    << "    <numeric name=\"wheel_no_load_speed_rad_s\" data=\"" << xml_num(d.wheel_no_load_speed_rad_s) << "\"/>\n"
    << "    <numeric name=\"wheel_max_continuous_torque_Nm\" data=\"" << xml_num(d.wheel_max_continuous_torque_Nm) << "\"/>\n"
    << "  </custom>\n";
  if (scene && !scene->meshes.empty()) {
    o << "  <asset>\n";
    for (const MeshRef& m : scene->meshes)
      o << "    <mesh name=\"" << xml_escape(m.name) << "\" file=\"" << xml_escape(m.file) << "\"/>\n";
    o << "  </asset>\n";
  }
  o << "  <worldbody>\n";
  if (scene) {
    for (const MeshRef& m : scene->meshes) {
      const char* rgba = m.kind == "wall" ? "0.55 0.63 0.72 0.3" : m.kind == "obstacle" ? "0.88 0.25 0.48 1" : "0.78 0.64 0.41 1";
      o << "    <geom name=\"" << xml_escape(m.name) << "\" type=\"mesh\" mesh=\"" << xml_escape(m.name)
        << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"" << rgba << "\"/>\n";
    }
    int k = 0;
    for (const WallBox& b : scene->boxes)
      o << "    <geom name=\"" << format("wallbox_%04d", k++) << "\" type=\"box\" pos=\"" << xml_vec(b.X_W.translation())
        << "\" quat=\"" << xml_quat(Eigen::Quaterniond(b.X_W.linear())) << "\" size=\"" << xml_vec(b.half_extents_m)
        << "\" contype=\"0\" conaffinity=\"1\" group=\"3\" rgba=\"0.6 0.6 0.6 0.15\"/>\n";
  }
  const Eigen::Isometry3d X_WB = scene ? d.X_WB_start : Eigen::Isometry3d::Identity();
  o << "    <body name=\"hull\" pos=\"" << xml_vec(X_WB.translation()) << "\" quat=\""
    << xml_quat(Eigen::Quaterniond(X_WB.linear())) << "\">\n";
  o << "      <freejoint name=\"hull\"/>\n";
  o << "      <inertial pos=\"0 0 0\" mass=\"" << xml_num(d.hull.mass_kg) << "\" diaginertia=\""
    << xml_vec(d.hull.inertia_kgm2.diagonal()) << "\"/>\n";
  const double half = 0.5 * d.body_length_m - d.body_radius_m;
  o << "      <geom name=\"hull\" type=\"capsule\" fromto=\"" << xml_num(-half) << " 0 0 " << xml_num(half)
    << " 0 0\" size=\"" << xml_num(d.body_radius_m) << "\" contype=\"1\" conaffinity=\"0\" priority=\"1\" condim=\"3\" solref=\""
    << xml_num(stiff_timeconst_s) << " 1\" friction=\"" << xml_num(d.hull_wall_friction) << " 0 0\" rgba=\"0.88 0.63 0.19 1\"/>\n";
  static const char* kArmRgba[3] = {"0.31 0.76 0.97 1", "0.96 0.55 0.13 1", "0.51 0.78 0.52 1"};
  for (int i = 0; i < 3; ++i) {
    const ArmDescription& A = d.arms[i];
    const std::string n = std::to_string(i + 1);
    o << "      <site name=\"spring" << n << "_hull\" pos=\"" << xml_vec(A.spring_anchor_base_B) << "\" size=\"0.003\"/>\n";
    o << "      <site name=\"string" << n << "_spool\" pos=\"" << xml_vec(A.spool_exit_B) << "\" size=\"0.003\"/>\n";
  }
  for (int i = 0; i < 3; ++i) {
    const ArmDescription& A = d.arms[i];
    const std::string n = std::to_string(i + 1);
    const double beta = scene ? d.beta_start_rad[i] : A.beta_stance_rad;
    const Eigen::Vector3d tip = d.arm_length_m * arm_direction_B(A, beta);
    const Inertial arm = arm_inertial(d, i, beta), wheel = wheel_inertial(d, i);
    o << "      <body name=\"arm" << n << "\" pos=\"" << xml_vec(A.pivot_B) << "\">\n";
    o << "        <inertial pos=\"" << xml_vec(arm.com) << "\" quat=\"" << xml_quat(Eigen::Quaterniond(arm.R_principal))
      << "\" mass=\"" << xml_num(arm.mass_kg) << "\" diaginertia=\"" << xml_vec(arm.principal_kgm2) << "\"/>\n";
    o << "        <joint name=\"arm" << n << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << xml_vec(A.hinge_axis_B)
      << "\" ref=\"" << xml_num(beta) << "\" limited=\"true\" range=\"" << xml_num(d.beta_min_rad) << " "
      << xml_num(d.beta_max_rad) << "\" solreflimit=\"" << xml_num(stiff_timeconst_s) << " 1\" damping=\""
      << xml_num(d.arm_damping_Nm_s_per_rad) << "\"/>\n";
    o << "        <geom name=\"arm" << n << "\" type=\"capsule\" fromto=\"0 0 0 " << xml_vec(tip)
      << "\" size=\"0.005\" contype=\"0\" conaffinity=\"0\" rgba=\"" << kArmRgba[i] << "\"/>\n";
    o << "        <site name=\"spring" << n << "_arm\" pos=\"" << xml_vec(tip) << "\" size=\"0.003\"/>\n";
    o << "        <site name=\"string" << n << "_anchor\" pos=\"" << xml_vec(string_anchor_B(d, i, beta))
      << "\" size=\"0.003\"/>\n";
    o << "        <body name=\"wheel" << n << "\" pos=\"" << xml_vec(tip) << "\">\n";
    o << "          <inertial pos=\"0 0 0\" quat=\"" << xml_quat(Eigen::Quaterniond(wheel.R_principal)) << "\" mass=\""
      << xml_num(wheel.mass_kg) << "\" diaginertia=\"" << xml_vec(wheel.principal_kgm2) << "\"/>\n";
    o << "          <joint name=\"wheel" << n << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << xml_vec(A.wheel_axis_B) << "\"/>\n";
    o << "          <geom name=\"wheel" << n << "\" type=\"sphere\" size=\"" << xml_num(d.wheel_radius_m)
      << "\" contype=\"1\" conaffinity=\"0\" priority=\"1\" condim=\"3\" solref=\"" << xml_num(stiff_timeconst_s)
      << " 1\" friction=\"" << xml_num(d.wheel_wall_friction) << " 0 0\" rgba=\"0.2 0.2 0.2 1\"/>\n";
    o << "        </body>\n";
    o << "      </body>\n";
  }
  o << "    </body>\n";
  o << "  </worldbody>\n";
  o << "  <tendon>\n";
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    o << "    <spatial name=\"spring" << n << "\" stiffness=\"" << xml_num(d.spring_stiffness_N_per_m) << "\" springlength=\""
      << xml_num(d.spring_rest_length_m) << "\" width=\"0.002\" rgba=\"0.7 0.7 0.2 1\">\n"
      << "      <site site=\"spring" << n << "_hull\"/>\n      <site site=\"spring" << n << "_arm\"/>\n    </spatial>\n";
    o << "    <spatial name=\"string" << n << "\" width=\"0.001\" rgba=\"1 0.19 0.19 1\">\n"
      << "      <site site=\"string" << n << "_spool\"/>\n      <site site=\"string" << n << "_anchor\"/>\n    </spatial>\n";
  }
  o << "  </tendon>\n";
  o << "  <actuator>\n";
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    o << "    <motor name=\"wheel" << n << "\" joint=\"wheel" << n << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\""
      << xml_num(-d.wheel_stall_torque_Nm) << " " << xml_num(d.wheel_stall_torque_Nm) << "\" forcelimited=\"true\" forcerange=\""
      << xml_num(-d.wheel_stall_torque_Nm) << " " << xml_num(d.wheel_stall_torque_Nm) << "\"/>\n";
  }
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    o << "    <motor name=\"string" << n << "\" tendon=\"string" << n << "\" gear=\"-1\" ctrllimited=\"true\" ctrlrange=\"0 "
      << xml_num(d.string_tension_limit_N) << "\"/>\n";
  }
  o << "  </actuator>\n";
  o << "</mujoco>\n";
  return o.str();
}

}  // namespace inpipe::exporter
