#pragma once
// Deterministic random numbers that do not depend on the standard library's implementation:
// splitmix64 for seed derivation, xoshiro256** for streams, Box-Muller for normals.
// Same seed -> same numbers on every platform and thread count.
#include <cstdint>

namespace inpipe {

// Derives an independent seed for a named stream (stream ids are small constants, see below)
// from a base seed, e.g. the run seed and the "imu noise" stream.
std::uint64_t derive_seed(std::uint64_t base_seed, std::uint64_t stream_id);

enum class RngStream : std::uint64_t { imu_noise = 1, encoder_noise = 2, initial_state = 3 };

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next_u64();
  double uniform01();          // in [0, 1)
  double normal(double mean, double stddev);

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace inpipe
