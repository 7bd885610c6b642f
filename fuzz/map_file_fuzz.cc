// Map files (mapping/map_file.h), JSON or binary: every check from the header to the cells.
#include "fuzz_util.h"
#include "hsm/mapping/map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = hsm::fuzz::InputFile(data, size, ".maps");
  hsm::fuzz::Expect([&] { hsm::mapping::ReadMapFile(path); });
  return 0;
}
