#pragma once
// The skeleton context classifier of thesis §4.1.2.4: an RBF C-SVC on the skeleton features
// (perception/skeleton_features.h), standardised, with (C, gamma) chosen by inner
// cross-validation on the training persons only, and separate models for sitting and standing
// people ("sitting and standing cases are tested separately because whether a user is sitting
// or standing can very efficiently be discriminated by the height of the user's head above
// ground"), plus one joint model for both postures.
//
// Posture routing: with models = "posture", a frame goes to the model of its posture; a
// posture whose training frames are fewer than min_posture_frames or show fewer than 2 classes
// gets no model of its own, and its frames go to the joint model (documented in the training
// summary). With models = "joint" every frame goes to the joint model.
//
// Probabilities are calibrated deterministically (learn/calibrated_svm.h): cross-validated
// decision values, person-held-out, mapped to P(context) by a multinomial logistic model.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/learn/calibrated_svm.h"
#include "hsm/learn/cross_validation.h"
#include "hsm/learn/standardizer.h"
#include "hsm/perception/feature_table.h"

namespace hsm::learn {

struct SkeletonTrainOptions {
  perception::FeatureSet feature_set = perception::FeatureSet::kThesis;
  double window_s = 1.0;           // trailing window of the windowed feature set, seconds (> 0)
  std::string models = "posture";  // "posture" (sitting + standing + joint) or "joint"
  // Training keeps every n-th labelled frame of each sequence; 0 = auto: the smallest stride
  // that leaves at most auto_max_train_frames (consecutive frames at 30 Hz are near copies, and
  // RBF-SVM training grows with the square of the frames).
  int frame_stride = 0;
  int auto_max_train_frames = 4000;
  SvmGrid grid{{1, 10, 100}, {0.03, 0.1, 0.3, 1}};  // searched on standardised features
  int inner_folds = 3;                              // person-grouped inner folds (>= 2)
  std::optional<double> c, gamma;                   // both set: fixed, no search
  int calibration_folds = 5;                        // >= 2
  bool calibrate = true;  // false: probabilities are the SVM's one-hot vote
  double calibration_l2 = 1e-2;
  int min_posture_frames = 30;     // fewer training frames: that posture uses the joint model
  double lfo_test_fraction = 0.2;  // leave-frames-out: share of frames held out per repeat
  int lfo_repeats = 10;

  int StrideFor(size_t labelled_frames) const;  // frame_stride, or the auto choice
  void Check() const;                           // ConfigError naming the bad field
  Json ToJson() const;                          // every field
};
// Reads the `skeleton_train` section; unknown keys are ConfigErrors.
SkeletonTrainOptions ReadSkeletonTrainOptions(const Config& c);

// Labelled frames of a feature table: row indices (into FeatureTable::rows), class indices and
// the person of each.
struct LabelledFrames {
  std::vector<int> rows;
  std::vector<int> y;
  std::vector<std::string> person;
  LabelledFrames Subset(std::span<const int> indices) const;
  // Every `stride`-th frame of each sequence (the first one of a sequence always kept).
  LabelledFrames Strided(const perception::FeatureTable& t, int stride) const;
};

enum class SkeletonSystem { kPosture, kJoint };

class SkeletonClassifier {
 public:
  SkeletonClassifier() = default;
  // Trains on `frames` (all of them: stride subsampling is the caller's choice). DataError
  // when there are no frames or only one class.
  static SkeletonClassifier Train(const perception::FeatureTable& t, const LabelledFrames& frames,
                                  const LabelSet& labels, const SkeletonTrainOptions& options,
                                  double r_split_mm, uint64_t seed, int threads);

  const LabelSet& labels() const { return labels_; }
  perception::FeatureSet feature_set() const { return feature_set_; }
  double window_s() const { return window_s_; }
  bool has_posture_model(perception::Posture p) const;
  // P(context | features of t.rows[row]) over labels(); kPosture routes by the frame's posture.
  // Works for every feature set (the windowed one reads the row's sequence in t).
  void Probabilities(const perception::FeatureTable& t, int row, std::span<double> out,
                     SkeletonSystem system = SkeletonSystem::kPosture) const;
  // The same for one frame alone: per-frame feature sets only (UsageError for windowed).
  void Probabilities(const perception::SkeletonFeatures& f, std::span<double> out,
                     SkeletonSystem system = SkeletonSystem::kPosture) const;
  // Per model: frames, classes, chosen (C, gamma), inner accuracy, or why it is absent.
  Json Summary() const;

  // {"format": "hsm.skeleton-model", "version": 1, "labels", "feature_set", "r_split_mm",
  //  "window_s", "models", "joint", "sitting", "standing"} (absent posture models are null;
  //  files without "window_s", written before the windowed feature set, read as 1.0).
  Json ToJson() const;
  static SkeletonClassifier FromJson(const Json& j);
  static SkeletonClassifier FromJsonFile(const std::string& path);

 private:
  struct Part {
    Standardizer scaler;
    CalibratedSvm svm;
    Json selection;  // SvmSelection JSON, or the fixed parameters
    long frames = 0;
    std::vector<long> class_frames;
  };
  static Part TrainPart(const perception::FeatureTable& t, const LabelledFrames& frames, int k,
                        const SkeletonTrainOptions& o, double r_split_mm, uint64_t seed,
                        int threads);
  const Part& Route(const perception::SkeletonFeatures& f, SkeletonSystem system) const;
  // Standardises the feature vector x of frame f (in place) and scores it with f's model.
  void Score(const perception::SkeletonFeatures& f, std::span<double> x, std::span<double> out,
             SkeletonSystem system) const;
  static Json PartToJson(const Part& p);
  static Part PartFromJson(const Json& j);

  LabelSet labels_;
  perception::FeatureSet feature_set_ = perception::FeatureSet::kThesis;
  double r_split_mm_ = 400;
  double window_s_ = 1.0;
  std::string models_ = "posture";
  Part joint_;
  std::optional<Part> sitting_, standing_;
  Json absent_;  // {"sitting": reason, "standing": reason} for posture models not trained
};

}  // namespace hsm::learn
