#pragma once
// Maximum-likelihood fit of the thesis' eq. 2.5 evidence model P(E = e | C) from labelled
// samples of one scalar evidence source C (what `hsm fit-logistic` does per source).
//
// Samples carry a *class*: one context of the label set, or a named group of contexts (e.g.
// "not-social" = every context but social) when the data can only tell a group apart. The fit is
// the L2 multinomial logistic regression of MultinomialLogistic over the classes, with C
// standardised by the training mean and std, so the penalty does not depend on C's unit (the
// parameters are converted back to C's unit). A group's probability is shared evenly among its
// contexts: logit_e = w_g C + a_g - log |g| for each context e of group g, which is eq. 2.5 with
// w_e = w_g (the intercept form of LogisticParams, since a_e need not be -w_e b_e with w_e != 0).
// Contexts in no class get the absent intercept (probability ~e^-40) only when the caller allows
// it; otherwise they are an error, because the data say nothing about them.
#include <span>
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/learn/calibration.h"
#include "hsm/learn/metrics.h"
#include "hsm/learn/multinomial_logistic.h"
#include "hsm/perception/evidence_model.h"

namespace hsm::learn {

// A sample class: one context or a group of contexts (indices into the label set).
struct EvidenceClass {
  std::string name;
  std::vector<int> contexts;
};

// The classes named by `sample_labels` (in order of first appearance): each a label of `labels`
// or a key of `groups` (group name -> context names). ConfigError when a group names an unknown
// context, two classes share a context, or a group reuses a context name; DataError naming
// `where` for a sample label that is neither. When !allow_absent, contexts in no class are a
// ConfigError that names them and suggests a group.
std::vector<EvidenceClass> EvidenceClasses(
    const LabelSet& labels,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& groups,
    const std::vector<std::string>& sample_labels, bool allow_absent, const std::string& where);

struct EvidenceFit {
  MultinomialLogistic model;          // over the classes, in C's unit
  perception::LogisticParams params;  // over the contexts of the label set (intercept form)
  double mean = 0, sd = 1;            // training mean and std of C (the standardisation)
  // Diagnostics of the Newton fit (MultinomialLogistic on the standardised values).
  bool converged = false;
  int iterations = 0;
  double train_log_likelihood = 0;  // sum over the training samples
};

// Fits one source. c: N finite values; cls: N class indices into `classes`; k: label-set size.
// DataError when N is 0, a value is not finite, or fewer than 2 classes have samples (a model of
// one class says nothing: every value gives the same answer).
EvidenceFit FitEvidence(std::span<const double> c, std::span<const int> cls,
                        const std::vector<EvidenceClass>& classes, int k,
                        const LogisticFitOptions& options = {});

// Held-out quality of a fitted model over the classes.
struct EvidenceScore {
  int64_t samples = 0;
  double log_likelihood = 0;                // sum log P(class | C)
  double mean_log_likelihood = 0;           // per sample
  double baseline_mean_log_likelihood = 0;  // the training class frequencies alone (no C)
  double accuracy = 0;                      // argmax class
  ConfusionMatrix confusion;
  Reliability reliability;  // top-label, ECE / MCE
  Json ToJson(const std::vector<std::string>& class_names) const;
};

// Scores `model` on (c, cls); `baseline` are the class frequencies of the training samples
// (probabilities, one per class) for the no-evidence reference.
EvidenceScore ScoreEvidence(const MultinomialLogistic& model, std::span<const double> c,
                            std::span<const int> cls, std::span<const double> baseline,
                            int bins = 10);

// Class frequencies of cls over n_classes classes, each at least 1e-12 (so logs stay finite).
std::vector<double> ClassFrequencies(std::span<const int> cls, int n_classes);

}  // namespace hsm::learn
