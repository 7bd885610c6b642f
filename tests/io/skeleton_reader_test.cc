#include "hsm/io/skeleton_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/file.h"

namespace hsm::io {
namespace {

using geometry::Joint;
using geometry::kJointCount;
using geometry::Skeleton;
using geometry::SkeletonSequence;
using testing::DataDir;
using testing::TempDir;
using testing::ThrowsWith;

std::string SkeletonsDir() { return DataDir() + "/skeletons"; }

#define SKIP_WITHOUT(path)                                                \
  do {                                                                    \
    if (!std::filesystem::exists(path))                                   \
      GTEST_SKIP() << "skeleton data not found at " << (path)             \
                   << " (set HSM_DATA to the folder holding skeletons/)"; \
  } while (false)

void ExpectPosition(const Skeleton& s, Joint j, double x, double y, double z) {
  EXPECT_NEAR(s[j].x(), x, 1e-9) << geometry::JointName(j);
  EXPECT_NEAR(s[j].y(), y, 1e-9) << geometry::JointName(j);
  EXPECT_NEAR(s[j].z(), z, 1e-9) << geometry::JointName(j);
}

// Lines `x y z` for line-per-joint formats: line i (1-based) of frame f gets
// (x_of(i), f, 1000 + i), formatted by `fmt` (a printf format for three doubles).
std::string JointLines(int frames, int lines_per_frame, const char* fmt, double scale = 1.0) {
  std::string s;
  char buf[160];
  for (int f = 0; f < frames; ++f)
    for (int i = 1; i <= lines_per_frame; ++i) {
      std::snprintf(buf, sizeof(buf), fmt, (10.0 * i) * scale, static_cast<double>(f) * scale,
                    (1000.0 + i) * scale);
      s += buf;
    }
  return s;
}

// ---- Formats ------------------------------------------------------------------------------

TEST(SkeletonFormat, NamesRoundTrip) {
  for (SkeletonFormat f : {SkeletonFormat::kCad60, SkeletonFormat::kKard, SkeletonFormat::kFlorence,
                           SkeletonFormat::kUtkinect, SkeletonFormat::kHsm})
    EXPECT_EQ(ParseSkeletonFormat(FormatName(f)), f);
  EXPECT_EQ(FormatName(SkeletonFormat::kCad60), "cad60");
  EXPECT_EQ(ParseSkeletonFormat("utkinect"), SkeletonFormat::kUtkinect);
  EXPECT_TRUE(ThrowsWith<UsageError>([] { ParseSkeletonFormat("KARD"); },
                                     {"'KARD'", "cad60, kard, florence, utkinect, hsm"}));
}

// ---- CAD-60 -------------------------------------------------------------------------------

// A CAD-60 line: joint c (0-based, CAD-60 order) at (c * 10 + frame, c * 100, 2000 + c), both
// confidences 1, identity orientation.
// `head_x` replaces the head's x value when non-empty.
std::string Cad60Line(long frame, bool trailing_comma = true, const std::string& head_x = "") {
  std::string s = std::to_string(frame);
  char buf[64];
  for (int c = 0; c < 15; ++c) {
    if (c < 11) s += ",1.0000000000,0,0,0,1,0,0,0,1,1";
    std::snprintf(buf, sizeof(buf), "%.1f", c * 10.0 + static_cast<double>(frame));
    s += "," + (c == 0 && !head_x.empty() ? head_x : std::string(buf));
    std::snprintf(buf, sizeof(buf), ",%.1f,%.1f,1", c * 100.0, 2000.0 + c);
    s += buf;
  }
  if (trailing_comma) s += ",";
  return s + "\n";
}

TEST(Cad60, ReadsTheExampleFile) {
  const std::string path = SkeletonsDir() + "/cad60-format-example.txt";
  SKIP_WITHOUT(path);
  SkeletonReadStats stats;
  const auto seqs = ReadSkeletonFile(path, SkeletonFormat::kCad60, {}, &stats);
  ASSERT_EQ(seqs.size(), 1u);
  const SkeletonSequence& s = seqs[0];
  EXPECT_EQ(s.id, "cad60-format-example");
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.person, "");
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frame_number, (std::vector<long>{1, 2, 3}));
  ASSERT_EQ(s.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.time_s[0], 0.0);
  EXPECT_DOUBLE_EQ(s.time_s[2], 2.0 / 30.0);
  EXPECT_EQ(s.up_hint, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(stats.frames_read, 3);
  EXPECT_EQ(stats.frames_dropped, 0);
  EXPECT_TRUE(stats.warnings.empty());

  const Skeleton& f1 = s.frames[0];
  ExpectPosition(f1, Joint::kHead, 10.0, 520.0, 2500.0);
  ExpectPosition(f1, Joint::kNeck, 10.3, 310.0, 2504.8);
  ExpectPosition(f1, Joint::kTorso, 12.6, 110.0, 2509.6);
  ExpectPosition(f1, Joint::kLeftShoulder, -149.1, 300.0, 2509.4);
  ExpectPosition(f1, Joint::kRightElbow, 206.8, 40.0, 2493.8);
  ExpectPosition(f1, Joint::kRightKnee, 123.0, -500.0, 2518.0);
  ExpectPosition(f1, Joint::kLeftHand, -196.7, -230.0, 2477.8);
  ExpectPosition(f1, Joint::kRightHand, 228.6, -230.0, 2467.6);
  ExpectPosition(f1, Joint::kLeftFoot, -101.1, -880.0, 2547.4);
  ExpectPosition(f1, Joint::kRightFoot, 129.2, -880.0, 2537.2);
  ExpectPosition(s.frames[2], Joint::kHead, 13.0, 518.4, 2504.0);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(f1.confidence[j], 1.0f);
    EXPECT_EQ(s.frames[2].confidence[j], j == static_cast<int>(Joint::kRightHand) ? 0.0f : 1.0f)
        << geometry::JointName(static_cast<Joint>(j));
  }
  // Left joints have the smaller x, as in the model.
  EXPECT_LT(f1[Joint::kLeftShoulder].x(), f1[Joint::kRightShoulder].x());
}

TEST(Cad60, ValuePositionsAndTolerance) {
  TempDir dir;
  // No trailing comma on line 1, CRLF and trailing spaces on line 2, custom frame numbers.
  std::string l2 = Cad60Line(12);
  l2.insert(l2.size() - 1, "  \r");
  const std::string path = dir.Write("rec.txt", Cad60Line(10, false) + l2 + "END\r\n\n");
  const auto seqs = ReadSkeletonFile(path, SkeletonFormat::kCad60, {.fps = 10});
  ASSERT_EQ(seqs.size(), 1u);
  const SkeletonSequence& s = seqs[0];
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frame_number, (std::vector<long>{10, 12}));
  EXPECT_DOUBLE_EQ(s.time_s[1], 0.2);  // (12 - 10) / 10 Hz
  // CAD-60 order: 0 head, 3 left shoulder, 5 right shoulder, 8 left knee, 11 left hand,
  // 13 left foot, 14 right foot.
  ExpectPosition(s.frames[0], Joint::kHead, 10, 0, 2000);
  ExpectPosition(s.frames[0], Joint::kLeftShoulder, 40, 300, 2003);
  ExpectPosition(s.frames[0], Joint::kRightShoulder, 60, 500, 2005);
  ExpectPosition(s.frames[0], Joint::kLeftKnee, 90, 800, 2008);
  ExpectPosition(s.frames[0], Joint::kRightKnee, 110, 1000, 2010);
  ExpectPosition(s.frames[0], Joint::kLeftHand, 120, 1100, 2011);
  ExpectPosition(s.frames[0], Joint::kRightHand, 130, 1200, 2012);
  ExpectPosition(s.frames[1], Joint::kLeftFoot, 142, 1300, 2013);
  ExpectPosition(s.frames[1], Joint::kRightFoot, 152, 1400, 2014);
}

