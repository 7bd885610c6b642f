#pragma once
// Small hand-built inputs for the simulator units' tests.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "common/test_util.h"
#include "hsm/planning/behaviour_table.h"
#include "hsm/sim/planning_graph.h"
#include "hsm/sim/world.h"

namespace hsm::sim::testing {

using hsm::testing::kPi;
constexpr int kConcentrating = 0, kTired = 1, kRelaxed = 2, kNapping = 3, kSocial = 4, kNeutral = 5;

// 20 m x 10 m at 0.1 m; a wall at x = 10 m from y = 0 to 7 m (passage above it).
inline grid::OccupancyGrid TwoRooms() {
  const int w = 200, h = 100;
  std::vector<int8_t> c(w * h, 0);
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const bool border = ix == 0 || iy == 0 || ix == w - 1 || iy == h - 1;
      const bool wall = ix >= 99 && ix <= 100 && iy < 70;
      if (border || wall) c[iy * w + ix] = 100;
    }
  return grid::OccupancyGrid(w, h, 0.1, geometry::Pose2{0, 0, 0}, c);
}

// The two people of the test worlds.
inline std::vector<Person> AliceAndBob() {
  Person alice, bob;
  alice.name = "alice";
  bob.name = "bob";
  return {alice, bob};
}

// The two rooms with PSL A (4, 5) in the left one and B (15, 5) in the right one, both facing
// -y and served from 0.7 m above; a kitchen K (17, 2); alice and bob; the robot starts at (2, 2)
// with a 1.2 rad, 6 m camera whose detections are right with probability 0.9.
inline World TwoRoomWorld() {
  World w;
  w.path = "two-rooms";
  w.labels = LabelSet::OfficeContexts();
  w.map = TwoRooms();
  w.day_start_s = 8 * 3600.0;
  w.day_end_s = 9 * 3600.0;
  w.step_s = 60;
  Psl a{"A", {4.0, 5.0, -kPi / 2}, {ServeSide::kLeft}, 0.7, {{4.0, 5.7, -kPi / 2}}};
  Psl b{"B", {15.0, 5.0, -kPi / 2}, {ServeSide::kLeft}, 0.7, {{15.0, 5.7, -kPi / 2}}};
  w.psls = {a, b};
  w.service_points = {{"K", {17.0, 2.0, 0.0}, {"coffee", "snack"}}};
  w.people = AliceAndBob();
  w.robot.start = {2.0, 2.0, 0.0};
  w.robot.speed_m_s = 0.5;
  w.robot.fov_rad = 1.2;
  w.robot.range_m = 6.0;
  const int k = w.labels.size();
  w.robot.sensing.assign(k, std::vector<double>(k, 0.1 / (k - 1)));
  for (int i = 0; i < k; ++i) w.robot.sensing[i][i] = 0.9;
  return w;
}

// A person at `psl` in `context` from `from_s` to `to_s` (seconds since midnight).
inline PersonDay At(int psl, int context, double from_s, double to_s) {
  PersonDay d;
  d.segments = {{from_s, to_s, psl, context}};
  return d;
}

// A graph without a map: node 0 "start" at (0, 0), node 1 PSL "A" at (10, 0) facing +y, node 2
// "B" at (0, 10) facing -x, node 3 service point "K" at (10, 10) facing +x. Paths are straight
// lines through their midpoints (three points), travel at 0.5 m/s; the thesis behaviour table
// with its kitchen at K.
inline PlanningGraph HandGraph() {
  PlanningGraph g;
  g.nodes = {"start", "A", "B", "K"};
  g.positions = {{0, 0}, {10, 0}, {0, 10}, {10, 10}};
  g.headings = {0, kPi / 2, -kPi, 0};
  g.first_psl = 1;
  g.num_psls = 2;
  const size_t n = g.nodes.size();
  g.travel_s.assign(n, std::vector<double>(n, 0.0));
  g.paths.assign(n, std::vector<std::vector<Eigen::Vector2d>>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const Eigen::Vector2d a = g.positions[i], b = g.positions[j];
      g.travel_s[i][j] = (b - a).norm() / 0.5;
      g.paths[i][j] = {a, 0.5 * (a + b), b};
    }
  g.table = planning::BehaviourTable::Thesis();
  g.table.tasks["serve_coffee"].source = "K";
  g.table.tasks["serve_snacks"].source = "K";
  g.places = grid::PlaceSet::Named(
      std::vector<grid::Place>{grid::Place{"A", geometry::Pose2{10, 0, kPi / 2}, {}},
                               grid::Place{"B", geometry::Pose2{0, 10, -kPi}, {}}});
  return g;
}

// A world to go with HandGraph (no map): alice and bob, the robot starting facing +x.
inline World HandWorld() {
  World w;
  w.path = "hand";
  w.labels = LabelSet::OfficeContexts();
  w.day_start_s = 8 * 3600.0;
  w.day_end_s = 9 * 3600.0;
  w.step_s = 60;
  w.psls = {Psl{"A", {10, 0, kPi / 2}, {ServeSide::kLeft}, 0.7, {{10, 0, kPi / 2}}},
            Psl{"B", {0, 10, -kPi}, {ServeSide::kLeft}, 0.7, {{0, 10, -kPi}}}};
  w.service_points = {{"K", {10, 10, 0}, {"coffee", "snack"}}};
  w.people = AliceAndBob();
  w.robot.start = {0, 0, 0};
  w.robot.speed_m_s = 0.5;
  return w;
}

}  // namespace hsm::sim::testing
