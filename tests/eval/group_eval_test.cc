#include "hsm/eval/group_eval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::eval {
namespace {

using hsm::testing::kPi;

using perception::GroupDetectionOptions;
using perception::GroupMethod;
using perception::Groups;
using testing::ThrowsWith;

TEST(GroupMetric, TwoThirdsBoundary) {
  // 3 of 4: 3/4 >= 2/3 matches loosely, not strictly.
  EXPECT_TRUE(GroupsMatch({1, 2, 3}, {1, 2, 3, 4}, kGroupLooseThreshold));
  EXPECT_FALSE(GroupsMatch({1, 2, 3}, {1, 2, 3, 4}, kGroupStrictThreshold));
  // 2 of 3 is exactly 2/3: matches (tolerance), either way round.
  EXPECT_TRUE(GroupsMatch({1, 2}, {1, 2, 3}, kGroupLooseThreshold));
  EXPECT_TRUE(GroupsMatch({3, 2, 1}, {2, 1}, kGroupLooseThreshold));
  EXPECT_FALSE(GroupsMatch({1, 2}, {1, 2, 3}, kGroupStrictThreshold));
  // 1 of 2, and 2 of 4: below 2/3.
  EXPECT_FALSE(GroupsMatch({1, 2}, {1, 3}, kGroupLooseThreshold));
  EXPECT_FALSE(GroupsMatch({1, 2}, {1, 2, 3, 4}, kGroupLooseThreshold));
  // The same members in any order match strictly.
  EXPECT_TRUE(GroupsMatch({2, 1}, {1, 2}, kGroupStrictThreshold));
  EXPECT_FALSE(GroupsMatch({}, {1, 2}, 0.5));
}

TEST(GroupMetric, CountsOneFrame) {
  const Groups truth = {{1, 2, 3, 4}, {5, 6}, {7, 8, 9}};
  const Groups detected = {{1, 2, 3}, {5, 6}, {7, 10}, {11, 12}};
  GroupCounts loose = MatchGroups(detected, truth, kGroupLooseThreshold);
  EXPECT_EQ(loose.tp, 2);  // {1,2,3} ~ {1,2,3,4}, {5,6} = {5,6}; {7,10} has 1 of 3
  EXPECT_EQ(loose.fp, 2);
  EXPECT_EQ(loose.fn, 1);
  GroupCounts strict = MatchGroups(detected, truth, kGroupStrictThreshold);
  EXPECT_EQ(strict.tp, 1);
  EXPECT_EQ(strict.fp, 3);
  EXPECT_EQ(strict.fn, 2);
  EXPECT_DOUBLE_EQ(loose.Precision(), 0.5);
  EXPECT_DOUBLE_EQ(loose.Recall(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(loose.F1(), 2 * 0.5 * (2.0 / 3.0) / (0.5 + 2.0 / 3.0));
  const GroupScore s = ScoreFrame(detected, truth);
  EXPECT_EQ(s.loose.tp, 2);
  EXPECT_EQ(s.strict.tp, 1);
}

TEST(GroupMetric, MatchingIsOneToOne) {
  // At T = 1/2 two detections each hold half of one ground-truth group: one true positive.
  GroupCounts c = MatchGroups({{1, 2}, {3, 4}}, {{1, 2, 3, 4}}, 0.5);
  EXPECT_EQ(c.tp, 1);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.fn, 0);
  // A maximum matching, not a greedy one: {1,2,5,6} matches both ground-truth groups, {3,4}
  // only the first; the best assignment gives each detection its own group.
  c = MatchGroups({{1, 2, 5, 6}, {3, 4}}, {{1, 2, 3, 4}, {5, 6}}, 0.5);
  EXPECT_EQ(c.tp, 2);
  EXPECT_EQ(c.fp, 0);
  EXPECT_EQ(c.fn, 0);
}

TEST(GroupMetric, EdgeCases) {
  // Singletons are ignored on both sides; nothing detected, nothing to find.
  GroupCounts c = MatchGroups({{1}, {2, 3}}, {{4}}, kGroupLooseThreshold);
  EXPECT_EQ(c.tp, 0);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.fn, 0);
  const GroupCounts empty;
  EXPECT_DOUBLE_EQ(empty.Precision(), 1.0);
  EXPECT_DOUBLE_EQ(empty.Recall(), 1.0);
  EXPECT_DOUBLE_EQ(empty.F1(), 1.0);
  GroupCounts missed;
  missed.fn = 3;
  EXPECT_DOUBLE_EQ(missed.Precision(), 1.0);
  EXPECT_DOUBLE_EQ(missed.Recall(), 0.0);
  EXPECT_DOUBLE_EQ(missed.F1(), 0.0);
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { MatchGroups({}, {}, 0); }, {"threshold"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { MatchGroups({}, {}, 1.5); }, {"threshold"}));
}