TEST(Cad60, WrongValueCountNamesLineAndFrame) {
  TempDir dir;
  std::string bad = Cad60Line(2);
  bad.erase(bad.rfind(",1,"), 2);  // drop one value
  const std::string path = dir.Write("x.txt", Cad60Line(1) + bad + "END\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(path, SkeletonFormat::kCad60); },
                                    {path + ":2: ", "frame 2", "170 values", "expected 171"}));
  const std::string extra = dir.Write("y.txt", Cad60Line(1) + Cad60Line(2).insert(2, "0,"));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(extra, SkeletonFormat::kCad60); },
                                    {extra + ":2: ", "172 values"}));
}

TEST(Cad60, BadNumberNamesLineFrameAndValue) {
  TempDir dir;
  const std::string path = dir.Write("x.txt", Cad60Line(1) + Cad60Line(2, true, "12.x") + "END\n");
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadSkeletonFile(path, SkeletonFormat::kCad60); },
      {path + ":2: ", "frame 2", "value 11", "head x", "'12.x' is not a number"}));
  const std::string frame = dir.Write("f.txt", "one" + Cad60Line(1).substr(1));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(frame, SkeletonFormat::kCad60); },
                                    {frame + ":1: ", "'one' is not a frame number"}));
  const std::string empty_field = dir.Write("e.txt", Cad60Line(1).replace(2, 12, " "));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(empty_field, SkeletonFormat::kCad60); },
                                    {empty_field + ":1: ", "value 1 (head R11): '' is not"}));
}

TEST(Cad60, EndLine) {
  TempDir dir;
  // Missing END: read, with a warning.
  const std::string no_end = dir.Write("a.txt", Cad60Line(1) + Cad60Line(2));
  SkeletonReadStats stats;
  EXPECT_EQ(ReadSkeletonFile(no_end, SkeletonFormat::kCad60, {}, &stats)[0].frames.size(), 2u);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find("no END line"), std::string::npos) << stats.warnings[0];
  // Content after END: error.
  const std::string after = dir.Write("b.txt", Cad60Line(1) + "END\n\n" + Cad60Line(2));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(after, SkeletonFormat::kCad60); },
                                    {after + ":4: ", "content after the END line (line 2)"}));
  // Only END: no frames.
  const std::string only_end = dir.Write("c.txt", "END\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(only_end, SkeletonFormat::kCad60); },
                                    {only_end, "no frames"}));
}

TEST(Cad60, FrameNumbersMustIncreaseAndConfidencesBeInRange) {
  TempDir dir;
  const std::string path = dir.Write("a.txt", Cad60Line(5) + Cad60Line(5) + "END\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(path, SkeletonFormat::kCad60); },
                                    {path + ":2: ", "frame 5 does not come after frame 5"}));
  std::string l = Cad60Line(1);
  l.replace(l.rfind(",1,"), 3, ",2,");  // right foot's position confidence
  const std::string conf = dir.Write("b.txt", l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(conf, SkeletonFormat::kCad60); },
                                    {conf + ":1: ", "right_foot position confidence", "[0, 1]"}));
}

TEST(Cad60, NanFrameIsDropped) {
  TempDir dir;
  const std::string path =
      dir.Write("a.txt", Cad60Line(1) + Cad60Line(2, true, "nan") + Cad60Line(3) + "END\n");
  SkeletonReadStats stats;
  const auto s = ReadSkeletonFile(path, SkeletonFormat::kCad60, {}, &stats)[0];
  EXPECT_EQ(s.frame_number, (std::vector<long>{1, 3}));
  EXPECT_DOUBLE_EQ(s.time_s[1], 2.0 / 30.0);
  EXPECT_EQ(stats.frames_read, 2);
  EXPECT_EQ(stats.frames_dropped, 1);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find(path + ":2: 1 of 3 frames dropped"), std::string::npos)
      << stats.warnings[0];
}

// ---- KARD ---------------------------------------------------------------------------------

TEST(Kard, MapsMirroredSidesAndParsesExponents) {
  TempDir dir;
  // Line i of a frame has x = 10 i; line 3 (KARD's "right shoulder") gets x = -100 in frame 0
  // and line 1 an exponent.
  std::string text = JointLines(2, 15, "%g %g %g\n");
  text.replace(0, text.find(' '), "-1.5113989E-4");
  const size_t l3 = text.find("30 0 1003");
  ASSERT_NE(l3, std::string::npos);
  text.replace(l3, 2, "-100");
  const std::string path = dir.Write("a01_s01_e01_realworld.txt", text);
  const auto seqs = ReadSkeletonFile(path, SkeletonFormat::kKard);
  ASSERT_EQ(seqs.size(), 1u);
  const SkeletonSequence& s = seqs[0];
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frame_number, (std::vector<long>{0, 1}));
  EXPECT_DOUBLE_EQ(s.time_s[1], 1.0 / 30.0);
  const Skeleton& f = s.frames[0];
  EXPECT_DOUBLE_EQ(f[Joint::kHead].x(), -1.5113989e-4);
  ExpectPosition(f, Joint::kLeftShoulder, -100, 0, 1003);  // KARD "right shoulder"
  ExpectPosition(s.frames[1], Joint::kLeftShoulder, 30, 1, 1003);
  // KARD line -> our joint.
  const std::map<Joint, int> line = {
      {Joint::kNeck, 2},          {Joint::kLeftElbow, 4},  {Joint::kLeftHand, 5},
      {Joint::kRightShoulder, 6}, {Joint::kRightElbow, 7}, {Joint::kRightHand, 8},
      {Joint::kTorso, 9},         {Joint::kLeftHip, 10},   {Joint::kLeftKnee, 11},
      {Joint::kLeftFoot, 12},     {Joint::kRightHip, 13},  {Joint::kRightKnee, 14},
      {Joint::kRightFoot, 15}};
  for (const auto& [j, l] : line) ExpectPosition(s.frames[1], j, 10.0 * l, 1, 1000 + l);
  for (float c : f.confidence) EXPECT_EQ(c, 1.0f);
}

TEST(Kard, ToleratesCrlfAndTrailingWhitespace) {
  TempDir dir;
  const std::string path = dir.Write("k.txt", JointLines(3, 15, " %g\t%g %g \r\n") + "\r\n\n");
  const auto s = ReadSkeletonFile(path, SkeletonFormat::kKard, {.fps = 15})[0];
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(s.time_s[2], 2.0 / 15.0);
  ExpectPosition(s.frames[2], Joint::kHead, 10, 2, 1001);
}

