#include "core/slam/rbpf/parallel_for.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace mwf::slam::rbpf {
namespace {

// Every index runs once, on a worker numbered below the thread count, and each worker's indices
// increase; 0 or a negative thread count runs everything on the calling thread.
TEST(ParallelFor, RunsEveryIndexOnceWithIncreasingIndicesPerWorker) {
  for (int threads : {-1, 0, 1, 2, 3, 8}) {
    const std::size_t n = 1000;
    std::vector<int> runs(n, 0);
    std::vector<std::vector<std::size_t>> per_worker(static_cast<std::size_t>(std::max(threads, 1)));
    std::mutex m;
    ParallelFor(n, threads, [&](std::size_t i, int worker) {
      std::lock_guard<std::mutex> lock(m);
      ASSERT_GE(worker, 0);
      ASSERT_LT(worker, std::max(threads, 1));
      ++runs[i];
      per_worker[static_cast<std::size_t>(worker)].push_back(i);
    });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i], 1) << threads << " threads, index " << i;
    for (const auto& w : per_worker)
      for (std::size_t k = 1; k < w.size(); ++k) ASSERT_LT(w[k - 1], w[k]) << threads << " threads";
  }
}

// When several indices throw, the exception of the lowest is rethrown, on any thread count.
TEST(ParallelFor, RethrowsTheLowestIndexException) {
  for (int threads : {1, 2, 4}) {
    try {
      ParallelFor(100, threads, [](std::size_t i, int) {
        if (i % 7 == 3) throw std::runtime_error("index " + std::to_string(i));
      });
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "index 3") << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace mwf::slam::rbpf
