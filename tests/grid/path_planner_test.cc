#include "hsm/grid/path_planner.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "common/test_util.h"
#include "grid/grid_test_util.h"
#include "hsm/core/distribution.h"
#include "hsm/core/error.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/ray.h"

namespace hsm::grid {
namespace {

using testing::Draw;

using testing::ThrowsWith;
using V = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

OccupancyGrid Filled(int w, int h, double res, int8_t value = 0) {
  return OccupancyGrid(w, h, res, {}, std::vector<int8_t>(w * h, value));
}

PathOptions PointRobot(bool diagonal = true) {
  PathOptions o;
  o.robot_radius_m = 0;
  o.diagonal = diagonal;
  return o;
}

// The centre of cell (ix, iy) of a grid with origin 0 and resolution res.
V Centre(int ix, int iy, double res = 1.0) { return {(ix + 0.5) * res, (iy + 0.5) * res}; }

double Octile(int dx, int dy, double res) {
  dx = std::abs(dx), dy = std::abs(dy);
  return res * (std::max(dx, dy) - std::min(dx, dy) + kSqrt2 * std::min(dx, dy));
}

TEST(PathOptions, CheckNamesTheField) {
  PathOptions o;
  EXPECT_NO_THROW(o.Check());
  o.robot_radius_m = -0.1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"robot_radius_m", "-0.1"}));
  o.robot_radius_m = NAN;
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { PathPlanner(Filled(3, 3, 1.0), o); }, {"robot_radius_m"}));
}

TEST(PathPlanner, OpenRoomIsExactlyOctile) {
  const OccupancyGrid g = Filled(30, 20, 0.1);
  const PathPlanner p(g, PointRobot());
  const std::vector<std::pair<Eigen::Vector2i, Eigen::Vector2i>> pairs = {{{1, 2}, {17, 9}},
                                                                          {{0, 0}, {29, 19}},
                                                                          {{5, 5}, {5, 15}},
                                                                          {{28, 3}, {2, 4}},
                                                                          {{7, 7}, {7, 7}}};
  for (const auto& [a, b] : pairs) {
    const double want = 0.1 * ((std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y())) -
                                std::min(std::abs(b.x() - a.x()), std::abs(b.y() - a.y()))) +
                               kSqrt2 * std::min(std::abs(b.x() - a.x()), std::abs(b.y() - a.y())));
    const auto d = p.Distance(Centre(a.x(), a.y(), 0.1), Centre(b.x(), b.y(), 0.1));
    ASSERT_TRUE(d);
    EXPECT_EQ(*d, want) << a.transpose() << " -> " << b.transpose();  // bit for bit
    // Straight-line heuristic runs: A* expands only cells on one optimal path's f-plateau.
    const auto path = p.Path(Centre(a.x(), a.y(), 0.1), Centre(b.x(), b.y(), 0.1));
    EXPECT_EQ(static_cast<int>(path.size()),
              std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y())) + 1);
    EXPECT_NEAR(PathLength(path), want, 1e-12);
  }
  // (1, 2) -> (17, 9): 9 straight + 7 diagonal steps; 4-connected: Manhattan 23 cells.
  EXPECT_EQ(*p.Distance(Centre(1, 2, 0.1), Centre(17, 9, 0.1)), 0.1 * (9 + kSqrt2 * 7));
  const PathPlanner four(g, PointRobot(false));
  EXPECT_NEAR(*four.Distance(Centre(1, 2, 0.1), Centre(17, 9, 0.1)), 2.3, 1e-12);
  // The octile heuristic is exact in an open room: A* expands just the path's cells.
  p.Distance(Centre(1, 2, 0.1), Centre(17, 9, 0.1));
  EXPECT_EQ(p.last_stats().expansions, 17);
  // Any point of a cell stands for the cell.
  EXPECT_EQ(*p.Distance({0.101, 0.299}, {1.799, 0.901}), 0.1 * (9 + kSqrt2 * 7));
}

