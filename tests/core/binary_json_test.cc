// Binary JSON documents (core/binary_json.h): a document comes back exactly, floats and doubles
// and byte strings alike, and every way a file can be damaged (cut short, a flipped byte, a
// container from a newer hsm, no magic) is a DataError naming the file.
#include "hsm/core/binary_json.h"

#include <gtest/gtest.h>

#include <string>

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
  future[8] = 2;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DecodeBinaryJson(future, "m.hsmb"); },
                                    {"m.hsmb", "version 2", "reads up to 1"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { DecodeBinaryJson("{}", "m.hsmb"); }, {"m.hsmb", "magic"}));
  const testing::TempDir dir;
  const std::string bad = dir.Write("bad.json", "{\"format\": ");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadJsonOrBinaryFile(bad); }, {"bad.json", "not valid JSON"}));
  EXPECT_THROW(DecodeBinaryJson(flipped, "m"), DataError);
}

}  // namespace binary_json_test
}  // namespace hsm
