#pragma once
// The ECAI-2016 temporal-context benchmark protocol (Coppola, Krajnik, Duckett, Bellotto,
// "Learning Temporal Context for Activity Recognition"), run on hsm's mapping engine.
//
// For every minute whose true activity is not "None": a simulated classifier with confusion
// matrix C gives the likelihood row C[true][.]; it is fused with the maps' priors and the
// temporal term (eq. 2.18-2.19); the posterior is sampled (seeded) to give the recognised label;
// the historical maps then learn from that recognition only (self-training), never from the
// ground truth. Places are the timeline's locations.
#include <string>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/io/timeline.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/mapping/replay.h"

namespace hsm::eval {

struct TimelineVariant {
  std::string name;                        // e.g. "day+week+T"
  std::vector<std::string> periodicities;  // subset of {"day", "week"}
  bool temporal = false;                   // the transition term of eq. 2.18
  std::string method = "bayes";            // historical map method
  std::string periodic_mode = "product";   // fusion.periodic_mode: product or transition
  // The mapping config as it is, model choice included (the fields above are then unused).
  bool as_configured = false;
  // >= 0: the config's model-choice candidate of this index, alone.
  int candidate = -1;
};

// The report's standard set: none, T, day, day+T, day+week, day+week+T, the Dirichlet
// alternative with and without T, the prior-in-transition variants, and "auto": the mapping
// config as it is (by default hsm's online model choice among candidates).
std::vector<TimelineVariant> StandardVariants();
// The standard set, then, when the mapping options have model-choice candidates, each of them
// alone ("candidate NAME").
std::vector<TimelineVariant> VariantsFor(const mapping::MappingOptions& o);

struct TimelineBenchmarkOptions {
  mapping::MappingOptions base;  // labels are replaced by the timeline's (or the mapping's)
  // What the historical maps learn from after each minute: "recognition" (one-hot of the
  // sampled label, as the benchmark's FreMEn/GMM models), "recognition-likelihood" (the
  // confusion column of the sampled label: what it says about the truth) or "posterior".
  std::string learn_from = "recognition";
  mapping::SimulatedClassifier::Mode classifier_mode = mapping::SimulatedClassifier::Mode::kRow;
  uint64_t seed = 1;
};

struct TimelineResult {
  std::string variant, classifier;
  long long scored = 0, correct = 0;
  double pooled_accuracy = 0;    // correct / scored over all days
  double mean_day_accuracy = 0;  // mean over days with scored minutes
  std::vector<double> day_accuracy;
  // Mean ln predictive likelihood of the classifier's evidence per scored minute (what model
  // choice scores candidates by; no ground truth involved).
  double log_evidence = 0;
  double seconds = 0;  // wall time of the replay
  // With model choice: the candidates' weights at the end, per place and for the data set.
  Json model_choice;
  Json ToJson() const;
};

// Runs one variant with one classifier over the whole timeline.
TimelineResult RunTimelineVariant(const io::Timeline& tl, const io::LabelMapping* mapping,
                                  const mapping::SimulatedClassifier& classifier,
                                  const std::string& classifier_name, const TimelineVariant& v,
                                  const TimelineBenchmarkOptions& o);

}  // namespace hsm::eval