TEST(PathPlanner, WallWithDoorByHand) {
  // Wall at x = 5 with a door at iy = 5. No corner cutting: the path enters the door cell (5, 5)
  // straight from (4, 5) and leaves straight to (6, 5). (1, 1) -> (4, 5): 3 diagonal + 1
  // straight; door: 2 straight; (6, 5) -> (9, 1): 3 diagonal + 1 straight. 6 sqrt 2 + 4.
  const OccupancyGrid g = Draw({
      ".....#.....",  // iy = 6
      "...........",  // iy = 5: the door
      ".....#.....",  //
      ".....#.....",  //
      ".....#.....",  //
      ".....#.....",  //
      ".....#.....",  // iy = 0
  });
  const PathPlanner p(g, PointRobot());
  const V a = Centre(1, 1), b = Centre(9, 1);
  ASSERT_TRUE(p.Distance(a, b));
  EXPECT_NEAR(*p.Distance(a, b), 6 * kSqrt2 + 4, 1e-12);
  EXPECT_NEAR(*p.Distance(b, a), 6 * kSqrt2 + 4, 1e-12);
  const auto path = p.Path(a, b);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), a);
  EXPECT_EQ(path.back(), b);
  EXPECT_NEAR(PathLength(path), 6 * kSqrt2 + 4, 1e-12);
  EXPECT_NE(std::find(path.begin(), path.end(), Centre(4, 5)), path.end());
  EXPECT_NE(std::find(path.begin(), path.end(), Centre(5, 5)), path.end());
  EXPECT_NE(std::find(path.begin(), path.end(), Centre(6, 5)), path.end());
  // 4-connected: Manhattan to the door and from it, 8 + 8.
  EXPECT_NEAR(*PathPlanner(g, PointRobot(false)).Distance(a, b), 16.0, 1e-12);
  // Smoothing: fewer waypoints, shorter, every segment in line of sight, still through the door.
  PathOptions smooth = PointRobot();
  smooth.smooth = true;
  const auto s = PathPlanner(g, smooth).Path(a, b);
  ASSERT_GE(s.size(), 3u);
  EXPECT_LT(s.size(), path.size());
  EXPECT_EQ(s.front(), a);
  EXPECT_EQ(s.back(), b);
  EXPECT_LT(PathLength(s), 6 * kSqrt2 + 4 - 0.2);
  // Any path crosses x = 5 and x = 6 within the door (y in [5, 6]): >= |a - (5, 5)| + 1 + |(6, 5) -
  // b|.
  EXPECT_GE(PathLength(s), 2 * std::hypot(3.5, 3.5) + 1);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_TRUE(LineOfSight(g, s[i - 1], s[i], true)) << i;
  // A straight run smooths to its two ends.
  const auto line = PathPlanner(g, smooth).Path(Centre(0, 5), Centre(10, 5));
  EXPECT_EQ(line, (std::vector<V>{Centre(0, 5), Centre(10, 5)}));
}

