#include "hsm/mapping/transition.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/distribution.h"
#include "hsm/core/error.h"

namespace hsm::mapping {

void TransitionOptions::Check() const {
  HSM_CHECK(stay_probability >= 0 && stay_probability <= 1, ConfigError,
            "transition.stay_probability must be in [0, 1], got ", stay_probability);
  HSM_CHECK(boost >= 0 && std::isfinite(boost), ConfigError, "transition.boost must be >= 0, got ",
            boost);
}

TransitionModel::TransitionModel(const TransitionOptions& o, const LabelSet& labels)
    : k_(labels.size()), p_(o.stay_probability), boost_(o.boost) {
  o.Check();
  // Eq. 2.16: (1 - p) / (N_E - 1) to every other context. With K = 1 there is nowhere to go.
  u_ = k_ > 1 ? (1.0 - p_) / (k_ - 1) : 0.0;
  if (k_ == 1) p_ = 1.0;
  inv_row_norm_.assign(k_, 1.0);
  // Edges are checked even when boost is 0, so a misspelled label never passes silently.
  for (const auto& [from, to] : o.boost_edges) {
    auto f = labels.Find(from), t = labels.Find(to);
    if (!f || !t) {
      HSM_CHECK(!o.edges_from_config, ConfigError, "transition.boost_edges: edge ", from, " -> ",
                to, " names a label that is not in the label set");
      continue;
    }
    HSM_CHECK(*f != *t, ConfigError, "transition.boost_edges: edge ", from, " -> ", to,
              " is a self loop");
    if (boost_ > 0) edges_.emplace_back(*f, *t);
  }
  std::vector<double> out_boost(k_, 0.0);
  for (auto [f, t] : edges_) out_boost[f] += boost_;
  // Each row f gains its boosts, then is renormalised to sum 1 (thesis: "increase by eps_p and
  // normalize it afterwards").
  for (int f = 0; f < k_; ++f) inv_row_norm_[f] = 1.0 / (1.0 + out_boost[f]);
}

double TransitionModel::Prob(int e, int f) const {
  double v = (e == f) ? p_ : u_;
  for (auto [from, to] : edges_)
    if (from == f && to == e) v += boost_;
  return v * inv_row_norm_[f];
}

void TransitionModel::Predict(std::span<const double> in, std::span<double> out) const {
  // out[e] = u * sum_f w_f + (p - u) w_e + boost * sum_{edges f->e} w_f, with w_f = in_f / Z_f.
  Scratch scratch(k_);
  double* w = scratch.data();
  double sw = 0;
  for (int f = 0; f < k_; ++f) {
    w[f] = in[f] * inv_row_norm_[f];
    sw += w[f];
  }
  const double base = u_ * sw, diag = p_ - u_;
  for (int e = 0; e < k_; ++e) out[e] = base + diag * w[e];
  for (auto [f, e] : edges_) out[e] += boost_ * w[f];
}

void TransitionModel::PredictSteps(std::span<const double> in, std::span<double> out,
                                   long long n) const {
  std::copy(in.begin(), in.end(), out.begin());
  if (n <= 0) return;
  if (edges_.empty()) {
    // Without boosts T = lambda I + u 11^T with lambda = p - u, and T^n in =
    // lambda^n in + (1 - lambda^n) (sum in) / K: closed form, O(K) for any n.
    const double lambda = p_ - u_;
    const double ln = std::pow(lambda, static_cast<double>(n));
    double s = 0;
    for (int e = 0; e < k_; ++e) s += in[e];
    for (int e = 0; e < k_; ++e) out[e] = ln * in[e] + (1 - ln) * s / k_;
    return;
  }
  Scratch scratch(k_);
  std::span<double> next = scratch.span();
  for (long long i = 0; i < n; ++i) {
    Predict(out, next);
    double diff = 0;
    for (int e = 0; e < k_; ++e) diff = std::max(diff, std::abs(next[e] - out[e]));
    std::copy(next.begin(), next.end(), out.begin());
    if (diff < 1e-15) break;  // reached the stationary distribution
  }
}

}  // namespace hsm::mapping
