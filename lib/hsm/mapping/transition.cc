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
  if (edges_.empty()) return;  // the closed form needs no powers
  // Repeated squaring T^(2^(j+1)) = T^(2^j) T^(2^j) until the columns agree (the chain is
  // irreducible and aperiodic when p < 1; 40 squarings are 2^40 steps, beyond kMaxSteps anyway).
  std::vector<double> t(static_cast<size_t>(k_) * k_);
  for (int f = 0; f < k_; ++f)
    for (int e = 0; e < k_; ++e) t[e + k_ * f] = Prob(e, f);
  powers_.push_back(t);
  for (int j = 0; j < 40; ++j) {
    const std::vector<double>& a = powers_.back();
    double spread = 0;
    for (int f = 1; f < k_; ++f)
      for (int e = 0; e < k_; ++e) spread = std::max(spread, std::abs(a[e + k_ * f] - a[e]));
    if (spread < 1e-15) break;
    std::vector<double> sq(a.size(), 0.0);
    for (int f = 0; f < k_; ++f)
      for (int m = 0; m < k_; ++m) {
        const double amf = a[m + k_ * f];
        for (int e = 0; e < k_; ++e) sq[e + k_ * f] += a[e + k_ * m] * amf;
      }
    // Every column of a power of T sums to 1; renormalising stops rounding from accumulating
    // over the squarings.
    for (int f = 0; f < k_; ++f) {
      double sum = 0;
      for (int e = 0; e < k_; ++e) sum += sq[e + k_ * f];
      for (int e = 0; e < k_; ++e) sq[e + k_ * f] /= sum;
    }
    powers_.push_back(std::move(sq));
  }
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
  constexpr long long kIterateBelow = 8;  // a few O(K + edges) steps beat K^2 products
  if (n < kIterateBelow) {
    for (long long i = 0; i < n; ++i) {
      Predict(out, next);
      std::copy(next.begin(), next.end(), out.begin());
    }
    return;
  }
  // n = sum of bits 2^j: apply T^(2^j) for each set bit (the powers commute). Past the last,
  // converged power, T^n = T^(2^J) for every n >= 2^J.
  const int levels = static_cast<int>(powers_.size());
  auto apply = [&](const std::vector<double>& a) {
    for (int e = 0; e < k_; ++e) next[e] = 0;
    for (int f = 0; f < k_; ++f) {
      const double v = out[f];
      for (int e = 0; e < k_; ++e) next[e] += a[e + k_ * f] * v;
    }
    std::copy(next.begin(), next.end(), out.begin());
  };
  if (n >= (1LL << (levels - 1))) {
    apply(powers_.back());
    return;
  }
  for (int j = 0; j < levels && (n >> j) != 0; ++j)
    if ((n >> j) & 1) apply(powers_[j]);
}

}  // namespace hsm::mapping
