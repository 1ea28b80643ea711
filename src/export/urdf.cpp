#include "inpipe/export/urdf.hpp"

#include <cmath>
#include <sstream>

#include "inpipe/core/text.hpp"
#include "xml_text.hpp"

namespace inpipe::exporter {
namespace {

// roll-pitch-yaw (URDF: R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix.
std::string rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return xml_num(roll) + " " + xml_num(pitch) + " " + xml_num(yaw);
}

void inertial(std::ostringstream& o, const Inertial& in) {
  const Eigen::Matrix3d& I = in.inertia_kgm2;
  o << "    <inertial>\n      <origin xyz=\"" << xml_vec(in.com) << "\" rpy=\"0 0 0\"/>\n      <mass value=\""
    << xml_num(in.mass_kg) << "\"/>\n      <inertia ixx=\"" << xml_num(I(0, 0)) << "\" ixy=\"" << xml_num(I(0, 1))
    << "\" ixz=\"" << xml_num(I(0, 2)) << "\" iyy=\"" << xml_num(I(1, 1)) << "\" iyz=\"" << xml_num(I(1, 2))
    << "\" izz=\"" << xml_num(I(2, 2)) << "\"/>\n    </inertial>\n";
}

// The same shape as <visual> and <collision>.
void shape(std::ostringstream& o, const std::string& origin, const std::string& geometry, const char* material) {
  o << "    <visual>\n      <origin " << origin << "/>\n      <geometry>" << geometry << "</geometry>\n"
    << "      <material name=\"" << material << "\"/>\n    </visual>\n";
  o << "    <collision>\n      <origin " << origin << "/>\n      <geometry>" << geometry << "</geometry>\n    </collision>\n";
}

}  // namespace

