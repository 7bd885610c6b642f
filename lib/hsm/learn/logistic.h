#pragma once
// The generalised logistic evidence model of thesis eq. 2.5:
//   P(E = e | C) = exp(w_{e,C} (C - b_{e,C})) / sum_e' exp(w_{e',C} (C - b_{e',C}))
// one (w, b) vector pair per evidence source C. Parameters come from a config or from the JSON
// model that `hsm fit-logistic` writes (format hsm.logistic).
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"

namespace hsm::learn {

struct LogisticParams {
  std::vector<double> w;  // per context, slope
  std::vector<double> b;  // per context, threshold (same unit as the evidence value)
};

class LogisticModel {
 public:
  LogisticModel() = default;
  explicit LogisticModel(int k) : k_(k) {}
  int k() const { return k_; }
  bool Has(const std::string& source) const { return sources_.count(source) > 0; }
  void Set(const std::string& source, LogisticParams p);  // ConfigError on wrong sizes
  const std::map<std::string, LogisticParams>& sources() const { return sources_; }
  // out = P(E | C = value) of eq. 2.5 for `source`; ConfigError when the source is unknown.
  void Predict(const std::string& source, double value, std::span<double> out) const;

  // {source: {w: [...], b: [...]}} maps.
  static LogisticModel FromConfig(const Config& c, int k);
  // hsm.logistic JSON: {"format":"hsm.logistic","version":1,"labels":[...],"sources":{...}};
  // its labels must equal `labels`.
  static LogisticModel FromJsonFile(const std::string& path, const LabelSet& labels);
  Json ToJson() const;  // the "sources" object

 private:
  int k_ = 0;
  std::map<std::string, LogisticParams> sources_;
};

}  // namespace hsm::learn
