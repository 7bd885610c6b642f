#pragma once
// Evaluation of the skeleton context classifier (thesis §4.1.2.4) under the thesis' protocols:
// leave-one-person-out (LOPO, user-independent, the thesis' main figure) and leave-frames-out
// (LFO: a random 1/5 of the frames held out, 10 repeats, user-dependent). Each fold trains a
// SkeletonClassifier on the training frames (every frame_stride-th frame of each sequence, with
// its own inner grid search) and scores every labelled frame of the test set, for the posture
// system (sitting / standing models, thesis) and the joint model side by side.
#include <map>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/metrics.h"
#include "hsm/learn/skeleton_classifier.h"

namespace hsm::eval {

// The labelled frames of a feature table: valid frames whose activity maps to a class.
struct SkeletonLabelling {
  LabelSet labels;
  learn::LabelledFrames frames;
  std::string mapping;  // mapping file, or "" when the data set's activities are the classes
  Json counts;          // frames: total, invalid, excluded (activity mapped to null), per class
};
// mapping_path "" = the activities themselves are the classes (sorted by name). DataError when
// no frame is labelled; ConfigError from the mapping (unknown context, unmapped activity).
SkeletonLabelling LabelFrames(const perception::FeatureTable& t, const std::string& mapping_path);

struct SystemResult {
  std::string name;  // "posture" or "joint"
  learn::ConfusionMatrix pooled;
  std::vector<double> fold_accuracy, fold_macro_f1;
  // The same after smoothing: each frame scored by the mean distribution of its sequence's
  // test frames over the trailing smooth_window_s (what hsm classify writes as evidence).
  learn::ConfusionMatrix smoothed;
  std::vector<double> fold_smoothed_accuracy;
  std::map<std::string, learn::ConfusionMatrix> per_person;
  learn::ConfusionMatrix sitting, standing;  // pooled over folds, by the frame's posture
  std::vector<double> sitting_accuracy, standing_accuracy;  // folds with such test frames
};

struct ProtocolResult {
  std::string protocol;  // "lopo" or "lfo"
  std::vector<SystemResult> systems;
  Json folds = Json::array();  // per fold: name, frames, params, missing classes, accuracies
  double seconds = 0;  // wall time (reported in timing.json only: reports stay deterministic)
};

// protocol "lopo" or "lfo". `progress` (may be empty) is called before the first fold and after
// each fold with (folds done, folds).
ProtocolResult RunSkeletonProtocol(const perception::FeatureTable& t,
                                   const SkeletonLabelling& labelling, const std::string& protocol,
                                   const learn::SkeletonTrainOptions& options, double r_split_mm,
                                   uint64_t seed, int threads, double smooth_window_s,
                                   const std::function<void(int, int)>& progress = {});

// JSON of one protocol (no timings, so the same seed gives the same text): per system accuracy
// mean/std/n over folds, pooled confusion, per-class recall, macro-F1, per person, per posture; and
// the folds.
Json ProtocolToJson(const ProtocolResult& r, const LabelSet& labels);
// Markdown section of one protocol (tables of the above).
std::string ProtocolMarkdown(const ProtocolResult& r, const LabelSet& labels);

}  // namespace hsm::eval
