#pragma once
// The behaviour table of thesis §3.4 (Table 3-2): per human context the service tasks with their
// utility U(T, E), the speaker volume and the interruption rule; and every task as a finite state
// machine of motion primitives (eq. 2.20). configs/behaviours.yaml holds the same as Thesis().
//
// Modelling choices (the thesis gives only the table):
//  * U(T, E) = 0 where Table 3-2 says nothing.
//  * Interruption rule = the lowest message priority that may interrupt a person in context E:
//    Table 3-2 "Yes" = normal, "Important message only" = important, "Emergent message only" =
//    emergent (a higher priority always passes a lower bar).
//  * Message tasks (deliver_document, deliver_message; not in Table 3-2, from the §4.3 scenario)
//    have one utility `message_utility`, earned in a context only when its interruption rule lets
//    the instance's priority through; otherwise handing it over is a *disturbance* and earns
//    `disturbance_penalty` (negative).
//  * Any other task is a disturbance too where its U(T, E) is 0 and the context does not let a
//    normal message through (napping, concentrating, tired by default): serving music to a napping
//    person is worse than doing nothing. A task with U(T, E) > 0 there (coffee to a concentrating
//    person, lights off for a napping one) is wanted, so it is not a disturbance.
#include <map>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"

namespace hsm::planning {

enum class Volume : int { kLow = 0, kMedium = 1, kHigh = 2 };
enum class Priority : int { kNormal = 0, kImportant = 1, kEmergent = 2 };

const char* VolumeName(Volume v);      // low, medium, high
const char* PriorityName(Priority p);  // normal, important, emergent
// Parse the names above; ConfigError "<where>..." otherwise.
Volume ParseVolume(const std::string& s, const std::string& where);
Priority ParsePriority(const std::string& s, const std::string& where);

// One row of Table 3-2 beyond the tasks.
struct ContextBehaviour {
  Volume volume = Volume::kMedium;
  // Messages of at least this priority may interrupt a person in this context.
  Priority interrupt = Priority::kNormal;
  bool Allows(Priority p) const { return static_cast<int>(p) >= static_cast<int>(interrupt); }
};

// A timed motion primitive of a task's state machine that is not a move ("fetch_cup").
struct ActionStep {
  std::string action;
  double duration_s = 0;  // seconds, >= 0
};

// A task type: its utility per context and its motion-primitive state machine, which eq. 2.20
// unrolls for a robot state and a goal (see ExpandTask in planner.h):
//   [go_to source, prepare...]   skipped when the robot already carries `item` (or no source)
//   go_to target, serve...       the item (if any) is handed over and no longer carried
struct TaskSpec {
  std::map<std::string, double> utility;  // U(T, E) per context name; absent = 0
  // > 0 marks a message task: utility earned when the context lets the priority through.
  double message_utility = 0;
  std::string item;  // what the task hands over ("coffee"); empty: nothing carried
  // Where the item comes from: a node name of the planning problem ("kitchen"), "pickup" (the
  // task instance's pickup node, e.g. the sender of a document) or empty (no preparation: the
  // robot must already carry the item, or there is none).
  std::string source;
  std::vector<ActionStep> prepare;  // at the source, after going there
  std::vector<ActionStep> serve;    // at the target person, after going there

  bool is_message() const { return message_utility > 0; }
  double PrepareSeconds() const;
  double ServeSeconds() const;
};

struct BehaviourTable {
  LabelSet labels = LabelSet::OfficeContexts();
  std::vector<ContextBehaviour> contexts;  // one per label, in label order
  std::map<std::string, TaskSpec> tasks;   // by task name
  double disturbance_penalty = -10.0;      // utility of a disturbance (<= 0)

  // Table 3-2 plus the §4.3 delivery tasks, durations as in configs/behaviours.yaml.
  static BehaviourTable Thesis();

  // Throws DataError naming the task when absent.
  const TaskSpec& Task(const std::string& name) const;
  // U(T, e) for context index e, including the disturbance rule above; `priority` matters for
  // message tasks only.
  double Utility(const std::string& task, int e, Priority priority = Priority::kNormal) const;
  double Utility(const TaskSpec& task, int e, Priority priority) const;
  bool MayInterrupt(int e, Priority p) const { return contexts.at(e).Allows(p); }
  // ConfigError naming the bad field: contexts.size() != labels, a utility for an unknown
  // context, a negative or non-finite duration, penalty > 0, a task with no serve step, ...
  void Check() const;
  Json ToJson() const;
};

// Reads the `behaviours:` section (configs/behaviours.yaml): labels (optional, default the six
// office contexts), disturbance_penalty, contexts {name: {volume, interrupt}} (every label
// exactly once), tasks {name: {utility {context: U}, message_utility, item, source,
// prepare [{action, duration_s}], serve [...]}}. Missing keys keep Thesis() values only for the
// scalars; `contexts` and `tasks`, when present, replace the defaults entirely. Unknown keys and
// contexts are ConfigErrors (Finish() on the caller's Config reports unknown keys).
BehaviourTable ReadBehaviourTable(const Config& c);

}  // namespace hsm::planning
