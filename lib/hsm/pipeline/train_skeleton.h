#pragma once
// hsm train skeleton: the RBF-SVM skeleton context classifier (thesis §4.1.2.4), evaluated
// leave-one-person-out and/or leave-frames-out, and a final model trained on every person.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct TrainSkeletonOptions {
  RunOptions run;  // the common flags the command takes
  // <features>: features.csv of 'hsm extract skeleton'; several (each NAME=PATH, or PATH named
  // after its folder) are combined, their sequences and persons prefixed by the set's name, for
  // the leave-one-data-set-out protocol
  std::vector<std::string> features;
  // --mapping: activity -> context mapping (hsm.label-mapping YAML): one, or one per feature table
  // in their order
  std::vector<std::string> mapping;
  bool activities = false;  // --activities: classify the data set's own activity labels
  // --protocol: lopo (leave one person out), lfo (leave 1/5 of the frames out, 10 repeats), lodo
  // (leave one data set out; several feature tables), all, or none (final model only)
  std::string protocol = "lopo";
  // --feature-set: thesis (9 values), quantised (§2.4.1 bins), cartesian (hands as body-frame xyz)
  // or windowed (cartesian + the hands' range and mean speed over the trailing
  // skeleton_train.window_s); overrides the config
  std::string feature_set;
  // --models: posture (sitting + standing models, and joint) or joint; overrides the config
  std::string models;
  double c = 0;      // --c: fix C (with --gamma): no grid search
  double gamma = 0;  // --gamma: fix gamma (with --c): no grid search
  // --frame-stride: train on every n-th frame of each sequence (overrides the config)
  int frame_stride = 0;
  // --no-calibration: probabilities = the SVM's one-hot vote (no calibration folds)
  bool no_calibration = false;
  // --export-libsvm: also write the final joint model's standardised training data in libsvm format
  // (to compare with svm-train)
  std::string export_libsvm;
  std::string title;  // --title: data set name for the report and figures
};

// Runs `hsm train skeleton` (docs/commands/skeleton.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunTrainSkeleton(const TrainSkeletonOptions& o);

}  // namespace hsm::pipeline
