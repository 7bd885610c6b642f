#pragma once
// A synthetic activity timeline of one office worker's weekly routine, for the tests of the
// protocols that replay timelines (routine anomalies, presence).
#include <cstdint>

#include "hsm/core/distribution.h"
#include "hsm/io/timeline.h"

namespace hsm::testing {

// `days` days (day 0 a Monday): on weekdays 9:00-12:00 and 13:00-17:00 at the desk working,
// 12:00-13:00 in the kitchen eating, otherwise outside (no activity); weekends outside. Each day
// starts up to 20 minutes late (seeded), so that days are alike, not equal. Activities None,
// work, eat; places desk, kitchen, Outside.
inline io::Timeline OfficeRoutine(int days, uint64_t seed = 5) {
  constexpr int kDay = io::Timeline::kMinutesPerDay;
  io::Timeline tl;
  tl.activity_names = {"None", "work", "eat"};
  tl.location_names = {"desk", "kitchen", "Outside"};
  tl.none_activity = 0;
  Rng rng(seed);
  for (int d = 0; d < days; ++d) {
    const int late = static_cast<int>(rng.Next() % 21);
    for (int m = 0; m < kDay; ++m) {
      const int h = (m - late) / 60;
      int a = 0, l = 2;
      if (d % 7 < 5 && m >= late && h >= 9 && h < 17) {
        a = h == 12 ? 2 : 1;
        l = h == 12 ? 1 : 0;
      }
      tl.activity.push_back(a);
      tl.location.push_back(l);
    }
  }
  return tl;
}

}  // namespace hsm::testing
