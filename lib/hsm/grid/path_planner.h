#pragma once
// Travel distances and paths on an occupancy grid, for the task planner and the simulator: how far
// the robot drives between people-staying locations (desks, sofas, meeting tables) and service
// points (a kitchen).
//
// Traversability (built once, in the constructor):
//  * An obstacle cell is an occupied cell (100), or, when `unknown_blocks`, an unknown one (-1
//    and the 1..99 of the scale / raw modes) and the outside of the grid (which counts as
//    unknown).
//  * A non-obstacle cell is inflated (not traversable) when its centre is closer than
//    robot_radius_m (strictly) to any point of an obstacle cell: an exact circle footprint
//    against the cell squares, computed by stamping the footprint's cell offsets around every
//    boundary obstacle cell (one with a non-obstacle 8-neighbour; the nearest point of the
//    obstacles always lies in such a cell, so this is exact and only touches the boundary).
//    Hence a straight corridor of W free cells passes iff its centre line has a cell centre at
//    >= robot_radius_m from both walls: narrower than 2 * robot_radius_m never passes; exactly
//    2 * robot_radius_m passes only for an odd W.
//  * The rest is traversable. Connected components of traversable cells are labelled once
//    (4-connectivity, which equals the 8-connectivity of the search, below), so Reachable is O(1).
//
// Search graph: traversable cells; moves to the 4 side neighbours cost one cell, and (when
// `diagonal`) to the 4 diagonal ones sqrt(2) cells, but a diagonal move is only allowed when both
// cells beside it are traversable (no corner cutting: the segment between the centres touches
// them). Costs are accumulated as counts of straight and diagonal steps, so a length is exactly
// resolution * (n_straight + sqrt(2) * n_diagonal), whatever the order of the steps; the reported
// metres are that grid-path (octile) length. It over-estimates the Euclidean shortest path by up
// to 8.24 % (sqrt(4 - 2 sqrt 2) - 1, heading 22.5 degrees off an axis, in open space) plus the
// discretisation of the end points to cell centres. Distance / DistancesFrom / DistanceMatrix
// never smooth; PathOptions::smooth only shortens the waypoints Path returns (PathLength of
// those is <= Distance, and usually much closer to the Euclidean optimum, but a greedy shortcut
// is not an any-angle optimum).
//
// A* (Distance, Path) uses the octile heuristic (Manhattan when 4-connected), admissible and
// consistent, so each cell is expanded at most once. Ties: lowest f, then highest g (deepest),
// then lowest cell index (iy * width + ix); Dijkstra ties: lowest g, then lowest cell index. The
// results are therefore deterministic.
//
// Points are map-frame metres; a point stands for the cell containing it (WorldToCell). A start
// or goal outside the grid (or non-finite), in an obstacle cell or in inflated space is a
// DataError naming the point and the reason; NearestFree snaps such a point (a chair inside
// furniture) to the nearest traversable cell centre.
//
// Threads: queries are const but reuse mutable scratch buffers sized to the grid (visit stamps,
// step counts, parents: 16 bytes per cell, allocated by the first query; a 4-ary heap that keeps
// its capacity). Nothing is allocated per expansion; per call only the results and small vectors
// of goals / path cells. Measured on Willow (bench/path_planner_bench.cc), allocating and zeroing
// the scratch per call would add ~0.5 ms to a ~8 ms query. So one PathPlanner must not be queried
// from two threads at once; copy it (the copy owns its scratch) to query in parallel.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hsm/grid/occupancy_grid.h"

namespace hsm::grid {

struct PathOptions {
  // Metres. Cells whose centre is closer than this to an occupied cell (or an unknown one, if
  // unknown_blocks) are not traversable: the inflated map. 0 = a point robot.
  double robot_radius_m = 0.25;
  // Unknown cells (and the outside of the grid) are obstacles; else unknown cells are free.
  bool unknown_blocks = true;
  // 8-connected (diagonal moves cost sqrt(2) cells, no corner cutting); else 4-connected.
  bool diagonal = true;
  // Path only: shortcut the cell path greedily by line of sight over traversable cells: from
  // each kept waypoint, jump to the last cell of the path before the first one whose straight
  // segment (between cell centres) traverses a non-traversable cell, corners included (the
  // ray.h traversal rules). Never longer than the cell path. Distance is unaffected.
  bool smooth = false;

  // Throws ConfigError naming the bad field and value.
  void Check() const;
};

// Why a cell is (not) traversable.
enum class CellState : uint8_t {
  kTraversable = 0,
  kOccupied,  // an occupied cell
  kUnknown,   // an unknown cell, with unknown_blocks
  kInflated,  // a non-obstacle cell closer than robot_radius_m to an obstacle
};

// What the last query did (see PathPlanner::last_stats).
struct SearchStats {
  int64_t expansions = 0;  // cells popped and settled
  int64_t pushes = 0;      // heap insertions
};

class PathPlanner {
 public:
  // Builds the inflated traversability and the connected components (O(cells)). Copies the grid.
  // Throws ConfigError on bad options.
  explicit PathPlanner(const OccupancyGrid& grid, const PathOptions& options = {});

