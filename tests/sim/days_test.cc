// The sampled days (days.h): calls resolved to PSLs, random calls, checks.
#include "hsm/sim/days.h"

#include <gtest/gtest.h>

#include "hsm/core/error.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using testing::At;
using testing::kConcentrating;
using testing::kNapping;

const planning::BehaviourTable kTable = planning::BehaviourTable::Thesis();

// alice sits down at A at 08:00:10, bob is at B from 08:00.
std::vector<PersonDay> Morning(int /*day*/) {
  return {At(0, kConcentrating, 8 * 3600.0 + 10, 9 * 3600.0),
          At(1, kNapping, 8 * 3600.0, 9 * 3600.0)};
}

Call ScriptedCall(int day, double time_s, int caller, const std::string& task, int to = -1,
                  const std::string& priority = "normal") {
  Call c;
  c.day = day;
  c.time_s = time_s;
  c.caller = caller;
  c.task = task;
  c.to = to;
  c.priority = priority;
  return c;
}

TEST(Days, ScriptedCallsGoToTheNearestPslsOfCallerAndReceiver) {
  World w = testing::HandWorld();
  w.calls = {ScriptedCall(0, 8 * 3600.0, 0, "deliver_document", 1, "important"),
             ScriptedCall(0, 8.5 * 3600, 1, "turn_off_lights"),
             ScriptedCall(1, 8.5 * 3600, 0, "serve_coffee")};
  const std::vector<DayData> days = SampleDays(w, kTable, 2, 1, Morning);
  ASSERT_EQ(days.size(), 2u);
  ASSERT_EQ(days[0].people.size(), 2u);
  ASSERT_EQ(days[0].calls.size(), 2u);
  const DayCall& doc = days[0].calls[0];
  EXPECT_EQ(doc.sod, 8 * 3600.0);
  EXPECT_EQ(doc.caller, 0);
  EXPECT_EQ(doc.receiver, 1);
  EXPECT_EQ(doc.pickup_psl, 0);  // alice sits down 10 s after calling
  EXPECT_EQ(doc.target_psl, 1);
  EXPECT_EQ(doc.task, "deliver_document");
  EXPECT_EQ(doc.priority, planning::Priority::kImportant);
  const DayCall& lights = days[0].calls[1];
  EXPECT_EQ(lights.receiver, 1);  // no receiver: the caller
  EXPECT_EQ(lights.pickup_psl, 1);
  EXPECT_EQ(lights.target_psl, 1);
  ASSERT_EQ(days[1].calls.size(), 1u);
  EXPECT_EQ(days[1].calls[0].task, "serve_coffee");
}

TEST(Days, ACallerAwayAllDayCallsNobody) {
  World w = testing::HandWorld();
  w.calls = {ScriptedCall(0, 8.5 * 3600, 0, "serve_coffee")};
  const auto alice_absent = [](int day) {
    std::vector<PersonDay> p = Morning(day);
    p[0].absent = true;
    return p;
  };
  EXPECT_TRUE(SampleDays(w, kTable, 1, 1, alice_absent)[0].calls.empty());
}

TEST(Days, BadSamplersAndTasksAreDataErrors) {
  World w = testing::HandWorld();
  EXPECT_THROW(SampleDays(w, kTable, 1, 1, [](int) { return std::vector<PersonDay>(1); }),
               DataError);
  w.calls = {ScriptedCall(0, 8.5 * 3600, 0, "juggle")};
  EXPECT_THROW(SampleDays(w, kTable, 1, 1, Morning), DataError);
}

TEST(Days, RandomCallsAskForTheBestTaskOfTheTrueContext) {
  World w = testing::HandWorld();
  w.call_rate_per_hour = 60;  // probability 1 per 60 s tick: every present person every tick
  w.calls = {ScriptedCall(0, 8 * 3600.0 + 120, 1, "deliver_message", 0)};
  const DayData d = SampleDays(w, kTable, 1, 1, Morning)[0];
  // 60 ticks from 08:00: bob every tick, alice from 08:01 (she sits down at 08:00:10).
  ASSERT_EQ(d.calls.size(), 60u + 59u + 1u);
  for (size_t i = 1; i < d.calls.size(); ++i) EXPECT_LE(d.calls[i - 1].sod, d.calls[i].sod);
  int coffee = 0, lights = 0;
  for (const DayCall& c : d.calls) {
    if (c.task == "deliver_message") continue;
    EXPECT_EQ(c.receiver, c.caller);
    EXPECT_EQ(c.target_psl, c.caller);  // alice at A (0), bob at B (1)
    if (c.caller == 0) coffee += c.task == "serve_coffee";
    if (c.caller == 1) lights += c.task == "turn_off_lights";
  }
  EXPECT_EQ(coffee, 59);
  EXPECT_EQ(lights, 60);
  // At 08:02 the scripted call comes before that tick's random ones.
  auto it = std::find_if(d.calls.begin(), d.calls.end(),
                         [](const DayCall& c) { return c.sod == 8 * 3600.0 + 120; });
  ASSERT_NE(it, d.calls.end());
  EXPECT_EQ(it->task, "deliver_message");
}

TEST(Days, RandomCallsAreSeeded) {
  World w = testing::HandWorld();
  w.call_rate_per_hour = 6;
  auto times = [&](uint64_t seed) {
    const std::vector<DayData> days = SampleDays(w, kTable, 1, seed, Morning);
    std::vector<double> t;
    for (const DayCall& c : days[0].calls) t.push_back(c.sod);
    return t;
  };
  EXPECT_EQ(times(3), times(3));
  EXPECT_NE(times(3), times(4));
  EXPECT_FALSE(times(3).empty());
}

}  // namespace
}  // namespace hsm::sim