TEST(PathPlanner, ClosedRoomIsUnreachable) {
  const OccupancyGrid g = Draw({
      "..........",
      "..#####...",
      "..#...#...",
      "..#...#...",
      "..#####...",
      "..........",
  });
  const PathPlanner p(g, PointRobot());
  const V inside = Centre(4, 3), outside = Centre(0, 0), far = Centre(9, 5);
  EXPECT_FALSE(p.Reachable(inside, outside));
  EXPECT_TRUE(p.Reachable(outside, far));
  EXPECT_FALSE(p.Distance(inside, outside));
  EXPECT_EQ(p.last_stats().expansions, 0);  // decided by the components, no search
  EXPECT_TRUE(p.Path(outside, inside).empty());
  EXPECT_EQ(p.num_components(), 2);
  const std::vector<V> goals = {far, inside, outside};
  const auto d = p.DistancesFrom(outside, goals);
  ASSERT_EQ(d.size(), 3u);
  // (0, 0) -> (9, 5) under the room: 7 straight to (7, 0) (no corner cutting past (6, 1)), 2
  // diagonal, 3 straight: 10 + 2 sqrt 2 (over the top: 12 + sqrt 2).
  EXPECT_NEAR(d[0], 10 + 2 * kSqrt2, 1e-12);
  EXPECT_EQ(d[1], kInf);
  EXPECT_EQ(d[2], 0.0);
  const std::vector<V> pts = {inside, outside, far, Centre(5, 2)};
  const Eigen::MatrixXd m = p.DistanceMatrix(pts);
  ASSERT_EQ(m.rows(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(m(i, j), m(j, i));
  }
  EXPECT_EQ(m(0, 1), kInf);
  EXPECT_EQ(m(0, 2), kInf);
  EXPECT_NEAR(m(0, 3), Octile(1, 1, 1.0), 1e-12);
  EXPECT_NEAR(m(1, 2), 10 + 2 * kSqrt2, 1e-12);
  EXPECT_EQ(m(1, 3), kInf);
}

TEST(PathPlanner, NoCornerCutting) {
  // (2, 0) touches the rest only at a corner of (1, 1): a point robot cannot squeeze through.
  const OccupancyGrid g = Draw({
      "..#",
      "..#",
      "##.",
  });
  const PathPlanner p(g, PointRobot());
  EXPECT_FALSE(p.Reachable(Centre(1, 1), Centre(2, 0)));
  EXPECT_FALSE(p.Distance(Centre(0, 2), Centre(2, 0)));
  EXPECT_EQ(p.num_components(), 2);
}

// Two rooms (bottom and top) joined by a corridor `width` cells wide and 10 cells long through
// a wall; resolution 0.05 m, walls all round.
OccupancyGrid Corridor(int width) {
  const int w = 60, h = 70, res_cells_wall = 10;
  std::vector<int8_t> cells(w * h, 0);
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const bool border = ix == 0 || iy == 0 || ix == w - 1 || iy == h - 1;
      const bool wall = iy >= 30 && iy < 30 + res_cells_wall && (ix < 20 || ix >= 20 + width);
      if (border || wall) cells[iy * w + ix] = 100;
    }
  return OccupancyGrid(w, h, 0.05, {}, cells);
}

TEST(PathPlanner, InflationClosesNarrowCorridors) {
  // robot_radius 0.25 m = 5 cells. A cell centre must be >= 5 cells from both corridor walls.
  const V bottom(1.5, 0.75), top(1.5, 2.75);
  for (const int width : {8, 9, 10}) {  // 0.40, 0.45, 0.50 m: <= 2 r
    const PathPlanner p(Corridor(width));
    EXPECT_FALSE(p.Reachable(bottom, top)) << width;
    EXPECT_FALSE(p.Distance(bottom, top)) << width;
  }
  for (const int width : {11, 12, 16}) {  // 0.55, 0.60, 0.80 m
    const PathPlanner p(Corridor(width));
    EXPECT_TRUE(p.Reachable(bottom, top)) << width;
    const auto d = p.Distance(bottom, top);
    ASSERT_TRUE(d) << width;
    EXPECT_GE(*d, (top - bottom).norm());
    // Every waypoint is at >= 0.25 m from every occupied cell square.
    for (const V& q : p.Path(bottom, top)) {
      const auto c = p.grid().WorldToCell(q.x(), q.y());
      EXPECT_EQ(p.StateOfCell(c->x(), c->y()), CellState::kTraversable);
    }
  }
  // With a point robot even the narrowest corridor is open.
  EXPECT_TRUE(PathPlanner(Corridor(1), PointRobot()).Reachable(bottom, top));
  // The 11-cell corridor leaves exactly one column, its middle one (ix = 25).
  const PathPlanner p(Corridor(11));
  for (int ix = 20; ix < 31; ++ix)
    EXPECT_EQ(p.StateOfCell(ix, 35) == CellState::kTraversable, ix == 25) << ix;
}

TEST(PathPlanner, InflationIsAnExactCircleAroundCellSquares) {
  // One occupied cell; radius r cells: cells whose centre is closer than r to its square.
  OccupancyGrid g = Filled(11, 11, 1.0);
  std::vector<int8_t> cells = g.data();
  cells[5 * 11 + 5] = 100;
  g = OccupancyGrid(11, 11, 1.0, {}, cells);
  PathOptions o;
  o.unknown_blocks = false;  // the outside does not inflate
  const auto count_inflated = [&](double r) {
    o.robot_radius_m = r;
    const PathPlanner p(g, o);
    int n = 0;
    for (int iy = 0; iy < 11; ++iy)
      for (int ix = 0; ix < 11; ++ix) n += p.StateOfCell(ix, iy) == CellState::kInflated;
    return n;
  };
  EXPECT_EQ(count_inflated(0.0), 0);
  EXPECT_EQ(count_inflated(0.5), 0);   // side neighbours are at exactly 0.5: not closer
  EXPECT_EQ(count_inflated(0.51), 4);  // the side neighbours
  EXPECT_EQ(count_inflated(1.0), 8);   // + diagonals at 0.707
  EXPECT_EQ(count_inflated(1.6), 20);  // + (2, 0) at 1.5 and (2, 1) at 1.58; not (2, 2) at 2.12
  // With unknown_blocks the outside of the grid is unknown and inflates the border ring.
  o.unknown_blocks = true;
  o.robot_radius_m = 0.6;
  const PathPlanner p(g, o);
  EXPECT_EQ(p.StateOfCell(0, 7), CellState::kInflated);
  EXPECT_EQ(p.StateOfCell(1, 7), CellState::kTraversable);
  EXPECT_EQ(p.StateOfCell(5, 5), CellState::kOccupied);
}

