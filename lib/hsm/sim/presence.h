#pragma once
// The presence forecast of the simulated robot (simulator.h): how likely someone is at a PSL at
// a time, from this policy's own sightings.
//
//   Presence(psl, s) = w * last_seen + (1 - w) * P_hist(s),  w = exp(-(s - t_last) / memory_s)
//
// for the state (someone there or not) seen at t_last today; P_hist alone before the first
// sighting of the day, and 0 after the simulated day. P_hist pools the past sightings (ticks
// seen, ticks someone was there) at three levels, each the prior of the next with
// m = presence_pooling_ticks pseudo-ticks:
//   P0 = (present + a) / (seen + a + b)    the PSL at any time, Beta(a, b) prior
//   P1 = (present + m P0) / (seen + m)     the same time-of-day slot (presence_slot_s), any day
//   P_hist = (present + m P1) / (seen + m) the same slot on the same weekday (day 0: Monday).
// Without history (the no-history policy, or presence_history false) P_hist = a / (a + b).
#include <utility>
#include <vector>

#include "hsm/sim/simulate_options.h"

namespace hsm::sim {

class PresenceHistory {
 public:
  // `num_psls` PSLs; the options' presence_* fields (presence_history is ignored: use_history
  // says whether P_hist learns); the simulated day ends at day_end_s (seconds since midnight).
  PresenceHistory(int num_psls, const SimulateOptions& o, bool use_history, double day_end_s);

  // Starts day `day` (a new day, no sighting yet; the history stays).
  void BeginDay(int day);
  // A sighting of `psl` at t (sod seconds since midnight of today): someone there or not.
  void Record(int psl, double t, double sod, bool present);

  // The forecast P(someone at psl) at absolute time t (header).
  double Presence(int psl, double t) const;
  // Whether someone was at `psl` at today's last sighting (false before the first).
  bool LastSeenPresent(int psl) const { return last_seen_[psl].second; }

  // The time-of-day slot of sod, and its index among the week's slots on day `day`.
  int SlotsPerDay() const { return slots_; }
  int Slot(double sod) const;
  int WeekSlot(int day, int slot) const { return (day % 7) * slots_ + slot; }
  // Ticks seen / someone present at `psl` in slot `week_slot` (WeekSlot), and at any time.
  int Seen(int psl, int week_slot) const { return seen_[psl][week_slot]; }
  int Present(int psl, int week_slot) const { return present_[psl][week_slot]; }
  int SeenTotal(int psl) const { return seen_total_[psl]; }
  int PresentTotal(int psl) const { return present_total_[psl]; }

 private:
  const SimulateOptions& o_;
  bool use_history_;
  double day_end_s_;
  int slots_;
  int day_ = 0;
  std::vector<std::vector<int>> seen_, present_;    // [PSL][weekday * slots + slot]
  std::vector<int> seen_total_, present_total_;     // [PSL]
  std::vector<std::pair<double, bool>> last_seen_;  // today's last sighting per PSL
};

}  // namespace hsm::sim
