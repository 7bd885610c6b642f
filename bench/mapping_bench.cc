// Micro-benchmarks of the mapping engine:
//  * BM_Fuse: ContextMapper::Fuse (eq. 2.18-2.19) with K = 6 office contexts, two evidence terms,
//    the temporal term and day + week Bayes priors, sweeping 10,000 cells per iteration;
//  * BM_NaiveDenseFuse: the same arithmetic with a dense K x K transition product and flat
//    arrays, as a baseline next to it;
//  * BM_HistoricalUpdate: HistoricalMap::Update (eq. 2.17 / Dirichlet) over 10,000 cells;
//  * BM_BytesPerObservedCell: storage per observed cell of the historical and instant maps.
// Run: build/mapping_bench [--benchmark_filter=Fuse]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/core/labels.h"
#include "hsm/core/time.h"
#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/historical_map.h"
#include "hsm/mapping/instant_map.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/mapping/transition.h"

namespace {

using hsm::Distribution;
using hsm::Rng;
using hsm::mapping::CellId;

constexpr int kCells = 10000;
constexpr int kK = 6;
constexpr int kPool = 64;          // distinct likelihood vectors
constexpr int kTrainedSlots = 48;  // 12 h of 15-min slots learned before timing
constexpr double kStep = 60.0;     // one sweep per DBN step
constexpr double kWeek = hsm::kSecondsPerWeek;

std::vector<Distribution> LikelihoodPool(uint64_t seed) {
  Rng rng(seed);
  std::vector<Distribution> pool(kPool, Distribution(kK));
  for (auto& d : pool) {
    for (double& v : d) v = 0.02 + rng.Uniform01();
    hsm::Normalize(d);
  }
  return pool;
}

// The time of sweep i: one DBN step apart, on day 7 (week 1) so the day and week slots learned
// on day 0 hold priors. Wraps to the next week before leaving the trained slots.
double SweepTime(long long i) {
  const long long per_week = static_cast<long long>(kTrainedSlots * 900 / kStep);
  return kWeek * (1 + i / per_week) + (i % per_week) * kStep;
}

hsm::mapping::MappingOptions OfficeOptions(const std::string& method,
                                           const std::string& periodic_mode = "product") {
  // Office contexts, boosts, day + week, step 60 s; one model.
  hsm::mapping::MappingOptions o = hsm::mapping::SingleModelOptions();
  o.historical.method = method;
  o.historical.commit = "observation";
  o.fusion.periodic_mode = periodic_mode;
  return o;
}

// cells/s and ns/cell counters for a benchmark that sweeps kCells cells per iteration.
void ReportCellRate(benchmark::State& state) {
  const double cells = static_cast<double>(state.iterations()) * kCells;
  state.SetItemsProcessed(state.iterations() * kCells);
  state.counters["cells/s"] = benchmark::Counter(cells, benchmark::Counter::kIsRate);
  state.counters["ns/cell"] =
      benchmark::Counter(cells, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                         benchmark::Counter::kIs1000);
}

// ---- (1) ContextMapper::Fuse ----------------------------------------------------------------

// Arg: 0 = fusion.periodic_mode "product" (eq. 2.18), 1 = "transition" (prior in the prediction),
// 2 = "transition" with the model choice among three stays on shared day and week maps,
// 3 = the defaults: those three and three on a shared spectral map (model choice of 6).
void BM_Fuse(benchmark::State& state) {
  const std::string mode = state.range(0) == 0 ? "product" : "transition";
  hsm::mapping::MappingOptions o = OfficeOptions("bayes", mode);
  if (state.range(0) >= 2) {
    o.historical.method = "dirichlet";
    o.model_choice.candidates = hsm::mapping::DefaultCandidates();
  }
  if (state.range(0) == 3) o.periodicities = hsm::mapping::DefaultPeriodicities();
  hsm::mapping::ContextMapper mapper(o);
  const auto pool_a = LikelihoodPool(1), pool_b = LikelihoodPool(2);
  // Day and week priors for every cell in the slots the sweeps visit.
  for (CellId c = 0; c < kCells; ++c)
    for (int s = 0; s < kTrainedSlots; ++s) mapper.Learn(c, s * 900.0, pool_a[(c + s) % kPool]);
  auto sweep = [&](double t) {
    for (CellId c = 0; c < kCells; ++c) {
      const hsm::mapping::LikelihoodTerm terms[2] = {{1.0, pool_a[(c * 7) % kPool]},
                                                     {1.0, pool_b[(c * 13 + 5) % kPool]}};
      benchmark::DoNotOptimize(mapper.Fuse(c, t, terms).data());
    }
  };
  sweep(SweepTime(0));  // every cell then has an instant estimate: the temporal term applies
  long long i = 1;
  for (auto _ : state) sweep(SweepTime(i++));
  state.SetLabel(o.historical.method + (state.range(0) == 3 ? " day+week+spectral" : " day+week") +
                 ", periodic_mode " + mode +
                 (mapper.candidates() > 1
                      ? ", model choice of " + std::to_string(mapper.candidates())
                      : std::string()));
  ReportCellRate(state);
}
BENCHMARK(BM_Fuse)->ArgName("mode")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// ---- (3) Baseline: dense K x K transition and flat arrays -----------------------------------

// The same fusion arithmetic as ContextMapper::Fuse in periodic_mode "product": sum of weighted log
// likelihoods, log of the transition prediction, log of the day and week priors, softmax; but with
// a dense K x K matrix product, the log-domain sum of eq. 2.18 as written, and plain arrays indexed
// by cell (instant estimates, state times,
// and day / week priors with the same float-per-(slot, context) footprint as the HistoricalMap
// blocks).
class NaiveMapper {
 public:
  static constexpr int kDaySlots = 96, kWeekSlots = 672;
  explicit NaiveMapper(const hsm::mapping::TransitionModel& t)
      : dense_(kK * kK),
        instant_(static_cast<size_t>(kCells) * kK, 0.0),
        state_t_(kCells, -1.0),
        day_(static_cast<size_t>(kCells) * kDaySlots * kK, -1.0f),
        week_(static_cast<size_t>(kCells) * kWeekSlots * kK, -1.0f) {
    for (int e = 0; e < kK; ++e)
      for (int f = 0; f < kK; ++f) dense_[e * kK + f] = t.Prob(e, f);
  }
  float* Day(CellId c, int slot) {
    return day_.data() + (static_cast<size_t>(c) * kDaySlots + slot) * kK;
  }
  float* Week(CellId c, int slot) {
    return week_.data() + (static_cast<size_t>(c) * kWeekSlots + slot) * kK;
  }
  void Fuse(CellId c, double t, std::span<const hsm::mapping::LikelihoodTerm> ev) {
    double logp[kK] = {0};
    for (const auto& term : ev)
      for (int e = 0; e < kK; ++e) logp[e] += term.weight * std::log(std::max(term.p[e], 1e-6));
    double* prev = instant_.data() + static_cast<size_t>(c) * kK;
    if (state_t_[c] >= 0) {
      const long long n = static_cast<long long>(std::floor((t - state_t_[c]) / kStep + 1e-9));
      double cur[kK], next[kK];
      std::copy(prev, prev + kK, cur);
      for (long long s = 0; s < n; ++s) {
        for (int e = 0; e < kK; ++e) {
          double v = 0;
          for (int f = 0; f < kK; ++f) v += dense_[e * kK + f] * cur[f];
          next[e] = v;
        }
        std::copy(next, next + kK, cur);
      }
      for (int e = 0; e < kK; ++e) logp[e] += std::log(std::max(cur[e], 1e-300));
    }
    const long long abs_slot = static_cast<long long>(std::floor(t / 900.0));
    for (const float* pr : {Day(c, static_cast<int>(abs_slot % kDaySlots)),
                            Week(c, static_cast<int>(abs_slot % kWeekSlots))}) {
      if (pr[0] < 0) continue;  // no information
      for (int e = 0; e < kK; ++e) logp[e] += std::log(std::max<double>(pr[e], 1e-300));
    }
    hsm::NormalizeLog(logp);
    std::copy(logp, logp + kK, prev);
    state_t_[c] = t;
  }

