#include "hsm/perception/evidence_model.h"

#include <cmath>
#include <limits>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::perception {

void LogisticModel::Set(const std::string& source, LogisticParams p) {
  const bool by_intercept = !p.intercept.empty();
  const std::vector<double>& second = by_intercept ? p.intercept : p.b;
  HSM_CHECK(static_cast<int>(p.w.size()) == k_ && static_cast<int>(second.size()) == k_,
            ConfigError, "logistic model for source '", source, "': w and ",
            by_intercept ? "intercept" : "b", " need ", k_, " values each, got ", p.w.size(),
            " and ", second.size());
  for (int i = 0; i < k_; ++i)
    HSM_CHECK(std::isfinite(p.w[i]) && std::isfinite(second[i]), ConfigError,
              "logistic model for source '", source, "': parameter ", i, " is not finite");
  if (by_intercept) {  // b is derived: the eq. 2.5 threshold -a_e / w_e, NaN where w_e = 0
    p.b.assign(k_, std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < k_; ++i)
      if (p.w[i] != 0) p.b[i] = -p.intercept[i] / p.w[i];
  }
  sources_[source] = std::move(p);
}

void LogisticModel::Predict(const std::string& source, double value, std::span<double> out) const {
  auto it = sources_.find(source);
  HSM_CHECK(it != sources_.end(), ConfigError, "no logistic model (eq. 2.5) for evidence source '",
            source, "': add it to the mapping config's logistic section or a --logistic model");
  const LogisticParams& p = it->second;
  // Eq. 2.5, computed in the log domain (softmax) so large |w (C - b)| cannot overflow.
  for (int e = 0; e < k_; ++e) out[e] = p.Logit(e, value);
  NormalizeLog(out);
}

LogisticModel LogisticModel::FromConfig(const Config& c, int k) {
  LogisticModel m(k);
  for (const auto& kv : c.node()) {
    const std::string src = kv.first.as<std::string>();
    Config s = c.Child(src);
    LogisticParams p;
    const bool has_w = s.Get("w", &p.w), has_b = s.Get("b", &p.b),
               has_a = s.Get("intercept", &p.intercept);
    HSM_CHECK(has_w && has_b != has_a, ConfigError, c.Where(src),
              "needs a w list and either a b or an intercept list");
    m.Set(src, std::move(p));
  }
  return m;
}

LogisticModel LogisticModel::FromJsonFile(const std::string& path, const LabelSet& labels) {
  Json j = ReadJsonFile(path);
  CheckJsonFormat(j, "logistic", 1, path);
  try {
    HSM_CHECK(j.at("labels").get<std::vector<std::string>>() == labels.names(), DataError, path,
              ": the model's labels differ from the mapping's label set");
    LogisticModel m(labels.size());
    for (const auto& [src, v] : j.at("sources").items()) {
      LogisticParams p;
      p.w = v.at("w").get<std::vector<double>>();
      if (v.contains("intercept"))
        p.intercept = v.at("intercept").get<std::vector<double>>();
      else
        p.b = v.at("b").get<std::vector<double>>();
      m.Set(src, std::move(p));
    }
    return m;
  } catch (const Json::exception& e) {
    throw DataError(path + ": bad logistic model: " + e.what());
  } catch (const ConfigError& e) {
    throw DataError(path + ": " + e.what());
  }
}

Json LogisticModel::ToJson() const {
  Json s = Json::object();
  for (const auto& [src, p] : sources_) {
    if (p.intercept.empty()) {
      s[src] = {{"w", p.w}, {"b", p.b}};
      continue;
    }
    s[src] = {{"w", p.w}, {"intercept", p.intercept}};
  }
  return s;
}

}  // namespace hsm::perception