TEST(Kard, IncompleteLastFrameNamesFileFrameAndLine) {
  TempDir dir;
  const std::string text = JointLines(2, 15, "%g %g %g\n") + JointLines(1, 7, "%g %g %g\n");
  const std::string path = dir.Write("k.txt", text);
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadSkeletonFile(path, SkeletonFormat::kKard); },
      {path + ":31: ", "incomplete frame 2 (0-based, from line 31)", "7 of 15", "37 data lines"}));
}

TEST(Kard, BadValuesNameLineAndFrame) {
  TempDir dir;
  std::string text = JointLines(2, 15, "%g %g %g\n");
  const size_t l20 = text.find("50 1 1005");  // line 20 = frame 1, joint line 5
  text.replace(l20, 2, "5O");
  const std::string path = dir.Write("k.txt", text);
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { ReadSkeletonFile(path, SkeletonFormat::kKard); },
      {path + ":20: ", "frame 1 (0-based), joint line 5 of 15", "'5O' is not a number"}));
  std::string two = JointLines(1, 15, "%g %g %g\n");
  two.replace(two.find("20 0 1002"), 9, "20 0");
  const std::string p2 = dir.Write("k2.txt", two);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p2, SkeletonFormat::kKard); },
                                    {p2 + ":2: ", "2 values, expected 3"}));
  const std::string p3 = dir.Write("k3.txt", "1 2 3 4\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p3, SkeletonFormat::kKard); },
                                    {p3 + ":1: ", "4 values, expected 3"}));
  const std::string p4 = dir.Write("k4.txt", "1 2 3\n\n" + JointLines(1, 14, "%g %g %g\n"));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p4, SkeletonFormat::kKard); },
                                    {p4 + ":2: ", "empty line"}));
}

TEST(Kard, NonFiniteFramesAreDroppedAndCounted) {
  TempDir dir;
  std::string text = JointLines(4, 15, "%g %g %g\n");
  text.replace(text.find("40 1 1004"), 2, "NaN");        // frame 1
  text.replace(text.find("150 2 1015"), 3, "Infinity");  // frame 2
  const std::string path = dir.Write("k.txt", text);
  SkeletonReadStats stats;
  stats.frames_read = 5;  // adds to what is there
  const auto s = ReadSkeletonFile(path, SkeletonFormat::kKard, {}, &stats)[0];
  EXPECT_EQ(s.frame_number, (std::vector<long>{0, 3}));
  EXPECT_DOUBLE_EQ(s.time_s[1], 3.0 / 30.0);
  EXPECT_EQ(stats.frames_read, 7);
  EXPECT_EQ(stats.frames_dropped, 2);
  ASSERT_EQ(stats.warnings.size(), 1u);  // one per file
  EXPECT_NE(stats.warnings[0].find(path + ":16: 2 of 4 frames dropped"), std::string::npos)
      << stats.warnings[0];
  EXPECT_NE(stats.warnings[0].find("first: frame 1"), std::string::npos) << stats.warnings[0];
  // First frame dropped: times count from the first kept frame.
  std::string first = JointLines(3, 15, "%g %g %g\n");
  first.replace(0, 2, "-inf");
  const auto s2 = ReadSkeletonFile(dir.Write("k2.txt", first), SkeletonFormat::kKard, {}, &stats);
  EXPECT_EQ(s2[0].frame_number, (std::vector<long>{1, 2}));
  EXPECT_DOUBLE_EQ(s2[0].time_s[0], 0.0);
}

TEST(Kard, AllDroppedOrEmptyFileIsAnError) {
  TempDir dir;
  const std::string ok = dir.Write("ok.txt", JointLines(2, 15, "%g %g %g\n"));
  std::string all_nan;
  for (int i = 0; i < 30; ++i) all_nan += "nan 1 2\n";
  const std::string p = dir.Write("all.txt", all_nan);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p, SkeletonFormat::kKard); },
                                    {p, "no frames", "all 2 frames have non-finite"}));
  const std::string empty = dir.Write("e.txt", "");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(empty, SkeletonFormat::kKard); },
                                    {empty, "no frames"}));
  const std::string blank = dir.Write("b.txt", " \r\n\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(blank, SkeletonFormat::kFlorence); },
                                    {blank, "no frames"}));
  EXPECT_TRUE(ThrowsWith<IoError>(
      [&] { ReadSkeletonFile(dir.File("missing.txt"), SkeletonFormat::kKard); }, {"missing.txt"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { ReadSkeletonFile(ok, SkeletonFormat::kKard, {.fps = -1}); }, {"frame rate"}));
}

// ---- Florence -----------------------------------------------------------------------------

TEST(Florence, ParsesWholeNumbersAndTrailingSpaces) {
  TempDir dir;
  std::string text = JointLines(2, 15, "%.16e %.16e %.16e \n");
  // Line 6 (left wrist) of frame 0 as the files write whole numbers.
  const size_t l6 = text.find("6.0000000000000000e+01");
  ASSERT_NE(l6, std::string::npos);
  text.replace(l6, text.find('\n', l6) - l6, "395. 2904. -12. ");
  const std::string path = dir.Write("a02_s1_id7.txt", text);
  const auto s = ReadSkeletonFile(path, SkeletonFormat::kFlorence)[0];
  ASSERT_EQ(s.frames.size(), 2u);
  ExpectPosition(s.frames[0], Joint::kLeftHand, 395, 2904, -12);  // wrist -> hand
  ExpectPosition(s.frames[0], Joint::kTorso, 30, 0, 1003);        // spine
  ExpectPosition(s.frames[1], Joint::kLeftShoulder, 40, 1, 1004);
  ExpectPosition(s.frames[1], Joint::kRightShoulder, 70, 1, 1007);
  ExpectPosition(s.frames[1], Joint::kRightHand, 90, 1, 1009);
  ExpectPosition(s.frames[1], Joint::kLeftHip, 100, 1, 1010);
  ExpectPosition(s.frames[1], Joint::kLeftFoot, 120, 1, 1012);  // ankle -> foot
  ExpectPosition(s.frames[1], Joint::kRightHip, 130, 1, 1013);
  ExpectPosition(s.frames[1], Joint::kRightFoot, 150, 1, 1015);
}

// ---- UTKinect -----------------------------------------------------------------------------

TEST(Utkinect, ConvertsMetresAndMapsTwentyJoints) {
  TempDir dir;
  // Line i: x = 10 i mm written in metres.
  const std::string path =
      dir.Write("a05_s02_e01.txt", JointLines(2, 20, "%.6f %.6f %.6f \n", 0.001));
  const auto s = ReadSkeletonFile(path, SkeletonFormat::kUtkinect)[0];
  ASSERT_EQ(s.frames.size(), 2u);
  const std::map<Joint, int> line = {
      {Joint::kTorso, 2},         {Joint::kNeck, 3},        {Joint::kHead, 4},
      {Joint::kLeftShoulder, 5},  {Joint::kLeftElbow, 6},   {Joint::kLeftHand, 8},
      {Joint::kRightShoulder, 9}, {Joint::kRightElbow, 10}, {Joint::kRightHand, 12},
      {Joint::kLeftHip, 13},      {Joint::kLeftKnee, 14},   {Joint::kLeftFoot, 16},
      {Joint::kRightHip, 17},     {Joint::kRightKnee, 18},  {Joint::kRightFoot, 20}};
  ASSERT_EQ(line.size(), static_cast<size_t>(kJointCount));
  for (const auto& [j, l] : line) ExpectPosition(s.frames[1], j, 10.0 * l, 1, 1000 + l);
  // 20 lines per frame: 30 lines is an incomplete second frame.
  const std::string bad = dir.Write("b.txt", JointLines(1, 30, "%.6f %.6f %.6f \n", 0.001));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(bad, SkeletonFormat::kUtkinect); },
                                    {bad + ":21: ", "incomplete frame 1", "10 of 20"}));
}