 private:
  std::vector<double> dense_, instant_, state_t_;
  std::vector<float> day_, week_;
};

void BM_NaiveDenseFuse(benchmark::State& state) {
  const auto o = OfficeOptions("bayes");
  const hsm::mapping::TransitionModel transition(o.transition, o.labels);
  NaiveMapper naive(transition);
  const auto pool_a = LikelihoodPool(1), pool_b = LikelihoodPool(2);
  for (CellId c = 0; c < kCells; ++c)
    for (int s = 0; s < kTrainedSlots; ++s)
      for (float* pr : {naive.Day(c, s), naive.Week(c, s)}) {
        const Distribution& d = pool_a[(c + s) % kPool];
        std::copy(d.begin(), d.end(), pr);
      }
  auto sweep = [&](double t) {
    for (CellId c = 0; c < kCells; ++c) {
      const hsm::mapping::LikelihoodTerm terms[2] = {{1.0, pool_a[(c * 7) % kPool]},
                                                     {1.0, pool_b[(c * 13 + 5) % kPool]}};
      naive.Fuse(c, t, terms);
    }
    benchmark::ClobberMemory();
  };
  sweep(SweepTime(0));
  long long i = 1;
  for (auto _ : state) sweep(SweepTime(i++));
  ReportCellRate(state);
}
BENCHMARK(BM_NaiveDenseFuse)->Unit(benchmark::kMillisecond);

// ---- (2) HistoricalMap::Update --------------------------------------------------------------

// Arg 0: 0 = bayes, 1 = dirichlet. Arg 1: 0 = commit "observation", 1 = commit "slot".
void BM_HistoricalUpdate(benchmark::State& state) {
  const std::string method = state.range(0) == 0 ? "bayes" : "dirichlet";
  hsm::mapping::MappingOptions o = OfficeOptions(method);
  o.historical.commit = state.range(1) == 0 ? "observation" : "slot";
  const hsm::mapping::TransitionModel transition(o.transition, o.labels);
  hsm::mapping::HistoricalMap map(hsm::Periodicity::Day(900), kK, o.historical, &transition);
  const auto pool = LikelihoodPool(3);
  double t = 0;
  auto sweep = [&] {
    for (CellId c = 0; c < kCells; ++c) map.Update(c, t, pool[(c * 11) % kPool]);
    t += kStep;
  };
  sweep();  // allocates every cell's block
  for (auto _ : state) sweep();
  state.SetLabel(method + ", commit " + o.historical.commit);
  state.SetItemsProcessed(state.iterations() * kCells);
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kCells,
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HistoricalUpdate)
    ->ArgNames({"dirichlet", "slot_commit"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

// ---- (4) Bytes per observed cell ------------------------------------------------------------

// Arg 0: slots per period (96 = day, 672 = week of 15-min slots). Arg 1: K.
void BM_BytesPerObservedCell(benchmark::State& state) {
  const int slots = static_cast<int>(state.range(0));
  const int k = static_cast<int>(state.range(1));
  std::vector<std::string> names;
  for (int i = 0; i < k; ++i) names.push_back(std::string(1, static_cast<char>('a' + i)));
  const hsm::LabelSet labels(names);
  hsm::mapping::HistoricalOptions ho;
  ho.commit = "observation";
  const hsm::mapping::TransitionModel transition(hsm::mapping::TransitionOptions{}, labels);
  const hsm::Periodicity q({slots == 96 ? "day" : "week", slots * 900.0, 900.0, 0.0});
  hsm::mapping::HistoricalMap map(q, k, ho, &transition);
  hsm::mapping::InstantMap instant(k);
  const Distribution u = hsm::Uniform(k);
  for (CellId c = 0; c < 100; ++c) {
    map.Update(c, 0, u);
    instant.Set(c, u, 0, 0);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.BytesPerObservedCell());
    benchmark::DoNotOptimize(instant.BytesPerObservedCell());
  }
  state.SetLabel(std::string(slots == 96 ? "day" : "week") + " K=" + std::to_string(k));
  state.counters["historical_B/cell"] = map.BytesPerObservedCell();
  state.counters["instant_B/cell"] = instant.BytesPerObservedCell();
  state.counters["historical_MB/10k_cells"] = map.BytesPerObservedCell() * 1e4 / 1e6;
}
BENCHMARK(BM_BytesPerObservedCell)
    ->ArgNames({"slots", "K"})
    ->Args({96, 6})
    ->Args({672, 6})
    ->Args({96, 12})
    ->Args({672, 12})
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
