#include "hsm/sim/service_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/time.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {
namespace {

using planning::Candidate;
using planning::Forecast;
using planning::PlanningProblem;
using planning::Priority;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

bool MapperForecast(const mapping::ContextMapper& m, grid::CellId cell, double now, int steps,
                    Forecast* out) {
  out->contexts.clear();
  out->presence.clear();
  std::vector<double> p(m.k());
  for (int i = 0; i <= steps; ++i) {
    if (!m.Predict(cell, now, i, p)) return false;
    out->contexts.emplace_back(p.begin(), p.end());
  }
  return true;
}

std::vector<Candidate> ActiveCandidates(
    const PlanningProblem& p, const planning::BehaviourTable& table, const PlanningGraph& g,
    const std::vector<Candidate>& requested, int max_candidates,
    const std::function<bool(const std::string&, int)>& excluded, double min_value) {
  struct Scored {
    double value;
    Candidate c;
  };
  std::vector<Scored> scored;
  const int k = table.labels.size();
  for (int i = 0; i < g.num_psls; ++i) {
    const int node = g.first_psl + i;
    if (node >= static_cast<int>(p.forecasts.size())) continue;
    const Forecast& f = p.forecasts[node];
    if (f.contexts.empty()) continue;
    for (const auto& [name, spec] : table.tasks) {
      if (spec.is_message()) continue;
      std::vector<double> u(k);  // U(T, e), looked up once per task
      bool positive = false;
      for (int e = 0; e < k; ++e) {
        u[e] = table.Utility(spec, e, Priority::kNormal);
        positive |= u[e] > 0;
      }
      if (!positive) continue;
      bool dup = false;
      for (const Candidate& r : requested) dup |= r.task == name && r.target == node;
      if (dup || (excluded && excluded(name, i))) continue;
      double best = 0;
      for (size_t s = 0; s < f.contexts.size(); ++s) {
        double eu = 0;
        for (int e = 0; e < k; ++e) eu += f.contexts[s][e] * u[e];
        const double pres = f.presence.empty() ? 1.0 : f.presence[s];
        best = std::max(best, pres * eu);
      }
      if (best <= 1e-9 || best < min_value) continue;
      Candidate c;
      c.task = name;
      c.target = node;
      c.id = name + "@" + g.nodes[node];
      scored.push_back({best, c});
    }
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return a.value > b.value; });
  // The planner takes at most 63 candidates: the oldest requests first, then the best others.
  std::vector<Candidate> out(requested.begin(),
                             requested.begin() + std::min<size_t>(requested.size(), 63));
  const int room = std::max(0, std::min(max_candidates, 63 - static_cast<int>(out.size())));
  for (int i = 0; i < static_cast<int>(scored.size()) && i < room; ++i) out.push_back(scored[i].c);
  return out;
}

std::optional<Distribution> CallLikelihood(const planning::BehaviourTable& table, const DayCall& c,
                                           double floor) {
  const planning::TaskSpec& spec = table.Task(c.task);
  if (spec.is_message() || c.receiver != c.caller || floor >= 1) return std::nullopt;
  const int k = table.labels.size();
  Distribution like(k, floor);
  bool any = false;
  for (int e = 0; e < k; ++e) {
    const double u = table.Utility(spec, e, c.priority);
    double best = 0;
    for (const auto& [name, other] : table.tasks)
      if (!other.is_message()) best = std::max(best, table.Utility(other, e, Priority::kNormal));
    if (u > 0 && u >= best - 1e-9) like[e] = 1, any = true;
  }
  if (!any) return std::nullopt;
  double sum = 0;
  for (double v : like) sum += v;
  for (double& v : like) v /= sum;
  return like;
}

ServicePolicy::ServicePolicy(Policy policy, const World& w, const PlanningGraph& g,
                             const SimulateOptions& o, const planning::PlannerOptions& planner,
                             const mapping::ContextMapper& mapper, double map_step_s,
                             const PresenceHistory& presence)
    : policy_(policy),
      w_(w),
      g_(g),
      table_(g.table),
      o_(o),
      planner_(planner),
      mapper_(mapper),
      step_s_(map_step_s),
      presence_(presence) {}

void ServicePolicy::BeginDay(int day, const std::vector<PersonDay>* people) {
  day_ = day;
  people_ = people;
}

int ServicePolicy::PersonAt(int psl, double sod, int* context) const {
  return sim::PersonAt(*people_, psl, sod, context);
}

double ServicePolicy::MeanEntropy(double t) const {
  if (g_.num_psls == 0) return 0;
  double sum = 0;
  for (int i = 0; i < g_.num_psls; ++i) sum += PslEntropy(i, t);
  return sum / g_.num_psls;
}