TEST(Utkinect, NonFiniteUnusedJointDropsTheFrame) {
  TempDir dir;
  std::string text = JointLines(2, 20, "%.6f %.6f %.6f \n", 0.001);
  text.replace(0, 8, "nan");  // HipCenter of frame 0, not kept
  SkeletonReadStats stats;
  const auto s = ReadSkeletonFile(dir.Write("u.txt", text), SkeletonFormat::kUtkinect, {}, &stats);
  EXPECT_EQ(s[0].frame_number, (std::vector<long>{1}));
  EXPECT_EQ(stats.frames_dropped, 1);
}

// ---- Data sets from folders ---------------------------------------------------------------

TEST(SkeletonDataset, LabelsFromFileNames) {
  TempDir dir;
  const std::string frame = JointLines(1, 15, "%g %g %g\n");
  dir.Write("a16_s10_e01_realworld.txt", frame);
  dir.Write("a15_s03_e02_realworld.txt", frame + frame);
  dir.Write("README.md", "# not data\n");
  dir.Write("notes.txt", "not data\n");
  dir.Write("a15_s03_e02.txt", frame);  // a UTKinect name, not a KARD one
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard);
  ASSERT_EQ(ds.sequences.size(), 2u);
  EXPECT_EQ(ds.sequences[0].id, "a15_s03_e02_realworld");  // sorted by name
  EXPECT_EQ(ds.sequences[0].person, "s03");
  EXPECT_EQ(ds.sequences[0].activity, "phone_call");
  EXPECT_EQ(ds.sequences[0].source, dir.File("a15_s03_e02_realworld.txt"));
  EXPECT_EQ(ds.sequences[1].person, "s10");
  EXPECT_EQ(ds.sequences[1].activity, "drink");
  EXPECT_EQ(ds.stats.frames_read, 3);
  EXPECT_TRUE(ds.stats.warnings.empty());

  TempDir fl;
  fl.Write("a02_s1_id7.txt", frame);
  fl.Write("a08_s10_id200.txt", frame);
  fl.Write("a05_s4_id90.txt", frame);
  const SkeletonDataset f = LoadSkeletonDataset(fl.path(), SkeletonFormat::kFlorence);
  ASSERT_EQ(f.sequences.size(), 3u);
  EXPECT_EQ(f.sequences[0].id, "a02_s1_id7");
  EXPECT_EQ(f.sequences[0].person, "s01");
  EXPECT_EQ(f.sequences[0].activity, "drink_from_bottle");
  EXPECT_EQ(f.sequences[1].activity, "tight_lace");
  EXPECT_EQ(f.sequences[1].person, "s04");
  EXPECT_EQ(f.sequences[2].activity, "read_watch");
  EXPECT_EQ(f.sequences[2].person, "s10");

  TempDir ut;
  const std::string uframe = JointLines(1, 20, "%.6f %.6f %.6f \n", 0.001);
  ut.Write("a05_s02_e01.txt", uframe);
  ut.Write("a09_s07_e02.txt", uframe);
  const SkeletonDataset u = LoadSkeletonDataset(ut.path(), SkeletonFormat::kUtkinect);
  ASSERT_EQ(u.sequences.size(), 2u);
  EXPECT_EQ(u.sequences[0].activity, "carry");
  EXPECT_EQ(u.sequences[1].activity, "wave_hands");
  EXPECT_EQ(u.sequences[1].person, "s07");

  // A single file.
  const SkeletonDataset one =
      LoadSkeletonDataset(ut.File("a09_s07_e02.txt"), SkeletonFormat::kUtkinect);
  ASSERT_EQ(one.sequences.size(), 1u);
  EXPECT_EQ(one.sequences[0].activity, "wave_hands");
  // A single file whose name does not fit: unknown labels, a warning.
  const SkeletonDataset other =
      LoadSkeletonDataset(dir.File("a15_s03_e02.txt"), SkeletonFormat::kKard);
  ASSERT_EQ(other.sequences.size(), 1u);
  EXPECT_EQ(other.sequences[0].person, "");
  EXPECT_EQ(other.sequences[0].activity, "");
  ASSERT_EQ(other.stats.warnings.size(), 1u);
  EXPECT_NE(other.stats.warnings[0].find("person and activity unknown"), std::string::npos);
}

// CAD-60 as its authors distribute it: data1 ... data4, each with <id>.txt recordings and
// activityLabel.txt (`id,activity,...`), images in sub-folders of their own.
void WriteCad60Folder(const TempDir& dir, const std::string& folder,
                      const std::vector<std::pair<std::string, std::string>>& recordings,
                      bool with_labels = true) {
  std::filesystem::create_directories(dir.File(folder + "/images"));
  std::string labels;
  for (const auto& [id, activity] : recordings) {
    dir.Write(folder + "/" + id + ".txt", Cad60Line(1) + Cad60Line(2) + "END\n");
    labels += id + "," + activity + ",\n";
  }
  dir.Write(folder + "/images/RGB_1.png", "not a skeleton");
  if (with_labels) dir.Write(folder + "/activityLabel.txt", labels);
}

TEST(SkeletonDataset, Cad60AsDistributed) {
  TempDir dir;
  WriteCad60Folder(dir, "data1",
                   {{"0512172825", "talking on the phone"}, {"0512173312", "cooking (chopping)"}});
  WriteCad60Folder(dir, "data2", {{"0510160858", "Working on computer"}});
  dir.Write("data2/0510999999.txt", Cad60Line(1) + "END\n");  // not in activityLabel.txt
  dir.Write("README.md", "# CAD-60\n");
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60);
  ASSERT_EQ(ds.sequences.size(), 3u);
  EXPECT_EQ(ds.sequences[0].id, "0512172825");  // data1 first, then by name
  EXPECT_EQ(ds.sequences[0].person, "person1");
  EXPECT_EQ(ds.sequences[0].activity, "talking_on_the_phone");
  EXPECT_EQ(ds.sequences[1].activity, "cooking_chopping");
  EXPECT_EQ(ds.sequences[2].id, "0510160858");
  EXPECT_EQ(ds.sequences[2].person, "person2");
  EXPECT_EQ(ds.sequences[2].activity, "working_on_computer");
  EXPECT_EQ(ds.sequences[2].source, dir.File("data2/0510160858.txt"));
  EXPECT_EQ(ds.stats.frames_read, 6);
  ASSERT_EQ(ds.stats.warnings.size(), 1u);
  EXPECT_NE(ds.stats.warnings[0].find("0510999999.txt: skipped: no row in activityLabel.txt"),
            std::string::npos)
      << ds.stats.warnings[0];
  // One data folder alone, and one recording beside its activityLabel.txt.
  const SkeletonDataset one = LoadSkeletonDataset(dir.File("data2"), SkeletonFormat::kCad60);
  ASSERT_EQ(one.sequences.size(), 1u);
  EXPECT_EQ(one.sequences[0].person, "person2");
  const SkeletonDataset file =
      LoadSkeletonDataset(dir.File("data1/0512173312.txt"), SkeletonFormat::kCad60);
  ASSERT_EQ(file.sequences.size(), 1u);
  EXPECT_EQ(file.sequences[0].activity, "cooking_chopping");
}

