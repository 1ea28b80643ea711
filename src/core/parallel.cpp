#include "inpipe/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "inpipe/core/error.hpp"

namespace inpipe {

int parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                 const ParallelProgress& progress) {
  check(threads >= 1, "parallel_for: at least one thread");
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0}, done{0};
  // The lowest index that threw so far (n: none). Only indices above it are skipped, so every
  // index below the lowest failing one runs, and which exception reaches the caller does not
  // depend on the threads.
  std::atomic<std::size_t> first_failed{n};
  std::vector<std::exception_ptr> errors(n);
  std::mutex mu;
  std::condition_variable finished;
  int running = workers;

  const auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) break;
      if (i > first_failed) break;  // every later index is higher still
      try {
        body(i);
      } catch (...) {
        errors[i] = std::current_exception();
        std::size_t f = first_failed;
        while (i < f && !first_failed.compare_exchange_weak(f, i)) {
        }
      }
      ++done;
    }
    const std::lock_guard<std::mutex> lock(mu);
    if (--running == 0) finished.notify_all();
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers));
  for (int k = 0; k < workers; ++k) pool.emplace_back(worker);
  if (progress.report) {
    std::unique_lock<std::mutex> lock(mu);
    while (!finished.wait_for(lock, progress.period, [&] { return running == 0; })) {
      lock.unlock();
      progress.report(done);
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);  // the lowest index that threw
  return workers;
}

}  // namespace inpipe
