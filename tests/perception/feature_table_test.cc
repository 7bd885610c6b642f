#include "hsm/perception/feature_table.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;

constexpr const char* kHeader =
    "sequence,person,activity,frame,time_s,valid,posture,head_height_mm,left_r_mm,"
    "left_polar_deg,left_azimuth_deg,right_r_mm,right_polar_deg,right_azimuth_deg,"
    "head_lean_deg,back_lean_deg,speed_mm_s\n";

SkeletonFeatures Example(double x) {
  SkeletonFeatures f;
  f.left_r_mm = 509 + x;
  f.left_polar_deg = 106.25;
  f.left_azimuth_deg = -38;
  f.right_r_mm = 464;
  f.right_polar_deg = 79;
  f.right_azimuth_deg = 2;
  f.head_lean_deg = 8;
  f.back_lean_deg = 10;
  f.speed_mm_s = 8.5;
  f.head_height_mm = 1090;
  f.posture = Posture::kSitting;
  return f;
}

TEST(FeatureTable, RoundTrip) {
  TempDir dir;
  FeatureTable t;
  t.Add({"a15_s01_e01", "s01", "phone_call"}, {0, 1}, {0, 1.0 / 30}, {Example(0), Example(1)});
  SkeletonFeatures bad = Example(2);
  bad.valid = false;
  bad.posture = Posture::kStanding;
  t.Add({"a16_s02_e01", "s02", "drink"}, {5}, {2.5}, {bad});
  WriteFeatureTable(dir.File("f.csv"), t);
  const FeatureTable r = ReadFeatureTable(dir.File("f.csv"));
  ASSERT_EQ(r.sequences.size(), 2u);
  EXPECT_EQ(r.sequences[1].id, "a16_s02_e01");
  EXPECT_EQ(r.sequences[1].person, "s02");
  EXPECT_EQ(r.sequences[1].activity, "drink");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[1].sequence, 0);
  EXPECT_EQ(r.rows[1].frame, 1);
  EXPECT_NEAR(r.rows[1].time_s, 1.0 / 30, 1e-9);
  EXPECT_EQ(r.rows[1].features.left_r_mm, 510);
  EXPECT_EQ(r.rows[1].features.left_polar_deg, 106.25);
  EXPECT_EQ(r.rows[1].features.posture, Posture::kSitting);
  EXPECT_TRUE(r.rows[1].features.valid);
  EXPECT_EQ(r.rows[2].sequence, 1);
  EXPECT_EQ(r.rows[2].frame, 5);
  EXPECT_FALSE(r.rows[2].features.valid);
  EXPECT_EQ(r.rows[2].features.posture, Posture::kStanding);
  EXPECT_EQ(r.rows[2].features.speed_mm_s, 8.5);
}

TEST(FeatureTable, BadFilesNameTheLine) {
  TempDir dir;
  const std::string row = "s,p,a,0,0,1,standing,1,2,3,4,5,6,7,8,9,10\n";
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFeatureTable(dir.Write("e.csv", "")); },
                                    {"e.csv", "empty file"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFeatureTable(dir.Write("h.csv", "a,b\n")); },
                                    {"h.csv:1:", "not an hsm skeleton feature table"}));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadFeatureTable(dir.Write("n.csv", kHeader)); },
                                    {"n.csv", "no feature rows"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadFeatureTable(dir.Write("c.csv", std::string(kHeader) + row + "s,p,a,1,0\n")); },
      {"c.csv:3:", "5 columns, expected 17"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(dir.Write(
            "x.csv", std::string(kHeader) + "s,p,a,0,0,1,standing,1,2,nan,4,5,6,7,8,9,10\n"));
      },
      {"x.csv:2:", "left_polar_deg 'nan' is not a finite number"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(
            dir.Write("p.csv", std::string(kHeader) + "s,p,a,0,0,1,lying,1,2,3,4,5,6,7,8,9,10\n"));
      },
      {"p.csv:2:", "posture must be sitting or standing"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(dir.Write(
            "g.csv",
            std::string(kHeader) + row + "t,p,a,0,0,1,standing,1,2,3,4,5,6,7,8,9,10\n" + row));
      },
      {"g.csv:4:", "not contiguous"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(dir.Write("b.csv", std::string(kHeader) +
                                                "s,p,a,0,5,1,standing,1,2,3,4,5,6,7,8,9,10\n" +
                                                "s,p,a,1,4,1,standing,1,2,3,4,5,6,7,8,9,10\n"));
      },
      {"b.csv:3:", "goes backwards"}));
  FeatureTable t;
  t.Add({"a,b", "p", "x"}, {0}, {0}, {SkeletonFeatures{}});
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { WriteFeatureTable(dir.File("w.csv"), t); }, {"a,b", "comma"}));
}

}  // namespace
}  // namespace hsm::perception
