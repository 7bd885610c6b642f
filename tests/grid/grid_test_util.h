#pragma once
// Grids the grid tests draw (in hsm::testing, beside common/test_util.h).
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/grid/occupancy_grid.h"

namespace hsm::testing {
using grid::OccupancyGrid;
}  // namespace hsm::testing

namespace hsm::testing {

// A w x h grid of free cells.
inline OccupancyGrid FreeGrid(int w, int h, double res, geometry::Pose2 origin = {}) {
  return OccupancyGrid(w, h, res, origin, std::vector<int8_t>(w * h, 0));
}

// A grid from rows written top row first (as drawn), '#' occupied, '.' free, '?' unknown.
inline OccupancyGrid Draw(const std::vector<std::string>& rows_top_first, double res = 1.0,
                          geometry::Pose2 origin = {}) {
  const int h = static_cast<int>(rows_top_first.size());
  const int w = static_cast<int>(rows_top_first[0].size());
  std::vector<int8_t> cells(w * h);
  for (int iy = 0; iy < h; ++iy) {
    const std::string& row = rows_top_first[h - 1 - iy];
    for (int ix = 0; ix < w; ++ix)
      cells[iy * w + ix] = row[ix] == '#' ? 100 : row[ix] == '?' ? -1 : 0;
  }
  return OccupancyGrid(w, h, res, origin, cells);
}

}  // namespace hsm::testing
