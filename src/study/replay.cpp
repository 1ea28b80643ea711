#include "replay.hpp"

#include <filesystem>
#include <system_error>

#include "inpipe/core/text.hpp"

namespace inpipe::study {

std::string inpipe_binary() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "inpipe";
  const fs::path cand = exe.parent_path().parent_path() / "inpipe";
  if (!fs::exists(cand, ec)) return "inpipe";
  const fs::path rel = fs::relative(cand, fs::current_path(ec), ec);
  return ec || rel.empty() ? cand.string() : rel.string();
}

std::string replay_command(const std::string& inpipe, const std::string& scenario, const std::string& out) {
  return inpipe + " run " + sh_word(scenario) + " --out " + sh_word(out);
}

}  // namespace inpipe::study
