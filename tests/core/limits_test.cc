#include "hsm/core/limits.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/config.h"
#include "hsm/core/error.h"

namespace hsm {
namespace {

using testing::ThrowsWith;

TEST(Limits, ComeFromTheConfigsLimitsSection) {
  const Config c = Config::Parse("limits:\n  max_memory_mb: 1500\n  max_image_pixels: 1000\n", "t");
  const Limits l = Limits::FromConfig(c);
  EXPECT_EQ(l.max_memory_mb, 1500);
  EXPECT_EQ(l.max_image_pixels, 1000);
  c.Finish();  // both keys were read
  const Limits d = Limits::FromConfig(Config());
  EXPECT_EQ(d.max_memory_mb, 0);  // the machine's share
  EXPECT_EQ(d.max_image_pixels, 1LL << 28);
}

TEST(Limits, BadValuesAndUnknownKeysAreConfigErrors) {
  EXPECT_THROW(Limits::FromConfig(Config::Parse("limits:\n  max_memory_mb: -1\n", "t")),
               ConfigError);
  EXPECT_THROW(Limits::FromConfig(Config::Parse("limits:\n  max_image_pixels: 0\n", "t")),
               ConfigError);
  const Config c = Config::Parse("limits:\n  max_memory: 10\n", "t");
  Limits::FromConfig(c);
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { c.Finish(); }, {"max_memory"}));
}

TEST(Limits, TheDefaultMemoryLimitIsAShareOfThisMachinesMemory) {
  const double mb = DefaultMemoryLimitMb();
  EXPECT_GT(mb, 100);
  EXPECT_LT(mb, 1e8);
  EXPECT_GT(ResidentMemoryMb(), 0.5);  // this test binary itself
  EXPECT_LT(ResidentMemoryMb(), mb);
}

TEST(Limits, CheckMemoryNamesWhatItDidAndTheKeyThatRaisesTheLimit) {
  const Limits saved = CurrentLimits();
  EXPECT_NO_THROW(CheckMemory("testing"));
  Limits tiny = saved;
  tiny.max_memory_mb = 0.001;
  SetLimits(tiny);
  EXPECT_EQ(MemoryLimitMb(), 0.001);
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] { CheckMemory("replaying x.jsonl"); },
      {"out of memory", "replaying x.jsonl", "limits.max_memory_mb", "--config"}));
  SetLimits(saved);
  EXPECT_NO_THROW(CheckMemory("testing"));
}

}  // namespace
}  // namespace hsm
