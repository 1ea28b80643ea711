#pragma once
// Internal to the config module, shared by load.cpp and load_robot.cpp: strict access to YAML.
// This is the only header that includes yaml-cpp; the public headers do not.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "inpipe/config/scenario.hpp"
#include "units.hpp"
#include "inpipe/network/network_spec.hpp"
#include "inpipe/obstacles/obstacle_spec.hpp"
#include "inpipe/robot/params.hpp"

namespace inpipe::config::detail {

// Where a node is: the file being read and the node's dotted key path in it; and where the load
// records the keys it reads under another spelling than the canonical one (the scenario being
// loaded; none when nothing checks the values after loading).
struct Where {
  std::string file;
  std::string path;
  KeySpellings* spellings = nullptr;
  Where key(const std::string& k) const { return {file, path.empty() ? k : path + "." + k, spellings}; }
  Where index(std::size_t i) const { return {file, path + "[" + std::to_string(i) + "]", spellings}; }
  [[noreturn]] void fail(const std::string& what_is_allowed) const;
  // Records that this node's key `canonical` (and any key path under it), as checks after loading
  // name it, is the key `given` of this node in the file.
  void spelled(const std::string& canonical, const std::string& given) const;
  // Key `given` under this path holds a quantity written `text` in a unit other than SI
  // (KeySpellings::add_value).
  void written(const std::string& given, const std::string& text) const;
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

// A quantity may be given under one of several keys: base + suffix, the suffix naming the unit
// (inclination_deg | inclination_rad). It is stored in SI.
struct UnitKey {
  std::string suffix;
  Unit unit;
};
using UnitKeys = std::vector<UnitKey>;
extern const Unit kDeg;
extern const Unit kInch;
extern const UnitKeys kMeters, kMillimeters, kDiameter, kAngle, kRate, kSpeed, kSeconds, kAcceleration, kTorque,
    kPlain;

// Reads `base` from whichever of its unit keys is given into `si`, checking `range`. When none is
// given, `si` keeps its default, unless the quantity is `required`. Returns the key given ("" for
// none), and records it as the spelling of the quantity's other keys (Where::spelled).
std::string quantity(const Map& m, const std::string& base, const UnitKeys& units, const Range& range, double& si,
                     bool required = false);
void integer(const Map& m, const std::string& key, int lo, int hi, int& value);
// The value of `key` (required), one of `allowed`.
std::string choice(const Map& m, const std::string& key, const std::vector<std::string>& allowed);
// A file's text, or InputError(path, "", "cannot open " + what + context).
std::string read_file(const std::string& path, const std::string& what, const std::string& context = "");
// `over` laid on a copy of `base` (robot files' and studies' `base:`): a map in both that is not a
// {value, unit, source, note} parameter is merged key by key; anything else replaces the base's node.
YAML::Node overlay(const YAML::Node& base, const YAML::Node& over);
// How a file names the file it starts from: the key (`base`, `base_study`) and, for the error when
// the chain is too deep, what such files are called ("robot files") and what their bases are
// ("base files").
struct BaseChain {
  std::string key;
  std::string files;
  std::string bases;
};
constexpr int kMaxBaseDepth = 4;
// The document of `path` (read(path, context), parsed), laid over the document its chain.key names
// (a path relative to `path`'s directory, read the same way, at most kMaxBaseDepth deep); without
// the key, the document itself. check_base(base, base_file) is called on each base before the
// overlay: it checks the base as a whole document (errors name the base file) and may rewrite it.
YAML::Node document_with_base(const std::string& path, const std::string& context,
                              const std::function<std::string(const std::string&, const std::string&)>& read,
                              const BaseChain& chain,
                              const std::function<void(YAML::Node& base, const std::string& base_file)>& check_base,
                              int depth = 0);
// A path relative to base_dir (unless absolute), normalised.
std::string resolve(const std::string& base_dir, const std::string& path);

// A pipe network document (pipes/*.yaml, or a scenario's network.inline); `where.path` prefixes its
// key paths. Checks types, units and per-value ranges; network::validate checks the geometry.
network::NetworkSpec parse_network(const YAML::Node& doc, const Where& where);
// A sediment recipe map (the `sediment` map of an obstacles/*.yaml file, or an inline recipe).
obstacles::SedimentRecipe parse_sediment_recipe(const YAML::Node& node, const Where& where);
// One discrete obstacle map, whose allowed keys are the caller's: the obstacle's own
// (allowed_keys(obstacle_fields(), ...)) and any the caller reads itself (at_s_m).
obstacles::ObstacleSpec parse_obstacle(const Map& m);

// The robot document `doc` (load_robot.cpp); `where.path` prefixes its key paths ("robot.inline").
robot::RobotParams parse_robot(const YAML::Node& doc, const Where& where);

}  // namespace inpipe::config::detail
