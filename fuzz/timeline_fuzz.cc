// ECAI-2016 timeline folders (io/timeline.h): activity.names, location.names, activity.min,
// location.min and confusion.matrix, the input's five NUL-separated parts; then the label
// mapping reader on the same labels with a sixth part as its YAML.
#include "fuzz_util.h"
#include "hsm/io/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 6);
  const std::string& dir =
      hsm::fuzz::InputDir(parts, {"activity.names", "location.names", "activity.min",
                                  "location.min", "confusion.matrix", "mapping.yaml"});
  hsm::fuzz::Expect([&] {
    const hsm::io::Timeline tl = hsm::io::LoadTimeline(dir);
    const int k = static_cast<int>(tl.activity_names.size());
    hsm::fuzz::Expect([&] { hsm::io::LoadMatrix(dir + "/confusion.matrix", k); });
    hsm::io::LoadLabelMapping(dir + "/mapping.yaml", tl.activity_names, size % 2 == 0);
  });
  return 0;
}