double ServicePolicy::PslEntropy(int i, double t) const {
  const int k = w_.labels.size();
  std::vector<double> p(k);
  // The window ends with the simulated day (nobody is served after it).
  const double left = std::max(0.0, day_ * kSecondsPerDay + w_.day_end_s - t);
  const int steps = static_cast<int>(std::floor(std::min(o_.forecast_window_s, left) / step_s_));
  const bool forecast = o_.mode_entropy != "instant" && steps > 0;
  double sum = 0;
  int n = 0;
  for (int q = 0; q <= (forecast ? 4 : 0); ++q) {
    const int st = forecast ? q * steps / 4 : 0;
    sum += mapper_.Predict(i, t, st, p) ? Entropy(p) : std::log(static_cast<double>(k));
    ++n;
  }
  return sum / n;
}

planning::Mode ServicePolicy::UpdateMode(double t) {
  switch (policy_) {
    case Policy::kPassive:
      mode_ = planning::Mode::kPassive;
      break;
    case Policy::kHsm:
      if (o_.mode_entropy == "local") {
        // The PSLs confident enough to serve actively at t (none: passive).
        confident_.assign(g_.num_psls, 0);
        for (int i = 0; i < g_.num_psls; ++i)
          confident_[i] = PslEntropy(i, t) < o_.entropy_threshold ? 1 : 0;
        mode_ = std::find(confident_.begin(), confident_.end(), 1) != confident_.end()
                    ? planning::Mode::kActive
                    : planning::Mode::kPassive;
      } else {
        mode_ = planning::ChooseMode(MeanEntropy(t), o_.entropy_threshold);
      }
      break;
    default:
      mode_ = planning::Mode::kActive;
  }
  return mode_;
}

PlanningProblem ServicePolicy::Problem(double now, const RobotState& robot) const {
  PlanningProblem p;
  p.now_s = now;
  p.nodes = g_.nodes;
  p.travel_s = g_.travel_s;
  p.robot_node = robot.node;
  p.carried = robot.carried;
  p.last_target = robot.last_target;
  p.streak = robot.streak;
  p.step_s = step_s_;
  const int steps = static_cast<int>(std::ceil(o_.forecast_window_s / p.step_s));
  p.forecasts.assign(p.nodes.size(), {});
  const int k = w_.labels.size();
  for (int i = 0; i < g_.num_psls; ++i) {
    Forecast& f = p.forecasts[g_.first_psl + i];
    if (policy_ == Policy::kOracle) {
      for (int s = 0; s <= steps; ++s) {
        const double sod = now + s * p.step_s - day_ * kSecondsPerDay;
        int e = -1;
        const bool here = sod < w_.day_end_s && PersonAt(i, sod, &e) >= 0;
        Distribution d(k, 0.0);
        if (here) {
          d[e] = 1.0;
        } else {
          d.assign(k, 1.0 / k);
        }
        f.contexts.push_back(d);
        f.presence.push_back(here ? 1.0 : 0.0);
      }
      continue;
    }
    if (!MapperForecast(mapper_, i, now, steps, &f)) {
      f = {};
      continue;
    }
    for (int s = 0; s <= steps; ++s)
      f.presence.push_back(presence_.Presence(i, now + s * p.step_s));
  }
  return p;
}

Candidate ServicePolicy::CallCandidate(const std::vector<CallState>& calls, int i) const {
  const DayCall& c = calls[i].call;
  Candidate cand;
  cand.task = c.task;
  cand.target = g_.first_psl + c.target_psl;
  cand.pickup = g_.first_psl + c.pickup_psl;
  cand.priority = c.priority;
  cand.requested = true;
  const planning::TaskSpec& spec = table_.Task(c.task);
  if (spec.source == "pickup" && !spec.item.empty())
    cand.item = std::string(spec.item)
                    .append("#")
                    .append(std::to_string(day_))
                    .append(".")
                    .append(std::to_string(i));
  cand.id = std::string("call ").append(std::to_string(i));
  return cand;
}

std::vector<Candidate> ServicePolicy::Requested(double now, const std::vector<CallState>& calls,
                                                std::vector<int>* call_of) const {
  std::vector<Candidate> out;
  for (size_t i = 0; i < calls.size(); ++i) {
    const CallState& c = calls[i];
    if (!c.received || c.done || now < c.retry_after) continue;
    out.push_back(CallCandidate(calls, static_cast<int>(i)));
    call_of->push_back(static_cast<int>(i));
  }
  return out;
}

