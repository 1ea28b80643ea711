// Runs files through a harness without libFuzzer, with any compiler: `fuzz_replay TARGET PATH...`,
// each PATH a file or a directory (its files, recursively, in name order). The seed corpus and the
// regression inputs run this way in every build (ctest label fuzz-replay). Exit 0 when every input
// was answered (loaded or refused with an InputError); a finding aborts; a missing path or no input
// at all is exit 1, so that a wrong path cannot pass.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "targets.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET PATH...\n");
    return 1;
  }
  const inpipe_fuzz::Target target = inpipe_fuzz::find_target(argv[1]);
  if (!target) {
    std::fprintf(stderr, "fuzz_replay: no harness named %s\n", argv[1]);
    return 1;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      std::fprintf(stderr, "fuzz_replay: %s: no such file or directory\n", argv[i]);
      return 1;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "fuzz_replay: no inputs\n");
    return 1;
  }
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (std::getenv("INPIPE_FUZZ_VERBOSE")) std::fprintf(stderr, "fuzz_replay %s: %s\n", argv[1], f.string().c_str());
    target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz_replay %s: %zu inputs answered: %zu loaded, %zu refused with an InputError\n", argv[1],
              files.size(), files.size() - inpipe_fuzz::refused_count, inpipe_fuzz::refused_count);
  return 0;
}
