#include "hsm/learn/cross_validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "learn/learn_test_data.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;

// Every fold's train and test are ascending, disjoint and together 0..n-1.
void ExpectPartition(const Fold& f, int n) {
  EXPECT_TRUE(std::is_sorted(f.train.begin(), f.train.end()));
  EXPECT_TRUE(std::is_sorted(f.test.begin(), f.test.end()));
  std::vector<int> all = f.train;
  all.insert(all.end(), f.test.begin(), f.test.end());
  std::sort(all.begin(), all.end());
  ASSERT_EQ(static_cast<int>(all.size()), n) << f.name;
  for (int i = 0; i < n; ++i) EXPECT_EQ(all[i], i) << f.name;
}

TEST(LeaveOneGroupOut, FoldsInGroupOrderWithExactIndices) {
  const std::vector<std::string> groups = {"b", "a", "b", "c"};
  const std::vector<Fold> f = LeaveOneGroupOut(groups);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].name, "a");
  EXPECT_EQ(f[0].test, (std::vector<int>{1}));
  EXPECT_EQ(f[0].train, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(f[1].name, "b");
  EXPECT_EQ(f[1].test, (std::vector<int>{0, 2}));
  EXPECT_EQ(f[1].train, (std::vector<int>{1, 3}));
  EXPECT_EQ(f[2].name, "c");
  EXPECT_EQ(f[2].test, (std::vector<int>{3}));
  EXPECT_EQ(f[2].train, (std::vector<int>{0, 1, 2}));
  const std::vector<std::string> one = {"a", "a"};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LeaveOneGroupOut(one); }, {"at least 2 groups"}));
}

TEST(LeaveFramesOut, SizesAndDeterminism) {
  const std::vector<Fold> f = LeaveFramesOut(50);
  ASSERT_EQ(f.size(), 10u);
  std::set<std::vector<int>> distinct;
  for (const Fold& fold : f) {
    ExpectPartition(fold, 50);
    EXPECT_EQ(fold.test.size(), 10u);
    distinct.insert(fold.test);
  }
  EXPECT_EQ(f[0].name, "repeat-1");
  EXPECT_EQ(f[9].name, "repeat-10");
  EXPECT_EQ(distinct.size(), 10u);  // the repeats differ
  const std::vector<Fold> again = LeaveFramesOut(50);
  for (size_t r = 0; r < f.size(); ++r) EXPECT_EQ(again[r].test, f[r].test);
  EXPECT_NE(LeaveFramesOut(50, 0.2, 10, 2)[0].test, f[0].test);
  EXPECT_EQ(LeaveFramesOut(7, 0.2, 1)[0].test.size(), 1u);   // round(1.4)
  EXPECT_EQ(LeaveFramesOut(2, 0.01, 1)[0].test.size(), 1u);  // at least one
}

TEST(LeaveFramesOut, StratifiedByLabel) {
  std::vector<int> y(50);
  for (int i = 0; i < 50; ++i) y[i] = i % 5 < 3 ? 7 : 2;  // 30 of class 7, 20 of class 2
  for (const Fold& f : LeaveFramesOut(50, 0.2, 5, 3, y)) {
    ExpectPartition(f, 50);
    int n7 = 0, n2 = 0;
    for (int i : f.test) (y[i] == 7 ? n7 : n2)++;
    EXPECT_EQ(n7, 6);
    EXPECT_EQ(n2, 4);
  }
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { LeaveFramesOut(10, 1.0); }, {"test_fraction"}));
}

