#include "hsm/perception/group_detection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/config.h"
#include "hsm/core/error.h"

namespace hsm::perception {
namespace {

using hsm::testing::kPi;

using io::GroupPerson;
using testing::ThrowsWith;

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
  // Alone in the scene, the crowding prior makes a group cheap (mdl 0.8 (8/2)^2 = 12.8 m^2
  // against a vote scatter of 1.28 m^2): only the facing constraint keeps them apart.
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

TEST(GroupDetection, CrowdsBeyondSixtyFourPeopleGiveTheSameGroups) {
  // Up to 64 people the o-space solver keeps its groups as bit masks, beyond as index lists:
  // a crowd of triples 4 m apart gives every triple either way, and the first 21 triples (63
  // people) give the same groups alone as within the crowd of 25 (75 people).
  std::vector<GroupPerson> crowd;
  Groups expected;
  for (int t = 0; t < 25; ++t) {
    const auto c = Circle(3, 4.0 * (t % 5), 4.0 * (t / 5), 0.5, 10 * t + 1, 0.2 * t);
    crowd.insert(crowd.end(), c.begin(), c.end());
    expected.push_back({10 * t + 1, 10 * t + 2, 10 * t + 3});
  }
  std::sort(expected.begin(), expected.end());
  const GroupDetectionOptions o;
  EXPECT_EQ(DetectGroups(crowd, o), expected);
  const std::vector<GroupPerson> part(crowd.begin(), crowd.begin() + 63);
  Groups part_expected;
  for (const auto& g : expected)
    if (g[0] < 210) part_expected.push_back(g);
  EXPECT_EQ(DetectGroups(part, o), part_expected);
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
  EXPECT_TRUE(bad([](auto& o) { o.temporal_bonus_m2 = -0.1; }, "temporal_bonus_m2"));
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

// GCFF's plain energy (mdl 0.8 m^2, stride 0.5 m): two people whose votes are D apart join when
// D^2 / 2 < mdl. Person 2 at the origin faces +y (vote (0, 0.5)); 1 on the left faces +x, 3 on
// the right faces -x, both at y = 0.5, their votes d1 and d3 from 2's.
GroupDetectionOptions PlainEnergy() {
  GroupDetectionOptions o;
  o.stride_m = 0.5;
  o.crowding_exponent = 0;
  o.visibility_cost_m2 = 0;
  o.temporal_bonus_m2 = 0;
  return o;
}
io::GroupFrame Triple(long t, double d1, double d3) {
  io::GroupFrame f;
  f.t = t;
  f.people = {{1, -d1 - 0.5, 0.5, 0}, {2, 0, 0, kPi / 2}, {3, d3 + 0.5, 0.5, kPi}};
  return f;
}

TEST(GroupDetection, TemporalPriorResolvesAnAmbiguousFrame) {
  // Frame 1: 2 with 1 (votes 0.5 m apart), 3 far. Frame 2: 2 between 1 (1.05 m) and 3 (0.95 m):
  // alone, 3 wins narrowly; having been with 1 a frame ago, 2 stays with 1.
  io::GroupSequence seq;
  seq.name = "triple";
  seq.frames = {Triple(1, 0.5, 2.5), Triple(2, 1.05, 0.95), Triple(3, 1.05, 0.95)};
  GroupDetectionOptions o = PlainEnergy();
  EXPECT_EQ(DetectGroups(seq.frames[1].people, o), (Groups{{2, 3}}));
  std::vector<Groups> off = DetectGroupsSequence(seq, o);
  EXPECT_EQ(off, (std::vector<Groups>{{{1, 2}}, {{2, 3}}, {{2, 3}}}));  // 0 = off: per frame
  o.temporal_bonus_m2 = 0.3;
  EXPECT_EQ(DetectGroups(seq.frames[0].people, o), (Groups{{1, 2}}));  // no previous frame
  EXPECT_EQ(DetectGroups(seq.frames[1].people, o), (Groups{{2, 3}}));
  EXPECT_EQ(DetectGroups(seq.frames[1].people, o, Groups{{1, 2}}), (Groups{{1, 2}}));
  EXPECT_EQ(DetectGroups(seq.frames[1].people, o, Groups{{2, 3}}), (Groups{{2, 3}}));
  // Absent ids in `previous` are ignored.
  EXPECT_EQ(DetectGroups(seq.frames[1].people, o, Groups{{2, 99}}), (Groups{{2, 3}}));
  const std::vector<Groups> on = DetectGroupsSequence(seq, o);
  EXPECT_EQ(on, (std::vector<Groups>{{{1, 2}}, {{1, 2}}, {{1, 2}}}));
  // Deterministic, and causal: a prefix of the sequence gives the prefix of the result, and
  // changing a later frame does not change earlier ones.
  EXPECT_EQ(DetectGroupsSequence(seq, o), on);
  EXPECT_EQ(DetectGroupsSequence(seq, o, 2), (std::vector<Groups>{on[0], on[1]}));
  io::GroupSequence changed = seq;
  changed.frames[2] = Triple(3, 3, 0.2);
  const std::vector<Groups> c = DetectGroupsSequence(changed, o);
  EXPECT_EQ(c[0], on[0]);
  EXPECT_EQ(c[1], on[1]);
  EXPECT_EQ(c[2], (Groups{{2, 3}}));  // the prior does not hold a clear change back
  // The order of the people does not matter.
  io::GroupSequence reversed = seq;
  for (auto& f : reversed.frames) std::reverse(f.people.begin(), f.people.end());
  EXPECT_EQ(DetectGroupsSequence(reversed, o), on);
  // The proximity method ignores the prior.
  GroupDetectionOptions p = Proximity();
  p.temporal_bonus_m2 = 0.3;
  EXPECT_EQ(DetectGroups(seq.frames[1].people, p, Groups{{1, 3}}),
            DetectGroups(seq.frames[1].people, p));
  EXPECT_EQ(DetectGroupsSequence(seq, o, 0).size(), 0u);
}

TEST(GroupDetection, SequenceDetectorReusesRepeatedFramesWithTheSameResult) {
  // Two circles of three; each pose held for 5 frames (a tracker slower than the camera), then
  // moved a little; one frame in the middle swaps two people's order (not a repeat).
  std::vector<std::vector<GroupPerson>> frames;
  for (int k = 0; k < 6; ++k) {
    std::vector<GroupPerson> people = Circle(3, 0.05 * k, 0, 0.7, 1, 0.3 + 0.1 * k);
    const std::vector<GroupPerson> other = Circle(3, 4, 0.05 * k, 0.7, 4);
    people.insert(people.end(), other.begin(), other.end());
    for (int r = 0; r < 5; ++r) frames.push_back(people);
  }
  std::swap(frames[12][0], frames[12][1]);
  GroupDetectionOptions o;
  o.heading_smoothing_frames = 1;  // DetectGroups below sees the raw headings
  ASSERT_GT(o.temporal_bonus_m2, 0);
  GroupSequenceDetector d(o);
  Groups previous;
  for (size_t k = 0; k < frames.size(); ++k) {
    const Groups want = DetectGroups(frames[k], o, previous);
    EXPECT_EQ(d.Next(frames[k]), want) << "frame " << k;
    previous = want;
  }
  EXPECT_EQ(d.solved() + d.reused(), static_cast<long>(frames.size()));
  // A new pose is solved; the frame after it too (its prior changed from the last solve's
  // prior unless the groups stayed); the swapped frame and the one after it are solved.
  EXPECT_LE(d.solved(), 6 * 2 + 2);
  EXPECT_GE(d.reused(), static_cast<long>(frames.size()) - 14);
  EXPECT_TRUE(SamePeople(frames[0], frames[1]));
  EXPECT_FALSE(SamePeople(frames[0], frames[5]));
  EXPECT_FALSE(SamePeople(frames[11], frames[12]));
  EXPECT_FALSE(
      SamePeople(frames[0], std::vector<GroupPerson>(frames[0].begin(), frames[0].end() - 1)));
}

TEST(GroupDetection, HeadingSmoothingIsTheCircularMeanOfEachTracksLatestFrames) {
  // A pair facing each other; in frame 6 person 1's tracker flips the heading by 175 degrees,
  // person 3 appears from frame 4 on; poses are otherwise held, so reuse is exercised too.
  std::vector<std::vector<GroupPerson>> frames;
  for (int k = 0; k < 12; ++k) {
    std::vector<GroupPerson> p = {{1, 0, 0, 0.1}, {2, 1.2, 0, kPi - 0.1}};
    if (k == 6) p[0].theta_rad += 175 * kPi / 180;
    if (k >= 4) p.push_back({3, 5, 5, 1.0 + 0.01 * (k % 3)});
    frames.push_back(p);
  }
  GroupDetectionOptions o;
  o.heading_smoothing_frames = 4;
  o.temporal_bonus_m2 = 0;  // the heading alone holds the pair, not the previous frame's groups
  GroupSequenceDetector d(o);
  GroupDetectionOptions plain = o;
  plain.heading_smoothing_frames = 1;
  GroupSequenceDetector raw(plain);
  Groups previous;
  for (size_t k = 0; k < frames.size(); ++k) {
    // The reference: each person's circular mean over their last <= 4 frames (all present).
    std::vector<GroupPerson> smoothed = frames[k];
    for (GroupPerson& p : smoothed) {
      double s = 0, c = 0;
      for (size_t j = k >= 3 ? k - 3 : 0; j <= k; ++j)
        for (const GroupPerson& q : frames[j])
          if (q.id == p.id) {
            s += std::sin(q.theta_rad);
            c += std::cos(q.theta_rad);
          }
      p.theta_rad = std::atan2(s, c);
    }
    const Groups want = DetectGroups(smoothed, o, previous);
    EXPECT_EQ(d.Next(frames[k]), want) << "frame " << k;
    previous = want;
    const Groups unsmoothed = raw.Next(frames[k]);
    if (k == 6) {
      EXPECT_EQ(unsmoothed, Groups{}) << "the flipped heading breaks the pair";
      EXPECT_EQ(want, (Groups{{1, 2}})) << "smoothed, the pair holds";
    }
  }
  GroupDetectionOptions bad;
  bad.heading_smoothing_frames = 0;
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { bad.Check(); }, {"heading_smoothing_frames"}));
}

TEST(GroupDetection, ReadsEveryOptionFromAConfig) {
  const Config c = Config::Parse(
      "method: proximity\nproximity: {sigma_d_m: 0.7, sigma_a_rad: 1.5}\n"
      "proximity_threshold: 0.2\nstride_m: 0.6\nmdl_m2: 1.6\ncrowding_exponent: 1\n"
      "crowding_radius_m: 3\ncrowding_reference_people: 6\nvisibility_cost_m2: 0\n"
      "body_radius_m: 0.25\nmax_heading_offset_rad: 3\nmax_moves: 50\n"
      "temporal_bonus_m2: 0.2\nheading_smoothing_frames: 5\n",
      "test");
  const GroupDetectionOptions o = ReadGroupDetectionOptions(c);
  c.Finish();
  EXPECT_EQ(o.method, GroupMethod::kProximity);
  EXPECT_EQ(o.proximity.sigma_d_m, 0.7);
  EXPECT_EQ(o.proximity.sigma_a_rad, 1.5);
  EXPECT_EQ(o.proximity_threshold, 0.2);
  EXPECT_EQ(o.stride_m, 0.6);
  EXPECT_EQ(o.mdl_m2, 1.6);
  EXPECT_EQ(o.crowding_exponent, 1);
  EXPECT_EQ(o.crowding_radius_m, 3);
  EXPECT_EQ(o.crowding_reference_people, 6);
  EXPECT_EQ(o.visibility_cost_m2, 0);
  EXPECT_EQ(o.body_radius_m, 0.25);
  EXPECT_EQ(o.max_heading_offset_rad, 3);
  EXPECT_EQ(o.max_moves, 50);
  EXPECT_EQ(o.temporal_bonus_m2, 0.2);
  EXPECT_EQ(o.heading_smoothing_frames, 5);
  // Absent keys keep the defaults; unknown keys and bad values are errors.
  const Config empty = Config::Parse("{}", "test");
  EXPECT_EQ(ReadGroupDetectionOptions(empty).FullJson(), GroupDetectionOptions{}.FullJson());
  const Config typo = Config::Parse("stride: 0.5\n", "test");
  ReadGroupDetectionOptions(typo);
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { typo.Finish(); }, {"stride"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { ReadGroupDetectionOptions(Config::Parse("method: gcff\n", "test")); }, {"'gcff'"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { ReadGroupDetectionOptions(Config::Parse("temporal_bonus_m2: -1\n", "test")); },
      {"temporal_bonus_m2"}));
}

}  // namespace
}  // namespace hsm::perception
