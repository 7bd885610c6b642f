// Tables a user hands to the skeleton commands: a skeleton feature table (features.csv,
// perception/feature_table.h) and a labels CSV with CAD-60's activityLabel.txt
// (io::LoadSkeletonDataset over a folder of one KARD-named recording), the input's three
// NUL-separated parts.
#include "fuzz_util.h"
#include "hsm/io/skeleton_reader.h"
#include "hsm/perception/feature_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 3);
  const std::string& dir =
      hsm::fuzz::InputDir(parts, {"features.csv", "labels.csv", "activityLabel.txt"});
  hsm::fuzz::Expect([&] { hsm::perception::ReadFeatureTable(dir + "/features.csv"); });
  // A recording for the labels to name (15 joints, one frame).
  static const bool written = [&] {
    std::string frame;
    for (int j = 0; j < 15; ++j) frame += "0 " + std::to_string(100 * j) + " 2500\n";
    hsm::fuzz::WriteBytes(dir + "/a01_s01_e01_realworld.txt", frame.data(), frame.size());
    return true;
  }();
  (void)written;
  hsm::fuzz::Expect([&] {
    hsm::io::LoadSkeletonDataset(dir, hsm::io::SkeletonFormat::kKard, dir + "/labels.csv", {});
  });
  hsm::fuzz::Expect(
      [&] { hsm::io::LoadSkeletonDataset(dir, hsm::io::SkeletonFormat::kCad60, "", {}); });
  return 0;
}
