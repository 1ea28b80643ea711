#pragma once
// Errors the project distinguishes.
//  - InputError: the user's input is wrong (file, key path, what is allowed). The CLI exits 2.
//  - Anything else that escapes is our own bug. The CLI exits 1.
// Physical failures are never exceptions: they are outcomes recorded by the monitor.
#include <stdexcept>
#include <string>

namespace inpipe {

class InputError : public std::runtime_error {
 public:
  // file: the file the value came from ("<embedded default>" or "<command line>" when there is none)
  // key_path: dotted path of the offending entry, e.g. "pipe.inner_diameter_m"
  // what_is_allowed: the message, which must say what is allowed
  // what() is "FILE: KEY.PATH: MESSAGE", or "FILE: MESSAGE" when key_path is empty.
  InputError(std::string file, std::string key_path, std::string what_is_allowed);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string file_, key_path_, detail_;
};

// Checks an internal invariant; throws std::logic_error (exit code 1) when it fails.
void check(bool condition, const char* what);

}  // namespace inpipe
