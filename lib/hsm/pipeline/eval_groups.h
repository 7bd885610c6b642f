#pragma once
// hsm eval groups: conversational-group detection on the F-formation data sets, its parameters
// chosen by leave-one-set-out cross-validation.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct EvalGroupsOptions {
  RunOptions run;                // the common flags the command takes
  std::string dir;               // <dir>: root folder of the group data sets
  double unit_m = 0.01;          // --unit-m: metres per position unit of the data sets
  double heading_noise_deg = 0;  // --heading-noise-deg: von Mises heading noise (run.seed)
  int resample = 1;              // --resample: frames per original frame (1 = as recorded)
  // --noisy-copies-deg: also a copy of every set with von Mises heading noise of about this many
  // degrees (seed run.seed + 1), left out with its recording (0 = none)
  double noisy_copies_deg = 0;
  std::vector<int> heading_smoothing = {1, 5};  // --heading-smoothing: the o-space grid's windows
};

// Runs `hsm eval groups` (docs/commands/groups.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunEvalGroups(const EvalGroupsOptions& o);

}  // namespace hsm::pipeline
