#include "hsm/sim/presence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/time.h"

namespace hsm::sim {

PresenceHistory::PresenceHistory(int num_psls, const SimulateOptions& o, bool use_history,
                                 double day_end_s)
    : o_(o),
      use_history_(use_history),
      day_end_s_(day_end_s),
      slots_(static_cast<int>(std::ceil(kSecondsPerDay / o.presence_slot_s))) {
  seen_.assign(num_psls, std::vector<int>(7 * slots_, 0));
  present_.assign(num_psls, std::vector<int>(7 * slots_, 0));
  seen_total_.assign(num_psls, 0);
  present_total_.assign(num_psls, 0);
  last_seen_.assign(num_psls, {-std::numeric_limits<double>::infinity(), false});
}

void PresenceHistory::BeginDay(int day) {
  day_ = day;
  last_seen_.assign(last_seen_.size(), {-std::numeric_limits<double>::infinity(), false});
}

int PresenceHistory::Slot(double sod) const {
  return std::clamp(static_cast<int>(std::floor(sod / o_.presence_slot_s)), 0, slots_ - 1);
}

void PresenceHistory::Record(int psl, double t, double sod, bool present) {
  const int ws = WeekSlot(day_, Slot(sod));
  ++seen_[psl][ws];
  ++seen_total_[psl];
  if (present) {
    ++present_[psl][ws];
    ++present_total_[psl];
  }
  last_seen_[psl] = {t, present};
}

double PresenceHistory::Presence(int psl, double t) const {
  const SimulateOptions& o = o_;
  const double sod = t - day_ * kSecondsPerDay;
  if (sod >= day_end_s_) return 0;
  double hist = o.presence_prior_present / (o.presence_prior_present + o.presence_prior_absent);
  if (use_history_) {
    // Pooled estimates, each the prior of the next with presence_pooling_ticks pseudo-ticks:
    // the PSL at any time (Beta(a, b) prior), this time of day on any day, this time of day on
    // this weekday.
    const int slot = Slot(sod), n = slots_;
    hist = (present_total_[psl] + o.presence_prior_present) /
           (seen_total_[psl] + o.presence_prior_present + o.presence_prior_absent);
    int seen_day = 0, present_day = 0;
    for (int d = 0; d < 7; ++d) {
      seen_day += seen_[psl][d * n + slot];
      present_day += present_[psl][d * n + slot];
    }
    const double m = o.presence_pooling_ticks;
    hist = (present_day + m * hist) / (seen_day + m);
    const int ws = WeekSlot(day_, slot);
    hist = (present_[psl][ws] + m * hist) / (seen_[psl][ws] + m);
  }
  const auto& [t_last, was] = last_seen_[psl];
  if (!std::isfinite(t_last)) return hist;
  const double wgt = std::exp(-std::max(0.0, t - t_last) / o.presence_memory_s);
  return wgt * (was ? 1.0 : 0.0) + (1 - wgt) * hist;
}

}  // namespace hsm::sim
