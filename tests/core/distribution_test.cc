#include "hsm/core/distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm {
namespace {

using testing::ThrowsWith;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Normalize ------------------------------------------------------------------------------

TEST(Normalize, ScalesToSumOneAndReturnsTheOldSum) {
  std::vector<double> p = {1, 3};
  EXPECT_DOUBLE_EQ(Normalize(p), 4.0);
  EXPECT_DOUBLE_EQ(p[0], 0.25);
  EXPECT_DOUBLE_EQ(p[1], 0.75);
}

TEST(Normalize, ZeroSumGivesUniform) {
  std::vector<double> p = {0, 0, 0, 0};
  EXPECT_EQ(Normalize(p), 0.0);
  for (double v : p) EXPECT_DOUBLE_EQ(v, 0.25);
}

TEST(Normalize, NegativeSumGivesUniform) {
  std::vector<double> p = {-1, -1};
  EXPECT_DOUBLE_EQ(Normalize(p), -2.0);
  EXPECT_DOUBLE_EQ(p[0], 0.5);
  EXPECT_DOUBLE_EQ(p[1], 0.5);
}

TEST(Normalize, NotFiniteSumGivesUniform) {
  std::vector<double> nan = {1, kNaN, 2};
  EXPECT_TRUE(std::isnan(Normalize(nan)));
  for (double v : nan) EXPECT_DOUBLE_EQ(v, 1.0 / 3);
  std::vector<double> inf = {kInf, 1};
  EXPECT_EQ(Normalize(inf), kInf);
  EXPECT_DOUBLE_EQ(inf[0], 0.5);
  EXPECT_DOUBLE_EQ(inf[1], 0.5);
}

TEST(Uniform, HasKEqualEntries) {
  const Distribution u = Uniform(6);
  ASSERT_EQ(u.size(), 6u);
  for (double v : u) EXPECT_DOUBLE_EQ(v, 1.0 / 6);
}

// ---- NormalizeLog ---------------------------------------------------------------------------

TEST(NormalizeLog, IsSoftmax) {
  std::vector<double> p = {std::log(1.0), std::log(3.0)};
  NormalizeLog(p);
  EXPECT_NEAR(p[0], 0.25, 1e-15);
  EXPECT_NEAR(p[1], 0.75, 1e-15);
}

TEST(NormalizeLog, LargeLogValuesDoNotOverflow) {
  std::vector<double> p = {1000.0, 1000.0 + std::log(3.0)};
  NormalizeLog(p);
  EXPECT_NEAR(p[0], 0.25, 1e-12);
  EXPECT_NEAR(p[1], 0.75, 1e-12);
  std::vector<double> q = {-2000.0, -2000.0 + std::log(3.0)};
  NormalizeLog(q);
  EXPECT_NEAR(q[0], 0.25, 1e-12);
  EXPECT_NEAR(q[1], 0.75, 1e-12);
}

TEST(NormalizeLog, MinusInfinityIsProbabilityZero) {
  std::vector<double> p = {-kInf, 0.0, std::log(4.0)};
  NormalizeLog(p);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_NEAR(p[1], 0.2, 1e-15);
  EXPECT_NEAR(p[2], 0.8, 1e-15);
}

TEST(NormalizeLog, AllMinusInfinityGivesUniform) {
  std::vector<double> p = {-kInf, -kInf, -kInf, -kInf};
  NormalizeLog(p);
  for (double v : p) EXPECT_DOUBLE_EQ(v, 0.25);
}

// ---- Entropy, Argmax ------------------------------------------------------------------------

TEST(Entropy, OfUniformIsLnK) {
  EXPECT_NEAR(Entropy(Uniform(2)), std::log(2.0), 1e-15);
  EXPECT_NEAR(Entropy(Uniform(6)), std::log(6.0), 1e-15);
  EXPECT_NEAR(Entropy(Uniform(12)), std::log(12.0), 1e-14);
}

TEST(Entropy, ZeroLogZeroIsZero) {
  EXPECT_EQ(Entropy(std::vector<double>{1, 0, 0}), 0.0);
  // -(0.25 ln 0.25 + 0.75 ln 0.75) = 0.562335...
  EXPECT_NEAR(Entropy(std::vector<double>{0.25, 0, 0.75}), 0.5623351446188083, 1e-15);
}

TEST(Argmax, ReturnsTheFirstMaximum) {
  EXPECT_EQ(Argmax(std::vector<double>{0.1, 0.5, 0.4}), 1);
  EXPECT_EQ(Argmax(std::vector<double>{0.4, 0.2, 0.4}), 0);
}

// ---- ApplyFloor -----------------------------------------------------------------------------

TEST(ApplyFloor, RaisesSmallEntriesToTheFloorExactly) {
  std::vector<double> p = {1, 0, 0};
  ApplyFloor(p, 0.1);
  // The two zeros take 0.1 each; the rest keeps 1 - 0.2.
  EXPECT_NEAR(p[0], 0.8, 1e-15);
  EXPECT_NEAR(p[1], 0.1, 1e-15);
  EXPECT_NEAR(p[2], 0.1, 1e-15);
}

TEST(ApplyFloor, RepeatsWhenScalingPushesAnotherEntryBelowTheFloor) {
  // 0.12 is above the floor at first, but scaling by (1 - 0.2) / 1 gives 0.096 < 0.1.
  std::vector<double> p = {0.88, 0.12, 0, 0};
  ApplyFloor(p, 0.1);
  EXPECT_NEAR(p[0], 0.7, 1e-12);
  EXPECT_NEAR(p[1], 0.1, 1e-12);
  EXPECT_NEAR(p[2], 0.1, 1e-12);
  EXPECT_NEAR(p[3], 0.1, 1e-12);
}

TEST(ApplyFloor, AFloorOfOneOverKOrMoreGivesUniform) {
  std::vector<double> p = {0.9, 0.1};
  ApplyFloor(p, 0.5);
  EXPECT_EQ(p, (std::vector<double>{0.5, 0.5}));
}

TEST(ApplyFloor, LeavesADistributionAboveTheFloorUnchanged) {
  std::vector<double> p = {0.5, 0.3, 0.2};
  ApplyFloor(p, 0.1);
  EXPECT_EQ(p, (std::vector<double>{0.5, 0.3, 0.2}));
}

TEST(ApplyFloor, ZeroFloorIsANoOp) {
  std::vector<double> p = {1, 0};
  ApplyFloor(p, 0.0);
  EXPECT_EQ(p, (std::vector<double>{1, 0}));
}

// ---- CheckDistribution ----------------------------------------------------------------------

TEST(CheckDistribution, AcceptsADistributionWithinTolerance) {
  EXPECT_NO_THROW(CheckDistribution(std::vector<double>{0.5, 0.5 + 1e-7}, 1e-6, "ctx: "));
  EXPECT_NO_THROW(CheckDistribution(std::vector<double>{0, 1, 0}, 0, "ctx: "));
}

TEST(CheckDistribution, RejectsANegativeEntry) {
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckDistribution(std::vector<double>{0.5, -0.1, 0.6}, 1e-6, "observation 7: ");
      },
      {"observation 7: probability 1 is -0.1", "must be finite and >= 0"}));
}

