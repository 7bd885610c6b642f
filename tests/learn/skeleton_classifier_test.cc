#include "hsm/learn/skeleton_classifier.h"

#include <gtest/gtest.h>

#include <numeric>

#include "common/skeleton_test_data.h"
#include "common/test_util.h"
#include "hsm/core/error.h"

namespace hsm::learn {
namespace {

using hsm::testing::SyntheticActivity;
using hsm::testing::SyntheticTable;
using hsm::testing::ThrowsWith;
using perception::Posture;

const LabelSet kLabels({"reading", "waving", "walking"});

// Every row labelled by its activity's index in kLabels.
LabelledFrames AllFrames(const perception::FeatureTable& t) {
  LabelledFrames f;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& s = t.sequences[t.rows[r].sequence];
    f.rows.push_back(static_cast<int>(r));
    f.y.push_back(kLabels.Index(s.activity));
    f.person.push_back(s.person);
  }
  return f;
}

SkeletonTrainOptions Fast() {
  SkeletonTrainOptions o;
  o.grid = {{1, 10}, {0.1, 1}};
  o.calibration_folds = 3;
  o.inner_folds = 2;
  return o;
}

const std::vector<SyntheticActivity> kActs = {
    {"reading", -30, 10}, {"waving", 60, 20}, {"walking", -50, 400}};

TEST(SkeletonClassifier, SeparatesClearActivitiesAndCalibrates) {
  const auto t = SyntheticTable(4, kActs, 30);
  const LabelledFrames all = AllFrames(t);
  const SkeletonClassifier m =
      SkeletonClassifier::Train(t, all, kLabels, Fast(), 400, /*seed=*/1, /*threads=*/1);
  std::vector<double> p(3);
  int correct = 0;
  for (size_t i = 0; i < all.rows.size(); ++i) {
    m.Probabilities(t.rows[all.rows[i]].features, p);
    EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-9);
    correct += Argmax(p) == all.y[i];
  }
  EXPECT_EQ(correct, static_cast<int>(all.rows.size()));
  // A frame far inside "walking" is confidently walking.
  perception::SkeletonFeatures f = t.rows[all.rows.back()].features;
  m.Probabilities(f, p);
  EXPECT_GT(p[2], 0.8);
  // Standing frames only: the standing model exists, the sitting one does not.
  EXPECT_TRUE(m.has_posture_model(Posture::kStanding));
  EXPECT_FALSE(m.has_posture_model(Posture::kSitting));
  const Json s = m.Summary();
  EXPECT_NE(s["sitting"]["absent"].get<std::string>().find("served by the joint model"),
            std::string::npos);
  EXPECT_EQ(s["joint"]["frames"].get<long>(), static_cast<long>(all.rows.size()));
}

TEST(SkeletonClassifier, SameSeedSameModelWhateverTheThreads) {
  const auto t = SyntheticTable(3, kActs, 20);
  const LabelledFrames all = AllFrames(t);
  const std::string a =
      SkeletonClassifier::Train(t, all, kLabels, Fast(), 400, 5, 1).ToJson().dump();
  const std::string b =
      SkeletonClassifier::Train(t, all, kLabels, Fast(), 400, 5, 2).ToJson().dump();
  EXPECT_EQ(a, b);
}

TEST(SkeletonClassifier, JsonRoundTripGivesTheSameProbabilities) {
  const auto t = SyntheticTable(3, kActs, 20);
  const LabelledFrames all = AllFrames(t);
  SkeletonTrainOptions o = Fast();
  o.feature_set = perception::FeatureSet::kQuantised;
  const SkeletonClassifier m = SkeletonClassifier::Train(t, all, kLabels, o, 400, 1, 1);
  const SkeletonClassifier r = SkeletonClassifier::FromJson(Json::parse(m.ToJson().dump()));
  EXPECT_EQ(r.feature_set(), perception::FeatureSet::kQuantised);
  std::vector<double> p(3), q(3);
  for (const auto& row : t.rows) {
    m.Probabilities(row.features, p);
    r.Probabilities(row.features, q);
    EXPECT_EQ(p, q);
  }
}

