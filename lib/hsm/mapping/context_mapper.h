#pragma once
// The mapping engine: DBN fusion of thesis eq. 2.18-2.19 into the Instant map, learning of the
// Historical maps (eq. 2.17), prediction and entropy.
//
//   ln P(E^(t) | evidence, M^{q(t)}, E^(t-1)) = sum_s theta_s ln P(E | s)            (L, S, H)
//                                             + theta_phi ln sum_f T(E | f) E^(t-1)(f)  (2.16)
//                                             + sum_Q theta_Q ln P(E | M_Q^{q(t)})       (2.17)
//                                             - ln Z                                     (2.19)
//
// With fusion.periodic_mode "transition" (hsm's alternative to the product above) the
// historical prior enters the temporal term instead: E^(t-1) is predicted as
// p^n E^(t-1) + (1 - p^n) P(E | M^{q(t)}), i.e. a context stays with p per step and otherwise
// moves to what the maps expect at this time, so the prior is not multiplied in again at every
// step of a long stay.
//
// Online model choice (mapping.model_choice, hsm's): with two or more candidate models every
// candidate m fuses the same evidence with its own temporal state and maps. Before it learns, it
// scores the evidence by its predictive likelihood
//   Z_m = sum_e P_m(E^(t) = e | past) prod_s P(e | s)^theta_s,
// which is eq. 2.19's normaliser with the prior normalised first. Each place (and the data set)
// keeps S_m = sum of ln Z_m over its observations (forgotten by model_choice.forgetting per
// observation), and the posterior is the Bayesian model average
//   P(E | evidence) = sum_m w_m P_m(E | evidence),  w_m proportional to exp(S_m + ln Z_m),
// or, with combine "select", the posterior of the candidate with the highest S_m, this evidence
// included.
// Candidates with the same periodicity and historical options share one historical map, so
// the maps cost memory once per distinct model of the past, not once per candidate.
#include <cmath>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "hsm/core/distribution.h"
#include "hsm/mapping/historical_map.h"
#include "hsm/mapping/instant_map.h"
#include "hsm/mapping/mapping_options.h"
#include "hsm/mapping/transition.h"

namespace hsm::mapping {

// One evidence term P(E | source) with its weight theta.
struct LikelihoodTerm {
  double weight;
  std::span<const double> p;
};

class ContextMapper {
 public:
  explicit ContextMapper(const MappingOptions& options);
  ContextMapper(const ContextMapper&) = delete;
  ContextMapper& operator=(const ContextMapper&) = delete;

  const MappingOptions& options() const { return o_; }
  int k() const { return k_; }
  // The transition model of the first candidate (the only one without model choice).
  const TransitionModel& transition() const { return heads_.front()->transition; }

  // Fuses evidence into the cell at time t (eq. 2.18-2.19) and stores the result in the Instant
  // map. A second fusion at the same t continues from the first (the periodic term is counted
  // once per timestamp). Returns the posterior (valid until the next call). With model choice,
  // `score` false fuses without scoring the candidates: for pseudo-evidence such as the
  // empty-cell likelihood, which says that nobody is there rather than what context someone
  // is in, and which would otherwise reward candidates for predicting absence.
  std::span<const double> Fuse(CellId cell, double t, std::span<const LikelihoodTerm> evidence,
                               bool score = true);
  // Updates every historical map of the cell from an estimate (Table 3-1).
  void Learn(CellId cell, double t, std::span<const double> estimate);
  // Moves time forward: commits historical slot visits that have ended.
  void Advance(double t);
  void FlushHistorical();

  // The cell's context distribution at time t without new evidence: the Instant map predicted
  // with the transition model, times the periodic priors at t. False when nothing is known.
  bool Estimate(CellId cell, double t, std::span<double> out) const;
  // N-step prediction E^(t + n step_s) (n >= 0).
  bool Predict(CellId cell, double t, int n_steps, std::span<double> out) const;
  // Periodic prior alone: product of the historical priors at t (false when none has info);
  // with model choice, the candidates' priors averaged with their weights at the cell.
  bool PeriodicPrior(CellId cell, double t, std::span<double> out) const;

