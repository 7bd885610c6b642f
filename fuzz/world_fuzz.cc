// World files of hsm simulate / hsm plan (sim/world.h): world.yaml, the occupancy map's
// office.yaml and its office.pgm, the input's three NUL-separated parts.
#include "fuzz_util.h"
#include "hsm/sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 3);
  const std::string& dir = hsm::fuzz::InputDir(parts, {"world.yaml", "office.yaml", "office.pgm"});
  hsm::fuzz::Expect([&] { hsm::sim::LoadWorld(dir + "/world.yaml"); });
  return 0;
}
