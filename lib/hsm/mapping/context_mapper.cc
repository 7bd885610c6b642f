#include "hsm/mapping/context_mapper.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "hsm/core/error.h"

namespace hsm::mapping {

ContextMapper::ContextMapper(const MappingOptions& options)
    : o_(options),
      k_(options.labels.size()),
      transition_(options.transition, options.labels),
      instant_(k_),
      logp_(k_),
      pred_(k_),
      tmp_(k_) {
  o_.Check();
  historical_.reserve(o_.periodicities.size());
  for (const auto& p : o_.periodicities)
    historical_.emplace_back(Periodicity(p), k_, o_.historical, &transition_);
}

long long ContextMapper::StepsBetween(double from, double to) const {
  if (to <= from) return 0;
  return static_cast<long long>(std::floor((to - from) / o_.fusion.step_s + 1e-9));
}

void ContextMapper::AddPeriodic(CellId cell, double t, std::span<double> logp) const {
  double prior[64];
  std::vector<double> heap;
  double* pr = prior;
  if (k_ > 64) {
    heap.resize(k_);
    pr = heap.data();
  }
  for (const auto& h : historical_) {
    const double w = o_.fusion.PeriodicWeight(h.periodicity().name());
    if (w == 0 || !h.Prior(cell, t, std::span<double>(pr, k_))) continue;
    for (int e = 0; e < k_; ++e) logp[e] += w * std::log(std::max(pr[e], 1e-300));
  }
}

std::span<const double> ContextMapper::Fuse(CellId cell, double t,
                                            std::span<const LikelihoodTerm> evidence) {
  std::fill(logp_.begin(), logp_.end(), 0.0);
  const double lf = o_.fusion.likelihood_floor;
  // Evidence terms (human-object, posture, human-human, ...): sum_s theta_s ln P(E | s).
  for (const auto& term : evidence) {
    if (term.weight == 0) continue;
    for (int e = 0; e < k_; ++e) logp_[e] += term.weight * std::log(std::max(term.p[e], lf));
  }
  const double* prev = instant_.Get(cell);
  double state_t = t;
  bool same_timestamp = false, prior_in_transition = false;
  if (prev) {
    same_timestamp = instant_.fused_time(cell) == t;
    const double w = o_.fusion.temporal_weight;
    const long long n = StepsBetween(instant_.state_time(cell), t);
    state_t = instant_.state_time(cell) + n * o_.fusion.step_s;
    if (w > 0 || same_timestamp) {
      const double wt = same_timestamp ? 1.0 : w;
      if (!same_timestamp && w > 0 && o_.fusion.periodic_mode == "transition" &&
          PeriodicPrior(cell, t, tmp_)) {
        // hsm's prior-informed transition: stay with p per step, otherwise move to the context
        // the historical maps expect now; the periodic term is then inside the temporal one.
        PriorInformedPrediction(std::span<const double>(prev, k_), tmp_, n, pred_);
        prior_in_transition = true;
      } else {
        // Temporal term: ln sum_f T(E | f) E^(t-1)(f), with T applied once per elapsed step.
        transition_.PredictSteps(std::span<const double>(prev, k_), pred_, n);
      }
      for (int e = 0; e < k_; ++e) logp_[e] += wt * std::log(std::max(pred_[e], 1e-300));
    }
  }
  // Periodic terms, once per timestamp: sum_Q theta_Q ln P(E | M_Q^{q(t)}).
  if (!same_timestamp && !prior_in_transition) AddPeriodic(cell, t, logp_);
  NormalizeLog(logp_);  // eq. 2.19: subtract ln Z
  instant_.Set(cell, logp_, state_t, t);
  return logp_;
}

void ContextMapper::Learn(CellId cell, double t, std::span<const double> estimate) {
  for (auto& h : historical_) h.Update(cell, t, estimate);
}

void ContextMapper::Advance(double t) {
  for (auto& h : historical_) h.Advance(t);
}

void ContextMapper::FlushHistorical() {
  for (auto& h : historical_) h.FlushAll();
}

void ContextMapper::PriorInformedPrediction(std::span<const double> prev,
                                            std::span<const double> prior, long long n,
                                            std::span<double> out) const {
  const double pn = std::pow(o_.transition.stay_probability, static_cast<double>(n));
  for (int e = 0; e < k_; ++e) out[e] = pn * prev[e] + (1 - pn) * prior[e];
}

bool ContextMapper::PeriodicPrior(CellId cell, double t, std::span<double> out) const {
  std::vector<double> logp(k_, 0.0);
  bool any = false;
  std::vector<double> pr(k_);
  for (const auto& h : historical_) {
    const double w = o_.fusion.PeriodicWeight(h.periodicity().name());
    if (w == 0 || !h.Prior(cell, t, pr)) continue;
    any = true;
    for (int e = 0; e < k_; ++e) logp[e] += w * std::log(std::max(pr[e], 1e-300));
  }
  if (!any) return false;
  NormalizeLog(logp);
  std::copy(logp.begin(), logp.end(), out.begin());
  return true;
}

bool ContextMapper::Estimate(CellId cell, double t, std::span<double> out) const {
  std::vector<double> logp(k_, 0.0);
  const double* prev = instant_.Get(cell);
  bool any = false;
  if (prev) {
    if (instant_.fused_time(cell) == t) {  // the stored estimate already holds this timestamp
      std::copy(prev, prev + k_, out.begin());
      return true;
    }
    any = true;
    std::vector<double> pred(k_), prior(k_);
    const long long n = StepsBetween(instant_.state_time(cell), t);
    if (o_.fusion.periodic_mode == "transition" && o_.fusion.temporal_weight > 0 &&
        PeriodicPrior(cell, t, prior)) {
      PriorInformedPrediction(std::span<const double>(prev, k_), prior, n, out);
      Normalize(out);
      return true;
    }
    transition_.PredictSteps(std::span<const double>(prev, k_), pred, n);
    for (int e = 0; e < k_; ++e) logp[e] = std::log(std::max(pred[e], 1e-300));
  }
  std::vector<double> pr(k_);
  if (PeriodicPrior(cell, t, pr)) {
    any = true;
    for (int e = 0; e < k_; ++e) logp[e] += std::log(std::max(pr[e], 1e-300));
  }
  if (!any) return false;
  NormalizeLog(logp);
  std::copy(logp.begin(), logp.end(), out.begin());
  return true;
}

bool ContextMapper::Predict(CellId cell, double t, int n_steps, std::span<double> out) const {
  HSM_CHECK(n_steps >= 0, ConfigError, "prediction steps must be >= 0, got ", n_steps);
  return Estimate(cell, t + n_steps * o_.fusion.step_s, out);
}

std::vector<CellId> ContextMapper::KnownCells() const {
  std::set<CellId> s;
  for (CellId c : instant_.Cells()) s.insert(c);
  for (const auto& h : historical_)
    for (CellId c : h.Cells()) s.insert(c);
  std::vector<CellId> v(s.begin(), s.end());
  return v;
}

}  // namespace hsm::mapping
