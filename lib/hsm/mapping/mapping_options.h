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

// The default spectral periodicity "rhythms": harmonics of 4 weeks down to 6 hours, 15-minute
// samples, at most 4 components a context, their number chosen on about the latest week.
PeriodicityOptions SpectralPeriodicity();
// The thesis' periodicities (§3.1): "day" and "week", 15-minute slots.
std::vector<PeriodicityOptions> ThesisPeriodicities();

// One candidate model of the online model choice (see context_mapper.h): the base options with
// some of them changed. Unset fields keep the base's value.
struct CandidateOptions {
  std::string name;
  std::optional<std::vector<std::string>> periodicities;  // names of base periodicities to use
  // Instead of names: "slots", the base's slot periodicities (perhaps none), or "spectral", its
  // spectral ones (a candidate of kind spectral is left out when the base has none).
  std::optional<std::string> periodicity_kind;
  std::optional<std::string> method;                             // historical.method
  std::optional<double> learning_rate, forgetting, prior_count;  // historical.*
  std::optional<std::string> periodic_mode;                      // fusion.periodic_mode
  std::optional<double> temporal_weight;                         // fusion.temporal_weight
  std::optional<double> stay_probability;                        // transition.stay_probability
  // Multiplies the mean stay 1 / (1 - p) of the (base or given) stay probability p: the
  // candidate's p is 1 - (1 - p) / stay_scale.
  std::optional<double> stay_scale;
};

// The default candidates: the base options with the mean stay of a context (eq. 2.16's p) 1, 10
// and 100 times as long (p = 0.9, 0.99, 0.999 with the default p; 10, 100 and 1000 minutes),
// once on the slot periodicities ("stay x1", "stay x10", "stay x100") and once on the spectral
// ones ("spectral x1", ...). Candidates of one kind share their historical maps.
std::vector<CandidateOptions> DefaultCandidates();
// The defaults' periodicities: the thesis' day and week slot maps and one spectral map.
std::vector<PeriodicityOptions> DefaultPeriodicities();

// hsm's online model choice. With two or more candidates every one of them fuses the same
// evidence; each is scored by its prequential log-likelihood of that evidence (it predicts the
// evidence before it learns from it), and the posterior is their Bayesian model average with
// weights from those scores. No ground truth is needed.
struct ModelChoiceOptions {
  // Fewer than two (after UsableCandidates): the base options alone (an empty list in a config
  // turns model choice off).
  std::vector<CandidateOptions> candidates = DefaultCandidates();
  // Kept fraction of a candidate's log score per scored observation (1: plain Bayesian model
  // averaging; below 1 lets the choice change when the data do; 0.9999 remembers about the
  // last 10,000 observations of a place, a week of minutes).
  double forgetting = 0.9999;
  std::string scope = "place";  // the weights follow each place's scores, or the data set's
  // "average": the model average; "select": the posterior of the best-scored candidate (its
  // score including the evidence being fused).
  std::string combine = "average";
};

struct MappingOptions {
  LabelSet labels = LabelSet::OfficeContexts();
  TransitionOptions transition;
  std::vector<PeriodicityOptions> periodicities = DefaultPeriodicities();
  HistoricalOptions historical;
  // What the historical maps learn from: "posterior" (the fused instant estimate, thesis
  // §3.2) or "evidence" (the normalised product of the evidence terms only).
  std::string historical_update_from = "posterior";
  FusionOptions fusion;
  ObservationModelOptions observation;
  perception::LogisticModel logistic;             // eq. 2.5 parameters per scalar evidence source
  std::vector<std::string> logistic_model_paths;  // hsm.logistic files (config logistic_model)
  ModelChoiceOptions model_choice;

  void Check() const;
  Json ToJson() const;
};

// The candidates in use: the options' candidates but those of periodicity_kind "spectral" when
// the options have no spectral periodicity (so the defaults follow a config's periodicities).
std::vector<CandidateOptions> UsableCandidates(const MappingOptions& o);
// The options of one candidate: the base with the candidate's changes and no model choice.
MappingOptions CandidateMappingOptions(const MappingOptions& base, const CandidateOptions& c);

// Reads the `mapping` section (or a whole file of it). Unknown keys are ConfigErrors.
// `labels`, when given, is the label set the data imposes (a timeline's activities or a label
// mapping's targets): label-dependent options are read against it, and a `labels` key in the
// config must then equal it.
// `defaults`, when given, are the values of keys the config does not set (else the defaults
// above).
MappingOptions ReadMappingOptions(const Config& c, const std::string& base_dir = ".",
                                  const LabelSet* labels = nullptr,
                                  const MappingOptions* defaults = nullptr);
// The defaults without model choice and with the thesis' day and week slot maps: one model, the
// thesis' structure with hsm's two improvements (the simulator's default; its planner
// thresholds were chosen with it).
MappingOptions SingleModelOptions();
// Reads MappingOptions back from ToJson() output (map files carry their options).
MappingOptions MappingOptionsFromJson(const Json& j, const std::string& where);

}  // namespace hsm::mapping
