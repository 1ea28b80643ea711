#include "inpipe/config/scenario.hpp"

#include <cctype>

namespace inpipe::config {

void KeySpellings::add(const std::string& file, const std::string& canonical, const std::string& given) {
  if (canonical != given) given_[{file, canonical}] = given;
}

std::string KeySpellings::as_given(const std::string& file, const std::string& key_path) const {
  if (given_.empty()) return key_path;
  std::string out;
  std::size_t i = 0;
  while (i < key_path.size()) {
    // The next component: ".key", "[i]" or the leading key.
    std::size_t end = key_path.find_first_of(".[", i + 1);
    if (end == std::string::npos) end = key_path.size();
    out += key_path.substr(i, end - i);
    const auto it = given_.find({file, out});
    if (it != given_.end()) out = it->second;
    i = end;
  }
  return out;
}

void KeySpellings::add_value(const std::string& file, const std::string& given, const std::string& text) {
  text_[{file, given}] = text;
}

namespace {
// `text` occurs in `s` as a whole number with its unit (not as the tail of a longer number).
bool quotes(const std::string& s, const std::string& text) {
  for (std::size_t at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) {
    const char before = at == 0 ? ' ' : s[at - 1];
    const char after = at + text.size() < s.size() ? s[at + text.size()] : ' ';
    if (!std::isdigit(static_cast<unsigned char>(before)) && before != '.' && before != '-' &&
        !std::isalnum(static_cast<unsigned char>(after)))
      return true;
  }
  return false;
}
}  // namespace

InputError KeySpellings::as_given(const InputError& e) const {
  const std::string key = as_given(e.file(), e.key_path());
  const auto it = text_.find({e.file(), key});
  // Messages state SI values; some also state the file's unit (network::validate: "0.3556 m = 14 in").
  if (it == text_.end() || quotes(e.detail(), it->second)) return InputError(e.file(), key, e.detail());
  return InputError(e.file(), key, e.detail() + " (given as " + it->second + ")");
}

std::string to_string(FlowDirection d) { return d == FlowDirection::against ? "against" : "with"; }
std::string to_string(WallModel w) { return w == WallModel::analytic ? "analytic" : "mesh"; }
std::string to_string(ContactSolver c) { return c == ContactSolver::direct ? "direct" : "bullet"; }

std::string to_string(RescueMode m) {
  switch (m) {
    case RescueMode::off: return "off";
    case RescueMode::reactive: return "reactive";
    case RescueMode::predictive: return "predictive";
  }
  return "?";
}

std::string to_string(InsertionMode m) {
  switch (m) {
    case InsertionMode::off: return "off";
    case InsertionMode::insert: return "insert";
    case InsertionMode::extract: return "extract";
  }
  return "?";
}

std::string to_string(InsertionFold f) { return f == InsertionFold::every_arm ? "every_arm" : "lower_arms"; }

std::string to_string(Localization l) {
  switch (l) {
    case Localization::ground_truth: return "ground_truth";
    case Localization::odometry: return "odometry";
    case Localization::fused: return "fused";
  }
  return "unknown";
}

}  // namespace inpipe::config
