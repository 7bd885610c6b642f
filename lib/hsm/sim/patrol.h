#pragma once
// The patrol of passive service (MPS: traverse, map, serve on call; thesis §4.3), also what an
// active robot does when it has nothing worth doing: the PSLs in a fixed tour, dwelling at each.
#include <cstddef>
#include <utility>
#include <vector>

#include "hsm/planning/planner.h"
#include "hsm/sim/planning_graph.h"

namespace hsm::sim {

// The PSL nodes in depth-first preorder of the nearest-neighbour (Prim) spanning tree over
// travel times from the start node (node 0), children visited nearest first.
std::vector<int> PatrolTour(const PlanningGraph& g);

// A robot's way round the tour; it goes on where it left off (across days too).
class Patrol {
 public:
  explicit Patrol(std::vector<int> tour) : tour_(std::move(tour)) {}
  // The next leg from `node`: go_to the next PSL of the tour (left out when the robot is there)
  // and observe it for dwell_s seconds. Empty when the tour is.
  std::vector<planning::MotionPrimitive> NextLeg(const PlanningGraph& g, int node, double dwell_s);

 private:
  std::vector<int> tour_;
  size_t pos_ = 0;
};

}  // namespace hsm::sim
