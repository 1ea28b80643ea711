#include "files.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "inpipe/core/error.hpp"

namespace inpipe::study {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.good()) throw InputError(p.string(), "--out", "cannot write this file");
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) throw InputError(p.string(), "--out", "cannot write this file: " + ec.message());
}

void make_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir.string(), "--out", "cannot create this directory");
}

}  // namespace inpipe::study