// Reference: a plain Dijkstra over the planner's traversable cells (std::priority_queue, double
// costs summed per step), the same moves and corner rule.
std::vector<double> ReferenceDistances(const PathPlanner& p, int sx, int sy) {
  const int w = p.grid().width(), h = p.grid().height();
  std::vector<double> dist(w * h, kInf);
  const auto ok = [&](int x, int y) {
    return p.grid().InBounds(x, y) && p.StateOfCell(x, y) == CellState::kTraversable;
  };
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  dist[sy * w + sx] = 0;
  q.push({0.0, sy * w + sx});
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[c]) continue;
    const int x = c % w, y = c / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !ok(x + dx, y + dy)) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && (!p.options().diagonal || !ok(x + dx, y) || !ok(x, y + dy))) continue;
        const double nd = d + p.grid().resolution() * (diag ? kSqrt2 : 1.0);
        const int n = (y + dy) * w + x + dx;
        if (nd < dist[n] - 1e-12) {
          dist[n] = nd;
          q.push({nd, n});
        }
      }
  }
  return dist;
}

TEST(PathPlanner, AStarEqualsDijkstraOnRandomMaps) {
  for (const uint64_t seed : {1u, 2u, 3u, 4u}) {
    // Point robot: 25 % obstacles (unknown 5 %); radius 0.06 m (0.6 cells: inflates the 4 side
    // neighbours): 4 %, so that most cells stay connected.
    for (const double radius : {0.0, 0.06}) {
      Rng rng(seed);
      const int w = 40, h = 30;
      const double p_obstacle = radius > 0 ? 0.04 : 0.25;
      std::vector<int8_t> cells(w * h);
      for (auto& c : cells) {
        const double u = rng.Uniform01();
        c = u < 0.8 * p_obstacle ? 100 : u < p_obstacle ? -1 : 0;
      }
      const OccupancyGrid g(w, h, 0.1, {}, cells);
      for (const bool diagonal : {true, false}) {
        PathOptions o;
        o.robot_radius_m = radius;
        o.diagonal = diagonal;
        const PathPlanner p(g, o);
        std::vector<Eigen::Vector2i> free;
        for (int iy = 0; iy < h; ++iy)
          for (int ix = 0; ix < w; ++ix)
            if (p.StateOfCell(ix, iy) == CellState::kTraversable) free.emplace_back(ix, iy);
        ASSERT_GT(free.size(), 50u);
        int reached = 0;
        for (int k = 0; k < 12; ++k) {
          const Eigen::Vector2i s = free[rng.Next() % free.size()];
          const auto ref = ReferenceDistances(p, s.x(), s.y());
          std::vector<V> goals;
          for (int j = 0; j < 10; ++j) {
            const Eigen::Vector2i t = free[rng.Next() % free.size()];
            goals.push_back(Centre(t.x(), t.y(), 0.1));
          }
          const V a = Centre(s.x(), s.y(), 0.1);
          const auto dijkstra = p.DistancesFrom(a, goals);
          for (size_t j = 0; j < goals.size(); ++j) {
            const auto t = g.WorldToCell(goals[j].x(), goals[j].y());
            const double want = ref[t->y() * w + t->x()];
            const auto astar = p.Distance(a, goals[j]);
            EXPECT_EQ(p.Reachable(a, goals[j]), std::isfinite(want));
            if (!std::isfinite(want)) {
              EXPECT_FALSE(astar);
              EXPECT_EQ(dijkstra[j], kInf);
              EXPECT_TRUE(p.Path(a, goals[j]).empty());
              continue;
            }
            ++reached;
            ASSERT_TRUE(astar);
            EXPECT_NEAR(*astar, want, 1e-9) << "seed " << seed;
            EXPECT_EQ(*astar, dijkstra[j]);  // same step counts, bit for bit
            const auto path = p.Path(a, goals[j]);
            EXPECT_NEAR(PathLength(path), want, 1e-9);
            for (size_t i = 1; i < path.size(); ++i) {
              const V step = (path[i] - path[i - 1]) / 0.1;
              EXPECT_LE(step.cwiseAbs().maxCoeff(), 1 + 1e-9);
              EXPECT_TRUE(p.Traversable(path[i]));
            }
          }
        }
        EXPECT_GT(reached, 30) << "seed " << seed << " radius " << radius << " diagonal "
                               << diagonal;
      }
    }
  }
}