TEST(GroupKFold, NeverSplitsAGroupAndBalancesSizes) {
  std::vector<std::string> groups;
  const std::map<std::string, int> sizes = {{"p1", 10}, {"p2", 8}, {"p3", 7}, {"p4", 5},
                                            {"p5", 5},  {"p6", 3}, {"p7", 2}};
  for (int rep = 0; rep < 10; ++rep)
    for (const auto& [g, n] : sizes)
      if (rep < n) groups.push_back(g);
  const int n = static_cast<int>(groups.size());
  const std::vector<Fold> f = GroupKFold(groups, 3, 1);
  ASSERT_EQ(f.size(), 3u);
  std::set<std::string> seen;
  int smallest = n, largest = 0;
  for (const Fold& fold : f) {
    ExpectPartition(fold, n);
    std::set<std::string> in_test, in_train;
    for (int i : fold.test) in_test.insert(groups[i]);
    for (int i : fold.train) in_train.insert(groups[i]);
    for (const auto& g : in_test) {
      EXPECT_EQ(in_train.count(g), 0u) << g;
      EXPECT_TRUE(seen.insert(g).second) << g << " tested twice";
    }
    smallest = std::min(smallest, static_cast<int>(fold.test.size()));
    largest = std::max(largest, static_cast<int>(fold.test.size()));
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_LE(largest - smallest, 3);  // 40 samples: 14 / 13 / 13 at best
  // Deterministic from the seed; k is clamped to the number of groups.
  const std::vector<Fold> again = GroupKFold(groups, 3, 1);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(again[k].test, f[k].test);
  EXPECT_EQ(GroupKFold(groups, 20, 1).size(), 7u);
}

TEST(StratifiedKFold, FoldSizesDifferByAtMostOne) {
  std::vector<int> y;
  for (int i = 0; i < 23; ++i) y.push_back(i < 13 ? 0 : 1);
  const std::vector<Fold> f = StratifiedKFold(y, 5, 4);
  ASSERT_EQ(f.size(), 5u);
  for (const Fold& fold : f) {
    ExpectPartition(fold, 23);
    EXPECT_GE(fold.test.size(), 4u);
    EXPECT_LE(fold.test.size(), 5u);
    int zeros = 0;
    for (int i : fold.test) zeros += y[i] == 0;
    EXPECT_GE(zeros, 2);
    EXPECT_LE(zeros, 3);
  }
  EXPECT_EQ(StratifiedKFold(y, 5, 4)[2].test, f[2].test);
}

TEST(Shuffle, DeterministicPermutation) {
  std::vector<int> a(20), b(20);
  for (int i = 0; i < 20; ++i) a[i] = b[i] = i;
  Rng r1(5), r2(5);
  Shuffle(a, r1);
  Shuffle(b, r2);
  EXPECT_EQ(a, b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 20; ++i) EXPECT_EQ(sorted[i], i);
  Rng r(1);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(UniformIndex(r, 7), 7u);
}

// Two concentric rings: separable with a local RBF kernel, not with a very smooth one.
testdata::Data Rings(int n, uint64_t seed) {
  Rng rng(seed);
  testdata::Data d;
  d.x = Matrix(n, 2);
  for (int i = 0; i < n; ++i) {
    const int c = i % 2;
    const double r = (c ? 2.0 : 1.0) + 0.15 * testdata::Normal(rng);
    const double t = 2 * 3.141592653589793 * rng.Uniform01();
    d.x(i, 0) = r * std::cos(t);
    d.x(i, 1) = r * std::sin(t);
    d.y.push_back(c);
    d.groups.push_back(testdata::GroupName(i % 4));
  }
  return d;
}

TEST(SelectSvmParams, PicksALocalKernelAndIgnoresThreadCount) {
  const testdata::Data d = Rings(120, 2);
  SvmGrid grid;
  grid.c = {10, 1};
  grid.gamma = {0.001, 1, 0.1};
  const SvmSelection s1 = SelectSvmParams(d.x, d.y, d.groups, grid, 3, 1, 1);
  EXPECT_EQ(s1.protocol, "group-k-fold");
  EXPECT_EQ(s1.folds, 3);
  ASSERT_EQ(s1.table.size(), 6u);
  EXPECT_EQ(s1.table[0].c, 1);
  EXPECT_EQ(s1.table[0].gamma, 0.001);
  EXPECT_EQ(s1.table[5].c, 10);
  EXPECT_EQ(s1.table[5].gamma, 1);
  EXPECT_EQ(s1.gamma, 1);
  EXPECT_GE(s1.mean_accuracy, 0.95);
  // The smooth kernel (gamma 0.001) cannot separate the rings.
  EXPECT_LT(s1.table[0].mean_accuracy, 0.75);
  const SvmSelection s2 = SelectSvmParams(d.x, d.y, d.groups, grid, 3, 1, 2);
  EXPECT_EQ(s2.ToJson().dump(), s1.ToJson().dump());
  // Without groups: stratified folds.
  const SvmSelection s3 = SelectSvmParams(d.x, d.y, {}, grid, 4, 1, 2);
  EXPECT_EQ(s3.protocol, "stratified-k-fold");
  EXPECT_EQ(s3.folds, 4);
  EXPECT_GE(s3.gamma, 0.1) << s3.ToJson().dump();
  EXPECT_GE(s3.mean_accuracy, 0.95);
}

TEST(SelectSvmParams, TiesGoToSmallerCThenGamma) {
  // Two far-apart blobs: every grid point is perfect, so the smallest (C, gamma) wins.
  const testdata::Data d = testdata::Blobs({{0, 0}, {10, 10}}, 15, 0.3, 3);
  SvmGrid grid;
  grid.c = {100, 1, 10};
  grid.gamma = {0.3, 0.1};
  const SvmSelection s = SelectSvmParams(d.x, d.y, {}, grid, 3, 1, 3);
  EXPECT_EQ(s.mean_accuracy, 1.0);
  EXPECT_EQ(s.c, 1);
  EXPECT_EQ(s.gamma, 0.1);
}

}  // namespace
}  // namespace hsm::learn
