#pragma once
// hsm eval posture: sitting / standing accuracy of the posture rules on skeleton feature tables
// whose activities say the posture, with each rule's threshold chosen leaving one data set out.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct EvalPostureOptions {
  RunOptions run;                   // the common flags (--config's skeleton_features section)
  std::vector<std::string> tables;  // <features>...: NAME=PATH or PATH of `hsm extract skeleton`
  std::vector<std::string> truth;   // --truth: posture mapping YAML, one per table or one for all
  double edge_fraction = 0.125;     // --edge-fraction: scored start and end of a transition clip
};

// Runs `hsm eval posture` (docs/commands/skeleton.md): writes posture-report.md and .json into
// o.run.out; hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunEvalPosture(const EvalPostureOptions& o);

}  // namespace hsm::pipeline
