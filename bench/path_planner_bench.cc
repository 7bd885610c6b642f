// Micro-benchmarks of the grid path planner (hsm/grid/path_planner.h) on the real Willow Garage
// office map ($HSM_DATA/maps/willow/willow-full-0.05.yaml, 962 x 1088 cells at 0.05 m), default
// options (robot radius 0.25 m, unknown blocks, 8-connected), one core:
//  * BM_Build: the constructor (inflation + connected components);
//  * BM_AStar: Distance between 64 random pairs of the largest component (seed 42), cycled;
//  * BM_Dijkstra: the baseline from the same run, the same pairs by a plain Dijkstra without a
//    heuristic (DistancesFrom with the one goal: the same code, the same stop rule);
//  * BM_PathSmoothed: Path with the line-of-sight shortcut, same pairs;
//  * BM_DistancesFrom30: one Dijkstra from a source to 30 goals (8 sources, cycled);
//  * BM_DistanceMatrix30: a 30 x 30 DistanceMatrix (29 Dijkstras);
//  * BM_ScratchAlloc: allocating and zeroing the per-cell search scratch, what a query would pay
//    on top if it allocated its buffers per call instead of reusing them.
// Counters: expansions (cells settled per query / call). The end of the run prints the times, the
// A* speed-up on Dijkstra and the path-length ratios (grid path / straight line, smoothed / grid).
// Run: build/path_planner_bench [--benchmark_filter=AStar]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/path_planner.h"
#include "summary_main.h"

namespace {

using hsm::Rng;
using hsm::grid::OccupancyGrid;
using hsm::grid::PathOptions;
using hsm::grid::PathPlanner;
using V = Eigen::Vector2d;

constexpr int kPairs = 64;
constexpr int kGoals = 30;

// $HSM_DATA; else the source tree's sibling ../shared/data (this file is <source>/bench/...).
std::filesystem::path DataDir() {
  if (const char* env = std::getenv("HSM_DATA"); env && *env) return env;
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "shared" /
         "data";
}

struct Setup {
  std::string error;
  OccupancyGrid grid;
  std::unique_ptr<PathPlanner> planner, smooth;
  std::vector<std::pair<V, V>> pairs;
  std::vector<V> sources, goals, matrix_points;
};

const Setup& Data() {
  static const Setup* s = [] {
    auto* d = new Setup;
    const auto yaml = DataDir() / "maps" / "willow" / "willow-full-0.05.yaml";
    if (!std::filesystem::exists(yaml)) {
      d->error = "no Willow map at " + yaml.string() + " (set HSM_DATA)";
      return d;
    }
    d->grid = hsm::grid::LoadOccupancyGrid(yaml.string());
    d->planner = std::make_unique<PathPlanner>(d->grid);
    PathOptions so;
    so.smooth = true;
    d->smooth = std::make_unique<PathPlanner>(d->grid, so);
    const PathPlanner& p = *d->planner;
    std::map<int, int64_t> sizes;
    std::vector<Eigen::Vector2i> cells;
    for (int iy = 0; iy < d->grid.height(); ++iy)
      for (int ix = 0; ix < d->grid.width(); ++ix)
        if (const int c = p.ComponentOfCell(ix, iy); c >= 0) ++sizes[c];
    int big = 0;
    for (const auto& [c, n] : sizes)
      if (n > sizes[big]) big = c;
    for (int iy = 0; iy < d->grid.height(); ++iy)
      for (int ix = 0; ix < d->grid.width(); ++ix)
        if (p.ComponentOfCell(ix, iy) == big) cells.emplace_back(ix, iy);
    Rng rng(42);
    const auto pick = [&] {
      const Eigen::Vector2i c = cells[rng.Next() % cells.size()];
      return d->grid.CellToWorld(c.x(), c.y());
    };
    for (int k = 0; k < kPairs; ++k) d->pairs.emplace_back(pick(), pick());
    for (int k = 0; k < 8; ++k) d->sources.push_back(pick());
    for (int k = 0; k < kGoals; ++k) d->goals.push_back(pick());
    for (int k = 0; k < kGoals; ++k) d->matrix_points.push_back(pick());
    std::printf("Willow: %d x %d cells, %lld traversable, %d components, largest %lld cells\n",
                d->grid.width(), d->grid.height(), static_cast<long long>(p.num_traversable()),
                p.num_components(), static_cast<long long>(sizes[big]));
    return d;
  }();
  return *s;
}

bool Ready(benchmark::State& state) {
  if (!Data().error.empty()) {
    state.SkipWithError(Data().error.c_str());
    return false;
  }
  return true;
}

void BM_Build(benchmark::State& state) {
  if (!Ready(state)) return;
  for (auto _ : state) {
    PathPlanner p(Data().grid);
    benchmark::DoNotOptimize(p.num_components());
  }
}
BENCHMARK(BM_Build)->Unit(benchmark::kMillisecond);

void BM_AStar(benchmark::State& state) {
  if (!Ready(state)) return;
  const PathPlanner& p = *Data().planner;
  double expansions = 0;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = Data().pairs[i++ % kPairs];
    benchmark::DoNotOptimize(p.Distance(a, b));
    expansions += static_cast<double>(p.last_stats().expansions);
  }
  state.counters["expansions"] = expansions / static_cast<double>(state.iterations());
}
BENCHMARK(BM_AStar)->Unit(benchmark::kMillisecond);

