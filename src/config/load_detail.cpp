#include "load_detail.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>

#include <yaml-cpp/eventhandler.h>

#include "inpipe/core/error.hpp"

namespace inpipe::config::detail {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (!n.IsScalar()) return "null";
  return (n.Tag() == "?" ? "" : "the quoted string ") + ("\"" + n.Scalar() + "\"");
}

// The digits of a plain YAML scalar that matches `pattern`, without a leading '+'.
std::string plain_digits(const YAML::Node& n, const std::regex& pattern) {
  if (!n.IsScalar() || n.Tag() != "?" || !std::regex_match(n.Scalar(), pattern)) return "";
  const std::string& s = n.Scalar();
  return s[0] == '+' ? s.substr(1) : s;
}

template <typename T>
bool parse_number(const std::string& s, T& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

const std::regex& number_pattern() {
  static const std::regex pattern(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  return pattern;
}

// YAML's infinities and not-a-number (.inf, -.Inf, .NAN, ...), which no key takes.
const std::regex& non_finite_pattern() {
  static const std::regex pattern(R"([-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  return pattern;
}

// Where `text` stops being YAML text (UTF-8 without control characters other than tab, line feed
// and carriage return): "" when it is text, else the first bad byte and its line and column.
std::string binary_problem(const std::string& text) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::size_t n = 1;  // bytes of this character
    bool ok = true;
    if (c < 0x80) {
      ok = c >= 0x20 ? c != 0x7f : (c == '\t' || c == '\n' || c == '\r');
    } else {
      n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
      ok = n > 0 && i + n <= text.size();
      for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
      if (ok && n >= 3) {  // no overlong forms, surrogates or code points past U+10FFFF
        const unsigned char d = static_cast<unsigned char>(text[i + 1]);
        ok = !(c == 0xe0 && d < 0xa0) && !(c == 0xed && d >= 0xa0) && !(c == 0xf0 && d < 0x90) && !(c == 0xf4 && d >= 0x90);
      }
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      return "not a text file: byte " + std::to_string(i) + " (" + hex + ", at line " + std::to_string(line) +
             ", column " + std::to_string(column) + ") is " + (c < 0x80 ? "a control character" : "not UTF-8") +
             "; inpipe's files are YAML text (UTF-8, no control characters but tab and line breaks)";
    }
    if (c == '\n') ++line, column = 0;
    i += n, ++column;
  }
  return "";
}

}  // namespace

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void Where::fail(const std::string& what_is_allowed) const {
  throw InputError(file, path, what_is_allowed);
}

void Where::spelled(const std::string& canonical, const std::string& given) const {
  if (spellings) spellings->add(file, key(canonical).path, key(given).path);
}

void Where::written(const std::string& given, const std::string& text) const {
  if (spellings) spellings->add_value(file, key(given).path, text);
}

namespace {

// Where each document of a YAML stream starts, as the parser reports it (nothing else is kept).
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

std::string at_mark(const YAML::Mark& m) {
  return "line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1);
}

}  // namespace

// The documents are counted first, by a parse that stops where yaml-cpp (0.7, Debian's) would loop:
// a document that starts with a token no value can start with (a top-level ',') is reported as an
// empty document without the token being consumed, so YAML::LoadAll would append empty documents
// until memory runs out. A document starting where the one before it started made no progress.
YAML::Node parse_document(const std::string& text, const std::string& file) {
  const std::string binary = binary_problem(text);
  if (!binary.empty()) throw InputError(file, "", binary);
  DocumentStarts docs;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(docs)) {
      const std::size_t n = docs.starts.size();
      if (n >= 2 && docs.starts[n - 1].pos == docs.starts[n - 2].pos) {
        const YAML::Mark& m = docs.starts[n - 1];
        const std::string token = m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size()
                                      ? "\"" + text.substr(static_cast<std::size_t>(m.pos), 1) + "\""
                                      : "this token";
        throw InputError(file, "", at_mark(m) + ": " + token +
                                       " cannot start a YAML value (expected a map, a list or a scalar)");
      }
    }
    if (docs.starts.size() > 1)
      throw InputError(file, "", "expected one YAML document, found " + std::to_string(docs.starts.size()));
    return docs.starts.empty() ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, "", at_mark(e.mark) + ": " + e.msg);
  }
}