Decision ServicePolicy::Decide(double now, const RobotState& robot,
                               const std::vector<CallState>& calls,
                               const RepeatCooldown& cooldown) const {
  Decision d;
  if (mode_ == planning::Mode::kPassive) {
    // MPS: calls in the order they came, else the next leg of the patrol.
    for (size_t i = 0; i < calls.size(); ++i) {
      const CallState& c = calls[i];
      if (!c.received || c.done || now < c.retry_after) continue;
      d.kind = Decision::Kind::kTask;
      d.task = CallCandidate(calls, static_cast<int>(i));
      d.call = static_cast<int>(i);
      return d;
    }
    return d;
  }
  PlanningProblem p = Problem(now, robot);
  std::vector<int> call_of;
  std::vector<Candidate> req = Requested(now, calls, &call_of);
  const bool local = policy_ == Policy::kHsm && o_.mode_entropy == "local";
  auto excluded = [&](const std::string& task, int psl) {
    if (local && !confident_.at(psl)) return true;  // not known well enough to serve unasked
    return cooldown.CoolingDown(task, psl, now);
  };
  p.candidates = ActiveCandidates(p, table_, g_, req, o_.max_candidates, excluded, o_.min_utility);
  // Requested candidates whose target has no forecast get the uniform one (the planner needs
  // one for every target it may serve).
  for (const Candidate& c : p.candidates)
    if (p.forecasts[c.target].contexts.empty()) {
      const int steps = static_cast<int>(std::ceil(o_.forecast_window_s / p.step_s));
      p.forecasts[c.target].contexts.assign(steps + 1,
                                            Distribution(w_.labels.size(), 1.0 / w_.labels.size()));
    }
  if (p.candidates.empty()) return d;
  const planning::Plan plan = planning::PlanBranchAndBound(p, table_, planner_, o_.horizon);
  if (plan.steps.empty()) return d;
  const planning::PlanStep& first = plan.steps.front();
  if (first.candidate < 0) {
    d.kind = Decision::Kind::kWait;
    d.wait_s = planner_.wait_s > 0 ? planner_.wait_s : p.step_s;
    return d;
  }
  d.kind = Decision::Kind::kTask;
  d.task = p.candidates[first.candidate];
  if (d.task.requested && first.candidate < static_cast<int>(call_of.size()))
    d.call = call_of[first.candidate];
  return d;
}

ArrivalVerdict ServicePolicy::OnArrival(double now, const TaskInProgress& e, bool present,
                                        const std::vector<std::string>& carried,
                                        const RepeatCooldown& cooldown) const {
  const int psl = e.cand.target - g_.first_psl;
  const double sod = now - day_ * kSecondsPerDay;
  const int k = w_.labels.size();
  // The policy's belief about the person at now + n mapping steps.
  const double step = step_s_;
  auto belief_at = [&](int n) {
    std::vector<double> b(k, 1.0 / k);
    if (policy_ == Policy::kOracle) {
      int ctx = -1;
      if (PersonAt(psl, sod + n * step, &ctx) >= 0) b.assign(k, 0.0), b[ctx] = 1.0;
    } else if (!mapper_.Predict(psl, now, n, b)) {
      b.assign(k, 1.0 / k);
    }
    return b;
  };
  auto eu = [&](const std::vector<double>& b, const planning::TaskSpec& spec, Priority prio) {
    double v = 0;
    for (int c = 0; c < k; ++c) v += b[c] * table_.Utility(spec, c, prio);
    return v;
  };
  const std::vector<double> belief = belief_at(0);
  const planning::TaskSpec& spec = table_.Task(e.cand.task);
  const double current = eu(belief, spec, e.cand.priority);
  if (e.call >= 0) {
    // An absent receiver: Execution's finishing rules.
    return !present || current >= 0 ? ArrivalVerdict::kServe : ArrivalVerdict::kDefer;
  }
  // The best other task doable here and now: no item, or an item the robot carries.
  double best_other = -kInf;
  for (const auto& [name, other] : table_.tasks) {
    if (other.is_message() || name == e.cand.task) continue;
    if (!other.item.empty() &&
        std::find(carried.begin(), carried.end(), other.item) == carried.end())
      continue;
    if (cooldown.CoolingDown(name, psl, now)) continue;
    best_other = std::max(best_other, eu(belief, other, Priority::kNormal));
  }
  const double worth = std::max(o_.min_utility, 1e-9);
  auto good = [&](double v) { return v >= worth && v + o_.arrival_switch_margin >= best_other; };
  if (present && good(current)) return ArrivalVerdict::kServe;
  if (present) {
    const int steps = static_cast<int>(std::floor((o_.arrival_wait_s - e.waited_s) / step));
    for (int n = 1; n <= steps; ++n)
      if (good(eu(belief_at(n), spec, e.cand.priority))) return ArrivalVerdict::kWait;
  }
  return present ? ArrivalVerdict::kSwitched : ArrivalVerdict::kAway;
}

}  // namespace hsm::sim
