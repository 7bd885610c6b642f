#pragma once
// hsm eval timeline: the ECAI-2016 temporal-context benchmark protocol on hsm's maps.
#include <string>
#include <vector>

#include "hsm/pipeline/common.h"

namespace hsm::pipeline {

struct EvalTimelineOptions {
  RunOptions run;   // the common flags the command takes
  std::string dir;  // <dir>: timeline folder (activity.min, location.min, *.names)
  // --classifiers: comma-separated: a diagonal d (0.2, 0.8, ...), 'matrix' (the dataset's
  // confusion.matrix) or a matrix file
  std::vector<std::string> classifiers = {"0.2", "0.8", "matrix"};
  // --variants: comma-separated subset of: none, T, day, day+T, day+week, day+week+T, 'dirichlet
  // day+week', 'dirichlet day+week+T', day+week+T-prior, 'dirichlet day+week+T-prior', auto,
  // 'candidate NAME' (default all)
  std::vector<std::string> variants;
  // --mapping: label mapping YAML onto other labels, e.g. datasets/aruba/office-contexts.yaml
  std::string mapping;
  // --learn-from: what the historical maps learn from: recognition (one-hot of the sampled label),
  // recognition-likelihood (its confusion column C[.][j]) or posterior
  std::string learn_from = "recognition";
  // --classifier-mode: row: the benchmark's likelihood row C[true]; sampled: a detection j ~
  // C[true] and the likelihood column C[.][j]
  std::string classifier_mode = "row";
};

// Runs `hsm eval timeline` (docs/commands/timeline.md): reads, computes and writes into o.run.out;
// hsm::Error subclasses on bad input (their exit codes in apps/hsm/main.cc).
void RunEvalTimeline(const EvalTimelineOptions& o);

}  // namespace hsm::pipeline
