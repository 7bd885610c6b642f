// The presence forecast (presence.h) on hand-fed sightings.
#include "hsm/sim/presence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hsm::sim {
namespace {

constexpr double kDay = 86400;
constexpr double kDayEnd = 18 * 3600.0;

SimulateOptions Options() {
  SimulateOptions o;
  o.presence_slot_s = 3600;  // 24 slots a day
  o.presence_prior_present = 1;
  o.presence_prior_absent = 3;
  o.presence_pooling_ticks = 5;
  o.presence_memory_s = 600;
  return o;
}

TEST(PresenceHistory, SlotsOfTheDayAndTheWeek) {
  const SimulateOptions o = Options();
  const PresenceHistory h(1, o, true, kDayEnd);
  EXPECT_EQ(h.SlotsPerDay(), 24);
  EXPECT_EQ(h.Slot(0), 0);
  EXPECT_EQ(h.Slot(3599), 0);
  EXPECT_EQ(h.Slot(3600), 1);
  EXPECT_EQ(h.Slot(-5), 0);         // clamped
  EXPECT_EQ(h.Slot(90000), 23);     // clamped
  EXPECT_EQ(h.WeekSlot(8, 3), 27);  // day 8 is a Tuesday (day 0 a Monday)
}

TEST(PresenceHistory, BeforeAnySightingItIsThePriorMean) {
  const SimulateOptions o = Options();
  for (bool history : {false, true}) {
    PresenceHistory h(2, o, history, kDayEnd);
    h.BeginDay(0);
    EXPECT_DOUBLE_EQ(h.Presence(1, 9 * 3600.0), 0.25) << history;  // a / (a + b) = 1 / 4
    EXPECT_FALSE(h.LastSeenPresent(1));
  }
}

TEST(PresenceHistory, CountsAndPoolingGiveTheThreeLevelEstimate) {
  const SimulateOptions o = Options();
  PresenceHistory h(2, o, true, kDayEnd);
  // Monday (day 0) 09:00-10:00: PSL 0 seen 4 times, someone there 3 times; 14:xx: seen 6 times,
  // always someone. Tuesday (day 1) 09:xx: seen twice, nobody. PSL 1: seen once, nobody.
  h.BeginDay(0);
  for (int i = 0; i < 4; ++i) h.Record(0, 9 * 3600.0 + 60 * i, 9 * 3600.0 + 60 * i, i < 3);
  for (int i = 0; i < 6; ++i) h.Record(0, 14 * 3600.0 + 60 * i, 14 * 3600.0 + 60 * i, true);
  h.Record(1, 9 * 3600.0, 9 * 3600.0, false);
  h.BeginDay(1);
  for (int i = 0; i < 2; ++i) h.Record(0, kDay + 9 * 3600.0 + 60 * i, 9 * 3600.0 + 60 * i, false);
  EXPECT_EQ(h.SeenTotal(0), 12);
  EXPECT_EQ(h.PresentTotal(0), 9);
  EXPECT_EQ(h.Seen(0, h.WeekSlot(0, 9)), 4);
  EXPECT_EQ(h.Present(0, h.WeekSlot(0, 9)), 3);
  EXPECT_EQ(h.Seen(0, h.WeekSlot(1, 9)), 2);
  EXPECT_EQ(h.Present(0, h.WeekSlot(1, 9)), 0);
  EXPECT_EQ(h.SeenTotal(1), 1);

  // Next Monday (day 7) at 09:30, no sighting today yet: P_hist alone.
  h.BeginDay(7);
  const double m = 5;
  const double p0 = (9 + 1.0) / (12 + 1.0 + 3.0);
  const double p1 = (3 + m * p0) / (6 + m);    // 09:xx on any day: 6 seen, 3 present
  const double hist = (3 + m * p1) / (4 + m);  // 09:xx on Mondays: 4 seen, 3 present
  EXPECT_DOUBLE_EQ(h.Presence(0, 7 * kDay + 9.5 * 3600), hist);
  // Tuesday's slot has no presence of its own: pulled below the Monday value.
  h.BeginDay(8);
  const double tuesday = (0 + m * p1) / (2 + m);
  EXPECT_DOUBLE_EQ(h.Presence(0, 8 * kDay + 9.5 * 3600), tuesday);
  EXPECT_LT(tuesday, hist);
  // A slot never seen is the PSL's overall rate (P1 = P0 = P_hist with no counts).
  EXPECT_DOUBLE_EQ(h.Presence(0, 8 * kDay + 16.5 * 3600), p0);

  // Without history the same sightings leave the prior mean.
  PresenceHistory flat(2, o, false, kDayEnd);
  flat.BeginDay(0);
  for (int i = 0; i < 6; ++i) flat.Record(0, 14 * 3600.0 + 60 * i, 14 * 3600.0 + 60 * i, true);
  flat.BeginDay(7);
  EXPECT_DOUBLE_EQ(flat.Presence(0, 7 * kDay + 14.5 * 3600), 0.25);
}

TEST(PresenceHistory, TodaysLastSightingFadesIntoTheHistory) {
  const SimulateOptions o = Options();
  PresenceHistory h(1, o, false, kDayEnd);
  h.BeginDay(2);
  const double t0 = 2 * kDay + 10 * 3600.0;
  h.Record(0, t0, 10 * 3600.0, true);
  EXPECT_TRUE(h.LastSeenPresent(0));
  EXPECT_DOUBLE_EQ(h.Presence(0, t0), 1.0);
  const double w = std::exp(-1.0);  // presence_memory_s later
  EXPECT_DOUBLE_EQ(h.Presence(0, t0 + 600), w * 1.0 + (1 - w) * 0.25);
  EXPECT_DOUBLE_EQ(h.Presence(0, t0 - 100), 1.0);  // before the sighting: full weight
  h.Record(0, t0 + 60, 10 * 3600.0 + 60, false);   // now seen empty
  EXPECT_FALSE(h.LastSeenPresent(0));
  EXPECT_DOUBLE_EQ(h.Presence(0, t0 + 660), w * 0.0 + (1 - w) * 0.25);
  // After the simulated day nobody is there; a new day forgets today's sighting.
  EXPECT_EQ(h.Presence(0, 2 * kDay + kDayEnd), 0.0);
  h.BeginDay(3);
  EXPECT_FALSE(h.LastSeenPresent(0));
  EXPECT_DOUBLE_EQ(h.Presence(0, 3 * kDay + 10 * 3600.0), 0.25);
}

}  // namespace
}  // namespace hsm::sim
