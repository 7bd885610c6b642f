#pragma once
// The generalised logistic evidence model of thesis eq. 2.5:
//   P(E = e | C) = exp(w_{e,C} (C - b_{e,C})) / sum_e' exp(w_{e',C} (C - b_{e',C}))
// one (w, b) vector pair per evidence source C. Parameters come from a config or from the JSON
// model that `hsm fit-logistic` writes (format hsm.logistic). It lives in perception, with the
// evidence it turns into likelihoods (human_evidence.h); learn/evidence_fit.h fits it and
// mapping reads it from its options.
//
// Eq. 2.5 cannot say "no slope, but a different base rate" (w_e = 0 fixes the logit at 0 whatever
// b_e), which a maximum-likelihood fit needs when a context's frequency does not depend on C. So a
// source may give intercepts a_e instead of thresholds: logit_e = w_e C + a_e, the same model as
// eq. 2.5 with a_e = -w_e b_e wherever w_e != 0.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"

namespace hsm::perception {

struct LogisticParams {
  std::vector<double> w = {};          // per context, slope
  std::vector<double> b = {};          // per context, threshold (same unit as the evidence value)
  std::vector<double> intercept = {};  // per context, a_e; when given, b is not used (may be empty)
  // The logit of context e at evidence value c: w_e (c - b_e), or w_e c + a_e with intercepts.
  double Logit(int e, double c) const {
    return intercept.empty() ? w[e] * (c - b[e]) : w[e] * c + intercept[e];
  }
};

class LogisticModel {
 public:
  LogisticModel() = default;
  explicit LogisticModel(int k) : k_(k) {}
  int k() const { return k_; }
  bool Has(const std::string& source) const { return sources_.count(source) > 0; }
  // ConfigError on wrong sizes: w and either b or intercept need k values each.
  void Set(const std::string& source, LogisticParams p);
  const std::map<std::string, LogisticParams>& sources() const { return sources_; }
  // out = P(E | C = value) of eq. 2.5 for `source`; ConfigError when the source is unknown.
  void Predict(const std::string& source, double value, std::span<double> out) const;

  // {source: {w: [...], b: [...]}} or {source: {w: [...], intercept: [...]}} maps.
  static LogisticModel FromConfig(const Config& c, int k);
  // hsm.logistic JSON: {"format":"hsm.logistic","version":1,"labels":[...],"sources":{...}};
  // its labels must equal `labels`. A source has "w" and "b", or "w" and "intercept" (then any
  // "b" is not read). Other keys (e.g. fit diagnostics) are ignored.
  static LogisticModel FromJsonFile(const std::string& path, const LabelSet& labels);
  // The "sources" object: {w, b} or {w, intercept} per source.
  Json ToJson() const;

 private:
  int k_ = 0;
  std::map<std::string, LogisticParams> sources_;
};

}  // namespace hsm::perception
