#include "hsm/sim/planning_graph.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"
#include "hsm/grid/path_planner.h"

namespace hsm::sim {

PlanningGraph BuildPlanningGraph(const World& w, const planning::BehaviourTable& table,
                                 const std::vector<std::pair<std::string, Eigen::Vector2d>>& extra,
                                 bool with_paths) {
  PlanningGraph g;
  g.nodes.push_back("start");
  g.positions.push_back({w.robot.start.x, w.robot.start.y});
  g.headings.push_back(w.robot.start.theta);
  g.first_psl = 1;
  g.num_psls = static_cast<int>(w.psls.size());
  std::vector<grid::Place> places;
  for (const Psl& p : w.psls) {
    HSM_CHECK(!p.serve_poses.empty(), ConfigError, w.path, ": PSL '", p.name,
              "' has no serve pose");
    g.nodes.push_back(p.name);
    // A PSL is located at its first serve pose (the first allowed side).
    g.positions.push_back({p.serve_poses[0].x, p.serve_poses[0].y});
    g.headings.push_back(p.serve_poses[0].theta);
    places.push_back({p.name, p.pose, {}});
  }
  for (const ServicePoint& s : w.service_points) {
    g.nodes.push_back(s.name);
    g.positions.push_back({s.pose.x, s.pose.y});
    g.headings.push_back(s.pose.theta);
  }
  for (const auto& [name, xy] : extra) {
    g.nodes.push_back(name);
    g.positions.push_back(xy);
    g.headings.push_back(0);
  }
  for (size_t i = 0; i < g.nodes.size(); ++i)
    for (size_t j = i + 1; j < g.nodes.size(); ++j)
      HSM_CHECK(g.nodes[i] != g.nodes[j], ConfigError, w.path, ": the name '", g.nodes[i],
                "' is used twice (PSLs, service points and 'start' share one namespace)");
  g.places = grid::PlaceSet::Named(std::move(places));
  grid::PathOptions po;
  po.robot_radius_m = w.robot.radius_m;
  grid::PathPlanner planner(w.map, po);
  const size_t n = g.nodes.size();
  Eigen::MatrixXd d(n, n);
  if (with_paths) {  // one Dijkstra per node gives its row and its paths
    std::vector<double> row;
    for (size_t i = 0; i < n; ++i) {
      g.paths.push_back(planner.PathsFrom(g.positions[i], g.positions, &row));
      for (size_t j = 0; j < n; ++j) d(i, j) = row[j];
    }
  } else {
    d = planner.DistanceMatrix(g.positions);
  }
  g.travel_s.assign(n, std::vector<double>(n, 0.0));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      HSM_CHECK(std::isfinite(d(i, j)), DataError, w.path, ": '", g.nodes[j],
                "' is not reachable from '", g.nodes[i], "' on the inflated map");
      g.travel_s[i][j] = d(i, j) / w.robot.speed_m_s;
    }
  // Task sources: a node of that name, else the service point offering the item (also as a
  // plural: "snack" from a point offering "snacks").
  g.table = table;
  for (auto& [name, spec] : g.table.tasks) {
    if (spec.source.empty() || spec.source == "pickup") continue;
    if (std::find(g.nodes.begin(), g.nodes.end(), spec.source) != g.nodes.end()) continue;
    std::string found;
    for (const ServicePoint& s : w.service_points)
      for (const std::string& it : s.items)
        if (found.empty() && !spec.item.empty() &&
            (it == spec.item || it == spec.item + "s" || it + "s" == spec.item))
          found = s.name;
    HSM_CHECK(!found.empty(), ConfigError, w.path, ": task '", name, "' fetches '", spec.item,
              "' from '", spec.source, "', but no service point is called so or offers it");
    spec.source = found;
  }
  return g;
}

}  // namespace hsm::sim
