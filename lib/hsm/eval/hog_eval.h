#pragma once
// The HOG context classifier of thesis §4.1.2.3 on rendered RGB-D data, and its evaluation beside
// the skeleton classifier on the very same frames.
//
// Data: the output of `hsm render` (render.json, one TUM folder per sequence and view, with
// mask/ and skeleton.jsonl). For every frame of every view of a sequence whose activity the
// mapping sends to a context: depth human detection (§4.1.2.2), the detection matching the
// rendered person 1 (box IoU >= min_iou against its mask's box; frames without one are counted
// as missed, not used), its HOG features (perception/hog_features.h) and the skeleton features
// of the renderer's ground-truth skeleton of that frame (in the camera frame, "up" from the
// view's pose), so both classifiers see the same frames.
//
// Subclasses (Fig. 4-5): the view-angle segment (of `segments`, 8) of the camera around the
// person times the context: 48 for six contexts. The linear SVM (learn/linear_svm.h) learns the
// subclasses; its prediction is the subclass's context.
//
// Protocols as `hsm train skeleton`'s: leave one person out and leave frames out (a stratified
// random 1/5 of the frames, 10 repeats); the folds are the same for every system. Systems:
// "hog" (48 subclasses), "hog-flat" (one class per context: what the view subclasses buy) and
// the skeleton classifier's "posture" and "joint" systems.
#include <functional>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/eval/skeleton_eval.h"
#include "hsm/learn/linear_svm.h"
#include "hsm/perception/depth_human_detection.h"
#include "hsm/perception/feature_table.h"
#include "hsm/perception/hog_features.h"

namespace hsm::eval {

struct HogDataOptions {
  perception::HumanDetectionOptions detection;
  perception::HogOptions hog;
  perception::SkeletonFeatureOptions skeleton;
  int segments = 8;       // view-angle segments
  int frame_stride = 1;   // every n-th frame of a view
  double min_iou = 0.5;   // detection vs the rendered person's mask box
  bool skip_bad = false;  // bad frames: skipped and counted, else an error naming the frame
  int threads = 1;        // views loaded in parallel (the result does not depend on it)
  void Check() const;
};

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

// DataError / IoError naming the file; ConfigError from the mapping. progress(done, views).
HogData LoadHogData(const std::string& render_dir, const std::string& mapping_path,
                    const HogDataOptions& o, const std::function<void(int, int)>& progress = {});

// The subclass of a sample: segment * contexts + context.
inline int Subclass(const HogSample& s, int contexts) { return s.segment * contexts + s.context; }

// The HOG model of `hsm train hog`: the classifier and what it needs to be applied.
struct HogModel {
  LabelSet labels;
  int segments = 8;
  bool subclasses = true;  // false: "hog-flat"
  perception::HogOptions hog;
  learn::LinearSvm svm;
  // Trains on samples[rows] (all when rows is empty). The softmax temperature of the
  // probabilities is then fitted on held-out scores: calibration_folds person-grouped inner
  // folds (stratified when the rows show one person; 0 = on the training scores).
  static HogModel Train(const HogData& d, std::span<const int> rows, bool subclasses,
                        const learn::LinearSvmOptions& o, int calibration_folds = 3,
                        uint64_t seed = 1);
  // P(context) of a HOG feature vector.
  void Probabilities(std::span<const float> hog, std::span<double> out) const;
  // {"format": "hsm.hog-model", "version": 1, "labels", "segments", "subclasses", "hog", "svm"}
  Json ToJson() const;
  static HogModel FromJson(const Json& j);
  static HogModel FromJsonFile(const std::string& path);
};

struct HogProtocolOptions {
  learn::LinearSvmOptions svm;
  int calibration_folds = 3;             // inner folds of the temperature fit (0: training scores)
  learn::SkeletonTrainOptions skeleton;  // lfo_test_fraction and lfo_repeats are used by all
  double r_split_mm = 400;  // the skeleton features' quantisation split (skeleton_features)
  bool with_skeleton = true;
  uint64_t seed = 1;
  int threads = 1;
  double smooth_window_s = 1.0;
};

// One protocol ("lopo" or "lfo") for every system on the same folds, in the skeleton report's
// layout (ProtocolToJson / ProtocolMarkdown).
ProtocolResult RunHogProtocol(const HogData& d, const std::string& protocol,
                              const HogProtocolOptions& o,
                              const std::function<void(int, int)>& progress = {});

}  // namespace hsm::eval
