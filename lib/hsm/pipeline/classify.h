#pragma once
// hsm classify: per-frame and window-smoothed context distributions from a skeleton model,
// written as observation-log evidence records that hsm map-replay reads directly.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct ClassifyCommandOptions {
  RunOptions run;        // the common flags the command takes
  std::string features;  // <features>: features.csv of 'hsm extract skeleton'
  std::string model;     // --model: model.json of 'hsm train skeleton'
  std::string place;     // --place: place (named place or 'ix,iy' cell) the records observe
  std::string mapping;   // --mapping: activity -> context mapping: adds 'truth'
  double start = 0;      // --start: seconds added to every frame's time (default 0)
  double window_s = -1;  // --window-s: smoothing window in seconds (0: none)
  double every_s = -1;   // --every-s: seconds between smoothed records (0: every frame)
  std::string source;    // --source: evidence source name (default skeleton)
  std::string system;    // --system: posture (default) or joint
  // --back-to-back: lay the sequences one after another in time (each 1 s after the previous one
  // ends) instead of at their recorded times; for data sets whose sequences all start at 0
  bool back_to_back = false;
};

// Runs `hsm classify` (docs/commands/skeleton.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunClassify(const ClassifyCommandOptions& o);

}  // namespace hsm::pipeline
