#pragma once
// Transition model of thesis eq. 2.16: a context stays with probability p and otherwise moves
// uniformly to one of the other K-1 contexts; optional boosts eps_p on configured edges
// (default concentrating -> tired -> relaxed), each row renormalised afterwards. Applied in
// O(K + edges), never as a dense K x K product.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hsm/core/labels.h"

namespace hsm::mapping {

struct TransitionOptions {
  double stay_probability = 0.9;  // p of eq. 2.16, in [0, 1]
  double boost = 0.05;            // eps_p added to each boosted edge before renormalising
  // Boosted edges (from, to). The defaults apply only when both labels are in the label set;
  // edges set in a config must name known labels.
  std::vector<std::pair<std::string, std::string>> boost_edges = {{"concentrating", "tired"},
                                                                  {"tired", "relaxed"}};
  bool edges_from_config = false;
  void Check() const;
};

class TransitionModel {
 public:
  TransitionModel() = default;
  TransitionModel(const TransitionOptions& o, const LabelSet& labels);

  int k() const { return k_; }
  // T(e | f) = P(E^(t) = e | E^(t-1) = f).
  double Prob(int e, int f) const;
  // out = T in (one step of prediction): out[e] = sum_f T(e|f) in[f]. `out` may alias `in`.
  void Predict(std::span<const double> in, std::span<double> out) const;
  // n steps; closed form without boosts. With boosts: iterated for a few steps, otherwise
  // composed from the cached powers T^(2^j) (O(K^2 log n); T^(2^j) converges to the stationary
  // distribution in every column, after which larger powers are not stored).
  void PredictSteps(std::span<const double> in, std::span<double> out, long long n) const;

 private:
  int k_ = 0;
  double p_ = 0.9, u_ = 0;  // stay, and move probability to each other context (before boosts)
  std::vector<double> inv_row_norm_;        // 1 / (1 + sum of boosts leaving f)
  std::vector<std::pair<int, int>> edges_;  // (from, to) indices
  double boost_ = 0;
  // powers_[j]: T^(2^j), column-major K x K (entry e + K f = T^(2^j)(e | f)); the last one has
  // converged (every column equal to within 1e-15), so it also stands for every larger power.
  std::vector<std::vector<double>> powers_;
};

}  // namespace hsm::mapping
