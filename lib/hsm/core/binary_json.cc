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

// Version 2: byte strings of kBlobMin bytes or more are stored after the CBOR, in document
// order, each replaced in the CBOR by an 8-byte byte string (its size, little-endian) tagged
// kBlobTag; reading them back is then one copy each instead of nlohmann's byte-by-byte read.
constexpr size_t kBlobMin = 64;
constexpr uint64_t kBlobTag = 0x48534d42;  // "HSMB"

void MoveBlobsOut(Json* j, std::string* blobs) {
  if (j->is_binary()) {
    auto& b = j->get_binary();
    if (b.size() < kBlobMin || b.has_subtype()) return;
    blobs->append(reinterpret_cast<const char*>(b.data()), b.size());
    std::string size;
    PutLe(b.size(), 8, &size);
    *j = Json::binary(std::vector<uint8_t>(size.begin(), size.end()), kBlobTag);
  } else if (j->is_structured()) {
    for (auto& v : *j) MoveBlobsOut(&v, blobs);
  }
}

void MoveBlobsIn(Json* j, std::string_view blobs, size_t* at, const std::string& name) {
  if (j->is_binary()) {
    auto& b = j->get_binary();
    if (!b.has_subtype() || b.subtype() != kBlobTag) return;
    HSM_CHECK(b.size() == 8, DataError, name, ": a blob reference of ", b.size(), " bytes, not 8");
    const uint64_t n =
        GetLe(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()), 0, 8);
    HSM_CHECK(n <= blobs.size() - *at, DataError, name, ": a blob runs past the payload's end");
    const auto* p = reinterpret_cast<const uint8_t*>(blobs.data() + *at);
    *j = Json::binary(std::vector<uint8_t>(p, p + n));
    *at += n;
  } else if (j->is_structured()) {
    for (auto& v : *j) MoveBlobsIn(&v, blobs, at, name);
  }
}

}  // namespace

bool IsBinaryJson(std::string_view bytes) {
  return bytes.size() >= sizeof kMagic &&
         bytes.substr(0, sizeof kMagic) == std::string_view(kMagic, sizeof kMagic);
}

std::string EncodeBinaryJson(const Json& j) {
  Json doc = j;
  std::string blobs;
  MoveBlobsOut(&doc, &blobs);
  const std::vector<uint8_t> cbor = Json::to_cbor(doc);
  std::string raw;  // the CBOR's size, the CBOR, the blobs
  PutLe(cbor.size(), 8, &raw);
  raw.append(reinterpret_cast<const char*>(cbor.data()), cbor.size());
  raw += blobs;
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string payload(size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(payload.data()), &size,
                           reinterpret_cast<const Bytef*>(raw.data()),
                           static_cast<uLong>(raw.size()), Z_BEST_SPEED);
  HSM_CHECK(rc == Z_OK, IoError, "binary JSON: deflate failed (zlib error ", rc, ")");
  payload.resize(size);
  std::string out(kMagic, sizeof kMagic);
  PutLe(kBinaryJsonVersion, 4, &out);
  PutLe(Crc32(payload), 4, &out);
  PutLe(raw.size(), 8, &out);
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
    if (version == 1) return Json::from_cbor(cbor);
    const std::string_view all(reinterpret_cast<const char*>(cbor.data()), cbor.size());
    HSM_CHECK(all.size() >= 8 && GetLe(all, 0, 8) <= all.size() - 8, DataError, name,
              ": the payload's CBOR size is past its end");
    const size_t n = GetLe(all, 0, 8);
    Json j = Json::from_cbor(cbor.begin() + 8, cbor.begin() + 8 + static_cast<ptrdiff_t>(n), true,
                             true, Json::cbor_tag_handler_t::store);
    size_t at = 0;
    const std::string_view blobs = all.substr(8 + n);
    MoveBlobsIn(&j, blobs, &at, name);
    HSM_CHECK(at == blobs.size(), DataError, name, ": ", blobs.size() - at,
              " payload bytes that no blob reference names");
    return j;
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