TEST(SkeletonDataset, Cad60LayoutErrorsNameThePath) {
  TempDir dir;
  WriteCad60Folder(dir, "data1", {{"0512172825", "still"}});
  WriteCad60Folder(dir, "data3", {{"0511121410", "random"}}, /*with_labels=*/false);
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60); },
      {dir.File("data3"), "a CAD-60 data folder without its activityLabel.txt"}));
  TempDir missing;
  WriteCad60Folder(missing, "data1", {{"0512172825", "still"}});
  missing.Write("data1/activityLabel.txt", "0512172825,still,\n\n0599999999,random,\n");
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadSkeletonDataset(missing.path(), SkeletonFormat::kCad60); },
      {missing.File("data1/activityLabel.txt") + ":3:", "recording 0599999999.txt does not exist",
       missing.File("data1")}));
  missing.Write("data1/activityLabel.txt", "0512172825,still,\n0512172825,random\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(missing.path(), SkeletonFormat::kCad60); },
                            {"activityLabel.txt:2:", "listed twice (also line 1)"}));
  missing.Write("data1/activityLabel.txt", "0512172825\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(missing.path(), SkeletonFormat::kCad60); },
                            {"activityLabel.txt:1:", "no activity for recording '0512172825'"}));
  TempDir empty;
  std::filesystem::create_directories(empty.File("data1"));
  empty.Write("data1/activityLabel.txt", "");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(empty.path(), SkeletonFormat::kCad60); },
                            {empty.path(), "no cad60 data files"}));
}

TEST(SkeletonDataset, LabelsCsvNamesFilesInSubFolders) {
  TempDir dir;
  std::filesystem::create_directories(dir.File("person1"));
  std::filesystem::create_directories(dir.File("person2/day2"));
  dir.Write("person1/a01_still_1.txt", Cad60Line(1) + "END\n");
  dir.Write("person2/day2/a13_talking_2.txt", Cad60Line(1) + Cad60Line(2) + "END\n");
  dir.Write("person2/unlabelled.txt", Cad60Line(1) + "END\n");
  const std::string csv =
      dir.Write("labels.csv",
                "file,person,activity\n"
                "person1/a01_still_1.txt,person1,still\n"
                "person2/day2/a13_talking_2.txt,person2,talking_on_the_phone\n");
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60, csv);
  ASSERT_EQ(ds.sequences.size(), 2u);
  EXPECT_EQ(ds.sequences[0].id, "a01_still_1");
  EXPECT_EQ(ds.sequences[0].person, "person1");
  EXPECT_EQ(ds.sequences[1].id, "a13_talking_2");
  EXPECT_EQ(ds.sequences[1].activity, "talking_on_the_phone");
  ASSERT_EQ(ds.stats.warnings.size(), 1u);
  EXPECT_NE(ds.stats.warnings[0].find("unlabelled.txt: skipped"), std::string::npos);
  // A row naming a file that is not there: the CSV's path and line, and the file.
  const std::string bad = dir.Write("bad.csv",
                                    "file,person,activity\n"
                                    "person1/a01_still_1.txt,person1,still\n"
                                    "person3/a02.txt,person3,still\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60, bad); },
                            {bad + ":3:", "file person3/a02.txt does not exist in " + dir.path()}));
  // The same name in two sub-folders: ids clash.
  dir.Write("person2/a01_still_1.txt", Cad60Line(1) + "END\n");
  const std::string twice = dir.Write("twice.csv",
                                      "file,person,activity\n"
                                      "person1/a01_still_1.txt,person1,still\n"
                                      "person2/a01_still_1.txt,person2,still\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60, twice); },
                            {"sequence id 'a01_still_1'", "ids must be unique"}));
}

TEST(SkeletonDataset, SubFoldersAreRead) {
  TempDir dir;
  const std::string frame = JointLines(1, 15, "%g %g %g\n");
  std::filesystem::create_directories(dir.File("s01"));
  std::filesystem::create_directories(dir.File("s02"));
  dir.Write("s02/a16_s02_e01_realworld.txt", frame);
  dir.Write("s01/a15_s01_e01_realworld.txt", frame);
  dir.Write("a14_s03_e01_realworld.txt", frame);
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard);
  ASSERT_EQ(ds.sequences.size(), 3u);
  EXPECT_EQ(ds.sequences[0].id, "a14_s03_e01_realworld");  // by path: the top file first
  EXPECT_EQ(ds.sequences[1].id, "a15_s01_e01_realworld");
  EXPECT_EQ(ds.sequences[2].id, "a16_s02_e01_realworld");
  EXPECT_EQ(ds.sequences[2].person, "s02");
}

TEST(SkeletonDataset, FolderErrors) {
  TempDir dir;
  dir.Write("README.md", "# nothing\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard); },
                            {dir.path(), "no kard data files", "aAA_sSS_eEE_realworld.txt"}));
  dir.Write("a19_s01_e01_realworld.txt", JointLines(1, 15, "%g %g %g\n"));
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard); },
                                    {"a19_s01_e01_realworld.txt", "activity number 19"}));
  EXPECT_TRUE(ThrowsWith<IoError>(
      [&] { LoadSkeletonDataset(dir.File("nope"), SkeletonFormat::kKard); }, {"nope"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [&] { LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60); }, {"labels CSV"}));
}

// ---- Labels CSV ---------------------------------------------------------------------------

TEST(SkeletonLabels, Cad60LayoutHappyPath) {
  TempDir dir;
  const std::string data = dir.path() + "/data1";
  MakeDirs(data);
  const std::string rec = Cad60Line(1) + Cad60Line(2) + "END\n";
  AtomicWriteFile(data + "/0512172825.txt", rec);
  AtomicWriteFile(data + "/0512164529.txt", rec);
  AtomicWriteFile(data + "/0512165243.txt", rec);
  AtomicWriteFile(data + "/activityLabel.txt", "0512172825,brushing teeth,\nEND\n");
  const std::string csv = dir.Write("labels.csv",
                                    "file,person,activity\r\n"
                                    "0512172825.txt, p1 ,brushing_teeth\r\n"
                                    "\n"
                                    "./0512164529.txt,p1,talking_on_phone\n" +
                                        data + "/0512165243.txt,p2,drinking_water\n");
  const SkeletonDataset ds = LoadSkeletonDataset(data, SkeletonFormat::kCad60, csv);
  ASSERT_EQ(ds.sequences.size(), 3u);
  EXPECT_EQ(ds.sequences[0].id, "0512164529");
  EXPECT_EQ(ds.sequences[0].activity, "talking_on_phone");
  EXPECT_EQ(ds.sequences[1].id, "0512165243");
  EXPECT_EQ(ds.sequences[1].person, "p2");
  EXPECT_EQ(ds.sequences[2].id, "0512172825");
  EXPECT_EQ(ds.sequences[2].person, "p1");  // trimmed
  EXPECT_EQ(ds.sequences[2].activity, "brushing_teeth");
  EXPECT_EQ(ds.stats.frames_read, 6);
  // CAD-60's own activityLabel.txt is a label file, not a recording; with a CSV it is not read.
  EXPECT_TRUE(ds.stats.warnings.empty()) << ds.stats.warnings[0];

  // A single file with the CSV.
  const SkeletonDataset one =
      LoadSkeletonDataset(data + "/0512164529.txt", SkeletonFormat::kCad60, csv);
  ASSERT_EQ(one.sequences.size(), 1u);
  EXPECT_EQ(one.sequences[0].activity, "talking_on_phone");
}

