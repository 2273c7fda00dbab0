// The task pool: every index once, on several threads, exceptions passed on.

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "vmnav/core/parallel_for.h"

using namespace vmnav;

TEST(ParallelFor, EveryIndexExactlyOnce) {
  for (unsigned threads : {0u, 1u, 2u, 4u, 16u}) {
    for (std::size_t n : {0u, 1u, 7u, 100u}) {
      std::vector<std::atomic<int>> hits(n);
      parallelFor(n, threads, [&](std::size_t i) { ++hits[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i], 1) << threads << " threads, n " << n << ", i " << i;
    }
  }
}

TEST(ParallelFor, UsesSeveralThreadsAndTheCallerAloneForOne) {
  std::mutex m;
  std::set<std::thread::id> ids;
  parallelFor(64, 4, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_GT(ids.size(), 1u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);  // workers, not the caller
  ids.clear();
  parallelFor(8, 1, [&](std::size_t) { ids.insert(std::this_thread::get_id()); });
  EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ParallelFor, TheFirstExceptionIsRethrownAfterAllStopped) {
  std::atomic<int> running{0}, done{0};
  EXPECT_THROW(parallelFor(1000, 4,
                           [&](std::size_t i) {
                             ++running;
                             if (i == 10) throw std::runtime_error("index 10");
                             ++done;
                             --running;
                           }),
               std::runtime_error);
  EXPECT_LT(done.load(), 1000);  // stopped taking indices
  EXPECT_THROW(parallelFor(3, 1, [](std::size_t i) { if (i == 2) throw std::logic_error("x"); }), std::logic_error);
}
