#pragma once
// hsm eval compare: two runs' headline figures side by side, and what regressed.
#include <string>

namespace hsm::pipeline {

struct EvalCompareOptions {
  std::string old_run, new_run;  // figures.json, a baselines YAML or a workflow output folder
  bool json = false;             // --json: print the comparison as JSON (hsm.figure-comparison)
  bool all = false;              // --all: list the figures that hold too
  std::string bless;             // --bless: write NEW's figures as a baselines YAML here
};

// Runs `hsm eval compare` (docs/workflow.md): prints the comparison to stdout and returns the
// exit status: 0 when every figure of OLD holds or improved in NEW, 3 when one regressed or is
// missing. hsm::Error subclasses on unreadable input.
int RunEvalCompare(const EvalCompareOptions& o);

}  // namespace hsm::pipeline
