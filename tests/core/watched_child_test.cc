#include "hsm/core/watched_child.h"

#include <gtest/gtest.h>

#include <csignal>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace hsm {
namespace {

TEST(WatchedChild, WhatTheWorkReturnsComesBackWhole) {
  const std::string big(3'000'000, 'x');  // more than a pipe holds at once
  const WatchedChildResult r = RunInWatchedChild([&] { return big + "end"; }, {}, "test");
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.output.size(), big.size() + 3);
  EXPECT_EQ(r.output.substr(r.output.size() - 3), "end");
}

TEST(WatchedChild, AnExceptionOrAnAllocationFailureIsToldApart) {
  const WatchedChildResult threw = RunInWatchedChild(
      []() -> std::string { throw std::runtime_error("bad record 3"); }, {}, "test");
  EXPECT_TRUE(threw.threw);
  EXPECT_EQ(threw.exception, "bad record 3");
  EXPECT_FALSE(threw.ok());
  const WatchedChildResult oom =
      RunInWatchedChild([]() -> std::string { throw std::bad_alloc(); }, {}, "test");
  EXPECT_TRUE(oom.out_of_memory);
}

TEST(WatchedChild, ACrashALoopOrTooMuchMemoryEndsTheChildNotThisProcess) {
  const WatchedChildResult crash = RunInWatchedChild(
      []() -> std::string {
        std::raise(SIGSEGV);
        return "";
      },
      {}, "test");
  EXPECT_FALSE(crash.ok());
  EXPECT_TRUE(crash.signal == SIGSEGV || crash.exit_code != 0) << crash.Crash();
  WatchedChildLimits quick;
  quick.seconds = 0.3;
  const WatchedChildResult loop = RunInWatchedChild(
      []() -> std::string {
        volatile long spins = 0;
        for (;;) spins = spins + 1;
      },
      quick, "test");
  EXPECT_TRUE(loop.over_time);
  WatchedChildLimits small;
  small.memory_mb = 100;
  const WatchedChildResult greedy = RunInWatchedChild(
      []() -> std::string {
        std::vector<std::vector<char>> hold;
        for (;;) hold.emplace_back(16 << 20, 'x');  // touched: resident
      },
      small, "test");
  EXPECT_TRUE(greedy.over_memory || greedy.out_of_memory);
  EXPECT_FALSE(greedy.ok());
}

}  // namespace
}  // namespace hsm
