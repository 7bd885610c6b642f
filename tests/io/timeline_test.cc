#include "hsm/io/timeline.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"
#include "hsm/core/labels.h"

namespace hsm::io {
namespace {

using testing::DataDir;
using testing::TempDir;
using testing::ThrowsWith;

const std::vector<std::string> kArubaActivities = {
    "None",         "Bed_to_Toilet", "Eating",           "Enter_Home",
    "Housekeeping", "Leave_Home",    "Meal_Preparation", "Relax",
    "Resperate",    "Sleeping",      "Wash_Dishes",      "Work"};

// ---- Real data ----------------------------------------------------------------------------

std::string ArubaDir() { return DataDir() + "/timelines/aruba"; }

#define SKIP_WITHOUT_ARUBA()                                                   \
  do {                                                                         \
    if (!std::filesystem::exists(ArubaDir() + "/activity.min"))                \
      GTEST_SKIP() << "Aruba data not found at " << ArubaDir()                 \
                   << " (set HSM_DATA to the folder holding timelines/aruba)"; \
  } while (false)

TEST(ArubaTimeline, LoadsTheRealData) {
  SKIP_WITHOUT_ARUBA();
  const Timeline t = LoadTimeline(ArubaDir());
  EXPECT_EQ(t.minutes(), 161280);
  EXPECT_EQ(t.days(), 112);
  ASSERT_EQ(t.location.size(), t.activity.size());
  EXPECT_EQ(t.activity_names, kArubaActivities);  // trimmed
  ASSERT_TRUE(t.none_activity.has_value());
  EXPECT_EQ(*t.none_activity, 0);
  ASSERT_EQ(t.location_names.size(), 10u);
  EXPECT_EQ(t.location_names[0], "Master_Bedroom");
  EXPECT_EQ(t.location_names[9], "Outside");

  // Minute counts of the data's README.
  std::array<long, 12> activity_minutes{};
  for (int a : t.activity) ++activity_minutes.at(a);
  const std::array<long, 12> expected_activity = {55036, 259,   1614, 26,    670, 25,
                                                  5738,  45450, 37,   50426, 343, 1656};
  EXPECT_EQ(activity_minutes, expected_activity);
  EXPECT_EQ(activity_minutes[9], 50426);  // Sleeping

  std::array<long, 10> location_minutes{};
  for (int l : t.location) ++location_minutes.at(l);  // 0-based: file value - 1
  const std::array<long, 10> expected_location = {55645, 4936, 57999, 8847,  1506,
                                                  6147,  3309, 243,   22648, 0};
  EXPECT_EQ(location_minutes, expected_location);
  EXPECT_EQ(location_minutes[0], 55645);  // file value 1
}

TEST(ArubaTimeline, LoadsTheConfusionMatrix) {
  SKIP_WITHOUT_ARUBA();
  const auto m = LoadMatrix(ArubaDir() + "/confusion.matrix", 12);
  ASSERT_EQ(m.size(), 12u);
  for (const auto& row : m) {
    ASSERT_EQ(row.size(), 12u);
    EXPECT_NEAR(std::accumulate(row.begin(), row.end(), 0.0), 1.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(m[0][0], 1.0);
  EXPECT_NEAR(m[1][1], 0.988 / 0.998, 1e-12);  // row 1 sums to 0.998 in the file
}

TEST(ArubaTimeline, OfficeContextMappingLoadsAgainstArubaNames) {
  SKIP_WITHOUT_ARUBA();
  const Timeline t = LoadTimeline(ArubaDir());
  const LabelMapping m = LoadLabelMapping(
      std::string(HSM_SOURCE_DIR) + "/datasets/aruba/office-contexts.yaml", t.activity_names);
  EXPECT_EQ(m.to, LabelSet::OfficeContexts());
  ASSERT_EQ(m.index.size(), t.activity_names.size());
  EXPECT_EQ(m.index[*t.none_activity], -1);
}

// ---- The repository's mapping file, without the data ----------------------------------------

TEST(OfficeContextMapping, MapsEveryArubaActivity) {
  const LabelMapping m = LoadLabelMapping(
      std::string(HSM_SOURCE_DIR) + "/datasets/aruba/office-contexts.yaml", kArubaActivities);
  const LabelSet office = LabelSet::OfficeContexts();
  ASSERT_EQ(m.to, office);
  auto to = [&](const std::string& activity) {
    for (size_t i = 0; i < kArubaActivities.size(); ++i)
      if (kArubaActivities[i] == activity)
        return m.index[i] < 0 ? "(excluded)" : office.name(m.index[i]);
    return std::string("(unknown activity)");
  };
  EXPECT_EQ(to("None"), "(excluded)");
  EXPECT_EQ(to("Sleeping"), "napping");
  EXPECT_EQ(to("Relax"), "relaxed");
  EXPECT_EQ(to("Work"), "concentrating");
  EXPECT_EQ(to("Eating"), "relaxed");
  EXPECT_EQ(to("Meal_Preparation"), "neutral");
  EXPECT_EQ(to("Wash_Dishes"), "neutral");
  EXPECT_EQ(to("Housekeeping"), "neutral");
  EXPECT_EQ(to("Enter_Home"), "neutral");
  EXPECT_EQ(to("Leave_Home"), "neutral");
  EXPECT_EQ(to("Bed_to_Toilet"), "tired");
  EXPECT_EQ(to("Resperate"), "relaxed");
}

// ---- LoadTimeline on small files ------------------------------------------------------------

class TimelineFiles : public ::testing::Test {
 protected:
  // A valid three-minute timeline; tests overwrite single files.
  void SetUp() override {
    dir_.Write("activity.names", "None\nWork           \nSleeping  \n");
    dir_.Write("location.names", "Office\nBedroom\n");
    dir_.Write("activity.min", "0\n1\n2\n");
    dir_.Write("location.min", "1\n1\n2\n");
  }
  TempDir dir_;
};

TEST_F(TimelineFiles, LoadsAndConverts) {
  const Timeline t = LoadTimeline(dir_.path());
  EXPECT_EQ(t.dir, dir_.path());
  EXPECT_EQ(t.activity_names, (std::vector<std::string>{"None", "Work", "Sleeping"}));
  EXPECT_EQ(t.location_names, (std::vector<std::string>{"Office", "Bedroom"}));
  EXPECT_EQ(t.activity, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t.location, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(t.none_activity, 0);
  EXPECT_EQ(t.minutes(), 3);
  EXPECT_EQ(t.days(), 1);
}

TEST_F(TimelineFiles, AcceptsCrLfAndNoFinalNewline) {
  dir_.Write("activity.names", "Work\r\nSleeping\r\n\r\n");
  dir_.Write("activity.min", "0\r\n1\r\n 1");
  const Timeline t = LoadTimeline(dir_.path());
  EXPECT_EQ(t.activity_names, (std::vector<std::string>{"Work", "Sleeping"}));
  EXPECT_EQ(t.activity, (std::vector<int>{0, 1, 1}));
  EXPECT_FALSE(t.none_activity.has_value());
}

TEST_F(TimelineFiles, DifferentLengthsNameBothFiles) {
  dir_.Write("location.min", "1\n1\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); },
                                    {"activity.min", "location.min", "3", "2"}));
}

TEST_F(TimelineFiles, ActivityIdBeyondNames) {
  dir_.Write("activity.names", "None\nWork\n");
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { LoadTimeline(dir_.path()); },
      {"activity.min:3:", "activity.names", "names file has fewer names than ids"}));
}

TEST_F(TimelineFiles, LocationValueBeyondNames) {
  dir_.Write("location.min", "1\n3\n2\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); },
                                    {"location.min:2:", "names file has fewer names than ids"}));
}

TEST_F(TimelineFiles, LocationZero) {
  dir_.Write("location.min", "1\n0\n2\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); },
                                    {"location.min:2:", "location value 0"}));
}

