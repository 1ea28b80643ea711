#include "xml_text.hpp"

#include "inpipe/core/text.hpp"

namespace inpipe::exporter {

std::string xml_num(double v) {
  if (v == 0.0) return "0";
  return format("%.10g", v);
}

std::string xml_vec(const Eigen::Vector3d& v) { return xml_num(v.x()) + " " + xml_num(v.y()) + " " + xml_num(v.z()); }

std::string xml_quat(const Eigen::Quaterniond& q) {
  return xml_num(q.w()) + " " + xml_num(q.x()) + " " + xml_num(q.y()) + " " + xml_num(q.z());
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string xml_comment(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '-' && !o.empty() && o.back() == '-') o += ' ';
    o += c;
  }
  return o;
}

}  // namespace inpipe::exporter
