#pragma once
// Grid traversal (Amanatides & Woo 1987), line of sight, the nearby region NR(x, y, R) of thesis
// eq. 2.1 and the place cells a camera sees.
//
// Conventions shared by every function here:
//  * A segment traverses every cell whose interior it crosses. Where it passes exactly through a
//    cell corner (within 1e-9 of the segment length), it traverses all the cells sharing that
//    corner, so the result is symmetric in a and b and no ray slips between two diagonal cells.
//  * Line of sight fails when a traversed cell is occupied, is outside the grid, or (when
//    `unknown_blocks`) is unknown. The cells at both ends count: a point in an occupied cell
//    sees nothing and is seen by nothing.
//  * Points are map-frame metres; non-finite points or parameters throw DataError.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "hsm/core/error.h"
#include "hsm/geometry/pose.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"

namespace hsm::grid {

// Calls visit(ix, iy) for every cell the segment from grid coordinates ga to gb traverses (in
// cells, see OccupancyGrid::WorldToGrid), in order from ga's cell to gb's cell; at a corner
// crossing, the two side cells come before the diagonal one. Cells outside any bounds are
// visited too. visit returns false to stop; the function returns false when it was stopped.
// Throws DataError when a coordinate is not finite or beyond +-2^30 cells.
template <typename Visit>
bool TraverseGridCoords(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb, Visit&& visit);

// The cells the segment from map point a to map point b traverses (a convenience for tests and
// tools; the hot paths use TraverseGridCoords without allocating).
std::vector<Eigen::Vector2i> TraversedCells(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b);

// True when no cell traversed from a to b is occupied, outside the grid, or (if unknown_blocks)
// unknown.
bool LineOfSight(const OccupancyGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 bool unknown_blocks = false);

// Line of sight from a viewer at a to an object at b that stands on or in furniture the grid
// marks as an obstacle (a monitor on a desk, a book on a shelf): the cells from b towards a are
// walked, the run of blocking cells that starts at b's own cell is skipped while it lies within
// support_m of b (the furniture under the object), and every later cell must be free as for
// LineOfSight. support_m = 0 is LineOfSight itself.
bool LineOfSightToObject(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b, double support_m, bool unknown_blocks = false);

// NR(x, y, R) over occupancy cells (thesis eq. 2.1): calls visit(ix, iy) for every cell whose
// centre lies within radius_m (Euclidean, <=) of `center` and has line of sight to it. Cells come
// row by row, bottom first. Work is bounded by the circle's bounding box; nothing is allocated.
template <typename Visit>
void ForEachNearbyCell(const OccupancyGrid& grid, const Eigen::Vector2d& center, double radius_m,
                       Visit&& visit, bool unknown_blocks = false);
std::vector<Eigen::Vector2i> NearbyCells(const OccupancyGrid& grid, const Eigen::Vector2d& center,
                                         double radius_m, bool unknown_blocks = false);

// NR(x, y, R) over places: calls visit(id) for every place whose centre (grid mode: the coarse
// cell centre; named mode: PlaceSet::Center, places without geometry never count) lies within
// radius_m of `center` and has line of sight to it in the occupancy grid. Grid mode enumerates
// the circle's bounding box of coarse cells, in increasing CellId order; named mode checks
// every place, in CellId order.
template <typename Visit>
void ForEachNearbyPlace(const OccupancyGrid& grid, const PlaceSet& places,
                        const Eigen::Vector2d& center, double radius_m, Visit&& visit,
                        bool unknown_blocks = false);
std::vector<CellId> NearbyPlaces(const OccupancyGrid& grid, const PlaceSet& places,
                                 const Eigen::Vector2d& center, double radius_m,
                                 bool unknown_blocks = false);

// The places a camera at `camera` sees: centre (as in ForEachNearbyPlace) within range_m of
// the camera position, within +-fov_rad / 2 of its heading (inclusive; fov_rad >= 2 pi means
// all around; a centre exactly at the camera position counts as in view) and with line of
// sight. Sorted by CellId. Throws DataError on a non-finite pose and ConfigError when fov_rad
// or range_m is negative or not finite.
std::vector<CellId> VisibleCells(const OccupancyGrid& grid, const PlaceSet& places,
                                 const geometry::Pose2& camera, double fov_rad, double range_m,
                                 bool unknown_blocks = false);

// ---------------------------------------------------------------------------------------------
// Implementation.

namespace internal {

// Line of sight between grid coordinates; both ends must be finite.
bool LineOfSightGrid(const OccupancyGrid& grid, const Eigen::Vector2d& ga,
                     const Eigen::Vector2d& gb, bool unknown_blocks);
// Throws DataError when the radius is negative or not finite, or the centre is not finite.
void CheckCircle(const Eigen::Vector2d& center, double radius_m, const char* what);
// The inclusive range [lo, hi] of cell indices whose centre c + 0.5 can be within r of x,
// clipped to [0, n); lo > hi when empty.
std::pair<int, int> CellSpan(double x, double r, int n);

// Calls consider(id, centre) for every place that may lie within radius_m of `center`: the
// coarse cells of the circle's bounding box (grid mode) or every place with a centre (named).
template <typename Consider>
void ForEachPlaceCandidate(const PlaceSet& places, const Eigen::Vector2d& center, double radius_m,
                           Consider&& consider);

}  // namespace internal

template <typename Visit>
bool TraverseGridCoords(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb, Visit&& visit) {
  constexpr double kLimit = 1073741824.0;  // 2^30 cells
  HSM_CHECK(std::abs(ga.x()) < kLimit && std::abs(ga.y()) < kLimit && std::abs(gb.x()) < kLimit &&
                std::abs(gb.y()) < kLimit,
            DataError, "grid traversal: segment (", ga.x(), ", ", ga.y(), ") to (", gb.x(), ", ",
            gb.y(), ") (in cells) is not finite or too far from the grid");
  int ix = static_cast<int>(std::floor(ga.x())), iy = static_cast<int>(std::floor(ga.y()));
  const int ex = static_cast<int>(std::floor(gb.x())), ey = static_cast<int>(std::floor(gb.y()));
  if (!visit(ix, iy)) return false;
  const double dx = gb.x() - ga.x(), dy = gb.y() - ga.y();
  const int sx = ex > ix ? 1 : -1, sy = ey > iy ? 1 : -1;
  int rx = std::abs(ex - ix), ry = std::abs(ey - iy);  // steps left along each axis
  // t in [0, 1] along the segment where it crosses the next vertical / horizontal cell border.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = rx > 0 ? 1.0 / std::abs(dx) : kInf;
  const double delta_y = ry > 0 ? 1.0 / std::abs(dy) : kInf;
  double tx = rx > 0 ? (sx > 0 ? ix + 1 - ga.x() : ga.x() - ix) * delta_x : kInf;
  double ty = ry > 0 ? (sy > 0 ? iy + 1 - ga.y() : ga.y() - iy) * delta_y : kInf;
  constexpr double kTie = 1e-9;
  while (rx > 0 || ry > 0) {
    if (ry == 0 || (rx > 0 && tx < ty - kTie)) {
      ix += sx;
      --rx;
      tx += delta_x;
    } else if (rx == 0 || ty < tx - kTie) {
      iy += sy;
      --ry;
      ty += delta_y;
    } else {  // through a corner: both side cells, then the diagonal one
      if (!visit(ix + sx, iy) || !visit(ix, iy + sy)) return false;
      ix += sx;
      iy += sy;
      --rx;
      --ry;
      tx += delta_x;
      ty += delta_y;
    }
    if (!visit(ix, iy)) return false;
  }
  return true;
}

template <typename Visit>
void ForEachNearbyCell(const OccupancyGrid& grid, const Eigen::Vector2d& center, double radius_m,
                       Visit&& visit, bool unknown_blocks) {
  internal::CheckCircle(center, radius_m, "nearby region");
  const Eigen::Vector2d g = grid.WorldToGrid(center.x(), center.y());
  if (!grid.WorldToCell(center.x(), center.y())) return;  // outside: sees nothing
  const double r = radius_m / grid.resolution(), r2 = r * r;
  const auto [y0, y1] = internal::CellSpan(g.y(), r, grid.height());
  const auto [x0, x1] = internal::CellSpan(g.x(), r, grid.width());
  for (int iy = y0; iy <= y1; ++iy) {
    const double cy = iy + 0.5 - g.y();
    for (int ix = x0; ix <= x1; ++ix) {
      const double cx = ix + 0.5 - g.x();
      if (cx * cx + cy * cy > r2) continue;
      if (internal::LineOfSightGrid(grid, g, Eigen::Vector2d(ix + 0.5, iy + 0.5), unknown_blocks)) {
        visit(ix, iy);
      }
    }
  }
}

template <typename Visit>
void ForEachNearbyPlace(const OccupancyGrid& grid, const PlaceSet& places,
                        const Eigen::Vector2d& center, double radius_m, Visit&& visit,
                        bool unknown_blocks) {
  internal::CheckCircle(center, radius_m, "nearby region");
  if (!grid.WorldToCell(center.x(), center.y())) return;  // outside: sees nothing
  const Eigen::Vector2d g = grid.WorldToGrid(center.x(), center.y());
  const double r2 = radius_m * radius_m;
  auto consider = [&](CellId id, const Eigen::Vector2d& c) {
    if ((c - center).squaredNorm() > r2) return;
    const Eigen::Vector2d gc = grid.WorldToGrid(c.x(), c.y());
    if (internal::LineOfSightGrid(grid, g, gc, unknown_blocks)) visit(id);
  };
  internal::ForEachPlaceCandidate(places, center, radius_m, consider);
}

namespace internal {

template <typename Consider>
void ForEachPlaceCandidate(const PlaceSet& places, const Eigen::Vector2d& center, double radius_m,
                           Consider&& consider) {
  if (places.kind() == PlaceSet::Kind::kGrid) {
    const double res = places.resolution();
    const Eigen::Vector2d local = (center - places.origin()) / res;
    const double r = radius_m / res;
    const auto [y0, y1] = CellSpan(local.y(), r, places.height());
    const auto [x0, x1] = CellSpan(local.x(), r, places.width());
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        consider(places.CellOf(ix, iy),
                 places.origin() + res * Eigen::Vector2d(ix + 0.5, iy + 0.5));
      }
    }
  } else {
    for (CellId id = 0; id < places.size(); ++id) {
      if (const auto c = places.Center(id)) consider(id, *c);
    }
  }
}

}  // namespace internal

}  // namespace hsm::grid
