#include "hsm/eval/observed_maps.h"

#include <algorithm>
#include <cmath>

namespace hsm::eval {
namespace {

constexpr double kEvidenceShare = 0.98;  // the observed label's share of the fused likelihood
constexpr int kSlotsPerWeek = 168;       // hours

}  // namespace

ObservedMaps::ObservedMaps(const mapping::MappingOptions& o) : mapper_(o), k_(o.labels.size()) {
  lik_.assign(k_, (1 - kEvidenceShare) / std::max(1, k_ - 1));
  onehot_.assign(k_, 0.0);
  prior_.assign(k_, 0.0);
}

void ObservedMaps::Observe(mapping::CellId cell, double t, int label) {
  lik_[label] = kEvidenceShare;
  const mapping::LikelihoodTerm term{1.0, lik_};
  mapper_.Fuse(cell, t, std::span<const mapping::LikelihoodTerm>(&term, 1));
  lik_[label] = (1 - kEvidenceShare) / std::max(1, k_ - 1);
  onehot_[label] = 1;
  mapper_.Learn(cell, t, onehot_);
  onehot_[label] = 0;
}

void ObservedMaps::Predict(mapping::CellId cell, double t, std::span<double> out) const {
  if (!mapper_.PeriodicPrior(cell, t, out)) std::fill(out.begin(), out.end(), 1.0 / k_);
}

double ObservedMaps::Surprisal(mapping::CellId cell, double t, int label) {
  Predict(cell, t, prior_);
  return -std::log((1 - kUniformShare) * prior_[label] + kUniformShare / k_);
}

SlotFrequencies::SlotFrequencies(int cells, int k)
    : cells_(cells),
      k_(k),
      counts_(static_cast<size_t>(kSlotsPerWeek) * cells * k, 0.0),
      totals_(static_cast<size_t>(kSlotsPerWeek) * cells, 0.0) {}

size_t SlotFrequencies::Index(int cell, double t) const {
  const long long hour = static_cast<long long>(std::floor(t / 3600));
  return static_cast<size_t>(hour % kSlotsPerWeek) * cells_ + cell;
}

void SlotFrequencies::Observe(int cell, double t, int label) {
  const size_t i = Index(cell, t);
  counts_[i * k_ + label] += 1;
  totals_[i] += 1;
}

double SlotFrequencies::Probability(int cell, double t, int label) const {
  const size_t i = Index(cell, t);
  return (counts_[i * k_ + label] + 0.5) / (totals_[i] + 0.5 * k_);
}

double SlotFrequencies::Surprisal(int cell, double t, int label) const {
  return -std::log((1 - kUniformShare) * Probability(cell, t, label) + kUniformShare / k_);
}

}  // namespace hsm::eval
