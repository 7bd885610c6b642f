#include "hsm/mapping/historical_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/mapping/instant_map.h"

namespace hsm::mapping {
namespace {

using hsm::testing::ThrowsWith;

// Values are stored as floats: compare with float precision.
constexpr double kTol = 1e-6;

class HistoricalMapTest : public ::testing::Test {
 protected:
  HistoricalMapTest() : labels_({"a", "b", "c"}), transition_(TransitionOptions{}, labels_) {}

  // K = 3, p = 0.9: T = 0.85 I + 0.05 11^T (the default edges are absent from {a, b, c}).
  HistoricalOptions Bayes(const std::string& commit = "observation") const {
    HistoricalOptions o;
    o.method = "bayes";
    o.commit = commit;
    return o;
  }
  HistoricalOptions Dirichlet(double forgetting, double rate = 1.0) const {
    HistoricalOptions o;
    o.method = "dirichlet";
    o.commit = "observation";
    o.forgetting = forgetting;
    o.learning_rate = rate;
    o.prior_count = 0.5;
    return o;
  }
  HistoricalMap Map(const HistoricalOptions& o) const {
    return HistoricalMap(Periodicity::Day(900), 3, o, &transition_);
  }
  static void ExpectNear(const std::vector<double>& got, const std::vector<double>& want,
                         double tol = kTol) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "entry " << i;
  }

  LabelSet labels_;
  TransitionModel transition_;
};

TEST_F(HistoricalMapTest, PriorIsFalseBeforeAnyUpdate) {
  const HistoricalMap m = Map(Bayes());
  std::vector<double> out = {7, 7, 7};
  EXPECT_FALSE(m.Prior(0, 0, out));
  EXPECT_EQ(out, (std::vector<double>{7, 7, 7}));  // untouched
  EXPECT_EQ(m.observed_cells(), 0u);
  EXPECT_EQ(m.slot_count(), 0u);
}

TEST_F(HistoricalMapTest, BayesFirstUpdateFromUniformGivesTheEstimate) {
  HistoricalMap m = Map(Bayes());
  const std::vector<double> e = {0.7, 0.2, 0.1};
  m.Update(5, 100, e);
  // T uniform = uniform, so normalise(uniform * e) = e; every entry is above the floor 1e-3.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(5, 100, p));
  ExpectNear(p, {0.7, 0.2, 0.1});
  // Same slot on another day; another slot or cell has nothing.
  ASSERT_TRUE(m.Prior(5, 86400 + 899, p));
  ExpectNear(p, {0.7, 0.2, 0.1});
  EXPECT_FALSE(m.Prior(5, 900, p));
  EXPECT_FALSE(m.Prior(4, 100, p));
  EXPECT_EQ(m.observed_cells(), 1u);
  EXPECT_EQ(m.slot_count(), 1u);
  EXPECT_EQ(m.Cells(), (std::vector<CellId>{5}));
}

TEST_F(HistoricalMapTest, BayesSecondUpdatePredictsThenMultiplies) {
  HistoricalMap m = Map(Bayes());
  m.Update(0, 0, std::vector<double>{0.7, 0.2, 0.1});
  m.Update(0, 86400, std::vector<double>{0.2, 0.5, 0.3});
  // T m1 = 0.85 m1 + 0.05 = (0.645, 0.22, 0.135); times e2 = (0.129, 0.11, 0.0405), sum 0.2795.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.129 / 0.2795, 0.11 / 0.2795, 0.0405 / 0.2795});
  ExpectNear(p, {0.461538, 0.393560, 0.144902});
}

TEST_F(HistoricalMapTest, BayesFloorClamps) {
  HistoricalMap m = Map(Bayes());
  m.Update(0, 0, std::vector<double>{0.9, 0.1, 0.0});
  // normalise(uniform * e) = (0.9, 0.1, 0); floor 1e-3: c takes 0.001, a and b share 0.999.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.9 * 0.999, 0.1 * 0.999, 0.001});
  // A one-hot estimate against a prior with zero weight would lock in without the floor: the
  // next update can still move c. T p = 0.85 p + 0.05; times (0, 0, 1): only c survives.
  m.Update(0, 86400, std::vector<double>{0.0, 0.0, 1.0});
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.001, 0.001, 0.998});
}

