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
// Modelling choices (documented in simulator.cc at the code that implements them):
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

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/grid/places.h"
#include "hsm/io/observation_log.h"
#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

enum class Policy : int { kHsm = 0, kPassive = 1, kNoHistory = 2, kOracle = 3 };
const char* PolicyName(Policy p);  // hsm, passive, no-history, oracle
// "all" gives the four; else a comma-separated list of names ("hsm,oracle"). UsageError
// otherwise (unknown or repeated names).
std::vector<Policy> ParsePolicies(const std::string& s);

struct SimulateOptions {
  int days = 7;       // simulated days, >= 1
  uint64_t seed = 1;  // people's days, sensing draws, random calls
  int threads = 1;    // policies run in parallel; results do not depend on it
  std::vector<Policy> policies = {Policy::kHsm, Policy::kPassive, Policy::kNoHistory,
                                  Policy::kOracle};
  int horizon = 4;                  // N_p of the task planner: tasks per plan, 1..32
  double forecast_window_s = 3600;  // seconds of context / presence forecast per decision
  int max_candidates = 24;          // unrequested task instances per decision (best first)
  double entropy_threshold = 1.2;   // nats; hsm is passive while the mean entropy is above
  // What the entropy is of: "forecast" (the Instant map predicted over the forecast window, at
  // 5 evenly spaced steps: without history the prediction fades to the transition model's
  // stationary distribution, so only a map that can predict switches to active service) or
  // "instant" (the Instant map at the decision time only). "local" (hsm, for offices larger than
  // the robot can watch): the forecast entropy per PSL; hsm is active when some PSL is below
  // the threshold and then serves only those PSLs (and calls); the global mean of a large office
  // stays high however well the robot knows the places it visits.
  std::string mode_entropy = "forecast";
  double presence_slot_s = 900;       // seconds per time-of-day slot of the presence history
  double presence_prior_present = 1;  // a of the Beta(a, b) presence prior, > 0
  double presence_prior_absent = 1;   // b, > 0
  double presence_pooling_ticks = 5;  // pseudo-ticks of each pooled presence level (header)
  double presence_memory_s = 600;     // seconds over which today's last sighting fades
  // hsm learns P_hist from its past sightings (header); false: the Beta prior's mean, as
  // no-history (configs/simulate-large-office.yaml says why Willow runs without it).
  bool presence_history = true;
  // A call as context evidence (simulator.cc, HearCall): the likelihood of the contexts in
  // which the called-for task is not the best one; 1: calls carry no evidence.
  double call_evidence_floor = 0.1;
  double repeat_cooldown_s = 1200;  // seconds before a (task, PSL) pair is a candidate again
  double dwell_s = 20;              // seconds the patrol looks at each PSL of its tour
  // In active service the robot looks at the person on arriving at a task's target and drops
  // (unrequested) or defers (requested) a task its fresh belief says is wrong (simulator.cc,
  // ArrivalCheck). Passive service (MPS) serves calls as asked.
  bool arrival_check = true;
  // Unrequested work must be worth it: a candidate's best presence * EU over the forecast window,
  // and its EU on arrival, must reach min_utility (else the robot does something else or
  // patrols). 0: anything with a positive value.
  double min_utility = 1;
  double arrival_defer_s = 300;      // seconds a deferred call waits before it is tried again
  double arrival_wait_s = 180;       // seconds the robot may wait at a target for a context
  int arrival_looks = 2;             // detections fused on arrival (each a sensing draw)
  double arrival_switch_margin = 1;  // utility by which another task here must be better
  // Seconds since midnight at which the hsm policy's snapshot callback fires each day; empty:
  // at the end of each day.
  std::vector<double> snapshot_times_s;
  bool progress = true;  // a progress line on a terminal
  // ConfigError naming the field and value.
  void Check() const;
  Json ToJson() const;
};

// The `simulate:` section of a config (keys = the field names above except seed, threads,
// policies, progress; snapshot_times as "HH:MM" strings or seconds). Finish() on the caller.
void ReadSimulateOptions(const Config& c, SimulateOptions* o);

