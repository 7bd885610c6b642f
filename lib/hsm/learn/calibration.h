#pragma once
// Calibration of probabilistic classifiers: the top-label reliability table and the expected
// calibration error (ECE, Guo et al. 2017). Each sample's confidence is its highest predicted
// probability; samples fall into n equal-width confidence bins over [0, 1] (a confidence of
// exactly 1 goes to the last bin); ECE = sum_b (n_b / N) |accuracy_b - confidence_b|, and the
// maximum calibration error MCE = max over non-empty bins of the same gap.
#include <cstdint>
#include <span>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn {

struct ReliabilityBin {
  double lo = 0, hi = 0;       // confidence interval [lo, hi)
  int64_t count = 0;           // samples in the bin
  double mean_confidence = 0;  // mean top probability (0 when empty)
  double accuracy = 0;         // share whose top class is the truth (0 when empty)
  Json ToJson() const;
};

struct Reliability {
  std::vector<ReliabilityBin> bins;
  int64_t samples = 0;
  double ece = 0;  // expected calibration error
  double mce = 0;  // maximum calibration error
  Json ToJson() const;
};

// probs: N x K rows of class probabilities; truth: N class indices in [0, K). Ties of the top
// probability go to the lowest class index. DataError on mismatched sizes, a class out of range
// or n_bins < 1.
Reliability TopLabelReliability(const Matrix& probs, std::span<const int> truth, int n_bins = 10);

// The reliability of binary predictions p = P(event), added one at a time: bins over p, each
// bin's mean_confidence the mean p and its accuracy the event's observed frequency (ECE and MCE
// as above). A p outside [0, 1] or not finite is a DataError; n_bins < 1 too.
class BinaryReliability {
 public:
  explicit BinaryReliability(int n_bins = 10);
  void Add(double p, bool event);
  Reliability Result() const;

 private:
  std::vector<int64_t> count_;
  std::vector<double> p_sum_, events_;
};

}  // namespace hsm::learn