TEST(PathPlanner, NearestFree) {
  const OccupancyGrid g = Draw({
      "#######",
      "#.....#",
      "#.###.#",
      "#.#.#.#",  // (3, 3): a closed pocket inside the block
      "#.###.#",
      "#.....#",
      "#######",
  });
  const PathPlanner p(g, PointRobot());
  // In the block's wall (2.5, 2.5) -> cell (2, 2) is occupied; nearest traversable centre: the
  // cell (1, 2) at distance 1 is tied with (2, 1); the lowest cell index (row-major) wins.
  EXPECT_EQ(p.NearestFree({2.5, 2.5}, 3.0), V(2.5, 1.5));
  // An off-centre point: the strictly nearest centre.
  // An off-centre point in (2, 4): the pocket's centre (3.5, 3.5) at 1.08 beats (2.5, 5.5) at 1.17.
  EXPECT_EQ(p.NearestFree({2.9, 4.4}, 3.0), V(3.5, 3.5));
  // A traversable point snaps to its own cell centre.
  EXPECT_EQ(p.NearestFree({1.2, 1.7}, 0.0), V(1.5, 1.5));
  // reachable_from excludes the closed pocket.
  EXPECT_EQ(p.NearestFree({3.5, 3.6}, 3.0), V(3.5, 3.5));
  EXPECT_EQ(p.NearestFree({3.5, 3.6}, 3.0, V(1.5, 1.5)), V(3.5, 5.5));
  // Outside the grid: the nearest cell inside.
  EXPECT_EQ(p.NearestFree({-2.0, 1.5}, 4.0), V(1.5, 1.5));
  // Nothing within reach.
  EXPECT_FALSE(p.NearestFree({-2.0, 1.5}, 3.0));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { p.NearestFree({NAN, 0}, 1.0); }, {"not finite"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { p.NearestFree({1, 1}, -1.0); }, {"max_search_m"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.NearestFree({1, 1}, 1.0, V(0.5, 0.5));
      },
      {"reachable_from", "occupied"}));
}

TEST(PathPlanner, ErrorsNameThePointAndWhy) {
  const OccupancyGrid g = Draw({
      "#########",
      "#.......#",
      "#...?...#",
      "#.......#",
      "#########",
  });
  PathOptions o;
  o.robot_radius_m = 0.6;  // inflates the ring next to walls (and around the unknown cell)
  const PathPlanner p(g, o);
  const V ok(4.5, 1.5);  // (4, 1): 0.5 m from the bottom wall, inflated
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.Distance({0.5, 0.5}, {2.5, 2.5});
      },
      {"start point (0.5, 0.5)", "occupied cell (0, 0)"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.Distance({2.5, 2.5}, {4.5, 2.5});
      },
      {"goal point (4.5, 2.5)", "unknown cell (4, 2)"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.Path(ok, {2.5, 2.5});
      },
      {"start point (4.5, 1.5)", "inflated", "NearestFree"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.Reachable({-1.0, 2.0}, {2.5, 2.5});
      },
      {"start point (-1, 2)", "outside the grid"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.Distance({2.5, 2.5}, {NAN, 2.5});
      },
      {"goal point", "not finite"}));
  const std::vector<V> goals = {{2.5, 2.5}, {8.5, 4.5}};
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        p.DistancesFrom({2.5, 2.5}, goals);
      },
      {"goal point (8.5, 4.5)", "occupied"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { p.DistanceMatrix(goals); }, {"(8.5, 4.5)"}));
  EXPECT_FALSE(p.Traversable({0.5, 0.5}));
  EXPECT_FALSE(p.Traversable({-1.0, 0.5}));
  EXPECT_TRUE(p.Traversable({2.5, 2.5}));
  // unknown_blocks = false: the unknown cell is drivable.
  EXPECT_TRUE(PathPlanner(g,
                          [] {
                            PathOptions q;
                            q.robot_radius_m = 0;
                            q.unknown_blocks = false;
                            return q;
                          }())
                  .Traversable({4.5, 2.5}));
}

