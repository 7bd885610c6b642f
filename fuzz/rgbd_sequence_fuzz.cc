// TUM RGB-D sequence folders (io/rgbd_sequence.h): rgb.txt, depth.txt and camera.yaml, the
// input's three NUL-separated parts; then the first frame's images, which the lists name and
// the folder does not hold (a clean error).
#include "fuzz_util.h"
#include "hsm/io/rgbd_sequence.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = hsm::fuzz::Parts(data, size, 3);
  const std::string& dir = hsm::fuzz::InputDir(parts, {"rgb.txt", "depth.txt", "camera.yaml"});
  hsm::fuzz::Expect([&] {
    const hsm::io::CameraConfig camera = hsm::io::CameraConfigOfSequence(dir);
    const hsm::io::RgbdSequence seq = hsm::io::OpenRgbdSequence(dir, camera);
    hsm::io::LoadRgbdFrame(seq, 0);
  });
  return 0;
}
