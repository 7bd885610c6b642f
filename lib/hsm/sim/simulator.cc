#include "hsm/sim/simulator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "hsm/core/error.h"
#include "hsm/core/progress.h"
#include "hsm/core/time.h"
#include "hsm/mapping/map_file.h"
#include "hsm/mapping/replay.h"
#include "hsm/planning/mode.h"
#include "hsm/sim/execution.h"
#include "hsm/sim/patrol.h"
#include "hsm/sim/presence.h"
#include "hsm/sim/seeds.h"
#include "hsm/sim/sensing.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {
namespace {

using planning::Candidate;
using planning::Forecast;
using planning::PlanningProblem;
using planning::Priority;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

const PolicyResult* SimulationResult::Find(Policy p) const {
  for (const auto& r : policies)
    if (r.policy == p) return &r;
  return nullptr;
}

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

// ---------------------------------------------------------------------------------------------
// One policy's episode.

namespace {

struct Shared {
  const World* w;
  const SimulationConfig* cfg;
  const SimulateOptions* o;
  const PlanningGraph* g;
  const std::vector<DayData>* days;
  std::vector<int> tour;  // PSL nodes in patrol order
};

class Runner final : private ExecutionHooks {
 public:
  Runner(const Shared& s, Policy policy, bool log, const SnapshotFn* snapshot,
         std::atomic<long long>* progress)
      : s_(s),
        w_(*s.w),
        g_(*s.g),
        table_(s.g->table),
        policy_(policy),
        log_(log),
        snapshot_(snapshot),
        progress_(progress),
        mapping_options_(s.cfg->mapping),
        camera_(w_, g_.places, s.o->seed, policy),
        presence_(g_.num_psls, *s.o, policy != Policy::kNoHistory && s.o->presence_history,
                  w_.day_end_s),
        robot_(w_, g_, s.o->repeat_cooldown_s),
        patrol_(s.tour) {
    if (policy_ == Policy::kNoHistory) mapping_options_.periodicities.clear();
    mapper_ = std::make_unique<mapping::ContextMapper>(mapping_options_);
    replayer_ = std::make_unique<mapping::Replayer>(mapper_.get(), &g_.places, &w_.map);
    result_.policy = policy;
  }

  PolicyResult Run(SimulationResult* logged) {
    for (int d = 0; d < s_.o->days; ++d) {
      RunDay(d, (*s_.days)[d]);
      if (progress_) ++*progress_;
    }
    result_.tasks = std::move(robot_.finished());
    result_.dropped = std::move(robot_.dropped());
    if (logged) {
      logged->observations = std::move(observations_);
      logged->truth = std::move(truth_);
      mapper_->FlushHistorical();
      logged->maps = mapping::MapsToJson(*mapper_, g_.places, replayer_->stats(), w_.map_yaml);
    }
    return std::move(result_);
  }

 private:
  // ----- the day loop
  void RunDay(int day, const DayData& dd) {
    day_ = day;
    dd_ = &dd;
    calls_.clear();
    for (const DayCall& c : dd.calls) calls_.push_back({c});
    DayStats st;
    st.day = day;
    stats_ = &st;
    robot_.BeginDay(day, &dd.people, &calls_, &st);
    presence_.BeginDay(day);
    const double base = day * kSecondsPerDay;
    const double step = w_.step_s;
    std::vector<bool> snapped(s_.o->snapshot_times_s.size(), false);
    long tick = 0;
    for (double sod = w_.day_start_s; sod < w_.day_end_s - 1e-9;
         sod = w_.day_start_s + (++tick) * step) {
      const double t = base + sod;
      tick_ = tick;
      std::vector<int> heard;
      for (size_t i = 0; i < calls_.size(); ++i) {
        CallState& c = calls_[i];
        if (!c.received && c.call.sod <= sod + 1e-9) {
          c.received = true;
          ++st.calls;
          heard.push_back(static_cast<int>(i));
        }
      }
      Sense(t, sod);
      for (int i : heard) HearCall(t, calls_[i].call);
      WriteTruth(t, sod);
      mode_ = CurrentMode(t);
      if (tick == 0) result_.mean_entropy_start_of_day.push_back(MeanEntropy(t));
      (mode_ == planning::Mode::kActive ? st.active_ticks : st.passive_ticks)++;
      for (size_t i = 0; i < snapped.size(); ++i)
        if (!snapped[i] && s_.o->snapshot_times_s[i] < sod + step - 1e-9 &&
            s_.o->snapshot_times_s[i] >= sod - 1e-9) {
          snapped[i] = true;
          Snapshot(t);
        }
      robot_.Run(t, base + std::min(sod + step, w_.day_end_s), w_.robot.sense_interval_s, this);
    }
    if (s_.o->snapshot_times_s.empty()) Snapshot(base + w_.day_end_s);
    result_.mean_entropy_end_of_day.push_back(MeanEntropy(base + w_.day_end_s));
    result_.days.push_back(st);
    stats_ = nullptr;
  }

