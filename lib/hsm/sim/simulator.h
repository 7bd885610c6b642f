#pragma once
// The episode runner of `hsm simulate` (thesis §4.2.1, §4.3): a robot in a sim::World senses the
// people staying locations (PSLs) it sees, maps their contexts with the mapping engine, and
// serves people passively (on call) or actively (task planner), earning the utilities of
// planning::BehaviourTable when tasks finish. Several policies run on the same sampled days:
//
//   hsm         mapping + passive service while the Instant map's mean entropy over the PSLs
//               (nats; a PSL without information counts ln K) is above entropy_threshold, else
//               active service with the planner (planning::ChooseMode, §4.3).
//   passive     mapping + passive service only (MPS): the patrol tour, calls served in order.
//   no-history  active service (no mode switch) with mapping options without periodicities, so
//               no historical maps and no historical presence either.
//   oracle      active service whose forecasts are the truth (one-hot contexts, 0/1 presence).
//
// The parts, each in its own unit: the sampled days and calls (days.h), the camera (sensing.h),
// the presence forecast (presence.h), the service decisions (service_policy.h), the patrol
// (patrol.h), the robot carrying out tasks (execution.h); simulator.cc runs the days and ticks
// that wire them, simulator_outputs.cc writes the results.
//
// Modelling choices (documented at the code that implements them, in those units):
//  * Time t = day * 86400 + seconds since midnight; day 0 is a Monday. Each day runs from
//    world.day_start_s to day_end_s in world.step_s ticks; the robot restarts at robot.start
//    with nothing carried, and pending calls are dropped at the end of the day.
//  * Sensing at every tick, and while driving every robot.sense_interval_s seconds (when > 0):
//    every PSL in the camera's range, field of view and line of sight (grid::VisibleCells, as
//    the replay engine computes it) with someone there yields, per person, a detection
//    j ~ robot.sensing[true][.] and the evidence column sensing[.][j] normalised
//    (mapping::SimulatedClassifier's sampled mode). The camera heads along the direction of
//    travel, and faces the person (the serve pose's theta) at a PSL.
//  * Planning nodes: "start", every PSL (located at its first serve pose), every service point.
//    Travel times are the grid path lengths (grid::PathPlanner, robot radius) over speed_m_s.
//  * Presence forecast of a PSL at time s: w * last_seen + (1 - w) * P_hist(s), with
//    w = exp(-(s - t_last) / presence_memory_s) for the state seen at t_last today. P_hist pools
//    this policy's past observations (ticks seen, ticks someone was there) at three levels, each
//    the prior of the next with m = presence_pooling_ticks pseudo-ticks: the PSL at any time,
//    P0 = (present + a) / (seen + a + b) with a Beta(a, b) prior; the same time-of-day slot
//    (presence_slot_s) on any day, P1 = (present + m P0) / (seen + m); the same slot on the same
//    weekday, P_hist = (present + m P1) / (seen + m). no-history, and hsm with presence_history
//    false, use a / (a + b).
//  * A (task, PSL) pair done once is not a candidate again for repeat_cooldown_s, so the robot
//    cannot farm the same coffee every two minutes.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/grid/places.h"
#include "hsm/io/observation_log.h"
#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/days.h"
#include "hsm/sim/planning_graph.h"
#include "hsm/sim/records.h"
#include "hsm/sim/service_policy.h"
#include "hsm/sim/simulate_options.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// What the snapshot callback sees (the hsm policy, or the first policy run when hsm is not).
struct SnapshotView {
  const World* world = nullptr;
  Policy policy = Policy::kHsm;
  int day = 0;
  double t = 0;  // absolute seconds
  const mapping::ContextMapper* mapper = nullptr;
  const grid::PlaceSet* places = nullptr;  // the PSLs, CellId = PSL index
  geometry::Pose2 robot;
  const std::vector<Eigen::Vector2d>* path_today = nullptr;  // map metres
};
using SnapshotFn = std::function<void(const SnapshotView&)>;

struct SimulationResult {
  std::vector<PolicyResult> policies;  // in SimulateOptions::policies order
  // The snapshot policy's (hsm's) observation log, ground truth and final maps.
  Policy logged_policy = Policy::kHsm;
  std::vector<io::Observation> observations;
  std::vector<Json> truth;  // truth.jsonl records
  Json maps;                // mapping::MapsToJson
  const PolicyResult* Find(Policy p) const;
};

struct SimulationConfig {
  planning::BehaviourTable behaviours = planning::BehaviourTable::Thesis();
  planning::PlannerOptions planner;
  // One model unless a config adds model-choice candidates: the planner's entropy thresholds
  // were chosen with one model's forecasts (candidates with long stays forecast confidently
  // from the temporal term alone, before any history exists).
  mapping::MappingOptions mapping = mapping::SingleModelOptions();
};

// Runs every policy of `o` over o.days days of `w`. Throws ConfigError / DataError on a bad
// world or configuration (labels differing between world, mapping and behaviours, a task
// whose item no service point offers, a PSL without serve pose, ...).
SimulationResult Simulate(const World& w, const SimulationConfig& cfg, const SimulateOptions& o,
                          const SnapshotFn& snapshot = {}, const DaySampler& sampler = {});

// {"format": "hsm.simulation", "version": 1, options, per policy per day stats, totals and
// ratios to the oracle}. Contains nothing that depends on the machine (no timings).
Json SimulationSummaryJson(const SimulationResult& r, const SimulateOptions& o);
// days.csv, summary.json, summary.md, tasks.jsonl, observations.jsonl, truth.jsonl, maps.json
// into `dir` (which must exist), every file written atomically.
void WriteSimulationOutputs(const SimulationResult& r, const SimulateOptions& o, const World& w,
                            const std::string& dir);

}  // namespace hsm::sim
