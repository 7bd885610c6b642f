#pragma once
// Time: timestamps are seconds (double) on the data's own clock; periodicity functions q(t) of
// thesis §3.1 map a global timestamp to a local slot of a period (time of day, time of week, ...).
#include <string>

namespace hsm {

constexpr double kSecondsPerMinute = 60.0;
constexpr double kSecondsPerDay = 86400.0;
constexpr double kSecondsPerWeek = 7 * kSecondsPerDay;

struct PeriodicityOptions {
  std::string name = "day";          // label used in files and reports
  double period_s = kSecondsPerDay;  // period length, seconds
  double slot_s = 900.0;  // slot length, seconds (default 15 min); period_s / slot_s slots
  // Added to t before folding, seconds. With Unix timestamps (1970-01-01 was a Thursday) an
  // offset of 3 days makes week slot 0 Monday 00:00 UTC; add the UTC offset for local time.
  double offset_s = 0.0;
  // "slots": one value per slot of the period (thesis §3.1). "spectral": periodic components
  // at the harmonics period_s / j, j = 1 .. period_s / shortest_s, in the manner of FreMEn
  // (Krajnik et al.), so rhythms other than the period itself (12 h, 8 h shifts, 3.5 days) are
  // found from the data; slot_s is then the length of one sample.
  std::string kind = "slots";
  double shortest_s = 6 * 3600.0;  // spectral: the shortest period, >= 2 slot_s (Nyquist)
  int max_components = 4;          // spectral: the most components a context uses
  // spectral: how many components to use is chosen by the predictive likelihood of about the
  // latest this many seconds of a place's samples.
  double order_window_s = kSecondsPerWeek;
  void Check() const;
  bool spectral() const { return kind == "spectral"; }
  // spectral: the number of harmonics, floor(period_s / shortest_s).
  int harmonics() const;
  bool operator==(const PeriodicityOptions&) const = default;
};

// q(t) of thesis §3.1 for one periodicity.
class Periodicity {
 public:
  explicit Periodicity(const PeriodicityOptions& o);
  static Periodicity Day(double slot_s = 900.0, double offset_s = 0.0);
  static Periodicity Week(double slot_s = 900.0, double offset_s = 0.0);

  const PeriodicityOptions& options() const { return o_; }
  const std::string& name() const { return o_.name; }
  int num_slots() const { return num_slots_; }
  // Local slot q(t) in [0, num_slots).
  int Slot(double t) const;
  // Global slot index floor((t + offset) / slot): changes whenever the local slot changes.
  long long AbsoluteSlot(double t) const;
  // "Wed 08:15" style label of a slot's start (day names for periods of whole weeks).
  std::string SlotLabel(int slot) const;

 private:
  PeriodicityOptions o_;
  int num_slots_;
};

// "day 3 14:05" style label of a timestamp measured from the data's time 0.
std::string FormatDayTime(double t);

}  // namespace hsm
