#pragma once
// One service decision (thesis §3.4.2, eq. 2.21-2.22): the best sequence of at most N_p task
// instances given the robot state and the Instant map's context forecast, by the thesis'
// depth-limited depth-first search over task space, or by an exact branch and bound that finds
// the same optimum (value and sequence) with far fewer expansions.
//
// Score (eq. 2.21) of a sequence b_1..b_n (n <= N_p, the horizon):
//   score = sum_i P(b_i | b_{i-1}) EU(b_i),  summed left to right in sequence order,
//   EU(b_i) = sum_e P(E_target = e at finish_i) U(T_i, e)     (U with the disturbance rule of
//             behaviour_table.h; plus PlannerOptions::request_bonus for requested instances),
//   P(b_i | b_{i-1}) = the forecast presence probability of the target person at finish_i: b_i
//             starts when b_{i-1} finishes, and pays only if the person is there when it reaches
//             its finish state (thesis: utility only at the finish state). Without a presence
//             forecast it is 1. An absent person earns nothing and is not disturbed.
//   finish_i = start_i + duration of the eq. 2.20 motion primitives from the robot state left by
//             b_{i-1} (location, carried items): travel times from the problem's matrix plus the
//             task's action durations. Times are kept in integer milliseconds so that two orders
//             of the same moves reach exactly the same time.
//   The forecast at time t is the prediction at step round((t - now) / step_s), clamped to the
//             last step (sample and hold around each predicted instant).
//   `wait` (idle wait_s at the current node, utility 0) is a move like a task and may repeat;
//             every other task instance at most once per plan. Shorter sequences are plans too
//             (the empty plan scores 0), so the robot never does a task of negative value.
//   "Do not serve one person too long" (§4.3): at most max_consecutive_per_person task instances
//             in a row for the same target node; a wait does not reset the streak, a task for
//             another target does. The streak before the decision is part of the problem.
// Ties: the highest score wins; equal scores go to the lexicographically smallest sequence of
// candidate indices, `wait` counting as index candidates.size() (so a plan never ends in waits).
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/json.h"
#include "hsm/planning/behaviour_table.h"

namespace hsm::planning {

// A task instance the robot may do (the goal of eq. 2.20).
struct Candidate {
  std::string task;  // task type, a key of BehaviourTable::tasks
  int target = -1;   // node of the person served (for deliveries the receiver)
  int pickup = -1;   // node where the item is picked up, for tasks whose source is "pickup"
  Priority priority = Priority::kNormal;  // for message tasks (deliver_document / _message)
  bool requested = false;                 // asked for by a call (passive mode serves only these)
  std::string item;  // carried-item token; empty: the task's item (e.g. "coffee")
  std::string id;    // free label copied to the plan output
};

// The context forecast of one node: the Instant map's predicted P(E) at now + i * step_s.
struct Forecast {
  std::vector<Distribution> contexts;  // i = 0..N, each over the table's labels
  std::vector<double> presence;        // P(someone there) per step; empty: always 1
};

struct PlanningProblem {
  double now_s = 0;                           // seconds (any epoch)
  std::vector<std::string> nodes;             // PSLs and service points ("kitchen"), by name
  std::vector<std::vector<double>> travel_s;  // travel_s[a][b], seconds, >= 0, 0 on the diagonal
  int robot_node = 0;                         // where the robot is
  std::vector<std::string> carried;           // item tokens the robot carries (multiset)
  int last_target = -1;  // target node of the last tasks done before now (-1: none)
  int streak = 0;        // how many tasks in a row last_target got (for the constraint)
  std::vector<Candidate> candidates;  // at most 63
  double step_s = 60;                 // seconds between forecast steps, > 0
  std::vector<Forecast> forecasts;    // one per node; empty for nodes nobody stays at

