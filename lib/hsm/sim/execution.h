#pragma once
// The simulated robot carrying out its tasks (thesis eq. 2.20): its state (node, pose, heading,
// carried items), the motion primitives of the current task or patrol leg, time advancing along
// the grid paths between nodes, and the task log (simulator.h: TaskRecord, DayStats).
//
//  * A task's primitives are planning::ExpandTask's from where the robot is with what it carries.
//    Its item (the call's token, else the task's item) is picked up at the start of the
//    primitive where the robot leaves for the target (or starts serving there) unless carried.
//  * A go_to moves the pose along the node-to-node path (PlanningGraph::paths) at constant speed
//    over the primitive's duration, heading along the segment driven; at a node the robot faces
//    the node's heading (the person at a PSL, the counter at a service point).
//  * A task finishes when its last primitive does and is scored with the true context then: the
//    caller's receiver must be at the target PSL for a requested task (an absent receiver of a
//    pickup task keeps the item and the call is tried again in 5 minutes), anyone there for an
//    unrequested one; U(T, E) of planning::BehaviourTable, a disturbance when negative, 0 and
//    "away" with nobody there.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hsm/geometry/pose.h"
#include "hsm/planning/mode.h"
#include "hsm/planning/planner.h"
#include "hsm/sim/days.h"
#include "hsm/sim/planning_graph.h"
#include "hsm/sim/records.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// A (task, PSL) pair done (or dropped at arrival) within repeat_cooldown_s is not a candidate
// again, so the robot cannot farm the same coffee every two minutes.
class RepeatCooldown {
 public:
  explicit RepeatCooldown(double window_s) : window_s_(window_s) {}
  void Record(const std::string& task, int psl, double t) { last_done_[{task, psl}] = t; }
  bool CoolingDown(const std::string& task, int psl, double now) const {
    auto it = last_done_.find({task, psl});
    return it != last_done_.end() && now - it->second < window_s_;
  }

 private:
  double window_s_;
  std::map<std::pair<std::string, int>, double> last_done_;  // (task, PSL) -> finish time
};

// The task being done.
struct TaskInProgress {
  planning::Candidate cand;
  int call = -1;  // index into the day's calls (-1: unrequested)
  double start = 0;
  std::string token;   // item token carried for the task ("" none)
  int pickup_at = -1;  // primitive index at whose start the item is carried
  int serve_at = -1;   // index of the first serve primitive (the arrival check runs before it)
  bool checked = false;
  double waited_s = 0;             // seconds the arrival check has waited at the target
  std::vector<std::string> route;  // the nodes the task's go_to primitives lead to
  planning::Mode mode = planning::Mode::kPassive;
};

// What the planner needs of the robot.
struct RobotState {
  int node = 0;
  std::vector<std::string> carried;  // item tokens
  int last_target = -1, streak = 0;  // the target node of the last tasks and how many in a row
};

// What the robot asks of the rest of the simulation while it runs (simulator.cc wires them).
class ExecutionHooks {
 public:
  virtual ~ExecutionHooks() = default;
  // The robot is idle at `now`: give it primitives (Execution::StartTask / SetPrimitives) or
  // leave it idle until the next tick.
  virtual void Decide(double now) = 0;
  // The current task is about to start its first serve primitive at `now` (once, and again after
  // each WaitBeforeServing): false when the hook dropped the task (Execution::DropTask).
  virtual bool BeforeServe(double now) = 0;
  // A camera observation at `now` while driving; `stream` is kDriveStream + i for the tick's i-th.
  virtual void SenseWhileDriving(double now, uint64_t stream) = 0;
};

class Execution {
 public:
  // The world's robot on graph `g` (with paths), with g.table's tasks.
  Execution(const World& w, const PlanningGraph& g, double repeat_cooldown_s);

  // Starts day `day`: the robot at the start node (node 0) facing robot.start.theta, nothing
  // carried, no task, no primitives. `people` (the truth), `calls` and `stats` are the day's and
  // must outlive it.
  void BeginDay(int day, const std::vector<PersonDay>* people, std::vector<CallState>* calls,
                DayStats* stats);

  // Runs the primitives from `now` to `end` (absolute seconds): idle, it asks hooks->Decide; at
  // a task's serve step hooks->BeforeServe; driving, every sense_interval_s seconds (> 0) from
  // `now`, hooks->SenseWhileDriving. At most 1000 decisions without the time moving on.
  void Run(double now, double end, double sense_interval_s, ExecutionHooks* hooks);

  // Starts task `c` at `now` (`call`: index of the call it serves, -1 none) in `mode`.
  void StartTask(double now, const planning::Candidate& c, int call, planning::Mode mode);
  // Primitives that are no task (a patrol leg, a wait), from the first.
  void SetPrimitives(std::vector<planning::MotionPrimitive> prims);
  // Inserts a wait of `s` seconds before the current primitive (the task's serve step); the task
  // is checked again after it.
  void WaitBeforeServing(double s);
  // Ends the current task without serving, recorded with outcome `why` (and the true person and
  // context at the target): "away", "switched" or "deferred".
  void DropTask(double now, const char* why);

  int node() const { return node_; }
  geometry::Pose2 pose() const { return {x_.x(), x_.y(), heading_}; }
  const std::vector<std::string>& carried() const { return carried_; }
  RobotState State() const { return {node_, carried_, last_target_, streak_}; }
  const TaskInProgress* task() const { return exec_ ? &*exec_ : nullptr; }
  const std::vector<planning::MotionPrimitive>& primitives() const { return prims_; }
  size_t current_primitive() const { return pi_; }
  const std::vector<Eigen::Vector2d>& path_today() const { return path_today_; }  // map metres
  RepeatCooldown& cooldown() { return cooldown_; }
  const RepeatCooldown& cooldown() const { return cooldown_; }
  // The task log: finished tasks, and those given up at the target (outcome != done).
  std::vector<TaskRecord>& finished() { return finished_; }
  std::vector<TaskRecord>& dropped() { return dropped_; }

 private:
  TaskRecord RecordOf(const TaskInProgress& e, double now) const;
  void StartPrimitive(double now);
  void UpdateMovingPose();
  void FinishPrimitive(double now);
  void FinishTask(double now);
  int PersonAt(int psl, double sod, int* context) const;

  const World& w_;
  const PlanningGraph& g_;
  const planning::BehaviourTable& table_;
  RepeatCooldown cooldown_;
  std::vector<TaskRecord> finished_, dropped_;
  // The day.
  int day_ = 0;
  const std::vector<PersonDay>* people_ = nullptr;
  std::vector<CallState>* calls_ = nullptr;
  DayStats* stats_ = nullptr;
  // The robot.
  int node_ = 0;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  double heading_ = 0;
  std::vector<std::string> carried_;
  std::vector<std::pair<std::string, double>> carried_from_;  // per item: node, pickup time
  std::vector<planning::MotionPrimitive> prims_;
  size_t pi_ = 0;
  double elapsed_ = 0;
  bool started_ = false;
  std::optional<TaskInProgress> exec_;
  const std::vector<Eigen::Vector2d>* path_ = nullptr;
  std::vector<double> cum_;
  std::vector<Eigen::Vector2d> path_today_;
  int last_target_ = -1, streak_ = 0;
};

}  // namespace hsm::sim
