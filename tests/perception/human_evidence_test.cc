#include "hsm/perception/human_evidence.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using hsm::testing::ThrowsWith;

// prefix + i (built with append: GCC 12 warns falsely about "literal" + std::string).
std::string Id(const char* prefix, int i) { return std::string(prefix).append(std::to_string(i)); }

HumanEvidenceOptions Everyone() {
  HumanEvidenceOptions o;
  o.nearby_radius_m = std::numeric_limits<double>::infinity();
  return o;
}

TEST(HumanEvidence, MeetingRowsAreOrderlyAndTheirOrdMatchesFig4_14) {
  // Two rows of four across a meeting table facing each other (Fig. 4-14(d)): N_line 2, ord 14.
  std::vector<ScenePerson> people;
  for (int i = 0; i < 4; ++i) {
    people.push_back({Id("a", i), 1.0 * i, 0.0, M_PI / 2});
    people.push_back({Id("b", i), 1.0 * i, 1.5, -M_PI / 2});
  }
  const auto ev = ComputeHumanEvidence(people, {}, nullptr, Everyone());
  ASSERT_EQ(ev.size(), 8u);
  for (const auto& e : ev) {
    EXPECT_EQ(e.nearby, 8);
    EXPECT_EQ(e.lines, 2);
    EXPECT_TRUE(e.exact);
    EXPECT_NEAR(e.ord, 14.0, 1e-12);
    // Each person's best partner is the one opposite, 1.5 m away and facing them.
    EXPECT_NEAR(e.mprox, std::exp(-0.5 * 1.5 * 1.5), 1e-9);
    EXPECT_TRUE(e.objects.empty());
  }
}

TEST(HumanEvidence, NearbyRegionStopsAtTheRadiusAndAtWalls) {
  // A 10 x 4 m room of 0.1 m cells with a wall at x = 5 m.
  std::vector<int8_t> cells(100 * 40, grid::OccupancyGrid::kFree);
  for (int iy = 0; iy < 40; ++iy) cells[iy * 100 + 50] = grid::OccupancyGrid::kOccupied;
  const grid::OccupancyGrid occ(100, 40, 0.1, {0, 0, 0}, cells);
  // A facing pair either side of the wall, and a third person far away on the left.
  const std::vector<ScenePerson> people{
      {"l", 4.55, 2.0, 0.0}, {"r", 5.55, 2.0, M_PI}, {"far", 0.5, 2.0, 0.0}};
  HumanEvidenceOptions o;
  o.nearby_radius_m = 3.0;
  const auto open = ComputeHumanEvidence(people, {}, nullptr, o);
  EXPECT_EQ(open[0].nearby, 2);  // "far" is 4 m away
  EXPECT_NEAR(open[0].mprox, std::exp(-0.5), 1e-9);
  const auto walled = ComputeHumanEvidence(people, {}, &occ, o);
  EXPECT_EQ(walled[0].nearby, 1);
  EXPECT_EQ(walled[0].mprox, 0.0);  // alone in NR: nobody to interact with
  EXPECT_EQ(walled[0].lines, 1);
  EXPECT_EQ(walled[0].ord, 0.0);  // C(1, 2) = 0
}

TEST(HumanEvidence, ObjectEvidenceIsEquation2_12) {
  // A person at the origin facing +x; a monitor 0.5 m ahead facing back at them, a second one
  // behind them, a bottle (no orientation) 1 m ahead, and a monitor beyond R.
  const std::vector<ScenePerson> people{{"p", 0, 0, 0.0}};
  const std::vector<SceneObject> objects{{"monitor", 0.5, 0, M_PI},
                                         {"monitor", -0.5, 0, 0.0},
                                         {"drink", 1.0, 0, std::nullopt},
                                         {"monitor", 10, 0, M_PI}};
  HumanEvidenceOptions o;
  const auto ev = ComputeHumanEvidence(people, objects, nullptr, o);
  const geometry::ProximityOptions& po = o.proximity;
  const double ahead = geometry::Proximity(geometry::Pose2{0, 0, 0}, {0.5, 0, M_PI}, po);
  const double behind = geometry::Proximity(geometry::Pose2{0, 0, 0}, {-0.5, 0, 0}, po);
  EXPECT_NEAR(ev[0].objects.at("monitor"), ahead + behind, 1e-12);
  EXPECT_GT(ahead, 100 * behind);
  EXPECT_NEAR(ev[0].objects.at("drink"), std::exp(-0.5), 1e-12);  // eq. 2.4
  // The highest proximity over the people in NR counts, once per instance.
  const std::vector<ScenePerson> two{{"p", 0, 0, 0.0}, {"q", 1.5, 0, M_PI}};
  const auto ev2 = ComputeHumanEvidence(two, {{"drink", 1.0, 0, std::nullopt}}, nullptr, o);
  EXPECT_NEAR(ev2[0].objects.at("drink"), std::exp(-0.5 * 0.25), 1e-12);  // q is 0.5 m away
}

