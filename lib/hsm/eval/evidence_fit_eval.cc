#include "hsm/eval/evidence_fit_eval.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hsm/core/error.h"
#include "hsm/learn/cross_validation.h"

namespace hsm::eval {
namespace {

// Test indices of the held-out split (ascending); empty when test_fraction is 0.
std::vector<int> HeldOut(const std::vector<int>& y, const std::vector<std::string>& groups,
                         const FitLogisticOptions& o, std::string* split) {
  const int n = static_cast<int>(y.size());
  if (o.test_fraction <= 0) {
    *split = "none";
    return {};
  }
  std::set<std::string> distinct(groups.begin(), groups.end());
  distinct.erase("");
  if (distinct.size() >= 2 &&
      std::none_of(groups.begin(), groups.end(), [](const std::string& g) { return g.empty(); })) {
    *split = "group";
    const int k = std::max(2, static_cast<int>(std::lround(1.0 / o.test_fraction)));
    return learn::GroupKFold(groups, k, o.seed).front().test;
  }
  *split = "stratified";
  return learn::LeaveFramesOut(n, o.test_fraction, 1, o.seed, y).front().test;
}

}  // namespace

void FitLogisticOptions::Check() const {
  fit.Check();
  HSM_CHECK(test_fraction >= 0 && test_fraction < 1, ConfigError,
            "test_fraction must be in [0, 1) (got ", test_fraction, ")");
  HSM_CHECK(bins >= 1 && bins <= 1000, ConfigError, "bins must be in 1..1000 (got ", bins, ")");
}

Json FitLogisticOptions::ToJson() const {
  Json g = Json::object();
  for (const auto& [name, members] : groups) g[name] = members;
  return {{"l2", fit.l2},   {"max_iter", fit.max_iter},
          {"tol", fit.tol}, {"test_fraction", test_fraction},
          {"bins", bins},   {"allow_absent", allow_absent},
          {"groups", g},    {"seed", seed}};
}

std::vector<SourceFitReport> FitLogisticSources(const std::vector<EvidenceSample>& samples,
                                                const LabelSet& labels,
                                                const FitLogisticOptions& o) {
  o.Check();
  HSM_CHECK(!samples.empty(), DataError,
            "no labelled evidence samples (values with a ground-truth label) in the input");
  std::map<std::string, std::vector<const EvidenceSample*>> by_source;
  for (const auto& s : samples) by_source[s.source].push_back(&s);
  std::vector<SourceFitReport> reports;
  for (const auto& [source, list] : by_source) {
    SourceFitReport r;
    r.source = source;
    std::vector<std::string> names;
    for (const auto* s : list) names.push_back(s->label);
    // Unknown labels name the first sample that has one.
    for (const auto* s : list)
      if (!labels.Find(s->label) &&
          std::none_of(o.groups.begin(), o.groups.end(),
                       [&](const auto& g) { return g.first == s->label; }))
        learn::EvidenceClasses(labels, o.groups, {s->label}, true, s->where);
    r.classes = learn::EvidenceClasses(labels, o.groups, names, o.allow_absent, "");
    std::map<std::string, int> index;
    for (size_t c = 0; c < r.classes.size(); ++c) index[r.classes[c].name] = static_cast<int>(c);
    std::vector<double> c;
    std::vector<int> y;
    std::vector<std::string> groups;
    for (const auto* s : list) {
      c.push_back(s->value);
      y.push_back(index.at(s->label));
      groups.push_back(s->group);
    }
    r.class_counts.assign(r.classes.size(), 0);
    for (int v : y) ++r.class_counts[v];
    r.min_value = *std::min_element(c.begin(), c.end());
    r.max_value = *std::max_element(c.begin(), c.end());
    try {
      r.model = learn::FitEvidence(c, y, r.classes, labels.size(), o.fit);
      const std::vector<int> test = HeldOut(y, groups, o, &r.split);
      std::vector<char> is_test(c.size(), 0);
      for (int i : test) is_test[i] = 1;
      std::vector<double> ctr, cte;
      std::vector<int> ytr, yte;
      std::set<std::string> tg;
      for (size_t i = 0; i < c.size(); ++i) {
        (is_test[i] ? cte : ctr).push_back(c[i]);
        (is_test[i] ? yte : ytr).push_back(y[i]);
        if (is_test[i] && r.split == "group") tg.insert(groups[i]);
      }
      r.test_groups.assign(tg.begin(), tg.end());
      r.train_samples = static_cast<int64_t>(ctr.size());
      r.test_samples = static_cast<int64_t>(cte.size());
      const int kc = static_cast<int>(r.classes.size());
      const learn::EvidenceFit part =
          test.empty() ? r.model : learn::FitEvidence(ctr, ytr, r.classes, labels.size(), o.fit);
      const std::vector<double> freq = learn::ClassFrequencies(ytr, kc);
      r.train = learn::ScoreEvidence(part.model, ctr, ytr, freq, o.bins);
      if (!test.empty()) r.test = learn::ScoreEvidence(part.model, cte, yte, freq, o.bins);
    } catch (const DataError& e) {
      throw DataError("source '" + source + "': " + e.what());
    }
    r.values = std::move(c);
    r.sample_classes = std::move(y);
    reports.push_back(std::move(r));
  }
  return reports;
}

}  // namespace hsm::eval
