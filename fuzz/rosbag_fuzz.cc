// ROS 1 bags (io/rosbag.h, through libhsm_rosbag.so and rosbag_storage) as an RGB-D sequence and
// as skeletons: the input is the bag, read with the seeds' topics (depth, colour and the depth's
// sibling camera info; the transforms of /tf). rosbag reads every message first in a watched
// child process, whose crash, loop or memory growth must come back as a clean error; hsm's part
// is the association, the camera info and the decoding of each frame's images, and the joints'
// grouping into skeleton frames (io/bag_skeletons.h).
#include "fuzz_util.h"
#include "hsm/core/limits.h"
#include "hsm/io/rgbd_sequence.h"
#include "hsm/io/skeleton_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The child may use 1.5 GB beyond the fuzzer's own memory.
  static const bool limited = [] {
    hsm::Limits l = hsm::CurrentLimits();
    l.max_memory_mb = hsm::ResidentMemoryMb() + 1500;
    hsm::SetLimits(l);
    return true;
  }();
  (void)limited;
  const std::string& path = hsm::fuzz::InputFile(data, size, ".bag");
  hsm::fuzz::Expect([&] {
    const hsm::io::RgbdSequence seq = hsm::io::OpenRgbdBag(
        path, {"/camera/depth/image_raw", "/camera/rgb/image_color", ""}, hsm::io::CameraConfig{});
    for (size_t i = 0; i < seq.frames.size(); ++i) hsm::io::LoadRgbdFrame(seq, i);
  });
  hsm::fuzz::Expect([&] {
    hsm::io::SkeletonReadStats stats;  // (its warnings kept, not logged)
    hsm::io::ReadSkeletonFile(path, hsm::io::SkeletonFormat::kRosbag, {}, &stats);
  });
  return 0;
}