  // DataError naming the bad field (sizes, node indices, tasks, distributions, ...).
  void Check(const BehaviourTable& table) const;
  int Node(const std::string& name) const;  // index; DataError when absent
};

struct PlannerOptions {
  bool allow_wait = true;
  double wait_s = 0;                   // seconds one wait lasts; 0: the forecast step_s
  int max_consecutive_per_person = 2;  // tasks in a row for one target; 0: no limit
  bool requested_only = false;         // passive mode: only requested candidates (and wait)
  double request_bonus = 0;            // utility added to EU of a requested instance (>= 0)
  // A step's term presence * EU is scaled by (1 - discount_per_hour)^(hours from now to the
  // forecast step of its finish): among otherwise equal plans the one that serves sooner wins,
  // so a replanning robot does not put a task off behind a free wait again and again. 0: the
  // thesis' undiscounted sum (eq. 2.22). Terms stay sample-and-hold per step, so the B&B bound
  // and DFS see the same values.
  double discount_per_hour = 0.1;
  // Volume of a step: the lowest volume among the contexts whose probability at the finish time
  // is >= volume_threshold (quiet wins when a quiet context is plausible); the most likely
  // context's volume when none reaches it.
  double volume_threshold = 0.2;  // probability in (0, 1]
  // A step may interrupt when P(the target's context lets its priority through) >= this.
  double interrupt_threshold = 0.5;  // probability in (0, 1]
  // DFS refuses (ConfigError) when options^horizon exceeds this (options = candidates + wait).
  double dfs_max_sequences = 5e7;
  // Branch and bound stops after generating this many nodes; the plan then says optimal: false.
  int64_t node_limit = 20'000'000;
  bool use_memo = true;                // B&B transposition table (ablation switch)
  size_t memo_max_entries = 1u << 22;  // entries, then the table stops growing

  void Check() const;  // ConfigError naming the field
};

// Options from a config's `planner:` section (keys = the field names); unknown keys: Finish().
PlannerOptions ReadPlannerOptions(const Config& c);

// A motion primitive of eq. 2.20: "go_to" a node (duration = travel time) or an action there.
struct MotionPrimitive {
  std::string action;
  int node = -1;
  double duration_s = 0;
};

// Eq. 2.20, T(robot state, goal) -> b_1..b_N: the motion primitives of `goal` from `robot_node`
// carrying `carried`. A carried item skips the source and its preparation; a go_to to the node
// the robot is at is left out. DataError when the task cannot be done (its item is neither
// carried nor available from a source).
std::vector<MotionPrimitive> ExpandTask(const PlanningProblem& problem, const BehaviourTable& table,
                                        const Candidate& goal, int robot_node,
                                        const std::vector<std::string>& carried);

struct PlanStep {
  int candidate = -1;                // index into problem.candidates; -1: wait
  double start_s = 0, finish_s = 0;  // seconds, same epoch as now_s
  double expected_utility = 0;       // EU at finish_s (over P(E), before presence)
  double success_probability = 1;    // P(b_i | b_{i-1}): target presence at finish_s
  double discount = 1;               // delay discount of the finish's forecast step
  double score_term = 0;             // discount * success_probability * expected_utility
  Volume volume = Volume::kMedium;   // speaker volume at the target (rule in PlannerOptions)
  double interrupt_probability = 1;  // P(context lets the step's priority through)
  bool may_interrupt = true;         // interrupt_probability >= interrupt_threshold
};

struct Plan {
  std::string method;  // "dfs" or "branch_and_bound"
  int horizon = 0;
  std::vector<PlanStep> steps;
  std::vector<int> sequence;  // the candidate indices (wait = candidates.size())
  double score = 0;
  int64_t expansions = 0;  // search nodes generated (children created and evaluated)
  bool optimal = true;     // false when branch and bound hit node_limit
  std::vector<MotionPrimitive> first_task_primitives;  // eq. 2.20 for the first non-wait step
  // The first non-wait step's volume and interruption decision (medium / true when none).
  Volume volume = Volume::kMedium;
  bool may_interrupt = true;
};

// The thesis' depth-limited DFS (§3.4.2): every sequence of at most `horizon` moves, no pruning.
// ConfigError when options^horizon > dfs_max_sequences; DataError on a bad problem.
Plan PlanDepthLimitedDfs(const PlanningProblem& problem, const BehaviourTable& table,
                         const PlannerOptions& options, int horizon);
// Exact branch and bound (see planner.cc for the bound and the transposition argument): the same
// value and sequence as PlanDepthLimitedDfs when optimal. ConfigError when horizon > 32.
Plan PlanBranchAndBound(const PlanningProblem& problem, const BehaviourTable& table,
                        const PlannerOptions& options, int horizon);

// {"format": "hsm.plan", "version": 1, ...}: the steps with task names, node names and times,
// the score, the search statistics and the first task's motion primitives.
Json PlanToJson(const Plan& plan, const PlanningProblem& problem);

}  // namespace hsm::planning
