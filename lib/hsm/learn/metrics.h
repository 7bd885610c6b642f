#pragma once
// Classification metrics: a K x K confusion matrix (rows truth, columns prediction) with
// accuracy, per-class recall / precision / F1 and macro-F1, and mean +- sample std.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hsm/core/json.h"

namespace hsm::learn {

class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int k = 0);  // ConfigError when k < 0

  int k() const { return k_; }
  // DataError when a class is outside [0, k) or count < 0.
  void Add(int truth, int predicted, int64_t count = 1);
  int64_t count(int truth, int predicted) const;
  int64_t total() const { return total_; }
  int64_t truth_count(int c) const;      // row sum: samples whose truth is c (support)
  int64_t predicted_count(int c) const;  // column sum

  // Correct / total; 0 for an empty matrix.
  double accuracy() const;
  // nullopt when undefined: recall when c never occurs in truth, precision when c is never
  // predicted, F1 when c occurs in neither. F1 = 2 TP / (2 TP + FP + FN), which is 0 (not
  // undefined) for a class that occurs in truth but is never predicted, or the reverse.
  std::optional<double> recall(int c) const;
  std::optional<double> precision(int c) const;
  std::optional<double> f1(int c) const;
  // Mean F1 over the classes whose F1 is defined (they occur in truth or in prediction), so
  // classes the data set never shows and the classifier never says do not count; 0 when none.
  double macro_f1() const;
  // Classes counted by macro_f1().
  int macro_f1_classes() const;

  // Element-wise sum; DataError when k differs.
  ConfusionMatrix& operator+=(const ConfusionMatrix& o);
  bool operator==(const ConfusionMatrix& o) const = default;

  // {"k", "labels" (when given, k names), "counts": [[...]] (rows truth), "total", "accuracy",
  //  "macro_f1", "macro_f1_classes", "per_class": [{"support", "predicted", "recall",
  //  "precision", "f1"}]}; undefined values are null.
  Json ToJson(const std::vector<std::string>& labels = {}) const;

 private:
  int k_ = 0;
  std::vector<int64_t> counts_;  // k x k, row-major
  int64_t total_ = 0;
};

struct MeanAndStd {
  double mean = 0;
  double std = 0;  // sample standard deviation (divides by n - 1); 0 when n <= 1
  int n = 0;
};
// Mean and sample std of v; {0, 0, 0} for an empty span.
MeanAndStd MeanStd(std::span<const double> v);

// The two-sample Kolmogorov-Smirnov distance: the largest gap between the empirical CDFs of a
// and b, in [0, 1] (0 when either is empty).
double KsDistance(std::vector<double> a, std::vector<double> b);

}  // namespace hsm::learn
