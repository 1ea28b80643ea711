#include "inpipe/core/error.hpp"

namespace inpipe {

namespace {
// "FILE: KEY.PATH: MESSAGE", or "FILE: MESSAGE" when there is no key path (a file that cannot be
// opened or parsed as a whole).
std::string input_error_text(const std::string& file, const std::string& key_path, const std::string& message) {
  return file + ": " + (key_path.empty() ? std::string() : key_path + ": ") + message;
}
}  // namespace

InputError::InputError(std::string file, std::string key_path, std::string what_is_allowed)
    : std::runtime_error(input_error_text(file, key_path, what_is_allowed)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      detail_(std::move(what_is_allowed)) {}

void check(bool condition, const char* what) {
  if (!condition) throw std::logic_error(std::string("internal check failed: ") + what);
}

}  // namespace inpipe
