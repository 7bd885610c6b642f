#pragma once
// The options of `hsm simulate` (simulator.h describes the model they tune) and its policies.
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"

namespace hsm::sim {

enum class Policy : int { kHsm = 0, kPassive = 1, kNoHistory = 2, kOracle = 3 };
const char* PolicyName(Policy p);  // hsm, passive, no-history, oracle
// "all" gives the four; else a comma-separated list of names ("hsm,oracle"). UsageError
// otherwise (unknown or repeated names).
std::vector<Policy> ParsePolicies(const std::string& s);

struct SimulateOptions {
  int days = 7;              // simulated days, >= 1
  uint64_t seed = 1;         // people's days, sensing draws, random calls
  int threads = 1;           // policies run in parallel; results do not depend on it
  bool binary_maps = false;  // write maps.hsmb (binary, mapping/map_file.h), not maps.json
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
  double presence_pooling_ticks = 5;  // pseudo-ticks of each pooled presence level (simulator.h)
  double presence_memory_s = 600;     // seconds over which today's last sighting fades
  // hsm learns P_hist from its past sightings (simulator.h); false: the Beta prior's mean, as
  // no-history (configs/simulate-large-office.yaml says why Willow runs without it).
  bool presence_history = true;
  // A call as context evidence (service_policy.h, CallLikelihood): the likelihood of the contexts
  // in which the called-for task is not the best one; 1: calls carry no evidence.
  double call_evidence_floor = 0.1;
  double repeat_cooldown_s = 1200;  // seconds before a (task, PSL) pair is a candidate again
  double dwell_s = 20;              // seconds the patrol looks at each PSL of its tour
  // In active service the robot looks at the person on arriving at a task's target and drops
  // (unrequested) or defers (requested) a task its fresh belief says is wrong (service_policy.h,
  // ServicePolicy::OnArrival). Passive service (MPS) serves calls as asked.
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

}  // namespace hsm::sim
