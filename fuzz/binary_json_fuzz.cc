// Binary documents (core/binary_json.h: maps.hsmb): header, checksum, inflate, CBOR; a document
// that decodes is encoded again (the streamed writer: CBOR counted, then deflated in pieces) and
// that encoding must decode.
#include "fuzz_util.h"
#include "hsm/core/binary_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hsm::fuzz::Expect([&] {
    const hsm::Json j =
        hsm::DecodeBinaryJson(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    const std::string again = hsm::EncodeBinaryJson(j);
    (void)hsm::DecodeBinaryJson(again, "fuzz (encoded again)");
  });
  return 0;
}