TEST(CheckDistribution, RejectsNaN) {
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckDistribution(std::vector<double>{kNaN, 1.0}, 1e-6, "cell 3: ");
      },
      {"cell 3: probability 0 is nan"}));
}

TEST(CheckDistribution, RejectsInfinity) {
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckDistribution(std::vector<double>{kInf, 0.0}, 1e-6, "cell 4: ");
      },
      {"cell 4: probability 0 is inf"}));
}

TEST(CheckDistribution, RejectsASumOfOnePointTwo) {
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        CheckDistribution(std::vector<double>{0.6, 0.6}, 1e-6, "file.jsonl:12: ");
      },
      {"file.jsonl:12: probabilities sum to 1.2, not 1"}));
}

// ---- Rng ------------------------------------------------------------------------------------

TEST(Rng, SameSeedGivesTheSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t va = a.Next();
    EXPECT_EQ(va, b.Next());
    differs |= va != c.Next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, IsMt19937_64OnEveryPlatform) {
  // The C++ standard fixes the 10000th output of a default-seeded (5489) mt19937_64.
  Rng r(5489);
  uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = r.Next();
  EXPECT_EQ(v, 9981545732273789042ULL);
}

TEST(Rng, Uniform01UsesTheTop53Bits) {
  Rng a(7), b(7);
  for (int i = 0; i < 100; ++i) {
    const double u = a.Uniform01();
    EXPECT_EQ(u, static_cast<double>(b.Next() >> 11) / 9007199254740992.0);  // 2^53
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Rng, SampleIndexFrequenciesFollowTheWeights) {
  Rng r(2024);
  const std::vector<double> w = {1, 2, 7};  // not normalised
  std::vector<int> n(3, 0);
  const int draws = 100000;
  for (int i = 0; i < draws; ++i) ++n.at(r.SampleIndex(w));
  // Binomial standard deviation <= 0.0015; 0.01 is more than 6 of them.
  EXPECT_NEAR(n[0] / double(draws), 0.1, 0.01);
  EXPECT_NEAR(n[1] / double(draws), 0.2, 0.01);
  EXPECT_NEAR(n[2] / double(draws), 0.7, 0.01);
}

TEST(Rng, SampleIndexNeverDrawsAZeroWeight) {
  Rng r(5);
  const std::vector<double> w = {0, 1, 0, 0};
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(r.SampleIndex(w), 1);
}

}  // namespace
}  // namespace hsm

namespace hsm {
namespace {

TEST(TrailingMean, MeanOverTheWindowAndReset) {
  TrailingMean m(2, 1.0);
  EXPECT_EQ(m.Add(0.0, std::vector<double>{1, 0}), (Distribution{1, 0}));
  EXPECT_EQ(m.Add(0.5, std::vector<double>{0, 1}), (Distribution{0.5, 0.5}));
  EXPECT_EQ(m.Add(1.0, std::vector<double>{0, 1}), (Distribution{1.0 / 3, 2.0 / 3}));
  // t = 1.6: the frame at 0 left the window [0.6, 1.6]; so did 0.5.
  EXPECT_EQ(m.Add(1.6, std::vector<double>{1, 0}), (Distribution{0.5, 0.5}));
  m.Reset();
  EXPECT_EQ(m.Add(0.0, std::vector<double>{0.25, 0.75}), (Distribution{0.25, 0.75}));
  TrailingMean none(2, 0.0);
  none.Add(0.0, std::vector<double>{1, 0});
  EXPECT_EQ(none.Add(0.1, std::vector<double>{0, 1}), (Distribution{0, 1}));
  EXPECT_THROW(none.Add(0.05, std::vector<double>{0, 1}), DataError);
  EXPECT_THROW(none.Add(0.2, std::vector<double>{1}), DataError);
  // Long tracks: the buffer is trimmed and the mean stays right.
  TrailingMean longm(2, 0.5);
  Distribution last;
  for (int i = 0; i < 10000; ++i)
    last =
        longm.Add(i * 0.125, std::vector<double>{i % 2 == 0 ? 1.0 : 0.0, i % 2 == 0 ? 0.0 : 1.0});
  // The window [1249.375, 1249.875] holds frames 9995..9999, two of them even.
  EXPECT_NEAR(last[0], 0.4, 1e-12);
}

}  // namespace
}  // namespace hsm
