#include "hsm/grid/path_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "hsm/core/error.h"
#include "hsm/grid/ray.h"

namespace hsm::grid {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The 8 moves: the 4 side ones first, then the diagonals (whose side cells are (dx, 0), (0, dy)).
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};

bool IsObstacle(const OccupancyGrid& grid, int ix, int iy, bool unknown_blocks) {
  const int8_t v = grid.AtUnchecked(ix, iy);
  return v == OccupancyGrid::kOccupied || (unknown_blocks && v != OccupancyGrid::kFree);
}

}  // namespace

void PathOptions::Check() const {
  HSM_CHECK(std::isfinite(robot_radius_m) && robot_radius_m >= 0, ConfigError,
            "PathOptions.robot_radius_m must be a finite number of metres >= 0, got ",
            robot_radius_m);
}

PathPlanner::PathPlanner(const OccupancyGrid& grid, const PathOptions& options)
    : grid_(grid), options_(options), width_(grid.width()), height_(grid.height()) {
  options_.Check();
  const size_t n = static_cast<size_t>(width_) * height_;
  state_.assign(n, CellState::kTraversable);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const int8_t v = grid_.AtUnchecked(ix, iy);
      CellState& s = state_[static_cast<size_t>(iy) * width_ + ix];
      if (v == OccupancyGrid::kOccupied) {
        s = CellState::kOccupied;
      } else if (options_.unknown_blocks && v != OccupancyGrid::kFree) {
        s = CellState::kUnknown;
      }
    }
  }

  // Inflation: exact circle footprint (cell centre to the nearest point of an obstacle square).
  const double r = options_.robot_radius_m / grid_.resolution();  // cells
  const double r2 = r * r - 1e-9;  // "closer than": a centre at exactly r stays traversable
  if (r > 0 && n > 0) {
    const int reach = static_cast<int>(std::ceil(r + 0.5));
    std::vector<std::pair<int, int>> offsets;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const double ex = std::max(0.0, std::abs(dx) - 0.5), ey = std::max(0.0, std::abs(dy) - 0.5);
        if (ex * ex + ey * ey < r2) offsets.emplace_back(dx, dy);
      }
    }
    const bool ub = options_.unknown_blocks;
    for (int iy = 0; iy < height_; ++iy) {
      for (int ix = 0; ix < width_; ++ix) {
        if (!IsObstacle(grid_, ix, iy, ub)) continue;
        // Only boundary obstacle cells (with a non-obstacle 8-neighbour) can be the nearest.
        bool boundary = false;
        for (int k = 0; k < 8 && !boundary; ++k) {
          const int jx = ix + kDx[k], jy = iy + kDy[k];
          boundary = grid_.InBounds(jx, jy) && !IsObstacle(grid_, jx, jy, ub);
        }
        if (!boundary) continue;
        for (const auto& [dx, dy] : offsets) {
          const int jx = ix + dx, jy = iy + dy;
          if (!grid_.InBounds(jx, jy)) continue;
          CellState& s = state_[static_cast<size_t>(jy) * width_ + jx];
          if (s == CellState::kTraversable) s = CellState::kInflated;
        }
      }
    }
    if (ub) {  // the outside of the grid counts as unknown
      for (int iy = 0; iy < height_; ++iy) {
        const double ry = std::min(iy + 0.5, height_ - iy - 0.5);
        for (int ix = 0; ix < width_; ++ix) {
          const double d = std::min(ry, std::min(ix + 0.5, width_ - ix - 0.5));
          if (d >= reach) {  // nothing more in this row until the far border
            ix = std::max(ix, width_ - reach - 1);
            continue;
          }
          CellState& s = state_[static_cast<size_t>(iy) * width_ + ix];
          if (d * d < r2 && s == CellState::kTraversable) s = CellState::kInflated;
        }
      }
    }
  }

  // Components, 4-connected (equal to the search's 8-connectivity without corner cutting).
  component_.assign(n, -1);
  std::vector<int32_t> queue;
  for (size_t c0 = 0; c0 < n; ++c0) {
    if (state_[c0] != CellState::kTraversable) continue;
    ++num_traversable_;
    if (component_[c0] >= 0) continue;
    const int label = num_components_++;
    queue.assign(1, static_cast<int32_t>(c0));
    component_[c0] = label;
    for (size_t head = 0; head < queue.size(); ++head) {
      const int32_t c = queue[head];
      const int ix = c % width_, iy = c / width_;
      for (int k = 0; k < 4; ++k) {
        const int jx = ix + kDx[k], jy = iy + kDy[k];
        if (!grid_.InBounds(jx, jy)) continue;
        const int32_t d = jy * width_ + jx;
        if (state_[d] == CellState::kTraversable && component_[d] < 0) {
          component_[d] = label;
          queue.push_back(d);
        }
      }
    }
  }
  BuildMoves();
}

