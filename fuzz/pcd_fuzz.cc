// PCD files (io/pcd.h): ascii, binary and binary_compressed, organised or not; then re-gridding
// when the points are a list.
#include "fuzz_util.h"
#include "hsm/io/pcd.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hsm::fuzz::Expect([&] {
    const hsm::io::PointCloud c =
        hsm::io::ParsePcd(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
    if (!c.organised() && c.size() > 0 && c.size() < 100000) hsm::io::FitLattice(c);
  });
  return 0;
}
