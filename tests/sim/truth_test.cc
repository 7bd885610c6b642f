// The truth helpers (truth.h) and the records' clock (records.h).
#include "hsm/sim/truth.h"

#include <gtest/gtest.h>

#include "hsm/sim/records.h"
#include "sim/sim_test_util.h"

namespace hsm::sim {
namespace {

using testing::kConcentrating;
using testing::kRelaxed;
using testing::kSocial;

PersonDay Two() {
  PersonDay d;
  d.segments = {{8 * 3600.0, 9 * 3600.0, 0, kConcentrating},
                {10 * 3600.0, 11 * 3600.0, 1, kSocial}};
  return d;
}

TEST(Truth, SegmentAtIsHalfOpenAndEmptyOnAnAbsentDay) {
  const PersonDay d = Two();
  EXPECT_FALSE(SegmentAt(d, 8 * 3600.0 - 1).has_value());
  ASSERT_TRUE(SegmentAt(d, 8 * 3600.0).has_value());
  EXPECT_EQ(SegmentAt(d, 8 * 3600.0)->psl, 0);
  EXPECT_FALSE(SegmentAt(d, 9 * 3600.0).has_value());  // [from, to)
  EXPECT_EQ(SegmentAt(d, 10.5 * 3600)->context, kSocial);
  PersonDay absent = Two();
  absent.absent = true;
  EXPECT_FALSE(SegmentAt(absent, 8.5 * 3600).has_value());
}

TEST(Truth, PersonAtGivesTheLowestIndexAndTheirContext) {
  PersonDay other;
  other.segments = {{8.5 * 3600, 12 * 3600.0, 0, kRelaxed}};
  const std::vector<PersonDay> people = {Two(), other};
  int ctx = -1;
  EXPECT_EQ(PersonAt(people, 0, 8.75 * 3600, &ctx), 0);  // both at PSL 0: the first
  EXPECT_EQ(ctx, kConcentrating);
  EXPECT_EQ(PersonAt(people, 0, 9.5 * 3600, &ctx), 1);
  EXPECT_EQ(ctx, kRelaxed);
  ctx = -1;
  EXPECT_EQ(PersonAt(people, 1, 9.5 * 3600, &ctx), -1);
  EXPECT_EQ(ctx, -1);  // untouched
  EXPECT_EQ(PersonAt(people, 1, 10.5 * 3600, nullptr), 0);
}

TEST(Truth, TruthRecordNamesWhereEveryoneIs) {
  World w = testing::HandWorld();
  PersonDay away;
  const Json j = TruthRecord(w, {Two(), away}, 2, 2 * 86400 + 10.25 * 3600, 10.25 * 3600);
  EXPECT_EQ(j["t"].get<double>(), 2 * 86400 + 10.25 * 3600);
  EXPECT_EQ(j["day"].get<int>(), 2);
  EXPECT_EQ(j["time"].get<std::string>(), "10:15");
  ASSERT_EQ(j["people"].size(), 2u);
  EXPECT_EQ(j["people"][0]["person"], "alice");
  EXPECT_EQ(j["people"][0]["psl"], "B");
  EXPECT_EQ(j["people"][0]["context"], "social");
  EXPECT_EQ(j["people"][1]["person"], "bob");
  EXPECT_TRUE(j["people"][1]["psl"].is_null());
  EXPECT_EQ(j["people"][1]["context"], "away");
}

TEST(Records, HhMmRoundsDownToTheMinute) {
  EXPECT_EQ(HhMm(0), "00:00");
  EXPECT_EQ(HhMm(13 * 3600 + 59.9 * 60), "13:59");
  EXPECT_EQ(HhMm(9 * 3600 + 60 - 1e-12), "09:01");  // within 1e-9 of the minute counts as it
  TaskRecord r;
  r.day = 1;
  r.start_s = 86400 + 8 * 3600 + 30;
  r.finish_s = 86400 + 8 * 3600 + 125;
  const Json j = r.ToJson();
  EXPECT_EQ(j["start"], "08:00");
  EXPECT_EQ(j["finish"], "08:02");
  EXPECT_EQ(j["outcome"], "done");
}

}  // namespace
}  // namespace hsm::sim
