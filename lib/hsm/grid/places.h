#pragma once
// Places: the cells of a context map. Either grid cells (a square grid, usually coarser than the
// occupancy grid, e.g. 0.5 m) or named places (rooms of a timeline, regions, people staying
// locations with a pose). Both are addressed by one CellId, so one mapping engine serves a floor
// plan and a room-level timeline.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "hsm/geometry/pose.h"

namespace hsm::grid {

class OccupancyGrid;

using CellId = int;  // index in [0, PlaceSet::size())

struct Place {
  std::string name;
  std::optional<geometry::Pose2> pose;   // a people staying location's pose, if any
  std::vector<Eigen::Vector2d> polygon;  // a region's outline (metres), may be empty
};

class PlaceSet {
 public:
  enum class Kind { kNamed, kGrid };

  PlaceSet() = default;
  // Named places; names must be unique and non-empty (ConfigError otherwise).
  static PlaceSet Named(std::vector<Place> places);
  // Named places without geometry, e.g. the locations of a timeline.
  static PlaceSet Named(const std::vector<std::string>& names);
  // A square grid of `resolution_m` cells covering the occupancy grid's extent (axis-aligned in
  // the map frame, lower-left corner at the grid's origin position; yaw is not supported here and
  // gives ConfigError). `resolution_m` must be >= the occupancy grid's resolution.
  static PlaceSet Grid(const OccupancyGrid& occupancy, double resolution_m);
  // A square grid with explicit geometry (cell (0,0) has its lower-left corner at origin).
  static PlaceSet Grid(Eigen::Vector2d origin, double resolution_m, int width, int height);

  Kind kind() const { return kind_; }
  int size() const {
    return kind_ == Kind::kGrid ? width_ * height_ : static_cast<int>(places_.size());
  }
  // Named: the place's name. Grid: "ix,iy".
  std::string Name(CellId id) const;
  // Inverse of Name (grid mode also accepts "ix,iy"); nullopt when unknown.
  std::optional<CellId> Find(const std::string& name) const;
  const Place& place(CellId id) const { return places_.at(id); }  // named mode only

  // Grid mode geometry.
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  // The cell containing world point (x, y), or nullopt outside the grid.
  std::optional<CellId> CellAt(double x, double y) const;
  CellId CellOf(int ix, int iy) const { return iy * width_ + ix; }
  int Ix(CellId id) const { return id % width_; }
  int Iy(CellId id) const { return id / width_; }
  // Grid: the cell centre. Named: the pose position, else the polygon centroid, else nullopt.
  std::optional<Eigen::Vector2d> Center(CellId id) const;

 private:
  Kind kind_ = Kind::kNamed;
  std::vector<Place> places_;
  std::unordered_map<std::string, CellId> index_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace hsm::grid

namespace hsm::grid {
// Named places from YAML: `places: [{name: desk_A, pose: [x, y, theta]}, {name: kitchen,
// polygon: [[x, y], ...]}, {name: hall}]`. Unknown keys are ConfigErrors.
PlaceSet LoadPlaces(const std::string& yaml_path);
}  // namespace hsm::grid
