#pragma once
// Evaluation of the skeleton context classifier (thesis §4.1.2.4) under the thesis' protocols:
// leave-one-person-out (LOPO, user-independent, the thesis' main figure) and leave-frames-out
// (LFO: a random 1/5 of the frames held out, 10 repeats, user-dependent). Each fold trains a
// SkeletonClassifier on the training frames (every frame_stride-th frame of each sequence, with
// its own inner grid search) and scores every labelled frame of the test set, for the posture
// system (sitting / standing models, thesis) and the joint model side by side.
#include <map>
#include <set>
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
  // Per labelled frame, its data set (CombineSkeletonSets); empty for a single table.
  std::vector<std::string> dataset;
};
// mapping_path "" = the activities themselves are the classes (sorted by name). DataError when
// no frame is labelled; ConfigError from the mapping (unknown context, unmapped activity).
SkeletonLabelling LabelFrames(const perception::FeatureTable& t, const std::string& mapping_path);

// One data set's feature table and the mapping of its activities onto the shared classes.
struct SkeletonSet {
  std::string name;  // e.g. "kard": the prefix of its sequences and persons
  perception::FeatureTable table;
  std::string mapping;  // label-mapping YAML (hsm.label-mapping)
};
// Several data sets as one table, for the leave-one-data-set-out protocol: sequence ids and
// persons prefixed "<name>/" (persons of different sets never merge), each set's frames labelled
// through its own mapping. DataError when the mappings give different classes, when two sets
// share a name, or fewer than two sets are given.
struct CombinedSkeletonSets {
  perception::FeatureTable table;
  SkeletonLabelling labelling;  // dataset: the set of every labelled frame; counts per set too
};
CombinedSkeletonSets CombineSkeletonSets(const std::vector<SkeletonSet>& sets);

// How each feature of `set` is distributed in each data set of a combined table (its labelled
// frames), to see what shifts between sets: per feature, each set's values, mean and standard
// deviation, the largest two-sample Kolmogorov-Smirnov distance between two sets, and that
// distance within the classes the sets share. Sets in
// order of first appearance; features in FeatureNames(set) order. DataError when the labelling
// has no data sets (a single table).
struct FeatureShift {
  std::string feature;
  std::vector<std::vector<double>> values;  // per set
  std::vector<learn::MeanAndStd> per_set;
  double ks = 0;     // the largest pairwise KS distance
  std::string pair;  // "a / b": the two sets furthest apart
  // The same within each class that at least two sets have (>= 20 frames in each), averaged
  // over those classes: what shifts for the same label, not because the sets' class mixes
  // differ (-1: no such class).
  double ks_within_class = -1;
};
struct FeatureShifts {
  std::vector<std::string> sets;
  std::vector<FeatureShift> features;
};
FeatureShifts FeatureShiftsBySet(const perception::FeatureTable& t, const SkeletonLabelling& lab,
                                 perception::FeatureSet set, double r_split_mm, double window_s);

// For combining data sets: appends `from`'s sequences (ids and persons prefixed "<name>/") and
// rows to *to. DataError when `name` is empty or already in *names (which it joins).
void AppendDataSetTable(const perception::FeatureTable& from, const std::string& name,
                        std::set<std::string>* names, perception::FeatureTable* to);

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

// protocol "lopo", "lfo" or "lodo" (leave one data set out: labelling.dataset names the sets; at
// least two). `progress` (may be empty) is called before the first fold and after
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
