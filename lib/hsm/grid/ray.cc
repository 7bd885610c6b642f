#include "hsm/grid/ray.h"

#include <algorithm>
#include <cmath>

namespace hsm::grid {
namespace internal {

bool LineOfSightGrid(const OccupancyGrid& grid, const Eigen::Vector2d& ga,
                     const Eigen::Vector2d& gb, bool unknown_blocks) {
  const double w = grid.width(), h = grid.height();
  // The grid is convex: both ends inside means every traversed cell is inside (the visitor
  // still checks, for rounding at the far edges). Also rejects NaN.
  if (!(ga.x() >= 0 && ga.y() >= 0 && ga.x() < w && ga.y() < h)) return false;
  if (!(gb.x() >= 0 && gb.y() >= 0 && gb.x() < w && gb.y() < h)) return false;
  return TraverseGridCoords(ga, gb, [&](int ix, int iy) {
    if (!grid.InBounds(ix, iy)) return false;
    const int8_t v = grid.AtUnchecked(ix, iy);
    if (v == OccupancyGrid::kOccupied) return false;
    return !(unknown_blocks && v != OccupancyGrid::kFree);
  });
}

void CheckCircle(const Eigen::Vector2d& center, double radius_m, const char* what) {
  HSM_CHECK(std::isfinite(center.x()) && std::isfinite(center.y()), DataError, what, ": centre (",
            center.x(), ", ", center.y(), ") is not finite");
  HSM_CHECK(std::isfinite(radius_m) && radius_m >= 0, DataError, what,
            ": radius must be a finite number of metres >= 0, got ", radius_m);
}

std::pair<int, int> CellSpan(double x, double r, int n) {
  // Cell c's centre is c + 0.5; |c + 0.5 - x| <= r  <=>  x - r - 0.5 <= c <= x + r - 0.5.
  const double lo = std::max(0.0, std::ceil(x - r - 0.5));
  const double hi = std::min(n - 1.0, std::floor(x + r - 0.5));
  if (!(lo <= hi)) return {0, -1};
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

}  // namespace internal

std::vector<Eigen::Vector2i> TraversedCells(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2i> out;
  TraverseGridCoords(grid.WorldToGrid(a.x(), a.y()), grid.WorldToGrid(b.x(), b.y()),
                     [&](int ix, int iy) {
                       out.emplace_back(ix, iy);
                       return true;
                     });
  return out;
}

bool LineOfSight(const OccupancyGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 bool unknown_blocks) {
  HSM_CHECK(a.allFinite() && b.allFinite(), DataError, "line of sight: point (", a.x(), ", ", a.y(),
            ") or (", b.x(), ", ", b.y(), ") is not finite");
  return internal::LineOfSightGrid(grid, grid.WorldToGrid(a.x(), a.y()),
                                   grid.WorldToGrid(b.x(), b.y()), unknown_blocks);
}

bool LineOfSightToObject(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b, double support_m, bool unknown_blocks) {
  HSM_CHECK(a.allFinite() && b.allFinite(), DataError, "line of sight: point (", a.x(), ", ", a.y(),
            ") or (", b.x(), ", ", b.y(), ") is not finite");
  HSM_CHECK(std::isfinite(support_m) && support_m >= 0, DataError,
            "line of sight: the support distance must be >= 0 metres, got ", support_m);
  const Eigen::Vector2d ga = grid.WorldToGrid(a.x(), a.y()), gb = grid.WorldToGrid(b.x(), b.y());
  const double w = grid.width(), h = grid.height();
  if (!(ga.x() >= 0 && ga.y() >= 0 && ga.x() < w && ga.y() < h)) return false;
  if (!(gb.x() >= 0 && gb.y() >= 0 && gb.x() < w && gb.y() < h)) return false;
  const double support_cells = support_m / grid.resolution();
  bool under = true;  // still in the run of blocking cells under the object
  return TraverseGridCoords(gb, ga, [&](int ix, int iy) {
    if (!grid.InBounds(ix, iy)) return false;
    const int8_t v = grid.AtUnchecked(ix, iy);
    const bool blocks =
        v == OccupancyGrid::kOccupied || (unknown_blocks && v != OccupancyGrid::kFree);
    if (!blocks) {
      under = false;
      return true;
    }
    return under && (Eigen::Vector2d(ix + 0.5, iy + 0.5) - gb).norm() <= support_cells;
  });
}

std::vector<Eigen::Vector2i> NearbyCells(const OccupancyGrid& grid, const Eigen::Vector2d& center,
                                         double radius_m, bool unknown_blocks) {
  std::vector<Eigen::Vector2i> out;
  ForEachNearbyCell(
      grid, center, radius_m, [&](int ix, int iy) { out.emplace_back(ix, iy); }, unknown_blocks);
  return out;
}

std::vector<CellId> NearbyPlaces(const OccupancyGrid& grid, const PlaceSet& places,
                                 const Eigen::Vector2d& center, double radius_m,
                                 bool unknown_blocks) {
  std::vector<CellId> out;
  ForEachNearbyPlace(
      grid, places, center, radius_m, [&](CellId id) { out.push_back(id); }, unknown_blocks);
  return out;
}

std::vector<CellId> VisibleCells(const OccupancyGrid& grid, const PlaceSet& places,
                                 const geometry::Pose2& camera, double fov_rad, double range_m,
                                 bool unknown_blocks) {
  HSM_CHECK(std::isfinite(camera.x) && std::isfinite(camera.y) && std::isfinite(camera.theta),
            DataError, "visible cells: camera pose (", camera.x, ", ", camera.y, ", ", camera.theta,
            ") is not finite");
  HSM_CHECK(std::isfinite(fov_rad) && fov_rad >= 0, ConfigError,
            "visible cells: fov_rad must be a finite angle >= 0 (radians), got ", fov_rad);
  HSM_CHECK(std::isfinite(range_m) && range_m >= 0, ConfigError,
            "visible cells: range_m must be a finite distance >= 0 (metres), got ", range_m);
  std::vector<CellId> out;
  const Eigen::Vector2d cam = camera.position();
  if (!grid.WorldToCell(cam.x(), cam.y())) return out;  // outside the grid: sees nothing
  const Eigen::Vector2d g = grid.WorldToGrid(cam.x(), cam.y());
  const double half = fov_rad / 2;
  const bool all_around = half >= M_PI;
  const double cos_half = std::cos(std::min(half, M_PI));
  const Eigen::Vector2d heading(std::cos(camera.theta), std::sin(camera.theta));
  const double r2 = range_m * range_m;
  auto consider = [&](CellId id, const Eigen::Vector2d& c) {
    const Eigen::Vector2d v = c - cam;
    const double d2 = v.squaredNorm();
    if (d2 > r2) return;
    if (!all_around && d2 > 0) {
      // angle(v, heading) <= half  <=>  cos(angle) >= cos(half), for half in [0, pi].
      const double d = std::sqrt(d2);
      if (v.dot(heading) < d * cos_half - 1e-12 * d) return;
    }
    if (internal::LineOfSightGrid(grid, g, grid.WorldToGrid(c.x(), c.y()), unknown_blocks)) {
      out.push_back(id);
    }
  };
  internal::ForEachPlaceCandidate(places, cam, range_m, consider);
  return out;
}

}  // namespace hsm::grid
