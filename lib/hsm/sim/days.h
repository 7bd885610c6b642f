#pragma once
// The days every policy runs on: the people's true days (SampleDay, or a caller's sampler) and
// the day's calls resolved to PSLs, scripted and random (world.h: calls, call_rate_per_hour).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hsm/planning/behaviour_table.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// A call of the day, resolved to PSLs (shared by every policy).
struct DayCall {
  double sod = 0;  // seconds since midnight
  int caller = -1, receiver = -1;
  int pickup_psl = -1, target_psl = -1;
  std::string task;
  planning::Priority priority = planning::Priority::kNormal;
};

struct DayData {
  std::vector<PersonDay> people;
  std::vector<DayCall> calls;  // sorted by time, scripted before random ones at equal times
};

// A call in one policy's day: heard yet, served, and not to be tried again before retry_after
// (absolute seconds).
struct CallState {
  DayCall call;
  bool received = false, done = false;
  double retry_after = -std::numeric_limits<double>::infinity();
};

// The people's true days; default sim::SampleDay(world, day, seed).
using DaySampler = std::function<std::vector<PersonDay>(int day)>;

// Days 0..days-1: the people (sampler, else SampleDay(w, d, seed)) and the calls. A call goes to
// the caller's PSL at its time (the pickup) and the receiver's (the target; the caller when the
// call names nobody), or the PSL of their segment nearest in time; it is left out when either is
// away all day. Random calls (seeds.h): each present person calls with probability
// call_rate_per_hour * step_s / 3600 per tick, for the non-message task of highest utility in
// their true context. DataError when the sampler gives the wrong number of people or a scripted
// call names an unknown task.
std::vector<DayData> SampleDays(const World& w, const planning::BehaviourTable& table, int days,
                                uint64_t seed, const DaySampler& sampler);

}  // namespace hsm::sim
