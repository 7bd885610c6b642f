#include "hsm/io/group_dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::io {
namespace {

using testing::DataDir;
using testing::TempDir;
using testing::ThrowsWith;

std::string GroupsDir() { return DataDir() + "/groups"; }

#define SKIP_WITHOUT_GROUP_DATA()                                      \
  do {                                                                 \
    if (!std::filesystem::exists(GroupsDir()))                         \
      GTEST_SKIP() << "group data not found at " << GroupsDir()        \
                   << " (set HSM_DATA to the folder holding groups/)"; \
  } while (false)

// A sequence folder `name` under `dir` with the given files ("" = no such file).
std::string MakeSequence(const TempDir& dir, const std::string& name, const std::string& features,
                         const std::string& groundtruth = "", const std::string& settings = "") {
  const std::filesystem::path p = std::filesystem::path(dir.path()) / name;
  std::filesystem::create_directories(p);
  dir.Write(name + "/features.txt", features);
  if (!groundtruth.empty()) dir.Write(name + "/groundtruth.txt", groundtruth);
  if (!settings.empty()) dir.Write(name + "/settings.json", settings);
  return p.string();
}

const char kFeatures[] =
    "frame 1\n"
    "1 100 200 0\n"
    "2 200.5 200 3.14159265359\n"
    "3 -50 1e2 4.71238898038\n"
    "frame 2\n"
    "\n"
    "frame 5\r\n"
    "2\t10 20   1.57079632679  \r\n"
    "7 0 0 0\n";

TEST(GroupDataset, ReadsFeaturesGroundTruthAndSettings) {
  TempDir dir;
  const std::string seq = MakeSequence(dir, "s1", kFeatures,
                                       "frame 1\n"
                                       "2 1\n"
                                       "frame 5\n"
                                       "7 2 9\n",
                                       "{\"gcff\": {\"stride\": 50, \"mdl\": 8000}}");
  const GroupSequence s = ReadGroupSequence(seq);
  EXPECT_EQ(s.name, "s1");
  EXPECT_EQ(s.dir, seq);
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frames[0].t, 1);
  EXPECT_EQ(s.frames[1].t, 2);
  EXPECT_EQ(s.frames[2].t, 5);
  ASSERT_EQ(s.frames[0].people.size(), 3u);
  EXPECT_EQ(s.frames[0].people[1].id, 2);
  EXPECT_DOUBLE_EQ(s.frames[0].people[1].x_m, 2.005);  // centimetres to metres
  EXPECT_DOUBLE_EQ(s.frames[0].people[1].y_m, 2.0);
  EXPECT_DOUBLE_EQ(s.frames[0].people[1].theta_rad, 3.14159265359);
  EXPECT_DOUBLE_EQ(s.frames[0].people[2].x_m, -0.5);
  EXPECT_DOUBLE_EQ(s.frames[0].people[2].y_m, 1.0);
  EXPECT_TRUE(s.frames[1].people.empty());   // an empty frame is fine
  ASSERT_EQ(s.frames[2].people.size(), 2u);  // tabs, extra spaces, CRLF
  EXPECT_DOUBLE_EQ(s.frames[2].people[0].x_m, 0.1);
  // Ground truth: sorted members; a member absent from the frame is kept and counted.
  EXPECT_TRUE(s.frames[0].annotated);
  EXPECT_FALSE(s.frames[1].annotated);
  EXPECT_TRUE(s.frames[2].annotated);
  EXPECT_EQ(s.frames[0].groups, (std::vector<std::vector<int>>{{1, 2}}));
  EXPECT_EQ(s.frames[2].groups, (std::vector<std::vector<int>>{{2, 7, 9}}));
  EXPECT_EQ(s.frames[0].missing_members, 0);
  EXPECT_EQ(s.frames[2].missing_members, 1);
  EXPECT_EQ(s.Detections(), 5);
  EXPECT_EQ(s.AnnotatedFrames(), 2);
  EXPECT_EQ(s.GroundTruthGroups(), 2);
  EXPECT_EQ(s.MissingMembers(), 1);
  EXPECT_EQ(s.settings["gcff"]["mdl"], 8000);
}

TEST(GroupDataset, GroundTruthAndSettingsAreOptional) {
  TempDir dir;
  const GroupSequence s = ReadGroupSequence(MakeSequence(dir, "plain", kFeatures));
  EXPECT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.AnnotatedFrames(), 0);
  EXPECT_TRUE(s.settings.is_null());
}