TEST_F(HistoricalMapTest, BayesLearningRateHalfUsesSquareRoot) {
  HistoricalOptions o = Bayes();
  o.learning_rate = 0.5;
  HistoricalMap m = Map(o);
  m.Update(0, 0, std::vector<double>{0.64, 0.32, 0.04});
  // uniform * (0.8, sqrt(0.32), 0.2), normalised.
  const double s = 0.8 + std::sqrt(0.32) + 0.2;
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.8 / s, std::sqrt(0.32) / s, 0.2 / s});
  ExpectNear(p, {0.510958, 0.361302, 0.127740});
}

TEST_F(HistoricalMapTest, DirichletCountsAndPrior) {
  HistoricalMap m = Map(Dirichlet(0.5, 2.0));
  m.Update(0, 0, std::vector<double>{1, 0, 0});
  // Counts gamma e = (2, 0, 0); prior (alpha + 0.5) / 3.5.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {2.5 / 3.5, 0.5 / 3.5, 0.5 / 3.5});
  m.Update(0, 86400, std::vector<double>{0, 0.5, 0.5});
  // lambda alpha + gamma e = (1, 1, 1): prior uniform.
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  m.Update(0, 2 * 86400, std::vector<double>{0, 1, 0});
  // (0.5, 0.5 + 2, 0.5) + 0.5 = (1, 3, 1) / 5.
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.2, 0.6, 0.2});
}

TEST_F(HistoricalMapTest, DirichletPriorIsFloored) {
  HistoricalOptions o = Dirichlet(1.0, 1.0);
  o.prior_count = 0.001;
  o.floor = 0.01;
  HistoricalMap m = Map(o);
  m.Update(0, 0, std::vector<double>{1, 0, 0});
  // (1.001, 0.001, 0.001) / 1.003, then the floor 0.01: b and c take 0.01 each, a the rest.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.98, 0.01, 0.01});
}

TEST_F(HistoricalMapTest, DirichletMergeAddsCounts) {
  // With forgetting 1, merging two maps equals one map that saw both streams.
  const HistoricalOptions o = Dirichlet(1.0, 1.0);
  HistoricalMap a = Map(o), b = Map(o), both = Map(o);
  const std::vector<std::vector<double>> s1 = {{0.6, 0.3, 0.1}, {0.2, 0.2, 0.6}};
  const std::vector<std::vector<double>> s2 = {{0.1, 0.8, 0.1}};
  for (size_t i = 0; i < s1.size(); ++i) {
    a.Update(1, i * 86400.0, s1[i]);
    both.Update(1, i * 86400.0, s1[i]);
  }
  for (size_t i = 0; i < s2.size(); ++i) {
    b.Update(1, 10 * 86400 + i * 86400.0, s2[i]);
    both.Update(1, 10 * 86400 + i * 86400.0, s2[i]);
  }
  b.Update(2, 900, std::vector<double>{0, 0, 1});  // a cell and slot only b has
  both.Update(2, 900, std::vector<double>{0, 0, 1});
  a.Merge(b);
  std::vector<double> pa(3), pb(3);
  for (CellId c : {1, 2})
    for (double t : {0.0, 900.0}) {
      const bool ha = a.Prior(c, t, pa), hb = both.Prior(c, t, pb);
      ASSERT_EQ(ha, hb) << c << " " << t;
      if (ha) ExpectNear(pa, pb, 1e-7);
    }
  // Counts (0.9, 1.3, 0.8) + 0.5 = (1.4, 1.8, 1.3) / 4.5.
  ASSERT_TRUE(a.Prior(1, 0, pa));
  ExpectNear(pa, {1.4 / 4.5, 1.8 / 4.5, 1.3 / 4.5});
  EXPECT_EQ(a.Cells(), (std::vector<CellId>{1, 2}));
}