void PathPlanner::BuildMoves() {
  moves_.assign(state_.size(), 0);
  for (int k = 0; k < 8; ++k) delta_[k] = kDy[k] * width_ + kDx[k];
  const int n_moves = options_.diagonal ? 8 : 4;
  const auto ok = [&](int x, int y) {
    return grid_.InBounds(x, y) &&
           state_[static_cast<size_t>(y) * width_ + x] == CellState::kTraversable;
  };
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      if (!ok(ix, iy)) continue;
      uint8_t m = 0;
      for (int k = 0; k < n_moves; ++k) {
        const int jx = ix + kDx[k], jy = iy + kDy[k];
        // Diagonals: both cells beside the move must be traversable (no corner cutting).
        if (ok(jx, jy) && (k < 4 || (ok(jx, iy) && ok(ix, jy)))) m |= uint8_t{1} << k;
      }
      moves_[static_cast<size_t>(iy) * width_ + ix] = m;
    }
  }
}

int32_t PathPlanner::CellOf(const Eigen::Vector2d& p, const char* what) const {
  const auto cell = grid_.WorldToCell(p.x(), p.y());
  HSM_CHECK(cell, DataError, "path planner: ", what, " point (", p.x(), ", ", p.y(),
            ") is outside the grid (", width_, " x ", height_, " cells) or not finite");
  const int32_t c = cell->y() * width_ + cell->x();
  const CellState s = state_[c];
  HSM_CHECK(s != CellState::kOccupied, DataError, "path planner: ", what, " point (", p.x(), ", ",
            p.y(), ") is in occupied cell (", cell->x(), ", ", cell->y(),
            "); snap it with NearestFree");
  HSM_CHECK(s != CellState::kUnknown, DataError, "path planner: ", what, " point (", p.x(), ", ",
            p.y(), ") is in unknown cell (", cell->x(), ", ", cell->y(),
            ") and unknown_blocks is set; snap it with NearestFree");
  HSM_CHECK(s != CellState::kInflated, DataError, "path planner: ", what, " point (", p.x(), ", ",
            p.y(), ") is in inflated space: cell (", cell->x(), ", ", cell->y(),
            ") is closer than robot_radius_m = ", options_.robot_radius_m,
            " to an obstacle; snap it with NearestFree");
  return c;
}

void PathPlanner::BeginQuery() const {
  if (visit_.size() != state_.size()) {
    visit_.assign(state_.size(), 0);
    steps_.assign(state_.size(), Steps{});
    parent_.assign(state_.size(), -1);
  }
  if (gen_ >= std::numeric_limits<uint32_t>::max() - 4) {
    std::fill(visit_.begin(), visit_.end(), 0);
    gen_ = 0;
  }
  gen_ += 2;  // open = gen_, closed = gen_ + 1; never 0 (the initial value)
  heap_.clear();
  stats_ = {};
}