  // Metres along the shortest grid path between the cells of a and b (A*), nullopt when b is not
  // reachable from a (decided in O(1) from the components, without searching). Throws DataError
  // when a or b is not a traversable point.
  std::optional<double> Distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // The shortest path's cell centres (map metres) from a's cell to b's cell, both included (one
  // waypoint when they share a cell); with options.smooth, the shortcut waypoints. Empty when
  // unreachable. Throws as Distance.
  std::vector<Eigen::Vector2d> Path(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // Shortest paths (as Path, but of one Dijkstra's tree, so ties between equally short paths may
  // be broken differently) from a to every goal: one Dijkstra for all; empty for unreachable goals.
  // `lengths` (optional) gets the metres to each goal, exactly as DistancesFrom. Throws as
  // DistancesFrom.
  std::vector<std::vector<Eigen::Vector2d>> PathsFrom(const Eigen::Vector2d& a,
                                                      std::span<const Eigen::Vector2d> goals,
                                                      std::vector<double>* lengths = nullptr) const;

  // One Dijkstra from a, stopped when every reachable goal is settled: metres to each goal, +inf
  // for unreachable ones (those in another component, which never prolong the search). Throws
  // as Distance for a and for every goal (before searching).
  std::vector<double> DistancesFrom(const Eigen::Vector2d& a,
                                    std::span<const Eigen::Vector2d> goals) const;

  // n x n matrix of Distance, symmetric by construction (row i by one DistancesFrom to points
  // i+1..n-1, mirrored), 0 on the diagonal, +inf for unreachable pairs. n - 1 Dijkstras.
  Eigen::MatrixXd DistanceMatrix(std::span<const Eigen::Vector2d> points) const;

  // True when b's cell is connected to a's cell: O(1). Throws as Distance.
  bool Reachable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // The centre of the traversable cell nearest to p (Euclidean, from p to the cell centre) within
  // max_search_m, nullopt when there is none; p itself may be anywhere (in a wall, outside the
  // grid). A p in a traversable cell gives that cell's centre (the nearest centre), whatever
  // max_search_m. With reachable_from, only cells connected to that (traversable) point's cell
  // count, so a chair snapped under a desk does not land in a closed pocket. Ties: lowest cell
  // index. Work: the cells of the search disc. Throws DataError on a non-finite p or a negative or
  // non-finite max_search_m, and as Distance for reachable_from.
  std::optional<Eigen::Vector2d> NearestFree(
      const Eigen::Vector2d& p, double max_search_m,
      const std::optional<Eigen::Vector2d>& reachable_from = std::nullopt) const;

  // True when p lies in a traversable cell (false outside the grid); never throws.
  bool Traversable(const Eigen::Vector2d& p) const;
  // Cell-level views; (ix, iy) must be in bounds (else DataError).
  CellState StateOfCell(int ix, int iy) const;
  // The component label (0, 1, ... in order of the lowest cell index) or -1 when not traversable.
  int ComponentOfCell(int ix, int iy) const;
  int num_components() const { return num_components_; }
  int64_t num_traversable() const { return num_traversable_; }

  const OccupancyGrid& grid() const { return grid_; }
  const PathOptions& options() const { return options_; }
  // Expansions and heap pushes of the last Distance / Path / DistancesFrom call (DistanceMatrix:
  // summed over its searches). Part of the mutable scratch.
  const SearchStats& last_stats() const { return stats_; }

 private:
  // Per-cell search scratch (structure of arrays: the hot closed / open test touches only
  // `visit_`): valid when visit_[c] is the current query's gen_ (open) or gen_ + 1 (closed).
  struct Steps {
    int32_t n_straight = 0;
    int32_t n_diagonal = 0;
  };
  struct HeapEntry {  // 16 bytes
    double f;         // cells: g + h (A*) or g (Dijkstra)
    float g;          // cells, for tie-breaking only
    int32_t cell;     // iy * width + ix
  };

  // The traversable cell index of point p, or a DataError naming `what`, p and the reason.
  int32_t CellOf(const Eigen::Vector2d& p, const char* what) const;
  // Starts a query: bumps the generation (clearing the scratch on wrap-around) and the stats.
  void BeginQuery() const;
  // A* from start to goal (both traversable, same component); true when found (always, given
  // the components), leaving the parents in the scratch.
  bool AStar(int32_t start, int32_t goal) const;
  template <typename Heuristic, typename Settle>
  bool Search(int32_t start, Heuristic&& h, Settle&& settle) const;
  // Dijkstra from start until every cell of `goals` (sorted, unique) is settled.
  void Dijkstra(int32_t start, const std::vector<int32_t>& goals) const;
  // The path to `goal` along the parent pointers of the last search (smoothed if asked).
  std::vector<Eigen::Vector2d> PathTo(int32_t goal) const;
  // Grid-path length of a settled cell, metres.
  double LengthOf(int32_t cell) const;
  bool LineOfSightCells(int32_t a, int32_t b) const;
  void BuildMoves();
  Eigen::Vector2d CenterOf(int32_t cell) const;

  OccupancyGrid grid_;
  PathOptions options_;
  int width_ = 0, height_ = 0;
  std::vector<CellState> state_;    // per cell
  std::vector<int32_t> component_;  // per cell, -1 when not traversable
  // Per cell, bit k: move k (kDx / kDy in the .cc) is allowed (target traversable, no corner
  // cutting, diagonals only with options.diagonal); 0 for non-traversable cells.
  std::vector<uint8_t> moves_;
  int32_t delta_[8] = {};  // cell index offset of each move
  int num_components_ = 0;
  int64_t num_traversable_ = 0;

  // Mutable scratch (not thread-safe, see the header comment).
  mutable std::vector<uint32_t> visit_;
  mutable std::vector<Steps> steps_;
  mutable std::vector<int32_t> parent_;
  mutable std::vector<HeapEntry> heap_;
  mutable uint32_t gen_ = 0;
  mutable SearchStats stats_;
};

// Sum of the segment lengths of a polyline (metres); 0 for fewer than two points.
double PathLength(std::span<const Eigen::Vector2d> path);

}  // namespace hsm::grid
