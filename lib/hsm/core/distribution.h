#pragma once
// Categorical distributions over a label set, stored as plain arrays of K probabilities.
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace hsm {

using Distribution = std::vector<double>;

// Uniform distribution over k categories.
Distribution Uniform(int k);
// Scales p to sum 1. If the sum is zero or not finite, p becomes uniform; returns the old sum.
double Normalize(std::span<double> p);
// In place: p = exp(logp - logsumexp(logp)). Handles -inf entries; all -inf gives uniform.
void NormalizeLog(std::span<double> logp);
// ln sum_i exp(x_i), without overflow; -inf for an empty or all -inf x.
double LogSumExp(std::span<const double> x);
// Shannon entropy in nats (0 log 0 = 0).
double Entropy(std::span<const double> p);
int Argmax(std::span<const double> p);
// Normalises p and raises every entry to at least `floor`, scaling the others down so the sum
// stays 1 (floor >= 1/K gives the uniform distribution).
void ApplyFloor(std::span<double> p, double floor);
// Throws DataError(context + reason) unless every entry is finite, >= 0, and they sum to 1
// within `tolerance`.
void CheckDistribution(std::span<const double> p, double tolerance, const std::string& context);

// A scratch vector of K doubles: on the stack for K <= 64 (every label set in practice), on the
// heap beyond, so hot loops do not allocate.
class Scratch {
 public:
  explicit Scratch(int k) : k_(k) {
    if (k > kStack) heap_.resize(k);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  double* data() { return k_ > kStack ? heap_.data() : stack_; }
  std::span<double> span() { return {data(), static_cast<size_t>(k_)}; }
  double& operator[](int i) { return data()[i]; }

 private:
  static constexpr int kStack = 64;
  int k_;
  double stack_[kStack];
  std::vector<double> heap_;
};

// Index drawn from non-negative weights p (not necessarily normalised) with the uniform u in
// [0, 1): the first i whose cumulative weight exceeds u * sum.
int SampleIndex(std::span<const double> p, double u);
// A uniform in [0, 1) that depends only on (seed, i) (SplitMix64): random access into a
// deterministic stream, so a resumed run draws what the uninterrupted one drew.
double HashUniform01(uint64_t seed, uint64_t i);

// The mean of the distributions added over a trailing time window: Add(t, p) returns the mean
// of every p added at times in [t - window_s, t] since the last Reset() (times must not
// decrease). window_s = 0 gives p itself.
class TrailingMean {
 public:
  TrailingMean(int k, double window_s) : k_(k), window_s_(window_s), sum_(k, 0.0), mean_(k) {}
  void Reset();
  const Distribution& Add(double t, std::span<const double> p);

 private:
  int k_;
  double window_s_;
  std::vector<double> times_;
  std::vector<double> values_;  // k values per time
  size_t first_ = 0;            // oldest entry still inside the window
  Distribution sum_, mean_;
};

// Deterministic random numbers: the same seed gives the same stream on every platform
// (std::uniform_real_distribution is implementation-defined, so we do not use it).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Index drawn from the (not necessarily normalised, non-negative) weights p.
  int SampleIndex(std::span<const double> p);
  uint64_t Next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace hsm
