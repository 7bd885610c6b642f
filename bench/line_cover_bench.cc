// Micro-benchmarks of the minimum line cover behind orderliness (thesis eq. 2.15,
// hsm/geometry/line_cover.h), default tolerance (0.3 m), one core:
//  * BM_MinLineCover: MinLineCover (branch and bound) on 8, 12, 16, 24 people, random uniform in
//    a 6 m x 6 m room or a "meeting" (two rows of 40 % each + stragglers), cycling over 16
//    configurations per layout and size;
//  * BM_NaiveExact: the baseline from the same run, a plain exact search over the same candidate
//    lines (CandidateLines, not deduplicated): iterative deepening on the number of lines,
//    branching on the lowest uncovered person, no bound, no memo (8, 12, 16 people only: it
//    explodes beyond). It must find the same N_line, or the benchmark reports an error;
//  * BM_GreedyFallback: 500 people in a 20 m x 20 m hall and 2000 in 40 m x 40 m (greedy path).
// Counters: nodes (branch-and-bound nodes per cover), lines (N_line), exact (fraction of exact
// covers). The end of the run prints each size's time per cover and the speed-up on the baseline.
// Run: build/line_cover_bench [--benchmark_filter=Naive]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/geometry/line_cover.h"
#include "summary_main.h"

namespace {

using hsm::Rng;
using hsm::geometry::LineCover;
using hsm::geometry::MinLineCover;
using Points = std::vector<Eigen::Vector2d>;

constexpr int kPool = 16;  // configurations per layout and size
constexpr double kTolerance = 0.3;

enum Layout : int { kUniform = 0, kMeeting = 1 };
const char* LayoutName(int l) { return l == kUniform ? "uniform" : "meeting"; }

Points Uniform(int n, double side_m, Rng& rng) {
  Points p(n);
  for (auto& q : p) q = {side_m * rng.Uniform01(), side_m * rng.Uniform01()};
  return p;
}

// Two rows (y = 2 m and y = 4 m, x in [1, 5] m, +-0.1 m jitter) of 40 % each, the rest anywhere.
Points Meeting(int n, Rng& rng) {
  const int per_row = 2 * n / 5;
  Points p;
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < per_row; ++k)
      p.emplace_back(1 + 4.0 * (k + 0.5) / per_row + 0.2 * (rng.Uniform01() - 0.5),
                     2 + 2 * row + 0.2 * (rng.Uniform01() - 0.5));
  while (static_cast<int>(p.size()) < n) p.emplace_back(6 * rng.Uniform01(), 6 * rng.Uniform01());
  return p;
}

const std::vector<Points>& Pool(int layout, int n) {
  static std::map<std::pair<int, int>, std::vector<Points>> pools;
  auto& pool = pools[{layout, n}];
  if (pool.empty()) {
    Rng rng(1000 * layout + n);
    for (int k = 0; k < kPool; ++k)
      pool.push_back(layout == kUniform ? Uniform(n, 6, rng) : Meeting(n, rng));
  }
  return pool;
}

// ---- The baseline: iterative deepening over the raw candidate masks. ----

bool Dfs(const std::vector<uint64_t>& masks, uint64_t u, int k) {
  if (u == 0) return true;
  if (k == 0) return false;
  const uint64_t low = u & (~u + 1);
  for (const uint64_t m : masks)
    if ((m & low) && Dfs(masks, u & ~m, k - 1)) return true;
  return false;
}

int NaiveMinLines(const Points& p) {
  const int n = static_cast<int>(p.size());
  if (n == 0) return 0;
  std::vector<uint64_t> masks;
  for (const auto& l : hsm::geometry::CandidateLines(p, kTolerance)) {
    uint64_t m = 0;
    for (int i = 0; i < n; ++i)
      if (hsm::geometry::DistanceToLine(l, p[i]) <= kTolerance + 1e-9) m |= uint64_t{1} << i;
    masks.push_back(m);
  }
  const uint64_t all = (uint64_t{1} << n) - 1;
  for (int k = 1;; ++k)
    if (Dfs(masks, all, k)) return k;
}

