#include "hsm/learn/logistic.h"

#include <cmath>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::learn {

void LogisticModel::Set(const std::string& source, LogisticParams p) {
  HSM_CHECK(static_cast<int>(p.w.size()) == k_ && static_cast<int>(p.b.size()) == k_, ConfigError,
            "logistic model for source '", source, "': w and b need ", k_, " values each, got ",
            p.w.size(), " and ", p.b.size());
  for (int i = 0; i < k_; ++i)
    HSM_CHECK(std::isfinite(p.w[i]) && std::isfinite(p.b[i]), ConfigError,
              "logistic model for source '", source, "': parameter ", i, " is not finite");
  sources_[source] = std::move(p);
}

void LogisticModel::Predict(const std::string& source, double value, std::span<double> out) const {
  auto it = sources_.find(source);
  HSM_CHECK(it != sources_.end(), ConfigError, "no logistic model (eq. 2.5) for evidence source '",
            source, "': add it to the mapping config's logistic section or a --logistic model");
  const LogisticParams& p = it->second;
  // Eq. 2.5, computed in the log domain (softmax) so large |w (C - b)| cannot overflow.
  for (int e = 0; e < k_; ++e) out[e] = p.w[e] * (value - p.b[e]);
  NormalizeLog(out);
}

LogisticModel LogisticModel::FromConfig(const Config& c, int k) {
  LogisticModel m(k);
  for (const auto& kv : c.node()) {
    const std::string src = kv.first.as<std::string>();
    Config s = c.Child(src);
    LogisticParams p;
    HSM_CHECK(s.Get("w", &p.w) && s.Get("b", &p.b), ConfigError, c.Where(src),
              "needs both w and b lists");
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
    for (const auto& [src, v] : j.at("sources").items())
      m.Set(src, {v.at("w").get<std::vector<double>>(), v.at("b").get<std::vector<double>>()});
    return m;
  } catch (const Json::exception& e) {
    throw DataError(path + ": bad logistic model: " + e.what());
  } catch (const ConfigError& e) {
    throw DataError(path + ": " + e.what());
  }
}

Json LogisticModel::ToJson() const {
  Json s = Json::object();
  for (const auto& [src, p] : sources_) s[src] = {{"w", p.w}, {"b", p.b}};
  return s;
}

}  // namespace hsm::learn
