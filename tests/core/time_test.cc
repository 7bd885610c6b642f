#include "hsm/core/time.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm {
namespace {

using testing::ThrowsWith;

constexpr double kHour = 3600.0;

TEST(Periodicity, DayOf15MinuteSlotsHas96Slots) {
  const Periodicity d = Periodicity::Day(900);
  EXPECT_EQ(d.num_slots(), 96);
  EXPECT_EQ(d.name(), "day");
  EXPECT_EQ(d.options().period_s, 86400.0);
}

TEST(Periodicity, DaySlotsFoldAtMidnight) {
  const Periodicity d = Periodicity::Day(900);
  EXPECT_EQ(d.Slot(0), 0);
  EXPECT_EQ(d.Slot(899.999), 0);
  EXPECT_EQ(d.Slot(900), 1);
  EXPECT_EQ(d.Slot(8 * kHour + 30 * 60), 34);  // 08:30 = 8 * 4 + 2
  EXPECT_EQ(d.Slot(86399), 95);
  EXPECT_EQ(d.Slot(86400), 0);
  EXPECT_EQ(d.Slot(3 * 86400 + 901), 1);
}

TEST(Periodicity, WeekSlotOfDayEightAtOneAm) {
  const Periodicity w = Periodicity::Week(900);
  EXPECT_EQ(w.num_slots(), 672);
  // Day 8 01:00 is day 1 of the second week, 01:00: 1 * 96 + 4.
  EXPECT_EQ(w.Slot(8 * 86400 + 1 * kHour), 24 * 4 + 4);
  EXPECT_EQ(w.Slot(7 * 86400), 0);
  EXPECT_EQ(w.Slot(7 * 86400 - 1), 671);
}

TEST(Periodicity, AbsoluteSlotCountsFromTimeZero) {
  const Periodicity d = Periodicity::Day(900);
  EXPECT_EQ(d.AbsoluteSlot(0), 0);
  EXPECT_EQ(d.AbsoluteSlot(86400), 96);
  EXPECT_EQ(d.AbsoluteSlot(86400 + 1799), 97);
  EXPECT_EQ(d.AbsoluteSlot(-1), -1);
}

TEST(Periodicity, OffsetIsAddedBeforeFolding) {
  const Periodicity d = Periodicity::Day(900, kHour);  // local time = t + 1 h
  EXPECT_EQ(d.Slot(0), 4);
  EXPECT_EQ(d.Slot(23 * kHour), 0);
  EXPECT_EQ(d.Slot(23 * kHour - 1), 95);
  EXPECT_EQ(d.AbsoluteSlot(0), 4);
  // Unix time 0 was a Thursday: an offset of 3 days makes week slot 0 Monday 00:00.
  const Periodicity w = Periodicity::Week(900, 3 * 86400);
  EXPECT_EQ(w.Slot(0), 3 * 96);
  EXPECT_EQ(w.SlotLabel(w.Slot(0)), "Thu 00:00");
}

TEST(Periodicity, NegativeTimesFoldIntoRange) {
  const Periodicity d = Periodicity::Day(900);
  EXPECT_EQ(d.Slot(-1), 95);
  EXPECT_EQ(d.Slot(-900), 95);
  EXPECT_EQ(d.Slot(-900.5), 94);
  EXPECT_EQ(d.Slot(-86400), 0);
  EXPECT_EQ(d.Slot(-86400 - 1), 95);
}

TEST(Periodicity, CustomPeriodicity) {
  const Periodicity hourly({"hour", kHour, 600, 0});
  EXPECT_EQ(hourly.num_slots(), 6);
  EXPECT_EQ(hourly.Slot(kHour + 1250), 2);
}

TEST(Periodicity, SlotLabels) {
  EXPECT_EQ(Periodicity::Day(900).SlotLabel(34), "08:30");
  EXPECT_EQ(Periodicity::Day(900).SlotLabel(95), "23:45");
  EXPECT_EQ(Periodicity::Week(900).SlotLabel(24 * 4 + 4), "Tue 01:00");
  EXPECT_EQ(Periodicity::Week(900).SlotLabel(671), "Sun 23:45");
  EXPECT_EQ(Periodicity({"2days", 2 * 86400, 3600, 0}).SlotLabel(25), "day 1 01:00");
}

TEST(FormatDayTime, LabelsDayAndTime) {
  EXPECT_EQ(FormatDayTime(2 * 86400 + 14 * kHour + 5 * 60), "day 2 14:05");
  EXPECT_EQ(FormatDayTime(0), "day 0 00:00");
}

TEST(PeriodicityOptions, SlotNotDividingThePeriodIsAConfigError) {
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"day", 86400, 7000, 0});
      },
      {"periodicity 'day'", "whole number of slots of 7000"}));
}

TEST(PeriodicityOptions, BadValuesAreConfigErrors) {
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"day", 86400, 0, 0});
      },
      {"slot_s must be in (0, period_s], got 0"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"day", 86400, 2 * 86400, 0});
      },
      {"slot_s must be in (0, period_s]"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"day", -5, 1, 0});
      },
      {"period_s must be > 0, got -5"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { Periodicity({"", 86400, 900, 0}); }, {"name is empty"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"day", 86400, 900, std::numeric_limits<double>::quiet_NaN()});
      },
      {"offset_s not finite"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] {
        Periodicity({"fine", 1e8, 1, 0});
      },
      {"too many slots"}));
}

}  // namespace
}  // namespace hsm
