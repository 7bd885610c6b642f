// Skeleton files of every format (io/skeleton_reader.h): the first byte picks CAD-60, KARD,
// Florence, UTKinect or hsm's JSON Lines; the rest is the file.
#include "fuzz_util.h"
#include "hsm/io/skeleton_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  using F = hsm::io::SkeletonFormat;
  const F formats[] = {F::kCad60, F::kKard, F::kFlorence, F::kUtkinect, F::kHsm};
  const F format = formats[data[0] % 5];
  const std::string& path =
      hsm::fuzz::InputFile(data + 1, size - 1, format == F::kHsm ? ".jsonl" : ".txt");
  hsm::fuzz::Expect([&] {
    hsm::io::SkeletonReadStats stats;
    hsm::io::ReadSkeletonFile(path, format, {}, &stats);
  });
  return 0;
}
