#pragma once
// The project's one thread pool: body(i) for every index in [0, n) on a few worker threads, each
// taking the next index not yet started. Callers store results by index, so the result does not
// depend on the number of threads or on which worker ran what (DESIGN habit 7).
#include <chrono>
#include <cstddef>
#include <functional>

namespace inpipe {

struct ParallelProgress {
  // Called on the calling thread about every `period` while the workers run, with the number of
  // bodies finished so far (for a progress line); never called when empty.
  std::function<void(std::size_t done)> report;
  std::chrono::milliseconds period{250};
};

// Runs body(i) for i in [0, n) on min(threads, n) workers (at least one). When a body throws, no
// index above it is started (indices below it still run); once every worker has stopped, the
// exception of the lowest index that threw is rethrown: the same one on any number of threads.
// Returns the number of workers used. threads < 1 is a bug (std::logic_error).
int parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                 const ParallelProgress& progress = {});

}  // namespace inpipe