TEST_F(TimelineFiles, JunkLines) {
  for (const std::string junk : {"abc", "1.5", "-1", "12x", "1 2", "99999999999"}) {
    SCOPED_TRACE(junk);
    dir_.Write("activity.min", "0\n" + junk + "\n1\n");
    EXPECT_TRUE(
        ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"activity.min:2:", "integer"}));
  }
}

TEST_F(TimelineFiles, EmptyLine) {
  dir_.Write("location.min", "1\n1\n\n2\n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"location.min:3:", "empty line"}));
  dir_.Write("location.min", "1\n1\n2\n\n");  // a blank line at the end is a line too
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"location.min:4:"}));
}

TEST_F(TimelineFiles, EmptyFiles) {
  dir_.Write("activity.min", "");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"activity.min", "empty"}));
  dir_.Write("activity.min", "0\n1\n2\n");
  dir_.Write("location.names", "\n \n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"location.names", "empty"}));
}

TEST_F(TimelineFiles, BadNames) {
  dir_.Write("activity.names", "None\n\nWork\nSleeping\n");
  EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); },
                                    {"activity.names:2:", "empty line"}));
  dir_.Write("activity.names", "None\nWork\nWork \n");
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { LoadTimeline(dir_.path()); }, {"activity.names:3:", "twice"}));
}

TEST_F(TimelineFiles, MissingFileIsIoError) {
  std::filesystem::remove(dir_.File("location.min"));
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadTimeline(dir_.path()); }, {"location.min"}));
}

// ---- LoadMatrix ---------------------------------------------------------------------------

