// PNG images (core/png.h through io/image.h): RGB-D frames and map images, decoded as colour and
// as the depth/grey images they are read as; then the same bytes as a map image (map.png) of a
// ROS map YAML, the input's first NUL-separated part being the YAML.
#include "fuzz_util.h"
#include "hsm/grid/occupancy_grid.h"
#include "hsm/io/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  hsm::fuzz::Expect([&] { hsm::io::DecodePngBytes(bytes, "fuzz.png"); });
  const auto parts = hsm::fuzz::Parts(data, size, 2);
  const std::string& dir = hsm::fuzz::InputDir(parts, {"map.yaml", "map.png"});
  hsm::fuzz::Expect([&] { hsm::grid::LoadOccupancyGrid(dir + "/map.yaml"); });
  return 0;
}
