#include "hsm/mapping/instant_map.h"

#include <algorithm>

namespace hsm::mapping {

const double* InstantMap::Get(CellId c) const {
  auto it = index_.find(c);
  return it == index_.end() ? nullptr : data_.data() + it->second * k_;
}

void InstantMap::Set(CellId c, std::span<const double> p, double state_t, double fused_t) {
  auto it = index_.find(c);
  size_t i;
  if (it == index_.end()) {
    i = meta_.size();
    index_.emplace(c, i);
    data_.resize(data_.size() + k_);
    meta_.push_back({});
  } else {
    i = it->second;
  }
  std::copy(p.begin(), p.end(), data_.begin() + static_cast<long>(i * k_));
  meta_[i] = {state_t, fused_t};
}

void InstantMap::SetAt(int i, std::span<const double> p, double state_t, double fused_t) {
  std::copy(p.begin(), p.end(), data_.begin() + static_cast<long>(static_cast<size_t>(i) * k_));
  meta_[i] = {state_t, fused_t};
}

std::vector<CellId> InstantMap::Cells() const {
  std::vector<CellId> v;
  v.reserve(index_.size());
  for (const auto& kv : index_) v.push_back(kv.first);
  std::sort(v.begin(), v.end());
  return v;
}

double InstantMap::BytesPerObservedCell() const {
  return k_ * sizeof(double) + sizeof(Meta) + sizeof(CellId) + sizeof(size_t) + 3 * sizeof(void*);
}

void InstantMap::MergeNewer(const InstantMap& other) {
  for (CellId c : other.Cells()) {
    if (Has(c) && fused_time(c) >= other.fused_time(c)) continue;
    Set(c, std::span<const double>(other.Get(c), k_), other.state_time(c), other.fused_time(c));
  }
}

}  // namespace hsm::mapping
