// PCD files (io/pcd.h): the three DATA layouts, LZF, errors, and the real clouds of
// $HSM_DATA/objects.
#include "hsm/io/pcd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::io {
namespace pcd_test {

using testing::ThrowsWith;

const char* kHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb label\nSIZE 4 4 4 4 4\nTYPE F F F F U\n"
    "COUNT 1 1 1 1 1\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\n";

struct P {
  float x, y, z;
  uint32_t rgb, label;
};
const P kPoints[4] = {{0.5f, -0.25f, 1.0f, 0xff0000u, 1},
                      {NAN, NAN, NAN, 0x00ff00u, 0},
                      {1.5f, 2.0f, 3.25f, 0x0000ffu, 20},
                      {-1.0f, 0.0f, 0.75f, 0x123456u, 31}};

template <typename T>
std::string Bytes(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}
float AsFloat(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// liblzf's format with literal runs only (a valid, if poor, compression).
std::string LzfLiterals(const std::string& raw) {
  std::string out;
  for (size_t i = 0; i < raw.size(); i += 32) {
    const size_t len = std::min<size_t>(32, raw.size() - i);
    out += static_cast<char>(len - 1);
    out += raw.substr(i, len);
  }
  return out;
}

void ExpectPoints(const PointCloud& c) {
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.height, 2);
  EXPECT_TRUE(c.organised());
  ASSERT_EQ(c.rgb.size(), 4u);
  ASSERT_EQ(c.label.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(c.Valid(i), i != 1) << i;
    if (i != 1) {
      EXPECT_EQ(c.xyz[3 * i], kPoints[i].x);
      EXPECT_EQ(c.xyz[3 * i + 1], kPoints[i].y);
      EXPECT_EQ(c.xyz[3 * i + 2], kPoints[i].z);
    }
    EXPECT_EQ(c.rgb[i], kPoints[i].rgb) << i;
    EXPECT_EQ(c.label[i], kPoints[i].label) << i;
  }
}

TEST(Pcd, ReadsAsciiBinaryAndCompressedAlike) {
  std::string ascii = std::string(kHeader) + "DATA ascii\n";
  for (const P& p : kPoints) {
    ascii += std::isnan(p.x) ? std::string("nan nan nan ")
                             : std::to_string(p.x) + " " + std::to_string(p.y) + " " +
                                   std::to_string(p.z) + " ";
    // rgb as PCL writes it in ascii: the float whose bits are the colour.
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g %u\n", AsFloat(p.rgb), p.label);
    ascii += buf;
  }
  ExpectPoints(ParsePcd(ascii, "a.pcd"));

  std::string binary = std::string(kHeader) + "DATA binary\n";
  for (const P& p : kPoints)
    binary += Bytes(p.x) + Bytes(p.y) + Bytes(p.z) + Bytes(p.rgb) + Bytes(p.label);
  ExpectPoints(ParsePcd(binary, "b.pcd"));

  // Compressed: each field's values for every point, one field after another.
  std::string raw;
  for (const P& p : kPoints) raw += Bytes(p.x);
  for (const P& p : kPoints) raw += Bytes(p.y);
  for (const P& p : kPoints) raw += Bytes(p.z);
  for (const P& p : kPoints) raw += Bytes(p.rgb);
  for (const P& p : kPoints) raw += Bytes(p.label);
  const std::string packed = LzfLiterals(raw);
  const std::string compressed = std::string(kHeader) + "DATA binary_compressed\n" +
                                 Bytes(static_cast<uint32_t>(packed.size())) +
                                 Bytes(static_cast<uint32_t>(raw.size())) + packed;
  ExpectPoints(ParsePcd(compressed, "c.pcd"));
}

TEST(Pcd, LzfBackReferencesCopyEarlierOutputEvenWhenTheyOverlap) {
  // "ab" as a literal run, then a back reference of length 6 at distance 2: "abababab".
  const std::string in = std::string(
                             "\x01"
                             "ab",
                             3) +
                         static_cast<char>((4 << 5) | 0) + '\x01';
  EXPECT_EQ(LzfDecompress(in, 8, "x"), "abababab");
  // A long reference: length code 7 plus an extra byte (7 + 3 + 2 = 12).
  const std::string lng = std::string(
                              "\x00"
                              "z",
                              2) +
                          static_cast<char>(7 << 5) + '\x03' + '\x00';
  EXPECT_EQ(LzfDecompress(lng, 13, "x"), std::string(13, 'z'));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LzfDecompress(in, 9, "f.pcd"); }, {"f.pcd", "8 bytes"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LzfDecompress(in, 5, "f.pcd"); }, {"outside"}));
  const std::string far = std::string(
                              "\x00"
                              "a",
                              2) +
                          static_cast<char>(1 << 5) + '\x05';
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LzfDecompress(far, 4, "f.pcd"); }, {"outside"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        LzfDecompress(std::string("\x05"
                                  "ab",
                                  3),
                      6, "f");
      },
      {"overruns"}));
}

