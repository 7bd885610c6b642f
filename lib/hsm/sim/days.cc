#include "hsm/sim/days.h"

#include <algorithm>
#include <limits>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/sim/seeds.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {

using planning::Priority;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::vector<DayData> SampleDays(const World& w, const planning::BehaviourTable& table, int days,
                                uint64_t seed, const DaySampler& sampler) {
  std::vector<DayData> out(days);
  for (int d = 0; d < days; ++d) {
    DayData& dd = out[d];
    dd.people = sampler ? sampler(d) : SampleDay(w, d, seed);
    HSM_CHECK(dd.people.size() == w.people.size(), DataError, "day ", d, ": the sampler gave ",
              dd.people.size(), " people, the world has ", w.people.size());
    // A person's PSL around sod: the segment at sod, else the one nearest in time (jittered
    // block edges may leave a scripted 13:00 call a few seconds before the caller sits down);
    // -1 when the person is away all day.
    auto psl_near = [&](int person, double sod) {
      const PersonDay& pd = dd.people[person];
      if (pd.absent) return -1;
      int best = -1;
      double gap = kInf;
      for (const Segment& s : pd.segments) {
        const double g = sod < s.from_s ? s.from_s - sod : (sod >= s.to_s ? sod - s.to_s : 0.0);
        if (g < gap) {
          gap = g;
          best = s.psl;
        }
      }
      return best;
    };
    auto resolve = [&](DayCall c) {
      c.pickup_psl = psl_near(c.caller, c.sod);
      if (c.receiver < 0) c.receiver = c.caller;
      c.target_psl = psl_near(c.receiver, c.sod);
      if (c.pickup_psl < 0 || c.target_psl < 0) return;  // caller or receiver away all day
      dd.calls.push_back(c);
    };
    for (const Call& c : w.calls) {
      if (c.day != d) continue;
      table.Task(c.task);  // DataError for an unknown task
      DayCall dc;
      dc.sod = c.time_s;
      dc.caller = c.caller;
      dc.receiver = c.to;
      dc.task = c.task;
      dc.priority = planning::ParsePriority(c.priority, w.path + ": calls: ");
      resolve(dc);
    }
    if (w.call_rate_per_hour > 0) {
      // Each present person calls with probability rate * step per tick, for the task of
      // highest utility in their true context (none when nothing has a positive utility).
      const double pr = w.call_rate_per_hour * w.step_s / 3600.0;
      const uint64_t call_seed = Mix(Mix(seed, kCallSalt), d);
      long tick = 0;
      for (double sod = w.day_start_s; sod < w.day_end_s - 1e-9;
           sod = w.day_start_s + (++tick) * w.step_s) {
        for (size_t p = 0; p < w.people.size(); ++p) {
          auto s = SegmentAt(dd.people[p], sod);
          if (!s || HashUniform01(call_seed, tick * 4096 + p) >= pr) continue;
          std::string best;
          double bu = 0;
          for (const auto& [name, spec] : table.tasks) {
            if (spec.is_message()) continue;
            const double u = table.Utility(spec, s->context, Priority::kNormal);
            if (u > bu) {
              bu = u;
              best = name;
            }
          }
          if (best.empty()) continue;
          DayCall dc;
          dc.sod = sod;
          dc.caller = static_cast<int>(p);
          dc.task = best;
          resolve(dc);
        }
      }
    }
    std::stable_sort(dd.calls.begin(), dd.calls.end(),
                     [](const DayCall& a, const DayCall& b) { return a.sod < b.sod; });
  }
  return out;
}

}  // namespace hsm::sim
