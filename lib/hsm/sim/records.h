#pragma once
// What a simulated policy did: its finished and dropped tasks, and its days' stats.
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/sim/simulate_options.h"

namespace hsm::sim {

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

// "HH:MM" of seconds since midnight (minutes rounded down).
std::string HhMm(double sod);

}  // namespace hsm::sim