TEST(Pcd, BadFilesNameTheProblem) {
  const std::string h = kHeader;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ParsePcd(h, "f.pcd"); }, {"f.pcd", "DATA"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ParsePcd(h + "DATA zip\n", "f.pcd"); }, {"f.pcd:11", "'zip'"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ParsePcd(h + "DATA binary\n" + std::string(30, '\0'), "f.pcd"); },
                            {"f.pcd", "1 points", "says 4"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ParsePcd(h + "DATA ascii\n1 2 3 4 5\n", "f.pcd"); },
                                    {"f.pcd", "1 points of 4"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ParsePcd(
            "FIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nWIDTH 1\nHEIGHT 1\nDATA ascii\n"
            "1 2 3\n",
            "f.pcd");
      },
      {"point 0 has 3 values"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ParsePcd(h + "DATA ascii\n1 2 x 4 5\n", "f.pcd"); },
                                    {"'x' is not a number"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        ParsePcd("FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2\n", "f.pcd");
      },
      {"no x, y and z"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        ParsePcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n",
                 "f.pcd");
      },
      {"POINTS 3", "2 x 2"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] {
        ParsePcd("FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n", "f.pcd");
      },
      {"'z'", "SIZE 2"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [] { ParsePcd("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n", "f.pcd"); },
      {"same number"}));
  EXPECT_TRUE(ThrowsWith<DataError>([] { ParsePcd("COLOUR red\n", "f.pcd"); },
                                    {"f.pcd:1", "unknown header line 'COLOUR'"}));
  EXPECT_TRUE(ThrowsWith<IoError>([] { ReadPcd("/nonexistent/x.pcd"); }, {"/nonexistent/x.pcd"}));
  // A header promising far more points than the file holds fails before allocating them.
  for (const char* data : {"ascii", "binary", "binary_compressed"})
    EXPECT_TRUE(ThrowsWith<DataError>(
        [&] {
          ParsePcd(std::string("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1000000000\n"
                               "HEIGHT 1000\nDATA ") +
                       data + "\n" + std::string(64, '\0'),
                   "huge.pcd");
        },
        {"huge.pcd", "1000000000000"}))
        << data;
  // An rgb or label that is no 32-bit integer (beyond uint32, not finite) is refused rather
  // than cast; a signed field's negative rgb keeps its bits.
  const std::string h3 =
      "FIELDS x y z rgb label\nSIZE 4 4 4 4 4\nTYPE F F F I U\nWIDTH 1\nHEIGHT 1\nDATA ascii\n";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ParsePcd(h3 + "0 0 1 25511111111 0\n", "f.pcd"); },
                                    {"f.pcd", "point 0 field rgb", "not a 32-bit integer"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ParsePcd(h3 + "0 0 1 0 nan\n", "f.pcd"); }, {"field label"}));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ParsePcd(h3 + "0 0 1 0 -1e300\n", "f.pcd"); }, {"field label"}));
  EXPECT_EQ(ParsePcd(h3 + "0 0 1 -1 7\n", "f.pcd").rgb[0], 0xffffffu);
  const std::string h8 =
      "FIELDS x y z label\nSIZE 4 4 4 8\nTYPE F F F U\nWIDTH 1\nHEIGHT 1\nDATA binary\n";
  const float xyz[3] = {0, 0, 1};
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ParsePcd(h8 + Bytes(xyz) + Bytes(uint64_t{1} << 40), "f.pcd"); }, {"field label"}));
  EXPECT_EQ(ParsePcd(h8 + Bytes(xyz) + Bytes(uint64_t{9}), "f.pcd").label[0], 9u);
}