TEST_F(HistoricalMapTest, BayesMergeIsTheFlooredProduct) {
  HistoricalMap a = Map(Bayes()), b = Map(Bayes());
  a.Update(0, 0, std::vector<double>{0.5, 0.3, 0.2});
  b.Update(0, 0, std::vector<double>{0.2, 0.4, 0.4});
  a.Merge(b);
  // (0.1, 0.12, 0.08) / 0.3.
  std::vector<double> p(3);
  ASSERT_TRUE(a.Prior(0, 0, p));
  ExpectNear(p, {0.1 / 0.3, 0.12 / 0.3, 0.08 / 0.3});
}

TEST_F(HistoricalMapTest, MergeOfDifferentMethodsIsAConfigError) {
  HistoricalMap a = Map(Bayes());
  const HistoricalMap b = Map(Dirichlet(0.9));
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { a.Merge(b); }, {"cannot merge historical maps"}));
}

TEST_F(HistoricalMapTest, SlotCommitAveragesAndWaitsForTheSlotEnd) {
  HistoricalMap m = Map(Bayes("slot"));
  std::vector<double> p(3);
  m.Update(3, 0, std::vector<double>{0.8, 0.1, 0.1});
  m.Update(3, 300, std::vector<double>{0.4, 0.5, 0.1});
  EXPECT_FALSE(m.Prior(3, 300, p));  // pending, invisible
  m.Advance(899);
  EXPECT_FALSE(m.Prior(3, 899, p));                // still inside slot 0
  EXPECT_EQ(m.Cells(), (std::vector<CellId>{3}));  // but the cell is known
  EXPECT_EQ(m.observed_cells(), 0u);
  m.Advance(900);
  // The mean (0.6, 0.3, 0.1) is committed; from uniform that is the prior.
  ASSERT_TRUE(m.Prior(3, 0, p));
  ExpectNear(p, {0.6, 0.3, 0.1});
  EXPECT_FALSE(m.Prior(3, 900, p));
  // A later day sees it in the same slot.
  ASSERT_TRUE(m.Prior(3, 5 * 86400 + 450, p));
  ExpectNear(p, {0.6, 0.3, 0.1});
}

TEST_F(HistoricalMapTest, DirichletSlotCommitCountsTheMeanOnce) {
  HistoricalOptions o = Dirichlet(0.5, 1.0);
  o.commit = "slot";
  HistoricalMap m = Map(o);
  m.Update(0, 0, std::vector<double>{1, 0, 0});
  m.Update(0, 60, std::vector<double>{0, 1, 0});
  m.FlushAll();
  // One visit with the mean (0.5, 0.5, 0): (0.5, 0.5, 0) + 0.5 = (1, 1, 0.5) / 2.5.
  std::vector<double> p(3);
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.4, 0.4, 0.2});
}

TEST_F(HistoricalMapTest, SlotCommitOnUpdateInTheNextSlot) {
  HistoricalMap m = Map(Bayes("slot"));
  std::vector<double> p(3);
  m.Update(0, 100, std::vector<double>{0.7, 0.2, 0.1});
  m.Update(1, 200, std::vector<double>{0.1, 0.1, 0.8});
  m.Update(0, 950, std::vector<double>{0.2, 0.2, 0.6});  // slot 1: commits slot 0 of both cells
  ASSERT_TRUE(m.Prior(0, 0, p));
  ExpectNear(p, {0.7, 0.2, 0.1});
  ASSERT_TRUE(m.Prior(1, 0, p));
  ExpectNear(p, {0.1, 0.1, 0.8});
  EXPECT_FALSE(m.Prior(0, 950, p));
  m.FlushAll();
  ASSERT_TRUE(m.Prior(0, 950, p));
  ExpectNear(p, {0.2, 0.2, 0.6});
  EXPECT_EQ(m.slot_count(), 3u);
}