void BM_Dijkstra(benchmark::State& state) {
  if (!Ready(state)) return;
  const PathPlanner& p = *Data().planner;
  for (const auto& [a, b] : Data().pairs) {  // the same answers, or the comparison is void
    if (p.DistancesFrom(a, std::span(&b, 1))[0] != p.Distance(a, b).value_or(-1)) {
      state.SkipWithError("A* and Dijkstra disagree");
      return;
    }
  }
  double expansions = 0;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = Data().pairs[i++ % kPairs];
    benchmark::DoNotOptimize(p.DistancesFrom(a, std::span(&b, 1)));
    expansions += static_cast<double>(p.last_stats().expansions);
  }
  state.counters["expansions"] = expansions / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Dijkstra)->Unit(benchmark::kMillisecond);

void BM_PathSmoothed(benchmark::State& state) {
  if (!Ready(state)) return;
  const PathPlanner& p = *Data().smooth;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = Data().pairs[i++ % kPairs];
    benchmark::DoNotOptimize(p.Path(a, b));
  }
}
BENCHMARK(BM_PathSmoothed)->Unit(benchmark::kMillisecond);

void BM_DistancesFrom30(benchmark::State& state) {
  if (!Ready(state)) return;
  const PathPlanner& p = *Data().planner;
  double expansions = 0;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.DistancesFrom(Data().sources[i++ % 8], Data().goals));
    expansions += static_cast<double>(p.last_stats().expansions);
  }
  state.counters["expansions"] = expansions / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DistancesFrom30)->Unit(benchmark::kMillisecond);

void BM_DistanceMatrix30(benchmark::State& state) {
  if (!Ready(state)) return;
  const PathPlanner& p = *Data().planner;
  double expansions = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.DistanceMatrix(Data().matrix_points));
    expansions += static_cast<double>(p.last_stats().expansions);
  }
  state.counters["expansions"] = expansions / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DistanceMatrix30)->Unit(benchmark::kMillisecond);

