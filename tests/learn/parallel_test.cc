#include "hsm/learn/parallel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/test_util.h"

namespace hsm::learn {
namespace {

TEST(ParallelFor, RunsEveryJobOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 16}) {
    std::vector<int> runs(37, 0);
    ParallelFor(37, threads, [&](int i) { runs[i] += i + 1; });
    for (int i = 0; i < 37; ++i) EXPECT_EQ(runs[i], i + 1) << threads;
  }
  ParallelFor(0, 4, [](int) { FAIL(); });
}

TEST(ParallelFor, JobsOverlapInTime) {
  // Two sleeping jobs on two threads take about one sleep, not two.
  const auto t0 = std::chrono::steady_clock::now();
  ParallelFor(2, 2, [](int) { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 0.19);
}

TEST(ParallelFor, RethrowsTheLowestFailedJob) {
  EXPECT_TRUE(hsm::testing::ThrowsWith<std::runtime_error>(
      [] {
        ParallelFor(8, 1, [](int i) {
          if (i >= 3) throw std::runtime_error("job " + std::to_string(i));
        });
      },
      {"job 3"}));
  // With threads: job 1 fails later or is skipped; the lowest failed job's error wins.
  EXPECT_TRUE(hsm::testing::ThrowsWith<std::runtime_error>(
      [] {
        ParallelFor(2, 2, [](int i) {
          if (i == 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
          throw std::runtime_error("job " + std::to_string(i));
        });
      },
      {"job 0"}));
}

}  // namespace
}  // namespace hsm::learn