// Two people facing each other 1 m apart around (x, 0), ids a and b.
void AddPair(io::GroupFrame* f, int a, int b, double x) {
  f->people.push_back({a, x - 0.5, 0, 0});
  f->people.push_back({b, x + 0.5, 0, kPi});
}

io::GroupSequence PairSequence(const std::string& name) {
  io::GroupSequence s;
  s.name = name;
  io::GroupFrame f1;
  f1.t = 1;
  AddPair(&f1, 1, 2, 0);
  AddPair(&f1, 3, 4, 5);
  f1.annotated = true;
  f1.groups = {{1, 2}, {3, 4}};
  io::GroupFrame f2;  // not annotated: skipped
  f2.t = 2;
  AddPair(&f2, 1, 2, 0);
  io::GroupFrame f3;
  f3.t = 3;
  AddPair(&f3, 1, 2, 0);
  f3.annotated = true;
  f3.groups = {{1, 2, 9}};  // 9 was missed by the person detector
  f3.missing_members = 1;
  s.frames = {f1, f2, f3};
  return s;
}

TEST(GroupEval, SequenceScoreSkipsUnannotatedFramesAndCountsMissedMembers) {
  const GroupScore s = EvaluateGroupSequence(PairSequence("a"), GroupDetectionOptions{});
  // Frame 1: both pairs found. Frame 3: {1,2} against {1,2,9}: 2/3 passes T = 2/3 only.
  EXPECT_EQ(s.loose.tp, 3);
  EXPECT_EQ(s.loose.fp, 0);
  EXPECT_EQ(s.loose.fn, 0);
  EXPECT_EQ(s.strict.tp, 2);
  EXPECT_EQ(s.strict.fp, 1);
  EXPECT_EQ(s.strict.fn, 1);
  const Json j = s.ToJson();
  EXPECT_EQ(j["t2_3"]["tp"], 3);
  EXPECT_DOUBLE_EQ(j["t1"]["precision"].get<double>(), 2.0 / 3.0);
}

TEST(GroupEval, SetsAreTheFirstFolderOfTheNames) {
  const auto sets = GroupSetsOf({PairSequence("cb/seq1"), PairSequence("synth"),
                                 PairSequence("cb/seq2"), PairSequence("gdet/s1")});
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0].name, "cb");
  ASSERT_EQ(sets[0].sequences.size(), 2u);
  EXPECT_EQ(sets[0].sequences[1].name, "cb/seq2");
  EXPECT_EQ(sets[1].name, "synth");
  EXPECT_EQ(sets[2].name, "gdet");
}

TEST(GroupEval, DefaultGridsAreValidAndModest) {
  const auto grids = DefaultGroupGrids();
  ASSERT_EQ(grids.size(), 3u);
  EXPECT_EQ(grids[0].name, "proximity");
  EXPECT_EQ(grids[1].name, "gcff");
  EXPECT_EQ(grids[2].name, "ospace");
  size_t n = 0;
  for (const auto& g : grids) {
    for (const auto& o : g.candidates) EXPECT_NO_THROW(o.Check());
    n += g.candidates.size();
  }
  EXPECT_LE(n, 3300u);
  // The defaults are in the full method's grid.
  bool found = false;
  for (const auto& o : grids[2].candidates) found |= o.ToJson() == GroupDetectionOptions{}.ToJson();
  EXPECT_TRUE(found);
}

// Three tiny sets of pairs; a grid with a detector that never links (proximity threshold 1) and
// one that finds the pairs: every fold must choose the latter.
TEST(GroupEval, SmoothingWindowsWidenTheOspaceGridOnly) {
  const auto one = DefaultGroupGrids({1});
  const auto two = DefaultGroupGrids();  // {1, 5}
  EXPECT_EQ(two[0].candidates.size(), one[0].candidates.size());
  EXPECT_EQ(two[1].candidates.size(), one[1].candidates.size());
  EXPECT_EQ(two[2].candidates.size(), 2 * one[2].candidates.size());
  int smoothed = 0;
  for (const auto& o : two[2].candidates) smoothed += o.heading_smoothing_frames == 5;
  EXPECT_EQ(smoothed, static_cast<int>(one[2].candidates.size()));
  EXPECT_TRUE(ThrowsWith<ConfigError>([] { DefaultGroupGrids({}); }, {"smoothing grid"}));
}

