#pragma once
// Historical maps of thesis §3.2: for one periodicity Q (day, week, ...) and every cell i and
// local slot q(t), a categorical distribution over contexts, P(E | M_i^{q(t)}).
//
// Two update rules, chosen by config (historical.method):
//  * "bayes" (thesis eq. 2.17, Table 3-1): predict the slot's distribution with the transition
//    model of eq. 2.16, multiply by the current estimate P(E_i^(t)) raised to the learning rate
//    gamma, normalise, and clamp at a probability floor so a cell never locks in (as OctoMap
//    clamps its log-odds).
//  * "dirichlet" (hsm's alternative): exponentially forgotten Dirichlet counts per slot,
//    alpha <- lambda alpha + gamma P(E); the prior is (alpha + alpha0) / sum. Two robots' maps
//    merge by adding counts.
//
// Storage is sparse: memory only for cells ever updated (a block of num_slots x K floats each).
// With commit "slot" (default) the estimates of one slot visit are averaged and committed when
// the slot ends, so the prior at time t only holds earlier periods; with commit "observation"
// every update is applied at once, as Table 3-1 reads literally.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/core/time.h"
#include "hsm/grid/places.h"
#include "hsm/mapping/transition.h"

namespace hsm::mapping {

using grid::CellId;

struct HistoricalOptions {
  std::string method = "dirichlet";  // "dirichlet" (hsm, default) or "bayes" (thesis eq. 2.17)
  double learning_rate = 1.0;   // gamma: exponent of P(E) (bayes) / weight of a visit (dirichlet)
  double floor = 1e-3;          // minimum probability of any context in a prior, < 1/K
  double forgetting = 0.95;     // dirichlet: lambda, kept fraction of old counts per slot visit
  double prior_count = 0.5;     // dirichlet: symmetric pseudo-count alpha0 per context
  std::string commit = "slot";  // "slot" or "observation" (see above)
  void Check(int k) const;
};

class HistoricalMap {
 public:
  HistoricalMap(const Periodicity& q, int k, const HistoricalOptions& o,
                const TransitionModel* transition);

  const Periodicity& periodicity() const { return q_; }
  const HistoricalOptions& options() const { return o_; }
  // P(E | M_i^{q(t)}) into out; false (out untouched) when the slot holds no information yet.
  bool Prior(CellId cell, double t, std::span<double> out) const;
  // Learns from the current estimate P(E_i^(t)) (Table 3-1, lines 5-6).
  void Update(CellId cell, double t, std::span<const double> estimate);
  // Commits every pending slot visit that ended before t (time only moves forward).
  void Advance(double t);
  // Commits everything pending.
  void FlushAll();
  // Adds another map of the same periodicity and options (dirichlet: counts add; bayes: the
  // normalised product of the two distributions). Only committed slots merge: call FlushAll()
  // on both first when commit is "slot" (MergeMaps in map_file.h does).
  void Merge(const HistoricalMap& other);

  size_t observed_cells() const { return index_.size(); }
  std::vector<CellId> Cells() const;  // sorted
  size_t slot_count() const;          // (cell, slot) pairs holding information
  // Bytes of map storage per observed cell (the slot block plus index overhead).
  double BytesPerObservedCell() const;

  // packed: each cell's block as one byte string of float32s (binary map files), not per slot.
  Json ToJson(const std::function<std::string(CellId)>& name, bool packed = false) const;
  void FromJson(const Json& j, const std::function<CellId(const std::string&)>& id,
                const std::string& where);

 private:
  struct Pending {
    int slot;
    long long abs_slot;
    std::vector<double> sum;
    int n = 0;
  };
  float* Block(CellId cell);  // creates it
  const float* Find(CellId cell) const;
  void Commit(CellId cell, int slot, std::span<const double> estimate);

  Periodicity q_;
  int k_;
  HistoricalOptions o_;
  bool bayes_;  // o_.method == "bayes"
  const TransitionModel* transition_;
  std::unordered_map<CellId, size_t> index_;  // cell -> offset of its block in data_
  std::vector<float> data_;                   // per slot: K values; value[0] < 0 = no info
  std::unordered_map<CellId, Pending> pending_;
  long long pending_abs_slot_ = 0;
};

}  // namespace hsm::mapping
