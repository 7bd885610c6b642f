// Triangle meshes (io/mesh.h, through libhsm_mesh.so and assimp): the first byte picks the
// format by the file's extension (OBJ, COLLADA; odd bytes a refused extension, .ply), the rest
// is the file. hsm's part
// is what it does with assimp's scene (units, node transforms, colours, texture look-up); a
// crash inside assimp is a finding too, as hsm would crash with it.
#include "fuzz_util.h"
#include "hsm/io/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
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