TEST(GroupEval, ResamplingInterpolatesBetweenRecordedFrames) {
  std::vector<GroupSet> sets(1);
  sets[0].name = "s";
  io::GroupSequence seq;
  seq.name = "s/a";
  io::GroupFrame f0, f1;
  f0.t = 3;
  f0.people = {{1, 0, 0, 3.0}, {2, 1, 1, 0.0}};  // 2 leaves
  f0.annotated = true;
  f0.groups = {{1, 2}};
  f1.t = 4;
  f1.people = {{1, 1, 2, -3.0}, {3, 5, 5, 1.0}};  // 3 arrives; 1 turns across +-pi
  seq.frames = {f0, f1};
  sets[0].sequences = {seq};
  std::vector<GroupSet> same = sets;
  ResampleSequences(&same, 1);
  EXPECT_EQ(same[0].sequences[0].frames.size(), 2u);
  ResampleSequences(&sets, 4);
  const auto& fr = sets[0].sequences[0].frames;
  ASSERT_EQ(fr.size(), 5u);  // 12, 13, 14, 15, 16
  EXPECT_EQ(fr[0].t, 12);
  EXPECT_EQ(fr[4].t, 16);
  EXPECT_TRUE(fr[0].annotated);  // annotations stay on the recorded frames only
  EXPECT_EQ(fr[0].groups, (Groups{{1, 2}}));
  for (int k = 1; k <= 3; ++k) EXPECT_FALSE(fr[k].annotated) << k;
  // Frame 14, halfway: person 1 at (0.5, 1), turned along the short arc through pi; person 2
  // (only in the first frame) gone at the half, person 3 (only in the second) there.
  ASSERT_EQ(fr[2].people.size(), 2u);
  EXPECT_EQ(fr[2].people[0].id, 1);
  EXPECT_NEAR(fr[2].people[0].x_m, 0.5, 1e-12);
  EXPECT_NEAR(fr[2].people[0].y_m, 1.0, 1e-12);
  EXPECT_NEAR(std::cos(fr[2].people[0].theta_rad), -1.0, 1e-3);
  EXPECT_EQ(fr[2].people[1].id, 3);
  ASSERT_EQ(fr[1].people.size(), 2u);  // a quarter of the way: 1 and 2
  EXPECT_EQ(fr[1].people[1].id, 2);
  EXPECT_TRUE(ThrowsWith<UsageError>([&] { ResampleSequences(&sets, 0); }, {"factor"}));
}

TEST(GroupEval, HeadingNoiseIsVonMisesAndSeeded) {
  std::vector<GroupSet> sets(1);
  sets[0].name = "s";
  io::GroupSequence seq;
  seq.name = "s/a";
  for (int t = 0; t < 4000; ++t) {
    io::GroupFrame f;
    f.t = t;
    f.people = {{1, 0, 0, 1.0}, {2, 1, 0, -2.0}};
    seq.frames.push_back(f);
  }
  sets[0].sequences = {seq};
  std::vector<GroupSet> a = sets, b = sets, c = sets, none = sets;
  const double sigma = 20 * kPi / 180;
  PerturbHeadings(&a, sigma, 7);
  PerturbHeadings(&b, sigma, 7);
  PerturbHeadings(&c, sigma, 8);
  PerturbHeadings(&none, 0, 7);
  double s = 0, co = 0;
  int n = 0;
  bool differs = false;
  for (size_t k = 0; k < seq.frames.size(); ++k)
    for (size_t i = 0; i < 2; ++i) {
      const double d =
          a[0].sequences[0].frames[k].people[i].theta_rad - seq.frames[k].people[i].theta_rad;
      EXPECT_EQ(d + seq.frames[k].people[i].theta_rad,
                b[0].sequences[0].frames[k].people[i].theta_rad);  // same seed, same noise
      differs |= c[0].sequences[0].frames[k].people[i].theta_rad !=
                 a[0].sequences[0].frames[k].people[i].theta_rad;
      EXPECT_EQ(none[0].sequences[0].frames[k].people[i].theta_rad,
                seq.frames[k].people[i].theta_rad);
      EXPECT_LE(std::abs(d), kPi);
      s += std::sin(d);
      co += std::cos(d);
      ++n;
    }
  EXPECT_TRUE(differs);
  // Mean direction about 0; circular standard deviation sqrt(-2 ln R) about sigma.
  EXPECT_NEAR(std::atan2(s, co), 0, 0.02);
  const double r = std::hypot(s, co) / n;
  EXPECT_NEAR(std::sqrt(-2 * std::log(r)), sigma, 0.02);
  EXPECT_TRUE(ThrowsWith<UsageError>([&] { PerturbHeadings(&a, -1, 1); }, {"heading noise"}));
}

