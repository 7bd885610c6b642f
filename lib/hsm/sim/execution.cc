#include "hsm/sim/execution.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/time.h"
#include "hsm/sim/seeds.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {
namespace {

using planning::Candidate;
using planning::MotionPrimitive;
using planning::PlanningProblem;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Execution::Execution(const World& w, const PlanningGraph& g, double repeat_cooldown_s)
    : w_(w), g_(g), table_(g.table), cooldown_(repeat_cooldown_s) {}

void Execution::BeginDay(int day, const std::vector<PersonDay>* people,
                         std::vector<CallState>* calls, DayStats* stats) {
  day_ = day;
  people_ = people;
  calls_ = calls;
  stats_ = stats;
  node_ = 0;
  x_ = g_.positions[0];
  heading_ = w_.robot.start.theta;
  carried_.clear();
  carried_from_.clear();
  prims_.clear();
  pi_ = 0;
  elapsed_ = 0;
  started_ = false;
  exec_.reset();
  path_today_.clear();
  path_today_.push_back(x_);
  last_target_ = -1;
  streak_ = 0;
}

int Execution::PersonAt(int psl, double sod, int* context) const {
  return sim::PersonAt(*people_, psl, sod, context);
}

void Execution::SetPrimitives(std::vector<MotionPrimitive> prims) {
  prims_ = std::move(prims);
  pi_ = 0;
}

void Execution::StartTask(double now, const Candidate& c, int call, planning::Mode mode) {
  PlanningProblem p;
  p.nodes = g_.nodes;
  p.travel_s = g_.travel_s;
  p.robot_node = node_;
  p.candidates = {c};
  prims_ = planning::ExpandTask(p, table_, c, node_, carried_);
  pi_ = 0;
  TaskInProgress e;
  e.cand = c;
  e.call = call;
  e.start = now;
  e.mode = mode;
  const planning::TaskSpec& spec = table_.Task(c.task);
  e.token = c.item.empty() ? spec.item : c.item;
  if (!e.token.empty() && std::find(carried_.begin(), carried_.end(), e.token) == carried_.end()) {
    // The item is picked up where the robot leaves for the target (or starts serving there).
    int n = static_cast<int>(prims_.size()) - static_cast<int>(spec.serve.size());
    if (n > 0 && prims_[n - 1].action == "go_to" && prims_[n - 1].node == c.target) --n;
    e.pickup_at = std::max(0, n);
  }
  e.serve_at = static_cast<int>(prims_.size()) - static_cast<int>(spec.serve.size());
  for (const MotionPrimitive& m : prims_)
    if (m.action == "go_to") e.route.push_back(g_.nodes[m.node]);
  exec_ = e;
  if (prims_.empty()) FinishTask(now);  // nothing to do (cannot happen with a serve step)
}

void Execution::Run(double now, double end, double sense_interval_s, ExecutionHooks* hooks) {
  // Sensing while driving: the next observation's time within the tick, and the tick's count of
  // them (their sensing draws are streams kDriveStream + i, apart from the arrival looks').
  double next_sense = sense_interval_s > 0 ? now + sense_interval_s : kInf;
  uint64_t drive_looks = 0;
  int guard = 0;
  while (now < end - 1e-9) {
    if (pi_ >= prims_.size()) {
      prims_.clear();
      pi_ = 0;
      if (++guard > 1000) break;  // zero-length decisions only: idle until the next tick
      hooks->Decide(now);
      if (prims_.empty()) break;  // nothing to do until the next tick
    }
    if (!started_) {
      if (exec_ && !exec_->checked && static_cast<int>(pi_) == exec_->serve_at) {
        exec_->checked = true;
        if (!hooks->BeforeServe(now)) continue;  // dropped or deferred: decide again
      }
      StartPrimitive(now);
    }
    const MotionPrimitive& m = prims_[pi_];
    const double rem = m.duration_s - elapsed_;
    // Driving, the camera also observes between the ticks (robot.sense_interval_s).
    const bool sense = m.action == "go_to" && next_sense < end - 1e-9;
    const double stop = sense ? std::max(now, next_sense) : end;
    if (now + rem <= stop + 1e-9) {
      now += std::max(0.0, rem);
      FinishPrimitive(now);
    } else {
      elapsed_ += stop - now;
      now = stop;
      UpdateMovingPose();
      if (sense) {
        hooks->SenseWhileDriving(now, kDriveStream + drive_looks++);
        next_sense = now + sense_interval_s;
      }
    }
  }
}

void Execution::WaitBeforeServing(double s) {
  TaskInProgress& e = *exec_;
  prims_.insert(prims_.begin() + pi_, MotionPrimitive{"wait", node_, s});
  if (e.pickup_at >= static_cast<int>(pi_)) ++e.pickup_at;
  ++e.serve_at;
  e.waited_s += s;
  e.checked = false;  // look again after the wait
}

// The task log entry of `e` ending at `now` (outcome, person, context and reward still to set).
TaskRecord Execution::RecordOf(const TaskInProgress& e, double now) const {
  TaskRecord r;
  r.day = day_;
  r.start_s = e.start;
  r.finish_s = now;
  r.task = e.cand.task;
  r.target = g_.nodes[e.cand.target];
  r.requested = e.cand.requested;
  r.mode = planning::ModeName(e.mode);
  r.route = e.route;
  return r;
}

void Execution::DropTask(double now, const char* why) {
  ++stats_->dropped;
  if (std::string(why) == "deferred") ++stats_->deferred;
  const TaskInProgress& e = *exec_;
  TaskRecord r = RecordOf(e, now);
  r.outcome = why;
  int context = -1;
  const int who = PersonAt(e.cand.target - g_.first_psl, now - day_ * kSecondsPerDay, &context);
  if (who >= 0) {
    r.person = w_.people[who].name;
    r.context = w_.labels.name(context);
  } else {
    r.context = "away";
  }
  dropped_.push_back(std::move(r));
  exec_.reset();
  prims_.clear();
  pi_ = 0;
  started_ = false;
  elapsed_ = 0;
}

void Execution::StartPrimitive(double now) {
  started_ = true;
  elapsed_ = 0;
  const MotionPrimitive& m = prims_[pi_];
  if (exec_ && exec_->pickup_at == static_cast<int>(pi_)) {
    carried_.push_back(exec_->token);
    carried_from_.push_back({g_.nodes[node_], now});
  }
  if (m.action == "go_to") {
    path_ = &g_.paths.at(node_).at(m.node);
    cum_.assign(1, 0.0);
    for (size_t i = 1; i < path_->size(); ++i)
      cum_.push_back(cum_.back() + ((*path_)[i] - (*path_)[i - 1]).norm());
    path_today_.insert(path_today_.end(), path_->begin(), path_->end());
  } else {
    heading_ = g_.headings[node_];
  }
}

void Execution::UpdateMovingPose() {
  const MotionPrimitive& m = prims_[pi_];
  if (m.action != "go_to" || !path_ || path_->size() < 2 || m.duration_s <= 0) return;
  const double s = std::clamp(elapsed_ / m.duration_s, 0.0, 1.0) * cum_.back();
  size_t i = 1;
  while (i + 1 < cum_.size() && cum_[i] < s) ++i;
  const Eigen::Vector2d a = (*path_)[i - 1], b = (*path_)[i];
  const double seg = cum_[i] - cum_[i - 1];
  const double f = seg > 0 ? std::clamp((s - cum_[i - 1]) / seg, 0.0, 1.0) : 1.0;
  x_ = a + f * (b - a);
  if ((b - a).norm() > 0) heading_ = std::atan2(b.y() - a.y(), b.x() - a.x());
}

void Execution::FinishPrimitive(double now) {
  const MotionPrimitive m = prims_[pi_];
  if (m.action == "go_to") {
    node_ = m.node;
    x_ = g_.positions[node_];
    heading_ = g_.headings[node_];
    path_ = nullptr;
  }
  ++pi_;
  started_ = false;
  elapsed_ = 0;
  if (pi_ >= prims_.size() && exec_) FinishTask(now);
}

void Execution::FinishTask(double now) {
  const TaskInProgress e = *exec_;
  exec_.reset();
  const int psl = e.cand.target - g_.first_psl;
  const double sod = now - day_ * kSecondsPerDay;
  TaskRecord r = RecordOf(e, now);
  int context = -1, person = -1;
  if (e.call >= 0) {
    // The receiver (or the caller) must be at the target PSL.
    const int who = (*calls_)[e.call].call.receiver;
    auto s = SegmentAt((*people_)[who], sod);
    if (s && s->psl == psl) {
      person = who;
      context = s->context;
    }
  } else {
    person = PersonAt(psl, sod, &context);
  }
  const bool keep_item = e.call >= 0 && person < 0 && table_.Task(e.cand.task).source == "pickup";
  if (!e.token.empty() && !keep_item) {
    auto it = std::find(carried_.begin(), carried_.end(), e.token);
    if (it != carried_.end()) {
      const size_t i = static_cast<size_t>(it - carried_.begin());
      r.item_from = carried_from_[i].first;
      r.item_from_s = carried_from_[i].second;
      carried_.erase(it);
      carried_from_.erase(carried_from_.begin() + static_cast<long>(i));
    }
  }
  if (person >= 0) {
    r.person = w_.people[person].name;
    r.context = w_.labels.name(context);
    r.reward = table_.Utility(e.cand.task, context, e.cand.priority);
  } else {
    r.context = "away";
  }
  r.disturbance = r.reward < 0;
  if (e.call >= 0) {
    CallState& call = (*calls_)[e.call];
    if (keep_item) {
      call.retry_after = now + 300;  // try again in five minutes
    } else {
      call.done = true;
      ++stats_->calls_served;
    }
  }
  stats_->reward += r.reward;
  ++stats_->tasks;
  if (r.disturbance) ++stats_->disturbances;
  cooldown_.Record(e.cand.task, psl, now);
  if (e.cand.target == last_target_) {
    ++streak_;
  } else {
    last_target_ = e.cand.target;
    streak_ = 1;
  }
  finished_.push_back(std::move(r));
}

}  // namespace hsm::sim
