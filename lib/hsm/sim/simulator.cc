#include "hsm/sim/simulator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "hsm/core/error.h"
#include "hsm/core/progress.h"
#include "hsm/core/time.h"
#include "hsm/mapping/map_file.h"
#include "hsm/mapping/replay.h"
#include "hsm/planning/mode.h"
#include "hsm/sim/execution.h"
#include "hsm/sim/patrol.h"
#include "hsm/sim/presence.h"
#include "hsm/sim/sensing.h"
#include "hsm/sim/service_policy.h"
#include "hsm/sim/truth.h"

namespace hsm::sim {

const PolicyResult* SimulationResult::Find(Policy p) const {
  for (const auto& r : policies)
    if (r.policy == p) return &r;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// One policy's episode: the day and tick loop wiring the camera (sensing.h), the map, the
// presence history (presence.h), the service policy (service_policy.h), the patrol (patrol.h) and
// the robot's execution (execution.h).

namespace {

struct Shared {
  const World* w;
  const SimulationConfig* cfg;
  const SimulateOptions* o;
  const PlanningGraph* g;
  const std::vector<DayData>* days;
  std::vector<int> tour;  // PSL nodes in patrol order
};

// The mapping options of a policy: no-history maps without periodicities, so no historical maps.
mapping::MappingOptions MappingOptionsOf(Policy policy, const mapping::MappingOptions& m) {
  mapping::MappingOptions out = m;
  if (policy == Policy::kNoHistory) out.periodicities.clear();
  return out;
}

class Runner final : private ExecutionHooks {
 public:
  Runner(const Shared& s, Policy policy, bool log, const SnapshotFn* snapshot,
         std::atomic<long long>* progress)
      : s_(s),
        w_(*s.w),
        g_(*s.g),
        o_(*s.o),
        policy_(policy),
        log_(log),
        snapshot_(snapshot),
        progress_(progress),
        mapping_options_(MappingOptionsOf(policy, s.cfg->mapping)),
        mapper_(std::make_unique<mapping::ContextMapper>(mapping_options_)),
        replayer_(std::make_unique<mapping::Replayer>(mapper_.get(), &g_.places, &w_.map)),
        camera_(w_, g_.places, o_.seed, policy),
        presence_(g_.num_psls, o_, policy != Policy::kNoHistory && o_.presence_history,
                  w_.day_end_s),
        service_(policy, w_, g_, o_, s.cfg->planner, *mapper_, mapping_options_.fusion.step_s,
                 presence_),
        robot_(w_, g_, o_.repeat_cooldown_s),
        patrol_(s.tour) {
    result_.policy = policy;
  }

  PolicyResult Run(SimulationResult* logged) {
    for (int d = 0; d < o_.days; ++d) {
      RunDay(d, (*s_.days)[d]);
      if (progress_) ++*progress_;
    }
    result_.tasks = std::move(robot_.finished());
    result_.dropped = std::move(robot_.dropped());
    if (logged) {
      logged->observations = std::move(observations_);
      logged->truth = std::move(truth_);
      mapper_->FlushHistorical();
      logged->maps =
          mapping::MapsToJson(*mapper_, g_.places, replayer_->stats(), w_.map_yaml, o_.binary_maps);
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
    service_.BeginDay(day, &dd.people);
    const double base = day * kSecondsPerDay;
    const double step = w_.step_s;
    std::vector<bool> snapped(o_.snapshot_times_s.size(), false);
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
      if (log_) truth_.push_back(TruthRecord(w_, dd.people, day_, t, sod));
      const planning::Mode mode = service_.UpdateMode(t);
      if (tick == 0) result_.mean_entropy_start_of_day.push_back(service_.MeanEntropy(t));
      (mode == planning::Mode::kActive ? st.active_ticks : st.passive_ticks)++;
      for (size_t i = 0; i < snapped.size(); ++i)
        if (!snapped[i] && o_.snapshot_times_s[i] < sod + step - 1e-9 &&
            o_.snapshot_times_s[i] >= sod - 1e-9) {
          snapped[i] = true;
          Snapshot(t);
        }
      robot_.Run(t, base + std::min(sod + step, w_.day_end_s), w_.robot.sense_interval_s, this);
    }
    if (o_.snapshot_times_s.empty()) Snapshot(base + w_.day_end_s);
    result_.mean_entropy_end_of_day.push_back(service_.MeanEntropy(base + w_.day_end_s));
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

  // A call enters the map as an observation-log place record at the caller's PSL (source
  // "call", service_policy.h: CallLikelihood).
  void HearCall(double t, const DayCall& c) {
    const std::optional<Distribution> like = CallLikelihood(g_.table, c, o_.call_evidence_floor);
    if (!like) return;
    io::Observation o;
    o.t = t;
    o.robot = "robot";
    o.place = w_.psls[c.target_psl].name;
    o.evidence.push_back({"call", *like, std::nullopt});
    replayer_->Apply(o, "simulate");
    if (log_) observations_.push_back(std::move(o));
  }

  // ----- the robot's questions (ExecutionHooks)
  void Decide(double now) override {
    const Decision d = service_.Decide(now, robot_.State(), calls_, robot_.cooldown());
    switch (d.kind) {
      case Decision::Kind::kPatrol:
        robot_.SetPrimitives(patrol_.NextLeg(g_, robot_.node(), o_.dwell_s));
        break;
      case Decision::Kind::kWait:
        robot_.SetPrimitives({{"wait", robot_.node(), d.wait_s}});
        break;
      case Decision::Kind::kTask:
        robot_.StartTask(now, d.task, d.call, service_.mode());
        break;
    }
  }

  // Active service only: the passive robot (MPS) serves what it was asked, as asked. At the
  // target the robot takes arrival_looks detections (frames of the moment of arrival, each its
  // own sensing draw), fused into the map, then the policy decides (ServicePolicy::OnArrival).
  // False when the task was dropped or deferred.
  bool BeforeServe(double now) override {
    const TaskInProgress& e = *robot_.task();
    if (!o_.arrival_check || e.mode != planning::Mode::kActive) return true;
    const int psl = e.cand.target - g_.first_psl;
    if (psl < 0 || psl >= g_.num_psls) return true;
    const double sod = now - day_ * kSecondsPerDay;
    for (int look = 1; look <= o_.arrival_looks; ++look) {
      const std::vector<grid::CellId> seen = Sense(now, sod, /*stream=*/look);
      if (std::find(seen.begin(), seen.end(), psl) == seen.end()) return true;  // cannot see
    }
    const ArrivalVerdict v = service_.OnArrival(now, e, presence_.LastSeenPresent(psl),
                                                robot_.carried(), robot_.cooldown());
    switch (v) {
      case ArrivalVerdict::kServe:
        return true;
      case ArrivalVerdict::kWait:
        robot_.WaitBeforeServing(mapping_options_.fusion.step_s);
        return true;
      case ArrivalVerdict::kDefer:
        calls_[e.call].retry_after = now + o_.arrival_defer_s;
        robot_.DropTask(now, "deferred");
        return false;
      case ArrivalVerdict::kSwitched:
      case ArrivalVerdict::kAway:
        // As if done: not a candidate for the cooldown.
        robot_.cooldown().Record(e.cand.task, psl, now);
        robot_.DropTask(now, v == ArrivalVerdict::kSwitched ? "switched" : "away");
        return false;
    }
    return true;
  }

  void SenseWhileDriving(double now, uint64_t stream) override {
    Sense(now, now - day_ * kSecondsPerDay, stream);
  }

  const Shared& s_;
  const World& w_;
  const PlanningGraph& g_;
  const SimulateOptions& o_;
  Policy policy_;
  bool log_;
  const SnapshotFn* snapshot_;
  std::atomic<long long>* progress_;
  mapping::MappingOptions mapping_options_;
  std::unique_ptr<mapping::ContextMapper> mapper_;
  std::unique_ptr<mapping::Replayer> replayer_;
  Camera camera_;
  PresenceHistory presence_;
  ServicePolicy service_;
  Execution robot_;
  Patrol patrol_;
  PolicyResult result_;
  std::vector<io::Observation> observations_;
  std::vector<Json> truth_;
  // The day.
  int day_ = 0;
  long tick_ = 0;
  const DayData* dd_ = nullptr;
  DayStats* stats_ = nullptr;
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
