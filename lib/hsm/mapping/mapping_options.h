#pragma once
// Options of the mapping engine, read from the `mapping` YAML config (configs/mapping.yaml lists
// every key with its default).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsm/core/config.h"
#include "hsm/core/distribution.h"
#include "hsm/core/json.h"
#include "hsm/core/labels.h"
#include "hsm/core/time.h"
#include "hsm/mapping/historical_map.h"
#include "hsm/mapping/transition.h"
#include "hsm/perception/evidence_model.h"

namespace hsm::mapping {

struct FusionOptions {
  double temporal_weight = 1.0;                  // theta_phi of eq. 2.18; 0 drops the temporal term
  double default_source_weight = 1.0;            // theta of an evidence source not listed below
  std::map<std::string, double> source_weights;  // theta per evidence source name
  std::map<std::string, double> periodic_weights;  // theta_kappa per periodicity name (default 1)
  // "product": the periodic terms multiply the posterior at every timestamp (eq. 2.18);
  // "transition": they shape the temporal prediction instead (see context_mapper.h).
  std::string periodic_mode = "transition";
  double step_s = 60.0;  // seconds per transition step of eq. 2.16 (the DBN's time step)
  // Evidence probabilities are clamped to at least this before the logarithm, so one zero
  // cannot veto a context forever.
  double likelihood_floor = 1e-6;
  double SourceWeight(const std::string& source) const;
  double PeriodicWeight(const std::string& name) const;
};

struct ObservationModelOptions {
  double nearby_radius_m = 0.5;  // R of eq. 2.1: a person's evidence reaches cells within R
  // Likelihood for a visible cell with nobody in it (grid/PSL observations); none by default.
  std::optional<Distribution> empty_cell;
};

struct MappingOptions {
  LabelSet labels = LabelSet::OfficeContexts();
  TransitionOptions transition;
  std::vector<PeriodicityOptions> periodicities = {{"day", kSecondsPerDay, 900.0, 0.0},
                                                   {"week", kSecondsPerWeek, 900.0, 0.0}};
  HistoricalOptions historical;
  // What the historical maps learn from: "posterior" (the fused instant estimate, thesis
  // §3.2) or "evidence" (the normalised product of the evidence terms only).
  std::string historical_update_from = "posterior";
  FusionOptions fusion;
  ObservationModelOptions observation;
  perception::LogisticModel logistic;             // eq. 2.5 parameters per scalar evidence source
  std::vector<std::string> logistic_model_paths;  // hsm.logistic files (config logistic_model)

  void Check() const;
  Json ToJson() const;
};

// Reads the `mapping` section (or a whole file of it). Unknown keys are ConfigErrors.
// `labels`, when given, is the label set the data imposes (a timeline's activities or a label
// mapping's targets): label-dependent options are read against it, and a `labels` key in the
// config must then equal it.
MappingOptions ReadMappingOptions(const Config& c, const std::string& base_dir = ".",
                                  const LabelSet* labels = nullptr);
// Reads MappingOptions back from ToJson() output (map files carry their options).
MappingOptions MappingOptionsFromJson(const Json& j, const std::string& where);

}  // namespace hsm::mapping
