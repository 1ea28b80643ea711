// The fuzzing harnesses (targets.hpp). Loaders that read a file get the input written to a file
// in a directory of this process's own, removed when the process ends.
#include "targets.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/config/mc_study.hpp"
#include "inpipe/config/study.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/network/network.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe_fuzz {

std::size_t refused_count = 0;

namespace {

namespace fs = std::filesystem;

// The repository's files the harnesses resolve relative paths against (robot files of scenarios,
// base scenarios of studies) and the recipe the octree harness checks against.
const std::string kSource = INPIPE_SOURCE_DIR;

// Runs one input through `load`. An InputError is the right answer to bad input; anything else is
// a finding. Returns 0 (libFuzzer's "keep going"); refusals are counted for the replay's summary.
template <class Load>
int guarded(const char* target, Load&& load) {
  try {
    load();
  } catch (const inpipe::InputError& e) {
    ++refused_count;
    if (std::getenv("INPIPE_FUZZ_VERBOSE")) std::fprintf(stderr, "  refused: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz %s: not an InputError but %s\n", target, e.what());
    std::abort();
  }
  return 0;
}

std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// This process's scratch directory, removed at exit: INPIPE_FUZZ_SCRATCH if set (ctest's fixed-seed
// runs set one per harness), else one named by the process id. Its path is in the loaders' messages,
// and libFuzzer learns from the strings the code compares, so a path that changed from run to run
// would change which inputs a "fixed" seed tries; ctest's runs give the same path every time.
fs::path scratch_dir() {
  if (const char* d = std::getenv("INPIPE_FUZZ_SCRATCH"); d && *d) return fs::absolute(d);
  return fs::temp_directory_path() / ("inpipe-fuzz-" + std::to_string(::getpid()));
}

class Scratch {
 public:
  Scratch() : dir_(scratch_dir()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);  // what an earlier run left (a run ended by a crash does not clean up)
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Writes the input to dir/name and returns its path.
  std::string file(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                              static_cast<std::streamsize>(size));
    return p.string();
  }
  const fs::path& dir() const { return dir_; }
  // Where an input that lives in the repository's directory `sub` (e.g. "benches/studies") is
  // written: a copy of the repository made of links, whose directories along `sub` are real ones
  // (made once), so that the input's relative paths (base_study: default.yaml, ../scenarios/...)
  // resolve as they would beside the repository's own files.
  std::string beside(const std::string& sub, const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const fs::path to = dir_ / "repo" / sub;
    if (!made_.count(sub)) link_repo(sub), made_.insert(sub);
    const fs::path p = to / name;
    if (fs::is_symlink(p)) std::abort();  // never write through a link into the repository
    return file(fs::relative(p, dir_).string(), data, size);
  }

 private:
  void link_repo(const std::string& sub) const {
    fs::path from = kSource, to = dir_ / "repo";
    fs::create_directories(to);
    for (const auto& part : fs::path(sub)) {
      for (const auto& e : fs::directory_iterator(from)) {
        const fs::path link = to / e.path().filename();
        if (e.path().filename() != part && !fs::exists(fs::symlink_status(link))) fs::create_symlink(e.path(), link);
      }
      from /= part, to /= part;
      fs::create_directories(to);
    }
    for (const auto& e : fs::directory_iterator(from)) {
      const fs::path link = to / e.path().filename();
      if (!fs::exists(fs::symlink_status(link))) fs::create_symlink(e.path(), link);
    }
  }

  fs::path dir_;
  mutable std::set<std::string> made_;
};

const Scratch& scratch() {
  static const Scratch s;
  return s;
}

// The identity of a study whose rows have every field type (store.hpp), 1000 trials.
inpipe::study::StudyIdentity rows_identity() {
  using inpipe::study::FieldType;
  inpipe::study::StudyIdentity id;
  id.format = "inpipe-fuzz-shard 1";
  id.program = "fuzz";
  id.name = "fuzz";
  id.file = "fuzz.yaml";
  id.hash = "0123456789abcdef";
  id.trials = 1000;
  id.columns = "trial,seed,value,outcome,detail";
  id.types = {FieldType::integer, FieldType::integer, FieldType::number, FieldType::word, FieldType::text};
  return id;
}

}  // namespace