void BM_ScratchAlloc(benchmark::State& state) {
  if (!Ready(state)) return;
  struct Node {  // the planner's per-cell scratch: 16 bytes
    uint32_t gen;
    int32_t a, b, c;
  };
  const size_t n = static_cast<size_t>(Data().grid.width()) * Data().grid.height();
  for (auto _ : state) {
    std::vector<Node> v(n, Node{0, 0, 0, -1});
    benchmark::DoNotOptimize(v.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ScratchAlloc)->Unit(benchmark::kMillisecond);

// The console reporter, keeping each run's time per iteration (ms) and counters for the summary.
class SummaryReporter : public hsm::bench::KeepingReporter {
 public:
  void Keep(const Run& r) override {
    const std::string name = r.run_name.function_name;
    // CPU time: these machines are shared, and the wall time counts other processes' load.
    ms_[name] = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) * 1e3;
    if (const auto it = r.counters.find("expansions"); it != r.counters.end())
      expansions_[name] = it->second.value;
  }

  void PrintSummary() const {
    const auto get = [](const std::map<std::string, double>& m, const std::string& k) {
      const auto it = m.find(k);
      return it == m.end() ? std::optional<double>() : std::optional<double>(it->second);
    };
    std::printf("\nSummary (Willow, robot radius 0.25 m, %d random pairs; CPU ms):\n", kPairs);
    if (const auto b = get(ms_, "BM_Build")) std::printf("  build               %8.2f ms\n", *b);
    const auto astar = get(ms_, "BM_AStar"), dijkstra = get(ms_, "BM_Dijkstra");
    if (astar)
      std::printf("  A* Distance         %8.3f ms/query  %9.0f expansions\n", *astar,
                  get(expansions_, "BM_AStar").value_or(0));
    if (dijkstra)
      std::printf("  Dijkstra (baseline) %8.3f ms/query  %9.0f expansions\n", *dijkstra,
                  get(expansions_, "BM_Dijkstra").value_or(0));
    if (astar && dijkstra) {
      std::printf(
          "  A* speed-up         %8.1fx time, %.1fx expansions\n", *dijkstra / *astar,
          get(expansions_, "BM_Dijkstra").value_or(0) / get(expansions_, "BM_AStar").value_or(1));
    }
    if (const auto s = get(ms_, "BM_PathSmoothed"))
      std::printf("  Path, smoothed      %8.3f ms/query\n", *s);
    if (const auto f = get(ms_, "BM_DistancesFrom30")) {
      std::printf("  DistancesFrom 30    %8.3f ms  %9.0f expansions", *f,
                  get(expansions_, "BM_DistancesFrom30").value_or(0));
      if (astar) std::printf("  (30 A* queries: %.3f ms)", 30 * *astar);
      std::printf("\n");
    }
    if (const auto m = get(ms_, "BM_DistanceMatrix30")) {
      std::printf("  DistanceMatrix 30x30 %7.2f ms  %9.0f expansions", *m,
                  get(expansions_, "BM_DistanceMatrix30").value_or(0));
      if (astar) std::printf("  (435 A* queries: %.2f ms)", 435 * *astar);
      std::printf("\n");
    }
    if (const auto s = get(ms_, "BM_ScratchAlloc"))
      std::printf("  scratch alloc+zero  %8.3f ms (what a per-call allocation would add)\n", *s);
    if (Data().error.empty()) {
      const PathPlanner& p = *Data().planner;
      const PathPlanner& sp = *Data().smooth;
      // Exact search effort over the 64 pairs (the timed loops average over however many
      // iterations they ran).
      double ae = 0, ap = 0, de = 0, dp = 0;
      for (const auto& [a, b] : Data().pairs) {
        p.Distance(a, b);
        ae += p.last_stats().expansions, ap += p.last_stats().pushes;
        p.DistancesFrom(a, std::span(&b, 1));
        de += p.last_stats().expansions, dp += p.last_stats().pushes;
      }
      std::printf(
          "  per pair (all %d): A* %.0f expansions %.0f pushes; Dijkstra %.0f expansions %.0f "
          "pushes; ratio %.2fx\n",
          kPairs, ae / kPairs, ap / kPairs, de / kPairs, dp / kPairs, de / ae);
      double grid_over_line = 0, smooth_over_grid = 0, smooth_over_line = 0, worst = 0;
      int n = 0;
      for (const auto& [a, b] : Data().pairs) {
        const double line = (b - a).norm();
        const auto d = p.Distance(a, b);
        if (!d || line < 1.0) continue;
        const double s = hsm::grid::PathLength(sp.Path(a, b));
        grid_over_line += *d / line, smooth_over_grid += s / *d, smooth_over_line += s / line;
        worst = std::max(worst, *d / s);
        ++n;
      }
      if (n > 0)
        std::printf(
            "  lengths (%d pairs): grid/line %.3f, smoothed/line %.3f, smoothed/grid %.3f "
            "(grid up to %.1f %% over smoothed)\n",
            n, grid_over_line / n, smooth_over_line / n, smooth_over_grid / n, 100 * (worst - 1));
    }
  }

 private:
  std::map<std::string, double> ms_, expansions_;
};

}  // namespace

int main(int argc, char** argv) { return hsm::bench::RunWithSummary<SummaryReporter>(argc, argv); }
