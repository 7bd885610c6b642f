#include "hsm/core/binary_json.h"

#include <zlib.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "hsm/core/chunk_stream.h"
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

// zlib's CRC-32 of `b`, continuing `crc` (of the bytes before it).
uLong Crc32(std::string_view b, uLong crc = crc32(0L, Z_NULL, 0)) {
  // zlib takes uInt lengths: feed it in pieces.
  for (size_t at = 0; at < b.size();) {
    const uInt n = static_cast<uInt>(std::min<size_t>(b.size() - at, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(b.data() + at), n);
    at += n;
  }
  return crc;
}

// Version 2: byte strings of kBlobMin bytes or more are stored after the CBOR, in document
// order, each replaced in the CBOR by an 8-byte byte string (its size, little-endian) tagged
// kBlobTag; reading them back is then one copy each instead of nlohmann's byte-by-byte read.
constexpr size_t kBlobMin = 64;
constexpr uint64_t kBlobTag = 0x48534d42;  // "HSMB"

// Takes the blobs out of `j` (moved, not copied) into `blobs`, in document order.
void MoveBlobsOut(Json* j, std::vector<std::vector<uint8_t>>* blobs) {
  if (j->is_binary()) {
    auto& b = j->get_binary();
    if (b.size() < kBlobMin || b.has_subtype()) return;
    std::string size;
    PutLe(b.size(), 8, &size);
    blobs->emplace_back(std::move(static_cast<std::vector<uint8_t>&>(b)));
    *j = Json::binary(std::vector<uint8_t>(size.begin(), size.end()), kBlobTag);
  } else if (j->is_structured()) {
    for (auto& v : *j) MoveBlobsOut(&v, blobs);
  }
}

// zlib's deflate at Z_BEST_SPEED, fed in pieces; its output goes to `out` as it is made, with
// the CRC and size of what went out kept for the header.
class Deflater {
 public:
  explicit Deflater(ChunkStream::Sink out) : out_(std::move(out)), buf_(1 << 16) {
    HSM_CHECK(deflateInit(&z_, Z_BEST_SPEED) == Z_OK, IoError, "binary JSON: deflate failed");
  }
  ~Deflater() { deflateEnd(&z_); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  void Put(std::string_view in) { Run(in, Z_NO_FLUSH); }
  void Finish() { Run({}, Z_FINISH); }
  uint32_t crc() const { return static_cast<uint32_t>(crc_); }
  uint64_t out_bytes() const { return out_bytes_; }

 private:
  void Run(std::string_view in, int flush) {
    // zlib takes uInt lengths: feed it in pieces.
    size_t at = 0;
    do {
      const uInt n = static_cast<uInt>(std::min<size_t>(in.size() - at, 1u << 30));
      z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + at));
      z_.avail_in = n;
      at += n;
      const int f = at == in.size() ? flush : Z_NO_FLUSH;
      int rc;
      do {
        z_.next_out = reinterpret_cast<Bytef*>(buf_.data());
        z_.avail_out = static_cast<uInt>(buf_.size());
        rc = deflate(&z_, f);
        HSM_CHECK(rc != Z_STREAM_ERROR, IoError, "binary JSON: deflate failed (zlib error ", rc,
                  ")");
        const size_t made = buf_.size() - z_.avail_out;
        if (made > 0) {
          crc_ = Crc32(std::string_view(buf_.data(), made), crc_);
          out_bytes_ += made;
          out_(std::string_view(buf_.data(), made));
        }
      } while (z_.avail_out == 0 || (f == Z_FINISH && rc != Z_STREAM_END));
    } while (at < in.size());
  }
  ChunkStream::Sink out_;
  std::vector<char> buf_;
  z_stream z_{};
  uLong crc_ = Crc32({});
  uint64_t out_bytes_ = 0;
};

std::string Header(uint32_t crc, uint64_t raw, uint64_t payload) {
  std::string h(kMagic, sizeof kMagic);
  PutLe(kBinaryJsonVersion, 4, &h);
  PutLe(crc, 4, &h);
  PutLe(raw, 8, &h);
  PutLe(payload, 8, &h);
  return h;
}

// The binary document of `doc`, made in pieces: `out` gets the header (its checksum and payload
// size still zero) and then the payload as it is deflated; `header` gets the finished header
// at the end. Memory beyond `doc` itself stays at a few buffers however large it is: the CBOR
// is made twice, once to count its bytes (the payload starts with its size) and once into the
// compressor.
void StreamBinaryJson(Json doc, const ChunkStream::Sink& out, const ChunkStream::Sink& header) {
  std::vector<std::vector<uint8_t>> blobs;
  MoveBlobsOut(&doc, &blobs);
  uint64_t cbor_size = 0;
  {
    ChunkStream count([&](std::string_view piece) { cbor_size += piece.size(); });
    Json::to_cbor(doc, count);
    count.Drain();
  }
  uint64_t raw = 8 + cbor_size;
  for (const auto& b : blobs) raw += b.size();
  out(Header(0, raw, 0));
  Deflater z(out);
  std::string size;
  PutLe(cbor_size, 8, &size);
  z.Put(size);
  {
    ChunkStream cbor([&](std::string_view piece) { z.Put(piece); });
    Json::to_cbor(doc, cbor);
    cbor.Drain();
  }
  for (const auto& b : blobs)
    z.Put(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()));
  z.Finish();
  header(Header(z.crc(), raw, z.out_bytes()));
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
  std::string out;
  StreamBinaryJson(
      j, [&](std::string_view piece) { out += piece; },
      [&](std::string_view h) { out.replace(0, h.size(), h); });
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

void WriteBinaryJsonFile(const std::string& path, Json j) {
  AtomicFileWriter w(path);
  StreamBinaryJson(
      std::move(j), [&](std::string_view piece) { w.Write(piece); },
      [&](std::string_view h) { w.WriteAt(0, h); });
  w.Close();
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