TEST(SkeletonClassifier, PostureModelsRouteSittingFrames) {
  // Sitting people read or rest, standing people wave or walk; the same left-hand elevation
  // means different things in each posture, which only posture models can tell apart.
  const LabelSet labels({"reading", "resting", "waving", "walking"});
  const std::vector<SyntheticActivity> acts = {{"reading", -30, 10, Posture::kSitting},
                                               {"resting", 40, 10, Posture::kSitting},
                                               {"waving", 40, 20, Posture::kStanding},
                                               {"walking", -50, 400, Posture::kStanding}};
  const auto t = SyntheticTable(3, acts, 30);
  LabelledFrames all;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    all.rows.push_back(static_cast<int>(r));
    all.y.push_back(labels.Index(t.sequences[t.rows[r].sequence].activity));
    all.person.push_back(t.sequences[t.rows[r].sequence].person);
  }
  const SkeletonClassifier m = SkeletonClassifier::Train(t, all, labels, Fast(), 400, 1, 1);
  ASSERT_TRUE(m.has_posture_model(Posture::kSitting));
  ASSERT_TRUE(m.has_posture_model(Posture::kStanding));
  std::vector<double> p(4);
  int correct = 0;
  for (size_t i = 0; i < all.rows.size(); ++i) {
    m.Probabilities(t.rows[all.rows[i]].features, p, SkeletonSystem::kPosture);
    correct += Argmax(p) == all.y[i];
    // A sitting frame never gets a standing-only class.
    if (t.rows[all.rows[i]].features.posture == Posture::kSitting) {
      EXPECT_LT(p[2] + p[3], 0.01);
    }
  }
  EXPECT_EQ(correct, static_cast<int>(all.rows.size()));
}

TEST(SkeletonClassifier, StridedKeepsEveryNthFrameOfEachSequence) {
  const auto t = SyntheticTable(2, {{"reading", -30, 10}}, 10);
  LabelledFrames all;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    all.rows.push_back(static_cast<int>(r));
    all.y.push_back(0);
    all.person.push_back(t.sequences[t.rows[r].sequence].person);
  }
  const LabelledFrames s = all.Strided(t, 4);
  EXPECT_EQ(s.rows, (std::vector<int>{0, 4, 8, 10, 14, 18}));
  EXPECT_EQ(s.person.front(), "s01");
  EXPECT_EQ(s.person.back(), "s02");
  EXPECT_EQ(all.Strided(t, 1).rows.size(), 20u);
  SkeletonTrainOptions o;
  EXPECT_EQ(o.StrideFor(3999), 1);  // auto: at most 4,000 training frames
  EXPECT_EQ(o.StrideFor(4001), 2);
  EXPECT_EQ(o.StrideFor(36240), 10);
  o.frame_stride = 3;
  EXPECT_EQ(o.StrideFor(36240), 3);
}

TEST(SkeletonClassifier, BadTrainingDataAndOptions) {
  const auto t = SyntheticTable(2, {{"reading", -30, 10}}, 10);
  LabelledFrames one;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    one.rows.push_back(static_cast<int>(r));
    one.y.push_back(0);
    one.person.push_back("s01");
  }
  EXPECT_TRUE(
      ThrowsWith<DataError>([&] { SkeletonClassifier::Train(t, one, kLabels, Fast(), 400, 1, 1); },
                            {"only one class", "reading"}));
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] { SkeletonClassifier::Train(t, LabelledFrames{}, kLabels, Fast(), 400, 1, 1); },
      {"no labelled frames"}));
  EXPECT_TRUE(
      ThrowsWith<ConfigError>([] { ReadSkeletonTrainOptions(Config::Parse("c: 3\n", "t.yaml")); },
                              {"c and skeleton_train.gamma must be given together"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { ReadSkeletonTrainOptions(Config::Parse("models: three\n", "t.yaml")); },
      {"posture or joint"}));
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { ReadSkeletonTrainOptions(Config::Parse("feature_set: hog\n", "t.yaml")); },
      {"t.yaml", "feature_set"}));
  const SkeletonTrainOptions fixed =
      ReadSkeletonTrainOptions(Config::Parse("c: 3\ngamma: 0.5\ngrid: {c: [2]}\n", "t.yaml"));
  EXPECT_EQ(*fixed.c, 3);
  EXPECT_EQ(*fixed.gamma, 0.5);
  EXPECT_EQ(fixed.grid.c, std::vector<double>{2});
  EXPECT_FALSE(ReadSkeletonTrainOptions(Config::Parse("c: null\ngamma: null\n", "t.yaml")).c);
}

TEST(SkeletonClassifier, ModelFileErrorsNameTheFile) {
  hsm::testing::TempDir dir;
  EXPECT_TRUE(ThrowsWith<DataError>(
      [&] {
        SkeletonClassifier::FromJsonFile(
            dir.Write("m.json", R"({"format": "hsm.skeleton-model", "version": 1})"));
      },
      {"m.json"}));
  EXPECT_TRUE(ThrowsWith<Error>(
      [&] {
        SkeletonClassifier::FromJsonFile(
            dir.Write("w.json", R"({"format": "hsm.maps", "version": 1})"));
      },
      {"w.json", "hsm.skeleton-model"}));
}

}  // namespace
}  // namespace hsm::learn
