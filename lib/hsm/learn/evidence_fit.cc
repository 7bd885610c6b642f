#include "hsm/learn/evidence_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hsm/core/error.h"

namespace hsm::learn {

std::vector<EvidenceClass> EvidenceClasses(
    const LabelSet& labels,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& groups,
    const std::vector<std::string>& sample_labels, bool allow_absent, const std::string& where) {
  std::map<std::string, std::vector<int>> group_members;
  for (const auto& [name, members] : groups) {
    HSM_CHECK(!labels.Find(name).has_value(), ConfigError, "group '", name,
              "' has the name of a context; give it another name");
    HSM_CHECK(!members.empty(), ConfigError, "group '", name, "' has no contexts");
    HSM_CHECK(!group_members.count(name), ConfigError, "group '", name, "' is defined twice");
    std::vector<int> idx;
    for (const auto& m : members) {
      const auto i = labels.Find(m);
      HSM_CHECK(i.has_value(), ConfigError, "group '", name, "': unknown context '", m, "'");
      idx.push_back(*i);
    }
    group_members[name] = std::move(idx);
  }
  std::vector<EvidenceClass> classes;
  std::vector<int> owner(labels.size(), -1);
  for (const auto& s : sample_labels) {
    if (std::any_of(classes.begin(), classes.end(),
                    [&](const EvidenceClass& c) { return c.name == s; }))
      continue;
    EvidenceClass c{s, {}};
    if (const auto i = labels.Find(s)) {
      c.contexts = {*i};
    } else {
      auto it = group_members.find(s);
      HSM_CHECK(it != group_members.end(), DataError, where, "sample label '", s,
                "' is neither a context of the label set nor a group (--group)");
      c.contexts = it->second;
    }
    for (int e : c.contexts) {
      HSM_CHECK(owner[e] < 0, ConfigError, "context '", labels.name(e), "' is in both '",
                owner[e] >= 0 ? classes[owner[e]].name : "", "' and '", s, "'");
      owner[e] = static_cast<int>(classes.size());
    }
    classes.push_back(std::move(c));
  }
  if (!allow_absent) {
    std::string missing;
    for (int e = 0; e < labels.size(); ++e)
      if (owner[e] < 0) missing += (missing.empty() ? "" : ",") + labels.name(e);
    HSM_CHECK(missing.empty(), ConfigError, "no samples say anything about ", missing,
              ": put them in a group of a sample label (e.g. --group other=", missing,
              ") or pass --allow-absent (they then get probability ~e^-40)");
  }
  return classes;
}

std::vector<double> ClassFrequencies(std::span<const int> cls, int n_classes) {
  std::vector<double> f(n_classes, 0.0);
  for (int c : cls) f[c] += 1;
  const double n = std::max<double>(1.0, static_cast<double>(cls.size()));
  for (double& v : f) v = std::max(v / n, 1e-12);
  return f;
}

EvidenceFit FitEvidence(std::span<const double> c, std::span<const int> cls,
                        const std::vector<EvidenceClass>& classes, int k,
                        const LogisticFitOptions& options) {
  const int n = static_cast<int>(c.size());
  HSM_CHECK(n > 0 && cls.size() == c.size(), DataError, "evidence fit: ", c.size(), " values and ",
            cls.size(), " labels (need at least one sample)");
  std::set<int> present;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    HSM_CHECK(std::isfinite(c[i]), DataError, "evidence fit: value ", i, " is not finite");
    HSM_CHECK(cls[i] >= 0 && cls[i] < static_cast<int>(classes.size()), DataError,
              "evidence fit: class ", cls[i], " of sample ", i, " is out of range");
    present.insert(cls[i]);
    sum += c[i];
    sum2 += c[i] * c[i];
  }
  HSM_CHECK(present.size() >= 2, DataError, "evidence fit: all ", n, " samples are '",
            classes[*present.begin()].name,
            "': fitting P(context | evidence) needs samples of at least two classes");
  EvidenceFit fit;
  fit.mean = sum / n;
  const double var = std::max(0.0, sum2 / n - fit.mean * fit.mean);
  fit.sd = var > 1e-24 ? std::sqrt(var) : 1.0;  // constant values: no scaling
  Matrix z(n, 1);
  for (int i = 0; i < n; ++i) z(i, 0) = (c[i] - fit.mean) / fit.sd;
  const MultinomialLogistic zm =
      MultinomialLogistic::Fit(z, cls, static_cast<int>(classes.size()), options);
  // Back to C's unit: a + w (C - mean) / sd = (a - w mean / sd) + (w / sd) C.
  std::vector<double> a(zm.k());
  Matrix w(zm.k(), 1);
  for (int g = 0; g < zm.k(); ++g) {
    w(g, 0) = zm.weights()(g, 0) / fit.sd;
    a[g] = zm.intercepts()[g] - zm.weights()(g, 0) * fit.mean / fit.sd;
  }
  fit.model = MultinomialLogistic(a, w);
  fit.converged = zm.converged();
  fit.iterations = zm.iterations();
  fit.train_log_likelihood = zm.log_likelihood();
  fit.params.w.assign(k, 0.0);
  fit.params.intercept.assign(k, MultinomialLogistic::kAbsentIntercept);
  for (size_t g = 0; g < classes.size(); ++g) {
    const double share = std::log(static_cast<double>(classes[g].contexts.size()));
    for (int e : classes[g].contexts) {
      fit.params.w[e] = w(static_cast<int>(g), 0);
      fit.params.intercept[e] = a[g] - share;  // the group's mass split evenly
    }
  }
  return fit;
}

Json EvidenceScore::ToJson(const std::vector<std::string>& class_names) const {
  return {{"samples", samples},
          {"log_likelihood", log_likelihood},
          {"mean_log_likelihood", mean_log_likelihood},
          {"baseline_mean_log_likelihood", baseline_mean_log_likelihood},
          {"accuracy", accuracy},
          {"confusion", confusion.ToJson(class_names)},
          {"calibration", reliability.ToJson()}};
}

EvidenceScore ScoreEvidence(const MultinomialLogistic& model, std::span<const double> c,
                            std::span<const int> cls, std::span<const double> baseline, int bins) {
  const int n = static_cast<int>(c.size()), kc = model.k();
  HSM_CHECK(cls.size() == c.size() && static_cast<int>(baseline.size()) == kc, DataError,
            "evidence score: mismatched sizes");
  EvidenceScore s;
  s.samples = n;
  s.confusion = ConfusionMatrix(kc);
  Matrix probs(n, kc);
  for (int i = 0; i < n; ++i) {
    const double x = c[i];
    model.Predict(std::span<const double>(&x, 1), probs.Row(i));
    const auto row = probs.Row(i);
    s.log_likelihood += std::log(std::max(row[cls[i]], 1e-300));
    s.baseline_mean_log_likelihood += std::log(baseline[cls[i]]);
    const int top = static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
    s.confusion.Add(cls[i], top);
  }
  if (n > 0) {
    s.mean_log_likelihood = s.log_likelihood / n;
    s.baseline_mean_log_likelihood /= n;
    s.accuracy = s.confusion.accuracy();
  }
  s.reliability = TopLabelReliability(probs, cls, bins);
  return s;
}

}  // namespace hsm::learn
