#pragma once
// Pictures of context maps.
#include <array>
#include <cstdint>
#include <string>

#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"
#include "hsm/mapping/context_mapper.h"

namespace hsm::eval {

// Colour (RGB) of context i: a fixed palette, cycling beyond its length.
std::array<uint8_t, 3> ContextColour(int i);

// Renders a grid-mode context map at time t on its occupancy grid, as PNG (written atomically):
// occupied cells black, unknown space dark grey; map cells with information get the colour of
// their most likely context, paler the higher their entropy; free cells with no information are
// light grey. A legend names the colours.
void RenderGridMap(const mapping::ContextMapper& mapper, const grid::PlaceSet& places,
                   const grid::OccupancyGrid& occupancy, double t, const std::string& png_path);

}  // namespace hsm::eval
