#pragma once
// Occupancy grids in the ROS map_server format: a YAML file naming an image (PGM or PNG) and its
// geometry. Cells are stored as ROS nav_msgs/OccupancyGrid stores them: row-major, row 0 = the
// BOTTOM image row, values 100 (occupied), 0 (free), -1 (unknown); the scale and raw modes also
// give values 1..99 / 0..100, which count as neither occupied nor free (see IsUnknown).
//
// Frames: the grid frame has its origin at the lower-left corner of cell (0, 0), x along the
// rows (ix), y along the columns (iy), in metres. map_from_grid is the YAML origin
// [x, y, yaw] (metres, radians): p_map = origin.xy + R(yaw) * p_grid.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsm/geometry/pose.h"

namespace hsm::grid {

// map_server's interpretation of pixel values (the YAML key `mode`).
enum class MapMode {
  kTrinary,  // occupied 100 / free 0 / unknown -1 (default)
  kScale,    // like trinary, but values between the thresholds become 1..99
  kRaw,      // the pixel value itself (0..100; anything else is unknown, -1)
};

// The YAML keys of a map_server map, after parsing.
struct MapMetadata {
  std::string yaml_path;   // the YAML file ("" for grids built in code)
  std::string image_path;  // the image, resolved against the YAML's folder
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

class OccupancyGrid {
 public:
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kUnknown = -1;

  OccupancyGrid() = default;
  // A grid built in code (tests, simulations). `cells` is row-major with row 0 at the bottom
  // (ROS order), width * height values in -1..100. Throws ConfigError on a bad geometry and
  // DataError on a bad cell vector.
  OccupancyGrid(int width, int height, double resolution_m, const geometry::Pose2& map_from_grid,
                std::vector<int8_t> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }  // metres per cell
  // Pose of the grid's lower-left corner in the map frame (YAML `origin`).
  const geometry::Pose2& origin() const { return origin_; }
  const MapMetadata& metadata() const { return metadata_; }
  // The cells, row-major, row 0 = bottom.
  const std::vector<int8_t>& data() const { return cells_; }

  bool InBounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  // Cell value (100 / 0 / -1, or 1..99 in scale and raw modes); throws DataError out of bounds.
  int8_t At(int ix, int iy) const;
  // Unchecked access for inner loops; (ix, iy) must be InBounds.
  int8_t AtUnchecked(int ix, int iy) const { return cells_[static_cast<size_t>(iy) * width_ + ix]; }
  // Out-of-bounds cells are neither occupied, free nor unknown (all three return false).
  bool IsOccupied(int ix, int iy) const {
    return InBounds(ix, iy) && AtUnchecked(ix, iy) == kOccupied;
  }
  bool IsFree(int ix, int iy) const { return InBounds(ix, iy) && AtUnchecked(ix, iy) == kFree; }
  // -1, and the intermediate values 1..99 of the scale and raw modes.
  bool IsUnknown(int ix, int iy) const {
    return InBounds(ix, iy) && AtUnchecked(ix, iy) != kOccupied && AtUnchecked(ix, iy) != kFree;
  }

  // The cell containing map point (x, y) (metres), or nullopt outside the grid (or non-finite).
  std::optional<Eigen::Vector2i> WorldToCell(double x, double y) const;
  // The centre of cell (ix, iy) in the map frame (metres); any integers, not only in bounds.
  Eigen::Vector2d CellToWorld(int ix, int iy) const;
  // Continuous grid coordinates, in cells, of map point (x, y): cell (ix, iy) covers
  // [ix, ix + 1) x [iy, iy + 1). grid_from_map, scaled by 1 / resolution.
  Eigen::Vector2d WorldToGrid(double x, double y) const;
  // Inverse of WorldToGrid.
  Eigen::Vector2d GridToWorld(double gx, double gy) const;

 private:
  friend OccupancyGrid LoadOccupancyGrid(const std::string& yaml_path);
  void SetGeometry(int width, int height, double resolution_m, const geometry::Pose2& origin);

  int width_ = 0, height_ = 0;
  double resolution_ = 1.0;
  geometry::Pose2 origin_;
  double cos_yaw_ = 1.0, sin_yaw_ = 0.0;
  std::vector<int8_t> cells_;
  MapMetadata metadata_;
};

// Loads a map_server YAML file. Keys: image (required; relative to the YAML's folder unless
// absolute), resolution (required, metres per cell), origin [x, y, yaw] (default [0, 0, 0]),
// negate (0/1 or false/true, default 0), occupied_thresh (default 0.65), free_thresh (default
// 0.196), mode (trinary | scale | raw, default trinary). Any other key is a ConfigError.
//
// Pixel rule (map_server): v = the grey value, or the mean of the colour channels, scaled to
// 0..255; p = (255 - v) / 255, or v / 255 when negated, in double; p > occupied_thresh gives 100,
// p < free_thresh gives 0, anything else -1 (trinary) or 1 + 98 * (p - free) / (occ - free)
// truncated (scale). Raw mode stores round(v) (255 - v when negated) when it is in 0..100, else -1.
// Alpha: ignored in trinary and raw modes; in scale mode a fully transparent pixel is unknown,
// as in map_server (which, unlike us, also averages alpha into the colour in trinary mode).
//
// Images: PGM (P5 binary and P2 ASCII, any maxval 1..65535) is parsed here, strictly: a header
// or raster that disagrees with itself (too few or too many samples, a sample above maxval, a bad
// maxval) is a DataError naming the file. Any other format (PNG, ...) is read by OpenCV with
// IMREAD_UNCHANGED (8 or 16 bit, 1 to 4 channels).
//
// Throws ConfigError (bad YAML, missing or unknown key, bad value), IoError (image missing or
// unreadable) or DataError (malformed image), each message naming the file.
OccupancyGrid LoadOccupancyGrid(const std::string& yaml_path);

}  // namespace hsm::grid

namespace hsm::grid {
// Writes a grid as ROS map_server YAML + binary PGM beside it (<stem>.pgm; 0 occupied, 254
// free, 205 unknown, the map_saver palette; trinary thresholds 0.65 / 0.196). Atomic writes.
void SaveOccupancyGrid(const OccupancyGrid& grid, const std::string& yaml_path);
}  // namespace hsm::grid