TEST(PathPlanner, DeterministicAndReusable) {
  Rng rng(7);
  std::vector<int8_t> cells(50 * 50);
  for (auto& c : cells) c = rng.Uniform01() < 0.2 ? 100 : 0;
  const OccupancyGrid g(50, 50, 0.1, {}, cells);
  const PathPlanner p(g, PointRobot());
  std::vector<V> pts;
  while (pts.size() < 6) {
    const V q(5.0 * rng.Uniform01(), 5.0 * rng.Uniform01());
    if (p.Traversable(q)) pts.push_back(q);
  }
  const Eigen::MatrixXd m = p.DistanceMatrix(pts);
  const PathPlanner copy = p;
  for (int rep = 0; rep < 3; ++rep) {
    for (size_t i = 0; i < pts.size(); ++i)
      for (size_t j = 0; j < pts.size(); ++j) {
        const auto d = p.Distance(pts[i], pts[j]);
        EXPECT_EQ(d.value_or(kInf), m(i, j));
        EXPECT_EQ(p.Path(pts[i], pts[j]), copy.Path(pts[i], pts[j]));
      }
  }
  EXPECT_EQ(copy.DistanceMatrix(pts), m);
}

TEST(PathPlanner, WillowOffice) {
  const std::string yaml = testing::DataDir() + "/maps/willow/willow-full-0.05.yaml";
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << "map " << yaml << " is absent (set HSM_DATA)";
  const OccupancyGrid g = LoadOccupancyGrid(yaml);
  const PathPlanner p(g);  // radius 0.25 m, unknown blocks
  // The largest component.
  std::map<int, int64_t> sizes;
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix)
      if (const int c = p.ComponentOfCell(ix, iy); c >= 0) ++sizes[c];
  int big = -1;
  for (const auto& [c, n] : sizes)
    if (big < 0 || n > sizes[big]) big = c;
  ASSERT_GE(big, 0);
  EXPECT_GT(sizes[big], 100000);  // the office floor: > 250 m^2
  // Lattice points, snapped to the office floor.
  std::vector<V> pts;
  for (int i = 1; i <= 5 && pts.size() < 6; ++i)
    for (int j = 1; j <= 5 && pts.size() < 6; ++j) {
      const V q(48.1 * i / 6, 54.4 * j / 6);
      const auto s = p.NearestFree(q, 3.0);
      if (!s) continue;
      const auto c = g.WorldToCell(s->x(), s->y());
      if (p.ComponentOfCell(c->x(), c->y()) == big) pts.push_back(*s);
    }
  ASSERT_GE(pts.size(), 4u);
  const Eigen::MatrixXd m = p.DistanceMatrix(pts);
  PathOptions so;
  so.smooth = true;
  const PathPlanner smooth(g, so);
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j) {
      const auto ab = p.Distance(pts[i], pts[j]), ba = p.Distance(pts[j], pts[i]);
      ASSERT_TRUE(ab && ba);
      const double line = (pts[j] - pts[i]).norm();
      EXPECT_GE(*ab, line);
      EXPECT_NEAR(*ab, *ba, 1e-9);
      EXPECT_NEAR(m(i, j), *ab, 1e-9);
      const double smoothed = PathLength(smooth.Path(pts[i], pts[j]));
      EXPECT_LE(smoothed, *ab + 1e-9);
      EXPECT_GE(smoothed, line - 1e-9);
    }
}

}  // namespace
}  // namespace hsm::grid