  void Snapshot(double t) {
    if (!log_ || !snapshot_ || !*snapshot_) return;
    SnapshotView v;
    v.world = &w_;
    v.policy = policy_;
    v.day = day_;
    v.t = t;
    v.mapper = mapper_.get();
    v.places = &g_.places;
    v.robot = robot_.pose();
    v.path_today = &robot_.path_today();
    (*snapshot_)(v);
  }

  // ----- truth
  // The lowest-index person at PSL i at sod (-1: nobody).
  int PersonAt(int psl, double sod, int* context) const {
    return sim::PersonAt(dd_->people, psl, sod, context);
  }

  void WriteTruth(double t, double sod) {
    if (!log_) return;
    truth_.push_back(TruthRecord(w_, dd_->people, day_, t, sod));
  }

  // ----- sensing
  // Observes every PSL in view at t; `stream` separates the sensing draws of the tick (0) from
  // those of an arrival check (1) in the same tick. Returns the PSLs seen.
  std::vector<grid::CellId> Sense(double t, double sod, uint64_t stream = 0) {
    CameraLook look = camera_.Look(robot_.pose(), dd_->people, day_, tick_, t, sod, stream);
    stats_->observations += static_cast<int>(look.observation.people.size());
    for (size_t v = 0; v < look.visible.size(); ++v)
      presence_.Record(look.visible[v], t, sod, look.occupied[v] != 0);
    replayer_->Apply(look.observation, "simulate");
    if (log_) observations_.push_back(std::move(look.observation));
    return std::move(look.visible);
  }

  // A person asking for a service says something about their context: Table 3-2 has them ask
  // for the task of highest utility in it. The call enters the map as an observation-log place
  // record at the caller's PSL (source "call"): likelihood 1 for the contexts in which the task
  // is the best one, call_evidence_floor for the others (1: calls carry no evidence). Calls for
  // someone else (a document for B) and message tasks say nothing of the caller.
  void HearCall(double t, const DayCall& c) {
    const planning::TaskSpec& spec = table_.Task(c.task);
    if (spec.is_message() || c.receiver != c.caller || s_.o->call_evidence_floor >= 1) return;
    const int k = w_.labels.size();
    Distribution like(k, s_.o->call_evidence_floor);
    bool any = false;
    for (int e = 0; e < k; ++e) {
      const double u = table_.Utility(spec, e, c.priority);
      double best = 0;
      for (const auto& [name, other] : table_.tasks)
        if (!other.is_message()) best = std::max(best, table_.Utility(other, e, Priority::kNormal));
      if (u > 0 && u >= best - 1e-9) like[e] = 1, any = true;
    }
    if (!any) return;
    double sum = 0;
    for (double v : like) sum += v;
    for (double& v : like) v /= sum;
    io::Observation o;
    o.t = t;
    o.robot = "robot";
    o.place = w_.psls[c.target_psl].name;
    o.evidence.push_back({"call", like, std::nullopt});
    replayer_->Apply(o, "simulate");
    if (log_) observations_.push_back(std::move(o));
  }

  // The mode switch's uncertainty: the mean over PSLs (ln K for a PSL without information) of
  // the entropy of the Instant map at t ("instant"), or averaged over the forecast window at
  // five evenly spaced steps ("forecast": the map must also predict, which needs history).
  double MeanEntropy(double t) const {
    if (g_.num_psls == 0) return 0;
    double sum = 0;
    for (int i = 0; i < g_.num_psls; ++i) sum += PslEntropy(i, t);
    return sum / g_.num_psls;
  }

