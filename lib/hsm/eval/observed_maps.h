#pragma once
// Maps that learn from observed labels, minute by minute, for the evaluations that replay a
// timeline with perfect observations (routine anomalies, presence): each observation is fused as
// near-certain evidence (so that model choice scores its candidates by how well they predicted
// it) and learnt as a one-hot estimate; predictions are the maps' periodic priors (the routine
// learnt so far, not the last minutes).
#include <span>
#include <vector>

#include "hsm/mapping/context_mapper.h"
#include "hsm/mapping/mapping_options.h"

namespace hsm::eval {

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

}  // namespace hsm::eval
