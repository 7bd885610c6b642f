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
// A periodicity of kind "spectral" (hsm's, in the manner of FreMEn, Krajnik et al.) keeps per
// cell and context the sums that give the Fourier coefficients of the context's probability at
// the harmonics w_j = 2 pi j / period_s, j = 1..F (F = period_s / shortest_s):
//   mu_e = sum_t s_e(t) / n,   alpha_ej = sum_t (s_e(t) - mu_e) exp(-i w_j t) / n,
// and predicts p_e(t) = mu_e + sum_{j in top m of e} 2 Re(alpha_ej exp(i w_j t)), the m
// components of largest |alpha_ej|, clamped, normalised and floored. The order m (0..
// max_components, per cell) is the one with the best prequential log-likelihood of the cell's
// latest samples (each sample is scored by every order before it is learnt, with a memory of
// order_window_s). The sums add, so merging two robots' maps is exact; there is no forgetting.
// Its samples are slot visits (slot_s long), committed like a slot map's.
//
// Storage is sparse: memory only for cells ever updated (a block of num_slots x K floats each,
// or a spectral block of 1 + 2F + K (1 + 2F) + max_components + 1 floats).
// With commit "slot" (default) the estimates of one slot visit are averaged and committed when
// the slot ends, so the prior at time t only holds earlier periods; with commit "observation"
// every update is applied at once, as Table 3-1 reads literally.
#include <complex>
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

// A peak of a spectral map's power spectrum.
struct SpectralPeak {
  double period_s;  // refined between harmonics by a parabola through the peak's amplitudes
  double share;     // the peak harmonic's share of the total power
};

// [{"period_h", "share"}, ...]: the peaks for reports.
Json PeaksToJson(const std::vector<SpectralPeak>& peaks);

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
  // "day Wed 08:15" style name of what Prior(., t, .) reads (the spectral map's own name).
  std::string PriorLabel(double t) const;

  // Spectral maps: the largest peaks of the power spectrum sum_e n |alpha_ej|^2, summed over
  // every cell (cell null) or of one cell; strongest first. Empty for slot maps.
  std::vector<SpectralPeak> Peaks(const CellId* cell, int max_peaks) const;
  // Spectral maps: the number of components the cell uses now (-1 when it has no samples).
  int SpectralOrder(CellId cell) const;

  // packed: each cell's block as one byte string of float32s (binary map files), not per slot.
  Json ToJson(const std::function<std::string(CellId)>& name, bool packed = false) const;
  void FromJson(const Json& j, const std::function<CellId(const std::string&)>& id,
                const std::string& where);

  struct Phasor {  // exp(i j theta); uninitialised by default, tables of them are filled
    double re, im;
  };

 private:
  struct Pending {
    int slot;
    long long abs_slot;
    std::vector<double> sum;
    int n = 0;
  };
  size_t BlockSize() const;   // floats per cell
  float* Block(CellId cell);  // creates it
  const float* Find(CellId cell) const;
  void Commit(CellId cell, int slot, double t, std::span<const double> estimate);
  // Spectral: every context's mean and strongest components (harmonic j, alpha_ej).
  struct Components {
    int order = 0;                            // components per context: max_components or F
    int chosen = 0;                           // how many of them the prior uses
    std::vector<double> mu;                   // K; empty: no samples
    std::vector<int> j;                       // K x order, strongest first
    std::vector<std::complex<double>> alpha;  // K x order
    int j_max = 0;                            // the highest harmonic among them
  };
  Components Strongest(const float* b, int m) const;
  static constexpr int kMaxHarmonics = 1000;  // PeriodicityOptions::Check's limit
  // The prediction with the first m <= c.order components, z the phasors of its time
  // (clamped, normalised, floored).
  void Evaluate(const Components& c, const Phasor* z, int m, std::span<double> out) const;
  void UpdateComponents(CellId cell);  // after the cell's sums changed
  void SpectralCommit(CellId cell, double t, std::span<const double> estimate);
  int ChosenOrder(const float* b) const;

  Periodicity q_;
  int k_;
  HistoricalOptions o_;
  bool bayes_;                      // o_.method == "bayes"
  bool spectral_;                   // q_.options().spectral()
  int harmonics_ = 0, orders_ = 0;  // spectral: F and max_components + 1
  const TransitionModel* transition_;
  std::unordered_map<CellId, size_t> index_;  // cell -> offset of its block in data_
  std::vector<float> data_;                   // per slot: K values; value[0] < 0 = no info
  std::unordered_map<CellId, Pending> pending_;
  // Spectral: each cell's strongest components (max_components a context) and chosen order,
  // kept up to date with its sums, so a prior costs one sincos and K x order products.
  std::unordered_map<CellId, Components> components_;
  long long pending_abs_slot_ = 0;
};

}  // namespace hsm::mapping
