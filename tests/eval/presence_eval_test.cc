// Presence a week ahead (eval/presence_eval.h): on a synthetic weekly routine every model beats a
// constant guess, hsm's presence map and the per-slot frequencies learn the weekday / weekend
// pattern FreMEn's two components cannot hold whole; scores add up over the test weeks.
#include "hsm/eval/presence_eval.h"

#include <gtest/gtest.h>

#include <string>

#include "common/routine_timeline.h"
#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace {

using hsm::testing::ThrowsWith;

constexpr int kDay = io::Timeline::kMinutesPerDay;

io::Timeline Routine(int days) { return hsm::testing::OfficeRoutine(days, 3); }

TEST(PresenceEval, EveryModelLearnsTheRoutineAndTheSlotModelsBeatTwoComponents) {
  const io::Timeline tl = Routine(5 * 7 + 3);  // 5 whole weeks and 3 days (not scored)
  PresenceEvalOptions o;
  o.presence.labels = LabelSet(tl.location_names);
  const PresenceEvalResult r = RunPresenceEval(tl, o);
  EXPECT_EQ(r.test_weeks, 3);
  ASSERT_EQ(r.models.size(), 3u);
  // A constant guess at each place's share scores about 0.12 here.
  for (const auto& m : r.models) {
    EXPECT_EQ(m.samples, 3LL * 7 * kDay * 3) << m.model;
    EXPECT_EQ(m.week_brier.size(), 3u);
    EXPECT_LT(m.brier, 0.10) << m.model;
    EXPECT_GT(m.log_loss, 0) << m.model;
    EXPECT_EQ(m.reliability.samples, m.samples);
  }
  EXPECT_EQ(r.models[0].model, "hsm");
  EXPECT_EQ(r.models[1].model, "frequency");
  EXPECT_EQ(r.models[2].model, "fremen");
  EXPECT_LT(r.models[0].brier, 0.02);
  EXPECT_LT(r.models[1].brier, 0.02);
  EXPECT_LT(r.models[0].brier, r.models[2].brier);
  EXPECT_LT(r.models[1].brier, r.models[2].brier);
  // More components bring FreMEn closer.
  PresenceEvalOptions o8 = o;
  o8.fremen_order = 8;
  EXPECT_LT(RunPresenceEval(tl, o8).models[2].brier, r.models[2].brier);
}

TEST(PresenceEval, OptionsItCannotUse) {
  const io::Timeline tl = Routine(14);
  PresenceEvalOptions o;
  o.presence.labels = LabelSet(tl.location_names);
  o.first_test_week = 2;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunPresenceEval(tl, o); },
                                      {"first_test_week must be in 1 .. 1", "2 whole weeks"}));
  o.first_test_week = 1;
  o.fremen_order = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunPresenceEval(tl, o); }, {"fremen_order"}));
  o.fremen_order = 2;
  o.presence.labels = LabelSet({"a", "b"});
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunPresenceEval(tl, o); }, {"the timeline's places"}));
}

}  // namespace
}  // namespace hsm::eval