TEST(SkeletonLabels, OverridesFileNameLabels) {
  TempDir dir;
  dir.Write("a14_s01_e01_realworld.txt", JointLines(1, 15, "%g %g %g\n"));
  const std::string csv = dir.Write("l.csv",
                                    "file,person,activity\na14_s01_e01_realworld.txt,"
                                    "alice,stroll\n");
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard, csv);
  ASSERT_EQ(ds.sequences.size(), 1u);
  EXPECT_EQ(ds.sequences[0].person, "alice");
  EXPECT_EQ(ds.sequences[0].activity, "stroll");
}

TEST(SkeletonLabels, Errors) {
  TempDir dir;
  dir.Write("a.txt", Cad60Line(1) + "END\n");
  dir.Write("b.txt", Cad60Line(1) + "END\n");
  dir.Write("c.csv", "not data\n");
  const auto load = [&](const std::string& csv) {
    LoadSkeletonDataset(dir.path(), SkeletonFormat::kCad60, csv);
  };
  const std::string unknown = dir.Write("u.csv", "file,person,activity\na.txt,p,x\nz.txt,p,y\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { load(unknown); }, {unknown + ":3: ", "z.txt does not exist in"}));
  const std::string dup =
      dir.Write("d.csv", "file,person,activity\na.txt,p,x\nb.txt,p,x\n./a.txt,q,y\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(dup); },
                                    {dup + ":4: ", "a.txt is named twice (also line 2)"}));
  const std::string cols = dir.Write("k.csv", "file,person,activity\na.txt,p\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(cols); }, {cols + ":2: ", "2 columns"}));
  const std::string empty = dir.Write("e.csv", "file,person,activity\na.txt, ,x\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(empty); }, {empty + ":2: ", "empty person"}));
  const std::string act = dir.Write("f.csv", "file,person,activity\na.txt,p,\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(act); }, {act + ":2: ", "empty activity"}));
  const std::string header = dir.Write("h.csv", "file,subject,activity\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(header); }, {header + ":1: ", "header"}));
  const std::string not_data = dir.Write("n.csv", "file,person,activity\nc.csv,p,x\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { load(not_data); }, {not_data + ":2: ", "not a cad60 data file"}));
  // Every file skipped.
  const std::string none = dir.Write("none.csv", "file,person,activity\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { load(none); }, {"every file was skipped"}));
}

// ---- hsm skeleton log ---------------------------------------------------------------------

std::vector<SkeletonSequence> TwoTracks() {
  std::vector<SkeletonSequence> v(2);
  v[0].id = "p1";
  v[0].person = "alice";
  v[0].activity = "drink";
  v[0].t0_s = 1700000000.0;  // a Unix time; steps of 1/4 s are exact
  v[1].id = "track \"2\"";
  v[1].t0_s = 0;
  for (int k = 0; k < 2; ++k) {
    SkeletonSequence& s = v[k];
    s.source = "mem";
    for (int i = 0; i < 4 + k; ++i) {
      Skeleton sk;
      for (int j = 0; j < kJointCount; ++j) {
        sk.position_mm[j] = Eigen::Vector3d(j / 3.0 + i, -0.1 * j - k, 2500.123456789 + j * 1e-7);
        sk.confidence[j] = j % 3 == 0 ? 0.7f : (j % 3 == 1 ? 0.0f : 1.0f);
      }
      sk.position_mm[0].x() = -0.0;
      s.frames.push_back(sk);
      s.time_s.push_back(k == 0 ? 0.25 * i : i / 30.0);
      s.frame_number.push_back(100 + 2 * i);
    }
  }
  return v;
}

TEST(HsmSkeletonLog, RoundTrips) {
  TempDir dir;
  const auto in = TwoTracks();
  const std::string path = dir.File("skeletons.jsonl");
  WriteSkeletonLog(path, in);
  EXPECT_EQ(dir.List(), std::vector<std::string>{"skeletons.jsonl"});  // no temporary left
  const std::string text = ReadTextFile(path);
  EXPECT_EQ(text.rfind("{\"format\":\"hsm.skeletons\"", 0), 0u) << text.substr(0, 80);
  SkeletonReadStats stats;
  const auto out = ReadSkeletonFile(path, SkeletonFormat::kHsm, {}, &stats);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(stats.frames_read, 9);
  for (size_t k = 0; k < 2; ++k) {
    const SkeletonSequence& a = in[k];
    const SkeletonSequence& b = out[k];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.source, path);
    EXPECT_EQ(b.person, a.person);
    EXPECT_EQ(b.activity, a.activity);
    EXPECT_EQ(b.t0_s, a.t0_s);
    EXPECT_EQ(b.time_s, a.time_s);
    EXPECT_EQ(b.frame_number, a.frame_number);
    EXPECT_EQ(b.up_hint, Eigen::Vector3d(0, 1, 0));
    ASSERT_EQ(b.frames.size(), a.frames.size());
    for (size_t i = 0; i < a.frames.size(); ++i) {
      EXPECT_EQ(b.frames[i].position_mm, a.frames[i].position_mm) << k << " " << i;
      EXPECT_EQ(b.frames[i].confidence, a.frames[i].confidence) << k << " " << i;
    }
    EXPECT_TRUE(std::signbit(b.frames[0].position_mm[0].x()));  // -0.0 stays -0.0
  }
  // A folder of logs.
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kHsm);
  ASSERT_EQ(ds.sequences.size(), 2u);
  EXPECT_EQ(ds.sequences[0].person, "alice");
}

TEST(HsmSkeletonLog, ReadsInterleavedTracksAndDropsNulls) {
  TempDir dir;
  const std::string joints = [] {
    std::string s = "[";
    for (int j = 0; j < kJointCount; ++j) s += std::string(j ? "," : "") + "[1,2,3,1]";
    return s + "]";
  }();
  std::string nulls = joints;
  nulls.replace(1, 9, "[null,2,3,1]");
  const std::string path = dir.Write(
      "log.jsonl",
      "{\"format\":\"hsm.skeletons\",\"version\":1,\"units\":\"mm\",\"joints\":[\"head\",\"neck\","
      "\"torso\",\"left_shoulder\",\"left_elbow\",\"left_hand\",\"right_shoulder\","
      "\"right_elbow\",\"right_hand\",\"left_hip\",\"left_knee\",\"left_foot\",\"right_hip\","
      "\"right_knee\",\"right_foot\"]}\r\n"
      "{\"t\":10.5,\"track\":\"b\",\"frame\":1,\"joints\":" +
          nulls +
          "}\n"
          "{\"t\":10,\"track\":\"a\",\"frame\":0,\"joints\":" +
          joints +
          "}\n"
          "\n"
          "{\"t\":11,\"track\":\"b\",\"frame\":2,\"joints\":" +
          joints +
          "}\n"
          "{\"t\":12,\"track\":\"b\",\"frame\":3,\"joints\":" +
          joints + "}\n");
  SkeletonReadStats stats;
  const auto seqs = ReadSkeletonFile(path, SkeletonFormat::kHsm, {}, &stats);
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0].id, "b");  // order of first appearance
  EXPECT_EQ(seqs[0].frame_number, (std::vector<long>{2, 3}));
  EXPECT_EQ(seqs[0].t0_s, 11.0);  // first kept t
  EXPECT_EQ(seqs[0].time_s, (std::vector<double>{0, 1}));
  EXPECT_EQ(seqs[1].id, "a");
  ExpectPosition(seqs[1].frames[0], Joint::kRightFoot, 1, 2, 3);
  EXPECT_EQ(stats.frames_read, 3);
  EXPECT_EQ(stats.frames_dropped, 1);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find(path + ":2: 1 of 4 frames dropped"), std::string::npos)
      << stats.warnings[0];
}

class HsmLogErrors : public ::testing::Test {
 protected:
  // A valid log of `n` frames of track "p" at t = 0, 1, ...; returns the lines.
  std::vector<std::string> Lines(int n) {
    std::vector<SkeletonSequence> v(1);
    v[0].id = "p";
    for (int i = 0; i < n; ++i) {
      v[0].frames.emplace_back();
      v[0].time_s.push_back(i);
    }
    const std::string path = dir_.File("ok.jsonl");
    WriteSkeletonLog(path, v);
    std::vector<std::string> lines;
    const std::string text = ReadTextFile(path);
    size_t pos = 0;
    while (pos < text.size()) {
      const size_t e = text.find('\n', pos);
      lines.push_back(text.substr(pos, e - pos));
      pos = e + 1;
    }
    return lines;
  }
  std::string Write(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return dir_.Write("bad.jsonl", s);
  }
  static void Replace(std::string* s, const std::string& from, const std::string& to) {
    const size_t p = s->find(from);
    ASSERT_NE(p, std::string::npos) << from << " in " << *s;
    s->replace(p, from.size(), to);
  }
  TempDir dir_;
};

TEST_F(HsmLogErrors, UnknownKey) {
  auto l = Lines(2);
  Replace(&l[2], "{\"t\"", "{\"speed\":3,\"t\"");
  const std::string p = Write(l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p, SkeletonFormat::kHsm); },
                                    {p + ":3: ", "unknown key 'speed'"}));
  l = Lines(1);
  Replace(&l[0], "\"units\"", "\"fps\":30,\"units\"");
  const std::string h = Write(l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(h, SkeletonFormat::kHsm); },
                                    {h + ":1: ", "unknown key 'fps' in the header"}));
}