Map::Map(const YAML::Node& node, Where where, std::vector<std::string> allowed)
    : where_(std::move(where)) {
  if (!node.IsMap()) where_.fail("expected a map with keys " + join(allowed) + ", got " + describe(node));
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) where_.fail("map keys must be plain strings");
    const std::string& key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      at(key).fail("unknown key; allowed keys are: " + join(allowed));
    if (!entries_.emplace(key, kv.second).second) at(key).fail("duplicate key; give each key once");
  }
}

const YAML::Node* Map::find(const std::string& key) const {
  const auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

const YAML::Node& Map::need(const std::string& key, const std::string& what) const {
  const YAML::Node* n = find(key);
  if (!n) at(key).fail("missing; " + what);
  return *n;
}

std::string Map::one_of(const std::vector<std::string>& keys) const {
  std::string given;
  for (const std::string& k : keys) {
    if (!find(k)) continue;
    if (!given.empty()) at(k).fail("both " + given + " and " + k + " are given; give only one of " + join(keys));
    given = k;
  }
  return given;
}

bool is_number(const YAML::Node& n) { return !plain_digits(n, number_pattern()).empty(); }

double to_double(const YAML::Node& n, const Where& w) {
  const std::string digits = plain_digits(n, number_pattern());
  double v = 0.0;
  if (digits.empty() && n.IsScalar() && n.Tag() == "?" && std::regex_match(n.Scalar(), non_finite_pattern()))
    w.fail("expected a finite number, got " + n.Scalar() + " (" +
           (n.Scalar().back() == 'N' || n.Scalar().back() == 'n' ? "not a number" : "infinite") + ")");
  if (digits.empty()) w.fail("expected a number, got " + describe(n));
  if (!parse_number(digits, v)) w.fail("number out of the range of a double: " + n.Scalar());
  return v;
}

long long to_integer(const YAML::Node& n, const Where& w, long long lo, long long hi) {
  static const std::regex pattern("[-+]?[0-9]+");
  const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long v = 0;
  const std::string digits = plain_digits(n, pattern);
  if (digits.empty()) w.fail("expected " + allowed + ", got " + describe(n));
  if (!parse_number(digits, v) || v < lo || v > hi) w.fail("must be " + allowed + ", got " + n.Scalar());
  return v;
}

std::uint64_t to_uint64(const YAML::Node& n, const Where& w) {
  static const std::regex pattern(R"(\+?[0-9]+)");
  const std::string allowed = "an integer in [0, 18446744073709551615]";
  std::uint64_t v = 0;
  const std::string digits = plain_digits(n, pattern);
  if (digits.empty()) w.fail("expected " + allowed + ", got " + describe(n));
  if (!parse_number(digits, v)) w.fail("must be " + allowed + ", got " + n.Scalar());
  return v;
}

std::string to_text(const YAML::Node& n, const Where& w) {
  if (!n.IsScalar()) w.fail("expected a string, got " + describe(n));
  return n.Scalar();
}

const Unit kDeg{"deg", M_PI, 180, "rad"};
const Unit kInch{"in", 254, 10000, "m"};
const UnitKeys kMeters{{"_m", si_unit("m")}};
const UnitKeys kMillimeters{{"_m", si_unit("m")}, {"_mm", {"mm", 1, 1000, "m"}}};
const UnitKeys kDiameter{{"_m", si_unit("m")}, {"_in", kInch}};
const UnitKeys kAngle{{"_deg", kDeg}, {"_rad", si_unit("rad")}};
const UnitKeys kRate{{"_deg_s", {"deg/s", M_PI, 180, "rad/s"}}, {"_rad_s", si_unit("rad/s")}};
const UnitKeys kSpeed{{"_mps", si_unit("m/s")}};
const UnitKeys kSeconds{{"_s", si_unit("s")}};
const UnitKeys kAcceleration{{"_mps2", si_unit("m/s^2")}};
const UnitKeys kTorque{{"_Nm", si_unit("N m")}};
const UnitKeys kPlain{{"", si_unit("")}};

std::string quantity(const Map& m, const std::string& base, const UnitKeys& units, const Range& range, double& si,
                     bool required) {
  std::vector<std::string> keys;
  for (const UnitKey& u : units) keys.push_back(base + u.suffix);
  const std::string given = m.one_of(keys);
  if (given.empty()) {
    if (required) m.where().fail("missing " + base + "; give one of " + join(keys));
    return given;
  }
  const Unit& unit = units[std::find(keys.begin(), keys.end(), given) - keys.begin()].unit;
  const YAML::Node& n = *m.find(given);
  const double v = unit.to_si(to_double(n, m.at(given)));
  if (!range.contains(v))
    m.at(given).fail("must be " + range.describe(unit) + ", got " + n.Scalar() +
                     (unit.name.empty() ? "" : " " + unit.name));
  si = v;
  // Checks after loading name the quantity in SI (height_m); the file may spell it otherwise.
  for (const std::string& k : keys) m.where().spelled(k, given);
  if (!unit.is_si()) m.where().written(given, n.Scalar() + " " + unit.name);
  return given;
}

void integer(const Map& m, const std::string& key, int lo, int hi, int& value) {
  if (const YAML::Node* n = m.find(key)) value = static_cast<int>(to_integer(*n, m.at(key), lo, hi));
}

std::string choice(const Map& m, const std::string& key, const std::vector<std::string>& allowed) {
  const std::string s = to_text(m.need(key), m.at(key));
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    m.at(key).fail("\"" + s + "\" is not allowed; allowed: " + join(allowed));
  return s;
}

std::string read_file(const std::string& path, const std::string& what, const std::string& context) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) throw InputError(path, "", "cannot open " + what + context);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
  return p.lexically_normal().string();
}