TEST(LoadMatrix, ReadsAndRenormalisesRows) {
  TempDir dir;
  const std::string p = dir.Write("m.txt", "0.5 0.49\n\n 0.25\t0.75 \n");
  const auto m = LoadMatrix(p, 2);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0][0], 0.5 / 0.99, 1e-15);
  EXPECT_NEAR(m[0][0] + m[0][1], 1.0, 1e-15);
  EXPECT_EQ(m[1], (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(LoadMatrix(dir.Write("e.txt", "1e0 0\n0 1"), 2)[0][0], 1.0);
}

TEST(LoadMatrix, Errors) {
  TempDir dir;
  struct Case {
    const char* content;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"1 0\n0 1 0\n", {"m.txt:2:", "3 values, expected 2"}},
      {"1 0\n", {"m.txt:1:", "end of file after 1 rows"}},
      {"1 0\n0 1\n0.5 0.5\n", {"m.txt:3:", "more than 2 rows"}},
      {"1 0\n1.1 -0.1\n", {"m.txt:2:", "-0.1"}},
      {"1 0\nnan 1\n", {"m.txt:2:", "finite"}},
      {"1 0\n0 inf\n", {"m.txt:2:", "finite"}},
      {"1 0\n0 x\n", {"m.txt:2:", "not a number"}},
      {"1 0\n0.5 0.4\n", {"m.txt:2:", "sum to 0.9"}},
      {"", {"m.txt", "end of file after 0 rows"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.content);
    const std::string p = dir.Write("m.txt", c.content);
    EXPECT_TRUE(ThrowsWith<DataError>([&] { LoadMatrix(p, 2); }, c.parts));
  }
  EXPECT_TRUE(ThrowsWith<IoError>([&] { LoadMatrix(dir.File("none.txt"), 2); }, {"none.txt"}));
}

// ---- LoadLabelMapping ---------------------------------------------------------------------

const std::vector<std::string> kFrom = {"None", "Work", "Sleeping"};

std::string Mapping(const std::string& map, const std::string& extra = "") {
  return "format: hsm.label-mapping\nversion: 1\nlabels: [concentrating, napping]\n" + extra +
         "map:\n" + map;
}

TEST(LoadLabelMapping, Maps) {
  TempDir dir;
  const std::string p =
      dir.Write("m.yaml", Mapping("  Sleeping: napping\n  None: null\n  Work: concentrating\n"));
  const LabelMapping m = LoadLabelMapping(p, kFrom);
  EXPECT_EQ(m.to.names(), (std::vector<std::string>{"concentrating", "napping"}));
  EXPECT_EQ(m.index, (std::vector<int>{-1, 0, 1}));
  // ~ and an empty value are null too.
  EXPECT_EQ(LoadLabelMapping(
                dir.Write("n.yaml", Mapping("  None: ~\n  Work:\n  Sleeping: napping\n")), kFrom)
                .index,
            (std::vector<int>{-1, -1, 1}));
}

TEST(LoadLabelMapping, Errors) {
  TempDir dir;
  struct Case {
    std::string content;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {Mapping("  None: null\n  Work: concentrating\n  Sleeping: sleepy\n"),
       {"m.yaml", "map.Sleeping", "sleepy", "not in labels"}},
      {Mapping("  None: null\n  Work: concentrating\n  Sleeping: napping\n  Eating: napping\n"),
       {"m.yaml", "map.Eating", "unknown source label"}},
      {Mapping("  None: null\n  Work: concentrating\n"),
       {"m.yaml", "map", "'Sleeping'", "not mapped"}},
      {Mapping("  None: null\n  Work: concentrating\n  Sleeping: napping\n", "colour: red\n"),
       {"m.yaml", "colour", "unknown key"}},
      {Mapping("  None: null\n  Work: [concentrating]\n  Sleeping: napping\n"),
       {"m.yaml", "map.Work", "target label name or null"}},
      {"format: hsm.labels\nversion: 1\nlabels: [a]\nmap: {}\n", {"m.yaml", "format"}},
      {"format: hsm.label-mapping\nversion: 2\nlabels: [a]\nmap: {}\n", {"m.yaml", "version"}},
      {"format: hsm.label-mapping\nversion: 1\nlabels: [a, a]\nmap: {}\n",
       {"m.yaml", "labels", "twice"}},
      {"format: hsm.label-mapping\nversion: 1\nlabels: [a]\n", {"m.yaml", "map", "missing"}},
      {"format: hsm.label-mapping\nversion: 1\nlabels: [a]\nmap: [a]\n", {"m.yaml", "map"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.content);
    const std::string p = dir.Write("m.yaml", c.content);
    EXPECT_TRUE(ThrowsWith<ConfigError>([&] { LoadLabelMapping(p, kFrom); }, c.parts));
  }
}

}  // namespace
}  // namespace hsm::io