TEST(GroupDataset, UnitOption) {
  TempDir dir;
  GroupReadOptions o;
  o.unit_m = 1.0;
  const GroupSequence s = ReadGroupSequence(MakeSequence(dir, "m", "frame 0\n1 2.5 -3 0\n"), o);
  EXPECT_DOUBLE_EQ(s.frames[0].people[0].x_m, 2.5);
  o.unit_m = 0;
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { ReadGroupSequence(dir.path() + "/m", o); }, {"unit_m", "0"}));
  o.unit_m = 0.01;
  o.max_abs_position_m = -1;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ReadGroupSequence(dir.path() + "/m", o); },
                                      {"max_abs_position_m"}));
}

struct BadCase {
  const char* name;
  const char* features;
  const char* groundtruth;  // "" = none
  std::vector<std::string> message;
};

TEST(GroupDataset, RejectsMalformedInputNamingFileAndLine) {
  const std::vector<BadCase> cases = {
      {"person before frame",
       "1 0 0 0\nframe 1\n",
       "",
       {"features.txt:1:", "before the first 'frame <t>'"}},
      {"frame without t", "frame\n", "", {"features.txt:1:", "'frame <t>'"}},
      {"frame t not an integer", "frame 1.5\n", "", {"features.txt:1:", "integer frame t", "1.5"}},
      {"frame with two values", "frame 1 2\n", "", {"features.txt:1:", "'frame <t>'"}},
      {"too few values", "frame 1\n1 0 0\n", "", {"features.txt:2:", "frame 1", "4 values"}},
      {"too many values", "frame 1\n1 0 0 0 0\n", "", {"features.txt:2:", "(4 values), got 5"}},
      {"id not an integer", "frame 1\nx 0 0 0\n", "", {"features.txt:2:", "person id", "'x'"}},
      {"id with a fraction", "frame 1\n1.5 0 0 0\n", "", {"features.txt:2:", "person id"}},
      {"x not a number", "frame 1\n1 abc 0 0\n", "", {"features.txt:2:", "number for x", "abc"}},
      {"trailing junk", "frame 1\n1 0 0 0rad\n", "", {"features.txt:2:", "theta"}},
      {"nan", "frame 1\n1 nan 0 0\n", "", {"features.txt:2:", "x must be finite", "nan"}},
      {"inf", "frame 1\n1 0 0 inf\n", "", {"features.txt:2:", "theta must be finite"}},
      {"overflow", "frame 1\n1 0 1e999 0\n", "", {"features.txt:2:", "y must be finite"}},
      {"absurd position", "frame 1\n1 5e7 0 0\n", "", {"features.txt:2:", "absurd"}},
      {"theta in degrees", "frame 1\n1 0 0 90\n", "", {"features.txt:2:", "theta 90", "2 pi"}},
      {"duplicate id",
       "frame 3\n1 0 0 0\n1 5 5 0\n",
       "",
       {"features.txt:3:", "frame 3", "id 1 appears twice"}},
      {"repeated t", "frame 1\nframe 1\n", "", {"features.txt:2:", "repeats"}},
      {"decreasing t", "frame 2\nframe 1\n", "", {"features.txt:2:", "out of order", "t = 1"}},
      {"gt frame not in features",
       "frame 1\n1 0 0 0\n2 1 1 0\n",
       "frame 1\n1 2\nframe 4\n",
       {"groundtruth.txt:3:", "frame 4", "no frame in features.txt"}},
      {"gt group before frame",
       "frame 1\n",
       "1 2\n",
       {"groundtruth.txt:1:", "before the first 'frame <t>'"}},
      {"gt id listed twice in a group",
       "frame 1\n1 0 0 0\n2 1 1 0\n",
       "frame 1\n1 2 1\n",
       {"groundtruth.txt:2:", "id 1 is listed twice"}},
      {"gt id in two groups",
       "frame 1\n",
       "frame 1\n1 2\n3 2\n",
       {"groundtruth.txt:3:", "id 2 is listed twice"}},
      {"gt singleton", "frame 1\n", "frame 1\n5\n", {"groundtruth.txt:2:", "at least 2 members"}},
      {"gt id not an integer", "frame 1\n", "frame 1\n1 b\n", {"groundtruth.txt:2:", "'b'"}},
      {"gt repeated t",
       "frame 1\nframe 2\n",
       "frame 2\nframe 2\n",
       {"groundtruth.txt:2:", "repeats"}},
      {"gt out of order",
       "frame 1\nframe 2\n",
       "frame 2\nframe 1\n",
       {"groundtruth.txt:2:", "out of order"}},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const std::string seq = MakeSequence(dir, "bad", c.features, c.groundtruth);
    EXPECT_TRUE(ThrowsWith<DataError>([&] { ReadGroupSequence(seq); }, c.message)) << c.name;
  }
}