TEST_F(HsmLogErrors, DecreasingTime) {
  auto l = Lines(3);
  Replace(&l[3], "\"t\":2.0", "\"t\":0.5");
  const std::string p = Write(l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p, SkeletonFormat::kHsm); },
                                    {p + ":4: ", "track 'p'", "goes backwards", "line 3"}));
}

TEST_F(HsmLogErrors, WrongJointCount) {
  auto l = Lines(2);
  Replace(&l[1], "[0.0,0.0,0.0,1.0],", "");
  const std::string p = Write(l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p, SkeletonFormat::kHsm); },
                                    {p + ":2: ", "joints has 14 entries, expected 15"}));
  l = Lines(2);
  Replace(&l[2], "[0.0,0.0,0.0,1.0]", "[0.0,0.0,1.0]");
  const std::string q = Write(l);
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(q, SkeletonFormat::kHsm); },
                                    {q + ":3: ", "joints[0] (head) must be [x, y, z, conf]"}));
}

TEST_F(HsmLogErrors, OtherRecordErrors) {
  const auto check = [&](int line, const std::string& from, const std::string& to,
                         const std::vector<std::string>& parts) {
    auto l = Lines(2);
    Replace(&l[static_cast<size_t>(line - 1)], from, to);
    const std::string p = Write(l);
    std::vector<std::string> all = {p + ":" + std::to_string(line) + ": "};
    all.insert(all.end(), parts.begin(), parts.end());
    EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(p, SkeletonFormat::kHsm); }, all));
  };
  check(2, "\"frame\":0,", "", {"missing key 'frame'"});
  check(2, "\"frame\":0", "\"frame\":-1", {"frame must be an integer >= 0"});
  check(3, "\"track\":\"p\"", "\"track\":\"\"", {"track must be a non-empty string"});
  check(3, "\"track\":\"p\"", "\"track\":\"p\",\"person\":\"bob\"", {"person 'bob' differs"});
  check(2, "1.0]", "1.5]", {"conf must be a number in [0, 1]"});
  check(2, "{\"t\"", "{\"t\":", {"not valid JSON"});
  check(1, "\"hsm.skeletons\"", "\"hsm.observations\"", {"hsm.skeletons"});
  check(1, "\"mm\"", "\"m\"", {"units must be \"mm\""});
  check(1, "\"head\",", "", {"header: joints must be"});
  // Only the header: no frames.
  const std::string h = Write({Lines(1)[0]});
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { ReadSkeletonFile(h, SkeletonFormat::kHsm); }, {h, "no frames"}));
  // No header.
  const std::string n = Write({Lines(1)[1]});
  EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadSkeletonFile(n, SkeletonFormat::kHsm); },
                                    {n + ":1: ", "header"}));
}

TEST(HsmSkeletonLog, WriterRejectsWhatCannotBeRead) {
  TempDir dir;
  const std::string path = dir.File("s.jsonl");
  auto v = TwoTracks();
  v[1].id = v[0].id;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { WriteSkeletonLog(path, v); }, {"duplicate id"}));
  v = TwoTracks();
  v[0].frames[1].position_mm[3].y() = std::nan("");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { WriteSkeletonLog(path, v); },
                                    {"'p1'", "frame 1", "left_shoulder position is not finite"}));
  v = TwoTracks();
  v[0].time_s[2] = 0.1;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { WriteSkeletonLog(path, v); }, {"goes backwards"}));
  v = TwoTracks();
  v[1].time_s.pop_back();
  EXPECT_TRUE(ThrowsWith<DataError>([&] { WriteSkeletonLog(path, v); }, {"4 times for 5 frames"}));
  EXPECT_TRUE(dir.List().empty());  // nothing written
}

// ---- Real data ----------------------------------------------------------------------------

double HeadAboveLowerFoot(const Skeleton& s) {
  return s[Joint::kHead].y() - std::min(s[Joint::kLeftFoot].y(), s[Joint::kRightFoot].y());
}

