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
      post_(k_),
      pred_(k_),
      tmp_(k_) {
  o_.Check();
  historical_.reserve(o_.periodicities.size());
  for (const auto& p : o_.periodicities) {
    historical_.emplace_back(Periodicity(p), k_, o_.historical, &transition_);
    periodic_weights_.push_back(o_.fusion.PeriodicWeight(p.name));
  }
  prior_in_transition_mode_ =
      o_.fusion.periodic_mode == "transition" && o_.fusion.temporal_weight > 0;
}

long long ContextMapper::StepsBetween(double from, double to) const {
  if (to <= from) return 0;
  const double n = std::floor((to - from) / o_.fusion.step_s + 1e-9);
  // Far beyond convergence the prediction is stationary; the cap keeps the cast defined.
  return n >= static_cast<double>(kMaxSteps) ? kMaxSteps : static_cast<long long>(n);
}

namespace {

// acc *= max(p, floor)^w elementwise: one factor of eq. 2.18 in the probability domain (the
// log-sum of eq. 2.18 exponentiated), rescaled when it nears underflow. w == 1, the usual
// weight, costs one multiply per context instead of a log and an exp.
void MultiplyTerm(std::span<double> acc, std::span<const double> p, double w, double floor) {
  double m = 0;
  const size_t k = acc.size();
  if (w == 1.0) {
    for (size_t e = 0; e < k; ++e) m = std::max(m, acc[e] *= std::max(p[e], floor));
  } else {
    for (size_t e = 0; e < k; ++e) m = std::max(m, acc[e] *= std::pow(std::max(p[e], floor), w));
  }
  if (m > 0 && m < 1e-150)
    for (double& v : acc) v /= m;
}

}  // namespace

std::span<const double> ContextMapper::Fuse(CellId cell, double t,
                                            std::span<const LikelihoodTerm> evidence) {
  std::fill(post_.begin(), post_.end(), 1.0);
  const double lf = o_.fusion.likelihood_floor;
  // Evidence terms (human-object, posture, human-human, ...): prod_s P(E | s)^theta_s.
  for (const auto& term : evidence)
    if (term.weight != 0) MultiplyTerm(post_, term.p, term.weight, lf);
  const int idx = instant_.Find(cell);
  double state_t = t;
  bool same_timestamp = false, prior_in_transition = false;
  if (idx >= 0) {
    const double* prev = instant_.At(idx);
    same_timestamp = instant_.fused_time_at(idx) == t;
    const double w = o_.fusion.temporal_weight;
    const long long n = StepsBetween(instant_.state_time_at(idx), t);
    // After a capped gap the state simply refers to now.
    state_t = n == kMaxSteps ? t : instant_.state_time_at(idx) + n * o_.fusion.step_s;
    if (w > 0 || same_timestamp) {
      const double wt = same_timestamp ? 1.0 : w;
      if (!same_timestamp && prior_in_transition_mode_ && PeriodicPrior(cell, t, tmp_)) {
        // hsm's prior-informed transition: stay with p per step, otherwise move to the context
        // the historical maps expect now; the periodic term is then inside the temporal one.
        PriorInformedPrediction(std::span<const double>(prev, k_), tmp_, n, pred_);
        prior_in_transition = true;
      } else {
        // Temporal term: sum_f T(E | f) E^(t-1)(f), with T applied once per elapsed step.
        transition_.PredictSteps(std::span<const double>(prev, k_), pred_, n);
      }
      MultiplyTerm(post_, pred_, wt, 1e-300);
    }
  }
  // Periodic terms, once per timestamp: prod_Q P(E | M_Q^{q(t)})^theta_Q.
  if (!same_timestamp && !prior_in_transition && PeriodicPrior(cell, t, tmp_))
    MultiplyTerm(post_, tmp_, 1.0, 1e-300);
  Normalize(post_);  // eq. 2.19: divide by Z
  if (idx >= 0)
    instant_.SetAt(idx, post_, state_t, t);
  else
    instant_.Set(cell, post_, state_t, t);
  return post_;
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
  Scratch pr(k_);
  bool any = false;
  for (size_t i = 0; i < historical_.size(); ++i) {
    const double w = periodic_weights_[i];
    if (w == 0 || !historical_[i].Prior(cell, t, pr.span())) continue;
    if (!any) std::fill(out.begin(), out.end(), 1.0);
    any = true;
    MultiplyTerm(out, pr.span(), w, 1e-300);
  }
  if (any) Normalize(out);
  return any;
}

bool ContextMapper::Estimate(CellId cell, double t, std::span<double> out) const {
  const int idx = instant_.Find(cell);
  Scratch prior(k_);
  const bool has_prior = PeriodicPrior(cell, t, prior.span());
  if (idx >= 0) {
    const double* prev = instant_.At(idx);
    if (instant_.fused_time_at(idx) == t) {  // the stored estimate already holds this timestamp
      std::copy(prev, prev + k_, out.begin());
      return true;
    }
    const double w = o_.fusion.temporal_weight;
    if (w > 0) {
      // As Fuse with no evidence: the temporal term (weight theta_phi), times the periodic
      // prior unless the prior is already inside the prediction.
      const long long n = StepsBetween(instant_.state_time_at(idx), t);
      Scratch pred(k_);
      const bool prior_inside = prior_in_transition_mode_ && has_prior;
      if (prior_inside)
        PriorInformedPrediction(std::span<const double>(prev, k_), prior.span(), n, pred.span());
      else
        transition_.PredictSteps(std::span<const double>(prev, k_), pred.span(), n);
      std::fill(out.begin(), out.end(), 1.0);
      MultiplyTerm(out, pred.span(), w, 1e-300);
      if (has_prior && !prior_inside) MultiplyTerm(out, prior.span(), 1.0, 1e-300);
      Normalize(out);
      return true;
    }
  }
  if (!has_prior) return false;
  std::copy(prior.data(), prior.data() + k_, out.begin());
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
