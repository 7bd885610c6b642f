#pragma once
// The HOG context classifier of thesis §4.1.2.3: a linear SVM (learn/linear_svm.h) over the HOG
// features (perception/hog_features.h) of detected people, one subclass per view-angle segment
// and context (Fig. 4-5: 8 segments x 6 contexts = 48), the prediction mapped back to the
// subclass's context; and the labelled frames it is trained and evaluated on.
#include <span>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/learn/linear_svm.h"
#include "hsm/perception/feature_table.h"
#include "hsm/perception/hog_features.h"

namespace hsm::learn {

struct HogSample {
  int view = 0;  // index into HogData::views
  long frame = 0;
  double t = 0;
  int context = 0, segment = 0;
  std::vector<float> hog;
};

struct HogView {
  std::string dir;  // the view's folder
  std::string sequence, person, activity;
  double angle_deg = 0;
};

struct HogData {
  LabelSet labels;
  perception::HogOptions hog;  // how the samples' features were computed
  int segments = 8;
  std::vector<HogView> views;
  std::vector<HogSample> samples;
  // The skeleton features of the same frames, one row per sample in sample order (sequence i =
  // view i), every row valid.
  perception::FeatureTable skeleton;
  Json counts;  // frames seen, used, missed detections, invalid skeletons, bad frames, per class
};

// The subclass of a sample: segment * contexts + context.
inline int Subclass(const HogSample& s, int contexts) { return s.segment * contexts + s.context; }

// The HOG model of `hsm train hog`: the classifier and what it needs to be applied.
struct HogModel {
  LabelSet labels;
  int segments = 8;
  bool subclasses = true;  // false: "hog-flat"
  perception::HogOptions hog;
  LinearSvm svm;
  // Trains on samples[rows] (all when rows is empty). The softmax temperature of the
  // probabilities is then fitted on held-out scores: calibration_folds person-grouped inner
  // folds (stratified when the rows show one person; 0 = on the training scores).
  static HogModel Train(const HogData& d, std::span<const int> rows, bool subclasses,
                        const LinearSvmOptions& o, int calibration_folds = 3, uint64_t seed = 1);
  // P(context) of a HOG feature vector.
  void Probabilities(std::span<const float> hog, std::span<double> out) const;
  // {"format": "hsm.hog-model", "version": 1, "labels", "segments", "subclasses", "hog", "svm"}
  Json ToJson() const;
  static HogModel FromJson(const Json& j);
  static HogModel FromJsonFile(const std::string& path);
};

}  // namespace hsm::learn
