#include "hsm/learn/skeleton_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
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
  std::vector<double> p(3), q(3), u(3);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    m.Probabilities(t.rows[i].features, p);
    r.Probabilities(t.rows[i].features, q);
    EXPECT_EQ(p, q);
    // A per-frame set: the table overload is the single-frame one.
    r.Probabilities(t, static_cast<int>(i), u);
    EXPECT_EQ(u, q);
  }
}

TEST(SkeletonClassifier, WindowedModelRoundTripsThroughJson) {
  const auto t = SyntheticTable(3, kActs, 20);
  const LabelledFrames all = AllFrames(t);
  SkeletonTrainOptions o = Fast();
  o.feature_set = perception::FeatureSet::kWindowed;
  o.window_s = 0.5;
  const SkeletonClassifier m = SkeletonClassifier::Train(t, all, kLabels, o, 400, 1, 1);
  const Json j = m.ToJson();
  EXPECT_EQ(j["window_s"].get<double>(), 0.5);
  const SkeletonClassifier r = SkeletonClassifier::FromJson(Json::parse(j.dump()));
  EXPECT_EQ(r.feature_set(), perception::FeatureSet::kWindowed);
  EXPECT_EQ(r.window_s(), 0.5);
  EXPECT_EQ(r.ToJson().dump(), j.dump());
  std::vector<double> p(3), q(3);
  int correct = 0;
  for (size_t i = 0; i < all.rows.size(); ++i) {
    m.Probabilities(t, all.rows[i], p);
    r.Probabilities(t, all.rows[i], q);
    EXPECT_EQ(p, q);
    EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-9);
    correct += Argmax(p) == all.y[i];
  }
  EXPECT_EQ(correct, static_cast<int>(all.rows.size()));
  // One frame alone has no window.
  EXPECT_TRUE(ThrowsWith<UsageError>([&] { r.Probabilities(t.rows[0].features, p); },
                                     {"windowed", "sequence"}));
  // A stored window must be > 0.
  Json bad = j;
  bad["window_s"] = 0;
  EXPECT_TRUE(ThrowsWith<DataError>([&] { SkeletonClassifier::FromJson(bad); }, {"window_s"}));
}

TEST(SkeletonClassifier, ModelsWithoutWindowLoad) {
  // Model files written before the windowed feature set have no "window_s".
  const auto t = SyntheticTable(3, kActs, 10);
  const SkeletonClassifier m =
      SkeletonClassifier::Train(t, AllFrames(t), kLabels, Fast(), 400, 1, 1);
  Json j = m.ToJson();
  j.erase("window_s");
  const SkeletonClassifier r = SkeletonClassifier::FromJson(j);
  EXPECT_EQ(r.window_s(), 1.0);
  std::vector<double> p(3), q(3);
  m.Probabilities(t, 5, p);
  r.Probabilities(t, 5, q);
  EXPECT_EQ(p, q);
}

// Per person: "still" with the left hand low, "still" with it high, and "waving" between the
// two every 5 frames (30 Hz). Each frame of a wave looks like one of a still hand; only the
// recent past tells them apart.
perception::FeatureTable WaveTable(int persons, int frames) {
  perception::FeatureTable t;
  int k = 0;
  auto noise = [&k] { return 5 * std::sin(12.9898 * ++k); };
  for (int p = 0; p < persons; ++p) {
    const std::string person = "s0" + std::to_string(p + 1);
    for (int kind = 0; kind < 3; ++kind) {
      std::vector<perception::SkeletonFeatures> f(frames);
      std::vector<long> num(frames);
      std::vector<double> time(frames);
      for (int i = 0; i < frames; ++i) {
        const bool high = kind == 1 || (kind == 2 && (i / 5) % 2 == 1);
        f[i].left_r_mm = (high ? 300 : 100) + noise();  // left x (θp = θa = 0)
        f[i].right_r_mm = 400 + noise();
        f[i].right_polar_deg = 90;
        f[i].speed_mm_s = 20 + noise();
        num[i] = i;
        time[i] = i / 30.0;
      }
      const std::string activity = kind == 2 ? "waving" : "still";
      t.Add({activity + std::to_string(kind) + "_" + person, person, activity}, num, time, f);
    }
  }
  return t;
}

TEST(SkeletonClassifier, WindowedTellsAWaveFromStillHands) {
  const LabelSet labels({"still", "waving"});
  const auto t = WaveTable(3, 60);
  LabelledFrames train, test;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& s = t.sequences[t.rows[r].sequence];
    LabelledFrames& dst = s.person == "s03" ? test : train;
    dst.rows.push_back(static_cast<int>(r));
    dst.y.push_back(labels.Index(s.activity));
    dst.person.push_back(s.person);
  }
  auto accuracy = [&](perception::FeatureSet set) {
    SkeletonTrainOptions o = Fast();
    o.feature_set = set;
    const SkeletonClassifier m = SkeletonClassifier::Train(t, train, labels, o, 400, 1, 1);
    std::vector<double> p(2);
    int correct = 0;
    for (size_t i = 0; i < test.rows.size(); ++i) {
      m.Probabilities(t, test.rows[i], p);
      correct += Argmax(p) == test.y[i];
    }
    return static_cast<double>(correct) / test.rows.size();
  };
  const double per_frame = accuracy(perception::FeatureSet::kCartesian);
  const double windowed = accuracy(perception::FeatureSet::kWindowed);
  EXPECT_LT(per_frame, 0.8);
  EXPECT_GT(windowed, 0.95);  // all but the first 5 frames of the wave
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
  EXPECT_TRUE(ThrowsWith<ConfigError>(
      [] { ReadSkeletonTrainOptions(Config::Parse("window_s: 0\n", "t.yaml")); },
      {"window_s", "> 0"}));
  const SkeletonTrainOptions windowed =
      ReadSkeletonTrainOptions(Config::Parse("feature_set: windowed\nwindow_s: 2\n", "t.yaml"));
  EXPECT_EQ(windowed.feature_set, perception::FeatureSet::kWindowed);
  EXPECT_EQ(windowed.window_s, 2);
  EXPECT_EQ(windowed.ToJson()["window_s"].get<double>(), 2);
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