TEST(GroupEval, CrossValidationChoosesOnTheOtherSets) {
  const auto sets = GroupSetsOf({PairSequence("a/1"), PairSequence("b/1"), PairSequence("c/1")});
  GroupDetectionOptions never;
  never.method = GroupMethod::kProximity;
  never.proximity_threshold = 1.0;
  GroupDetectionOptions good;
  good.method = GroupMethod::kProximity;
  good.proximity_threshold = 0.3;
  GroupCvOptions opt;
  opt.threads = 2;
  opt.grids = {{"p", {never, good}}, {"o", {GroupDetectionOptions{}}}};
  const GroupCvResult r = RunGroupCrossValidation(sets, opt);
  EXPECT_EQ(r.sets, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r.candidates, 3);
  ASSERT_EQ(r.methods.size(), 3u);  // p, o, best
  EXPECT_EQ(r.methods[0].method, "p");
  EXPECT_EQ(r.methods[2].method, "best");
  const GroupMethodCv& p = r.methods[0];
  ASSERT_EQ(p.folds.size(), 3u);
  for (const auto& f : p.folds) {
    EXPECT_EQ(f.chosen.proximity_threshold, 0.3) << f.held_out;
    EXPECT_EQ(f.held_out_score.loose.tp, 3);
    EXPECT_EQ(f.held_out_score.strict.tp, 2);
    ASSERT_EQ(f.sequences.size(), 1u);
    EXPECT_EQ(f.sequences[0].first, f.held_out + "/1");
    // Objective on the other two sets: (F1@2/3 + F1@1) / 2 = (1 + 2/3) / 2.
    EXPECT_NEAR(f.train_objective, (1.0 + 2.0 / 3.0) / 2, 1e-12);
  }
  EXPECT_EQ(p.pooled_held_out.loose.tp, 9);
  EXPECT_EQ(p.final_choice.proximity_threshold, 0.3);
  ASSERT_EQ(p.final_scores.size(), 3u);
  // Ties go to the earlier grid entry: "best" keeps the proximity entry.
  EXPECT_EQ(r.methods[2].final_choice.method, GroupMethod::kProximity);

  // Same inputs, one thread: the same report.
  opt.threads = 1;
  const Json j = GroupCvToJson(r);
  EXPECT_EQ(GroupCvToJson(RunGroupCrossValidation(sets, opt)).dump(), j.dump());
  EXPECT_EQ(j["format"], "hsm.groups-eval");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["methods"][0]["folds"][1]["held_out"], "b");
  EXPECT_EQ(j["methods"][0]["folds"][1]["chosen"]["proximity_threshold"], 0.3);
  EXPECT_EQ(j["methods"][0]["folds"][1]["held_out_score"]["t2_3"]["tp"], 3);
  EXPECT_EQ(j["methods"][0]["final"]["sets_in_sample"]["c"]["t1"]["tp"], 2);
  const std::string md = GroupCvMarkdown(r);
  EXPECT_NE(md.find("| method | held-out set | P@2/3 | R@2/3 | F1@2/3 | P@1 | R@1 | F1@1 |"),
            std::string::npos);
  EXPECT_NE(md.find("| p | b | 1.000 | 1.000 | 1.000 | 0.667 | 0.667 | 0.667 |"), std::string::npos)
      << md;
}

// A modified copy of a set (GroupSet::recording names the original) leaves the training sets
// together with it, and is scored like any set.
TEST(GroupEval, CopiesOfASetAreHeldOutWithTheirRecording) {
  auto sets = GroupSetsOf({PairSequence("a/1"), PairSequence("b/1"), PairSequence("c/1")});
  GroupSet copy = sets[0];
  copy.name = "a+far";
  copy.recording = "a";
  for (auto& f : copy.sequences[0].frames)
    for (auto& p : f.people) p.x_m *= 100;  // everyone far apart: nothing can be found
  sets.push_back(copy);
  GroupDetectionOptions good;
  good.method = GroupMethod::kProximity;
  good.proximity_threshold = 0.3;
  GroupCvOptions opt;
  opt.grids = {{"p", {good}}};
  const GroupCvResult r = RunGroupCrossValidation(sets, opt);
  ASSERT_EQ(r.sets, (std::vector<std::string>{"a", "b", "c", "a+far"}));
  const double pair_objective = (1.0 + 2.0 / 3.0) / 2;
  const auto& folds = r.methods[0].folds;
  ASSERT_EQ(folds.size(), 4u);
  // Holding out a (or its copy) leaves b and c; holding out b leaves a, its copy and c.
  EXPECT_NEAR(folds[0].train_objective, pair_objective, 1e-12);
  EXPECT_NEAR(folds[3].train_objective, pair_objective, 1e-12);
  EXPECT_NEAR(folds[1].train_objective, 2 * pair_objective / 3, 1e-12);
  EXPECT_EQ(folds[3].held_out_score.loose.tp, 0);
  EXPECT_EQ(folds[3].held_out_score.loose.fn, 3);
  // A set and its copies are one recording: nothing left to train on.
  const std::vector<GroupSet> one = {sets[0], sets[3]};
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { RunGroupCrossValidation(one, opt); }, {"at least 2 recordings"}));
}

