#include "core/error.hpp"

namespace inpipe {

InputError::InputError(std::string file, std::string key_path, std::string what_is_allowed)
    : std::runtime_error(file + ": " + key_path + ": " + what_is_allowed),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      detail_(std::move(what_is_allowed)) {}

void check(bool condition, const char* what) {
  if (!condition) throw std::logic_error(std::string("internal check failed: ") + what);
}

}  // namespace inpipe