int scenario(const std::uint8_t* data, std::size_t size) {
  return guarded("scenario", [&] {
    const inpipe::config::Scenario s =
        inpipe::config::load_scenario_text(text(data, size), "fuzz.yaml", kSource + "/benches/scenarios");
    if (s.network) inpipe::network::validate(*s.network, "fuzz.yaml", "network");
  });
}

int robot(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch().beside("robots", "fuzz_robot.yaml", data, size);
  return guarded("robot", [&] { inpipe::config::load_robot_file(path); });
}

int network(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch().beside("pipes", "fuzz_network.yaml", data, size);
  return guarded("network", [&] {
    const inpipe::config::Scenario s = inpipe::config::load_scenario_text(
        "name: fuzz\nrobot: {file: " + kSource + "/robots/smartcrawler.yaml}\nnetwork: {file: " + path + "}\n",
        "fuzz.yaml", scratch().dir().string());
    if (s.network) inpipe::network::validate(*s.network, path, "");
  });
}

int study(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch().beside("benches/studies", "fuzz_study.yaml", data, size);
  return guarded("study", [&] { inpipe::config::load_study_file(path); });
}

int mc_study(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch().beside("benches/studies", "fuzz_mc_study.yaml", data, size);
  return guarded("mc_study", [&] { inpipe::config::load_mc_study_file(path); });
}

int recipe(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch().beside("obstacles", "fuzz_recipe.yaml", data, size);
  return guarded("recipe", [&] {
    const inpipe::config::SedimentPlacement p = inpipe::config::load_sediment_recipe_file(path);
    // The recipe in the 14 in pipe the repository's recipes are made for.
    inpipe::obstacles::validate(p.recipe, path, "sediment");
  });
}

int octree(const std::uint8_t* data, std::size_t size) {
  static const inpipe::config::SedimentPlacement placement =
      inpipe::config::load_sediment_recipe_file(kSource + "/obstacles/mound_15mm_14in.yaml");
  const std::string path = scratch().file("octree.bt", data, size);
  return guarded("octree",
                 [&] { inpipe::obstacles::load_sediment_octree(path, placement.recipe, placement.recipe_file, "octree"); });
}

int journal(const std::uint8_t* data, std::size_t size) {
  using namespace inpipe::study;
  const ShardMeta m{rows_identity(), Shard{}};
  const fs::path dir = scratch().dir() / "journal";
  fs::create_directories(dir);
  const auto write = [&] {
    std::ofstream(dir / kRowsName, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  };
  write();
  guarded("journal", [&] { read_journal(dir, m, JournalMode::strict); });
  write();
  return guarded("journal", [&] {
    // What resume keeps must read back as it was, with nothing discarded.
    const Journal j = read_journal(dir, m, JournalMode::resume);
    const Journal again = read_journal(dir, m, JournalMode::strict);
    if (again.rows != j.rows) {
      std::fprintf(stderr, "fuzz journal: the rewritten journal reads back different rows\n");
      std::abort();
    }
  });
}

int meta(const std::uint8_t* data, std::size_t size) {
  using namespace inpipe::study;
  const fs::path dir = scratch().dir() / "meta";
  fs::create_directories(dir);
  std::ofstream(dir / kMetaName, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return guarded("meta", [&] {
    StudyIdentity expect;
    expect.format = "inpipe-monte-carlo-shard 2";
    expect.program = "monte_carlo";
    const ShardMeta m = read_meta(dir, expect);
    // What was read writes back to a file that reads the same.
    std::ofstream(dir / kMetaName, std::ios::binary | std::ios::trunc) << meta_text(m);
    if (meta_text(read_meta(dir, expect)) != meta_text(m)) {
      std::fprintf(stderr, "fuzz meta: shard.meta does not read back as written\n");
      std::abort();
    }
  });
}

Target find_target(const std::string& name) {
  if (name == "scenario") return scenario;
  if (name == "robot") return robot;
  if (name == "network") return network;
  if (name == "study") return study;
  if (name == "mc_study") return mc_study;
  if (name == "recipe") return recipe;
  if (name == "octree") return octree;
  if (name == "journal") return journal;
  if (name == "meta") return meta;
  return nullptr;
}

}  // namespace inpipe_fuzz
