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

TEST(FeatureTable, BodyColumnsRoundTripAndOlderTablesStillRead) {
  TempDir dir;
  FeatureTable t;
  SkeletonFeatures f = Example(0);
  f.legs_seen = true;
  f.thigh_angle_deg = 87.5;
  f.hip_height_ratio = 0.51;
  f.shoulder_width_mm = 352;
  f.trunk_mm = 214;
  f.arm_mm = 577;
  f.body_scale_mm = 575.5;
  t.Add({"s", "p", "sit_down"}, {0}, {0}, {f});
  WriteFeatureTable(dir.File("f.csv"), t);
  const FeatureTable r = ReadFeatureTable(dir.File("f.csv"));
  EXPECT_TRUE(r.body_columns);
  const SkeletonFeatures& g = r.rows[0].features;
  EXPECT_TRUE(g.legs_seen);
  EXPECT_EQ(g.thigh_angle_deg, 87.5);
  EXPECT_EQ(g.hip_height_ratio, 0.51);
  EXPECT_EQ(g.shoulder_width_mm, 352);
  EXPECT_EQ(g.trunk_mm, 214);
  EXPECT_EQ(g.arm_mm, 577);
  EXPECT_EQ(g.body_scale_mm, 575.5);
  // A table written before the body columns: read, its body values 0 and its legs unseen.
  const FeatureTable old = ReadFeatureTable(
      dir.Write("old.csv", std::string(kHeader) + "s,p,a,0,0,1,sitting,1,2,3,4,5,6,7,8,9,10\n"));
  EXPECT_FALSE(old.body_columns);
  EXPECT_FALSE(old.rows[0].features.legs_seen);
  EXPECT_EQ(old.rows[0].features.body_scale_mm, 0);
  EXPECT_EQ(old.rows[0].features.speed_mm_s, 10);
  std::vector<double> v(FeatureDim(FeatureSet::kBody));
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { TableFeatureVector(old, 0, FeatureSet::kBody, 400, 1.0, v); },
                            {"body columns", "extract it again"}));
  // A bad body value names its column and line.
  const std::string body_header = std::string(kHeader).substr(0, std::string(kHeader).size() - 1) +
                                  ",legs_seen,thigh_angle_deg,hip_height_ratio,shoulder_width_mm,"
                                  "trunk_mm,arm_mm,body_scale_mm\n";
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(dir.Write(
            "b.csv", body_header + "s,p,a,0,0,1,sitting,1,2,3,4,5,6,7,8,9,10,2,1,1,1,1,1,1\n"));
      },
      {"b.csv:2", "legs_seen"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(dir.Write(
            "a.csv", body_header + "s,p,a,0,0,1,sitting,1,2,3,4,5,6,7,8,9,10,1,1,1,1,1,x,1\n"));
      },
      {"a.csv:2", "arm_mm"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ReadFeatureTable(
            dir.Write("n.csv", body_header + "s,p,a,0,0,1,sitting,1,2,3,4,5,6,7,8,9,10\n"));
      },
      {"n.csv:2", "17 columns, expected 24"}));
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

// A frame whose left hand is `left_x` mm to the person's left and right hand `right_y` mm in
// front (kCartesian's left_x and right_y), moving at `speed`.
SkeletonFeatures HandsAt(double left_x, double right_y, double speed, bool valid = true) {
  SkeletonFeatures f;
  f.left_r_mm = left_x;  // θp = 0, θa = 0: along v1 (left)
  f.right_r_mm = right_y;
  f.right_polar_deg = 90;  // along v2 (forward)
  f.speed_mm_s = speed;
  f.valid = valid;
  return f;
}

// Two sequences; times restart at 0 in the second, so only the sequence check keeps the first
// one's rows out of the second one's windows.
//   rows 0-2, "a": t 0, 0.5, 1.0; left_x 100, 200, 300.
//   rows 3-7, "b": t 0, 0.4, 0.8, 1.2, 1.6; left_x 500, 900 (invalid), 400, 600, 700.
FeatureTable WindowTable() {
  FeatureTable t;
  t.Add({"a", "s01", "wave"}, {0, 1, 2}, {0, 0.5, 1.0},
        {HandsAt(100, 10, 1), HandsAt(200, 20, 2), HandsAt(300, 30, 3)});
  t.Add({"b", "s01", "wave"}, {0, 1, 2, 3, 4}, {0, 0.4, 0.8, 1.2, 1.6},
        {HandsAt(500, 50, 10), HandsAt(900, 1, 1000, false), HandsAt(400, 70, 20),
         HandsAt(600, 80, 30), HandsAt(700, 90, 40)});
  return t;
}

// (left_x min, left_x max, right_y min, right_y max, mean speed) of row `row`'s windowed vector,
// after checking that its first 9 values are the row's kCartesian ones.
std::vector<double> Window(const FeatureTable& t, int row, double window_s = 1.0) {
  std::vector<double> v(FeatureDim(FeatureSet::kWindowed), -1);
  TableFeatureVector(t, row, FeatureSet::kWindowed, 400, window_s, v);
  std::vector<double> c(FeatureDim(FeatureSet::kCartesian));
  FeatureVector(t.rows[row].features, FeatureSet::kCartesian, 400, c);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(v[i], c[i]) << "row " << row << " value " << i;
  // Hand coordinates 0 (left x) and 4 (right y): min at 9 + 2c, max at 10 + 2c.
  return {v[9], v[10], v[17], v[18], v[21]};
}