// The mOSD learn scenes (counts in $HSM_DATA/objects/README.md): binary_compressed, organised
// 640 x 480, label 0 exactly on the NaN points, the table one part (label 1).
TEST(Pcd, WrittenCloudsReadBackBitForBit) {
  hsm::testing::TempDir tmp;
  PointCloud c;
  c.width = 3;
  c.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.xyz = {0.1f, 0.2f, 0.3f, nan, nan, nan, -1, 2, 3.5f, 4, 5, 6, 7, 8, 9, 1e-7f, 0, 2};
  c.rgb = {0x102030, 0, 0xffffff, 1, 2, 3};
  c.label = {0, 1, 2, 20, 31, 7};
  WritePcd(tmp.path() + "/c.pcd", c);
  const PointCloud back = ReadPcd(tmp.path() + "/c.pcd");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  ASSERT_EQ(back.xyz.size(), c.xyz.size());
  EXPECT_EQ(std::memcmp(back.xyz.data(), c.xyz.data(), c.xyz.size() * 4), 0);
  EXPECT_EQ(back.rgb, c.rgb);
  EXPECT_EQ(back.label, c.label);
  c.label.pop_back();
  EXPECT_THROW(WritePcd(tmp.path() + "/bad.pcd", c), DataError);
  EXPECT_FALSE(std::filesystem::exists(tmp.path() + "/bad.pcd"));
}

TEST(Pcd, ListsAreReGriddedOnTheirLattice) {
  // Every third pixel of a 60 x 40 patch of a 525 px camera (its corner at column 200, row 100),
  // points on a slanted plane, as a list; and one point hidden behind another.
  PointCloud list;
  for (int v = 100; v < 140; ++v)
    for (int u = 200; u < 260; ++u) {
      if ((u * 7 + v) % 3 == 0) continue;
      const float z = 1.0f + 0.002f * (u - 200);
      list.xyz.insert(list.xyz.end(), {static_cast<float>((u - 319.5) * z / 525),
                                       static_cast<float>((v - 239.5) * z / 525), z});
    }
  list.width = static_cast<int>(list.size());
  const auto k = FitLattice(list);
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->fx, 525, 0.01);
  EXPECT_NEAR(k->fy, 525, 0.01);
  EXPECT_EQ(k->width, 60);
  EXPECT_EQ(k->height, 40);
  EXPECT_NEAR(k->cx, 319.5 - 200, 0.01);
  EXPECT_NEAR(k->cy, 239.5 - 100, 0.01);
  // One stray point far off the lattice (and off the patch) changes neither the fit nor the box.
  PointCloud stray = list;
  stray.xyz.insert(stray.xyz.end(), {0.5f, 0.0f, 0.0004f});
  stray.width += 1;
  const auto ks = FitLattice(stray);
  ASSERT_TRUE(ks.has_value());
  EXPECT_EQ(ks->width, 60);
  EXPECT_EQ(ks->height, 40);
  list.xyz.insert(list.xyz.end(), {list.xyz[0] * 2, list.xyz[1] * 2, list.xyz[2] * 2});
  list.width += 1;
  long dropped = 0;
  const PointCloud g = Regrid(list, *k, "list", &dropped);
  EXPECT_EQ(dropped, 1);  // the farther point of the shared pixel
  size_t valid = 0;
  for (size_t i = 0; i < g.size(); ++i) valid += g.Valid(i);
  EXPECT_EQ(valid, list.size() - 1);
  // Points that lie on no lattice.
  PointCloud scatter;
  for (int i = 0; i < 200; ++i)
    scatter.xyz.insert(scatter.xyz.end(),
                       {std::sin(i * 1.7f), std::cos(i * 2.3f), 2.0f + std::sin(i * 0.37f)});
  scatter.width = 200;
  EXPECT_FALSE(FitLattice(scatter).has_value());
  Intrinsics tiny;
  tiny.width = tiny.height = 1;
  tiny.cx = tiny.cy = -1000;  // every point outside the image
  EXPECT_THROW(Regrid(scatter, tiny, "scatter"), DataError);
}

TEST(PcdRealData, MosdLearnScenesDecodeAsDocumented) {
  const std::string dir = testing::DataDir() + "/objects/mosd/learn";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no objects data at " << dir;
  long valid = 0, invalid = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".pcd") continue;
    const PointCloud c = ReadPcd(e.path().string());
    ASSERT_EQ(c.width, 640);
    ASSERT_EQ(c.height, 480);
    ASSERT_EQ(c.label.size(), c.size());
    long table = 0;
    for (size_t i = 0; i < c.size(); ++i) {
      const bool v = c.Valid(i);
      valid += v, invalid += !v;
      ASSERT_EQ(c.label[i] == 0, !v) << e.path() << " point " << i;
      table += c.label[i] == 1;
    }
    EXPECT_GT(table, 50000) << e.path();
  }
  EXPECT_EQ(valid, 4563569);
  EXPECT_EQ(invalid, 2809231);
}

}  // namespace pcd_test
}  // namespace hsm::io
