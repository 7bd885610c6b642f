#pragma once
// Maps that learn from observed labels, minute by minute, for the evaluations that replay a
// timeline with perfect observations (routine anomalies, presence): each observation is fused as
// near-certain evidence (so that model choice scores its candidates by how well they predicted
// it) and learnt as a one-hot estimate; predictions are the maps' periodic priors (the routine
// learnt so far, not the last minutes). SlotFrequencies is those evaluations' baseline, learnt
// the same way.
#include <span>
#include <vector>

#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/mapping_options.h"

namespace hsm::eval {

// The share of each probability given to the uniform distribution in surprisals, so that none
// is infinite.
inline constexpr double kUniformShare = 1e-3;

class ObservedMaps {
 public:
  explicit ObservedMaps(const mapping::MappingOptions& o);
  int k() const { return k_; }
  void Advance(double t) { mapper_.Advance(t); }
  // Fuses `label` at (cell, t) with 0.98 of the evidence on it, then learns it.
  void Observe(mapping::CellId cell, double t, int label);
  // The periodic prior at (cell, t) into out (k values); uniform when the maps know nothing.
  void Predict(mapping::CellId cell, double t, std::span<double> out) const;
  // -ln P(label | cell, t) under the periodic prior mixed with 1e-3 of the uniform distribution.
  double Surprisal(mapping::CellId cell, double t, int label);

 private:
  mapping::ContextMapper mapper_;
  int k_;
  std::vector<double> lik_, onehot_, prior_;
};

// Per-slot frequencies: per cell and hour of the week (168 slots from t = 0), the share of the
// labels observed there so far, with half a count of prior per label (Jeffreys).
class SlotFrequencies {
 public:
  SlotFrequencies(int cells, int k);
  void Observe(int cell, double t, int label);
  // (n_label + 0.5) / (n + 0.5 k) of the cell's slot at t.
  double Probability(int cell, double t, int label) const;
  // -ln of Probability mixed with kUniformShare of the uniform distribution.
  double Surprisal(int cell, double t, int label) const;

 private:
  size_t Index(int cell, double t) const;  // of the (slot, cell) row
  int cells_, k_;
  std::vector<double> counts_,
      totals_;  // [(slot * cells + cell) * k + label], [slot * cells + cell]
};

}  // namespace hsm::eval
