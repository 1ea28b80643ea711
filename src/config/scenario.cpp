#include "config/scenario.hpp"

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

InputError KeySpellings::as_given(const InputError& e) const {
  return InputError(e.file(), as_given(e.file(), e.key_path()), e.detail());
}

std::string to_string(FlowDirection d) { return d == FlowDirection::against ? "against" : "with"; }

std::string to_string(RescueMode m) {
  switch (m) {
    case RescueMode::off: return "off";
    case RescueMode::reactive: return "reactive";
    case RescueMode::predictive: return "predictive";
  }
  return "?";
}

std::string to_string(Localization l) { return l == Localization::odometry ? "odometry" : "ground_truth"; }

}  // namespace inpipe::config
