#include "hsm/sim/simulator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <thread>

#include "hsm/core/error.h"
#include "hsm/core/progress.h"
#include "hsm/core/time.h"
#include "hsm/mapping/map_file.h"
#include "hsm/mapping/replay.h"
#include "hsm/planning/mode.h"
#include "hsm/sim/patrol.h"
#include "hsm/sim/presence.h"
#include "hsm/sim/seeds.h"
#include "hsm/sim/sensing.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {
namespace {

using planning::Candidate;
using planning::Forecast;
using planning::MotionPrimitive;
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

class Runner {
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
    if (logged) {
      logged->observations = std::move(observations_);
      logged->truth = std::move(truth_);
      mapper_->FlushHistorical();
      logged->maps = mapping::MapsToJson(*mapper_, g_.places, replayer_->stats(), w_.map_yaml);
    }
    return std::move(result_);
  }

 private:
  struct Exec {
    Candidate cand;
    int call = -1;  // index into calls_
    double start = 0;
    std::string token;   // item token carried for the task ("" none)
    int pickup_at = -1;  // primitive index at whose start the item is carried
    int serve_at = -1;   // index of the first serve primitive (the arrival check runs before it)
    bool checked = false;
    double waited_s = 0;             // seconds the arrival check has waited at the target
    std::vector<std::string> route;  // the nodes the task's go_to primitives lead to
    std::string mode;
  };

