#include "inpipe/analysis/plot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"

namespace inpipe::analysis {
namespace {

namespace fs = std::filesystem;

}  // namespace

void require_gnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / "gnuplot").c_str(), X_OK) == 0) return;
  throw InputError("<command line>", "--plot",
                   "needs gnuplot, which is not on PATH; install the Debian package gnuplot-nox "
                   "(apt-get install gnuplot-nox, or scripts/install-deps.sh)");
}

void write_plot_file(const std::string& dir, const std::string& name, const std::string& text) {
  const fs::path p = fs::path(dir) / name;
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.good()) throw InputError(p.string(), "--plot", "cannot write this file");
}

void run_gnuplot(const std::string& dir, const std::string& script_name, const std::string& script,
                 const std::vector<std::string>& png_names) {
  write_plot_file(dir, script_name, script);
  std::error_code ec;
  for (const auto& png : png_names) fs::remove(fs::path(dir) / png, ec);  // a stale PNG proves nothing
  const std::string cmd = "cd " + sh_word(dir) + " && gnuplot " + sh_word(script_name);
  const int status = std::system(cmd.c_str());
  if (status != 0) throw std::runtime_error("gnuplot failed on " + (fs::path(dir) / script_name).string());
  for (const auto& png : png_names) {
    const fs::path p = fs::path(dir) / png;
    if (!fs::exists(p, ec) || fs::file_size(p, ec) == 0)
      throw std::runtime_error("gnuplot ran but did not write " + p.string());
  }
}

}  // namespace inpipe::analysis
