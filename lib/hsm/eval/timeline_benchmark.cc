#include "hsm/eval/timeline_benchmark.h"

#include <chrono>

#include "hsm/core/error.h"
#include "hsm/mapping/context_mapper.h"

namespace hsm::eval {

std::vector<TimelineVariant> StandardVariants() {
  return {{"none", {}, false, "bayes"},
          {"T", {}, true, "bayes"},
          {"day", {"day"}, false, "bayes"},
          {"day+T", {"day"}, true, "bayes"},
          {"day+week", {"day", "week"}, false, "bayes"},
          {"day+week+T", {"day", "week"}, true, "bayes"},
          {"dirichlet day+week", {"day", "week"}, false, "dirichlet"},
          {"dirichlet day+week+T", {"day", "week"}, true, "dirichlet"},
          {"day+week+T-prior", {"day", "week"}, true, "bayes", "transition"},
          {"dirichlet day+week+T-prior", {"day", "week"}, true, "dirichlet", "transition"},
          {"auto", {}, false, "", "", true}};
}

std::vector<TimelineVariant> VariantsFor(const mapping::MappingOptions& o) {
  std::vector<TimelineVariant> v = StandardVariants();
  const auto c = mapping::UsableCandidates(o);
  if (c.size() >= 2)
    for (size_t i = 0; i < c.size(); ++i)
      v.push_back({"candidate " + c[i].name, {}, false, "", "", true, static_cast<int>(i)});
  return v;
}

Json TimelineResult::ToJson() const {
  return {{"variant", variant},
          {"classifier", classifier},
          {"scored", scored},
          {"correct", correct},
          {"pooled_accuracy", pooled_accuracy},
          {"mean_day_accuracy", mean_day_accuracy},
          {"day_accuracy", day_accuracy},
          {"log_evidence", log_evidence},
          {"model_choice", model_choice}};
}

TimelineResult RunTimelineVariant(const io::Timeline& tl, const io::LabelMapping* lm,
                                  const mapping::SimulatedClassifier& classifier,
                                  const std::string& classifier_name, const TimelineVariant& v,
                                  const TimelineBenchmarkOptions& bo) {
  const auto start = std::chrono::steady_clock::now();
  mapping::MappingOptions o = bo.base;
  HSM_CHECK(o.labels == (lm ? lm->to : LabelSet(tl.activity_names)), ConfigError,
            "the mapping options' labels differ from the timeline's (read them with its labels)");
  const int k = o.labels.size();
  HSM_CHECK(static_cast<int>(classifier.confusion.size()) == k, ConfigError, "classifier has ",
            classifier.confusion.size(), " classes, the labels ", k);
  if (v.candidate >= 0) {
    const auto c = mapping::UsableCandidates(o);
    HSM_CHECK(v.candidate < static_cast<int>(c.size()), ConfigError, "variant ", v.name,
              ": no such model-choice candidate");
    o.model_choice.candidates = {c[v.candidate]};
  }
  if (!v.as_configured) {
    o.model_choice.candidates.clear();
    o.fusion.temporal_weight = v.temporal ? bo.base.fusion.temporal_weight : 0.0;
    o.historical.method = v.method;
    o.fusion.periodic_mode = v.periodic_mode;
    // The config's day and week when it has them (their slots and offsets), else the thesis'.
    std::vector<PeriodicityOptions> per;
    for (const auto& name : v.periodicities) {
      bool found = false;
      for (const auto& p : bo.base.periodicities)
        if (p.name == name && !p.spectral()) {
          per.push_back(p);
          found = true;
        }
      for (const auto& p : mapping::ThesisPeriodicities())
        if (!found && p.name == name) {
          per.push_back(p);
          found = true;
        }
      HSM_CHECK(found, ConfigError, "variant ", v.name, " needs a periodicity named '", name,
                "' in the mapping config");
    }
    o.periodicities = per;
    o.fusion.periodic_weights.clear();
    for (const auto& [name, w] : bo.base.fusion.periodic_weights)
      for (const auto& p : per)
        if (p.name == name) o.fusion.periodic_weights[name] = w;
  }
  HSM_CHECK(bo.learn_from == "recognition" || bo.learn_from == "posterior" ||
                bo.learn_from == "recognition-likelihood",
            ConfigError,
            "learn_from must be recognition, recognition-likelihood or posterior, got '",
            bo.learn_from, "'");
  mapping::ContextMapper mapper(o);
  mapping::SimulatedClassifier clf = classifier;
  clf.mode = bo.classifier_mode;
  Rng rng(bo.seed);
  std::vector<double> lik(k), onehot(k, 0.0);
  TimelineResult r;
  r.variant = v.name;
  r.classifier = classifier_name;
  const long long n = tl.minutes();
  long long day_scored = 0, day_correct = 0;
  double log_evidence = 0;
  for (long long m = 0; m < n; ++m) {
    int truth = tl.activity[m];
    if (!(tl.none_activity && truth == *tl.none_activity)) {
      if (lm) truth = lm->index[truth];
      if (truth >= 0) {
        const double t = m * kSecondsPerMinute;
        mapper.Advance(t);  // commit slot visits that ended, as map-replay does
        clf.Likelihood(truth, rng, lik);
        mapping::LikelihoodTerm term{1.0, lik};
        std::span<const double> post =
            mapper.Fuse(tl.location[m], t, std::span<const mapping::LikelihoodTerm>(&term, 1));
        log_evidence += mapper.last_log_evidence();
        const int recognised = rng.SampleIndex(post);
        if (bo.learn_from == "recognition") {
          onehot[recognised] = 1.0;
          mapper.Learn(tl.location[m], t, onehot);
          onehot[recognised] = 0.0;
        } else if (bo.learn_from == "recognition-likelihood") {
          // What the recognition says about the truth: column C[.][recognised], normalised.
          for (int e = 0; e < k; ++e) lik[e] = clf.confusion[e][recognised];
          Normalize(lik);
          mapper.Learn(tl.location[m], t, lik);
        } else {
          mapper.Learn(tl.location[m], t, post);
        }
        ++day_scored;
        if (recognised == truth) ++day_correct;
      }
    }
    if ((m + 1) % io::Timeline::kMinutesPerDay == 0 || m + 1 == n) {
      if (day_scored > 0) r.day_accuracy.push_back(static_cast<double>(day_correct) / day_scored);
      r.scored += day_scored;
      r.correct += day_correct;
      day_scored = day_correct = 0;
    }
  }
  r.log_evidence = r.scored ? log_evidence / r.scored : 0.0;
  r.pooled_accuracy = r.scored ? static_cast<double>(r.correct) / r.scored : 0.0;
  double s = 0;
  for (double a : r.day_accuracy) s += a;
  r.mean_day_accuracy = r.day_accuracy.empty() ? 0.0 : s / r.day_accuracy.size();
  if (mapper.candidates() > 1) {
    r.model_choice = mapper.ModelChoiceToJson(
        [&](mapping::CellId c) { return tl.location_names.at(c); }, /*with_state=*/false);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace hsm::eval
