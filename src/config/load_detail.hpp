#pragma once
// Internal to the config module, shared by load.cpp and load_robot.cpp: strict access to YAML.
// This is the only header that includes yaml-cpp; the public headers do not.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "robot/params.hpp"

namespace inpipe::config::detail {

// Where a node is: the file being read and the node's dotted key path in it.
struct Where {
  std::string file;
  std::string path;
  Where key(const std::string& k) const { return {file, path.empty() ? k : path + "." + k}; }
  Where index(std::size_t i) const { return {file, path + "[" + std::to_string(i) + "]"}; }
  [[noreturn]] void fail(const std::string& what_is_allowed) const;
};

// The one document in `text`. Malformed YAML: InputError(file, "", "line L, column C: ...").
YAML::Node parse_document(const std::string& text, const std::string& file);

// A YAML map whose keys were checked on construction: each one allowed, none given twice.
class Map {
 public:
  Map(const YAML::Node& node, Where where, std::vector<std::string> allowed);
  const YAML::Node* find(const std::string& key) const;  // nullptr when absent
  const YAML::Node& need(const std::string& key, const std::string& what = "required") const;
  Where at(const std::string& key) const { return where_.key(key); }
  const Where& where() const { return where_; }
  // Which of the alternative `keys` is given: "" for none, InputError for more than one.
  std::string one_of(const std::vector<std::string>& keys) const;

 private:
  Where where_;
  std::map<std::string, YAML::Node> entries_;
};

// Scalars. Numbers must be plain (unquoted) YAML numbers; "abc", "1_000", ".inf" are refused.
double to_double(const YAML::Node& n, const Where& w);
long long to_integer(const YAML::Node& n, const Where& w, long long lo, long long hi);
std::uint64_t to_uint64(const YAML::Node& n, const Where& w);
std::string to_text(const YAML::Node& n, const Where& w);  // any scalar, not null

bool is_number(const YAML::Node& n);  // a plain scalar that to_double accepts
std::string join(const std::vector<std::string>& v);  // "a, b, c"

// The robot document `doc` (load_robot.cpp); `where.path` prefixes its key paths ("robot.inline").
robot::RobotParams parse_robot(const YAML::Node& doc, const Where& where);

}  // namespace inpipe::config::detail
