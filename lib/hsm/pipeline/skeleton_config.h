#pragma once
// The skeleton pipeline's config file (configs/skeleton.yaml lists every key and default):
//   skeleton_features: {...}   hsm extract skeleton
//   skeleton_train: {...}      hsm train skeleton
//   classify: {...}            hsm classify
// Every command reads (and so checks) all three sections, so one file serves the whole chain.
#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/learn/skeleton_classifier.h"
#include "hsm/perception/skeleton_features.h"

namespace hsm::pipeline {

struct ClassifyOptions {
  double window_s = 1.0;  // smoothing: mean of the per-frame distributions over this trailing
                          // window (seconds; 0 = no smoothing)
  double every_s = 1.0;   // one evidence record per track every this many seconds (0 = every
                          // frame)
  std::string source = "skeleton";  // evidence source name in the observation log
  std::string system = "posture";   // posture (sitting / standing models) or joint
  void Check() const;
  Json ToJson() const;
};

struct SkeletonConfig {
  perception::SkeletonFeatureOptions features;
  learn::SkeletonTrainOptions train;
  ClassifyOptions classify;
};
SkeletonConfig ReadSkeletonConfig(const Config& c);

}  // namespace hsm::pipeline