  // One PSL's entropy as MeanEntropy averages it ("local" uses the forecast's).
  double PslEntropy(int i, double t) const {
    const int k = w_.labels.size();
    std::vector<double> p(k);
    // The window ends with the simulated day (nobody is served after it).
    const double left = std::max(0.0, day_ * kSecondsPerDay + w_.day_end_s - t);
    const int steps = static_cast<int>(
        std::floor(std::min(s_.o->forecast_window_s, left) / mapping_options_.fusion.step_s));
    const bool forecast = s_.o->mode_entropy != "instant" && steps > 0;
    double sum = 0;
    int n = 0;
    for (int q = 0; q <= (forecast ? 4 : 0); ++q) {
      const int st = forecast ? q * steps / 4 : 0;
      sum += mapper_->Predict(i, t, st, p) ? Entropy(p) : std::log(static_cast<double>(k));
      ++n;
    }
    return sum / n;
  }

  // "local": the PSLs confident enough to serve actively at t (empty: passive).
  std::vector<char> ConfidentPsls(double t) const {
    std::vector<char> ok(g_.num_psls, 0);
    for (int i = 0; i < g_.num_psls; ++i)
      ok[i] = PslEntropy(i, t) < s_.o->entropy_threshold ? 1 : 0;
    return ok;
  }

  planning::Mode CurrentMode(double t) const {
    switch (policy_) {
      case Policy::kPassive:
        return planning::Mode::kPassive;
      case Policy::kHsm:
        if (s_.o->mode_entropy == "local") {
          confident_ = ConfidentPsls(t);
          return std::find(confident_.begin(), confident_.end(), 1) != confident_.end()
                     ? planning::Mode::kActive
                     : planning::Mode::kPassive;
        }
        return planning::ChooseMode(MeanEntropy(t), s_.o->entropy_threshold);
      default:
        return planning::Mode::kActive;
    }
  }

  // ----- forecasts
  PlanningProblem Problem(double now) const {
    PlanningProblem p;
    p.now_s = now;
    p.nodes = g_.nodes;
    p.travel_s = g_.travel_s;
    const RobotState robot = robot_.State();
    p.robot_node = robot.node;
    p.carried = robot.carried;
    p.last_target = robot.last_target;
    p.streak = robot.streak;
    p.step_s = mapping_options_.fusion.step_s;
    const int steps = static_cast<int>(std::ceil(s_.o->forecast_window_s / p.step_s));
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
      if (!MapperForecast(*mapper_, i, now, steps, &f)) {
        f = {};
        continue;
      }
      for (int s = 0; s <= steps; ++s)
        f.presence.push_back(presence_.Presence(i, now + s * p.step_s));
    }
    return p;
  }

  // The requested candidates of the pending calls.
  std::vector<Candidate> Requested(double now, std::vector<int>* call_of) const {
    std::vector<Candidate> out;
    for (size_t i = 0; i < calls_.size(); ++i) {
      const CallState& c = calls_[i];
      if (!c.received || c.done || now < c.retry_after) continue;
      out.push_back(CallCandidate(static_cast<int>(i)));
      call_of->push_back(static_cast<int>(i));
    }
    return out;
  }

