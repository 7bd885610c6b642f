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
#include <span>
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
  const TransitionModel& transition() const { return transition_; }

  // Fuses evidence into the cell at time t (eq. 2.18-2.19) and stores the result in the Instant
  // map. A second fusion at the same t continues from the first (the periodic term is counted
  // once per timestamp). Returns the posterior (valid until the next call).
  std::span<const double> Fuse(CellId cell, double t, std::span<const LikelihoodTerm> evidence);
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
  // Periodic prior alone: product of the historical priors at t (false when none has info).
  bool PeriodicPrior(CellId cell, double t, std::span<double> out) const;

  InstantMap& instant() { return instant_; }
  const InstantMap& instant() const { return instant_; }
  std::vector<HistoricalMap>& historical() { return historical_; }
  const std::vector<HistoricalMap>& historical() const { return historical_; }
  // Every cell with instant or historical information, sorted.
  std::vector<CellId> KnownCells() const;

 private:
  static constexpr long long kMaxSteps = 1'000'000'000;
  long long StepsBetween(double from, double to) const;
  // out = p^n prev + (1 - p^n) prior: n steps of "stay with p, else move as the prior says".
  void PriorInformedPrediction(std::span<const double> prev, std::span<const double> prior,
                               long long n, std::span<double> out) const;

  MappingOptions o_;
  int k_;
  TransitionModel transition_;
  InstantMap instant_;
  std::vector<HistoricalMap> historical_;
  std::vector<double> periodic_weights_;  // theta_Q per historical map
  bool prior_in_transition_mode_ = false;
  std::vector<double> post_, pred_, tmp_;
};

}  // namespace hsm::mapping