TEST(GroupEval, CrossValidationRejectsBadInput) {
  const auto one = GroupSetsOf({PairSequence("a/1")});
  EXPECT_TRUE(ThrowsWith<DataError>([&] { RunGroupCrossValidation(one); }, {"at least 2"}));
  auto sets = GroupSetsOf({PairSequence("a/1"), PairSequence("b/1")});
  for (auto& f : sets[1].sequences[0].frames) f.annotated = false;
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { RunGroupCrossValidation(sets); }, {"'b'", "no annotated"}));
  sets = GroupSetsOf({PairSequence("a/1"), PairSequence("b/1")});
  GroupCvOptions opt;
  opt.grids = {{"empty", {}}};
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunGroupCrossValidation(sets, opt); }, {"empty"}));
  GroupDetectionOptions bad;
  bad.stride_m = -1;
  opt.grids = {{"bad", {bad}}};
  EXPECT_TRUE(ThrowsWith<ConfigError>([&] { RunGroupCrossValidation(sets, opt); }, {"stride_m"}));
}

// Leave-one-set-out on the real data ($HSM_DATA/groups). Floors: the measured held-out F1
// (ospace with the temporal prior in its grid: Coffee Break 0.870 / 0.695, GDet 0.549 / 0.357,
// Synthetic 0.904 / 0.759 at T = 2/3 / T = 1, pooled 0.755 / 0.581; proximity pooled
// 0.641 / 0.419) minus a margin of 0.03.
TEST(GroupEvalRealData, LeaveOneSetOutRegression) {
  const std::string root = testing::DataDir() + "/groups";
  if (!std::filesystem::exists(root))
    GTEST_SKIP() << "group data not found at " << root << " (set HSM_DATA)";
  const auto sets = LoadGroupSets(root);
  const GroupCvResult r = RunGroupCrossValidation(sets);
  ASSERT_EQ(r.sets, (std::vector<std::string>{"coffeebreak", "gdet", "synth"}));
  ASSERT_EQ(r.methods.size(), 4u);
  const GroupMethodCv& prox = r.methods[0];
  const GroupMethodCv& ospace = r.methods[2];
  ASSERT_EQ(prox.method, "proximity");
  ASSERT_EQ(ospace.method, "ospace");
  struct Floor {
    double loose, strict;
  };
  const Floor floors[] = {{0.840, 0.665}, {0.519, 0.327}, {0.874, 0.729}};
  for (size_t s = 0; s < 3; ++s) {
    const GroupScore& sc = ospace.folds[s].held_out_score;
    EXPECT_GE(sc.loose.F1(), floors[s].loose) << r.sets[s];
    EXPECT_GE(sc.strict.F1(), floors[s].strict) << r.sets[s];
  }
  EXPECT_GE(ospace.pooled_held_out.loose.F1(), 0.725);
  EXPECT_GE(ospace.pooled_held_out.strict.F1(), 0.55);
  EXPECT_GE(prox.pooled_held_out.loose.F1(), 0.61);
  // The method beats the thesis baseline held out, at both thresholds.
  EXPECT_GT(ospace.pooled_held_out.loose.F1(), prox.pooled_held_out.loose.F1() + 0.08);
  EXPECT_GT(ospace.pooled_held_out.strict.F1(), prox.pooled_held_out.strict.F1() + 0.05);
  // The options' defaults are the final choice over all grids and sets.
  EXPECT_EQ(r.methods[3].final_choice.ToJson(), GroupDetectionOptions{}.ToJson());
  GroupDetectionOptions prox_defaults;
  prox_defaults.method = GroupMethod::kProximity;
  EXPECT_EQ(prox.final_choice.ToJson(), prox_defaults.ToJson());
}

}  // namespace
}  // namespace hsm::eval
