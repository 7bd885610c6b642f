// Binary JSON documents (core/binary_json.h): a document comes back exactly, floats and doubles
// and byte strings alike, and every way a file can be damaged (cut short, a flipped byte, a
// container from a newer hsm, no magic) is a DataError naming the file.
#include "hsm/core/binary_json.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm {
namespace binary_json_test {

using testing::ThrowsWith;

Json Sample() {
  Json j = JsonHeader("maps", 1);
  j["pi"] = 3.141592653589793;
  j["third"] = static_cast<double>(1.0f / 3.0f);  // exactly a float: CBOR keeps 4 bytes
  j["big"] = 1LL << 53;
  j["neg"] = -7;
  j["name"] = "desk_0 ✓";
  j["list"] = {0.1, 0.2, 1e-300, -0.0};
  j["bytes"] = Json::binary({1, 2, 3, 250});
  std::vector<uint8_t> block(1000);  // long enough to be stored after the CBOR
  for (size_t i = 0; i < block.size(); ++i) block[i] = static_cast<uint8_t>(i * 7);
  j["block"] = Json::binary(block);
  j["blocks"] = {Json::binary(std::vector<uint8_t>(64, 9)), Json::binary({5})};
  j["nested"] = {{"a", {{"b", nullptr}, {"c", true}}}};
  return j;
}

TEST(BinaryJson, ADocumentComesBackExactlyAndIsToldFromJson) {
  const Json j = Sample();
  const std::string b = EncodeBinaryJson(j);
  EXPECT_TRUE(IsBinaryJson(b));
  EXPECT_FALSE(IsBinaryJson(j.dump()));
  EXPECT_EQ(DecodeBinaryJson(b, "x"), j);
  const testing::TempDir dir;
  WriteBinaryJsonFile(dir.File("m.hsmb"), j);
  EXPECT_EQ(ReadJsonOrBinaryFile(dir.File("m.hsmb")), j);
  const Json text = Json::parse(R"({"format": "hsm.maps", "version": 1, "x": [1, 2.5]})");
  WriteJsonFile(dir.File("m.json"), text);
  EXPECT_EQ(ReadJsonOrBinaryFile(dir.File("m.json")), text);
}

TEST(BinaryJson, DamagedFilesAreErrorsNamingTheFile) {
  const std::string b = EncodeBinaryJson(Sample());
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DecodeBinaryJson(b.substr(0, 20), "m.hsmb"); },
                                    {"m.hsmb", "cut short"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DecodeBinaryJson(b.substr(0, b.size() - 3), "m.hsmb"); },
                                    {"m.hsmb", "cut short"}));
  std::string flipped = b;
  flipped[b.size() - 5] = static_cast<char>(flipped[b.size() - 5] ^ 0x40);
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { DecodeBinaryJson(flipped, "m.hsmb"); }, {"m.hsmb", "checksum"}));
  std::string future = b;
  future[8] = 3;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DecodeBinaryJson(future, "m.hsmb"); },
                                    {"m.hsmb", "version 3", "reads up to 2"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { DecodeBinaryJson("{}", "m.hsmb"); }, {"m.hsmb", "magic"}));
  const testing::TempDir dir;
  const std::string bad = dir.Write("bad.json", "{\"format\": ");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadJsonOrBinaryFile(bad); }, {"bad.json", "not valid JSON"}));
  EXPECT_THROW(DecodeBinaryJson(flipped, "m"), DataError);
}

