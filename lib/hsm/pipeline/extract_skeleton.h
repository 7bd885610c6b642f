#pragma once
// hsm extract skeleton: per-frame skeleton features (thesis §2.4.1) from a skeleton data set.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct ExtractSkeletonOptions {
  RunOptions run;      // the common flags the command takes
  std::string data;    // <data>: data set folder (or one file)
  std::string format;  // --format: kard, florence, utkinect, cad60 or hsm
  // --labels: CSV 'file,person,activity' (required for cad60; overrides file names)
  std::string labels;
  double fps = 0;  // --fps: frames per second (default: the format's, 30)
  // --up: where 'up' comes from: hint (the data set's y axis) or legs (estimated per sequence from
  // the shanks, for a tilted camera); overrides the config
  std::string up;
};

// Runs `hsm extract skeleton` (docs/commands/skeleton.md): reads, computes and writes into
// o.run.out; hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunExtractSkeleton(const ExtractSkeletonOptions& o);

}  // namespace hsm::pipeline
