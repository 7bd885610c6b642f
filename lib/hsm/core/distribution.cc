#include "hsm/core/distribution.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsm/core/error.h"

namespace hsm {

Distribution Uniform(int k) { return Distribution(k, 1.0 / k); }

double Normalize(std::span<double> p) {
  double s = 0;
  for (double v : p) s += v;
  if (!(s > 0) || !std::isfinite(s)) {
    std::fill(p.begin(), p.end(), 1.0 / static_cast<double>(p.size()));
    return s;
  }
  const double inv = 1.0 / s;
  for (double& v : p) v *= inv;
  return s;
}

double LogSumExp(std::span<const double> x) {
  double m = -std::numeric_limits<double>::infinity();
  for (double v : x) m = std::max(m, v);
  if (!std::isfinite(m)) return m;
  double s = 0;
  for (double v : x) s += std::exp(v - m);
  return m + std::log(s);
}

void NormalizeLog(std::span<double> logp) {
  double m = -std::numeric_limits<double>::infinity();
  for (double v : logp) m = std::max(m, v);
  if (!std::isfinite(m)) {
    std::fill(logp.begin(), logp.end(), 1.0 / static_cast<double>(logp.size()));
    return;
  }
  double s = 0;
  for (double& v : logp) {
    v = std::exp(v - m);
    s += v;
  }
  const double inv = 1.0 / s;
  for (double& v : logp) v *= inv;
}

double Entropy(std::span<const double> p) {
  double h = 0;
  for (double v : p)
    if (v > 0) h -= v * std::log(v);
  return h;
}

int Argmax(std::span<const double> p) {
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

void ApplyFloor(std::span<double> p, double floor) {
  if (floor <= 0) return;
  const size_t k = p.size();
  if (floor * static_cast<double>(k) >= 1) {
    std::fill(p.begin(), p.end(), 1.0 / static_cast<double>(k));
    return;
  }
  Normalize(p);
  // Entries below the floor are raised to it and the others scaled down to keep the sum 1;
  // scaling may push another entry below the floor, so repeat (at most k rounds).
  for (size_t round = 0; round < k; ++round) {
    double above = 0;
    size_t n_floor = 0;
    for (double v : p) {
      if (v <= floor)
        ++n_floor;
      else
        above += v;
    }
    if (n_floor == 0) return;
    const double scale = (1.0 - static_cast<double>(n_floor) * floor) / above;
    bool again = false;
    for (double& v : p) {
      if (v <= floor) {
        v = floor;
      } else {
        v *= scale;
        again |= v < floor;
      }
    }
    if (!again) return;
  }
}

void CheckDistribution(std::span<const double> p, double tolerance, const std::string& context) {
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    HSM_CHECK(std::isfinite(p[i]) && p[i] >= 0, DataError, context, "probability ", i, " is ", p[i],
              " (must be finite and >= 0)");
    s += p[i];
  }
  HSM_CHECK(std::abs(s - 1.0) <= tolerance, DataError, context, "probabilities sum to ", s,
            ", not 1 (tolerance ", tolerance, ")");
}

int SampleIndex(std::span<const double> p, double u01) {
  double total = 0;
  for (double v : p) total += v;
  const double u = u01 * total;
  double acc = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    acc += p[i];
    if (u < acc) return static_cast<int>(i);
  }
  // Rounding: return the last category with positive weight.
  for (size_t i = p.size(); i-- > 0;)
    if (p[i] > 0) return static_cast<int>(i);
  return 0;
}

double HashUniform01(uint64_t seed, uint64_t i) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (i + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

int Rng::SampleIndex(std::span<const double> p) { return hsm::SampleIndex(p, Uniform01()); }

void TrailingMean::Reset() {
  times_.clear();
  values_.clear();
  first_ = 0;
  std::fill(sum_.begin(), sum_.end(), 0.0);
}

const Distribution& TrailingMean::Add(double t, std::span<const double> p) {
  HSM_CHECK(static_cast<int>(p.size()) == k_, DataError, "TrailingMean: ", p.size(),
            " values, expected ", k_);
  HSM_CHECK(times_.empty() || t >= times_.back(), DataError, "TrailingMean: time ", t, " before ",
            times_.back());
  times_.push_back(t);
  values_.insert(values_.end(), p.begin(), p.end());
  while (t - times_[first_] > window_s_) ++first_;
  // The mean is summed afresh over the window (no running sum: no drift over long tracks).
  std::fill(sum_.begin(), sum_.end(), 0.0);
  for (size_t j = first_; j < times_.size(); ++j)
    for (int c = 0; c < k_; ++c) sum_[c] += values_[j * k_ + c];
  const double n = static_cast<double>(times_.size() - first_);
  for (int c = 0; c < k_; ++c) mean_[c] = sum_[c] / n;
  // Drop what left the window once it is half the buffer.
  if (first_ > 1024 && first_ * 2 > times_.size()) {
    times_.erase(times_.begin(), times_.begin() + first_);
    values_.erase(values_.begin(), values_.begin() + first_ * k_);
    first_ = 0;
  }
  return mean_;
}

}  // namespace hsm
