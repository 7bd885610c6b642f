// Routine anomalies (eval/anomaly_eval.h): ROC AUC and curve, the planting rules on a synthetic
// office routine, and the protocol finding planted context and absence anomalies in it.
#include "hsm/eval/anomaly_eval.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/routine_timeline.h"
#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace {

using hsm::testing::ThrowsWith;

constexpr int kDay = io::Timeline::kMinutesPerDay;

io::Timeline Office(int days) { return hsm::testing::OfficeRoutine(days); }

AnomalyEvalOptions Options(const io::Timeline& tl, int test_days = 14) {
  AnomalyEvalOptions o;
  o.context.labels = LabelSet(tl.activity_names);
  o.presence.labels = LabelSet(tl.location_names);
  o.test_days = test_days;
  return o;
}

TEST(AnomalyEval, RocAucAndCurve) {
  EXPECT_DOUBLE_EQ(RocAuc({3, 2, 1, 0}, {true, true, false, false}), 1.0);
  EXPECT_DOUBLE_EQ(RocAuc({0, 1, 2, 3}, {true, true, false, false}), 0.0);
  EXPECT_DOUBLE_EQ(RocAuc({1, 1, 1, 1}, {true, false, true, false}), 0.5);  // ties count half
  // Positives 3 and 1, negatives 2 and 0: of the 4 pairs, 3 are ordered right.
  EXPECT_DOUBLE_EQ(RocAuc({3, 2, 1, 0}, {true, false, true, false}), 0.75);
  EXPECT_DOUBLE_EQ(RocAuc({1, 2}, {false, false}), 0.5);  // no positive
  const auto roc = RocCurve({3, 2, 1, 0}, {true, false, true, false});
  ASSERT_EQ(roc.size(), 5u);
  EXPECT_EQ(roc.front().fpr, 0);
  EXPECT_EQ(roc.front().tpr, 0);
  EXPECT_DOUBLE_EQ(roc[1].tpr, 0.5);  // threshold 3: one positive of two
  EXPECT_DOUBLE_EQ(roc[2].fpr, 0.5);  // threshold 2: one negative of two
  EXPECT_EQ(roc.back().fpr, 1);
  EXPECT_EQ(roc.back().tpr, 1);
}

TEST(AnomalyEval, PlantsOnlyWhereAnAnomalyChangesSomething) {
  const io::Timeline tl = Office(35);
  const AnomalyEvalOptions o = Options(tl);
  const int first = 35 - o.test_days;
  for (const std::string kind : {"context", "absent", "swap"}) {
    const PlantedTimeline p = PlantAnomalies(tl, nullptr, kind, o);
    ASSERT_EQ(p.planted.size(), 14u);
    int planted = 0;
    for (int td = 0; td < o.test_days; ++td) {
      const long long d0 = static_cast<long long>(first + td) * kDay;
      long long changed = 0;
      for (long long m = d0; m < d0 + kDay; ++m)
        changed +=
            p.timeline.activity[m] != tl.activity[m] || p.timeline.location[m] != tl.location[m];
      if (p.planted[td] < 0) {
        EXPECT_EQ(changed, 0) << kind << " day " << td;
        continue;
      }
      ++planted;
      EXPECT_GE(changed, kind == "swap" ? kDay / 10 : 30) << kind << " day " << td;
      if (kind == "swap") continue;
      // The changes lie within the window, and are of the kind's sort.
      const long long w0 = d0 + 120LL * p.planted[td];
      for (long long m = d0; m < d0 + kDay; ++m) {
        const bool inside = m >= w0 && m < w0 + 120;
        if (!inside) {
          EXPECT_EQ(p.timeline.activity[m], tl.activity[m]);
          continue;
        }
        if (kind == "absent") {
          EXPECT_EQ(p.timeline.location[m], 2);
          EXPECT_EQ(p.timeline.activity[m], 0);
        } else if (tl.activity[m] != 0) {
          EXPECT_NE(p.timeline.activity[m], tl.activity[m]);
          EXPECT_NE(p.timeline.activity[m], 0);
          EXPECT_EQ(p.timeline.location[m], tl.location[m]);
        }
      }
    }
    // Weekend days hold no window to change for context or absent; a half is drawn.
    EXPECT_GE(planted, kind == "swap" ? 6 : 3) << kind;
    EXPECT_LE(planted, 7) << kind;
  }
  // Another seed plants elsewhere.
  AnomalyEvalOptions o2 = o;
  o2.seed = 2;
  EXPECT_NE(PlantAnomalies(tl, nullptr, "context", o).planted,
            PlantAnomalies(tl, nullptr, "context", o2).planted);
}

TEST(AnomalyEval, FindsPlantedContextAndAbsenceInARoutine) {
  const io::Timeline tl = Office(42);
  AnomalyEvalOptions o = Options(tl, 21);
  for (const std::string kind : {"context", "absent", "swap"}) {
    const AnomalyKindResult r = RunAnomalyKind(tl, nullptr, kind, o);
    ASSERT_TRUE(r.skipped.empty()) << r.skipped;
    EXPECT_EQ(r.units.size(), kind == "swap" ? 21u : 21u * 12);
    long planted = 0;
    for (const auto& u : r.units) planted += u.planted;
    EXPECT_GT(planted, 0) << kind;
    // Context and absence stand out of this routine; a swapped day is a weekend day at work or a
    // weekday away, all of whose hours are unusual.
    EXPECT_GT(r.auc, 0.9) << kind;
    EXPECT_GT(r.baseline_auc, 0.5) << kind;
    EXPECT_LE(r.baseline_auc, 1) << kind;
    EXPECT_GT(r.test_tpr, 0.5) << kind;
    EXPECT_LT(r.test_fpr, 0.25) << kind;
    EXPECT_EQ(r.roc.front().fpr, 0);
    EXPECT_EQ(r.roc.back().tpr, 1);
  }
}

TEST(AnomalyEval, OptionsAndTimelinesItCannotUse) {
  io::Timeline tl = Office(21);
  AnomalyEvalOptions o = Options(tl);
  o.test_days = 15;  // leaves 6 days to learn from
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(tl); }, {"test_days", "1 .. 14"}));
  o.test_days = 7;
  o.window_h = 5;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(tl); }, {"window_h", "divide 24"}));
  o.window_h = 2;
  o.false_alarm_rate = 1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(tl); }, {"false_alarm_rate"}));
  o.false_alarm_rate = 0.05;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunAnomalyKind(tl, nullptr, "party", o); },
                                      {"unknown anomaly kind 'party'"}));
  tl.location_names[2] = "garden";
  o.presence.labels = LabelSet(tl.location_names);
  EXPECT_EQ(OutsidePlace(tl), -1);
  EXPECT_EQ(RunAnomalyKind(tl, nullptr, "absent", o).skipped,
            "the timeline has no place named Outside");
  for (int p : PlantAnomalies(tl, nullptr, "absent", o).planted) EXPECT_EQ(p, -1);
  o.context.labels = LabelSet({"a", "b"});
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunAnomalyKind(tl, nullptr, "context", o); },
                                      {"context maps' labels"}));
}

}  // namespace
}  // namespace hsm::eval
