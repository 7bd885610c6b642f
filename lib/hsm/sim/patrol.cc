#include "hsm/sim/patrol.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace hsm::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::vector<int> PatrolTour(const PlanningGraph& g) {
  const int n = g.num_psls;
  std::vector<int> nodes = {0};
  for (int i = 0; i < n; ++i) nodes.push_back(g.first_psl + i);
  const int m = static_cast<int>(nodes.size());
  std::vector<int> parent(m, -1);
  std::vector<double> best(m, kInf);
  std::vector<bool> in(m, false);
  best[0] = 0;
  std::vector<std::vector<int>> children(m);
  for (int it = 0; it < m; ++it) {
    int u = -1;
    for (int v = 0; v < m; ++v)
      if (!in[v] && (u < 0 || best[v] < best[u])) u = v;
    in[u] = true;
    if (parent[u] >= 0) children[parent[u]].push_back(u);
    for (int v = 0; v < m; ++v)
      if (!in[v] && g.travel_s[nodes[u]][nodes[v]] < best[v]) {
        best[v] = g.travel_s[nodes[u]][nodes[v]];
        parent[v] = u;
      }
  }
  std::vector<int> tour;
  std::function<void(int)> dfs = [&](int u) {
    if (u != 0) tour.push_back(nodes[u]);
    auto ch = children[u];
    std::stable_sort(ch.begin(), ch.end(), [&](int a, int b) {
      return g.travel_s[nodes[u]][nodes[a]] < g.travel_s[nodes[u]][nodes[b]];
    });
    for (int c : ch) dfs(c);
  };
  dfs(0);
  return tour;
}

std::vector<planning::MotionPrimitive> Patrol::NextLeg(const PlanningGraph& g, int node,
                                                       double dwell_s) {
  std::vector<planning::MotionPrimitive> prims;
  if (tour_.empty()) return prims;
  const int target = tour_[pos_];
  pos_ = (pos_ + 1) % tour_.size();
  if (target != node) prims.push_back({"go_to", target, g.travel_s[node][target]});
  prims.push_back({"observe", target, dwell_s});
  return prims;
}

}  // namespace hsm::sim