  Candidate CallCandidate(int i) const {
    const DayCall& c = calls_[i].call;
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

  // ----- decisions (ExecutionHooks)
  void Decide(double now) override {
    if (mode_ == planning::Mode::kPassive) {
      // MPS: calls in the order they came, else the next leg of the patrol.
      for (size_t i = 0; i < calls_.size(); ++i) {
        const CallState& c = calls_[i];
        if (!c.received || c.done || now < c.retry_after) continue;
        robot_.StartTask(now, CallCandidate(static_cast<int>(i)), static_cast<int>(i), mode_);
        return;
      }
      TourLeg();
      return;
    }
    PlanningProblem p = Problem(now);
    std::vector<int> call_of;
    std::vector<Candidate> req = Requested(now, &call_of);
    const bool local = policy_ == Policy::kHsm && s_.o->mode_entropy == "local";
    auto excluded = [&](const std::string& task, int psl) {
      if (local && !confident_.at(psl)) return true;  // not known well enough to serve unasked
      return robot_.cooldown().CoolingDown(task, psl, now);
    };
    p.candidates =
        ActiveCandidates(p, table_, g_, req, s_.o->max_candidates, excluded, s_.o->min_utility);
    // Requested candidates whose target has no forecast get the uniform one (the planner needs
    // one for every target it may serve).
    for (const Candidate& c : p.candidates)
      if (p.forecasts[c.target].contexts.empty()) {
        const int steps = static_cast<int>(std::ceil(s_.o->forecast_window_s / p.step_s));
        p.forecasts[c.target].contexts.assign(
            steps + 1, Distribution(w_.labels.size(), 1.0 / w_.labels.size()));
      }
    if (p.candidates.empty()) {
      TourLeg();
      return;
    }
    const planning::Plan plan =
        planning::PlanBranchAndBound(p, table_, s_.cfg->planner, s_.o->horizon);
    if (plan.steps.empty()) {
      TourLeg();
      return;
    }
    const planning::PlanStep& first = plan.steps.front();
    if (first.candidate < 0) {
      const double wait = s_.cfg->planner.wait_s > 0 ? s_.cfg->planner.wait_s : p.step_s;
      robot_.SetPrimitives({{"wait", robot_.node(), wait}});
      return;
    }
    const Candidate& c = p.candidates[first.candidate];
    int call = -1;
    if (c.requested && first.candidate < static_cast<int>(call_of.size()))
      call = call_of[first.candidate];
    robot_.StartTask(now, c, call, mode_);
  }

  void TourLeg() { robot_.SetPrimitives(patrol_.NextLeg(g_, robot_.node(), s_.o->dwell_s)); }

  // Active service: the robot at the target, facing the person, looks before it serves (the
  // task's FSM: go_to, perceive, serve). The fresh observation is fused into the map, and the
  // task goes on only if it still makes sense in the policy's belief:
  //  * a requested task whose expected utility is negative (a disturbance, e.g. a document for
  //    someone napping) is deferred by arrival_defer_s; otherwise it is served as asked;
  //  * an unrequested one is dropped when nobody is there, when its expected utility is below
  //    min_utility (or not positive), or when another task doable here now is better by
  //    arrival_switch_margin; the planner then decides again from here, items carried stay
  //    carried. Before dropping, the robot waits at the PSL (one mapping step at a time, at most
  //    arrival_wait_s per task) when the map predicts the task becomes worth it within that
  //    time: a snack brought ahead of a social block is served when the block starts.
  // False when the task was dropped or deferred.
  bool BeforeServe(double now) override {
    const TaskInProgress& e = *robot_.task();
    // Active service only: the passive robot (MPS) serves what it was asked, as asked.
    if (!s_.o->arrival_check || e.mode != planning::Mode::kActive) return true;
    const int psl = e.cand.target - g_.first_psl;
    if (psl < 0 || psl >= g_.num_psls) return true;
    const double sod = now - day_ * kSecondsPerDay;
    // arrival_looks detections (frames of the moment of arrival, each its own sensing draw).
    for (int look = 1; look <= s_.o->arrival_looks; ++look) {
      const std::vector<grid::CellId> seen = Sense(now, sod, /*stream=*/look);
      if (std::find(seen.begin(), seen.end(), psl) == seen.end()) return true;  // cannot see
    }
    const bool present = presence_.LastSeenPresent(psl);
    const int k = w_.labels.size();
    // The policy's belief about the person at now + n mapping steps.
    const double step = mapping_options_.fusion.step_s;
    auto belief_at = [&](int n) {
      std::vector<double> b(k, 1.0 / k);
      if (policy_ == Policy::kOracle) {
        int ctx = -1;
        if (PersonAt(psl, sod + n * step, &ctx) >= 0) b.assign(k, 0.0), b[ctx] = 1.0;
      } else if (!mapper_->Predict(psl, now, n, b)) {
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
      if (!present || current >= 0) return true;  // an absent receiver: FinishTask's rules
      calls_[e.call].retry_after = now + s_.o->arrival_defer_s;
      robot_.DropTask(now, "deferred");
      return false;
    }
    // The best other task doable here and now: no item, or an item the robot carries.
    double best_other = -kInf;
    for (const auto& [name, other] : table_.tasks) {
      if (other.is_message() || name == e.cand.task) continue;
      if (!other.item.empty() && std::find(robot_.carried().begin(), robot_.carried().end(),
                                           other.item) == robot_.carried().end())
        continue;
      if (robot_.cooldown().CoolingDown(name, psl, now)) continue;
      best_other = std::max(best_other, eu(belief, other, Priority::kNormal));
    }
    const double worth = std::max(s_.o->min_utility, 1e-9);
    auto good = [&](double v) {
      return v >= worth && v + s_.o->arrival_switch_margin >= best_other;
    };
    if (present && good(current)) return true;
    if (present) {
      const int steps = static_cast<int>(std::floor((s_.o->arrival_wait_s - e.waited_s) / step));
      for (int n = 1; n <= steps; ++n)
        if (good(eu(belief_at(n), spec, e.cand.priority))) {
          robot_.WaitBeforeServing(step);  // and look again after the wait
          return true;
        }
    }
    // As if done: not a candidate for the cooldown.
    robot_.cooldown().Record(e.cand.task, psl, now);
    robot_.DropTask(now, present ? "switched" : "away");
    return false;
  }

  void SenseWhileDriving(double now, uint64_t stream) override {
    Sense(now, now - day_ * kSecondsPerDay, stream);
  }

  const Shared& s_;
  const World& w_;
  const PlanningGraph& g_;
  const planning::BehaviourTable& table_;
  Policy policy_;
  bool log_;
  const SnapshotFn* snapshot_;
  std::atomic<long long>* progress_;
  mapping::MappingOptions mapping_options_;
  std::unique_ptr<mapping::ContextMapper> mapper_;
  std::unique_ptr<mapping::Replayer> replayer_;
  PolicyResult result_;
  std::vector<io::Observation> observations_;
  std::vector<Json> truth_;
  Camera camera_;
  PresenceHistory presence_;
  Execution robot_;
  Patrol patrol_;

  // The day.
  int day_ = 0;
  long tick_ = 0;
  const DayData* dd_ = nullptr;
  DayStats* stats_ = nullptr;
  planning::Mode mode_ = planning::Mode::kPassive;
  mutable std::vector<char> confident_;  // "local": PSLs below the entropy threshold
  std::vector<CallState> calls_;
};

}  // namespace

SimulationResult Simulate(const World& w, const SimulationConfig& cfg, const SimulateOptions& o,
                          const SnapshotFn& snapshot, const DaySampler& sampler) {
  o.Check();
  cfg.planner.Check();
  cfg.mapping.Check();
  cfg.behaviours.Check();
  HSM_CHECK(cfg.mapping.labels == w.labels, ConfigError,
            "the mapping labels differ from the world's labels");
  HSM_CHECK(cfg.behaviours.labels == w.labels, ConfigError,
            "the behaviour table's labels differ from the world's labels");
  HSM_CHECK(w.step_s > 0 && w.day_end_s > w.day_start_s, ConfigError, w.path,
            ": the simulated day is empty or the step is not positive");
  const int k = w.labels.size();
  HSM_CHECK(static_cast<int>(w.robot.sensing.size()) == k, ConfigError, w.path,
            ": robot.sensing must be ", k, " x ", k);
  for (const auto& row : w.robot.sensing)
    HSM_CHECK(static_cast<int>(row.size()) == k, ConfigError, w.path, ": robot.sensing must be ", k,
              " x ", k);
  HSM_CHECK(w.robot.speed_m_s > 0, ConfigError, w.path, ": robot.speed_m_s must be > 0");

  const PlanningGraph g = BuildPlanningGraph(w, cfg.behaviours, {}, /*with_paths=*/true);
  const std::vector<DayData> days = SampleDays(w, cfg.behaviours, o.days, o.seed, sampler);
  Shared s{&w, &cfg, &o, &g, &days, PatrolTour(g)};

  SimulationResult result;
  result.policies.resize(o.policies.size());
  size_t logged = 0;
  for (size_t i = 0; i < o.policies.size(); ++i)
    if (o.policies[i] == Policy::kHsm) logged = i;
  result.logged_policy = o.policies[logged];

  std::atomic<long long> done{0};
  std::atomic<size_t> next{0};
  std::mutex error_mu;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= o.policies.size()) return;
      try {
        Runner r(s, o.policies[i], i == logged, &snapshot, &done);
        result.policies[i] = r.Run(i == logged ? &result : nullptr);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mu);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  const int n_threads = std::min<int>(o.threads, static_cast<int>(o.policies.size()));
  std::vector<std::thread> threads;
  for (int i = 0; i < n_threads; ++i) threads.emplace_back(worker);
  {
    Progress bar("simulate", o.progress ? static_cast<long long>(o.days) * o.policies.size() : 0);
    while (done.load() < static_cast<long long>(o.days * o.policies.size())) {
      {
        std::lock_guard<std::mutex> lock(error_mu);
        if (error) break;
      }
      if (o.progress) bar.Update(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    for (auto& t : threads) t.join();
    if (o.progress && !error) bar.Finish();
  }
  if (error) std::rethrow_exception(error);
  return result;
}

}  // namespace hsm::sim