  // ----- the day loop
  void RunDay(int day, const DayData& dd) {
    day_ = day;
    dd_ = &dd;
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
    presence_.BeginDay(day);
    calls_.clear();
    for (const DayCall& c : dd.calls) calls_.push_back({c});
    DayStats st;
    st.day = day;
    stats_ = &st;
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
      next_sense_ = w_.robot.sense_interval_s > 0 ? t + w_.robot.sense_interval_s : kInf;
      drive_looks_ = 0;
      Execute(t, base + std::min(sod + step, w_.day_end_s));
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
    v.robot = {x_.x(), x_.y(), heading_};
    v.path_today = &path_today_;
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
  geometry::Pose2 PoseNow() const { return {x_.x(), x_.y(), heading_}; }

  // Observes every PSL in view at t; `stream` separates the sensing draws of the tick (0) from
  // those of an arrival check (1) in the same tick. Returns the PSLs seen.
  std::vector<grid::CellId> Sense(double t, double sod, uint64_t stream = 0) {
    CameraLook look = camera_.Look(PoseNow(), dd_->people, day_, tick_, t, sod, stream);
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
    p.robot_node = node_;
    p.carried = carried_;
    p.last_target = last_target_;
    p.streak = streak_;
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

  // ----- decisions and execution
  void Decide(double now) {
    if (mode_ == planning::Mode::kPassive) {
      // MPS: calls in the order they came, else the next leg of the patrol.
      for (size_t i = 0; i < calls_.size(); ++i) {
        const CallState& c = calls_[i];
        if (!c.received || c.done || now < c.retry_after) continue;
        StartTask(now, CallCandidate(static_cast<int>(i)), static_cast<int>(i));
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
      return CoolingDown(task, psl, now);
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
      prims_ = {{"wait", node_, wait}};
      pi_ = 0;
      return;
    }
    const Candidate& c = p.candidates[first.candidate];
    int call = -1;
    if (c.requested && first.candidate < static_cast<int>(call_of.size()))
      call = call_of[first.candidate];
    StartTask(now, c, call);
  }

  void TourLeg() {
    prims_ = patrol_.NextLeg(g_, node_, s_.o->dwell_s);
    pi_ = 0;
  }

  void StartTask(double now, const Candidate& c, int call) {
    PlanningProblem p;
    p.nodes = g_.nodes;
    p.travel_s = g_.travel_s;
    p.robot_node = node_;
    p.candidates = {c};
    prims_ = planning::ExpandTask(p, table_, c, node_, carried_);
    pi_ = 0;
    Exec e;
    e.cand = c;
    e.call = call;
    e.start = now;
    e.mode = planning::ModeName(mode_);
    const planning::TaskSpec& spec = table_.Task(c.task);
    e.token = c.item.empty() ? spec.item : c.item;
    if (!e.token.empty() &&
        std::find(carried_.begin(), carried_.end(), e.token) == carried_.end()) {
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

  void Execute(double now, double end) {
    int guard = 0;
    while (now < end - 1e-9) {
      if (pi_ >= prims_.size()) {
        prims_.clear();
        pi_ = 0;
        if (++guard > 1000) break;  // zero-length decisions only: idle until the next tick
        Decide(now);
        if (prims_.empty()) break;  // nothing to do until the next tick
      }
      if (!started_) {
        if (exec_ && !exec_->checked && static_cast<int>(pi_) == exec_->serve_at) {
          exec_->checked = true;
          // Active service only: the passive robot (MPS) serves what it was asked, as asked.
          if (s_.o->arrival_check && exec_->mode == "active" && !ArrivalCheck(now))
            continue;  // dropped or deferred: decide again
        }
        StartPrimitive(now);
      }
      const MotionPrimitive& m = prims_[pi_];
      const double rem = m.duration_s - elapsed_;
      // Driving, the camera also observes between the ticks (robot.sense_interval_s).
      const bool sense = m.action == "go_to" && next_sense_ < end - 1e-9;
      const double stop = sense ? std::max(now, next_sense_) : end;
      if (now + rem <= stop + 1e-9) {
        now += std::max(0.0, rem);
        FinishPrimitive(now);
      } else {
        elapsed_ += stop - now;
        now = stop;
        UpdateMovingPose();
        if (sense) {
          Sense(now, now - day_ * kSecondsPerDay, /*stream=*/kDriveStream + drive_looks_++);
          next_sense_ = now + w_.robot.sense_interval_s;
        }
      }
    }
  }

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
  bool ArrivalCheck(double now) {
    Exec& e = *exec_;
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
      DropTask(now, "deferred");
      return false;
    }
    // The best other task doable here and now: no item, or an item the robot carries.
    double best_other = -kInf;
    for (const auto& [name, other] : table_.tasks) {
      if (other.is_message() || name == e.cand.task) continue;
      if (!other.item.empty() &&
          std::find(carried_.begin(), carried_.end(), other.item) == carried_.end())
        continue;
      if (CoolingDown(name, psl, now)) continue;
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
          prims_.insert(prims_.begin() + pi_, MotionPrimitive{"wait", node_, step});
          if (e.pickup_at >= static_cast<int>(pi_)) ++e.pickup_at;
          ++e.serve_at;
          e.waited_s += step;
          e.checked = false;  // look again after the wait
          return true;
        }
    }
    last_done_[{e.cand.task, psl}] = now;  // as if done: not a candidate for the cooldown
    DropTask(now, present ? "switched" : "away");
    return false;
  }

  // A (task, PSL) pair done (or dropped at arrival) within repeat_cooldown_s is not a candidate.
  bool CoolingDown(const std::string& task, int psl, double now) const {
    auto it = last_done_.find({task, psl});
    return it != last_done_.end() && now - it->second < s_.o->repeat_cooldown_s;
  }

  // The task log entry of `e` ending at `now` (outcome, person, context and reward still to set).
  TaskRecord RecordOf(const Exec& e, double now) const {
    TaskRecord r;
    r.day = day_;
    r.start_s = e.start;
    r.finish_s = now;
    r.task = e.cand.task;
    r.target = g_.nodes[e.cand.target];
    r.requested = e.cand.requested;
    r.mode = e.mode;
    r.route = e.route;
    return r;
  }

  // Ends the current task without serving (ArrivalCheck), recorded with its outcome.
  void DropTask(double now, const char* why) {
    ++stats_->dropped;
    if (std::string(why) == "deferred") ++stats_->deferred;
    const Exec& e = *exec_;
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
    result_.dropped.push_back(std::move(r));
    exec_.reset();
    prims_.clear();
    pi_ = 0;
    started_ = false;
    elapsed_ = 0;
  }

  void StartPrimitive(double now) {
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

  void UpdateMovingPose() {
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

  void FinishPrimitive(double now) {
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

  void FinishTask(double now) {
    const Exec e = *exec_;
    exec_.reset();
    const int psl = e.cand.target - g_.first_psl;
    const double sod = now - day_ * kSecondsPerDay;
    TaskRecord r = RecordOf(e, now);
    int context = -1, person = -1;
    if (e.call >= 0) {
      // The receiver (or the caller) must be at the target PSL.
      const int who = calls_[e.call].call.receiver;
      auto s = SegmentAt(dd_->people[who], sod);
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
      if (keep_item) {
        calls_[e.call].retry_after = now + 300;  // try again in five minutes
      } else {
        calls_[e.call].done = true;
        ++stats_->calls_served;
      }
    }
    stats_->reward += r.reward;
    ++stats_->tasks;
    if (r.disturbance) ++stats_->disturbances;
    last_done_[{e.cand.task, psl}] = now;
    if (e.cand.target == last_target_) {
      ++streak_;
    } else {
      last_target_ = e.cand.target;
      streak_ = 1;
    }
    result_.tasks.push_back(std::move(r));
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

  std::map<std::pair<std::string, int>, double> last_done_;  // (task, PSL) -> finish time
  Camera camera_;
  PresenceHistory presence_;
  Patrol patrol_;

  // The day.
  int day_ = 0;
  long tick_ = 0;
  const DayData* dd_ = nullptr;
  DayStats* stats_ = nullptr;
  planning::Mode mode_ = planning::Mode::kPassive;
  mutable std::vector<char> confident_;  // "local": PSLs below the entropy threshold
  std::vector<CallState> calls_;
  // The robot.
  int node_ = 0;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  double heading_ = 0;
  std::vector<std::string> carried_;
  std::vector<std::pair<std::string, double>> carried_from_;  // per item: node, pickup time
  std::vector<MotionPrimitive> prims_;
  size_t pi_ = 0;
  double elapsed_ = 0;
  bool started_ = false;
  std::optional<Exec> exec_;
  const std::vector<Eigen::Vector2d>* path_ = nullptr;
  std::vector<double> cum_;
  // Sensing while driving: the next observation's time within the tick, and the tick's count of
  // them (their sensing draws are streams kDriveStream + i, apart from the arrival looks').
  double next_sense_ = kInf;
  uint64_t drive_looks_ = 0;
  std::vector<Eigen::Vector2d> path_today_;
  int last_target_ = -1, streak_ = 0;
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
