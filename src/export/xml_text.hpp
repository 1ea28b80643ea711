#pragma once
// Numbers, vectors and text as the MJCF and URDF writers put them into XML (private to export).
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inpipe::exporter {

// 10 significant digits ("%.10g"); -0 written as 0, so that files do not differ by a sign of zero.
std::string xml_num(double v);
std::string xml_vec(const Eigen::Vector3d& v);
// MuJoCo's order: w x y z.
std::string xml_quat(const Eigen::Quaterniond& q);
// &, <, >, " escaped for an attribute value.
std::string xml_escape(const std::string& s);
// Text safe inside <!-- -->: "--" broken up.
std::string xml_comment(const std::string& s);

}  // namespace inpipe::exporter
