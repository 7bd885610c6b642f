// Binary documents (core/binary_json.h: maps.hsmb): header, checksum, inflate, CBOR.
#include "fuzz_util.h"
#include "hsm/core/binary_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hsm::fuzz::Expect([&] {
    hsm::DecodeBinaryJson(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  });
  return 0;
}
