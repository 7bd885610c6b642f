#include "hsm/eval/posture_eval.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace {

using hsm::testing::TempDir;
using hsm::testing::ThrowsWith;
using perception::FeatureTable;
using perception::SkeletonFeatures;

constexpr const char* kTruth =
    "format: hsm.label-mapping\nversion: 1\n"
    "labels: [standing, sitting, sitting_down, standing_up]\n"
    "map: {walk: standing, sit_down: sitting_down, stand_up: standing_up, bend: null}\n";

SkeletonFeatures Frame(double thigh_deg, bool valid = true) {
  SkeletonFeatures f;
  f.legs_seen = true;
  f.thigh_angle_deg = thigh_deg;
  f.head_height_mm = 1500;
  f.valid = valid;
  return f;
}

// One walk clip (standing, thighs at `stand`), one sit-down clip of 8 frames (4 at `stand`, then
// 4 at `sit`), one bend clip (no truth).
FeatureTable Table(double stand, double sit) {
  FeatureTable t;
  t.Add({"w", "p1", "walk"}, {0, 1, 2, 3}, {0, 1, 2, 3},
        {Frame(stand), Frame(stand), Frame(stand), Frame(stand)});
  std::vector<SkeletonFeatures> down;
  for (int i = 0; i < 8; ++i) down.push_back(Frame(i < 4 ? stand : sit));
  t.Add({"d", "p1", "sit_down"}, {0, 1, 2, 3, 4, 5, 6, 7}, {0, 1, 2, 3, 4, 5, 6, 7}, down);
  t.Add({"b", "p1", "bend"}, {0}, {0}, {Frame(80)});
  return t;
}

TEST(PostureEval, TruthFromTheActivityAndTheClipsEnds) {
  TempDir dir;
  const std::string truth = dir.Write("t.yaml", kTruth);
  FeatureTable t = Table(5, 85);
  t.rows[1].features.valid = false;
  const std::vector<int> v = PostureTruth(t, truth, 0.25);
  // walk: standing but its invalid frame; sit_down: 2 standing, 4 unscored, 2 sitting; bend: none.
  const std::vector<int> want = {0, -1, 0, 0, 0, 0, -1, -1, -1, -1, 1, 1, -1};
  EXPECT_EQ(v, want);
  EXPECT_TRUE(ThrowsWith<UsageError>([&] { PostureTruth(t, truth, 0.6); }, {"edge fraction"}));
  const std::string wrong = dir.Write(
      "w.yaml",
      "format: hsm.label-mapping\nversion: 1\nlabels: [up, down]\nmap: {walk: up, sit_down: "
      "down, bend: null}\n");
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { PostureTruth(t, wrong, 0.25); },
                                      {"w.yaml", "standing, sitting, sitting_down"}));
  const std::string missing =
      dir.Write("m.yaml",
                "format: hsm.label-mapping\nversion: 1\n"
                "labels: [standing, sitting, sitting_down, standing_up]\nmap: {walk: standing}\n");
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([&] { PostureTruth(t, missing, 0.25); }, {"m.yaml", "not mapped"}));
}

TEST(PostureEval, ScoresTheRuleOnTheStoredGeometry) {
  TempDir dir;
  const FeatureTable t = Table(5, 85);
  const std::vector<int> truth = PostureTruth(t, dir.Write("t.yaml", kTruth), 0.25);
  perception::SkeletonFeatureOptions o;
  PostureScore s = ScorePosture(t, truth, o);
  EXPECT_EQ(s.standing, 6);  // 4 walk + 2 at the start of the sit-down
  EXPECT_EQ(s.sitting, 2);
  EXPECT_EQ(s.standing_right, 6);
  EXPECT_EQ(s.sitting_right, 2);
  EXPECT_DOUBLE_EQ(s.Balanced(), 1.0);
  // The head-height rule on these frames (head 1.5 m up): nobody sits.
  o.posture_rule = perception::PostureRule::kHeadHeight;
  s = ScorePosture(t, truth, o);
  EXPECT_EQ(s.sitting_right, 0);
  EXPECT_DOUBLE_EQ(s.Balanced(), 0.5);
  EXPECT_TRUE(std::isnan(PostureScore{}.SittingRecall()));
}

TEST(PostureEval, LeaveOneSetOutChoosesOnTheOthersOnly) {
  TempDir dir;
  const std::string truth = dir.Write("t.yaml", kTruth);
  // Set b sits with its thighs at 32 degrees only (needs a threshold below 32); a and c at 80.
  const std::vector<PostureTruthSet> sets = {
      {"a", Table(10, 80), truth}, {"b", Table(5, 32), truth}, {"c", Table(10, 80), truth}};
  const perception::SkeletonFeatureOptions o;  // legs, 45 degrees
  const auto r = EvaluatePostureRules(sets, o, 0.25);
  ASSERT_EQ(r.size(), 2u);
  const PostureRuleResult& legs = r[1];
  EXPECT_EQ(legs.rule, "legs");
  ASSERT_EQ(legs.chosen.size(), 3u);
  // Left out a: b and c allow 20 to 30; the tie goes to the value nearest the default, 30.
  EXPECT_EQ(legs.chosen[0], 30);
  EXPECT_DOUBLE_EQ(legs.held_out[0].Balanced(), 1.0);
  // Left out b: a and c are perfect at every value, so the default stays, and b's sitting is
  // missed -- the figure that does not flatter.
  EXPECT_EQ(legs.chosen[1], 45);
  EXPECT_DOUBLE_EQ(legs.held_out[1].Balanced(), 0.5);
  EXPECT_DOUBLE_EQ(legs.at_default[1].Balanced(), 0.5);
  // One set: the defaults only.
  const auto one = EvaluatePostureRules({sets[0]}, o, 0.25);
  EXPECT_TRUE(one[1].chosen.empty());
  EXPECT_EQ(one[1].at_default.size(), 1u);
}

}  // namespace
}  // namespace hsm::eval