TEST(GroupDataset, MissingFeaturesIsAnIoError) {
  TempDir dir;
  EXPECT_TRUE(
      ThrowsWith<IoError>([&] { ReadGroupSequence(dir.path()); }, {"features.txt", "no such"}));
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadGroupSequences(dir.File("nope")); }, {"not a folder"}));
}

TEST(GroupDataset, BadSettingsJsonIsADataError) {
  TempDir dir;
  const std::string seq = MakeSequence(dir, "s", "frame 1\n", "", "{not json");
  EXPECT_THROW(ReadGroupSequence(seq), DataError);
}

TEST(GroupDataset, LoadsSequencesRecursivelySortedByRelativeName) {
  TempDir dir;
  MakeSequence(dir, "synth", "frame 1\n1 0 0 0\n");
  MakeSequence(dir, "gdet/s2", "frame 1\n");
  MakeSequence(dir, "gdet/s10", "frame 1\n");
  MakeSequence(dir, "coffeebreak/seq1", "frame 1\n");
  std::filesystem::create_directories(dir.path() + "/empty/deeper");
  dir.Write("README.md", "not a sequence");
  const auto seqs = LoadGroupSequences(dir.path());
  std::vector<std::string> names;
  for (const auto& s : seqs) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"coffeebreak/seq1", "gdet/s10", "gdet/s2", "synth"}));
  // A sequence folder itself is one sequence named by its base name.
  const auto one = LoadGroupSequences(dir.path() + "/gdet/s2/");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "s2");
  // Nothing to load.
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadGroupSequences(dir.path() + "/empty"); },
                                    {"no group sequence"}));
}

// The README table of ../shared/data/groups.
TEST(GroupDatasetRealData, CountsMatchTheReadme) {
  SKIP_WITHOUT_GROUP_DATA();
  struct Expected {
    long frames, detections, gt_frames, gt_groups, missing;
  };
  const std::map<std::string, Expected> expected = {
      {"coffeebreak/seq1", {90, 909, 45, 125, 0}}, {"coffeebreak/seq2", {74, 898, 74, 260, 0}},
      {"gdet/s1", {132, 455, 132, 156, 3}},        {"gdet/s2", {115, 365, 115, 115, 1}},
      {"gdet/s3", {79, 375, 79, 77, 2}},           {"gdet/s5", {17, 32, 17, 16, 0}},
      {"gdet/s6", {60, 245, 60, 27, 14}},          {"synth", {100, 900, 100, 260, 0}},
  };
  const auto seqs = LoadGroupSequences(GroupsDir());
  ASSERT_EQ(seqs.size(), expected.size());
  for (const auto& s : seqs) {
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(expected.count(s.name));
    const Expected& e = expected.at(s.name);
    EXPECT_EQ(static_cast<long>(s.frames.size()), e.frames);
    EXPECT_EQ(s.Detections(), e.detections);
    EXPECT_EQ(s.AnnotatedFrames(), e.gt_frames);
    EXPECT_EQ(s.GroundTruthGroups(), e.gt_groups);
    EXPECT_EQ(s.MissingMembers(), e.missing);
    EXPECT_TRUE(s.settings.contains("gcff"));
    for (const auto& f : s.frames)
      for (const auto& p : f.people) {
        EXPECT_GE(p.theta_rad, 0.0);
        EXPECT_LT(p.theta_rad, 6.2832);
        EXPECT_LT(std::abs(p.x_m), 10.0);  // metres: the sets span a few metres
        EXPECT_LT(std::abs(p.y_m), 10.0);
      }
  }
  // Coffee Break seq1 is annotated for t = 1..45 only; every GDet sequence starts empty.
  const GroupSequence& cb1 = seqs[0];
  EXPECT_TRUE(cb1.frames[44].annotated);
  EXPECT_EQ(cb1.frames[44].t, 45);
  EXPECT_FALSE(cb1.frames[45].annotated);
  for (const auto& s : seqs) {
    if (s.name.rfind("gdet/", 0) == 0) {
      EXPECT_TRUE(s.frames[0].people.empty()) << s.name;
    }
  }
}

}  // namespace
}  // namespace hsm::io