  // Model choice. candidates() is 1 without it. The weights of the candidates at a cell now
  // (the data set's before the cell has been observed, or with scope "dataset").
  int candidates() const { return static_cast<int>(heads_.size()); }
  const std::string& candidate_name(int m) const { return heads_[m]->name; }
  void CandidateWeights(CellId cell, std::span<double> out) const;
  // ln of the predictive likelihood of the evidence of the last Fuse (model averaged).
  double last_log_evidence() const { return std::log(last_z_) + last_log_scale_; }
  // The model choice's state for map files: per cell the chosen candidate and the weights, and
  // with `with_state` the scores and every candidate's own instant estimate (what a resume
  // needs; reports leave them out). Null without model choice.
  Json ModelChoiceToJson(const std::function<std::string(CellId)>& name,
                         bool with_state = true) const;
  void ModelChoiceFromJson(const Json& j, const std::function<CellId(const std::string&)>& id,
                           const std::string& where);
  // Adds another mapper's scores and keeps each candidate's most recent estimate per cell.
  void MergeModelChoice(const ContextMapper& other);

  // The fused estimates (model averaged with model choice).
  InstantMap& instant() { return instant_; }
  const InstantMap& instant() const { return instant_; }
  // Every distinct historical map (shared by the candidates that use it).
  std::vector<HistoricalMap>& historical() { return historical_; }
  const std::vector<HistoricalMap>& historical() const { return historical_; }
  // Every cell with instant or historical information, sorted.
  std::vector<CellId> KnownCells() const;

 private:
  // One candidate model: its fusion settings, transition model, maps and temporal state.
  struct Head {
    std::string name;
    MappingOptions options;  // the candidate's resolved options
    TransitionModel transition;
    std::unique_ptr<InstantMap> own_instant;  // with model choice; else the mapper's instant_
    InstantMap* instant = nullptr;
    std::vector<int> maps;        // indices into historical_
    std::vector<double> weights;  // theta_Q per map
    bool prior_in_transition_mode = false;
  };
  static constexpr long long kMaxSteps = 1'000'000'000;
  long long StepsBetween(const Head& h, double from, double to) const;
  // out = p^n prev + (1 - p^n) prior: n steps of "stay with p, else move as the prior says".
  void PriorInformedPrediction(const Head& h, std::span<const double> prev,
                               std::span<const double> prior, long long n,
                               std::span<double> out) const;
  // Every historical map's prior at the (cell, t) being fused, each asked once for all the
  // candidates that share the map. state: 0 not asked yet, 1 has a prior, 2 has none.
  struct PriorMemo {
    std::vector<double> p;  // maps x K
    std::vector<signed char> state;
  };
  bool HeadPrior(const Head& h, CellId cell, double t, std::span<double> out,
                 PriorMemo* memo = nullptr) const;
  bool HeadEstimate(const Head& h, CellId cell, double t, std::span<double> out,
                    PriorMemo* memo = nullptr) const;
  // One candidate's answer, or the candidates' answers averaged with their weights at the cell
  // (over those that have one; false when none has).
  using HeadFn = bool (ContextMapper::*)(const Head&, CellId, double, std::span<double>,
                                         PriorMemo*) const;
  bool Averaged(HeadFn fn, CellId cell, double t, std::span<double> out) const;
  // One candidate's fusion of the evidence product `lik`: its posterior into `post`, stored in
  // its instant map; returns Z (see above).
  double FuseHead(Head& h, CellId cell, double t, std::span<const double> lik,
                  std::span<double> post, PriorMemo* memo = nullptr);
  // The scores that weight the candidates at a cell (the cell's or the data set's); null when
  // the cell has none yet.
  const double* Scores(CellId cell) const;
  double* MutableScores(CellId cell);  // the cell's scores, created (zero) when new
  // The candidates' weights given scores s (null: none yet).
  void WeightsFromScores(const double* s, std::span<double> out) const;

  MappingOptions o_;
  int k_;
  std::vector<std::unique_ptr<Head>> heads_;
  InstantMap instant_;
  std::vector<HistoricalMap> historical_;
  std::unordered_map<CellId, size_t> score_index_;  // cell -> offset of its scores in scores_
  std::vector<double> scores_, dataset_scores_;
  double last_z_ = 1, last_log_scale_ = 0;  // last_log_evidence() = ln z + scale
  std::vector<double> post_, pred_, tmp_, lik_, head_post_, weights_, log_z_, prior_w_;
  PriorMemo memo_;
};

}  // namespace hsm::mapping