TEST(RealSkeletons, Kard) {
  const std::string dir = SkeletonsDir() + "/kard";
  SKIP_WITHOUT(dir + "/a01_s01_e01_realworld.txt");
  const auto start = std::chrono::steady_clock::now();
  const SkeletonDataset ds = LoadSkeletonDataset(dir, SkeletonFormat::kKard);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("KARD: %zu sequences, %ld frames in %.0f ms\n", ds.sequences.size(),
              ds.stats.frames_read, ms);
  EXPECT_EQ(ds.sequences.size(), 540u);
  EXPECT_EQ(ds.stats.frames_read, 63630);
  EXPECT_EQ(ds.stats.frames_dropped, 0);
  EXPECT_TRUE(ds.stats.warnings.empty());
  std::set<std::string> persons, activities;
  long frames = 0, left_smaller = 0;
  std::vector<double> walk_heights;
  for (const auto& s : ds.sequences) {
    persons.insert(s.person);
    activities.insert(s.activity);
    frames += static_cast<long>(s.frames.size());
    EXPECT_GE(s.frames.size(), 42u) << s.id;
    EXPECT_LE(s.frames.size(), 310u) << s.id;
    for (const auto& f : s.frames)
      left_smaller += f[Joint::kLeftShoulder].x() < f[Joint::kRightShoulder].x();
    if (s.activity == "walk") walk_heights.push_back(HeadAboveLowerFoot(s.frames[0]));
  }
  EXPECT_EQ(frames, 63630);
  EXPECT_EQ(persons.size(), 10u);
  EXPECT_TRUE(persons.count("s01") && persons.count("s10"));
  EXPECT_EQ(activities.size(), 18u);
  EXPECT_TRUE(activities.count("phone_call") && activities.count("horizontal_arm_wave"));
  EXPECT_GE(static_cast<double>(left_smaller), 0.95 * static_cast<double>(frames));

  const SkeletonSequence& walk = ds.sequences[13 * 30];  // a14_s01_e01
  ASSERT_EQ(walk.id, "a14_s01_e01_realworld");
  EXPECT_EQ(walk.activity, "walk");
  EXPECT_EQ(walk.person, "s01");
  const double h = HeadAboveLowerFoot(walk.frames[0]);
  EXPECT_GT(h, 1300);
  EXPECT_LT(h, 1700);
  ASSERT_EQ(walk_heights.size(), 30u);
  std::sort(walk_heights.begin(), walk_heights.end());
  EXPECT_GT(walk_heights[15], 1300);  // median (README: 1,517)
  EXPECT_LT(walk_heights[15], 1700);

  // The README's exponent value: a02_s05_e03 line 566 = frame 37, line 11 of the frame (KARD
  // "right knee" = our left knee): `-1.5113989E-4 -385.0724 2851.7573`.
  const SkeletonSequence& e = ds.sequences[30 + 4 * 3 + 2];
  ASSERT_EQ(e.id, "a02_s05_e03_realworld");
  ASSERT_GT(e.frames.size(), 37u);
  ExpectPosition(e.frames[37], Joint::kLeftKnee, -1.5113989e-4, -385.0724, 2851.7573);
}

// Persons, activities, frames, and frames whose left shoulder has the smaller x.
struct DatasetSummary {
  std::set<std::string> persons, activities;
  long frames = 0, left_smaller = 0;
};
DatasetSummary Summarise(const SkeletonDataset& ds) {
  DatasetSummary d;
  for (const auto& s : ds.sequences) {
    d.persons.insert(s.person);
    d.activities.insert(s.activity);
    for (const auto& f : s.frames) {
      ++d.frames;
      d.left_smaller += f[Joint::kLeftShoulder].x() < f[Joint::kRightShoulder].x();
    }
  }
  return d;
}

TEST(RealSkeletons, Florence) {
  const std::string dir = SkeletonsDir() + "/florence";
  SKIP_WITHOUT(dir + "/a01_s1_id1.txt");
  const SkeletonDataset ds = LoadSkeletonDataset(dir, SkeletonFormat::kFlorence);
  EXPECT_EQ(ds.sequences.size(), 215u);
  EXPECT_EQ(ds.stats.frames_read, 3802);
  EXPECT_EQ(ds.stats.frames_dropped, 0);
  const DatasetSummary d = Summarise(ds);
  EXPECT_EQ(d.persons.size(), 10u);
  EXPECT_EQ(d.activities.size(), 9u);
  EXPECT_TRUE(d.activities.count("drink_from_bottle"));
  EXPECT_GE(static_cast<double>(d.left_smaller), 0.95 * static_cast<double>(d.frames));
}

TEST(RealSkeletons, Utkinect) {
  const std::string dir = SkeletonsDir() + "/utkinect";
  SKIP_WITHOUT(dir + "/a01_s01_e01.txt");
  const SkeletonDataset ds = LoadSkeletonDataset(dir, SkeletonFormat::kUtkinect);
  EXPECT_EQ(ds.sequences.size(), 200u);
  EXPECT_EQ(ds.stats.frames_read, 6244);
  EXPECT_EQ(ds.stats.frames_dropped, 0);
  for (const auto& s : ds.sequences) {
    for (const auto& f : s.frames) {
      // Millimetres: z from 0.74 m to 4 m.
      EXPECT_GT(f[Joint::kTorso].z(), 500);
      EXPECT_LT(f[Joint::kTorso].z(), 4500);
    }
  }
  const DatasetSummary d = Summarise(ds);
  EXPECT_EQ(d.persons.size(), 10u);
  EXPECT_EQ(d.activities.size(), 10u);
  EXPECT_TRUE(d.activities.count("wave_hands") && d.activities.count("carry"));
  EXPECT_GE(static_cast<double>(d.left_smaller), 0.95 * static_cast<double>(d.frames));
}

}  // namespace
}  // namespace hsm::io

namespace hsm::io {
namespace {

TEST(SkeletonLabelsCsv, AcceptsAUtf8ByteOrderMark) {
  hsm::testing::TempDir dir;
  std::string frame;
  for (int j = 0; j < 15; ++j)
    frame += std::to_string(10 * j) + " " + std::to_string(-j) + " 2500\n";
  dir.Write("a14_s01_e01_realworld.txt", frame);
  const std::string csv = dir.Write("labels.csv",
                                    "\xEF\xBB\xBF"
                                    "file,person,activity\na14_s01_e01_realworld.txt,p7,stroll\n");
  const SkeletonDataset ds = LoadSkeletonDataset(dir.path(), SkeletonFormat::kKard, csv);
  ASSERT_EQ(ds.sequences.size(), 1u);
  EXPECT_EQ(ds.sequences[0].person, "p7");
  EXPECT_EQ(ds.sequences[0].activity, "stroll");
}

TEST(SkeletonLog, NanLiteralErrorSaysToWriteNull) {
  hsm::testing::TempDir dir;
  const std::string path =
      dir.Write("t.jsonl",
                "{\"format\": \"hsm.skeletons\", \"version\": 1, \"units\": \"mm\", \"joints\": "
                "[\"head\", \"neck\", \"torso\", \"left_shoulder\", \"left_elbow\", \"left_hand\", "
                "\"right_shoulder\", \"right_elbow\", \"right_hand\", \"left_hip\", \"left_knee\", "
                "\"left_foot\", \"right_hip\", \"right_knee\", \"right_foot\"]}\n"
                "{\"t\": 0, \"track\": \"a\", \"frame\": 0, \"joints\": [[NaN, 0, 0, 1]]}\n");
  EXPECT_TRUE(hsm::testing::ThrowsWith<DataError>(
      [&] { ReadSkeletonFile(path, SkeletonFormat::kHsm); }, {"t.jsonl", "null"}));
}

}  // namespace
}  // namespace hsm::io
