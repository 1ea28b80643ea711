// libFuzzer's entry point for the harness named by INPIPE_FUZZ_TARGET (one executable per harness).
#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return inpipe_fuzz::INPIPE_FUZZ_TARGET(data, size);
}
