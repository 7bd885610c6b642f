// Triangle meshes (io/mesh.h, through libhsm_mesh.so and assimp): the first byte picks the
// format by the file's extension (OBJ, COLLADA; odd bytes a refused extension, .ply), the rest
// is the file. hsm's part
// is what it does with assimp's scene (units, node transforms, colours, texture look-up); assimp
// itself runs in a child process, whose crash, loop or memory growth must come back as a clean
// error.
#include "fuzz_util.h"
#include "hsm/core/limits.h"
#include "hsm/io/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  // assimp reads in a watched child process (io/mesh.h): here it may use 1.5 GB beyond the
  // fuzzer's own memory and 10 s, so that an input assimp loops or runs out of memory on is a
  // clean error found quickly rather than one that fills the machine.
  static const bool limited = [] {
    hsm::Limits l = hsm::CurrentLimits();
    l.max_memory_mb = hsm::ResidentMemoryMb() + 1500;
    l.max_mesh_seconds = 10;
    hsm::SetLimits(l);
    return true;
  }();
  (void)limited;
  static const char* const kExt[] = {".obj", ".dae", ".ply"};
  const char* ext = kExt[data[0] % 3];
  static std::string paths[3];
  std::string& path = paths[data[0] % 3];
  if (path.empty()) path = hsm::fuzz::ScratchPath(ext);
  hsm::fuzz::WriteBytes(path, data + 1, size - 1);
  hsm::fuzz::Expect([&] {
    const hsm::io::Mesh m = hsm::io::ReadMesh(path);
    (void)m.Min();
  });
  return 0;
}