void SetCounters(benchmark::State& state, double nodes, double lines, double exact) {
  const double it = static_cast<double>(state.iterations());
  state.counters["nodes"] = nodes / it;
  state.counters["lines"] = lines / it;
  state.counters["exact"] = exact / it;
}

void BM_MinLineCover(benchmark::State& state) {
  const auto& pool = Pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  double nodes = 0, lines = 0, exact = 0;
  size_t i = 0;
  for (auto _ : state) {
    const LineCover c = MinLineCover(pool[i++ % pool.size()]);
    benchmark::DoNotOptimize(c.n_lines);
    nodes += c.nodes, lines += c.n_lines, exact += c.exact;
  }
  SetCounters(state, nodes, lines, exact);
}
BENCHMARK(BM_MinLineCover)
    ->ArgNames({"layout", "n"})
    ->ArgsProduct({{kUniform, kMeeting}, {8, 12, 16, 24}})
    ->Unit(benchmark::kMicrosecond);

void BM_NaiveExact(benchmark::State& state) {
  const auto& pool = Pool(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (const auto& p : pool) {
    if (NaiveMinLines(p) != MinLineCover(p).n_lines) {
      state.SkipWithError("the baseline and MinLineCover disagree on N_line");
      return;
    }
  }
  double lines = 0;
  size_t i = 0;
  for (auto _ : state) {
    const int k = NaiveMinLines(pool[i++ % pool.size()]);
    benchmark::DoNotOptimize(k);
    lines += k;
  }
  SetCounters(state, 0, lines, static_cast<double>(state.iterations()));
}
BENCHMARK(BM_NaiveExact)
    ->ArgNames({"layout", "n"})
    ->ArgsProduct({{kUniform, kMeeting}, {8, 12, 16}})
    ->Unit(benchmark::kMicrosecond);

void BM_GreedyFallback(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Rng rng(n);
  const Points p = Uniform(n, n <= 500 ? 20 : 40, rng);
  double nodes = 0, lines = 0, exact = 0;
  for (auto _ : state) {
    const LineCover c = MinLineCover(p);
    benchmark::DoNotOptimize(c.n_lines);
    nodes += c.nodes, lines += c.n_lines, exact += c.exact;
  }
  SetCounters(state, nodes, lines, exact);
}
BENCHMARK(BM_GreedyFallback)->ArgName("n")->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);

// The console reporter, keeping each run's time per iteration (ms) for the summary.
class SummaryReporter : public hsm::bench::KeepingReporter {
 public:
  void Keep(const Run& r) override {
    ms_[r.run_name.function_name + "/" + r.run_name.args] =
        r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) * 1e3;
  }

  void PrintSummary() const {
    const auto get = [&](const std::string& name) -> std::optional<double> {
      const auto it = ms_.find(name);
      return it == ms_.end() ? std::nullopt : std::optional<double>(it->second);
    };
    std::printf("\nSummary (ms per cover, tolerance %.1f m):\n", kTolerance);
    for (const int layout : {kUniform, kMeeting}) {
      for (const int n : {8, 12, 16, 24}) {
        const std::string args = "layout:" + std::to_string(layout) + "/n:" + std::to_string(n);
        const auto ours = get("BM_MinLineCover/" + args);
        if (!ours) continue;
        std::printf("  %-8s %2d people: MinLineCover %9.4f ms", LayoutName(layout), n, *ours);
        if (const auto naive = get("BM_NaiveExact/" + args))
          std::printf("   naive %9.4f ms   speed-up %7.1fx", *naive, *naive / *ours);
        std::printf("\n");
      }
    }
    for (const int n : {500, 2000})
      if (const auto g = get("BM_GreedyFallback/n:" + std::to_string(n)))
        std::printf("  greedy fallback %4d people: %8.2f ms\n", n, *g);
  }

 private:
  std::map<std::string, double> ms_;
};

}  // namespace

int main(int argc, char** argv) { return hsm::bench::RunWithSummary<SummaryReporter>(argc, argv); }
