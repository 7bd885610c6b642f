#include "hsm/perception/group_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using io::GroupPerson;
using testing::ThrowsWith;

constexpr double kPi = std::numbers::pi;

GroupDetectionOptions Proximity() {
  GroupDetectionOptions o;
  o.method = GroupMethod::kProximity;
  return o;
}

// Both methods with their defaults (the cross-validated choice), and GCFF's plain energy
// (no crowding prior, no visibility).
std::vector<GroupDetectionOptions> AllMethods() {
  GroupDetectionOptions gcff;
  gcff.crowding_exponent = 0;
  gcff.visibility_cost_m2 = 0;
  return {GroupDetectionOptions{}, Proximity(), gcff};
}

// n people on a circle of radius r around (cx, cy), facing its centre; ids first_id, ...
std::vector<GroupPerson> Circle(int n, double cx, double cy, double r, int first_id,
                                double phase = 0.3) {
  std::vector<GroupPerson> v;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * kPi * k / n;
    v.push_back({first_id + k, cx + r * std::cos(a), cy + r * std::sin(a), a + kPi});
  }
  return v;
}

TEST(GroupDetection, TwoPeopleFacingEachOtherAtOneMetreFormAGroup) {
  const std::vector<GroupPerson> people = {{1, 0, 0, 0}, {2, 1, 0, kPi}};
  for (const auto& o : AllMethods())
    EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}})) << o.Describe();
}

TEST(GroupDetection, BackToBackDoNot) {
  const std::vector<GroupPerson> people = {{1, 0, 0, kPi}, {2, 1, 0, 0}};
  for (const auto& o : AllMethods()) EXPECT_TRUE(DetectGroups(people, o).empty()) << o.Describe();
}

TEST(GroupDetection, FacingConstraintKeepsBackToBackApartDespiteTheCrowdingPrior) {
  // Alone in the scene, the crowding prior makes a group cheap (mdl 0.8 (8/2)^1.5 = 6.4 m^2
  // against a vote scatter of 2 m^2): only the facing constraint keeps them apart.
  const std::vector<GroupPerson> people = {{1, 0, 0, kPi}, {2, 1, 0, 0}};
  GroupDetectionOptions o;
  o.max_heading_offset_rad = kPi;
  EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}}));
  o.max_heading_offset_rad = 3 * kPi / 4;
  EXPECT_TRUE(DetectGroups(people, o).empty());
  // Side by side, facing the same way, 0.6 m apart: the centre between their votes is 31
  // degrees off each heading, well within the limit.
  const std::vector<GroupPerson> side = {{1, 0, 0, kPi / 2}, {2, 0.6, 0, kPi / 2}};
  EXPECT_EQ(DetectGroups(side, o), (Groups{{1, 2}}));
}

TEST(GroupDetection, FarApartFacingEachOtherDoNot) {
  const std::vector<GroupPerson> people = {{1, 0, 0, 0}, {2, 6, 0, kPi}};
  for (const auto& o : AllMethods()) EXPECT_TRUE(DetectGroups(people, o).empty()) << o.Describe();
}

TEST(GroupDetection, CircleOfFourFacingTheCentreIsOneGroup) {
  const auto people = Circle(4, 2.0, 1.0, 0.6, 10);
  for (const auto& o : AllMethods())
    EXPECT_EQ(DetectGroups(people, o), (Groups{{10, 11, 12, 13}})) << o.Describe();
}

TEST(GroupDetection, TwoSeparateCirclesAreTwoGroups) {
  auto people = Circle(3, 0.0, 0.0, 0.5, 1);
  const auto other = Circle(4, 3.5, 0.5, 0.6, 20, 1.0);
  people.insert(people.end(), other.begin(), other.end());
  for (const auto& o : AllMethods())
    EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2, 3}, {20, 21, 22, 23}})) << o.Describe();
}

TEST(GroupDetection, ALonePersonIsNotGrouped) {
  // A pair, and a third person 3 m away facing elsewhere.
  const std::vector<GroupPerson> people = {{1, 0, 0, 0}, {2, 1, 0, kPi}, {3, 0.5, 3.0, kPi / 2}};
  for (const auto& o : AllMethods())
    EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}})) << o.Describe();
}

TEST(GroupDetection, EmptyAndOnePersonFramesHaveNoGroup) {
  const std::vector<GroupPerson> none;
  const std::vector<GroupPerson> one = {{4, 1, 1, 0}};
  for (const auto& o : AllMethods()) {
    EXPECT_TRUE(DetectGroups(none, o).empty());
    EXPECT_TRUE(DetectGroups(one, o).empty());
  }
}

TEST(GroupDetection, OutputIsSortedAndIndependentOfInputOrder) {
  auto people = Circle(3, 0.0, 0.0, 0.5, 7);
  const auto other = Circle(2, 3.0, 0.0, 0.5, 2);
  people.insert(people.end(), other.begin(), other.end());
  const Groups expected = {{2, 3}, {7, 8, 9}};
  for (const auto& o : AllMethods()) {
    EXPECT_EQ(DetectGroups(people, o), expected) << o.Describe();
    std::vector<GroupPerson> reversed(people.rbegin(), people.rend());
    EXPECT_EQ(DetectGroups(reversed, o), expected) << o.Describe();
  }
}

