#include "hsm/learn/metrics.h"

#include <algorithm>
#include <cmath>

#include "hsm/core/error.h"

namespace hsm::learn {

ConfusionMatrix::ConfusionMatrix(int k) : k_(k) {
  HSM_CHECK(k >= 0, ConfigError, "confusion matrix: k must be >= 0, got ", k);
  counts_.assign(static_cast<size_t>(k) * k, 0);
}

void ConfusionMatrix::Add(int truth, int predicted, int64_t count) {
  HSM_CHECK(truth >= 0 && truth < k_ && predicted >= 0 && predicted < k_, DataError,
            "confusion matrix: class pair (", truth, ", ", predicted, ") outside [0, ", k_, ")");
  HSM_CHECK(count >= 0, DataError, "confusion matrix: negative count ", count);
  counts_[static_cast<size_t>(truth) * k_ + predicted] += count;
  total_ += count;
}

int64_t ConfusionMatrix::count(int truth, int predicted) const {
  HSM_CHECK(truth >= 0 && truth < k_ && predicted >= 0 && predicted < k_, DataError,
            "confusion matrix: class pair (", truth, ", ", predicted, ") outside [0, ", k_, ")");
  return counts_[static_cast<size_t>(truth) * k_ + predicted];
}

int64_t ConfusionMatrix::truth_count(int c) const {
  int64_t s = 0;
  for (int p = 0; p < k_; ++p) s += count(c, p);
  return s;
}

int64_t ConfusionMatrix::predicted_count(int c) const {
  int64_t s = 0;
  for (int t = 0; t < k_; ++t) s += count(t, c);
  return s;
}

double ConfusionMatrix::accuracy() const {
  if (total_ == 0) return 0;
  int64_t correct = 0;
  for (int c = 0; c < k_; ++c) correct += count(c, c);
  return static_cast<double>(correct) / static_cast<double>(total_);
}

std::optional<double> ConfusionMatrix::recall(int c) const {
  const int64_t n = truth_count(c);
  if (n == 0) return std::nullopt;
  return static_cast<double>(count(c, c)) / static_cast<double>(n);
}

std::optional<double> ConfusionMatrix::precision(int c) const {
  const int64_t n = predicted_count(c);
  if (n == 0) return std::nullopt;
  return static_cast<double>(count(c, c)) / static_cast<double>(n);
}

std::optional<double> ConfusionMatrix::f1(int c) const {
  const int64_t tp = count(c, c);
  const int64_t denom = truth_count(c) + predicted_count(c);  // 2 TP + FP + FN
  if (denom == 0) return std::nullopt;
  return 2.0 * static_cast<double>(tp) / static_cast<double>(denom);
}

double ConfusionMatrix::macro_f1() const {
  double s = 0;
  int n = 0;
  for (int c = 0; c < k_; ++c)
    if (auto f = f1(c)) {
      s += *f;
      ++n;
    }
  return n ? s / n : 0.0;
}

int ConfusionMatrix::macro_f1_classes() const {
  int n = 0;
  for (int c = 0; c < k_; ++c) n += f1(c).has_value();
  return n;
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& o) {
  HSM_CHECK(k_ == o.k_, DataError, "confusion matrix: cannot add a ", o.k_, "-class matrix to a ",
            k_, "-class one");
  for (size_t i = 0; i < counts_.size(); ++i) counts_[i] += o.counts_[i];
  total_ += o.total_;
  return *this;
}

Json ConfusionMatrix::ToJson(const std::vector<std::string>& labels) const {
  HSM_CHECK(labels.empty() || static_cast<int>(labels.size()) == k_, DataError,
            "confusion matrix: ", labels.size(), " label names for ", k_, " classes");
  auto opt = [](std::optional<double> v) { return v ? Json(*v) : Json(nullptr); };
  Json counts = Json::array(), per_class = Json::array();
  for (int t = 0; t < k_; ++t) {
    counts.push_back(std::vector<int64_t>(counts_.begin() + static_cast<ptrdiff_t>(t) * k_,
                                          counts_.begin() + static_cast<ptrdiff_t>(t + 1) * k_));
    Json c = {{"support", truth_count(t)},
              {"predicted", predicted_count(t)},
              {"recall", opt(recall(t))},
              {"precision", opt(precision(t))},
              {"f1", opt(f1(t))}};
    if (!labels.empty()) c["label"] = labels[t];
    per_class.push_back(std::move(c));
  }
  Json j = {{"k", k_},
            {"counts", counts},
            {"total", total_},
            {"accuracy", accuracy()},
            {"macro_f1", macro_f1()},
            {"macro_f1_classes", macro_f1_classes()},
            {"per_class", per_class}};
  if (!labels.empty()) j["labels"] = labels;
  return j;
}

MeanAndStd MeanStd(std::span<const double> v) {
  MeanAndStd r;
  r.n = static_cast<int>(v.size());
  if (v.empty()) return r;
  double s = 0;
  for (double x : v) s += x;
  r.mean = s / r.n;
  if (r.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.std = std::sqrt(ss / (r.n - 1));
  }
  return r;
}

double KsDistance(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  size_t i = 0, j = 0;
  double d = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);  // both CDFs step past every copy of x
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  return d;
}

}  // namespace hsm::learn