// One finished task.
struct TaskRecord {
  int day = 0;
  double start_s = 0, finish_s = 0;  // absolute seconds (day * 86400 + time of day)
  std::string task;
  std::string target;   // PSL name
  std::string person;   // the person scored ("" when nobody was there)
  double reward = 0;    // U(T, E) with the true context at finish (0 when away)
  std::string context;  // true context at finish, or "away"
  bool requested = false;
  bool disturbance = false;  // reward < 0 (the interruption / disturbance rule)
  std::string mode;          // passive | active
  // done; or, for tasks the arrival check gave up at the target (no reward): away (nobody
  // there), switched (another task here was better), deferred (a call put off, tried again)
  std::string outcome = "done";
  std::vector<std::string> route;  // the nodes the task went to (service point, pickup, target)
  // The item handed over: where and when (absolute seconds) the robot picked it up, possibly in
  // an earlier task that was dropped ("" / 0: no item).
  std::string item_from;
  double item_from_s = 0;
  Json ToJson() const;
};

struct DayStats {
  int day = 0;
  double reward = 0;
  int tasks = 0;
  int disturbances = 0;
  int observations = 0;   // person observations (detections fed to the map)
  int active_ticks = 0;   // ticks spent in active mode
  int passive_ticks = 0;  // ticks spent in passive mode
  int calls = 0;          // calls received
  int calls_served = 0;   // requested tasks finished
  int dropped = 0;        // tasks given up at the target by the arrival check (incl. deferred)
  int deferred = 0;       // of which calls put off because serving now would disturb
};

struct PolicyResult {
  Policy policy = Policy::kHsm;
  std::vector<DayStats> days;
  std::vector<TaskRecord> tasks;    // finished
  std::vector<TaskRecord> dropped;  // given up or deferred at the target (outcome != done)
  std::vector<double> mean_entropy_start_of_day;  // nats (the mode switch's measure), per day
  std::vector<double> mean_entropy_end_of_day;
};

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
// The people's true days; default sim::SampleDay(world, day, seed).
using DaySampler = std::function<std::vector<PersonDay>(int day)>;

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
  mapping::MappingOptions mapping;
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

// ---------------------------------------------------------------------------------------------
// Pieces shared with `hsm plan`.

// The world's planning graph: nodes "start", PSLs, service points, travel times, and the
// behaviour table with task sources resolved to the service points that offer their items.
struct PlanningGraph {
  std::vector<std::string> nodes;
  std::vector<Eigen::Vector2d> positions;     // map metres
  std::vector<double> headings;               // radians: facing the person / the service point
  std::vector<std::vector<double>> travel_s;  // seconds
  int first_psl = 1, num_psls = 0;            // PSL i is node first_psl + i
  planning::BehaviourTable table;             // sources renamed to service-point nodes
  grid::PlaceSet places;                      // named PSLs with poses, CellId = PSL index
  // paths[i][j]: the robot's path from node i to node j (map metres), when built with paths.
  std::vector<std::vector<std::vector<Eigen::Vector2d>>> paths;
};
// Builds the graph (distance matrix on the inflated map of robot.radius_m). `extra` adds nodes
// (e.g. "robot" for hsm plan) after the service points. with_paths: also every node-to-node path
// (one Dijkstra per node), which the simulator's runs share.
PlanningGraph BuildPlanningGraph(
    const World& w, const planning::BehaviourTable& table,
    const std::vector<std::pair<std::string, Eigen::Vector2d>>& extra = {},
    bool with_paths = false);

// The forecast of one PSL from a context mapper: P(E) at now + i * step for i = 0..steps
// (false when the mapper knows nothing of the cell).
bool MapperForecast(const mapping::ContextMapper& m, grid::CellId cell, double now, int steps,
                    planning::Forecast* out);

// Active-service candidates: for every PSL with a forecast, each non-message task whose
// utility is positive in some context, ranked by max_i presence_i * EU_i (> 0 only), the best
// max_candidates kept, plus `requested` (always kept, in order; an unrequested duplicate of a
// requested (task, target) is dropped). `excluded(task, psl)` filters (cooldown); unrequested
// instances whose value is below min_value are left out.
std::vector<planning::Candidate> ActiveCandidates(
    const planning::PlanningProblem& p, const planning::BehaviourTable& table,
    const PlanningGraph& g, const std::vector<planning::Candidate>& requested, int max_candidates,
    const std::function<bool(const std::string&, int)>& excluded = {}, double min_value = 0);

}  // namespace hsm::sim
