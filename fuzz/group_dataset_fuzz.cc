// Conversational-group sequences (io/group_dataset.h): features.txt, groundtruth.txt and
// settings.json, the input's three NUL-separated parts, read in centimetres as the shipped sets.
#include "fuzz_util.h"
#include "hsm/io/group_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 3);
  const std::string& dir =
      hsm::fuzz::InputDir(parts, {"features.txt", "groundtruth.txt", "settings.json"});
  hsm::io::GroupReadOptions options;
  options.unit_m = 0.01;
  hsm::fuzz::Expect([&] { hsm::io::ReadGroupSequence(dir, options); });
  return 0;
}
