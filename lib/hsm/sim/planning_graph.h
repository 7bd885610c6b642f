#pragma once
// The world's planning graph, shared by `hsm simulate` and `hsm plan`.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "hsm/grid/places.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/sim/world.h"

namespace hsm::sim {

// The world's planning graph: nodes "start", PSLs, service points, travel times, and the
// behaviour table with task sources resolved to the service points that offer their items.
struct PlanningGraph {
  std::vector<std::string> nodes;
  std::vector<Eigen::Vector2d> positions;     // map metres
  std::vector<double> headings;               // radians: facing the person / the service point
  std::vector<std::vector<double>> travel_s;  // seconds
  int first_psl = 1, num_psls = 0;            // PSL i is node first_psl + i
  planning::BehaviourTable table;             // sources renamed to service-point nodes
  grid::PlaceSet places;                      // named PSLs with poses, CellId = PSL index
  // paths[i][j]: the robot's path from node i to node j (map metres), when built with paths.
  std::vector<std::vector<std::vector<Eigen::Vector2d>>> paths;
};
// Builds the graph (distance matrix on the inflated map of robot.radius_m). `extra` adds nodes
// (e.g. "robot" for hsm plan) after the service points. with_paths: also every node-to-node path
// (one Dijkstra per node), which the simulator's runs share.
PlanningGraph BuildPlanningGraph(
    const World& w, const planning::BehaviourTable& table,
    const std::vector<std::pair<std::string, Eigen::Vector2d>>& extra = {},
    bool with_paths = false);

}  // namespace hsm::sim
