#pragma once
// The fuzzing harnesses (tests/fuzz/README.md): one function per loader, each taking the bytes of
// one input. Bad input must come back as an inpipe::InputError (the CLI's exit 2); anything else
// that escapes (another exception, a crash, a sanitizer report) is a finding, and the harness
// aborts so that libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <string>

namespace inpipe_fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

int scenario(const std::uint8_t* data, std::size_t size);  // config::load_scenario_text, then its network validated
int robot(const std::uint8_t* data, std::size_t size);     // config::load_robot_file
int network(const std::uint8_t* data, std::size_t size);   // a pipes/*.yaml file through a scenario, validated
int study(const std::uint8_t* data, std::size_t size);     // config::load_study_file (the sweep's studies)
int mc_study(const std::uint8_t* data, std::size_t size);  // config::load_mc_study_file
int recipe(const std::uint8_t* data, std::size_t size);    // config::load_sediment_recipe_file, validated
int octree(const std::uint8_t* data, std::size_t size);    // obstacles::load_sediment_octree against a fixed recipe
int journal(const std::uint8_t* data, std::size_t size);   // study::read_journal (rows.csv), strict and resume
int meta(const std::uint8_t* data, std::size_t size);      // study::read_meta (shard.meta)

// How many inputs were refused with an InputError so far (the replay's summary).
extern std::size_t refused_count;

// The target of that name, or nullptr.
Target find_target(const std::string& name);

}  // namespace inpipe_fuzz