// Written in pieces, a document larger than every buffer (its CBOR, its blobs, the compressed
// stream) is the same bytes in a file as in memory, deflated as zlib's one-shot compress2 would,
// and comes back exactly.
TEST(BinaryJson, StreamedFilesMatchTheEncodingOfLargeDocuments) {
  Json j = Sample();
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> block(1500);
    for (size_t k = 0; k < block.size(); ++k) block[k] = static_cast<uint8_t>((k * 31 + i) >> 3);
    j["places"][internal::Concat("p", i)] = {{"day", Json::binary(block)}, {"n", i * 0.5}};
  }
  const std::string b = EncodeBinaryJson(j);
  EXPECT_GT(b.size(), 1u << 17);  // past the compressor's buffer
  EXPECT_EQ(DecodeBinaryJson(b, "x"), j);
  const testing::TempDir dir;
  WriteBinaryJsonFile(dir.File("m.hsmb"), j);
  EXPECT_EQ(ReadTextFile(dir.File("m.hsmb")), b);
  // The payload is what compress2 makes of the decoded bytes at the same level.
  const uint64_t raw_size = [&] {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= static_cast<uint64_t>(static_cast<unsigned char>(b[16 + i])) << (8 * i);
    return v;
  }();
  EXPECT_GT(raw_size, 4u << 20);  // and the CBOR and blobs past the stream's
  std::string raw(raw_size, '\0');
  uLongf got = static_cast<uLongf>(raw_size);
  ASSERT_EQ(
      uncompress(reinterpret_cast<Bytef*>(raw.data()), &got,
                 reinterpret_cast<const Bytef*>(b.data() + 32), static_cast<uLong>(b.size() - 32)),
      Z_OK);
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string once(size, '\0');
  ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(once.data()), &size,
                      reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                      Z_BEST_SPEED),
            Z_OK);
  once.resize(size);
  EXPECT_EQ(b.substr(32), once);
}

// Files of container version 1 (the CBOR alone, deflated, byte strings in place) read as before.
TEST(BinaryJson, VersionOneContainersStillRead) {
  const Json j = Sample();
  const std::vector<uint8_t> cbor = Json::to_cbor(j);
  uLongf size = compressBound(static_cast<uLong>(cbor.size()));
  std::string payload(size, '\0');
  ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(payload.data()), &size, cbor.data(),
                      static_cast<uLong>(cbor.size()), 1),
            Z_OK);
  payload.resize(size);
  auto le = [](uint64_t v, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    return out;
  };
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(payload.data()),
                          static_cast<uInt>(payload.size()));
  const std::string v1 = std::string("\x89HSM\r\n\x1a\n", 8) + le(1, 4) + le(crc, 4) +
                         le(cbor.size(), 8) + le(payload.size(), 8) + payload;
  EXPECT_EQ(DecodeBinaryJson(v1, "old.hsmb"), j);
}

}  // namespace binary_json_test
}  // namespace hsm

namespace hsm {
namespace json_integer_test {

// Integers read from JSON are checked (core/json.h): whole numbers in range, also when written
// as floats; anything else is a type_error, never the undefined cast nlohmann would make.
TEST(JsonInteger, WholeNumbersInRangeReadOthersAreTypeErrors) {
  EXPECT_EQ(Json::parse("3").get<int>(), 3);
  EXPECT_EQ(Json::parse("-3").get<long long>(), -3);
  EXPECT_EQ(Json::parse("3.0").get<int>(), 3);
  EXPECT_EQ(Json::parse("4294967296").get<unsigned long>(), 4294967296UL);
  EXPECT_EQ(Json::parse("18446744073709551615").get<uint64_t>(), 18446744073709551615ULL);
  EXPECT_EQ(Json::parse("[1, 2, 3]").get<std::vector<int>>(), (std::vector<int>{1, 2, 3}));
  for (const char* bad : {"1e46", "2.5", "4294967296", "-1e300", "9.3e18"})
    EXPECT_THROW(Json::parse(bad).get<int>(), Json::type_error) << bad;
  EXPECT_THROW(Json::parse("-1").get<size_t>(), Json::type_error);
  EXPECT_THROW(Json::parse("18446744073709551615").get<long long>(), Json::type_error);
  EXPECT_THROW(Json::parse("\"7\"").get<int>(), Json::type_error);
  // Writing is unchanged.
  EXPECT_EQ(Json({{"a", 5}, {"b", size_t{7}}, {"c", -2LL}}).dump(), R"({"a":5,"b":7,"c":-2})");
}

}  // namespace json_integer_test
}  // namespace hsm
