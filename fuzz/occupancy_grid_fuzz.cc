// Occupancy maps (grid/occupancy_grid.h): a ROS map YAML and its image (map.pgm), the input's
// two NUL-separated parts; then a places YAML (grid/places.h), the third part.
#include "fuzz_util.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 3);
  const std::string& dir = hsm::fuzz::InputDir(parts, {"map.yaml", "map.pgm", "places.yaml"});
  hsm::fuzz::Expect([&] { hsm::grid::LoadOccupancyGrid(dir + "/map.yaml"); });
  hsm::fuzz::Expect([&] { hsm::grid::LoadPlaces(dir + "/places.yaml"); });
  return 0;
}
