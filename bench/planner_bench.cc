// Micro-benchmarks of the service planner (thesis eq. 2.21-2.22, hsm/planning/planner.h) on
// seeded random instances (planning/random_problem.h: 5 PSLs + kitchen, 60 s forecast steps,
// wait allowed, at most 2 tasks in a row per person), 8 instances per size:
//  * BM_Dfs: the thesis' depth-limited DFS (the baseline), skipped where moves^horizon exceeds
//    planner.dfs_max_sequences (5e7);
//  * BM_BranchAndBound: the exact branch and bound on the same instances.
// Sizes: 8, 10, 12 candidates x horizons 4, 5, 6, 7. Counter `expansions` = search nodes per
// decision. Before the benchmarks, the run prints per size the mean expansions and time of both,
// their ratios, and checks that both find the identical optimum (value and sequence) on every
// instance (exit 1 otherwise).
// Run: build/planner_bench [--benchmark_filter=BranchAndBound]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "hsm/planning/planner.h"
#include "hsm/planning/random_problem.h"

namespace {

using hsm::planning::BehaviourTable;
using hsm::planning::Plan;
using hsm::planning::PlannerOptions;
using hsm::planning::PlanningProblem;

constexpr int kPool = 8;

const BehaviourTable& Table() {
  static const BehaviourTable t = BehaviourTable::Thesis();
  return t;
}

const std::vector<PlanningProblem>& Pool(int candidates) {
  static std::vector<std::vector<PlanningProblem>> pools(16);
  auto& p = pools.at(candidates);
  if (p.empty())
    for (int i = 0; i < kPool; ++i)
      p.push_back(hsm::planning::RandomProblem(candidates, 1000 * candidates + i, Table()));
  return p;
}

bool DfsAllowed(int candidates, int horizon) {
  double s = 1;
  for (int i = 0; i < horizon; ++i) s *= candidates + 1;
  return s <= PlannerOptions{}.dfs_max_sequences;
}

template <bool kDfs>
void BM_Plan(benchmark::State& state) {
  const int candidates = static_cast<int>(state.range(0));
  const int horizon = static_cast<int>(state.range(1));
  if (kDfs && !DfsAllowed(candidates, horizon)) {
    state.SkipWithError("DFS over the cap (dfs_max_sequences)");
    return;
  }
  const auto& pool = Pool(candidates);
  int64_t expansions = 0, decisions = 0;
  size_t i = 0;
  for (auto _ : state) {
    const auto& p = pool[i++ % pool.size()];
    const Plan plan = kDfs ? hsm::planning::PlanDepthLimitedDfs(p, Table(), {}, horizon)
                           : hsm::planning::PlanBranchAndBound(p, Table(), {}, horizon);
    benchmark::DoNotOptimize(plan.score);
    expansions += plan.expansions;
    ++decisions;
  }
  state.counters["expansions"] = static_cast<double>(expansions) / std::max<int64_t>(1, decisions);
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int c : {8, 10, 12})
    for (int h : {4, 5, 6, 7}) b->Args({c, h});
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Plan<true>)->Name("BM_Dfs")->Apply(Sizes);
BENCHMARK(BM_Plan<false>)->Name("BM_BranchAndBound")->Apply(Sizes);

// The same-run comparison: mean expansions and milliseconds per decision, and the check.
bool Compare() {
  using Clock = std::chrono::steady_clock;
  bool ok = true;
  std::printf("%4s %3s %14s %12s %10s %10s %10s %9s %s\n", "cand", "N_p", "dfs_expansions",
              "bnb_expand", "exp_ratio", "dfs_ms", "bnb_ms", "t_ratio", "same optimum");
  for (int c : {8, 10, 12})
    for (int h : {4, 5, 6, 7}) {
      double de = 0, be = 0, dt = 0, bt = 0;
      bool same = true;
      const bool dfs = DfsAllowed(c, h);
      for (const auto& p : Pool(c)) {
        auto t0 = Clock::now();
        const Plan b = hsm::planning::PlanBranchAndBound(p, Table(), {}, h);
        bt += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        be += static_cast<double>(b.expansions);
        same = same && b.optimal;
        if (dfs) {
          t0 = Clock::now();
          const Plan d = hsm::planning::PlanDepthLimitedDfs(p, Table(), {}, h);
          dt += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
          de += static_cast<double>(d.expansions);
          same = same && d.score == b.score && d.sequence == b.sequence;
        }
      }
      const double n = kPool;
      if (dfs)
        std::printf("%4d %3d %14.0f %12.0f %9.0fx %10.2f %10.3f %8.0fx %s\n", c, h, de / n, be / n,
                    de / be, dt / n, bt / n, dt / bt, same ? "yes" : "NO");
      else
        std::printf("%4d %3d %14s %12.0f %10s %10s %10.3f %9s %s\n", c, h, "(over cap)", be / n,
                    "-", "-", bt / n, "-", same ? "(bnb optimal)" : "NOT OPTIMAL");
      ok = ok && same;
    }
  std::fflush(stdout);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const bool ok = Compare();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return ok ? 0 : 1;
}
