#pragma once
// The HOG context classifier of thesis §4.1.2.3 on rendered RGB-D data, and its evaluation beside
// the skeleton classifier on the very same frames.
//
// The classifier and its data: learn/hog_classifier.h; the data set from `hsm render`'s output:
// pipeline/train_hog.h.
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

#include "hsm/eval/skeleton_eval.h"
#include "hsm/learn/hog_classifier.h"
#include "hsm/learn/linear_svm.h"

namespace hsm::eval {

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

// Several data sets' HOG data as one, for leave one data set out: views' sequences and persons
// prefixed "<name>/" (persons of different sets never merge), the skeleton tables appended;
// `dataset` names every sample's set. DataError when the sets' labels, HOG options or segments
// differ, a name repeats or is empty, or fewer than two sets are given. Takes the sets (their
// samples are moved, not copied).
struct CombinedHogSets {
  learn::HogData data;
  std::vector<std::string> dataset;  // per sample
};
CombinedHogSets CombineHogSets(std::vector<std::pair<std::string, learn::HogData>> sets);

// One protocol ("lopo", "lfo", or with `dataset` (one name per sample) "lodo") for every system
// on the same folds, in the skeleton report's layout (ProtocolToJson / ProtocolMarkdown).
ProtocolResult RunHogProtocol(const learn::HogData& d, const std::string& protocol,
                              const HogProtocolOptions& o,
                              const std::function<void(int, int)>& progress = {},
                              const std::vector<std::string>& dataset = {});

}  // namespace hsm::eval