// Overlays `over` on a copy of `base`: a section present in both is merged key by key; anything
// else (a parameter {value, unit, source, note}, a list such as arm.modules, a name) replaces the
// base's node whole, so every parameter keeps the provenance of the file that set it.
YAML::Node overlay(const YAML::Node& base, const YAML::Node& over) {
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& o = kv.second;
    const bool section = o.IsMap() && !o["value"] && out[key] && out[key].IsMap() && !out[key]["value"];
    out[key] = section ? overlay(out[key], o) : YAML::Clone(o);
  }
  return out;
}


YAML::Node document_with_base(const std::string& path, const std::string& context,
                              const std::function<std::string(const std::string&, const std::string&)>& read,
                              const BaseChain& chain,
                              const std::function<void(YAML::Node& base, const std::string& base_file)>& check_base,
                              int depth) {
  YAML::Node doc = parse_document(read(path, context), path);
  if (!doc.IsMap() || !doc[chain.key]) return doc;
  const Where w{path, chain.key};
  if (depth >= kMaxBaseDepth)
    w.fail(chain.files + " may start from a base at most " + std::to_string(kMaxBaseDepth) +
           " deep (is there a cycle of " + chain.bases + "?)");
  const std::string base_file =
      resolve(std::filesystem::path(path).parent_path().string(), to_text(doc[chain.key], w));
  YAML::Node base = document_with_base(base_file, " (base of " + path + ")", read, chain, check_base, depth + 1);
  check_base(base, base_file);
  YAML::Node rest = YAML::Clone(doc);
  rest.remove(chain.key);
  return overlay(base, rest);
}

}  // namespace inpipe::config::detail
