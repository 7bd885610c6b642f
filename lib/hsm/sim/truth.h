#pragma once
// The people's true whereabouts in the simulated day (what the camera and the rewards see).
#include <optional>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// The segment of `d` at sod (seconds since midnight); nullopt when away (or absent all day).
std::optional<Segment> SegmentAt(const PersonDay& d, double sod);

// The lowest-index person at PSL `psl` at sod (-1: nobody); their true context in *context
// (when not null).
int PersonAt(const std::vector<PersonDay>& people, int psl, double sod, int* context);

// A truth.jsonl record: {"t", "day", "time" (HH:MM), "people": [{"person", "psl" (null when
// away), "context" ("away")}]} at t = day * 86400 + sod.
Json TruthRecord(const World& w, const std::vector<PersonDay>& people, int day, double t,
                 double sod);

}  // namespace hsm::sim