namespace {
// A 4-ary min-heap on a vector (shallower and more cache-friendly than std::push_heap's binary
// one). Before(a, b): a pops first: lowest f, then highest g, then lowest cell index.
template <typename E>
bool Before(const E& a, const E& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.cell < b.cell;
}

template <typename E>
void HeapPush(std::vector<E>& heap, const E& e) {
  size_t i = heap.size();
  heap.push_back(e);
  while (i > 0) {
    const size_t parent = (i - 1) / 4;
    if (!Before(e, heap[parent])) break;
    heap[i] = heap[parent];
    i = parent;
  }
  heap[i] = e;
}

template <typename E>
E HeapPop(std::vector<E>& heap) {
  const E top = heap[0];
  const E last = heap.back();
  heap.pop_back();
  const size_t n = heap.size();
  if (n == 0) return top;
  size_t i = 0;
  for (;;) {
    const size_t c0 = 4 * i + 1;
    if (c0 >= n) break;
    size_t best = c0;
    const size_t c_end = std::min(c0 + 4, n);
    for (size_t c = c0 + 1; c < c_end; ++c)
      if (Before(heap[c], heap[best])) best = c;
    if (!Before(heap[best], last)) break;
    heap[i] = heap[best];
    i = best;
  }
  heap[i] = last;
  return top;
}
}  // namespace

// The best-first search both queries share: settles cells in order of g + h (h = 0: Dijkstra)
// from `start` until settle(cell) returns true (returns true then) or the heap runs dry.
template <typename Heuristic, typename Settle>
bool PathPlanner::Search(int32_t start, Heuristic&& h, Settle&& settle) const {
  const uint32_t open = gen_, closed = gen_ + 1;
  visit_[start] = open;
  steps_[start] = {0, 0};
  parent_[start] = -1;
  heap_.push_back({h(start % width_, start / width_), 0.0f, start});
  ++stats_.pushes;
  while (!heap_.empty()) {
    const HeapEntry e = HeapPop(heap_);
    if (visit_[e.cell] == closed) continue;  // a stale entry
    visit_[e.cell] = closed;
    const Steps here = steps_[e.cell];
    ++stats_.expansions;
    if (settle(e.cell)) return true;
    const int ix = e.cell % width_, iy = e.cell / width_;
    for (unsigned m = moves_[e.cell]; m != 0; m &= m - 1) {
      const int k = std::countr_zero(m);
      const int32_t d = e.cell + delta_[k];
      const uint32_t v = visit_[d];
      if (v == closed) continue;
      const bool diag = k >= 4;
      const int32_t ns = here.n_straight + (diag ? 0 : 1), nd = here.n_diagonal + (diag ? 1 : 0);
      const double g = ns + kSqrt2 * nd;
      if (v == open && g >= steps_[d].n_straight + kSqrt2 * steps_[d].n_diagonal) continue;
      visit_[d] = open;
      steps_[d] = {ns, nd};
      parent_[d] = e.cell;
      HeapPush(heap_, HeapEntry{g + h(ix + kDx[k], iy + kDy[k]), static_cast<float>(g), d});
      ++stats_.pushes;
    }
  }
  return false;
}

bool PathPlanner::AStar(int32_t start, int32_t goal) const {
  BeginQuery();
  const int gx = goal % width_, gy = goal / width_;
  const bool diagonal = options_.diagonal;
  const auto octile = [&](int ix, int iy) {
    const int dx = std::abs(ix - gx), dy = std::abs(iy - gy);
    return diagonal ? std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy)
                    : static_cast<double>(dx + dy);
  };
  return Search(start, octile, [&](int32_t cell) { return cell == goal; });
}

void PathPlanner::Dijkstra(int32_t start, const std::vector<int32_t>& goals) const {
  BeginQuery();
  if (goals.empty()) return;
  size_t remaining = goals.size();
  Search(
      start, [](int, int) { return 0.0; },
      [&](int32_t cell) {
        return std::binary_search(goals.begin(), goals.end(), cell) && --remaining == 0;
      });
}

double PathPlanner::LengthOf(int32_t cell) const {
  const Steps& n = steps_[cell];
  return grid_.resolution() * (n.n_straight + kSqrt2 * n.n_diagonal);
}