void ExpectNear(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "value " << i;
}

TEST(TableFeatureVector, WindowedTakesTheRangeAndMeanSpeedOfTheTrailingWindow) {
  const FeatureTable t = WindowTable();
  ASSERT_EQ(FeatureDim(FeatureSet::kWindowed), 22);
  // The first frame of a sequence: itself only.
  ExpectNear(Window(t, 0), {100, 100, 10, 10, 1});
  // The window is closed: row 0 at exactly t - 1 s is in.
  ExpectNear(Window(t, 2), {100, 300, 10, 30, 2});
  // Never into the previous sequence (whose rows 0-2 have times within 1 s of row 3's 0).
  ExpectNear(Window(t, 3), {500, 500, 50, 50, 10});
  // Invalid earlier frames are skipped (row 4's 900 mm and 1,000 mm/s).
  ExpectNear(Window(t, 5), {400, 500, 50, 70, 15});
  // Older frames drop out: row 7 (1.6 s) sees rows 5-7 only (rows 3 and 4 are more than 1 s
  // older).
  ExpectNear(Window(t, 7), {400, 700, 70, 90, 30});
  // A shorter window.
  ExpectNear(Window(t, 7, 0.5), {600, 700, 80, 90, 35});
  // An invalid frame itself is described by its own values plus the earlier valid ones.
  ExpectNear(Window(t, 4), {500, 900, 1, 50, 505});
  // Its other hand coordinates: left y, left z, right x, right z stay ~0 here.
  std::vector<double> v(22);
  TableFeatureVector(t, 7, FeatureSet::kWindowed, 400, 1.0, v);
  for (int c : {1, 2, 3, 5}) {
    EXPECT_NEAR(v[9 + 2 * c], 0, 1e-9);
    EXPECT_NEAR(v[10 + 2 * c], 0, 1e-9);
  }
}

TEST(TableFeatureVector, PerFrameSetsAreTheRowsFeatureVector) {
  const FeatureTable t = WindowTable();
  for (FeatureSet set : {FeatureSet::kThesis, FeatureSet::kQuantised, FeatureSet::kCartesian}) {
    std::vector<double> a(FeatureDim(set)), b(FeatureDim(set));
    TableFeatureVector(t, 6, set, 400, 1.0, a);
    FeatureVector(t.rows[6].features, set, 400, b);
    EXPECT_EQ(a, b) << FeatureSetName(set);
  }
}

TEST(TableFeatureVector, NamesAndErrors) {
  const std::vector<std::string> n = FeatureNames(FeatureSet::kWindowed);
  ASSERT_EQ(n.size(), 22u);
  EXPECT_EQ(n[0], "left_x_mm");
  EXPECT_EQ(n[8], "speed_mm_s");
  EXPECT_EQ(n[9], "left_x_min_mm");
  EXPECT_EQ(n[10], "left_x_max_mm");
  EXPECT_EQ(n[20], "right_z_max_mm");
  EXPECT_EQ(n[21], "speed_mean_mm_s");
  EXPECT_EQ(ParseFeatureSet("windowed"), FeatureSet::kWindowed);
  EXPECT_EQ(FeatureSetName(FeatureSet::kWindowed), "windowed");
  EXPECT_FALSE(IsPerFrame(FeatureSet::kWindowed));
  EXPECT_TRUE(IsPerFrame(FeatureSet::kCartesian));
  // One frame cannot give a window.
  std::vector<double> v(22);
  EXPECT_TRUE(ThrowsWith<UsageError>(
      [&] { FeatureVector(HandsAt(1, 2, 3), FeatureSet::kWindowed, 400, v); },
      {"windowed", "sequence", "TableFeatureVector"}));
  const FeatureTable t = WindowTable();
  EXPECT_TRUE(ThrowsWith<UsageError>(
      [&] { TableFeatureVector(t, 8, FeatureSet::kWindowed, 400, 1.0, v); }, {"row 8"}));
  EXPECT_TRUE(ThrowsWith<UsageError>(
      [&] { TableFeatureVector(t, 2, FeatureSet::kWindowed, 400, 0.0, v); }, {"window", "> 0"}));
}

TEST(TableFeatureVector, BodySetIsWindowedInArmLengths) {
  FeatureTable t = WindowTable();
  for (auto& r : t.rows) r.features.body_scale_mm = 500;
  t.rows[0].features.body_scale_mm = 0;  // no arm seen yet: the nominal arm
  const int dim = FeatureDim(FeatureSet::kBody);
  for (int row : {0, 5, 7}) {
    std::vector<double> w(dim), b(dim);
    TableFeatureVector(t, row, FeatureSet::kWindowed, 400, 1.0, w);
    TableFeatureVector(t, row, FeatureSet::kBody, 400, 1.0, b);
    const double scale = row == 0 ? kNominalArmMm : 500;
    for (int c = 0; c < dim; ++c) {
      const bool angle = c == 6 || c == 7;  // head and back leaning stay in degrees
      EXPECT_NEAR(b[c], angle ? w[c] : w[c] / scale, 1e-12) << "row " << row << " value " << c;
    }
  }
}

}  // namespace
}  // namespace hsm::perception
