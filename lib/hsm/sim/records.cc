#include "hsm/sim/records.h"

#include <cmath>
#include <cstdio>

#include "hsm/core/time.h"

namespace hsm::sim {

std::string HhMm(double sod) {
  const int m = static_cast<int>(std::floor(sod / 60.0 + 1e-9));
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d:%02d", (m / 60) % 100, m % 60);
  return buf;
}

Json TaskRecord::ToJson() const {
  return {{"day", day},
          {"start", HhMm(start_s - day * kSecondsPerDay)},
          {"finish", HhMm(finish_s - day * kSecondsPerDay)},
          {"start_s", start_s},
          {"finish_s", finish_s},
          {"task", task},
          {"target", target},
          {"person", person},
          {"reward", reward},
          {"context", context},
          {"requested", requested},
          {"disturbance", disturbance},
          {"mode", mode},
          {"route", route},
          {"item_from", item_from},
          {"item_from_s", item_from_s},
          {"outcome", outcome}};
}

}  // namespace hsm::sim
