#pragma once
// Per-feature standardisation z = (x - mean) / std, fitted on training rows only.
#include <span>
#include <vector>

#include "hsm/core/json.h"
#include "hsm/learn/matrix.h"

namespace hsm::learn {

class Standardizer {
 public:
  Standardizer() = default;
  // Per-column mean and population standard deviation (divides by n) of x's rows. A constant
  // column (every value equal to the first, exactly) gets std 1, so it transforms to exactly 0
  // instead of dividing by zero. DataError when x has no rows or a non-finite value.
  static Standardizer Fit(const Matrix& x);
  // The same, over the rows `rows` of x only (e.g. a cross-validation fold's training rows).
  static Standardizer Fit(const Matrix& x, std::span<const int> rows);

  int dim() const { return static_cast<int>(mean_.size()); }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& std() const { return std_; }

  // In place; DataError when the width differs from dim().
  void Transform(std::span<double> row) const;
  void Transform(Matrix* x) const;
  Matrix Transformed(const Matrix& x) const;

  // {"format": "hsm.standardizer", "version": 1, "mean": [...], "std": [...]}.
  Json ToJson() const;
  static Standardizer FromJson(const Json& j);  // DataError on a bad layout

 private:
  std::vector<double> mean_, std_;
};

}  // namespace hsm::learn
