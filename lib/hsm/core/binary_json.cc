#include "hsm/core/binary_json.h"

#include <zlib.h>

#include <cstdint>
#include <limits>

#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm {
namespace {

constexpr char kMagic[8] = {'\x89', 'H', 'S', 'M', '\r', '\n', '\x1a', '\n'};
constexpr size_t kHeader = 32;

void PutLe(uint64_t v, int bytes, std::string* out) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

uint64_t GetLe(std::string_view b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    v |= static_cast<uint64_t>(static_cast<unsigned char>(b[at + i])) << (8 * i);
  }
  return v;
}

uint32_t Crc32(std::string_view b) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed it in pieces.
  for (size_t at = 0; at < b.size();) {
    const uInt n = static_cast<uInt>(std::min<size_t>(b.size() - at, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(b.data() + at), n);
    at += n;
  }
  return static_cast<uint32_t>(crc);
}

}  // namespace

bool IsBinaryJson(std::string_view bytes) {
  return bytes.size() >= sizeof kMagic &&
         bytes.substr(0, sizeof kMagic) == std::string_view(kMagic, sizeof kMagic);
}

std::string EncodeBinaryJson(const Json& j) {
  const std::vector<uint8_t> cbor = Json::to_cbor(j);
  uLongf size = compressBound(static_cast<uLong>(cbor.size()));
  std::string payload(size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(payload.data()), &size, cbor.data(),
                           static_cast<uLong>(cbor.size()), Z_BEST_SPEED);
  HSM_CHECK(rc == Z_OK, IoError, "binary JSON: deflate failed (zlib error ", rc, ")");
  payload.resize(size);
  std::string out(kMagic, sizeof kMagic);
  PutLe(kBinaryJsonVersion, 4, &out);
  PutLe(Crc32(payload), 4, &out);
  PutLe(cbor.size(), 8, &out);
  PutLe(payload.size(), 8, &out);
  out += payload;
  return out;
}

Json DecodeBinaryJson(std::string_view b, const std::string& name) {
  HSM_CHECK(IsBinaryJson(b), DataError, name, ": not a binary hsm document (no magic)");
  HSM_CHECK(b.size() >= kHeader, DataError, name, ": cut short: ", b.size(),
            " bytes, the header alone is ", kHeader);
  const uint64_t version = GetLe(b, 8, 4);
  HSM_CHECK(version >= 1 && version <= kBinaryJsonVersion, DataError, name,
            ": binary container version ", version, " is not supported (this hsm reads up to ",
            kBinaryJsonVersion, ")");
  const uint64_t crc = GetLe(b, 12, 4), raw = GetLe(b, 16, 8), size = GetLe(b, 24, 8);
  HSM_CHECK(size == b.size() - kHeader, DataError, name, ": cut short or padded: the header gives ",
            size, " payload bytes, the file has ", b.size() - kHeader);
  const std::string_view payload = b.substr(kHeader);
  HSM_CHECK(Crc32(payload) == crc, DataError, name, ": checksum mismatch (the file is corrupt)");
  // Deflate shrinks by at most 1032:1, so a larger decoded size is a damaged header (and must not
  // be allocated).
  HSM_CHECK(raw <= std::numeric_limits<uLong>::max() && raw <= 1032 * size + 64, DataError, name,
            ": the header gives ", raw, " decoded bytes for ", size,
            " deflated ones, more than deflate can hold (the file is corrupt)");
  std::vector<uint8_t> cbor(static_cast<size_t>(raw));
  uLongf got = static_cast<uLongf>(raw);
  const int rc = uncompress(cbor.data(), &got, reinterpret_cast<const Bytef*>(payload.data()),
                            static_cast<uLong>(payload.size()));
  HSM_CHECK(rc == Z_OK && got == raw, DataError, name,
            ": the payload does not inflate to its recorded size (zlib ", rc, ")");
  try {
    return Json::from_cbor(cbor);
  } catch (const Json::exception& e) {
    throw DataError(name + ": not valid CBOR: " + e.what());
  }
}

void WriteBinaryJsonFile(const std::string& path, const Json& j) {
  AtomicWriteFile(path, EncodeBinaryJson(j));
}

Json ReadJsonOrBinaryFile(const std::string& path) {
  const std::string bytes = ReadTextFile(path);
  if (IsBinaryJson(bytes)) return DecodeBinaryJson(bytes, path);
  try {
    return Json::parse(bytes);
  } catch (const Json::exception& e) {  // a syntax error, or a number out of range
    throw DataError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace hsm