TEST(GroupDetection, MdlSetsHowFarApartVotesMayBe) {
  // Votes 1.2 m apart (side by side, both facing +y): merged iff 1.2^2 / 2 < mdl.
  const std::vector<GroupPerson> people = {{1, 0, 0, kPi / 2}, {2, 1.2, 0, kPi / 2}};
  GroupDetectionOptions o;
  o.crowding_exponent = 0;
  o.visibility_cost_m2 = 0;
  o.mdl_m2 = 0.7;
  EXPECT_TRUE(DetectGroups(people, o).empty());
  o.mdl_m2 = 0.75;
  EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}}));
}

TEST(GroupDetection, CrowdingMakesGroupsCheaperWhereFewPeopleAre) {
  // The same loose pair (votes 1.2 m apart, scatter 0.72 m^2): alone in the scene it is a group
  // under the crowding prior (mdl 0.5 (8/2)^1.5 = 4 m^2), not with the constant mdl of 0.5 m^2.
  const std::vector<GroupPerson> people = {{1, 0, 0, kPi / 2}, {2, 1.2, 0, kPi / 2}};
  GroupDetectionOptions o;
  o.mdl_m2 = 0.5;
  o.crowding_exponent = 0;
  EXPECT_TRUE(DetectGroups(people, o).empty());
  o.crowding_exponent = 1.5;
  EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}}));
}

TEST(GroupDetection, VisibilityPenalisesAMemberBehindSomeoneElse) {
  // 1 and 2 face each other 1.6 m apart, their votes meet at (0.8, 0). 3 stands 0.1 m off the
  // line of sight from 1 to that centre, facing away (-x), so it joins nobody.
  const std::vector<GroupPerson> people = {{1, 0, 0, 0}, {2, 1.6, 0, kPi}, {3, 0.4, -0.1, kPi}};
  GroupDetectionOptions o;
  o.crowding_exponent = 0;
  o.stride_m = 0.8;
  o.mdl_m2 = 0.5;
  o.visibility_cost_m2 = 0;
  EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}}));
  o.visibility_cost_m2 = 2.0;  // 1 cannot see the o-space: the pair costs 0.5 + 2 > 2 x 0.5
  EXPECT_TRUE(DetectGroups(people, o).empty());
  o.body_radius_m = 0.05;  // a thinner occluder misses the line of sight
  EXPECT_EQ(DetectGroups(people, o), (Groups{{1, 2}}));
}

TEST(GroupDetection, RejectsDuplicateIdsAndBadOptions) {
  const std::vector<GroupPerson> dup = {{1, 0, 0, 0}, {1, 1, 0, kPi}};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DetectGroups(dup, {}); }, {"id 1", "twice"}));
  const std::vector<GroupPerson> nan = {{1, 0, 0, 0}, {2, std::nan(""), 0, kPi}};
  EXPECT_TRUE(ThrowsWith<DataError>([&] { DetectGroups(nan, {}); }, {"person 2", "non-finite"}));
  auto bad = [](auto mutate, const std::string& field) {
    GroupDetectionOptions o;
    mutate(o);
    return ThrowsWith<ConfigError>([&] { o.Check(); }, {field});
  };
  EXPECT_TRUE(bad([](auto& o) { o.stride_m = 0; }, "stride_m"));
  EXPECT_TRUE(bad([](auto& o) { o.mdl_m2 = -1; }, "mdl_m2"));
  EXPECT_TRUE(bad([](auto& o) { o.crowding_exponent = -0.5; }, "crowding_exponent"));
  EXPECT_TRUE(bad([](auto& o) { o.crowding_radius_m = 0; }, "crowding_radius_m"));
  EXPECT_TRUE(bad([](auto& o) { o.crowding_reference_people = 0.5; }, "crowding_reference"));
  EXPECT_TRUE(bad([](auto& o) { o.visibility_cost_m2 = std::nan(""); }, "visibility_cost_m2"));
  EXPECT_TRUE(bad([](auto& o) { o.body_radius_m = 0; }, "body_radius_m"));
  EXPECT_TRUE(bad([](auto& o) { o.max_moves = 0; }, "max_moves"));
  EXPECT_TRUE(bad([](auto& o) { o.max_heading_offset_rad = 4; }, "max_heading_offset_rad"));
  EXPECT_TRUE(bad([](auto& o) { o.proximity_threshold = 1.5; }, "proximity_threshold"));
  EXPECT_TRUE(bad([](auto& o) { o.proximity.sigma_d_m = 0; }, "sigma_d_m"));
  EXPECT_NO_THROW(GroupDetectionOptions{}.Check());
}

TEST(GroupDetection, MethodNames) {
  EXPECT_EQ(ParseGroupMethod("proximity"), GroupMethod::kProximity);
  EXPECT_EQ(ParseGroupMethod("ospace"), GroupMethod::kOspace);
  EXPECT_EQ(GroupMethodName(GroupMethod::kOspace), "ospace");
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { ParseGroupMethod("gcff"); }, {"'gcff'", "ospace"}));
  const Json j = GroupDetectionOptions{}.ToJson();
  EXPECT_EQ(j["method"], "ospace");
  EXPECT_EQ(j["stride_m"], GroupDetectionOptions{}.stride_m);
  EXPECT_EQ(Proximity().ToJson()["method"], "proximity");
  EXPECT_FALSE(Proximity().ToJson().contains("stride_m"));
}

}  // namespace
}  // namespace hsm::perception