TEST_F(HistoricalMapTest, JsonRoundTripKeepsSlotsAndPendingVisits) {
  HistoricalMap m = Map(Bayes("slot"));
  m.Update(2, 0, std::vector<double>{0.7, 0.2, 0.1});
  m.Update(2, 1000, std::vector<double>{0.3, 0.3, 0.4});  // commits slot 0, slot 1 pending
  const Json j = m.ToJson([](CellId c) { return "cell" + std::to_string(c); });
  HistoricalMap r = Map(Bayes("slot"));
  r.FromJson(
      j, [](const std::string& n) { return std::stoi(n.substr(4)); }, "test.json");
  std::vector<double> p(3), q(3);
  ASSERT_TRUE(r.Prior(2, 0, p));
  ASSERT_TRUE(m.Prior(2, 0, q));
  EXPECT_EQ(p, q);
  EXPECT_FALSE(r.Prior(2, 1000, p));
  m.FlushAll();
  r.FlushAll();
  ASSERT_TRUE(r.Prior(2, 1000, p));
  ASSERT_TRUE(m.Prior(2, 1000, q));
  EXPECT_EQ(p, q);
  ExpectNear(p, {0.3, 0.3, 0.4});
}

TEST_F(HistoricalMapTest, FromJsonRejectsAnotherPeriodicityOrMethod) {
  const HistoricalMap m = Map(Bayes());
  const Json j = m.ToJson([](CellId c) { return std::to_string(c); });
  auto id = [](const std::string& n) { return std::stoi(n); };
  HistoricalMap week(Periodicity::Week(900), 3, Bayes(), &transition_);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { week.FromJson(j, id, "f.json"); },
                                    {"f.json: historical map 'day' does not match", "'week'"}));
  HistoricalMap dir = Map(Dirichlet(0.9));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { dir.FromJson(j, id, "f.json"); },
                                    {"method bayes differs from the config's dirichlet"}));
  Json bad = j;
  bad["cells"] = {{"1", {{"96", {0.2, 0.3, 0.5}}}}};  // slot 96 of 96
  HistoricalMap r = Map(Bayes());
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { r.FromJson(bad, id, "f.json"); }, {"bad slot 96 of cell 1"}));
}

TEST_F(HistoricalMapTest, OptionChecks) {
  HistoricalOptions o;
  o.method = "foo";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(3); },
                                      {"historical.method must be bayes or dirichlet, got 'foo'"}));
  o = HistoricalOptions{};
  o.commit = "hourly";
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(3); }, {"historical.commit"}));
  o = HistoricalOptions{};
  o.floor = 0.2;  // 0.2 * 6 >= 1
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(6); }, {"historical.floor must be in"}));
  EXPECT_NO_THROW(o.Check(4));
  o = HistoricalOptions{};
  o.forgetting = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(3); }, {"historical.forgetting"}));
  o = HistoricalOptions{};
  o.learning_rate = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(3); }, {"historical.learning_rate"}));
  o = HistoricalOptions{};
  o.prior_count = -1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(3); }, {"historical.prior_count"}));
}

TEST(BytesPerObservedCell, GrowsWithSlotsAndLabels) {
  const LabelSet l6 = LabelSet::OfficeContexts();
  const TransitionModel t6(TransitionOptions{}, l6);
  const HistoricalOptions o;
  const HistoricalMap day6(Periodicity::Day(900), 6, o, &t6);
  const HistoricalMap week6(Periodicity::Week(900), 6, o, &t6);
  const HistoricalMap day12(Periodicity::Day(900), 12, o, &t6);
  // One float per (slot, context): the difference is exactly the block size.
  EXPECT_DOUBLE_EQ(week6.BytesPerObservedCell() - day6.BytesPerObservedCell(),
                   (672 - 96) * 6 * 4.0);
  EXPECT_DOUBLE_EQ(day12.BytesPerObservedCell() - day6.BytesPerObservedCell(), 96 * 6 * 4.0);
  EXPECT_GE(day6.BytesPerObservedCell(), 96 * 6 * 4.0);
  EXPECT_LT(day6.BytesPerObservedCell(), 96 * 6 * 4.0 + 64);
  // Instant map: K doubles plus two timestamps and index overhead.
  EXPECT_DOUBLE_EQ(InstantMap(12).BytesPerObservedCell() - InstantMap(6).BytesPerObservedCell(),
                   6 * 8.0);
  EXPECT_GE(InstantMap(6).BytesPerObservedCell(), 6 * 8.0 + 16);
}

}  // namespace
}  // namespace hsm::mapping
