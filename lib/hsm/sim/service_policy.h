#pragma once
// The service decisions of one simulated policy (simulator.h; thesis §3.4.2, §4.3): the mode
// switch, the forecasts of the planning problem (the policy's context map and presence history,
// or the truth for the oracle), the active-service candidates, the decision (the first step of
// the plan), a call taken as context evidence, and the arrival check's verdict.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/grid/places.h"
#include "hsm/mapping/context_mapper.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/planning/mode.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/days.h"
#include "hsm/sim/execution.h"
#include "hsm/sim/planning_graph.h"
#include "hsm/sim/presence.h"
#include "hsm/sim/simulate_options.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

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

// A person asking for a service says something about their context: Table 3-2 has them ask for
// the task of highest utility in it. The likelihood of a call as evidence at the caller's PSL:
// 1 for the contexts in which the called-for task is the best one (its utility positive and
// within 1e-9 of the best non-message task's), `floor` for the others, normalised. nullopt (no
// evidence) for a call for someone else (a document for B), a message task, floor >= 1, or a
// task best in no context.
std::optional<Distribution> CallLikelihood(const planning::BehaviourTable& table, const DayCall& c,
                                           double floor);

// What the robot does next.
struct Decision {
  enum class Kind { kPatrol, kWait, kTask };
  Kind kind = Kind::kPatrol;
  planning::Candidate task;  // kTask
  int call = -1;             // kTask: index of the call it serves (-1: unrequested)
  double wait_s = 0;         // kWait: seconds at the robot's node
};

// The arrival check's verdict on the task at its target.
enum class ArrivalVerdict {
  kServe,     // go on
  kWait,      // wait one mapping step at the target, then look again
  kDefer,     // put the call off by arrival_defer_s
  kSwitched,  // drop: someone is there, but the task is not worth it (or another one is better)
  kAway,      // drop: nobody there
};

class ServicePolicy {
 public:
  // Policy `policy` of world `w` on graph `g` (its table), deciding from `mapper` (the policy's
  // map, mapping step map_step_s seconds) and `presence`; every reference must outlive it.
  ServicePolicy(Policy policy, const World& w, const PlanningGraph& g, const SimulateOptions& o,
                const planning::PlannerOptions& planner, const mapping::ContextMapper& mapper,
                double map_step_s, const PresenceHistory& presence);

  // Starts day `day` whose truth is `people` (the oracle's forecasts; must outlive the day).
  void BeginDay(int day, const std::vector<PersonDay>* people);

  // The mode switch's uncertainty: the mean over PSLs (ln K for a PSL without information) of
  // the entropy of the Instant map at t ("instant"), or averaged over the forecast window at
  // five evenly spaced steps ("forecast": the map must also predict, which needs history). The
  // window ends with the simulated day (nobody is served after it). 0 without PSLs.
  double MeanEntropy(double t) const;
  // One PSL's entropy as MeanEntropy averages it ("local" uses the forecast's).
  double PslEntropy(int psl, double t) const;
  // The mode at t (planning::ChooseMode, §4.3): passive for the passive policy, active for
  // no-history and oracle; hsm passive while MeanEntropy > entropy_threshold, or with "local"
  // active when some PSL's entropy is below the threshold (those PSLs are then confident()).
  planning::Mode UpdateMode(double t);
  planning::Mode mode() const { return mode_; }
  // "local": per PSL, 1 when it was below the threshold at the last UpdateMode.
  const std::vector<char>& confident() const { return confident_; }

  // The planning problem at `now` for the robot in `robot`: the graph, forecasts over
  // forecast_window_s at every PSL (the mapper's with presence, for the oracle the truth as
  // one-hot contexts and 0/1 presence; empty where the mapper knows nothing), no candidates.
  planning::PlanningProblem Problem(double now, const RobotState& robot) const;
  // The candidate of call i: its task for the receiver's PSL, requested; a pickup task carries
  // the token item#day.i.
  planning::Candidate CallCandidate(const std::vector<CallState>& calls, int i) const;
  // The requested candidates of the pending calls (received, not done, not put off), in order;
  // their call indices appended to *call_of.
  std::vector<planning::Candidate> Requested(double now, const std::vector<CallState>& calls,
                                             std::vector<int>* call_of) const;

  // The decision at `now` in mode(). Passive (MPS): the first pending call, else patrol. Active:
  // the first step of the plan (planning::PlanBranchAndBound over ActiveCandidates and the
  // pending calls; pairs cooling down, and with "local" PSLs not confident, left out); patrol
  // when there is no candidate or the plan is empty.
  Decision Decide(double now, const RobotState& robot, const std::vector<CallState>& calls,
                  const RepeatCooldown& cooldown) const;

  // Active service: the robot at the target, facing the person, looks before it serves (the
  // task's FSM: go_to, perceive, serve); the caller has fused the looks into the map and says
  // whether someone was seen there (`present`). The task goes on only if it still makes sense in
  // the policy's belief:
  //  * a requested task whose expected utility is negative (a disturbance, e.g. a document for
  //    someone napping) is deferred by arrival_defer_s; otherwise it is served as asked;
  //  * an unrequested one is dropped when nobody is there, when its expected utility is below
  //    min_utility (or not positive), or when another task doable here now (no item, or one
  //    `carried`; not cooling down) is better by arrival_switch_margin; the planner then decides
  //    again from here, items carried stay carried. Before dropping, the robot waits at the PSL
  //    (one mapping step at a time, at most arrival_wait_s per task) when the map predicts the
  //    task becomes worth it within that time: a snack brought ahead of a social block is served
  //    when the block starts.
  ArrivalVerdict OnArrival(double now, const TaskInProgress& task, bool present,
                           const std::vector<std::string>& carried,
                           const RepeatCooldown& cooldown) const;

 private:
  int PersonAt(int psl, double sod, int* context) const;

  Policy policy_;
  const World& w_;
  const PlanningGraph& g_;
  const planning::BehaviourTable& table_;
  const SimulateOptions& o_;
  const planning::PlannerOptions& planner_;
  const mapping::ContextMapper& mapper_;
  double step_s_;
  const PresenceHistory& presence_;
  int day_ = 0;
  const std::vector<PersonDay>* people_ = nullptr;
  planning::Mode mode_ = planning::Mode::kPassive;
  std::vector<char> confident_;  // "local": PSLs below the entropy threshold
};

}  // namespace hsm::sim
