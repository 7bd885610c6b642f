#include "hsm/learn/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

using hsm::testing::ThrowsWith;

// Truth -> prediction: 0->0 x3, 0->1, 1->1 x2, 1->2, 2->2, 2->0 x2.
ConfusionMatrix Example(int k = 3) {
  ConfusionMatrix m(k);
  m.Add(0, 0, 3);
  m.Add(0, 1);
  m.Add(1, 1);
  m.Add(1, 1);
  m.Add(1, 2);
  m.Add(2, 2);
  m.Add(2, 0, 2);
  return m;
}

TEST(ConfusionMatrix, HandWrittenThreeClassExample) {
  const ConfusionMatrix m = Example();
  EXPECT_EQ(m.total(), 10);
  EXPECT_EQ(m.count(2, 0), 2);
  EXPECT_NEAR(m.accuracy(), 0.6, 1e-12);
  EXPECT_NEAR(*m.recall(0), 0.75, 1e-12);
  EXPECT_NEAR(*m.recall(1), 2.0 / 3, 1e-12);
  EXPECT_NEAR(*m.recall(2), 1.0 / 3, 1e-12);
  EXPECT_NEAR(*m.precision(0), 0.6, 1e-12);
  EXPECT_NEAR(*m.precision(1), 2.0 / 3, 1e-12);
  EXPECT_NEAR(*m.precision(2), 0.5, 1e-12);
  EXPECT_NEAR(*m.f1(0), 2.0 / 3, 1e-12);
  EXPECT_NEAR(*m.f1(1), 2.0 / 3, 1e-12);
  EXPECT_NEAR(*m.f1(2), 0.4, 1e-12);
  EXPECT_NEAR(m.macro_f1(), 26.0 / 45, 1e-12);
  EXPECT_EQ(m.macro_f1_classes(), 3);
}

TEST(ConfusionMatrix, AbsentClassesAreUndefinedNotZero) {
  ConfusionMatrix m = Example(5);
  // Class 3 never occurs: no recall, precision or F1, and it does not count in macro-F1.
  EXPECT_FALSE(m.recall(3).has_value());
  EXPECT_FALSE(m.precision(3).has_value());
  EXPECT_FALSE(m.f1(3).has_value());
  EXPECT_NEAR(m.macro_f1(), 26.0 / 45, 1e-12);
  // Class 4 is predicted once but never true: recall undefined, precision and F1 0, counted.
  m.Add(0, 4);
  EXPECT_FALSE(m.recall(4).has_value());
  EXPECT_EQ(*m.precision(4), 0.0);
  EXPECT_EQ(*m.f1(4), 0.0);
  EXPECT_EQ(m.macro_f1_classes(), 4);
  const Json j = m.ToJson();
  EXPECT_TRUE(j["per_class"][3]["recall"].is_null());
  EXPECT_TRUE(j["per_class"][4]["recall"].is_null());
  EXPECT_EQ(j["per_class"][4]["precision"].get<double>(), 0.0);
  EXPECT_EQ(j["counts"][0][4].get<int>(), 1);
  EXPECT_EQ(ConfusionMatrix(2).accuracy(), 0.0);
  EXPECT_EQ(ConfusionMatrix(2).macro_f1(), 0.0);
}

TEST(ConfusionMatrix, MergeAndJson) {
  ConfusionMatrix a = Example(), b(3);
  b.Add(2, 2, 4);
  a += b;
  EXPECT_EQ(a.total(), 14);
  EXPECT_EQ(a.count(2, 2), 5);
  EXPECT_NEAR(a.accuracy(), 10.0 / 14, 1e-12);
  const Json j = a.ToJson({"x", "y", "z"});
  EXPECT_EQ(j["labels"][2], "z");
  EXPECT_EQ(j["per_class"][2]["label"], "z");
  EXPECT_EQ(j["per_class"][2]["support"].get<int>(), 7);
  EXPECT_EQ(j["total"].get<int>(), 14);
  ConfusionMatrix c(4);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { c += a; }, {"3-class", "4-class"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { c.Add(4, 0); }, {"outside [0, 4)"}));
}

TEST(MeanStd, SampleStandardDeviation) {
  const std::vector<double> v = {1, 2, 3, 4};
  const MeanAndStd r = MeanStd(v);
  EXPECT_EQ(r.n, 4);
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_NEAR(r.std, std::sqrt(5.0 / 3), 1e-15);
  EXPECT_NEAR(r.std, 1.2909944487358056, 1e-15);
  const std::vector<double> one = {0.7};
  EXPECT_EQ(MeanStd(one).std, 0.0);
  EXPECT_EQ(MeanStd(one).mean, 0.7);
  EXPECT_EQ(MeanStd({}).n, 0);
}

TEST(KsDistance, GapBetweenTheEmpiricalCdfs) {
  EXPECT_DOUBLE_EQ(KsDistance({1, 2, 3}, {1, 2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(KsDistance({1, 2}, {3, 4}), 1.0);  // no overlap
  // a: 1, 2, 3, 4; b: 3, 4, 5, 6: after 2 the CDFs are 0.5 and 0.
  EXPECT_DOUBLE_EQ(KsDistance({4, 3, 2, 1}, {6, 5, 4, 3}), 0.5);
  // Ties step both CDFs at once: {0, 0, 1} against {0, 1, 1} differ by 1/3 after 0.
  EXPECT_NEAR(KsDistance({0, 0, 1}, {0, 1, 1}), 1.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(KsDistance({}, {1}), 0.0);
}

}  // namespace
}  // namespace hsm::learn
