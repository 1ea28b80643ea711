// parallel_for: every index runs exactly once on any number of threads; a throwing body stops
// further indices and its exception (the lowest index's) reaches the caller; progress is reported
// on the calling thread and never goes backwards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "inpipe/core/parallel.hpp"

namespace {

using inpipe::parallel_for;

TEST(ParallelFor, EveryIndexOnceOnAnyNumberOfThreads) {
  for (const int threads : {1, 2, 3, 8}) {
    const std::size_t n = 257;
    std::vector<std::atomic<int>> runs(n);
    std::vector<double> out(n, 0.0);
    const int used = parallel_for(n, threads, [&](std::size_t i) {
      ++runs[i];
      out[i] = static_cast<double>(i) * 0.5;  // stored by index
    });
    EXPECT_EQ(used, threads) << threads;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(runs[i], 1) << "index " << i << " on " << threads << " threads";
      EXPECT_EQ(out[i], static_cast<double>(i) * 0.5);
    }
  }
}

TEST(ParallelFor, WorkersAreClampedToTheIndices) {
  std::atomic<int> calls{0};
  EXPECT_EQ(parallel_for(0, 4, [&](std::size_t) { ++calls; }), 1);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(parallel_for(3, 16, [&](std::size_t) { ++calls; }), 3);
  EXPECT_EQ(calls, 3);
  EXPECT_THROW(parallel_for(3, 0, [](std::size_t) {}), std::logic_error);
}

TEST(ParallelFor, OneThreadStopsAtTheFirstThrow) {
  std::vector<std::size_t> ran;
  try {
    parallel_for(10, 1, [&](std::size_t i) {
      ran.push_back(i);
      if (i == 3 || i == 6) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "index 3");
  }
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(ParallelFor, TheLowestThrowingIndexIsRethrown) {
  // Every body from index 5 on throws. Only indices above a failed one are skipped, so index 5
  // always runs whichever worker reaches a higher one first, and its exception reaches the caller.
  for (int round = 0; round < 20; ++round) {
    std::atomic<bool> five_ran{false};
    try {
      parallel_for(40, 3, [&](std::size_t i) {
        if (i == 5) five_ran = true;
        if (i >= 5) throw std::runtime_error("index " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      ASSERT_TRUE(five_ran);
      EXPECT_EQ(std::string(e.what()), "index 5");
    }
  }
}

TEST(ParallelFor, ProgressOnTheCallingThreadNeverGoesBack) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::size_t> seen;
  bool other_thread = false;
  inpipe::ParallelProgress p;
  p.period = std::chrono::milliseconds(1);
  p.report = [&](std::size_t done) {
    other_thread |= std::this_thread::get_id() != caller;
    seen.push_back(done);
  };
  parallel_for(
      30, 2, [](std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }, p);
  EXPECT_FALSE(other_thread);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_LE(seen[k], 30u);
    if (k > 0) {
      EXPECT_GE(seen[k], seen[k - 1]);
    }
  }
}

}  // namespace