TEST(HumanEvidence, BadInputIsAClearError) {
  HumanEvidenceOptions o;
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ComputeHumanEvidence({{"a", 0, 0, 0.0}, {"a", 1, 0, 0.0}}, {}, nullptr, o);
      },
      {"person id 'a' appears twice"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        ComputeHumanEvidence({{"a", NAN, 0, 0.0}}, {}, nullptr, o);
      },
      {"non-finite"}));
  EXPECT_TRUE(ComputeHumanEvidence({}, {}, nullptr, o).empty());
  o.nearby_radius_m = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { o.Check(); }, {"nearby_radius_m"}));
}

TEST(HumanEvidence, HundredsOfPeopleFallBackQuickly) {
  // 300 people on a jittered grid, everyone in everyone's NR: 300 line covers of 300 people each
  // take the greedy path (exact: false) and finish; nothing hangs.
  std::vector<ScenePerson> people;
  for (int i = 0; i < 300; ++i)
    people.push_back({Id("p", i), 0.37 * (i % 20) + 0.011 * (i % 7),
                      0.41 * (i / 20) + 0.013 * (i % 5), 0.1 * i});
  const auto ev = ComputeHumanEvidence(people, {}, nullptr, Everyone());
  ASSERT_EQ(ev.size(), 300u);
  EXPECT_EQ(ev[0].nearby, 300);
  EXPECT_FALSE(ev[0].exact);
  EXPECT_GE(ev[0].lines, 2);
  EXPECT_LE(ev[0].lines, 150);            // every pair of people is on one line
  EXPECT_EQ(ev[299].lines, ev[0].lines);  // the same region, the same cover
  EXPECT_NEAR(ev[0].ord, 300.0 * 299 / 2 / ev[0].lines, 1e-9);
}

TEST(ObjectContextTable, DefaultModelFavoursTheRelatedContexts) {
  ObjectContextTable t;
  t.classes["monitor"] = {{"concentrating", "tired"}, true};
  const LabelSet labels = LabelSet::OfficeContexts();
  const perception::LogisticModel m = t.ToLogistic(labels, "L.");
  std::vector<double> p(6);
  m.Predict("L.monitor", 2.0, p);
  EXPECT_GT(p[0], 0.45);
  EXPECT_NEAR(p[0], p[1], 1e-12);
  EXPECT_NEAR(p[2], p[5], 1e-12);
  m.Predict("L.monitor", t.threshold, p);  // at the threshold: uniform
  for (double v : p) EXPECT_NEAR(v, 1.0 / 6, 1e-12);
  t.classes["x"] = {{"flying"}, false};
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { t.ToLogistic(labels, "L."); },
                                      {"object_contexts.classes.x", "'flying'"}));
}

TEST(ObjectContextTable, DetectedCategoriesMapToTheirClasses) {
  const ObjectContextTable t = ObjectContextTable::Thesis();
  EXPECT_EQ(t.ClassOf("table"), "desk");  // the plane rules' table surface
  EXPECT_EQ(t.ClassOf("cup"), "drink");
  EXPECT_EQ(t.ClassOf("apple"), "fruit");
  EXPECT_EQ(t.ClassOf("monitor"), "monitor");  // a class of its own name
  EXPECT_EQ(t.ClassOf("spaceship"), std::nullopt);
  const Config c = Config::Parse(
      "classes:\n  drink: {contexts: [relaxed], detected_as: [cup]}\n"
      "  desk: {contexts: [tired], detected_as: [table, cup]}\n",
      "t.yaml");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { ReadObjectContextTable(c); }, {"'cup'", "'desk'"}));
}

}  // namespace
}  // namespace hsm::perception