std::string urdf_text(const RobotDescription& d, const std::string& source, const std::vector<MeshRef>* scene) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n";
  o << "<robot name=\"" << xml_escape(d.name) << "\">\n";
  o << "  <!-- Written by inpipe export from " << xml_comment(source) << " (arm module " << xml_comment(d.arm_module)
    << "). SI units, radians.\n"
    << "       Joint arm<i> is the paper's beta (0 = arm folded flat along -x); the settled V stance is beta = "
    << xml_num(d.arms[0].beta_stance_rad) << " / " << xml_num(d.arms[1].beta_stance_rad) << " / "
    << xml_num(d.arms[2].beta_stance_rad) << " rad.\n"
    << "       NOT IN THIS FILE (URDF cannot express them; docs/export.md):\n"
    << "       - the wall-press spring (eq. 3): apply tau(beta) = k (L - L_rest) t cos(theta) about each arm joint, with\n"
    << "         k = " << xml_num(d.spring_stiffness_N_per_m) << " N/m, t = " << xml_num(d.spring_t_m) << " m, a = "
    << xml_num(d.arm_length_m) << " m, L = sqrt(t^2 + a^2 + 2 a t cos(beta)), L_rest = "
    << xml_num(d.spring_rest_length_m) << " m, cos(theta) = a sin(beta) / L;\n"
    << "       - the self-rescue strings and winches (pull-only, at most " << xml_num(d.string_tension_limit_N)
    << " N each);\n"
    << "       - the wheel motors' speed-torque line (stall " << xml_num(d.wheel_stall_torque_Nm) << " N m falling to 0 at "
    << xml_num(d.wheel_no_load_speed_rad_s) << " rad/s; only effort and velocity limits are here);\n"
    << "       - friction: wheel-wall " << xml_num(d.wheel_wall_friction) << ", hull-wall " << xml_num(d.hull_wall_friction)
    << " (Coulomb); the wheels collide as spheres, the arms not at all;\n"
    << "       - the flow drag F = -c |v_rel| v_rel along the pipe axis, c = " << xml_num(d.drag_coeff_N_s2_per_m2)
    << " N s^2/m^2, flow velocity " << xml_num(d.flow_velocity_mps) << " m/s.";
  if (scene)
    o << "\n       The floating joint places the hull at the run's initial pose; its arms start at beta = "
      << xml_num(d.beta_start_rad[0]) << " / " << xml_num(d.beta_start_rad[1]) << " / " << xml_num(d.beta_start_rad[2])
      << " rad. World frame: y up, gravity " << xml_vec(d.gravity_W) << " m/s^2.";
  o << " -->\n";
  o << "  <material name=\"hull\"><color rgba=\"0.88 0.63 0.19 1\"/></material>\n"
    << "  <material name=\"arm\"><color rgba=\"0.31 0.76 0.97 1\"/></material>\n"
    << "  <material name=\"wheel\"><color rgba=\"0.2 0.2 0.2 1\"/></material>\n"
    << "  <material name=\"wall\"><color rgba=\"0.55 0.63 0.72 0.4\"/></material>\n";
  if (scene) {
    o << "  <link name=\"world\"/>\n  <link name=\"pipe\">\n";
    for (const MeshRef& m : *scene)
      shape(o, "xyz=\"0 0 0\" rpy=\"0 0 0\"", "<mesh filename=\"" + xml_escape(m.file) + "\"/>", "wall");
    o << "  </link>\n";
    o << "  <joint name=\"pipe\" type=\"fixed\">\n    <parent link=\"world\"/>\n    <child link=\"pipe\"/>\n"
      << "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n  </joint>\n";
    o << "  <joint name=\"hull\" type=\"floating\">\n    <parent link=\"world\"/>\n    <child link=\"base_link\"/>\n"
      << "    <origin xyz=\"" << xml_vec(d.X_WB_start.translation()) << "\" rpy=\"" << rpy(d.X_WB_start.linear()) << "\"/>\n"
      << "  </joint>\n";
  }
  // The hull: a cylinder (URDF's axis z, turned onto x) and its two hemispherical ends as spheres.
  const double cyl = d.body_length_m - 2.0 * d.body_radius_m;
  o << "  <link name=\"base_link\">\n";
  inertial(o, d.hull);
  shape(o, "xyz=\"0 0 0\" rpy=\"0 " + xml_num(M_PI / 2) + " 0\"",
        "<cylinder radius=\"" + xml_num(d.body_radius_m) + "\" length=\"" + xml_num(cyl) + "\"/>", "hull");
  for (double x : {0.5 * cyl, -0.5 * cyl})
    shape(o, "xyz=\"" + xml_num(x) + " 0 0\" rpy=\"0 0 0\"", "<sphere radius=\"" + xml_num(d.body_radius_m) + "\"/>", "hull");
  o << "  </link>\n";
  for (int i = 0; i < 3; ++i) {
    const ArmDescription& A = d.arms[i];
    const std::string n = std::to_string(i + 1);
    // Arm link at beta = 0: along -x from the pivot.
    o << "  <link name=\"arm" << n << "\">\n";
    inertial(o, arm_inertial(d, i, 0.0));
    o << "    <visual>\n      <origin xyz=\"" << xml_num(-0.5 * d.arm_length_m) << " 0 0\" rpy=\"0 " << xml_num(M_PI / 2)
      << " 0\"/>\n      <geometry><cylinder radius=\"0.005\" length=\"" << xml_num(d.arm_length_m)
      << "\"/></geometry>\n      <material name=\"arm\"/>\n    </visual>\n";
    o << "  </link>\n";
    o << "  <joint name=\"arm" << n << "\" type=\"revolute\">\n    <parent link=\"base_link\"/>\n    <child link=\"arm" << n
      << "\"/>\n    <origin xyz=\"" << xml_vec(A.pivot_B) << "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" << xml_vec(A.hinge_axis_B)
      << "\"/>\n    <limit lower=\"" << xml_num(d.beta_min_rad) << "\" upper=\"" << xml_num(d.beta_max_rad)
      // effort: the largest spring moment over the range bounds what the joint carries
      << "\" effort=\"" << xml_num(d.spring_stiffness_N_per_m * (d.spring_t_m + d.arm_length_m - d.spring_rest_length_m) * d.spring_t_m)
      << "\" velocity=\"10\"/>\n    <dynamics damping=\"" << xml_num(d.arm_damping_Nm_s_per_rad) << "\" friction=\"0\"/>\n  </joint>\n";
    // Wheel: a sphere collider (as in Bullet), drawn as a disc (cylinder axis z turned onto the axle
    // x cross u, a rotation about x by mu).
    o << "  <link name=\"wheel" << n << "\">\n";
    inertial(o, wheel_inertial(d, i));
    o << "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"" << xml_num(A.mu_rad) << " 0 0\"/>\n      <geometry><cylinder radius=\""
      << xml_num(d.wheel_radius_m) << "\" length=\"0.018\"/></geometry>\n      <material name=\"wheel\"/>\n    </visual>\n";
    o << "    <collision>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><sphere radius=\""
      << xml_num(d.wheel_radius_m) << "\"/></geometry>\n    </collision>\n";
    o << "  </link>\n";
    o << "  <joint name=\"wheel" << n << "\" type=\"continuous\">\n    <parent link=\"arm" << n << "\"/>\n    <child link=\"wheel" << n
      << "\"/>\n    <origin xyz=\"" << xml_num(-d.arm_length_m) << " 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\""
      << xml_vec(A.wheel_axis_B) << "\"/>\n    <limit effort=\"" << xml_num(d.wheel_stall_torque_Nm) << "\" velocity=\""
      << xml_num(d.wheel_no_load_speed_rad_s) << "\"/>\n  </joint>\n";
  }
  o << "</robot>\n";
  return o.str();
}

}  // namespace inpipe::exporter
