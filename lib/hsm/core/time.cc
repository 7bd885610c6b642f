#include "hsm/core/time.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hsm/core/error.h"

namespace hsm {

void PeriodicityOptions::Check() const {
  HSM_CHECK(!name.empty(), ConfigError, "periodicity: name is empty");
  HSM_CHECK(std::isfinite(period_s) && period_s > 0, ConfigError, "periodicity '", name,
            "': period_s must be > 0, got ", period_s);
  HSM_CHECK(std::isfinite(slot_s) && slot_s > 0 && slot_s <= period_s, ConfigError, "periodicity '",
            name, "': slot_s must be in (0, period_s], got ", slot_s);
  const double n = period_s / slot_s;
  HSM_CHECK(std::abs(n - std::round(n)) < 1e-9 * n, ConfigError, "periodicity '", name,
            "': period_s (", period_s, ") must be a whole number of slots of ", slot_s, " s");
  HSM_CHECK(n <= 1e7, ConfigError, "periodicity '", name, "': too many slots (", n, ")");
  HSM_CHECK(std::isfinite(offset_s), ConfigError, "periodicity '", name, "': offset_s not finite");
  HSM_CHECK(kind == "slots" || kind == "spectral", ConfigError, "periodicity '", name,
            "': kind must be slots or spectral, got '", kind, "'");
  if (!spectral()) return;
  HSM_CHECK(std::isfinite(shortest_s) && shortest_s >= 2 * slot_s && shortest_s <= period_s,
            ConfigError, "periodicity '", name,
            "': shortest_s must be in [2 slot_s, period_s] (a sample per slot_s sees no shorter "
            "period), got ",
            shortest_s);
  HSM_CHECK(harmonics() <= 1000, ConfigError, "periodicity '", name, "': period_s / shortest_s (",
            harmonics(), " harmonics) must be at most 1000");
  HSM_CHECK(max_components >= 0 && max_components <= std::min(16, harmonics()), ConfigError,
            "periodicity '", name,
            "': max_components must be in [0, min(16, harmonics = ", harmonics(), ")], got ",
            max_components);
  HSM_CHECK(std::isfinite(order_window_s) && order_window_s >= slot_s, ConfigError, "periodicity '",
            name, "': order_window_s must be >= slot_s, got ", order_window_s);
}

int PeriodicityOptions::harmonics() const {
  return static_cast<int>(std::floor(period_s / shortest_s + 1e-9));
}

Periodicity::Periodicity(const PeriodicityOptions& o) : o_(o) {
  o_.Check();
  num_slots_ = static_cast<int>(std::llround(o_.period_s / o_.slot_s));
}

Periodicity Periodicity::Day(double slot_s, double offset_s) {
  return Periodicity({"day", kSecondsPerDay, slot_s, offset_s});
}

Periodicity Periodicity::Week(double slot_s, double offset_s) {
  return Periodicity({"week", kSecondsPerWeek, slot_s, offset_s});
}

long long Periodicity::AbsoluteSlot(double t) const {
  return static_cast<long long>(std::floor((t + o_.offset_s) / o_.slot_s));
}

int Periodicity::Slot(double t) const {
  long long a = AbsoluteSlot(t) % num_slots_;
  if (a < 0) a += num_slots_;
  return static_cast<int>(a);
}

std::string Periodicity::SlotLabel(int slot) const {
  const double start = slot * o_.slot_s;
  const long long day = static_cast<long long>(start / kSecondsPerDay);
  const double sec = start - day * kSecondsPerDay;
  char buf[64];
  const int hh = static_cast<int>(sec / 3600), mm = static_cast<int>(std::fmod(sec, 3600) / 60);
  static const char* kDays[] = {"Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"};
  if (o_.period_s >= kSecondsPerWeek && std::fmod(o_.period_s, kSecondsPerWeek) == 0)
    std::snprintf(buf, sizeof buf, "%s %02d:%02d", kDays[day % 7], hh, mm);
  else if (o_.period_s > kSecondsPerDay)
    std::snprintf(buf, sizeof buf, "day %lld %02d:%02d", day, hh, mm);
  else
    std::snprintf(buf, sizeof buf, "%02d:%02d", hh, mm);
  return buf;
}

std::string FormatDayTime(double t) {
  const long long day = static_cast<long long>(std::floor(t / kSecondsPerDay));
  const double sec = t - day * kSecondsPerDay;
  char buf[64];
  std::snprintf(buf, sizeof buf, "day %lld %02d:%02d", day, static_cast<int>(sec / 3600),
                static_cast<int>(std::fmod(sec, 3600) / 60));
  return buf;
}

}  // namespace hsm