Eigen::Vector2d PathPlanner::CenterOf(int32_t cell) const {
  return grid_.CellToWorld(cell % width_, cell / width_);
}

bool PathPlanner::LineOfSightCells(int32_t a, int32_t b) const {
  const Eigen::Vector2d ga(a % width_ + 0.5, a / width_ + 0.5),
      gb(b % width_ + 0.5, b / width_ + 0.5);
  return TraverseGridCoords(ga, gb, [&](int ix, int iy) {
    return grid_.InBounds(ix, iy) &&
           state_[static_cast<size_t>(iy) * width_ + ix] == CellState::kTraversable;
  });
}

std::optional<double> PathPlanner::Distance(const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b) const {
  const int32_t start = CellOf(a, "start"), goal = CellOf(b, "goal");
  if (component_[start] != component_[goal]) {
    stats_ = {};
    return std::nullopt;
  }
  if (!AStar(start, goal)) return std::nullopt;
  return LengthOf(goal);
}

std::vector<Eigen::Vector2d> PathPlanner::Path(const Eigen::Vector2d& a,
                                               const Eigen::Vector2d& b) const {
  const int32_t start = CellOf(a, "start"), goal = CellOf(b, "goal");
  if (component_[start] != component_[goal]) {
    stats_ = {};
    return {};
  }
  if (!AStar(start, goal)) return {};
  return PathTo(goal);
}

