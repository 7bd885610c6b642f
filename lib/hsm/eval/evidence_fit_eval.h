#pragma once
// Fitting and evaluating the eq. 2.5 evidence model of every scalar evidence source from
// labelled samples: the model on every sample, and held-out log-likelihood, accuracy and
// calibration (ECE, reliability) of a model fitted on a training part only. `hsm fit-logistic`
// (pipeline/fit_logistic.h) reads the samples and writes the model and the report.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/learn/evidence_fit.h"

namespace hsm::eval {

struct EvidenceSample {
  std::string source;  // evidence source, e.g. "H.mprox"
  double value = 0;    // the scalar evidence C
  std::string label;   // a context or a group name
  std::string group;   // held-out unit (e.g. a sequence); "" when none
  std::string where;   // "file:line: " for messages
};

struct FitLogisticOptions {
  learn::LogisticFitOptions fit;
  double test_fraction = 0.25;  // held-out share, in [0, 1); 0: no held-out evaluation
  int bins = 10;                // reliability bins, >= 1
  bool allow_absent = false;    // contexts without samples get probability ~e^-40
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // name -> contexts
  uint64_t seed = 1;
  void Check() const;  // ConfigError naming the bad option
  Json ToJson() const;
};

struct SourceFitReport {
  std::string source;
  std::vector<learn::EvidenceClass> classes;
  std::vector<int64_t> class_counts;  // samples per class
  double min_value = 0, max_value = 0;
  learn::EvidenceFit model;  // fitted on every sample (the written model)
  std::string split;         // "group" (whole groups held out), "stratified" or "none"
  int64_t train_samples = 0, test_samples = 0;
  std::vector<std::string> test_groups;  // held-out groups (split "group")
  learn::EvidenceScore train, test;      // of the model fitted on the training part only
  std::vector<double> values;            // every sample's value and class (for the pictures)
  std::vector<int> sample_classes;
};

// One report per source (sources in name order). DataError when there are no samples, or a
// source's samples (or its training part) hold fewer than two classes.
std::vector<SourceFitReport> FitLogisticSources(const std::vector<EvidenceSample>& samples,
                                                const LabelSet& labels,
                                                const FitLogisticOptions& o);

}  // namespace hsm::eval
