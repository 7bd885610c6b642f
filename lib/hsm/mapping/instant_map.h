#pragma once
// The Instant map E^(t) of thesis §3.3: the current context distribution of every cell ever
// observed, with the time it refers to. Sparse: cells never observed take no memory and read as
// "no information".
#include <span>
#include <unordered_map>
#include <vector>

#include "hsm/grid/places.h"

namespace hsm::mapping {

using grid::CellId;

class InstantMap {
 public:
  explicit InstantMap(int k = 0) : k_(k) {}
  int k() const { return k_; }
  bool Has(CellId c) const { return index_.count(c) > 0; }
  // The stored estimate (nullptr when never observed).
  const double* Get(CellId c) const;
  double state_time(CellId c) const { return meta_.at(index_.at(c)).state_t; }
  double fused_time(CellId c) const { return meta_.at(index_.at(c)).fused_t; }
  // Index-based access, for one hash lookup per update: Find gives -1 when never observed.
  int Find(CellId c) const {
    auto it = index_.find(c);
    return it == index_.end() ? -1 : static_cast<int>(it->second);
  }
  const double* At(int i) const { return data_.data() + static_cast<size_t>(i) * k_; }
  double state_time_at(int i) const { return meta_[i].state_t; }
  double fused_time_at(int i) const { return meta_[i].fused_t; }
  void SetAt(int i, std::span<const double> p, double state_t, double fused_t);
  // Stores p as the estimate at state time state_t (on the step grid) fused at fused_t.
  void Set(CellId c, std::span<const double> p, double state_t, double fused_t);
  std::vector<CellId> Cells() const;  // sorted
  // Takes every cell of `other` that it has fused more recently (two robots' maps merged).
  void MergeNewer(const InstantMap& other);
  size_t size() const { return index_.size(); }
  double BytesPerObservedCell() const;

 private:
  struct Meta {
    double state_t, fused_t;
  };
  int k_;
  std::unordered_map<CellId, size_t> index_;
  std::vector<double> data_;
  std::vector<Meta> meta_;
};

}  // namespace hsm::mapping