std::vector<Eigen::Vector2d> PathPlanner::PathTo(int32_t goal) const {
  std::vector<int32_t> cells;
  for (int32_t c = goal; c >= 0; c = parent_[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  std::vector<Eigen::Vector2d> out;
  if (!options_.smooth || cells.size() <= 2) {
    out.reserve(cells.size());
    for (const int32_t c : cells) out.push_back(CenterOf(c));
    return out;
  }
  // Greedy shortcut: from each kept waypoint, the last cell before the first one out of sight.
  size_t i = 0;
  out.push_back(CenterOf(cells[0]));
  while (i + 1 < cells.size()) {
    size_t j = i + 1;
    while (j + 1 < cells.size() && LineOfSightCells(cells[i], cells[j + 1])) ++j;
    out.push_back(CenterOf(cells[j]));
    i = j;
  }
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> PathPlanner::PathsFrom(
    const Eigen::Vector2d& a, std::span<const Eigen::Vector2d> goals,
    std::vector<double>* lengths) const {
  const int32_t start = CellOf(a, "start");
  std::vector<int32_t> goal_cells(goals.size()), reachable;
  for (size_t i = 0; i < goals.size(); ++i) {
    goal_cells[i] = CellOf(goals[i], "goal");
    if (component_[goal_cells[i]] == component_[start]) reachable.push_back(goal_cells[i]);
  }
  std::sort(reachable.begin(), reachable.end());
  reachable.erase(std::unique(reachable.begin(), reachable.end()), reachable.end());
  Dijkstra(start, reachable);
  std::vector<std::vector<Eigen::Vector2d>> out(goals.size());
  if (lengths) lengths->assign(goals.size(), kInf);
  for (size_t i = 0; i < goals.size(); ++i) {
    if (component_[goal_cells[i]] != component_[start]) continue;
    out[i] = PathTo(goal_cells[i]);
    if (lengths) (*lengths)[i] = LengthOf(goal_cells[i]);
  }
  return out;
}

std::vector<double> PathPlanner::DistancesFrom(const Eigen::Vector2d& a,
                                               std::span<const Eigen::Vector2d> goals) const {
  const int32_t start = CellOf(a, "start");
  std::vector<int32_t> goal_cells(goals.size());
  for (size_t i = 0; i < goals.size(); ++i) goal_cells[i] = CellOf(goals[i], "goal");
  std::vector<int32_t> reachable;
  for (const int32_t g : goal_cells)
    if (component_[g] == component_[start]) reachable.push_back(g);
  std::sort(reachable.begin(), reachable.end());
  reachable.erase(std::unique(reachable.begin(), reachable.end()), reachable.end());
  Dijkstra(start, reachable);
  std::vector<double> out(goals.size(), kInf);
  for (size_t i = 0; i < goals.size(); ++i)
    if (component_[goal_cells[i]] == component_[start]) out[i] = LengthOf(goal_cells[i]);
  return out;
}

Eigen::MatrixXd PathPlanner::DistanceMatrix(std::span<const Eigen::Vector2d> points) const {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  for (const auto& p : points) CellOf(p, "matrix");  // validate all before any search
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  SearchStats total;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const std::vector<double> row = DistancesFrom(points[i], points.subspan(i + 1));
    total.expansions += stats_.expansions;
    total.pushes += stats_.pushes;
    for (Eigen::Index j = i + 1; j < n; ++j) m(i, j) = m(j, i) = row[j - i - 1];
  }
  stats_ = total;
  return m;
}

bool PathPlanner::Reachable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return component_[CellOf(a, "start")] == component_[CellOf(b, "goal")];
}

std::optional<Eigen::Vector2d> PathPlanner::NearestFree(
    const Eigen::Vector2d& p, double max_search_m,
    const std::optional<Eigen::Vector2d>& reachable_from) const {
  HSM_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()), DataError,
            "path planner: NearestFree: point (", p.x(), ", ", p.y(), ") is not finite");
  HSM_CHECK(std::isfinite(max_search_m) && max_search_m >= 0, DataError,
            "path planner: NearestFree: max_search_m must be a finite number of metres >= 0, got ",
            max_search_m);
  const int32_t label = reachable_from ? component_[CellOf(*reachable_from, "reachable_from")] : -1;
  if (const auto own = grid_.WorldToCell(p.x(), p.y())) {  // its own cell is the nearest centre
    const int32_t c = own->y() * width_ + own->x();
    if (state_[c] == CellState::kTraversable && (label < 0 || component_[c] == label))
      return CenterOf(c);
  }
  const Eigen::Vector2d g = grid_.WorldToGrid(p.x(), p.y());
  const double r = max_search_m / grid_.resolution(), r2 = r * r;
  const auto [y0, y1] = internal::CellSpan(g.y(), r, height_);
  const auto [x0, x1] = internal::CellSpan(g.x(), r, width_);
  double best_d2 = kInf;
  int32_t best = -1;
  for (int iy = y0; iy <= y1; ++iy) {
    const double cy = iy + 0.5 - g.y();
    for (int ix = x0; ix <= x1; ++ix) {
      const double cx = ix + 0.5 - g.x(), d2 = cx * cx + cy * cy;
      if (d2 > r2 || d2 >= best_d2) continue;  // scan order: the first of equals is the lowest
      const int32_t c = iy * width_ + ix;
      if (state_[c] != CellState::kTraversable || (label >= 0 && component_[c] != label)) continue;
      best_d2 = d2;
      best = c;
    }
  }
  if (best < 0) return std::nullopt;
  return CenterOf(best);
}

bool PathPlanner::Traversable(const Eigen::Vector2d& p) const {
  const auto cell = grid_.WorldToCell(p.x(), p.y());
  return cell && state_[cell->y() * width_ + cell->x()] == CellState::kTraversable;
}

CellState PathPlanner::StateOfCell(int ix, int iy) const {
  HSM_CHECK(grid_.InBounds(ix, iy), DataError, "path planner: cell (", ix, ", ", iy,
            ") is outside the grid (", width_, " x ", height_, " cells)");
  return state_[static_cast<size_t>(iy) * width_ + ix];
}

int PathPlanner::ComponentOfCell(int ix, int iy) const {
  StateOfCell(ix, iy);  // bounds check
  return component_[static_cast<size_t>(iy) * width_ + ix];
}

double PathLength(std::span<const Eigen::Vector2d> path) {
  double s = 0;
  for (size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

}  // namespace hsm::grid
